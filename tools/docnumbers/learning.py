"""Fig. 2(c) numbers: convergence per seed of the three reward designs (I = 10), at 300 episodes
(results/main.json + learning.json, the planner's own rule as recorded) and at 8000 episodes
(results/paper-budget/fig2c.json.gz: 90% of the rise of the 50-episode mean, uavvlc.analyze_curve)."""
DESIGNS = ["td3", "td3-plain", "td3-large"]


def curve_runs(docs_list, gu_count=10):
    out = {}
    for d in docs_list:
        for r in d["runs"]:
            if r["planner"] in DESIGNS and r["gu_count"] == gu_count and "learning_curve" in r.get("info", {}):
                out[(r["planner"], r["seed"])] = r
    return out


def rise90(run):
    """(episode, slots) at which the 50-episode mean has made 90% of its rise (paper-budget.md section 3)."""
    import uavvlc  # the planners' rule, bound from C++ (needs PYTHONPATH=build/python)
    lc = run["info"]["learning_curve"]
    c = uavvlc.analyze_curve(lc["episode_return"], lc["episode_length"], 50, 0.1)
    return c["convergence_episode"], c["convergence_steps"]


def order_text(before, after):
    if not after:
        return "td3 converges before td3-plain on every seed"
    return f"td3 converges before td3-plain on {seed_word(before)}, after it on {seed_word(after)}"


def ordering(per_seed):
    """Seeds on which td3 converges before td3-plain, and those on which it does not."""
    before = [s for s, v in sorted(per_seed.items()) if v["td3"] < v["td3-plain"]]
    after = [s for s, v in sorted(per_seed.items()) if v["td3"] >= v["td3-plain"]]
    return before, after


def summary(a3, a8):
    """The verdict: the paper's ordering on average, and on which seeds it reverses."""
    if not a3 and not a8:
        return "The paper's ordering (pheromone reward before the original) holds on every seed at both budgets."
    parts = [f"{seed_word(a)} at {b} episodes" for a, b in ((a3, 300), (a8, 8000)) if a]
    return ("The paper's ordering (pheromone reward before the original) holds on average but not on every seed: it "
            "reverses on " + " and ".join(parts) + ".")


def seeds_text(seeds):
    return ", ".join(str(s) for s in seeds) if seeds else "none"


def seed_word(seeds):
    return ("seed " if len(seeds) == 1 else "seeds ") + seeds_text(seeds)


def fig2c(docs):
    short = curve_runs([docs["main"], docs["learning"]])
    long = curve_runs([docs["fig2c"]])
    seeds = sorted({s for _, s in short})
    s300 = {s: {p: short[(p, s)]["info"]["convergence_episode"] for p in DESIGNS} for s in seeds}
    s8000 = {s: {p: rise90(long[(p, s)])[0] for p in DESIGNS} for s in sorted({s for _, s in long})}
    served = {p: sum(short[(p, s)]["served_all"] for s in seeds) for p in DESIGNS}
    served8 = {p: sum(long[(p, s)]["served_all"] for s in s8000) for p in DESIGNS}
    b3, a3 = ordering(s300)
    b8, a8 = ordering(s8000)

    def mean(table, p):
        return sum(table[s][p] for s in table) / len(table)

    def row(table, p):
        return ", ".join(str(table[s][p]) for s in sorted(table))
    return f"""Fig. 2(c), I = 10, convergence episode per seed (seeds {seeds_text(seeds)}):

- 300 episodes, the planner's rule (`info.convergence_episode`): td3 {row(s300, "td3")}, td3-plain
  {row(s300, "td3-plain")}, td3-large {row(s300, "td3-large")}; greedy roll-outs serving every GU: td3 {served["td3"]}/{len(seeds)},
  td3-plain {served["td3-plain"]}/{len(seeds)}, td3-large {served["td3-large"]}/{len(seeds)}. {order_text(b3, a3)}.
- 8000 episodes (`results/paper-budget/fig2c.json.gz`, 90% of the rise of the 50-episode mean):
  td3 {row(s8000, "td3")}, td3-plain {row(s8000, "td3-plain")}, td3-large {row(s8000, "td3-large")}; serving every GU:
  td3 {served8["td3"]}/{len(s8000)}, td3-plain {served8["td3-plain"]}/{len(s8000)}, td3-large {served8["td3-large"]}/{len(s8000)}. {order_text(b8, a8)}.

Mean convergence episode: td3 {mean(s300, "td3"):.0f} vs td3-plain {mean(s300, "td3-plain"):.0f} at 300 episodes, {mean(s8000, "td3"):.0f} vs
{mean(s8000, "td3-plain"):.0f} at 8000. {summary(a3, a8)} The large reward converges early to a policy that does not serve
every GU."""


