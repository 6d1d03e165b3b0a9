"""The PyTorch peer's record (tools/td3_torch.py): its provenance (library versions, threads, the
BLAS kernel) and `td3_torch.py compare`, the side-by-side statistics of the C++ td3 planner and
td3-torch on the same cells (docs/statistics.md's paired difference)."""
import gzip
import json
import math
import os
import re
import sys

import numpy as np
import torch

import uavvlc
from docnumbers.stats import Paired

PLANNER = "td3-torch"


def blas_kernel():
    """The BLAS torch runs on and the variables that pick its kernel: Debian's OpenBLAS chooses
    its kernel per CPU unless OPENBLAS_CORETYPE forces one, which changes the speed."""
    show = torch.__config__.show()
    info = re.search(r"BLAS_INFO=([^,\s]+)", show)
    cap = re.search(r"CPU capability usage: (\S+)", show)
    try:  # the BLAS shared objects actually loaded (the alternatives link decides which)
        with open("/proc/self/maps") as f:
            libs = sorted({ln.split()[-1] for ln in f if "blas" in ln.lower() and ln.split()[-1].startswith("/")})
    except OSError:
        libs = []
    env = {k: os.environ[k] for k in sorted(os.environ) if k.startswith(("OPENBLAS_", "GOTO", "MKL_", "OMP_"))}
    return {"blas": info.group(1) if info else "unknown", "blas_libraries": [os.path.realpath(x) for x in libs],
            "cpu_capability": cap.group(1) if cap else "unknown", "environment": env}


def provenance(argv, params=None):
    """uavvlc's provenance (commit and build of the bound C++ code) and this trainer's: Python,
    NumPy and PyTorch versions, torch threads, BLAS kernel, the command and resolved parameters."""
    p = uavvlc.provenance("tools/td3_torch.py")
    p["python"] = {"python": sys.version.split()[0], "numpy": np.__version__, "torch": torch.__version__,
                   "torch_threads": torch.get_num_threads(), **blas_kernel()}
    p["run"] = {"argv": list(argv), "td3_params": params}
    return p


def fisher_two_sided(a, n1, b, n2):
    """Fisher's exact test on served-all counts a of n1 vs b of n2 (two-sided p-value)."""
    k, n = a + b, n1 + n2

    def pmf(x):
        return math.comb(n1, x) * math.comb(n2, k - x) / math.comb(n, k)

    p0 = pmf(a)
    return min(1.0, sum(pmf(x) for x in range(max(0, k - n2), min(k, n1) + 1) if pmf(x) <= p0 * (1 + 1e-9)))


def sign_test_two_sided(k, n):
    """Exact two-sided sign test: k of n nonzero paired differences negative, p under p = 1/2."""
    if n == 0:
        return None
    tail = sum(math.comb(n, x) for x in range(0, min(k, n - k) + 1)) / 2.0 ** n
    return min(1.0, 2.0 * tail)


def t_interval(xs):
    """The suite's one comparison statistic (docs/statistics.md): the mean of the paired
    differences with its Student-t 95% interval; None without two pairs."""
    p = Paired(xs)
    return [p.lo, p.hi] if p.n >= 2 else None


def convergence_of(run):
    """Convergence episode and steps of a run by the C++ rule (uavvlc.analyze_curve), recomputed
    from its recorded curve so that documents written by any version compare alike; steps is
    None when the curve has no episode lengths."""
    lc = run["info"]["learning_curve"]
    lengths = lc.get("episode_length", [])
    c = uavvlc.analyze_curve(lc["episode_return"], lengths)
    return c["convergence_episode"], (c["convergence_steps"] if lengths else None)


def mean_or_none(values):
    return float(np.mean(values)) if values and None not in values else None


