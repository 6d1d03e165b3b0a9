#!/usr/bin/env python3
"""tools/check_layers.py: passes on the source tree, and fails, naming the file and the include,
on a tree where a lower layer includes an upper one.

Usage: test_check_layers.py SOURCE_DIR
"""
import pathlib
import subprocess
import sys
import tempfile


def run(script, root):
    return subprocess.run([sys.executable, str(script), str(root)], capture_output=True, text=True)


def main():
    src = pathlib.Path(sys.argv[1])
    script = src / "tools" / "check_layers.py"
    ok = run(script, src)
    assert ok.returncode == 0, ok.stdout + ok.stderr
    assert "0 forbidden includes" in ok.stdout, ok.stdout
    cases = [
        ("geom/bad.hpp", '#include "env/scenario.hpp"\n', 'geom may not include "env/scenario.hpp"'),
        ("env/bad.cpp", '#include "planners/planner.hpp"\n', 'env may not include "planners/planner.hpp"'),
        ("planners/x/bad.cpp", '#include "judge/lower_bound.hpp"\n', 'planners may not include "judge/lower_bound.hpp"'),
        ("bench/lib/bad.cpp", '#include "planners/cetsp/x.hpp"\n', 'bench/lib may not include "planners/cetsp/x.hpp"'),
        ("util/bad.hpp", '  #  include "geom/geometry.hpp"\n', 'util may not include "geom/geometry.hpp"'),
    ]
    for rel, text, expect in cases:
        with tempfile.TemporaryDirectory() as tmp:
            f = pathlib.Path(tmp) / rel
            f.parent.mkdir(parents=True)
            f.write_text("// a file\n" + text)
            r = run(script, tmp)
            assert r.returncode == 1, (rel, r.stdout)
            assert f"{rel}:2: {expect}" in r.stdout, (rel, r.stdout)
    with tempfile.TemporaryDirectory() as tmp:  # an allowed include passes
        f = pathlib.Path(tmp) / "judge" / "ok.cpp"
        f.parent.mkdir(parents=True)
        f.write_text('#include "env/mission.hpp"\n#include "geom/touching.hpp"\n#include <vector>\n')
        r = run(script, tmp)
        assert r.returncode == 0, r.stdout
    print("check_layers: every case as expected")


if __name__ == "__main__":
    main()
