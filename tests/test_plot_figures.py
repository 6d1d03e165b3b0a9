#!/usr/bin/python3
"""End-to-end test of tools/plot_figures.py (registered in ctest as `plot_figures`).

    /usr/bin/python3 tests/test_plot_figures.py BENCH_ALL PLOT_FIGURES

Runs bench_all for a small JSON (SCAN, two GU counts, three altitudes, --record-paths), renders it,
and checks every figure and table exists and is a real PNG/SVG. Then renders a copy extended with
the fields other planners add (runs[].lower_bound_m / gap, info.learning_curve in each accepted
shape), clearly test fixtures, to exercise Fig. 2(c) and the lower bound. Finally checks that
malformed inputs are rejected with exit code 2 and a message naming the file and the field.
"""
import copy
import json
import os
import shutil
import subprocess
import sys
import tempfile

BENCH_ALL, TOOL = sys.argv[1], sys.argv[2]
FAILURES = []


def check(cond, what):
    if not cond:
        FAILURES.append(what)
        print(f"FAIL: {what}", file=sys.stderr)


def run(cmd):
    return subprocess.run(cmd, capture_output=True, text=True)


def plot(out, *files, extra=()):
    return run(["/usr/bin/python3", TOOL, "--out", out, *extra, *files])


def check_figures(out, names):
    for n in names:
        png, svg = os.path.join(out, n + ".png"), os.path.join(out, n + ".svg")
        check(os.path.isfile(png) and open(png, "rb").read(8) == b"\x89PNG\r\n\x1a\n", f"{png} is a PNG")
        check(os.path.isfile(svg) and "<svg" in open(svg, encoding="utf-8").read(2000), f"{svg} is an SVG")


def make_small(tmp):
    """A small bench_all document (scan, two I, three altitudes, paths recorded)."""
    small = os.path.join(tmp, "small.json")
    r = run([BENCH_ALL, "--planners", "scan", "--gu-counts", "10,12", "--altitudes", "12,opt,14", "--seeds", "2",
             "--record-paths", "--quiet", "--set", "lower_bound=false", "--out", small])
    check(r.returncode == 0, f"bench_all ran: {r.stderr}")
    doc = json.load(open(small))
    run0 = doc["runs"][0]
    for k in ("service_radius_m", "reception_radius_m", "flown_path", "scenario"):
        check(k in run0, f"bench_all run carries {k}")
    check(len(run0["scenario"]["gus"]) == run0["gu_count"], "scenario.gus has one point per GU")
    for k in ("served_order", "order_optimum_m", "routing_excess", "order_excess", "best_known_m"):
        check(k in run0, f"bench_all run carries the order split field {k}")
    return small, doc, run0


def check_plain(tmp, small):
    # 1. The bench output as it is (SCAN only): every figure its data allow, Fig. 2(c) noted as missing.
    out1 = os.path.join(tmp, "out1")
    r = plot(out1, small)
    check(r.returncode == 0, f"plot on bench output: {r.stderr}")
    check_figures(out1, ["fig2a_altitude", "fig2b_trajectory", "fig2b_trajectories_all", "fig3_distance_vs_I",
                         "fig3_order_split"])
    check(not os.path.exists(os.path.join(out1, "fig2c_learning.png")), "no Fig. 2(c) without learning curves")
    report = open(os.path.join(out1, "report.md"), encoding="utf-8").read()
    table = open(os.path.join(out1, "table.md"), encoding="utf-8").read()
    check("Fig. 2(c) left out" in report and "lower bound is left out" in report, "report notes what is missing")
    check("| scan | 10 |" in table and "2/2" in table, "table has scan rows with served counts")
    # SCAN alone: its own order optimum is the best known, so its whole excess is routing.
    check("| scan | 10 | 0.0 |" in report and "## Order / routing split at h*" in report,
          "report carries the order split rows")
    return out1


def check_enriched(tmp, small, doc):
    # 2. With the fields the other planners add (test fixtures, not results).
    ext = copy.deepcopy(doc)
    shapes = [lambda n: {"episode": list(range(1, n + 1)), "return": [k / n for k in range(n)]},
              lambda n: [{"episode": k + 1, "episode_return": k / n + 0.1} for k in range(n)],
              lambda n: [k / n + 0.2 for k in range(n)]]
    for r0 in doc["runs"]:
        r0 = copy.deepcopy(r0)
        ext["runs"].append(dict(r0, planner="cetsp", lower_bound_m=0.8 * r0["distance_m"], gap=0.25))
        if r0["gu_count"] == 10 and abs(r0["altitude_m"] - doc["derived"]["h_opt_m"]) < 1e-9:
            for p, shape in zip(["td3-plain", "td3", "td3-large"], shapes):
                ext["runs"].append(dict(copy.deepcopy(r0), planner=p, info={
                    "learning_curve": shape(200), "convergence_episode": 100 + 2 * r0["seed"]}))
    ext_path = os.path.join(tmp, "ext.json")
    json.dump(ext, open(ext_path, "w"))
    out2 = os.path.join(tmp, "out2")
    r = plot(out2, small, ext_path, extra=["--traj-planner", "td3"])
    check(r.returncode == 0, f"plot on extended output: {r.stderr}")
    check_figures(out2, ["fig2a_altitude", "fig2b_trajectory", "fig2b_trajectories_all", "fig2c_learning",
                         "fig3_distance_vs_I", "fig3_order_split"])
    report = open(os.path.join(out2, "report.md"), encoding="utf-8").read()
    table = open(os.path.join(out2, "table.md"), encoding="utf-8").read()
    check("| cetsp | 10 |" in table and "25.0%" in table, "table carries the mean gap")
    for p in ("td3-plain", "td3", "td3-large"):
        check(f"| {p} | 10 | 2 | 200 | 103 (2 of 2 seeds) |" in report, f"learning row of {p} (each curve shape)")
    check("lower bound is left out" not in report and "Fig. 2(c) left out" not in report, "nothing left out")

    # A document without the order split (order_split=false): the companion figure is noted as missing.
    nosplit = copy.deepcopy(doc)
    for r0 in nosplit["runs"]:
        r0.update(order_optimum_m=None, routing_excess=None, order_excess=None, best_known_m=None)
    nosplit_path = os.path.join(tmp, "nosplit.json")
    json.dump(nosplit, open(nosplit_path, "w"))
    out3 = os.path.join(tmp, "out3")
    r = plot(out3, nosplit_path)
    check(r.returncode == 0 and not os.path.exists(os.path.join(out3, "fig3_order_split.png")),
          f"no order split figure without the split: {r.stderr}")
    check("order split left out" in open(os.path.join(out3, "report.md"), encoding="utf-8").read(),
          "report notes the missing order split")