def compare_group(runs_a, runs_b):
    """td3 (a) vs td3-torch (b) on the same (I, seed) cells."""
    keys = sorted(set(runs_a) & set(runs_b))
    both = [k for k in keys if runs_a[k]["served_all"] and runs_b[k]["served_all"]]
    diffs = [runs_b[k]["distance_m"] - runs_a[k]["distance_m"] for k in both]
    rel = [runs_b[k]["distance_m"] / runs_a[k]["distance_m"] - 1.0 for k in both]
    shorter = sum(d < 0 for d in diffs)
    out = {"cells": len(keys), "both_served_all": len(both), "distance_diff_mean_m": float(np.mean(diffs)) if diffs else None,
           "distance_diff_ci95_m": t_interval(diffs),
           "distance_rel_diff_mean": float(np.mean(rel)) if rel else None, "distance_rel_diff_ci95": t_interval(rel),
           "torch_shorter": shorter, "torch_longer": sum(d > 0 for d in diffs),
           "sign_test_p": sign_test_two_sided(shorter, sum(d != 0 for d in diffs))}
    sa, sb = sum(runs_a[k]["served_all"] for k in keys), sum(runs_b[k]["served_all"] for k in keys)
    out["served_all_fisher_p"] = fisher_two_sided(sa, len(keys), sb, len(keys))
    for name, runs in (("td3", runs_a), ("td3-torch", runs_b)):
        rs = [runs[k] for k in keys]
        dist = [r["distance_m"] for r in rs if r["served_all"]]
        out[name] = {"served_all": sum(r["served_all"] for r in rs),
                     "distance_mean_m": float(np.mean(dist)) if dist else None,
                     "distance_std_m": float(np.std(dist, ddof=1)) if len(dist) > 1 else None,
                     "convergence_episode_mean": mean_or_none([convergence_of(r)[0] for r in rs]),
                     "convergence_steps_mean": mean_or_none([convergence_of(r)[1] for r in rs]),
                     "train_time_mean_s": float(np.mean([r["info"]["train_time_s"] for r in rs]))}
    return out


def open_json(path):
    """A document, plain or gzip-compressed (FILE.json.gz)."""
    return gzip.open(path, "rt", encoding="utf-8") if path.endswith(".gz") else open(path, encoding="utf-8")


def sources_provenance(files):
    """Each compared document's commit and build (None for one older than provenance)."""
    out = {}
    for f in files:
        with open_json(f) as fh:
            p = json.load(fh).get("provenance")
        out[f] = None if p is None else {k: p.get(k) for k in ("commit", "dirty", "build", "paths_provenance")}
    return out


def compare(argv):
    """td3_torch.py compare CPP.json[,CPP2.json...] TORCH.json OUT.json: the side-by-side statistics
    (several C++ documents are joined by (I, seed), a later one's cell replacing an earlier's)."""
    if len(argv) != 3:
        print("usage: td3_torch.py compare CPP_BENCH.json[,MORE.json] TORCH_SCORED.json OUT.json", file=sys.stderr)
        return 2

    def runs_of(files, planner):
        runs = {}
        for f in files:
            with open_json(f) as fh:
                runs.update({(r["gu_count"], r["seed"]): r for r in json.load(fh)["runs"] if r["planner"] == planner})
        return runs
    try:
        a, b = runs_of(argv[0].split(","), "td3"), runs_of([argv[1]], PLANNER)
    except (OSError, ValueError, KeyError) as e:
        print(f"td3_torch compare: error: {e}", file=sys.stderr)
        return 2
    result = {"provenance": provenance(["compare"] + list(argv)), "by_gu_count": {}, "all": compare_group(a, b),
              "sources": argv[:2], "sources_provenance": sources_provenance(argv[0].split(",") + [argv[1]]),
              "difference": "td3-torch minus td3, over cells where both served every GU",
              "ci": "Student-t 95% interval of the mean paired difference (rel: td3-torch / td3 - 1; docs/statistics.md)",
              "sign_test": "exact two-sided sign test of the paired differences",
              "convergence": "uavvlc.analyze_curve (the td3 planner's rule) on each run's recorded episode returns"}
    for g in sorted({k[0] for k in a}):
        result["by_gu_count"][str(g)] = compare_group({k: v for k, v in a.items() if k[0] == g},
                                                      {k: v for k, v in b.items() if k[0] == g})
    tmp = f"{argv[2]}.tmp.{os.getpid()}"  # beside, then a rename: a full disk never leaves half a file
    try:
        with open(tmp, "w") as f:
            json.dump(result, f, indent=1)
            f.write("\n")
        os.replace(tmp, argv[2])
    except OSError as e:
        if os.path.exists(tmp):
            os.unlink(tmp)
        print(f"td3_torch compare: error: cannot write {argv[2]}: {e.strerror}", file=sys.stderr)
        return 2
    print(json.dumps(result, indent=1))
    return 0
