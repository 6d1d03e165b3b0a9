"""The verdicts of README.md and docs/paper.md, from the committed JSON. Every comparison is the
paired per-seed relative difference with its 95% interval and n (docs/statistics.md)."""
import statistics

from docnumbers import learning
from docnumbers.stats import Paired, paired, runs_by_seed, served_mean_std
from docnumbers.tables import summary_row


def means(doc, planner):
    return {g: summary_row(doc, planner, g)["distance_mean_m"] for g in doc["config"]["sweep"]["gu_counts"]}


def linear_fit(xs, ys):
    """Least-squares slope and R^2."""
    mx, my = statistics.fmean(xs), statistics.fmean(ys)
    sxy = sum((x - mx) * (y - my) for x, y in zip(xs, ys))
    sxx = sum((x - mx) ** 2 for x in xs)
    slope = sxy / sxx
    ss_res = sum((y - my - slope * (x - mx)) ** 2 for x, y in zip(xs, ys))
    return slope, 1 - ss_res / sum((y - my) ** 2 for y in ys)


def per_i(doc, a, b, gus, doc_b=None):
    """"I = 10: -1.5% [-18.7%, +15.7%], n = 3; I = 15: ..." for A against B."""
    return "; ".join(f"I = {g}: {paired(doc, a, doc_b or doc, b, g).text()}" for g in gus)


def scan_flat(docs):
    m = means(docs["main"], "scan")
    lo, hi = min(m.values()), max(m.values())
    return lo, hi, (hi - lo) / statistics.fmean(m.values())


def greedy_linear(docs):
    m = means(docs["main"], "greedy-rrt")
    slope, r2 = linear_fit(list(m), list(m.values()))
    return m, slope, r2


def torch_pairs(docs):
    """td3-torch against td3 over every (I, seed) of the committed 300-episode comparison."""
    cpp = {}
    for d in docs["torch_cpp"]:  # a later document's cell replaces an earlier's (td3_torch.py compare)
        cpp.update({(r["gu_count"], r["seed"]): r for r in d["runs"] if r["planner"] == "td3"})
    torch = {(r["gu_count"], r["seed"]): r for r in docs["torch"]["runs"] if r["planner"] == "td3-torch"}
    both = [k for k in sorted(torch) if k in cpp and torch[k]["served_all"] and cpp[k]["served_all"]]
    diffs = [torch[k]["distance_m"] / cpp[k]["distance_m"] - 1 for k in both]
    served = (sum(r["served_all"] for k, r in cpp.items() if k in torch), sum(r["served_all"] for r in torch.values()))
    return Paired(diffs), served, len(torch)


def claim_22(m, f3):
    """Whether any paired interval lies wholly at or below -22.3% (the paper's "at least 22.3% shorter")."""
    cells = [(doc, b, g, tag) for doc, gus, tag in ((m, m["config"]["sweep"]["gu_counts"], "300"), (f3, [10, 20, 30], "8000"))
             for g in gus for b in ("aco-rrt", "aco-rrt-raw")]
    held = [f"{b}, I = {g}, {tag} episodes" for doc, b, g, tag in cells
            if paired(doc, "td3", doc, b, g).n >= 2 and paired(doc, "td3", doc, b, g).hi <= -0.223]
    if not held:
        return ("No interval lies wholly at or below -22.3%: the data do not support the claim at either budget, "
                "against either baseline.")
    return "The interval lies wholly at or below -22.3% only for " + "; ".join(held) + "."


