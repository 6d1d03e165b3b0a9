"""docs/order-split.md's measured split, from results/order-split/fast.json (deterministic
planners, 3 seeds) and results/order-split/td3.json (td3 and td3-route, 100 episodes)."""
import statistics

FAST = ["scan", "greedy-rrt", "aco-rrt", "cetsp", "aco-route"]


def _runs(doc, planner):
    return {(r["gu_count"], r["seed"]): r for r in doc["runs"] if r["planner"] == planner}


def _split_table(doc, planners):
    gus = doc["config"]["sweep"]["gu_counts"]
    rows = {(s["planner"], s["gu_count"]): s for s in doc["summary"]}
    out = ["| planner | " + " | ".join(f"I = {g}" for g in gus) + " |", "|---|" + "---|" * len(gus)]
    for p in planners:
        cells = [f"{100 * rows[(p, g)]['order_excess_mean']:.1f} + {100 * rows[(p, g)]['routing_over_best_mean']:.1f}"
                 for g in gus]
        out.append(f"| {p} | " + " | ".join(cells) + " |")
    return "\n".join(out)


def _mean_of(doc, planner, key):
    xs = [r[key] for r in _runs(doc, planner).values() if r.get(key) is not None]
    return statistics.fmean(xs), len(xs)


def _pct(x, digits=1):
    """"+4.4", with no "-0.0" for a value that rounds to zero."""
    v = round(100 * x, digits)
    return f"{0.0:.{digits}f}" if v == 0 else f"{v:+.{digits}f}"


def order_split_fast(docs):
    d = docs["order_fast"]
    ref = _runs(d, "cetsp")
    means = lambda key: ", ".join(f"{p} {100 * _mean_of(d, p, key)[0]:.2f}%" for p in FAST)
    n = len(ref)

    def vs_ref(p, key="order_optimum_m"):
        xs = [r[key] / ref[k]["distance_m"] - 1 for k, r in sorted(_runs(d, p).items()) if r.get(key) is not None]
        return statistics.fmean(xs), min(xs), max(xs), xs
    orders = []
    for p in ["scan", "greedy-rrt", "aco-rrt"]:
        m, lo, hi, xs = vs_ref(p)
        extra = f"; within 0.01% of the reference on {sum(abs(x) < 1e-4 for x in xs)} of {len(xs)}" if p == "aco-rrt" else ""
        orders.append(f"{p} {_pct(m)}% ({_pct(lo)} .. {_pct(hi)}{extra})")
    m, lo, hi, _ = vs_ref("aco-route", "distance_m")
    orders.append(f"aco-route flown {_pct(m)}% ({_pct(lo)} .. {_pct(hi)})")
    aco, route = _runs(d, "aco-rrt"), _runs(d, "aco-route")
    table = ["| I | seed | aco-rrt flown [m] | its order optimum [m] | aco-route flown [m] | cetsp flown [m] | aco-route / cetsp - 1 |",
             "|---|---|---|---|---|---|---|"]
    beats = []
    for k in sorted(ref):
        r = route[k]["distance_m"] / ref[k]["distance_m"] - 1
        if r < -1e-9:
            beats.append(f"I = {k[0]}, seed {k[1]}, {route[k]['distance_m']:.2f} m against {ref[k]['distance_m']:.2f} m "
                         f"({100 * r:+.2f}%)")
        table.append(f"| {k[0]} | {k[1]} | {aco[k]['distance_m']:.1f} | {aco[k]['order_optimum_m']:.1f} | "
                     f"{route[k]['distance_m']:.1f} | {ref[k]['distance_m']:.1f} | {_pct(r, 2)}% |")
    beat_text = ("aco-route is shorter than cetsp on " + "; ".join(beats) +
                 ": there ACO's order is better than the reference's, which is therefore not optimal."
                 if beats else "aco-route is never shorter than cetsp here.")
    return f"""Mean excess over the best known flight, `order% + routing%` (order_excess +
routing_over_best, as printed by `bench_all`):

{_split_table(d, FAST)}

Mean `routing_excess` over all {n} runs: {means("routing_excess")}. Mean `order_excess`: {means("order_excess")}.

How far each planner's order is from the reference (its run's `order_optimum_m` over cetsp's
`distance_m` on the same scenario, minus 1; mean, min, max over the {n} scenarios): {"; ".join(orders)}.

ACO-RRT's order flown optimally (aco-route) against the reference, per scenario:

{chr(10).join(table)}

{beat_text}"""


def order_split_td3(docs):
    d, ref = docs["order_td3"], _runs(docs["order_fast"], "cetsp")
    gus = d["config"]["sweep"]["gu_counts"]
    rows = {(s["planner"], s["gu_count"]): s for s in d["summary"]}
    split = lambda p: " and ".join(f"`{100 * rows[(p, g)]['order_excess_mean']:.1f} + "
                                   f"{100 * rows[(p, g)]['routing_over_best_mean']:.1f}` at I = {g}" for g in gus)
    m, n = _mean_of(d, "td3", "routing_excess")
    td3, route = _runs(d, "td3"), _runs(d, "td3-route")
    table = ["| I | seed | td3 flown [m] | its order optimum [m] | td3-route flown [m] | cetsp flown [m] | td3-route / cetsp - 1 |",
             "|---|---|---|---|---|---|---|"]
    ratios = {}
    for k in sorted(td3):
        oo = td3[k].get("order_optimum_m")
        flown = f"{td3[k]['distance_m']:.1f}" + ("" if td3[k]["served_all"] else
                                                 f" ({td3[k]['served_count']} of {k[0]} served)")
        ratios[k] = route[k]["distance_m"] / ref[k]["distance_m"] - 1
        table.append(f"| {k[0]} | {k[1]} | {flown} | {'-' if oo is None else f'{oo:.1f}'} | "
                     f"{route[k]['distance_m']:.1f} | {ref[k]['distance_m']:.1f} | {_pct(ratios[k], 2)}% |")
    by_i = {g: [ratios[k] for k in ratios if k[0] == g] for g in gus}
    close = ", ".join(f"{_pct(min(v), 1)}% to {_pct(max(v), 1)}% at I = {g}" for g, v in by_i.items())
    beats = [k for k, r in ratios.items() if r < -1e-9]
    return f"""In this document cetsp is absent, so the best known is td3-route's flight and the split reads:
td3 {split("td3")} (mean routing_excess {100 * m:.2f}% over the {n} runs with a split), td3-route
{split("td3-route")}. Against cetsp of the sweep above (same scenarios):

{chr(10).join(table)}

td3-route against cetsp: {close}; td3-route is {"never shorter than cetsp here" if not beats else "shorter than cetsp on " + str(len(beats)) + " scenario(s)"}."""
