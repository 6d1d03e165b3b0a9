"""What plot_figures.py writes: each output beside its place, then renamed (a full disk leaves
the previous file whole), and one colour per planner in every figure."""
import os
import zlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from figures.inputs import PLANNER_ORDER  # noqa: E402

plt.rcParams["svg.hashsalt"] = "uavvlc"  # reproducible SVG ids


def planner_colour(p):
    """One colour per planner in every figure, whatever runs a document holds or their order:
    the known planners by their place in PLANNER_ORDER, any other by a hash of its name."""
    palette = plt.get_cmap("tab20").colors
    k = PLANNER_ORDER.index(p) if p in PLANNER_ORDER else len(PLANNER_ORDER) + zlib.crc32(p.encode()) % 8
    return palette[(2 * k + k // 10) % len(palette)]


def write_atomic(path, write):
    """write(tmp) into a temporary file beside `path`, then a rename: a full disk or a crash
    leaves the previous `path` (or none), never a truncated one."""
    tmp = f"{path}.tmp.{os.getpid()}"
    try:
        write(tmp)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def write_text(path, text):
    def write(tmp):
        with open(tmp, "w", encoding="utf-8") as f:
            f.write(text)
    write_atomic(path, write)


def save(fig, out, name, written):
    try:
        for ext in ("png", "svg"):
            meta = {"Date": None} if ext == "svg" else {"Software": None}
            write_atomic(os.path.join(out, f"{name}.{ext}"),
                         lambda tmp: fig.savefig(tmp, format=ext, dpi=150, bbox_inches="tight", metadata=meta))
    finally:
        plt.close(fig)
    written.append(name)
