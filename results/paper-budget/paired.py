#!/usr/bin/python3
"""td3 variants trained at 8000 episodes against Fig. 3's runs on the same scenarios.

    /usr/bin/python3 results/paper-budget/paired.py VARIANT.json [VARIANT.json ...]

Reads the td3 runs of the given bench_all documents (one setting, any I and seeds, e.g. the
shards of one `--set planners.td3.gamma=0.95` sweep) and pairs each with fig3.json's runs on
the same (I, seed): td3 with the defaults, aco-rrt, aco-rrt-raw and cetsp. Prints one row per
scenario (distances in m, differences in %), then per I the means of the paired differences
over the scenarios where the variant served every GU. Only the variant's planner parameters
that differ from fig3.json's td3 are named in the header."""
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

here = os.path.dirname(os.path.abspath(__file__))
BASELINES = ["aco-rrt", "aco-rrt-raw", "cetsp"]


def runs(doc, planner):
    return {(r["gu_count"], r["seed"]): r for r in doc["runs"] if r["planner"] == planner}


def changed_parameters(variant_cfg, base_cfg):
    v, b = variant_cfg["planners"]["td3"], base_cfg["planners"]["td3"]
    return {k: v[k] for k in sorted(v) if k in b and v[k] != b[k]}


def pct(a, b):
    return 100.0 * (a - b) / b


def row(key, r, base):
    info = r["info"]
    curve, final = info.get("curve", {}), info.get("final_policy", {})
    d = r["distance_m"]
    cells = [f"{d:.1f}" + ("" if r["served_all"] else f" ({r['served_count']} served)"),
             f"{base['td3'][key]['distance_m']:.1f}"]
    cells += [f"{base[p][key]['distance_m']:.1f}" for p in BASELINES]
    cells += [f"{pct(d, base[p][key]['distance_m']):+.1f}" for p in ["td3"] + BASELINES]
    cells += [f"{curve.get('final_drop', float('nan')):.2f}", f"{curve.get('last_quarter_cv', float('nan')):.3f}",
              f"{final.get('distance_m', float('nan')):.1f}, {final.get('served', '-')}",
              str(info.get("selected_episode", "-")), f"{info.get('train_time_s', float('nan')):.0f}"]
    return f"| {key[0]} | {key[1]} | " + " | ".join(cells) + " |"


def main(paths):
    fig3 = load_json(os.path.join(here, "fig3.json"))
    base = {p: runs(fig3, p) for p in ["td3"] + BASELINES}
    variant, changed = {}, {}
    for path in paths:
        doc = load_json(path)
        variant.update(runs(doc, "td3"))
        changed.update(changed_parameters(doc["config"], fig3["config"]))
    print("variant: " + ", ".join(f"{k} = {v}" for k, v in changed.items()))
    print()
    print("| I | seed | variant | td3, defaults | aco-rrt | aco-rrt-raw | cetsp | vs td3 | vs aco-rrt | vs aco-rrt-raw "
          "| vs cetsp | final_drop | last-quarter cv | final policy (m, served) | selected episode | train s |")
    print("|---" * 16 + "|")
    keys = sorted(k for k in variant if k in base["td3"])
    for key in keys:
        print(row(key, variant[key], base))
    print()
    for I in sorted({k[0] for k in keys}):
        ok = [k for k in keys if k[0] == I and variant[k]["served_all"]]
        means = [st.mean(pct(variant[k]["distance_m"], base[p][k]["distance_m"]) for k in ok) if ok else float("nan")
                 for p in ["td3"] + BASELINES]
        print(f"I = {I}: {len(ok)} of {sum(k[0] == I for k in keys)} served every GU; mean difference vs td3 "
              f"{means[0]:+.1f}%, vs aco-rrt {means[1]:+.1f}%, vs aco-rrt-raw {means[2]:+.1f}%, vs cetsp {means[3]:+.1f}%")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit("usage: paired.py VARIANT.json [VARIANT.json ...]")
    main(sys.argv[1:])
