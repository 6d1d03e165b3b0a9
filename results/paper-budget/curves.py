#!/usr/bin/python3
"""Learning curves of td3 runs in bench_all documents, in blocks of episodes.

    curves.py [--block N] [--step-cap S] DOC.json ...
    curves.py --table [--window W [--band B]] DOC.json ...   one markdown row per run, then the mean
        per planner; --window W adds the convergence episode and steps with a W-episode moving
        average and a band of B (default 0.05) of its range (uavvlc.analyze_curve,
        PYTHONPATH=build/python) beside the planner's own (W = episodes / 20, B = 0.05)

Per run: the greedy result of the selected snapshot, the convergence episode and steps (the
planner's rule), the curve summary, then per block of N episodes (default 500): mean return,
mean episode length (slots), share of episodes cut at the slot cap S (default 300, the
planners' step_cap), mean critic loss, mean Q1 over the update batches (q_mean; nan in
documents from before it), the share of greedy evaluations that served every GU and the best of their distances, and the cumulative
environment steps (time slots) at the block's end.
"""
import gzip
import json
import os
import statistics as st
import sys


def load_json(path):
    """A committed document: FILE.json, or FILE.json.gz as the large ones are stored."""
    if not os.path.exists(path) and os.path.exists(path + ".gz"):
        path += ".gz"
    with (gzip.open if path.endswith(".gz") else open)(path, "rt", encoding="utf-8") as f:
        return json.load(f)


STEP_CAP = 300  # the td3 planners' default step_cap; --step-cap N when a sweep changed it


def blocks(info, size):
    c = info["learning_curve"]
    cap = STEP_CAP
    n, steps = len(c["episode_return"]), 0
    for b in range(0, n, size):
        ret, length = c["episode_return"][b:b + size], c["episode_length"][b:b + size]
        loss = c.get("critic_loss", [float("nan")] * n)[b:b + size]
        q = c.get("q_mean", [float("nan")] * n)[b:b + size]
        steps += sum(length)
        ev = [e for e in c["greedy_eval"] if b < e["episode"] <= b + size]
        done = [e["distance_m"] for e in ev if e["complete"]]
        yield (f"  ep {b + 1:5d}-{b + len(ret):5d}: return {st.mean(ret):7.3f}  length {st.mean(length):6.1f}  "
               f"capped {sum(1 for x in length if x >= cap) / len(length):4.2f}  critic {st.mean(loss):9.4g}  Q {st.mean(q):7.3f}  "
               f"greedy served-all {len(done) / max(1, len(ev)):4.2f}  best {min(done) if done else float('nan'):6.1f} m  "
               f"steps {steps}")


COLUMNS = ["planner", "I", "seed", "served", "distance (m)", "convergence episode", "convergence steps",
           "peak episode", "final_drop", "last-quarter cv", "train (s)"]


def row(r, window, band=0.05):
    info, cv = r["info"], r["info"]["curve"]
    out = [r["planner"], r["gu_count"], r["seed"], f"{r['served_count']}/{r['gu_count']}", r["distance_m"],
           info["convergence_episode"], info["convergence_steps"], cv["peak_episode"], cv["final_drop"],
           cv["last_quarter_cv"], info["train_time_s"]]
    if window:
        import uavvlc  # the planners' rule with another window, bound from C++
        lc = info["learning_curve"]
        c = uavvlc.analyze_curve(lc["episode_return"], lc["episode_length"], window, band)
        out[7:7] = [c["convergence_episode"], c["convergence_steps"]]
    return out


def fmt(v):
    return f"{v:.3g}" if isinstance(v, float) and abs(v) < 10 else f"{v:.1f}" if isinstance(v, float) else str(v)


def table(paths, window, band):
    """One row per td3 run, then per planner the mean of each numeric column (distance over runs
    that served every GU)."""
    runs = [r for p in paths for r in load_json(p)["runs"] if "learning_curve" in r.get("info", {})]
    runs.sort(key=lambda r: (r["planner"], r["gu_count"], r["seed"]))
    tag = f"w={window}, band {band:g}"
    columns = COLUMNS[:7] + ([f"convergence episode ({tag})", f"steps ({tag})"] if window else []) + COLUMNS[7:]
    print("| " + " | ".join(columns) + " |")
    print("|" + "---|" * len(columns))
    for r in runs:
        print("| " + " | ".join(fmt(v) for v in row(r, window, band)) + " |")
    for planner in sorted({r["planner"] for r in runs}):
        mine = [r for r in runs if r["planner"] == planner]
        rs = [row(r, window, band) for r in mine]
        served = [x[4] for x, r in zip(rs, mine) if r["served_all"]]
        means = [st.mean(x[k] for x in rs) for k in range(5, len(columns))]
        print(f"| {planner} mean | | {len(rs)} runs | {len(served)} served all | "
              f"{fmt(st.mean(served)) if served else '-'} | " + " | ".join(fmt(float(m)) for m in means) + " |")


def main(argv):
    global STEP_CAP
    size = 500
    if argv[:1] == ["--table"]:
        window, band = 0, 0.05
        if argv[1:2] == ["--window"]:
            window, argv = int(argv[2]), argv[2:]
        if argv[1:2] == ["--band"]:
            band, argv = float(argv[2]), argv[2:]
        table(argv[1:], window, band)
        return 0
    while argv[:1] in (["--block"], ["--step-cap"]):
        if argv[0] == "--block":
            size = int(argv[1])
        else:
            STEP_CAP = int(argv[1])
        argv = argv[2:]
    for path in argv:
        doc = load_json(path)
        for r in doc["runs"]:
            info = r.get("info", {})
            if "learning_curve" not in info:
                continue
            print(f"== {path}: {r['planner']} I={r['gu_count']} seed={r['seed']} episodes={info['episodes_run']} "
                  f"distance={r['distance_m']:.1f} m served_all={r['served_all']} selected_episode={info['selected_episode']} "
                  f"train_time={info['train_time_s']:.0f} s")
            cv = info["curve"]
            print(f"  convergence: episode {info['convergence_episode']}, steps {info['convergence_steps']}; "
                  f"peak MA {cv['peak_ma']:.3f} at episode {cv['peak_episode']}, final MA {cv['final_ma']:.3f}, "
                  f"final_drop {cv['final_drop']:.2f}, last-quarter cv {cv['last_quarter_cv']:.3f}")
            for line in blocks(info, size):
                print(line)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
