"""Tables of README.md and results/README.md, from results/main.json (the committed quick run)."""
import statistics

from docnumbers.stats import runs_by_seed

RESULT_COLUMNS = [("scan", "scan"), ("greedy-rrt", "greedy-rrt"), ("aco-rrt", "aco-rrt"),
                  ("cetsp", "cetsp (reference)"), ("td3", "td3 (300 episodes)"), ("td3-paper", "td3-paper (as printed)")]


def summary_row(doc, planner, gu_count):
    for s in doc["summary"]:
        if s["planner"] == planner and s["gu_count"] == gu_count:
            return s
    return None


def result_cell(doc, planner, gu_count):
    """"mean +- std" over the served-all runs; "(served/n; k of I)" when some runs left GUs unserved."""
    s = summary_row(doc, planner, gu_count)
    if s is None:
        return "-"
    missed = [r["served_count"] for _, r in sorted(runs_by_seed(doc, planner, gu_count).items()) if not r["served_all"]]
    if s["n_served_all"] == 0:
        return f"0/{s['n']} ({', '.join(map(str, missed))} of {gu_count} GUs)"
    cell = f"{s['distance_mean_m']:.1f} +- {s['distance_std_m']:.1f}"
    if missed:
        cell += f" ({s['n_served_all']}/{s['n']}; {', '.join(map(str, missed))} of {gu_count})"
    return cell


def readme_results(docs):
    doc = docs["main"]
    head = "| I | " + " | ".join(title for _, title in RESULT_COLUMNS) + " | mean lower bound |"
    lines = [head, "|" + "---|" * (len(RESULT_COLUMNS) + 2)]
    for g in doc["config"]["sweep"]["gu_counts"]:
        bounds = [r["lower_bound_m"] for r in runs_by_seed(doc, "cetsp", g).values()]
        cells = [result_cell(doc, p, g) for p, _ in RESULT_COLUMNS]
        lines.append(f"| {g} | " + " | ".join(cells) + f" | {statistics.fmean(bounds):.1f} |")
    return "\n".join(lines)


def bench_table(doc, planners, gu_counts):
    """The distance table exactly as bench_all prints it (bench/lib/report.cpp paper_table)."""
    h = doc["config"]["sweep"]["altitudes_m"][0]
    title = "Total flight distance [m], mean +- std over runs that served every GU (served/total)"
    lines = [f"{title}, h = {h:.2f} m", f"{'I':>5}" + "".join(f" | {p:>24}" for p in planners)]
    for g in gu_counts:
        cells = []
        for p in planners:
            s = summary_row(doc, p, g)
            if s["n_served_all"] == 0:
                e = f"served all in 0/{s['n']} runs"
            else:
                e = f"{s['distance_mean_m']:.1f}"
                if s["n_served_all"] > 1:
                    e += f" +- {s['distance_std_m']:.1f}"
                e += f" ({s['n_served_all']}/{s['n']})"
            cells.append(f" | {e:>24}")
        lines.append(f"{g:>5}" + "".join(cells))
    return "\n".join("    " + ln for ln in lines)


def readme_quickstart(docs):
    # The quick start's sweep (scan, aco-rrt, cetsp; I = 10, 20; seeds 1..3; quick profile) runs
    # the same cells as results/main.json: every cell is seeded on its own, so its table is
    # main.json's on those cells.
    return bench_table(docs["main"], ["scan", "aco-rrt", "cetsp"], [10, 20])


def results_gaps(docs):
    """Mean gap to the certified lower bound per planner (results/README.md)."""
    g = docs["main"]["gap_by_planner"]
    order = sorted((v["gap_mean"], p) for p, v in g.items() if v["gap_mean"] is not None)
    return "Mean gap to the lower bound (distance / bound - 1, over the runs with a gap): " + ", ".join(
        f"{p} {m:.2f} (n = {g[p]['n_gap']})" for m, p in order) + "."


def served_counts(docs):
    """Who served every GU in how many runs (results/README.md)."""
    doc, parts = docs["main"], []
    for p in doc["config"]["sweep"]["planners"]:
        runs = [r for r in doc["runs"] if r["planner"] == p]
        parts.append(f"{p} {sum(r['served_all'] for r in runs)}/{len(runs)}")
    return "Runs that served every GU: " + ", ".join(parts) + "."


def report_time(docs):
    """The wall time of `make_report.sh quick results`, from the committed results/COMMAND.md."""
    import re
    with open(docs["root"] + "/results/COMMAND.md", encoding="utf-8") as f:
        secs = [int(s) for s in re.findall(r"\((\d+) s\)", f.read())]
    return (f"The paper's figures, all at once: `bash tools/make_report.sh quick results` ({sum(secs) / 60:.0f} minutes "
            f"of bench_all on 2 cores with `--threads 2`: {' + '.join(f'{s} s' for s in secs)}, `results/COMMAND.md`; "
            "[docs/figures.md](docs/figures.md)).")
