"""tools/td3_torch.py trains on UavVlcEnv and its roll-outs are scored by bench_all (smoke)."""
import importlib.util
import json
import os
import sys

import pytest
import uavvlc
from conftest import SOURCE, run

TOOL = os.path.join(SOURCE, "tools", "td3_torch.py")


def torch_version():
    import torch
    return torch.__version__


def test_the_module_and_its_paths_files_carry_provenance(tmp_path):
    p = uavvlc.provenance("x")
    assert p["producer"] == "x" and p["commit"] and p["build"]["vector"]["bits"] in (64, 128, 256, 512)
    f = uavvlc.write_paths(str(tmp_path / "p.json"), [uavvlc.path_entry("mine", 5, 1, [[0, 0], [1, 1]])])
    assert json.loads(open(f).read())["provenance"]["commit"] == p["commit"]


def test_a_few_hundred_training_steps_give_a_scorable_td3_torch_path(bench_all, tmp_path):
    paths, out = tmp_path / "paths.json", tmp_path / "scored.json"
    cmd = [sys.executable, TOOL, "--gu-counts", "5", "--seeds", "1", "--episodes", "4", "--max-steps", "400",
           "--set", "learning_starts=150", "--set", "warmup=150", "--set", "batch=32", "--out", str(paths), "--quiet"]
    r = run(cmd, env=dict(os.environ))
    assert r.returncode == 0, r.stderr
    doc = json.loads(paths.read_text())
    e = doc["paths"][0]
    assert e["planner"] == "td3-torch" and e["info"]["updates"] > 0 and e["info"]["torch_threads"] == 1
    assert e["info"]["episodes_run"] >= 1
    lc = e["info"]["learning_curve"]
    assert len(lc["episode_length"]) == len(lc["episode_return"]) == e["info"]["episodes_run"]
    assert e["info"]["curve"] == uavvlc.analyze_curve(lc["episode_return"], lc["episode_length"])
    # Who made the paths: the bound C++ build's commit and build, the trainer's libraries and settings.
    prov = doc["provenance"]
    assert prov["commit"] and "build" in prov and prov["producer"] == "tools/td3_torch.py"
    assert prov["python"]["torch"] == torch_version() and prov["python"]["torch_threads"] == 1
    assert "blas" in prov["python"] and "environment" in prov["python"]
    assert prov["run"]["td3_params"]["batch"] == 32 and "--episodes" in prov["run"]["argv"]
    r = run([bench_all, "score", str(paths), "--out", str(out), "--quiet"])
    assert r.returncode == 0, r.stderr
    scored = json.loads(out.read_text())
    run_ = scored["runs"][0]
    assert run_["planner"] == "td3-torch" and run_["waypoints"] == len(e["waypoints"])
    assert scored["provenance"]["producer"] == "bench_all score"
    assert scored["provenance"]["paths_provenance"] == prov
    # Resuming skips the finished run.
    r = run(cmd, env=dict(os.environ))
    assert r.returncode == 0 and json.loads(paths.read_text()) == doc


def test_bad_td3_parameters_exit_2_before_training(tmp_path):
    r = run([sys.executable, TOOL, "--set", "reward_form=sum", "--out", str(tmp_path / "p.json")])
    assert r.returncode == 2 and "reward_form" in r.stderr and not (tmp_path / "p.json").exists()
    r = run([sys.executable, TOOL, "--set", "n_step=3", "--out", str(tmp_path / "p.json")])
    assert r.returncode == 2 and "n_step = 3" in r.stderr and not (tmp_path / "p.json").exists()
    r = run([sys.executable, TOOL, "--set", "grad_clip=1", "--out", str(tmp_path / "p.json")])
    assert r.returncode == 2 and "grad_clip = 1" in r.stderr and not (tmp_path / "p.json").exists()


def _tool_module():
    spec = importlib.util.spec_from_file_location("td3_torch", TOOL)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_the_binding_summarises_a_learning_curve_as_the_td3_planner_does(bench_all, tmp_path):
    out = tmp_path / "td3.json"
    r = run([bench_all, "--planners", "td3", "--gu-counts", "5", "--seeds", "1", "--td3-episodes", "30",
             "--quiet", "--out", str(out)])
    assert r.returncode == 0, r.stderr
    info = json.loads(out.read_text())["runs"][0]["info"]
    lc = info["learning_curve"]
    curve = uavvlc.analyze_curve(lc["episode_return"], lc["episode_length"])
    assert curve == info["curve"]
    assert curve["convergence_episode"] == info["convergence_episode"] and curve["window"] == 10
    assert uavvlc.analyze_curve(lc["episode_return"])["convergence_steps"] == -1
    with pytest.raises(ValueError, match="differ in size"):
        uavvlc.analyze_curve([0.0, 1.0], [1])


def test_the_exploration_std_follows_the_planners_schedule_and_floor():
    tool = _tool_module()
    p = uavvlc.planner_params("td3", {"expl_floor": 0.1})
    assert tool.exploration_sigma(p, 0) == 1.0
    assert tool.exploration_sigma(p, 100) == pytest.approx(0.999 ** 100)
    assert tool.exploration_sigma(p, 5000) == 0.1  # 0.999^5000 = 0.0067 is below the floor
    q = uavvlc.planner_params("td3", {"expl_schedule": "budget", "episodes": 800})
    assert tool.exploration_sigma(q, 100) == pytest.approx(0.999 ** 1000)


def test_the_update_timer_reports_a_rate_and_refuses_bad_sizes():
    r = run([sys.executable, TOOL, "updates", "--state-dim", "5", "--hidden", "8", "--buffer", "512", "--seconds", "0.2"],
            env=dict(os.environ))
    assert r.returncode == 0, r.stderr
    fields = dict(kv.split("=") for kv in r.stdout.split())
    assert float(fields["updates_per_s"]) > 0 and fields["hidden"] == "8x8" and fields["batch"] == "256"
    r = run([sys.executable, TOOL, "updates", "--buffer", "10"], env=dict(os.environ))
    assert r.returncode == 2 and "--buffer 10" in r.stderr and "[256, 10000000]" in r.stderr


def test_a_first_evaluation_after_episode_50_is_logged_without_a_best_yet():
    mod = _tool_module()
    lines = []
    entry = mod.train(5, 1, {"episodes": 51, "eval_every": 60, "step_cap": 2, "learning_starts": 100000,
                             "warmup": 100000}, log=lines.append)
    assert any("episode 50" in m and "no evaluation yet" in m for m in lines), lines
    assert entry["info"]["episodes_run"] == 51