def fig2c_verdict(docs):
    """One line for the README: the ordering per seed at both budgets."""
    text = fig2c(docs)
    return text.split("\n\n")[-1].replace("\n", " ") + " Per seed: [docs/paper.md](docs/paper.md)."


def _block_mean(xs, lo, hi):
    part = xs[lo:hi]
    return sum(part) / len(part)


def paper_budget_td3_paper(docs):
    """td3-paper at 8000 episodes (fig2c.json.gz): served counts, peak of the moving average,
    critic loss over episodes 1-2000 and 6001-8000, final_drop and last-quarter cv."""
    runs = sorted((r for r in docs["fig2c"]["runs"] if r["planner"] == "td3-paper"), key=lambda r: r["seed"])
    loss = [(r["seed"], _block_mean(r["info"]["learning_curve"]["critic_loss"], 0, 2000),
             _block_mean(r["info"]["learning_curve"]["critic_loss"], 6000, 8000)) for r in runs]
    peaks = [r["info"]["curve"]["peak_ma"] for r in runs]
    drops = [r["info"]["curve"]["final_drop"] for r in runs]
    cvs = [r["info"]["curve"]["last_quarter_cv"] for r in runs]
    late = ", ".join(f"{b:,.3g} (seed {s})" for s, _, b in sorted(loss, key=lambda x: x[2]))
    return (f"td3-paper (the paper as printed, level reward): no seed serves every GU "
            f"({', '.join(str(r['served_count']) for r in runs)} of {runs[0]['gu_count']}, seeds "
            f"{', '.join(str(r['seed']) for r in runs)}); its per-slot reward sums to returns whose moving average peaks at "
            f"{min(peaks):.0f}-{max(peaks):.0f} per episode, and its mean critic loss grows from "
            f"{min(a for _, a, _ in loss):.2f}-{max(a for _, a, _ in loss):.2f} over episodes 1-2000 to {late} over "
            f"episodes 6001-8000 (final_drop {min(drops):.2f}-{max(drops):.2f}, last-quarter cv "
            f"{min(cvs):.2f}-{max(cvs):.2f}): the critic diverges.")


def budget_ordering(docs):
    """paper-budget.md section 5: td3 against td3-plain at 8000 episodes, per seed."""
    long = curve_runs([docs["fig2c"]])
    seeds = sorted({s for _, s in long})
    rise = {(p, s): rise90(long[(p, s)]) for p in ("td3", "td3-plain") for s in seeds}
    ep = {p: [rise[(p, s)][0] for s in seeds] for p in ("td3", "td3-plain")}
    slots = {p: sum(rise[(p, s)][1] for s in seeds) / len(seeds) for p in ("td3", "td3-plain")}
    dist = {p: " / ".join(f"{long[(p, s)]['distance_m']:.1f}" for s in seeds) for p in ("td3", "td3-plain")}
    served = {p: sum(long[(p, s)]["served_all"] for s in seeds) for p in ("td3", "td3-plain")}
    after = [s for s, a, b in zip(seeds, ep["td3"], ep["td3-plain"]) if a >= b]
    shorter = sum(long[("td3", s)]["distance_m"] < long[("td3-plain", s)]["distance_m"] for s in seeds)
    m3, mp = sum(ep["td3"]) / len(seeds), sum(ep["td3-plain"]) / len(seeds)
    head = "on average, not on every seed" if after else "on every seed"
    return (f"- **Ordering: {head}.** The suitable pheromone reward (td3) makes 90% of its "
            f"rise in {m3:.0f} episodes on average (seeds {', '.join(map(str, seeds))}: {', '.join(map(str, ep['td3']))}), "
            f"the original reward (td3-plain) in {mp:.0f} ({', '.join(map(str, ep['td3-plain']))}): {mp / m3:.1f}x fewer "
            f"episodes on average and {slots['td3-plain'] / slots['td3']:.1f}x fewer slots ({slots['td3']:,.0f} vs "
            f"{slots['td3-plain']:,.0f}); on {seed_word(after) if after else 'no seed'} td3 is the later one. "
            f"Both serve every GU in {served['td3']} and {served['td3-plain']} of {len(seeds)} seeds; td3's paths are the "
            f"shorter on {shorter} of {len(seeds)} ({dist['td3']} vs {dist['td3-plain']} m).")