def readme_verdicts(docs):
    m, f3 = docs["main"], docs["fig3"]
    lo, hi, spread = scan_flat(docs)
    gm, slope, r2 = greedy_linear(docs)
    t, (served_cpp, served_torch), cells = torch_pairs(docs)
    shorter = sum(d < 0 for d in t.diffs)
    cetsp = [paired(m, "cetsp", m, "aco-rrt", g).mean for g in m["config"]["sweep"]["gu_counts"]]
    gus = m["config"]["sweep"]["gu_counts"]
    td3_served = sum(r["served_all"] for r in m["runs"] if r["planner"] == "td3")
    td3_n = sum(1 for r in m["runs"] if r["planner"] == "td3")
    vs_greedy = [paired(m, "aco-rrt", m, "greedy-rrt", g) for g in gus]
    aco_avg = sum(p.mean < 0 for p in vs_greedy)
    aco_sure = sum(p.hi < 0 for p in vs_greedy)
    vs_scan = [paired(m, "aco-rrt", m, "scan", g) for g in gus]
    aco_scan = (f"{100 * min(p.mean for p in vs_scan):+.1f}% to {100 * max(p.mean for p in vs_scan):+.1f}%, every "
                f"interval below 0" if all(p.hi < 0 for p in vs_scan) else "not at every I")
    return f"""Differences are the paired per-seed relative difference, mean with its 95% interval and the
number n of seeds on which both planners served every GU ([docs/statistics.md](docs/statistics.md));
negative means the first planner flies shorter.

- **Reproduced:** SCAN is flat in I (cell means {lo:.1f}-{hi:.1f} m, spread {100 * spread:.1f}% of their mean);
  GREEDY-RRT grows about linearly ({slope:.1f} m per GU, R^2 = {r2:.2f}, over the cell means).
- **Partly:** ACO-RRT beats the paper's other baselines: SCAN clearly ({aco_scan}), GREEDY-RRT
  on average at {aco_avg} of {len(gus)} I but with an interval that excludes 0 at {aco_sure} of them
  ({per_i(m, "aco-rrt", "greedy-rrt", gus)}).
- **Fig. 2(c) ordering:** {learning.fig2c_verdict(docs)}
- **Partly:** distance vs altitude is lowest around h*, but as a plateau from 10 to about 16 m,
  not a sharp minimum (Fig. 2(a), [docs/paper.md](docs/paper.md)).
- **Not reproduced:** TD3-TDCTM at least 22.3% shorter than ACO-RRT. As printed (`td3-paper`) it
  serves every GU in no run. `td3` (our deviations, 300 episodes) serves every GU in {td3_served} of {td3_n}
  runs; against aco-rrt: {per_i(m, "td3", "aco-rrt", gus)}. Against aco-rrt with raw RRT legs
  (`aco-rrt-raw`): {per_i(m, "td3", "aco-rrt-raw", gus)}. At the paper's 8000 episodes
  (`results/paper-budget/fig3.json.gz`), against aco-rrt: {per_i(f3, "td3", "aco-rrt", [10, 20, 30])}; against
  aco-rrt-raw: {per_i(f3, "td3", "aco-rrt-raw", [10, 20, 30])}. {claim_22(m, f3)}
  Details: [docs/paper-budget.md](docs/paper-budget.md). Variants (discount 0.95, the TD3 authors' 256x256
  networks): [docs/td3.md](docs/td3.md).
- A PyTorch TD3 of the TD3 authors' design (`tools/td3_torch.py`) on the same simulator, 300
  episodes, I = 10, 20, 30, {cells} trainings: both serve every GU in {served_cpp} and {served_torch} of {cells}; PyTorch's
  paths against ours: {t.text()}, shorter in {shorter} of {t.n} pairs. The interval allows PyTorch's
  paths to be from {-100 * t.lo:.1f}% shorter to {100 * t.hi:.1f}% longer than ours: {"the two are not shown to differ, nor shown to be equal" if t.lo < 0 < t.hi else "they differ"}
  ([results/td3_torch/](results/td3_torch/README.md)).
- The reference `cetsp` planner is {-100 * max(cetsp):.1f}-{-100 * min(cetsp):.1f}% shorter than ACO-RRT (paired means
  per I), and every run carries its gap to a certified lower bound ([docs/cetsp.md](docs/cetsp.md))."""


def altitude_rows(docs):
    """Best sweep altitude per planner x I, and h = 13 m against 25 m (paired), from altitude.json."""
    a = docs["altitude"]
    alts = a["config"]["sweep"]["altitudes_m"]
    best, vs25 = {}, {}
    for p in a["config"]["sweep"]["planners"]:
        for g in a["config"]["sweep"]["gu_counts"]:
            mean = {h: served_mean_std(a, p, g, h)[0] for h in alts}
            best[(p, g)] = min(mean, key=mean.get)
            r13, r25 = runs_by_seed(a, p, g, 13.0), runs_by_seed(a, p, g, 25.0)
            vs25[(p, g)] = Paired([r13[s]["distance_m"] / r25[s]["distance_m"] - 1 for s in sorted(r13)
                                   if r13[s]["served_all"] and r25[s]["served_all"]])
    return best, vs25


def paper_altitude(docs):
    best, vs25 = altitude_rows(docs)
    low = [k for k, h in best.items() if 10 <= h <= 13]
    other = ", ".join(f"{p} I = {g}: {h:.0f} m" for (p, g), h in best.items() if not 10 <= h <= 13)
    planners = sorted({p for p, _ in vs25}, key=lambda p: ["scan", "greedy-rrt", "aco-rrt"].index(p))
    rel = "; ".join(f"{p} " + ", ".join(f"{vs25[(p, g)].text()} (I = {g})" for q, g in vs25 if q == p)
                    for p in planners)
    return (f"The best sweep altitude is 10-13 m in {len(low)} of {len(best)} planner x I cells"
            f"{' (' + other + ')' if other else ''}.\n\n"
            f"h = 13 m against the worst altitude of the sweep (25 m), paired per seed: {rel}.")


def paper_verdicts(docs):
    """readme_verdicts with its links made relative to docs/."""
    return readme_verdicts(docs).replace("](docs/", "](").replace("](results/", "](../results/")
