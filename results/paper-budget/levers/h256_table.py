#!/usr/bin/python3
"""The 256x256 lever on 10 seeds at 300 episodes: td3 with hidden = 256,256 against the default
td3 (64x64), aco-rrt, aco-rrt-raw and cetsp on the same scenarios, paired by (I, seed).

    /usr/bin/python3 results/paper-budget/levers/h256_table.py

Reads (paths relative to this file): hidden256.json (seeds 1..3), hidden256_s10/sK.json
(256x256 td3 and the baselines at seed K = 4..10: `--seeds 10 --shard K/10` runs seed K),
../../main.json (the baselines at seeds 1..3), the default td3 from
../../td3_torch/td3_cpp_e300.json (I = 10, 30, seeds 1..5), td3_cpp_e300_I20_s10.json (I = 20,
seeds 1..10) and hidden256_s10/td3_64_sK.json (I = 10, 30, seed K = 6..10). Differences are means over seeds of the per-seed relative difference, over
the seeds where both sides served every GU."""
import glob
import gzip
import json
import os
import statistics
import sys


def load_json(path):
    """A committed document: FILE.json, or FILE.json.gz as the large ones are stored."""
    if not os.path.exists(path) and os.path.exists(path + ".gz"):
        path += ".gz"
    with (gzip.open if path.endswith(".gz") else open)(path, "rt", encoding="utf-8") as f:
        return json.load(f)

HERE = os.path.dirname(os.path.abspath(__file__))


def runs(path):
    out = {}
    for r in load_json(os.path.join(HERE, path))["runs"]:
        out[(r["planner"], r["gu_count"], r["seed"])] = r
    return out


def main():
    big, base = {}, {}
    for k, r in runs("hidden256.json").items():
        big[k[1:]] = r
    for k, r in runs("../../main.json").items():
        if k[0] in ("aco-rrt", "aco-rrt-raw", "cetsp"):
            base[k] = r
    for f in sorted(glob.glob(os.path.join(HERE, "hidden256_s10", "s*.json.gz"))):
        for k, r in runs(f).items():
            if k[0] == "td3":
                big[k[1:]] = r
            else:
                base[k] = r
    small = {}
    for f in ["../../td3_torch/td3_cpp_e300.json", "../../td3_torch/td3_cpp_e300_I20_s10.json"] + sorted(
            glob.glob(os.path.join(HERE, "hidden256_s10", "td3_64_s*.json.gz"))):
        for k, r in runs(f).items():
            if k[0] == "td3":
                small[k[1:]] = r
    print("| I | seeds | 256x256 served all | 64x64 served all | 256 vs 64 | 256 vs aco-rrt | 64 vs aco-rrt | 256 vs aco-rrt-raw | 256 vs cetsp | 256 shorter than aco-rrt |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for I in sorted({k[0] for k in big}):
        seeds = sorted(s for (i, s) in big if i == I)
        def rel(a, b):
            pairs = [(a[s]["distance_m"], b[s]["distance_m"]) for s in seeds
                     if s in a and s in b and a[s]["served_all"] and b[s]["served_all"]]
            return (100 * statistics.mean(x / y - 1 for x, y in pairs), len(pairs)) if pairs else (float("nan"), 0)
        B = {s: big[(I, s)] for s in seeds}
        S = {s: small[(I, s)] for s in seeds if (I, s) in small}
        P = {p: {s: base[(p, I, s)] for s in seeds if (p, I, s) in base} for p in ("aco-rrt", "aco-rrt-raw", "cetsp")}
        fmt = lambda t: "%+.1f%% (%d)" % t
        wins = sum(1 for s in seeds if B[s]["served_all"] and s in P["aco-rrt"] and B[s]["distance_m"] < P["aco-rrt"][s]["distance_m"])
        print("| %d | %d | %d/%d | %d/%d | %s | %s | %s | %s | %s | %d of %d |" % (
            I, len(seeds), sum(B[s]["served_all"] for s in seeds), len(seeds), sum(S[s]["served_all"] for s in S), len(S),
            fmt(rel(B, S)), fmt(rel(B, P["aco-rrt"])), fmt(rel(S, P["aco-rrt"])), fmt(rel(B, P["aco-rrt-raw"])),
            fmt(rel(B, P["cetsp"])), wins, len(seeds)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
