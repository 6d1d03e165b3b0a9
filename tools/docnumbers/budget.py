"""docs/paper-budget.md sections 2 and 6: td3 against the baselines at 300 episodes
(results/main.json) and at 8000 episodes (results/paper-budget/fig3.json.gz), paired per seed
with the interval of docs/statistics.md."""
from docnumbers.stats import paired, runs_by_seed, served_mean_std

BASES = ["aco-rrt", "aco-rrt-raw", "cetsp"]


def _cell(doc, p, g):
    m, sd, served, n = served_mean_std(doc, p, g)
    return f"{m:.1f} ± {sd:.1f} ({served}/{n})"


def _claim(doc, gus, tag):
    held = [f"{b} at I = {g}" for g in gus for b in ("aco-rrt", "aco-rrt-raw")
            if paired(doc, "td3", doc, b, g).n >= 2 and paired(doc, "td3", doc, b, g).hi <= -0.223]
    if held:
        return f"At {tag} the interval lies wholly at or below -22.3% only against " + ", ".join(held) + "."
    return (f"At {tag} no interval lies wholly at or below -22.3%, against either baseline: the data do not "
            "support the claim.")


def budget_300(docs):
    m = docs["main"]
    gus = m["config"]["sweep"]["gu_counts"]
    out = ["Distance [m], mean ± std over the seeds that served every GU (served/seeds); comparisons paired",
           "per seed (mean, 95% interval, n; negative: the first flies shorter):", "",
           "| I | td3 (300 ep.) | aco-rrt | aco-rrt-raw | cetsp | aco-rrt-raw vs aco-rrt | td3 vs aco-rrt | td3 vs aco-rrt-raw | td3 vs cetsp |",
           "|---|---|---|---|---|---|---|---|---|"]
    for g in gus:
        cells = [_cell(m, p, g) for p in ["td3"] + BASES]
        diffs = [paired(m, "aco-rrt-raw", m, "aco-rrt", g).text()] + [paired(m, "td3", m, b, g).text() for b in BASES]
        out.append(f"| {g} | " + " | ".join(cells + diffs) + " |")
    raw = [paired(m, "aco-rrt-raw", m, "aco-rrt", g).mean for g in gus]
    out += ["", f"Raw RRT legs make ACO-RRT {100 * min(raw):.1f}-{100 * max(raw):.1f}% longer (paired means per I). "
            + _claim(m, gus, "300 episodes")]
    return "\n".join(out)


def budget_8000(docs):
    f3, m = docs["fig3"], docs["main"]
    gus = f3["config"]["sweep"]["gu_counts"]
    out = ["| I | seed | td3, 8000 ep | td3, 300 ep (`results/main.json`) | aco-rrt | aco-rrt-raw | cetsp | td3 vs aco-rrt | vs aco-rrt-raw | vs cetsp | 8000 vs 300 ep |",
           "|---|---|---|---|---|---|---|---|---|---|---|"]
    for g in gus:
        t8, t3 = runs_by_seed(f3, "td3", g), runs_by_seed(m, "td3", g)
        base = {b: runs_by_seed(f3, b, g) for b in BASES}
        for s in sorted(t8):
            d = t8[s]["distance_m"]
            pct = [f"{100 * (d / base[b][s]['distance_m'] - 1):+.1f}" for b in BASES]
            out.append(f"| {g} | {s} | {d:.1f} | {t3[s]['distance_m']:.1f} | " +
                       " | ".join(f"{base[b][s]['distance_m']:.1f}" for b in BASES) + " | " + " | ".join(pct) +
                       f" | {100 * (d / t3[s]['distance_m'] - 1):+.1f} |")
    served = sum(r["served_all"] for r in f3["runs"] if r["planner"] == "td3")
    n = sum(1 for r in f3["runs"] if r["planner"] == "td3")
    rows = [f"- td3 against {b}: " + "; ".join(f"I = {g}: {paired(f3, 'td3', f3, b, g).text()}" for g in gus)
            for b in BASES]
    rows.append("- td3 at 8000 against td3 at 300 episodes: " +
                "; ".join(f"I = {g}: {paired(f3, 'td3', m, 'td3', g).text()}" for g in gus))
    return "\n".join([f"td3 serves every GU in {served} of {n} runs. Per seed, distance in m and td3's difference "
                      "in %:", ""] + out + ["", "Paired per seed (mean, 95% interval, n):", ""] + rows +
                     ["", _claim(f3, gus, "8000 episodes")])
