"""bench_all score: external paths judged by the replay, as a normal uavvlc.bench/1 document."""
import json
import os
import re

import numpy as np
import pytest

import uavvlc
from conftest import run

SAME = ("gu_count", "altitude_m", "seed", "served_all", "served_count", "slots", "refused_moves",
        "service_radius_m", "reception_radius_m", "lower_bound_m", "lower_bound")


def entries_of(sweep):
    return [uavvlc.path_entry(r["planner"], r["gu_count"], r["seed"], r["flown_path"], plan_time_s=r["plan_time_s"],
                              status=r["status"], info=r["info"]) for r in sweep["runs"]]


def score_cli(bench_all, tmp_path, doc, *extra):
    paths, out = tmp_path / "paths.json", tmp_path / "out.json"
    paths.write_text(doc if isinstance(doc, str) else json.dumps(doc))
    r = run([bench_all, "score", str(paths), "--out", str(out), *extra])
    return r, out


def test_a_path_bench_all_flew_scored_again_gives_the_same_run(bench_all, recorded_sweep, tmp_path):
    file = tmp_path / "flown.json"
    uavvlc.write_paths(str(file), entries_of(recorded_sweep))
    out = tmp_path / "scored.json"
    r = run([bench_all, "score", str(file), "--out", str(out)])
    assert r.returncode == 0, r.stderr
    doc = json.loads(out.read_text())
    assert doc["schema"] == "uavvlc.bench/1" and doc["derived"] == recorded_sweep["derived"]
    assert len(doc["runs"]) == len(recorded_sweep["runs"])
    for got, want in zip(doc["runs"], recorded_sweep["runs"]):
        assert want["refused_moves"] == 0  # the flown path drops refused (zero-length) slots
        for k in SAME + ("planner", "status", "info", "plan_time_s"):
            assert got[k] == want[k], k
        assert got["distance_m"] == pytest.approx(want["distance_m"], rel=1e-12)
        assert got["gap"] == pytest.approx(want["gap"], rel=1e-9)
    assert [s["planner"] for s in doc["summary"]] == [s["planner"] for s in recorded_sweep["summary"]]
    assert doc["config"]["sweep"]["planners"] == recorded_sweep["config"]["sweep"]["planners"]
    assert doc["gap_by_planner"].keys() == recorded_sweep["gap_by_planner"].keys()


def test_the_in_process_score_equals_the_command(bench_all, recorded_sweep, tmp_path):
    entries = entries_of(recorded_sweep)[:2]
    doc = uavvlc.score(entries)
    r, out = score_cli(bench_all, tmp_path, uavvlc.paths_document(entries))
    assert r.returncode == 0, r.stderr
    assert json.loads(out.read_text())["runs"] == doc["runs"]


def good_doc():
    sc = uavvlc.make_scenario(uavvlc.params(), 4, 1)
    return {"schema": "uavvlc.paths/1",
            "paths": [uavvlc.path_entry("mine", 4, 1, [sc.start, [50.0, 50.0], [90.0, 10.0]])]}


def test_an_external_planner_gets_lower_bound_gap_and_summary(bench_all, tmp_path):
    r, out = score_cli(bench_all, tmp_path, good_doc())
    assert r.returncode == 0, r.stderr
    doc = json.loads(out.read_text())
    run_ = doc["runs"][0]
    assert run_["planner"] == "mine" and run_["lower_bound_m"] > 0 and run_["status"] == "approximate"
    assert doc["summary"][0]["planner"] == "mine" and "mine" in r.stdout


def bad(mutate):
    doc = good_doc()
    mutate(doc)
    return doc


BAD = [
    ("outside", lambda d: d["paths"][0]["waypoints"].__setitem__(2, [101.0, 3.0]), "paths[0].waypoints[2]"),
    ("negative", lambda d: d["paths"][0]["waypoints"].__setitem__(1, [5.0, -0.5]), "outside the area"),
    ("start", lambda d: d["paths"][0]["waypoints"].__setitem__(0, [1.0, 0.0]), "paths[0].waypoints[0]: the path must start"),
    ("config", lambda d: d.__setitem__("config", {"env": {"C_th": 3}}), "C_th"),
    ("config key", lambda d: d.__setitem__("config", {"sweep": {}}), "config.sweep"),
    ("preset", lambda d: d.__setitem__("config", {"preset": "nope"}), "preset"),
    ("gu_count", lambda d: d["paths"][0].__setitem__("gu_count", 0), "paths[0].gu_count"),
    ("seed", lambda d: d["paths"][0].__setitem__("seed", "1"), "paths[0].seed"),
    ("altitude", lambda d: d["paths"][0].__setitem__("altitude", 90.0), "paths[0].altitude"),
    ("planner", lambda d: d["paths"][0].pop("planner"), "paths[0].planner"),
    ("key", lambda d: d["paths"][0].__setitem__("colour", 1), "paths[0].colour"),
    ("status", lambda d: d["paths"][0].__setitem__("status", "great"), "paths[0].status"),
    ("repeat", lambda d: d["paths"].append(dict(d["paths"][0])), "paths[1]: repeats"),
    ("schema", lambda d: d.__setitem__("schema", "uavvlc.bench/1"), "schema"),
    ("empty", lambda d: d.__setitem__("paths", []), "paths"),
]


