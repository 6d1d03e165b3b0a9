#!/usr/bin/python3
"""The 22.3% claim at 300 episodes: td3 (results/main.json) against smoothed and raw RRT
baselines (results/paper-budget/raw_rrt_300.json) on the same scenarios (I, seed 1..3).
Distances: mean ± std over the seeds that served every GU; gains: mean over the seeds where
td3 served every GU of (baseline - td3) / baseline, paired by seed.
    /usr/bin/python3 results/paper-budget/compare_300.py > results/paper-budget/raw_rrt_300.md"""
import gzip
import json
import os
import statistics as st


def load_json(path):
    """A committed document: FILE.json, or FILE.json.gz as the large ones are stored."""
    if not os.path.exists(path) and os.path.exists(path + ".gz"):
        path += ".gz"
    with (gzip.open if path.endswith(".gz") else open)(path, "rt", encoding="utf-8") as f:
        return json.load(f)

here = os.path.dirname(os.path.abspath(__file__))
main = load_json(os.path.join(here, "..", "main.json"))
raw = load_json(os.path.join(here, "raw_rrt_300.json"))


def runs(doc, planner):
    return {(r["gu_count"], r["seed"]): r for r in doc["runs"] if r["planner"] == planner}


P = {"td3": runs(main, "td3"), "cetsp": runs(main, "cetsp")}
for p in ["aco-rrt", "aco-rrt-raw", "greedy-rrt", "greedy-rrt-raw"]:
    P[p] = runs(raw, p)
assert all(abs(runs(main, "aco-rrt")[k]["distance_m"] - P["aco-rrt"][k]["distance_m"]) < 1e-9
           for k in P["aco-rrt"]), "not the scenarios of results/main.json"
cols = ["td3", "aco-rrt", "aco-rrt-raw", "greedy-rrt", "greedy-rrt-raw", "cetsp"]
print("| I | " + " | ".join(c + (" (300 ep.)" if c == "td3" else "") for c in cols)
      + " | aco-rrt-raw / aco-rrt | td3 vs aco-rrt | td3 vs aco-rrt-raw | td3 vs cetsp |")
print("|---" * (len(cols) + 5) + "|")
seeds = sorted({s for _, s in P["td3"]})
for I in sorted({i for i, _ in P["td3"]}):
    def ms(p):
        v = [P[p][(I, s)]["distance_m"] for s in seeds if P[p][(I, s)]["served_all"]]
        return st.mean(v), st.stdev(v) if len(v) > 1 else 0.0, len(v)
    ok = [s for s in seeds if P["td3"][(I, s)]["served_all"]]

    def gain(b):
        return 100 * st.mean([(P[b][(I, s)]["distance_m"] - P["td3"][(I, s)]["distance_m"]) / P[b][(I, s)]["distance_m"]
                              for s in ok])
    cells = ["%.1f ± %.1f (%d/%d)" % (*ms(p), len(seeds)) for p in cols]
    ratio = 100 * (ms("aco-rrt-raw")[0] / ms("aco-rrt")[0] - 1)
    print(f"| {I} | " + " | ".join(cells) + f" | +{ratio:.1f}% | {gain('aco-rrt'):+.1f}% | {gain('aco-rrt-raw'):+.1f}% | "
          f"{gain('cetsp'):+.1f}% |")