def check_malformed(tmp, small, doc, run0):
    # 3. Malformed inputs: exit 2, a message naming the file and the problem, nothing rendered.
    bad = os.path.join(tmp, "bad.json")
    cases = [(open(small).read()[:500], "malformed JSON"),
             (json.dumps(dict(doc, schema="other/1")), "expected \"uavvlc.bench/1\""),
             (json.dumps(dict(doc, runs=[dict(run0, distance_m="far")])), "runs[0].distance_m"),
             (json.dumps(dict(doc, runs=[{k: v for k, v in run0.items() if k != "seed"}])), "runs[0].seed is missing"),
             (json.dumps(dict(doc, runs=[dict(run0, flown_path=[[1, 2, 3]])])), "runs[0].flown_path"),
             (json.dumps(dict(doc, runs=[dict(run0, order_excess="x")])), "runs[0].order_excess"),
             (json.dumps([1, 2]), "must be a JSON object")]
    for k, (text, needle) in enumerate(cases):
        open(bad, "w").write(text)
        out = os.path.join(tmp, f"bad{k}")
        r = plot(out, bad)
        check(r.returncode == 2, f"bad case {k} exits 2 (got {r.returncode})")
        check(needle in r.stderr and bad in r.stderr and "Traceback" not in r.stderr,
              f"bad case {k} message names {needle!r}: {r.stderr.strip()}")
        check(not os.path.exists(os.path.join(out, "report.md")), f"bad case {k} writes nothing")
    other = copy.deepcopy(doc)
    other["config"]["env"]["C_th_bps_hz"] = 6.0
    json.dump(other, open(bad, "w"))
    r = plot(os.path.join(tmp, "mix"), small, bad)
    check(r.returncode == 2 and "config.env differs" in r.stderr, f"different envs rejected: {r.stderr.strip()}")
    r = plot(os.path.join(tmp, "missing"), os.path.join(tmp, "nope.json"))
    check(r.returncode == 2 and "cannot be read" in r.stderr, f"missing file rejected: {r.stderr.strip()}")


def check_mixed_modes_and_full_disk(tmp, small, doc, out1):
    # Closed-tour and open-path documents measure different distances: refused together.
    tour = copy.deepcopy(doc)
    tour["config"]["closed_tour"] = True
    tour_path = os.path.join(tmp, "tour.json")
    json.dump(tour, open(tour_path, "w"))
    r = plot(os.path.join(tmp, "tourmix"), small, tour_path)
    check(r.returncode == 2 and "config.closed_tour is true" in r.stderr and "cannot share a figure" in r.stderr
          and not os.path.exists(os.path.join(tmp, "tourmix", "report.md")),
          f"closed tour mixed with open paths rejected: {r.stderr.strip()}")

    # A full disk while a figure is written: the previous figure stays whole, no temporary is left.
    png = os.path.join(out1, "fig3_distance_vs_I.png")
    before = open(png, "rb").read()
    full_disk = (
        "import errno, runpy, sys\n"
        "import matplotlib\nmatplotlib.use('Agg')\nimport matplotlib.figure as mf\n"
        "def savefig(self, fname, *a, **k):\n"
        "    open(fname, 'wb').close()\n"
        "    raise OSError(errno.ENOSPC, 'No space left on device', str(fname))\n"
        "mf.Figure.savefig = savefig\n"
        f"sys.argv = [{TOOL!r}, '--out', {out1!r}, {small!r}]\n"
        f"sys.exit(runpy.run_path({TOOL!r}, run_name='__main__'))\n")
    r = run(["/usr/bin/python3", "-c", full_disk])
    check(r.returncode == 2 and "No space left on device" in r.stderr and "Traceback" not in r.stderr,
          f"full disk reported: {r.returncode} {r.stderr.strip()[-300:]}")
    check(open(png, "rb").read() == before, "full disk: the previous PNG is unchanged (not 0 bytes)")
    check(not [f for f in os.listdir(out1) if ".tmp." in f], f"full disk: no temporary left: {os.listdir(out1)}")


def main():
    tmp = tempfile.mkdtemp(prefix="uavvlc_test_plot_")
    try:
        small, doc, run0 = make_small(tmp)
        out1 = check_plain(tmp, small)
        check_enriched(tmp, small, doc)
        check_malformed(tmp, small, doc, run0)
        check_mixed_modes_and_full_disk(tmp, small, doc, out1)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    print(f"test_plot_figures: {len(FAILURES)} failure(s)")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
