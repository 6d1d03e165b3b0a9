#!/usr/bin/env python3
"""Fails when a source file includes a layer it may not (docs/architecture.md).

Usage: check_layers.py SOURCE_DIR. Reads every .cpp/.hpp/.def under the layered folders,
prints each forbidden `#include "..."` with its file and line, and exits 1 if there is any.
"""
import pathlib
import re
import sys

# Folder -> the folders its files may include (their own always). Lowest layer first.
ALLOWED = {
    "util": [],
    "geom": ["util"],
    "env": ["util", "geom"],
    "planners": ["util", "geom", "env"],
    "judge": ["util", "geom", "env"],
    "bench/lib": ["util", "geom", "env", "judge", "planners/planner.hpp", "planners/registry.hpp"],
    "bench/bench_all.cpp": ["util", "geom", "env", "judge", "bench/lib", "planners/planner.hpp",
                            "planners/registry.hpp"],
    "tools/pendulum": ["util", "planners/td3"],
}
# Reached from nowhere below: micro-benchmarks, tests, fuzz targets, tools and the Python
# module sit on top and may include anything.
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def owner(rel):
    """The most specific ALLOWED key that rel (a path relative to the source dir) falls under."""
    best = None
    for key in ALLOWED:
        if rel == key or rel.startswith(key + "/"):
            if best is None or len(key) > len(best):
                best = key
    return best


def allowed(layer, target):
    if target.startswith(layer + "/") or target == layer:
        return True
    if "/" not in target:  # a generated header (build_info.hpp) or a system-style quote include
        return layer.startswith("bench")
    return any(target == a or target.startswith(a + "/") for a in ALLOWED[layer])


def main():
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".").resolve()
    bad = []
    checked = 0
    for path in sorted(root.rglob("*")):
        if path.suffix not in (".cpp", ".hpp", ".def") or "build" in path.relative_to(root).parts[0]:
            continue
        rel = path.relative_to(root).as_posix()
        layer = owner(rel)
        if layer is None:
            continue
        checked += 1
        for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
            m = INCLUDE.match(line)
            if m and not allowed(layer, m.group(1)):
                bad.append(f"{rel}:{n}: {layer} may not include \"{m.group(1)}\"")
    for b in bad:
        print(b)
    print(f"check_layers: {checked} files, {len(bad)} forbidden includes")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
