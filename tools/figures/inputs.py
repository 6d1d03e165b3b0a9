"""The bench documents plot_figures.py reads: validation (exit 2 naming the file and field), the
merge of several documents, and the per-cell statistics the figures and tables share."""
import gzip
import json
import math

SCHEMA = "uavvlc.bench/1"
LEARNING_PLANNERS = ["td3-plain", "td3", "td3-large"]  # Fig. 2(c): original, suitable, large reward
PLANNER_ORDER = ["scan", "greedy-rrt", "greedy-rrt-raw", "aco-rrt", "aco-rrt-raw", "aco-route", "cetsp", "td3-plain", "td3",
                 "td3-large", "td3-paper", "td3-route"]
TRAJ_PREFERENCE = ["td3", "aco-rrt", "greedy-rrt", "cetsp", "scan"]
RETURN_KEYS = ["return", "episode_return", "returns", "reward"]


class InputError(Exception):
    pass


def is_num(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def is_points(x):
    return isinstance(x, list) and all(isinstance(p, list) and len(p) == 2 and all(map(is_num, p)) for p in x)


RUN_FIELDS = {"planner": (lambda v: isinstance(v, str) and v, "a planner name"),
              "gu_count": (lambda v: isinstance(v, int) and not isinstance(v, bool) and v > 0, "an integer >= 1"),
              "altitude_m": (lambda v: is_num(v) and v > 0, "a number > 0"),
              "seed": (lambda v: isinstance(v, int) and not isinstance(v, bool), "an integer"),
              "served_all": (lambda v: isinstance(v, bool), "true or false"),
              "distance_m": (lambda v: is_num(v) and v >= 0, "a number >= 0")}
OPTIONAL_RUN_FIELDS = {"flown_path": (is_points, "a list of [x, y]"),
                       "lower_bound_m": (lambda v: v is None or is_num(v), "a number or null"),
                       "gap": (lambda v: v is None or is_num(v), "a number or null"),
                       "order_excess": (lambda v: v is None or is_num(v), "a number or null"),
                       "routing_excess": (lambda v: v is None or is_num(v), "a number or null"),
                       "info": (lambda v: isinstance(v, dict), "an object"),
                       "scenario": (lambda v: isinstance(v, dict) and is_points(v.get("gus")),
                                    "an object with gus = list of [x, y]")}


def load(path):
    """Parses and validates one bench JSON; InputError names the file and the field."""
    try:
        # FILE.json.gz: the large committed documents are stored compressed (results/README.md).
        with (gzip.open if path.endswith(".gz") else open)(path, "rt", encoding="utf-8") as f:
            doc = json.load(f)
    except OSError as e:
        raise InputError(f"{path}: cannot be read: {e.strerror or e}")
    except (json.JSONDecodeError, UnicodeDecodeError, EOFError) as e:
        raise InputError(f"{path}: malformed JSON: {e}")
    if not isinstance(doc, dict):
        raise InputError(f"{path}: must be a JSON object (a bench_all output), got {type(doc).__name__}")
    if doc.get("schema") != SCHEMA:
        raise InputError(f"{path}: schema is {json.dumps(doc.get('schema'))}, expected \"{SCHEMA}\"")
    for key in ("config", "derived"):
        if not isinstance(doc.get(key), dict):
            raise InputError(f"{path}: `{key}` must be an object")
    if not is_num(doc["derived"].get("h_opt_m")):
        raise InputError(f"{path}: derived.h_opt_m must be a number")
    if not isinstance(doc.get("runs"), list) or not doc["runs"]:
        raise InputError(f"{path}: `runs` must be a non-empty list")
    for k, run in enumerate(doc["runs"]):
        if not isinstance(run, dict):
            raise InputError(f"{path}: runs[{k}] must be an object")
        for field, (ok, what) in RUN_FIELDS.items():
            if field not in run:
                raise InputError(f"{path}: runs[{k}].{field} is missing")
            if not ok(run[field]):
                raise InputError(f"{path}: runs[{k}].{field} = {json.dumps(run[field])[:60]} must be {what}")
        for field, (ok, what) in OPTIONAL_RUN_FIELDS.items():
            if field in run and not ok(run[field]):
                raise InputError(f"{path}: runs[{k}].{field} must be {what}")
    return doc


def merge(paths):
    docs = [load(p) for p in paths]
    ref = docs[0]
    for p, d in zip(paths[1:], docs[1:]):
        for key, a, b in (("config.env", ref["config"].get("env"), d["config"].get("env")),
                          ("derived.h_opt_m", ref["derived"]["h_opt_m"], d["derived"]["h_opt_m"])):
            if a != b:
                raise InputError(f"{p}: {key} differs from {paths[0]}; runs of different environments "
                                 "cannot share a figure")
        # A closed tour also flies back to the start: its distances are not comparable with open paths.
        tour = [bool(x["config"].get("closed_tour", False)) for x in (ref, d)]
        if tour[0] != tour[1]:
            kind = {True: "a closed tour", False: "an open path"}
            raise InputError(f"{p}: config.closed_tour is {str(tour[1]).lower()} ({kind[tour[1]]}) but "
                             f"{str(tour[0]).lower()} in {paths[0]} ({kind[tour[0]]}); closed-tour and open-path "
                             "documents cannot share a figure: plot them separately")
    runs, seen = [], set()
    for p, d in zip(paths, docs):
        for r in d["runs"]:
            key = (r["planner"], r["gu_count"], round(r["altitude_m"], 6), r["seed"])
            if key in seen:
                continue
            seen.add(key)
            runs.append(dict(r, _file=p))
    return runs, ref["derived"], docs


def mean_std(xs):
    if not xs:
        return None, None
    m = sum(xs) / len(xs)
    s = math.sqrt(sum((x - m) ** 2 for x in xs) / (len(xs) - 1)) if len(xs) > 1 else 0.0
    return m, s


def order(planners):
    planners = set(planners)
    return [p for p in PLANNER_ORDER if p in planners] + sorted(planners - set(PLANNER_ORDER))


def cell_stats(runs):
    """Per (planner, I, altitude): distances of runs that served all, counts, gap, lower bound."""
    cells = {}
    for r in runs:
        c = cells.setdefault((r["planner"], r["gu_count"], round(r["altitude_m"], 6)),
                             {"d": [], "n": 0, "gap": [], "lb": {}, "time": [], "split": []})
        c["n"] += 1
        if r["served_all"]:
            c["d"].append(r["distance_m"])
        if is_num(r.get("gap")):
            c["gap"].append(r["gap"])
        if is_num(r.get("lower_bound_m")):
            c["lb"][r["seed"]] = r["lower_bound_m"]
        if is_num(r.get("order_excess")) and is_num(r.get("routing_excess")):
            o = r["order_excess"]
            c["split"].append((o, r["routing_excess"] * (1 + o)))  # both parts over the best known
        if is_num(r.get("plan_time_s")):
            c["time"].append(r["plan_time_s"])
    for c in cells.values():
        c["mean"], c["std"] = mean_std(c["d"])
    return cells
