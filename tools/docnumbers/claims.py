"""The paper's Fig. 3 claims in measured numbers, for tools/plot_figures.py's report.md: the
same statistic as every other comparison of the suite (docs/statistics.md)."""
import statistics

from docnumbers.stats import Paired


def _at_opt(runs, h_opt):
    return [r for r in runs if abs(r["altitude_m"] - h_opt) < 1e-6]


def _means(runs, planner):
    by_i = {}
    for r in runs:
        if r["planner"] == planner and r["served_all"]:
            by_i.setdefault(r["gu_count"], []).append(r["distance_m"])
    return {i: statistics.fmean(v) for i, v in sorted(by_i.items())}


def paired_by_i(runs, a, b):
    """{I: Paired} of planner a against planner b, seeds on which both served every GU."""
    da = {(r["gu_count"], r["seed"]): r for r in runs if r["planner"] == a}
    db = {(r["gu_count"], r["seed"]): r for r in runs if r["planner"] == b}
    out = {}
    for i in sorted({k[0] for k in da} & {k[0] for k in db}):
        keys = [k for k in sorted(da) if k[0] == i and k in db and da[k]["served_all"] and db[k]["served_all"]]
        out[i] = Paired([da[k]["distance_m"] / db[k]["distance_m"] - 1 for k in keys])
    return out


def fig3_claims(runs, h_opt):
    runs = _at_opt(runs, h_opt)
    out = []
    scan = _means(runs, "scan")
    if len(scan) >= 2:
        v = list(scan.values())
        out.append(f"- SCAN flat in I (paper): spread (max - min) / mean of the cell means = "
                   f"{100 * (max(v) - min(v)) / statistics.fmean(v):.1f}%.")
    greedy = _means(runs, "greedy-rrt")
    if len(greedy) >= 3:
        xs, ys = list(greedy), list(greedy.values())
        mx, my = statistics.fmean(xs), statistics.fmean(ys)
        sxy = sum((x - mx) * (y - my) for x, y in zip(xs, ys))
        sxx, syy = sum((x - mx) ** 2 for x in xs), sum((y - my) ** 2 for y in ys)
        r2 = sxy * sxy / (sxx * syy) if syy > 0 else 1.0
        out.append(f"- GREEDY-RRT about linear in I (paper): slope {sxy / sxx:.1f} m per GU, R² = {r2:.3f} "
                   "(over the cell means).")
    # The paper does not say whether its RRT legs are smoothed: the claim is read against each
    # baseline present (aco-rrt: smoothed legs, aco-rrt-raw: raw OMPL RRT legs, cetsp: reference).
    for base in ("aco-rrt", "aco-rrt-raw", "cetsp"):
        pairs = paired_by_i(runs, "td3", base)
        if pairs:
            held = [i for i, p in pairs.items() if p.n >= 2 and p.hi <= -0.223]
            out.append(f"- TD3 at least 22.3% shorter than ACO-RRT (paper), td3 against {base}, paired per seed "
                       "(mean, 95% interval, n; docs/statistics.md): "
                       + "; ".join(f"I={i}: {p.text()}" for i, p in pairs.items())
                       + f". Interval wholly at or below -22.3% at: {', '.join(map(str, held)) or 'no I'}.")
    return out


def provenance_line(path, doc):
    """`FILE`: commit, dirty flag and build of a document (or that it records none)."""
    p = doc.get("provenance")
    if not isinstance(p, dict):
        b = doc.get("config", {}).get("build", {})
        return f"no provenance (written before documents carried one; config.build: {b.get('compiler', '?')}, " \
               f"march {b.get('march', '?')})"
    v = p.get("build", {}).get("vector", {})
    return (f"commit {str(p.get('commit'))[:12]}{' (dirty)' if p.get('dirty') is True else ''}, "
            f"{p.get('build', {}).get('compiler', '?')}, march {p.get('build', {}).get('march', '?')}, "
            f"{v.get('isa', '?')}, {p.get('date', '?')}")
