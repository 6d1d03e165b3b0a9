"""Paths files (schema uavvlc.paths/1) for `bench_all score PATHS.json --out OUT.json`.

Any planner's paths, one entry per (planner, gu_count, altitude, seed), are judged by the same
replay as the built-in planners and come out as a normal uavvlc.bench/1 document.
"""
import json
import math
import os
import tempfile

import numpy as np

from uavvlc import _core


def _plain(value):
    """`value` with NumPy arrays and scalars turned into lists and Python numbers (JSON's types)."""
    if isinstance(value, np.ndarray):
        return _plain(value.tolist())
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    return value


def path_entry(planner, gu_count, seed, waypoints, altitude="opt", plan_time_s=None, status=None, info=None):
    """One entry: `waypoints` is an (n, 2) array-like of [x, y] metres starting at the start."""
    pts = np.asarray(waypoints, dtype=float)  # any array-like of floats: lists, tuples, NumPy arrays
    if pts.ndim != 2 or pts.shape[1] != 2:
        raise ValueError(f"waypoints: shape {pts.shape}, must be (n, 2) ([x, y] in metres)")
    pts = pts.tolist()
    e = {"planner": str(planner), "gu_count": int(gu_count), "altitude": altitude, "seed": int(seed),
         "waypoints": pts}
    if plan_time_s is not None:
        e["plan_time_s"] = float(plan_time_s)
    if status is not None:
        e["status"] = status
    if info is not None:
        e["info"] = info
    return e


def paths_document(entries, preset=None, env=None, closed_tour=False, provenance=None):
    """The paths file as a dict; `preset` / `env` overrides define the scenarios as in bench_all.
    `provenance` says who made the paths (default: this module's build, uavvlc.provenance());
    `bench_all score` keeps it as provenance.paths_provenance."""
    config = {}
    if preset is not None:
        config["preset"] = preset
    if env:
        config["env"] = dict(env)
    if closed_tour:
        config["closed_tour"] = True
    if provenance is None:
        provenance = _core.provenance("uavvlc.paths_document (Python)")
    return {"schema": _core.PATHS_SCHEMA, "provenance": provenance, "config": _plain(config),
            "paths": _plain(list(entries))}


def _first_non_finite(value, where):
    """The path ("paths[0].waypoints[1][0]") and text of the first NaN or infinity, or None."""
    if isinstance(value, float) and not math.isfinite(value):
        return where, ("NaN" if math.isnan(value) else "Infinity" if value > 0 else "-Infinity")
    items = value.items() if isinstance(value, dict) else enumerate(value) if isinstance(value, (list, tuple)) else ()
    for k, v in items:
        found = _first_non_finite(v, f"{where}.{k}" if isinstance(value, dict) else f"{where}[{k}]")
        if found:
            return found
    return None


def _check_finite(doc):
    # JSON has no NaN or Infinity (json.dump would write them anyway, and bench_all score refuses them).
    for key in ("config", "paths", "provenance"):
        found = _first_non_finite(doc.get(key), key)
        if found:
            raise ValueError(f"{found[0]}: {found[1]} is not a number; JSON has no NaN or Infinity, "
                             "and bench_all score refuses it (coordinates must be finite, in [0, D])")


def write_paths(file, entries, preset=None, env=None, closed_tour=False, provenance=None):
    """Writes the paths file atomically (temporary file, then rename), after the very checks
    `bench_all score` makes (ValueError naming the entry and field): what is written is scored."""
    doc = paths_document(entries, preset, env, closed_tour, provenance)
    _check_finite(doc)
    _core.check_paths(doc)
    folder = os.path.dirname(os.path.abspath(file))
    fd, tmp = tempfile.mkstemp(prefix=".paths.", dir=folder)
    umask = os.umask(0)  # mkstemp makes 0600; outputs get 0666 minus the umask, like every other file
    os.umask(umask)
    try:
        os.fchmod(fd, 0o666 & ~umask)
        with os.fdopen(fd, "w") as f:
            json.dump(doc, f, allow_nan=False)  # _check_finite has named the culprit already
            f.write("\n")
        os.replace(tmp, file)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    return file


def score(entries, preset=None, env=None, closed_tour=False, record_paths=False, provenance=None):
    """`bench_all score` in process: the uavvlc.bench/1 document of these entries."""
    return _core.score_paths(paths_document(entries, preset, env, closed_tour, provenance), record_paths)
