"""results/td3_torch/README.md: td3 (C++) against td3-torch (PyTorch) at 300 episodes, from the
committed documents (the C++ sweeps joined by (I, seed) as `td3_torch.py compare` joins them)."""
from docnumbers.stats import Paired


def _cells(docs):
    cpp = {}
    for d in docs["torch_cpp"]:
        cpp.update({(r["gu_count"], r["seed"]): r for r in d["runs"] if r["planner"] == "td3"})
    torch = {(r["gu_count"], r["seed"]): r for r in docs["torch"]["runs"] if r["planner"] == "td3-torch"}
    return cpp, torch


def _convergence(run):
    import uavvlc  # the planners' rule, bound from C++ (PYTHONPATH=build/python)
    lc = run["info"]["learning_curve"]
    return uavvlc.analyze_curve(lc["episode_return"], lc.get("episode_length", []))["convergence_episode"]


def torch_cells(docs):
    cpp, torch = _cells(docs)
    out = ["| I | seed | td3 served | td3-torch served | td3 distance (m) | td3-torch distance (m) | td3 convergence | td3-torch convergence |",
           "|---|---|---|---|---|---|---|---|"]
    for k in sorted(torch):
        a, b = cpp[k], torch[k]
        out.append(f"| {k[0]} | {k[1]} | {a['served_count']}/{k[0]} | {b['served_count']}/{k[0]} | {a['distance_m']:.1f} | "
                   f"{b['distance_m']:.1f} | {_convergence(a)} | {_convergence(b)} |")
    return "\n".join(out)


def _group(cpp, torch, keys):
    both = [k for k in keys if cpp[k]["served_all"] and torch[k]["served_all"]]
    rel = Paired([torch[k]["distance_m"] / cpp[k]["distance_m"] - 1 for k in both])
    metres = Paired([torch[k]["distance_m"] - cpp[k]["distance_m"] for k in both])
    shorter = sum(torch[k]["distance_m"] < cpp[k]["distance_m"] for k in both)
    longer = sum(torch[k]["distance_m"] > cpp[k]["distance_m"] for k in both)
    metres_text = (f"{metres.mean:+.1f} [{metres.lo:+.1f}, {metres.hi:+.1f}]" if metres.n >= 2 else f"{metres.mean:+.1f}")
    served = (sum(cpp[k]["served_all"] for k in keys), sum(torch[k]["served_all"] for k in keys))
    return rel, metres_text, shorter, longer, served


def torch_paired(docs):
    cpp, torch = _cells(docs)
    keys = sorted(torch)
    groups = [(f"I = {g}, seeds {min(s for i, s in keys if i == g)}..{max(s for i, s in keys if i == g)}",
               [k for k in keys if k[0] == g]) for g in sorted({k[0] for k in keys})] + [(f"all {len(keys)} cells", keys)]
    out = ["Paired, td3-torch against td3, over the cells where both served every GU (the statistic of",
           "[docs/statistics.md](../../docs/statistics.md); the difference in metres with the same t interval):", "",
           "| cells | relative difference, 95% interval, n | difference (m) | torch shorter / longer | served all, td3 / td3-torch |",
           "|---|---|---|---|---|"]
    for name, ks in groups:
        rel, m, sh, lo, (sa, sb) = _group(cpp, torch, ks)
        out.append(f"| {name} | {rel.text()} | {m} | {sh} / {lo} | {sa}/{len(ks)} / {sb}/{len(ks)} |")
    rel, _, sh, _, (sa, sb) = _group(cpp, torch, keys)
    out += ["", f"Both serve every GU in {sa} and {sb} of {len(keys)} trainings. Over all cells the interval "
            f"{'contains 0: no difference is detected' if rel.lo < 0 < rel.hi else 'excludes 0'}; it allows "
            f"td3-torch's paths from {-100 * rel.lo:.1f}% shorter to {100 * rel.hi:.1f}% longer than td3's on "
            f"average. It does not show the two equal: a difference of that size is not excluded."]
    return "\n".join(out)


def torch_e100(docs):
    """The 100-episode comparison at I = 10 (td3_cpp_e100_I10.json, td3_torch_e100_I10.json)."""
    cpp = {(r["gu_count"], r["seed"]): r for r in docs["torch_cpp_e100"]["runs"] if r["planner"] == "td3"}
    torch = {(r["gu_count"], r["seed"]): r for r in docs["torch_e100"]["runs"] if r["planner"] == "td3-torch"}
    keys = sorted(torch)
    rel, m, sh, lo, (sa, sb) = _group(cpp, torch, keys)
    return (f"Seeds {keys[0][1]}..{keys[-1][1]}: both served every GU in {sa}/{len(keys)} and {sb}/{len(keys)}; td3-torch "
            f"against td3: {rel.text()}, in metres {m}; td3-torch shorter in {sh}, longer in {lo}.")