@pytest.mark.parametrize("name,mutate,message", BAD, ids=[b[0] for b in BAD])
def test_bad_entries_exit_2_naming_entry_and_field_and_write_nothing(bench_all, tmp_path, name, mutate, message):
    doc = bad(mutate)
    r, out = score_cli(bench_all, tmp_path, doc)
    assert r.returncode == 2, r.stderr
    assert message in r.stderr
    assert not out.exists()
    with pytest.raises(uavvlc.InputError, match=re.escape(message)):
        uavvlc.score_paths(doc)  # the same rules in process


def test_a_later_bad_entry_fails_before_any_run_is_written(bench_all, tmp_path):
    doc = good_doc()
    doc["paths"].append(uavvlc.path_entry("mine", 5, 1, [[0.0, 0.0], [150.0, 1.0]]))
    r, out = score_cli(bench_all, tmp_path, doc)
    assert r.returncode == 2 and "paths[1].waypoints[1]" in r.stderr and not out.exists()


def test_non_finite_coordinates_are_refused_by_entry_and_field_in_process():
    for bad_value, text in ((float("nan"), "NaN"), (float("inf"), "Infinity")):
        doc = good_doc()
        doc["paths"][0]["waypoints"][1] = [bad_value, 3.0]
        message = f"paths[0].waypoints[1][0]: {text} is not a number; allowed: finite coordinates in [0, 100]"
        with pytest.raises(uavvlc.InputError, match=re.escape(message)):
            uavvlc.score_paths(doc)


def test_write_paths_refuses_nan_naming_the_entry(tmp_path):
    e = uavvlc.path_entry("mine", 4, 1, [[0.0, 0.0], [float("nan"), 1.0]])
    with pytest.raises(ValueError, match=re.escape("paths[0].waypoints[1][0]: NaN is not a number")):
        uavvlc.write_paths(str(tmp_path / "p.json"), [e])
    assert os.listdir(tmp_path) == []


def test_write_paths_refuses_nan_or_infinity_anywhere_before_writing(tmp_path):
    good = uavvlc.path_entry("mine", 4, 1, [[0.0, 0.0], [1.0, 1.0]])
    for entry, where in ((uavvlc.path_entry("mine", 4, 2, [[0.0, 0.0]], plan_time_s=float("inf")), "paths[1].plan_time_s: Infinity"),
                         (uavvlc.path_entry("mine", 4, 2, [[0.0, 0.0]], info={"loss": [1.0, float("-inf")]}),
                          "paths[1].info.loss[1]: -Infinity")):
        with pytest.raises(ValueError, match=re.escape(where + " is not a number")):
            uavvlc.write_paths(str(tmp_path / "p.json"), [good, entry])
        assert os.listdir(tmp_path) == []
    with pytest.raises(ValueError, match=re.escape("config.env.D_m: NaN is not a number")):
        uavvlc.write_paths(str(tmp_path / "p.json"), [good], env={"D_m": float("nan")})
    assert os.listdir(tmp_path) == []


def test_a_nan_written_by_json_dump_exits_2_naming_the_entry_and_field(bench_all, tmp_path):
    doc = good_doc()
    doc["paths"].append(uavvlc.path_entry("mine", 4, 2, [[0.0, 0.0], [5.0, 5.0], [float("nan"), 3.0]]))
    r, out = score_cli(bench_all, tmp_path, json.dumps(doc))  # Python's default: allow_nan=True writes NaN
    assert r.returncode == 2, r.stderr
    assert "paths[1].waypoints[2][0]: NaN is not a number; allowed: finite coordinates in [0, 100]" in r.stderr
    assert not out.exists()


def test_overflowing_numbers_are_malformed_json_exit_2(bench_all, tmp_path):
    r, out = score_cli(bench_all, tmp_path, '{"schema": "uavvlc.paths/1", "paths": [1e999]}')
    assert r.returncode == 2 and "malformed JSON" in r.stderr and not out.exists()


def test_write_paths_takes_numpy_arrays_and_writes_what_score_accepts(bench_all, tmp_path):
    pts = np.array([[0.0, 0.0], [50.0, 50.0], [100.0, 100.0]], dtype=np.float32)
    entry = {"planner": "mine", "gu_count": np.int64(4), "altitude": "opt", "seed": 1, "waypoints": pts,
             "plan_time_s": np.float64(0.5)}
    file = tmp_path / "p.json"
    uavvlc.write_paths(str(file), [entry, uavvlc.path_entry("mine", 4, 2, pts)])
    r = run([bench_all, "score", str(file), "--out", str(tmp_path / "s.json"), "--quiet"])
    assert r.returncode == 0, r.stderr


def test_write_paths_refuses_what_score_would_refuse_and_writes_nothing(tmp_path):
    outside = uavvlc.path_entry("mine", 4, 1, [[0.0, 0.0], [101.0, 3.0]])
    with pytest.raises(ValueError, match=re.escape("paths[0].waypoints[1]")):
        uavvlc.write_paths(str(tmp_path / "p.json"), [outside])
    with pytest.raises(ValueError, match=re.escape("paths[0].seed")):
        uavvlc.write_paths(str(tmp_path / "p.json"), [dict(outside, seed=0, waypoints=[[0.0, 0.0]])])
    assert os.listdir(tmp_path) == []


def test_write_paths_creates_the_file_with_the_umask_like_every_output(tmp_path):
    old = os.umask(0o022)
    try:
        uavvlc.write_paths(str(tmp_path / "p.json"), [uavvlc.path_entry("mine", 4, 1, [[0.0, 0.0]])])
    finally:
        os.umask(old)
    assert os.stat(tmp_path / "p.json").st_mode & 0o777 == 0o644
