"""The bindings return what bench_all computes: parameters, derived values, scenarios, replays."""
import json
import math
import os
import subprocess
import sys

import numpy as np
import pytest

import uavvlc
from conftest import BUILD, run


def test_preset_parameters_equal_the_config_bench_all_writes(recorded_sweep):
    assert uavvlc.params().to_dict() == recorded_sweep["config"]["env"]
    assert uavvlc.params_from_config(recorded_sweep["config"]).to_dict() == recorded_sweep["config"]["env"]


def test_derived_values_equal_bench_alls(recorded_sweep):
    assert uavvlc.derived(uavvlc.params()) == recorded_sweep["derived"]


def test_scenario_equals_the_record_paths_scenario_of_bench_all(recorded_sweep):
    p = uavvlc.params()
    for run_ in recorded_sweep["runs"]:
        sc = uavvlc.make_scenario(p, run_["gu_count"], run_["seed"], altitude="opt")
        assert sc.to_dict() == run_["scenario"]
        assert sc.altitude_m == run_["altitude_m"]
        np.testing.assert_array_equal(sc.gus, np.array(run_["scenario"]["gus"]))


def test_replay_of_a_flown_path_gives_bench_alls_run(recorded_sweep):
    p = uavvlc.params()
    for run_ in recorded_sweep["runs"]:
        sc = uavvlc.make_scenario(p, run_["gu_count"], run_["seed"])
        r = uavvlc.replay(sc, np.array(run_["flown_path"]))
        for k in ("served_all", "served_count", "slots", "refused_moves"):
            assert r[k] == run_[k], k
        assert r["distance_m"] == pytest.approx(run_["distance_m"], rel=1e-12)
        assert r["flown"].shape == (run_["slots"] + 1, 2)


def test_mission_step_moves_d_max_along_the_heading():
    sc = uavvlc.make_scenario(uavvlc.params(), 10, 1)
    m = uavvlc.Mission(sc)
    out = m.step(math.pi / 4, 1.0)
    assert out["moved_m"] == pytest.approx(sc.d_max_m)
    np.testing.assert_allclose(m.position, [math.sqrt(2), math.sqrt(2)])
    assert m.slots == 1 and m.distance_m == pytest.approx(2.0)
    assert m.served.dtype == np.bool_ and m.served.shape == (10,)
    refused = m.step(math.pi, 1.0)  # west of x = 1.41 leaves the area: refused, the UAV stays
    assert refused["refused"] and m.refused_moves == 1


def test_overrides_are_validated_with_the_key_named():
    with pytest.raises(uavvlc.InputError, match="C_th_bps_hz"):
        uavvlc.params(overrides={"C_th_bps_hz": -1})
    with pytest.raises(uavvlc.InputError, match="no_such_key"):
        uavvlc.params(overrides={"no_such_key": 1})
    with pytest.raises(uavvlc.InputError, match="preset"):
        uavvlc.params("no-such-preset")
    with pytest.raises(uavvlc.InputError, match="config.sweep"):
        uavvlc.params_from_config({"sweep": 3})


def test_bad_scenarios_and_paths_raise_input_errors():
    p = uavvlc.params()
    with pytest.raises(uavvlc.InputError, match="gu_count"):
        uavvlc.make_scenario(p, 0, 1)
    with pytest.raises(uavvlc.InfeasibleError):
        uavvlc.make_scenario(p, 10, 1, altitude=80.0)
    with pytest.raises(uavvlc.InputError, match="altitude"):
        uavvlc.make_scenario(p, 10, 1, altitude="high")
    sc = uavvlc.make_scenario(p, 10, 1)
    with pytest.raises(uavvlc.InputError, match="shape"):
        uavvlc.replay(sc, np.zeros((3, 3)))
    with pytest.raises(uavvlc.InputError, match="segment"):
        uavvlc.replay(sc, np.array([[0.0, 0.0], [np.nan, 1.0]]))


def test_the_module_imports_after_cmake_install(tmp_path):
    r = run(["cmake", "--install", BUILD, "--prefix", str(tmp_path)])
    assert r.returncode == 0, r.stderr
    site = tmp_path / "lib" / "python3" / "dist-packages"
    env = dict(os.environ, PYTHONPATH=str(site), PYTHONDONTWRITEBYTECODE="1")
    code = "import uavvlc, uavvlc.gym; print(uavvlc.__file__); print(uavvlc.make_scenario(uavvlc.params(), 3, 1).gu_count)"
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, cwd=str(tmp_path))
    assert r.returncode == 0, r.stderr
    assert r.stdout.split() == [str(site / "uavvlc" / "__init__.py"), "3"]


def test_param_catalog_is_the_declaration_bench_all_lists(bench_all):
    cat = uavvlc.param_catalog()
    env = {p["name"]: p for p in cat["env"]}
    assert env["K_up"]["type"] == "integer" and env["K_up"]["range"] == [1, 1000]
    assert set(env) == set(uavvlc.params().to_dict())
    assert set(cat["planners"]) == set(uavvlc.planner_names())
    for name, entries in cat["planners"].items():
        assert {p["name"] for p in entries} == set(uavvlc.planner_params(name)), name
    r = run([bench_all, "--list-planners", "--json"])
    assert json.loads(r.stdout) == cat["planners"]
