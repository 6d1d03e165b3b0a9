#!/usr/bin/python3
"""Renders the paper's Section IV figures and tables from bench_all JSON (schema uavvlc.bench/1).

    /usr/bin/python3 tools/plot_figures.py --out DIR FILE.json [FILE.json ...]

Every input is validated, then the runs of all files are merged (same env and h* required; a run
repeated across files, same planner/I/altitude/seed, is kept once). What each figure reads:

  fig2a_altitude      runs of a (planner, I) at >= 3 altitudes: distance vs altitude, h* marked
  fig2b_trajectory    a run with `flown_path` and `scenario.gus` (bench_all --record-paths):
                      GUs (triangles), service circle (red), reception circle (black), the path
  fig2c_learning      td3-plain, td3, td3-large runs with `info.learning_curve` (mean and spread over seeds)
  fig3_distance_vs_I  runs at h* (derived.h_opt_m): distance vs I per planner, with the lower
                      bound (mean of runs[].lower_bound_m over seeds) where present
  fig3_order_split    runs at h* with `order_excess` and `routing_excess` (bench_all's order split):
                      stacked bars per planner and I, the mean excess over the best known flight
                      split into its order part (order_excess) and its routing part
                      ((distance - order optimum) / best known = routing_excess (1 + order_excess))

`info.learning_curve` may be an object of arrays ({"episode": [...], "return": [...]}, also
"episode_return"/"returns"/"reward"), a list of {"episode", "return"} objects, or a list of
returns. `info.convergence_episode` (a number) is marked when present. Figures and curves
whose data are missing are left out with a note (stderr and report.md), never faked.
Distances are means over runs that served every GU (as the bench summary), std with n - 1.
Writes PNG and SVG per figure, table.md (planner x I) and report.md. Exit 2 on bad input.
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from docnumbers import claims  # noqa: E402 (the suite's one comparison statistic)
from figures.inputs import (LEARNING_PLANNERS, RETURN_KEYS, TRAJ_PREFERENCE, InputError,  # noqa: E402
                            cell_stats, is_num, mean_std, merge, order)
from figures.output import planner_colour, save, write_text  # noqa: E402


def fig2a(cells, h_opt, out, written, notes, lines):
    curves = {}
    for (p, I, h), c in cells.items():
        curves.setdefault((p, I), []).append((h, c))
    curves = {k: sorted(v, key=lambda t: t[0]) for k, v in curves.items() if len(v) >= 3}
    if not curves:
        notes.append("Fig. 2(a) left out: no (planner, I) was run at 3 or more altitudes "
                     "(bench_all --altitudes 10:25:1 --gu-counts 10,15,20).")
        return
    planners = order({p for p, _ in curves})
    fig, axes = plt.subplots(1, len(planners), figsize=(4.2 * len(planners), 3.6), squeeze=False)
    lines += ["## Fig. 2(a): distance vs altitude", "",
              f"Closed-form h* = {h_opt:.2f} m (Eq. 11). Per planner and I: the sweep altitude with the shortest "
              "mean distance, that distance, and how much shorter it is than the worst altitude of the sweep.", "",
              "| planner | I | altitudes | best h [m] | distance at best h [m] | distance at h closest to h* [m] "
              "| cut vs worst altitude |", "|---|---|---|---|---|---|---|"]
    for ax, p in zip(axes[0], planners):
        for I in sorted(I for q, I in curves if q == p):
            pts = [(h, c) for h, c in curves[(p, I)] if c["mean"] is not None]
            missing = [h for h, c in curves[(p, I)] if c["mean"] is None]
            if missing:
                notes.append(f"Fig. 2(a) {p} I={I}: no run served every GU at h = "
                             + ", ".join(f"{h:g}" for h in missing) + " m; those points are left out.")
            if not pts:
                continue
            ax.errorbar([h for h, _ in pts], [c["mean"] for _, c in pts], yerr=[c["std"] for _, c in pts],
                        marker="o", ms=3, capsize=2, label=f"I = {I}")
            best = min(pts, key=lambda t: t[1]["mean"])
            near = min(pts, key=lambda t: abs(t[0] - h_opt))
            worst = max(pts, key=lambda t: t[1]["mean"])
            cut = 100 * (worst[1]["mean"] - best[1]["mean"]) / worst[1]["mean"]
            lines.append(f"| {p} | {I} | {pts[0][0]:g}..{pts[-1][0]:g} ({len(pts)}) | {best[0]:g} | "
                         f"{best[1]['mean']:.1f} | {near[1]['mean']:.1f} (h = {near[0]:g}) | "
                         f"{cut:.1f}% (worst h = {worst[0]:g}) |")
        ax.axvline(h_opt, color="k", ls="--", lw=1, label=f"h* = {h_opt:.2f} m")
        ax.set(title=p, xlabel="altitude h [m]", ylabel="total flight distance [m]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle("Fig. 2(a): flight distance vs altitude (mean ± std over seeds that served all)", y=1.03)
    save(fig, out, "fig2a_altitude", written)
    lines.append("")


def draw_trajectory(ax, run):
    sc = run["scenario"]
    D = sc.get("area_m", 100.0)
    rs = sc.get("service_radius_m", run.get("service_radius_m"))
    rr = sc.get("reception_radius_m", run.get("reception_radius_m"))
    ax.add_patch(plt.Rectangle((0, 0), D, D, fill=False, color="0.6", lw=1))
    for i, (x, y) in enumerate(sc["gus"]):
        if is_num(rr):
            ax.add_patch(plt.Circle((x, y), rr, fill=False, ls="--", color="k", lw=0.7,
                                    label="reception region" if i == 0 else None))
        if is_num(rs):
            ax.add_patch(plt.Circle((x, y), rs, fill=False, ls="--", color="r", lw=0.9,
                                    label="service region" if i == 0 else None))
    gx, gy = zip(*sc["gus"])
    ax.plot(gx, gy, "r^", ms=6, label="GU")
    px, py = zip(*run["flown_path"])
    ax.plot(px, py, "-", color="tab:blue", lw=1.2, label="UAV trajectory")
    ax.plot(px[0], py[0], "go", ms=6, label="start")
    ax.plot(px[-1], py[-1], "bs", ms=5, label="end")
    ax.set_aspect("equal")
    pad = (rr if is_num(rr) else 0) + 2
    ax.set(xlim=(-pad, D + pad), ylim=(-pad, D + pad), xlabel="x [m]", ylabel="y [m]",
           title=f"{run['planner']}, I = {run['gu_count']}, seed {run['seed']}, h = {run['altitude_m']:.2f} m\n"
                 f"distance {run['distance_m']:.1f} m, served {run.get('served_count', '?')}/{run['gu_count']}")


def fig2b(runs, args, out, written, notes):
    drawable = [r for r in runs if "flown_path" in r and len(r["flown_path"]) > 0 and "scenario" in r]
    if not drawable:
        notes.append("Fig. 2(b) left out: no run carries `flown_path` and `scenario` (bench_all --record-paths).")
        return
    Is = sorted({r["gu_count"] for r in drawable})
    I = args.traj_gu_count if args.traj_gu_count in Is else Is[0]
    seeds = sorted({r["seed"] for r in drawable if r["gu_count"] == I})
    seed = args.traj_seed if args.traj_seed in seeds else seeds[0]
    if (I, seed) != (args.traj_gu_count, args.traj_seed):
        notes.append(f"Fig. 2(b): no path for I={args.traj_gu_count} seed {args.traj_seed}; drew I={I} seed {seed}.")
    pick = {}
    for r in drawable:  # the run at h* when a planner has several altitudes
        if r["gu_count"] == I and r["seed"] == seed:
            old = pick.get(r["planner"])
            if old is None or abs(r["altitude_m"] - args.h_opt) < abs(old["altitude_m"] - args.h_opt):
                pick[r["planner"]] = r
    planners = order(pick)
    chosen = args.traj_planner or next((p for p in TRAJ_PREFERENCE if p in pick), planners[0])
    if chosen not in pick:
        notes.append(f"Fig. 2(b) left out: planner {chosen} has no recorded path at I={I} seed {seed}.")
    else:
        fig, ax = plt.subplots(figsize=(6, 6))
        draw_trajectory(ax, pick[chosen])
        ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1))
        save(fig, out, "fig2b_trajectory", written)
    n = len(planners)
    cols = min(n, 3)
    fig, axes = plt.subplots((n + cols - 1) // cols, cols, figsize=(5 * cols, 5 * ((n + cols - 1) // cols)),
                             squeeze=False)
    for ax in axes.flat[n:]:
        ax.axis("off")
    for ax, p in zip(axes.flat, planners):
        draw_trajectory(ax, pick[p])
    axes.flat[0].legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    save(fig, out, "fig2b_trajectories_all", written)


def learning_curve(run):
    """(episodes, returns) from run.info.learning_curve, or None (see the module docstring)."""
    lc = run.get("info", {}).get("learning_curve")
    eps = rets = None
    if isinstance(lc, dict):
        rets = next((lc[k] for k in RETURN_KEYS if k in lc), None)
        eps = lc.get("episode")
    elif isinstance(lc, list) and lc and all(isinstance(x, dict) for x in lc):
        key = next((k for k in RETURN_KEYS if k in lc[0]), None)
        rets = [x.get(key) for x in lc] if key else None
        eps = [x.get("episode") for x in lc] if "episode" in lc[0] else None
    elif isinstance(lc, list):
        rets = lc
    if not isinstance(rets, list) or not rets or not all(map(is_num, rets)):
        return None
    if not (isinstance(eps, list) and len(eps) == len(rets) and all(map(is_num, eps))):
        eps = list(range(1, len(rets) + 1))
    return eps, rets


def smooth(xs, w):
    if w <= 1:
        return xs
    out, acc = [], 0.0
    for k, x in enumerate(xs):  # trailing moving average
        acc += x - (xs[k - w] if k >= w else 0.0)
        out.append(acc / min(k + 1, w))
    return out


def fig2c(runs, args, out, written, notes, lines):
    groups, bad, others = {}, 0, set()
    for r in runs:
        if "learning_curve" not in r.get("info", {}):
            continue
        c = learning_curve(r)
        if c is None:
            bad += 1
            continue
        if r["planner"] not in LEARNING_PLANNERS:
            # Fig. 2(c) compares the three reward designs; other planners' returns (td3-paper's
            # level form of Eq. 6, a user's planner) are on other scales.
            others.add(r["planner"])
            continue
        groups.setdefault((r["planner"], r["gu_count"]), []).append((c, r["info"].get("convergence_episode")))
    if others:
        notes.append("Fig. 2(c) shows " + ", ".join(LEARNING_PLANNERS) + " only; the learning curves of " +
                     ", ".join(sorted(others)) + " stay in the JSON (their returns are on other scales).")
    if bad:
        notes.append(f"Fig. 2(c): {bad} run(s) carry an unreadable info.learning_curve; left out.")
    missing = [p for p in LEARNING_PLANNERS if not any(q == p for q, _ in groups)]
    if missing:
        notes.append("Fig. 2(c): no learning curve for " + ", ".join(missing) + "; left out.")
    if not groups:
        notes.append("Fig. 2(c) left out: no run carries info.learning_curve.")
        return
    Is = sorted({I for _, I in groups})
    fig, axes = plt.subplots(1, len(Is), figsize=(6 * len(Is), 4), squeeze=False)
    lines += ["## Fig. 2(c): learning curves", "",
              "| planner | I | seeds | episodes | mean convergence episode | final return (last 10%) |",
              "|---|---|---|---|---|---|"]
    for ax, I in zip(axes[0], Is):
        w = args.smooth or max(1, min(len(c[0][1]) for (q, J), v in groups.items() if J == I for c in v) // 50)
        for p in order(q for q, J in groups if J == I):
            curves = groups[(p, I)]
            n = min(len(c[0][1]) for c in curves)
            if any(len(c[0][1]) != n for c in curves):
                notes.append(f"Fig. 2(c) {p} I={I}: curves of unequal length; cut to the shortest ({n}).")
            ys = [smooth(c[0][1][:n], w) for c in curves]
            eps = curves[0][0][0][:n]
            stats = [mean_std([y[k] for y in ys]) for k in range(n)]
            m = [s[0] for s in stats]
            sd = [s[1] for s in stats]
            line, = ax.plot(eps, m, lw=1.2, color=planner_colour(p), label=f"{p} ({len(curves)} seeds)")
            ax.fill_between(eps, [a - b for a, b in zip(m, sd)], [a + b for a, b in zip(m, sd)],
                            color=line.get_color(), alpha=0.2, lw=0)
            conv = [c[1] for c in curves if is_num(c[1])]
            cm, _ = mean_std(conv)
            if cm is not None:
                ax.axvline(cm, color=line.get_color(), ls=":", lw=1)
            tail = [x for c in curves for x in c[0][1][:n][-max(1, n // 10):]]
            lines.append(f"| {p} | {I} | {len(curves)} | {n} | "
                         f"{'%.0f (%d of %d seeds)' % (cm, len(conv), len(curves)) if cm is not None else '-'} | "
                         f"{mean_std(tail)[0]:.3f} |")
        ax.set(title=f"I = {I}", xlabel="episode", ylabel=f"episode return (moving mean, {w} ep.)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle("Fig. 2(c): learning curves, mean ± std over seeds (dotted: mean convergence episode)")
    save(fig, out, "fig2c_learning", written)
    lines.append("")


def fig3(cells, h_opt, out, written, notes):
    at_opt = {(p, I): c for (p, I, h), c in cells.items() if abs(h - h_opt) <= 1e-6 * max(1.0, h_opt)}
    if not at_opt:
        notes.append(f"Fig. 3 left out: no run at h* = {h_opt:.4f} m (bench_all --altitudes opt).")
        return at_opt
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    for p in order(q for q, _ in at_opt):
        Is = sorted(I for q, I in at_opt if q == p)
        none = [I for I in Is if at_opt[(p, I)]["mean"] is None]
        if none:
            notes.append(f"Fig. 3 {p}: no run served every GU at I = {', '.join(map(str, none))}; left out.")
        Is = [I for I in Is if I not in none]
        if Is:
            ax.errorbar(Is, [at_opt[(p, I)]["mean"] for I in Is], yerr=[at_opt[(p, I)]["std"] for I in Is],
                        marker="o", capsize=3, color=planner_colour(p), label=p)
    lb = {}
    for (p, I), c in at_opt.items():
        lb.setdefault(I, {}).update(c["lb"])  # the bound belongs to the scenario (I, seed)
    lb = {I: mean_std(list(v.values()))[0] for I, v in lb.items() if v}
    if lb:
        Is = sorted(lb)
        # On top, dashed with crosses: where a planner's line coincides with the bound (cetsp),
        # both stay visible.
        ax.plot(Is, [lb[I] for I in Is], "k--", lw=1.4, marker="x", ms=7, zorder=5, dashes=(4, 4),
                label="lower bound (mean over seeds)")
    else:
        notes.append("Fig. 3: no run carries lower_bound_m; the lower bound is left out.")
    ax.set_xticks(sorted({I for _, I in at_opt}))
    ax.set(xlabel="number of GUs I", ylabel="total flight distance [m]",
           title=f"Fig. 3: flight distance vs I at h* = {h_opt:.2f} m (mean ± std)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    save(fig, out, "fig3_distance_vs_I", written)
    return at_opt


def fig3_split(at_opt, h_opt, out, written, notes, lines):
    """Companion of Fig. 3: mean order and routing parts of the excess over the best known."""
    cells = {k: c for k, c in at_opt.items() if c["split"]}
    if not cells:
        notes.append("Fig. 3 order split left out: no run at h* carries order_excess and routing_excess "
                     "(bench_all with order_split on).")
        return
    planners, Is = order({p for p, _ in cells}), sorted({I for _, I in cells})
    mean = {k: (mean_std([o for o, _ in c["split"]])[0], mean_std([r for _, r in c["split"]])[0])
            for k, c in cells.items()}
    fig, ax = plt.subplots(figsize=(max(6.4, 0.25 * len(planners) * len(Is) + 2), 4.4))
    width = 0.8 / len(planners)
    for j, p in enumerate(planners):
        xs = [k + (j - (len(planners) - 1) / 2) * width for k, I in enumerate(Is) if (p, I) in mean]
        o = [100 * mean[(p, I)][0] for I in Is if (p, I) in mean]
        r = [100 * mean[(p, I)][1] for I in Is if (p, I) in mean]
        col = planner_colour(p)
        ax.bar(xs, o, width, color=col, label=f"{p}: order")
        ax.bar(xs, r, width, bottom=o, color=col, alpha=0.45, hatch="//", edgecolor=col, label=f"{p}: routing")
    ax.set_xticks(range(len(Is)), [str(I) for I in Is])
    ax.set(xlabel="number of GUs I", ylabel="excess over the best known flight [%]",
           title=f"Fig. 3 companion: order (solid) and routing (hatched) excess at h* = {h_opt:.2f} m")
    ax.grid(alpha=0.3, axis="y")
    ax.legend(fontsize=7, ncol=2)
    save(fig, out, "fig3_order_split", written)
    lines += ["## Order / routing split at h*", "",
              "Mean over runs with a split; order = order_excess, routing = (distance - order optimum) / "
              "best known; their sum is the mean excess over the best known flight of the document.", "",
              "| planner | I | order [%] | routing [%] | runs |", "|---|---|---|---|---|"]
    for p in planners:
        for I in Is:
            if (p, I) in mean:
                lines.append(f"| {p} | {I} | {100 * mean[(p, I)][0]:.1f} | {100 * mean[(p, I)][1]:.1f} | "
                             f"{len(cells[(p, I)]['split'])} |")
    lines.append("")


def table(at_opt):
    rows = ["| planner | I | distance [m] mean ± std | served all | mean gap to lower bound | mean plan time [s] |",
            "|---|---|---|---|---|---|"]
    for p in order(q for q, _ in at_opt):
        for I in sorted(I for q, I in at_opt if q == p):
            c = at_opt[(p, I)]
            d = f"{c['mean']:.1f} ± {c['std']:.1f}" if c["mean"] is not None else "none served"
            g = f"{100 * mean_std(c['gap'])[0]:.1f}%" if c["gap"] else "-"
            t = f"{mean_std(c['time'])[0]:.3g}" if c["time"] else "-"
            rows.append(f"| {p} | {I} | {d} | {len(c['d'])}/{c['n']} | {g} | {t} |")
    return rows


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("files", nargs="+", help="bench_all JSON outputs")
    ap.add_argument("--out", required=True, help="folder for the figures, table.md and report.md (created)")
    ap.add_argument("--traj-planner", help="planner drawn in fig2b_trajectory (default: first of "
                    + ", ".join(TRAJ_PREFERENCE) + " with a path)")
    ap.add_argument("--traj-gu-count", type=int, default=10, help="I of the drawn trajectory (default 10)")
    ap.add_argument("--traj-seed", type=int, default=1, help="seed of the drawn trajectory (default 1)")
    ap.add_argument("--smooth", type=int, default=0, help="moving-mean window of Fig. 2(c) (default: episodes/50)")
    args = ap.parse_args(argv)
    try:
        notes, lines, written = [], [], []
        runs, derived, docs = merge(args.files)
        args.h_opt = derived["h_opt_m"]
        os.makedirs(args.out, exist_ok=True)
        cells = cell_stats(runs)
        at_opt = fig3(cells, args.h_opt, args.out, written, notes)
        fig3_split(at_opt, args.h_opt, args.out, written, notes, lines)
        fig2a(cells, args.h_opt, args.out, written, notes, lines)
        fig2b(runs, args, args.out, written, notes)
        fig2c(runs, args, args.out, written, notes, lines)
        write_reports(args, runs, docs, at_opt, written, notes, lines)
    except InputError as e:
        print(f"plot_figures: error: {e}", file=sys.stderr)
        return 2
    except OSError as e:  # a full disk, a folder that cannot be written: the previous outputs stay
        print(f"plot_figures: error: cannot write {e.filename or args.out}: {e.strerror}", file=sys.stderr)
        return 2
    for n in notes:
        print(f"plot_figures: note: {n}", file=sys.stderr)
    for n in written:
        print(f"plot_figures: wrote {os.path.join(args.out, n)}.png/.svg")
    return 0


def write_reports(args, runs, docs, at_opt, written, notes, lines):
    rows = table(at_opt) if at_opt else ["(no run at h*)"]
    write_text(os.path.join(args.out, "table.md"), "\n".join(rows) + "\n")
    inputs = [f"- `{os.path.basename(p)}`: profile {d['config'].get('profile', '?')}, "
              f"{len(d['runs'])} runs, planners {', '.join(order({r['planner'] for r in d['runs']}))}; "
              f"{claims.provenance_line(p, d)}" for p, d in zip(args.files, docs)]
    report = (["# Benchmark report", "", "Inputs:", ""] + inputs + ["", "## Figures", ""]
              + [f"![{n}]({n}.png)" for n in written]
              + ["", f"## Fig. 3 table: total flight distance at h* = {args.h_opt:.2f} m", "",
                 "Mean ± std over runs that served every GU; gap = (distance - lower bound) / lower bound.", ""]
              + rows + [""] + lines + ["## Paper claims, measured", ""]
              + (claims.fig3_claims(runs, args.h_opt) or ["- (no planner present)"])
              + ["", "## Notes (left out, never faked)", ""] + ([f"- {n}" for n in notes] or ["- none"]))
    write_text(os.path.join(args.out, "report.md"), "\n".join(report) + "\n")


if __name__ == "__main__":
    sys.exit(main())
