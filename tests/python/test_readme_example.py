"""The README's Python example runs as printed (in a scratch folder) and its paths score."""
import json
import os
import re
import sys

import uavvlc
from conftest import SOURCE, run


def readme_example():
    with open(os.path.join(SOURCE, "README.md")) as f:
        text = f.read()
    section = text[text.index("## From Python"):]
    return re.search(r"```python\n(.*?)```", section, re.S).group(1)


def test_the_readme_python_example_runs_and_its_paths_score(bench_all, tmp_path):
    code = readme_example()
    assert len(code.strip().splitlines()) <= 20
    env = dict(os.environ)  # the package this test imports, by absolute path (the example runs elsewhere)
    env["PYTHONPATH"] = os.pathsep.join([os.path.dirname(os.path.dirname(uavvlc.__file__)), env.get("PYTHONPATH", "")])
    r = run([sys.executable, "-c", code], cwd=tmp_path, env=env)
    assert r.returncode == 0, r.stderr
    assert "my-agent" in r.stdout
    out = tmp_path / "my.json"
    r = run([bench_all, "score", str(tmp_path / "paths.json"), "--out", str(out), "--quiet"])
    assert r.returncode == 0, r.stderr
    runs = json.loads(out.read_text())["runs"]
    assert [(x["planner"], x["seed"]) for x in runs] == [("my-agent", 1), ("my-agent", 2)]
