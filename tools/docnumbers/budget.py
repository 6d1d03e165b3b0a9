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


LEVERS = [("`n_step = 3`", "nstep3"), ("`updates_per_step = 2`", "utd2"), ("`nearest_k = 30` (all GUs)", "allgus"),
          ("`hidden = \"256,256\"`", "hidden256"), ("`con_form = clamped`", "con_clamped"), ("`gamma = 0.95`", "gamma0.95")]


def levers_300(docs):
    """docs/td3.md: each lever alone at 300 episodes against the defaults on the same scenarios
    (results/paper-budget/levers/NAME.json.gz against results/td3_torch/td3_cpp_e300.json)."""
    base = docs["torch_cpp"][0]
    out = ["| lever | I = 10 | I = 20 | I = 30 |", "|---|---|---|---|"]
    for label, name in LEVERS:
        doc = docs["levers"][name]
        cells = []
        for g in doc["config"]["sweep"]["gu_counts"]:
            runs = runs_by_seed(doc, "td3", g)
            served = sum(r["served_all"] for r in runs.values())
            missed = [r["served_count"] for _, r in sorted(runs.items()) if not r["served_all"]]
            cell = f"{served}/{len(runs)}" + (f" ({', '.join(map(str, missed))} of {g})" if missed else "")
            p = paired(doc, "td3", base, "td3", g)
            cells.append(cell + (f", {p.text()}" if p.n else ""))
        out.append(f"| {label} | " + " | ".join(cells) + " |")
    return "\n".join(["Served all (served counts of the others), and the lever against the defaults paired per seed",
                      "(mean, 95% interval, n):", ""] + out)


def _by_key(docs_list, keep):
    out = {}
    for d in docs_list:
        for r in d["runs"]:
            if keep(r["planner"]):
                out[(r["planner"], r["gu_count"], r["seed"])] = r
    return out


def _pair(a, b, seeds):
    from docnumbers.stats import Paired
    return Paired([a[s]["distance_m"] / b[s]["distance_m"] - 1 for s in seeds
                   if s in a and s in b and a[s]["served_all"] and b[s]["served_all"]])


def h256_10_seeds(docs):
    """docs/td3.md: the 256x256 network on 10 seeds against the default 64x64 and the baselines, the
    documents results/paper-budget/levers/h256_table.py reads."""
    lv = docs["h256"]
    big = {k[1:]: r for k, r in _by_key([lv["hidden256"]] + lv["s"], lambda p: p == "td3").items()}
    base = _by_key([docs["main"]] + lv["s"], lambda p: p in ("aco-rrt", "aco-rrt-raw"))
    small = {k[1:]: r for k, r in _by_key(docs["torch_cpp"] + lv["td3_64"], lambda p: p == "td3").items()}
    out = ["| I | served all, 256x256 / 64x64 | 256x256 vs 64x64 | 256x256 vs aco-rrt | 64x64 vs aco-rrt | 256x256 vs aco-rrt-raw |",
           "|---|---|---|---|---|---|"]
    for g in sorted({k[0] for k in big}):
        seeds = sorted(s for i, s in big if i == g)
        B = {s: big[(g, s)] for s in seeds}
        S = {s: small[(g, s)] for s in seeds if (g, s) in small}
        A = {s: base[("aco-rrt", g, s)] for s in seeds if ("aco-rrt", g, s) in base}
        R = {s: base[("aco-rrt-raw", g, s)] for s in seeds if ("aco-rrt-raw", g, s) in base}
        out.append(f"| {g} | {sum(r['served_all'] for r in B.values())}/{len(B)}, "
                   f"{sum(r['served_all'] for r in S.values())}/{len(S)} | {_pair(B, S, seeds).text()} | "
                   f"{_pair(B, A, seeds).text()} | {_pair(S, A, seeds).text()} | {_pair(B, R, seeds).text()} |")
    return "\n".join(out)
