"""UavVlcEnv is the C++ PheromoneEnv: bit-identical observations and rewards for a recorded
action sequence, and Gymnasium's API."""
import inspect
import json
import math
import re

import numpy as np
import pytest

import uavvlc
from conftest import run
from uavvlc.gym import UavVlcEnv

# (planner, overrides, start): every registered td3 variant, both encodings, both reward forms,
# the guide, a short step cap (truncation) and an exploring start.
CASES = [
    ("td3", {}, None),
    ("td3-paper", {}, None),
    ("td3-plain", {}, None),
    ("td3-large", {}, None),
    ("td3", {"reward_form": "level", "action": "angle", "nearest_k": 5, "rho_guide": 0.2, "P_ob": 2.0}, None),
    ("td3-paper", {"reward_form": "difference", "action": "vector", "nearest_k": 2, "kappa_r_dis": 3.0}, None),
    ("td3", {"step_cap": 40}, (37.5, 61.25)),
]


def c_trace(tool, planner, overrides, gu_count, seed, start, actions):
    sx, sy = ("nan", "nan") if start is None else (repr(start[0]), repr(start[1]))
    text = "".join(f"{a0:.9g} {a1:.9g}\n" for a0, a1 in actions)
    r = run([tool, planner, str(gu_count), str(seed), json.dumps(overrides), sx, sy], input=text)
    assert r.returncode == 0, r.stderr
    lines = r.stdout.split("\n")
    obs = [np.array([float.fromhex(x) for x in lines[0].split()[1:]], np.float32)]
    steps = []
    for line in lines[1:]:
        if not line:
            continue
        f = line.split()
        steps.append((np.float32(float.fromhex(f[1])), f[2] == "1", f[3] == "1"))
        obs.append(np.array([float.fromhex(x) for x in f[4:]], np.float32))
    return obs, steps


def bits(x):
    return np.asarray(x, np.float32).view(np.uint32)


@pytest.mark.parametrize("planner,overrides,start", CASES)
def test_recorded_actions_give_bit_identical_observations_and_rewards(trace_tool, planner, overrides, start):
    gu_count, seed = 8, 3
    actions = np.random.default_rng(11).uniform(-1.0, 1.0, (120, 2)).astype(np.float32)
    actions[::7] = [0.9, 0.95]  # long runs in one direction reach the boundary (refused moves)
    c_obs, c_steps = c_trace(trace_tool, planner, overrides, gu_count, seed, start, actions)
    env = UavVlcEnv(gu_count, seed, planner=planner, planner_params=overrides)
    obs, _ = env.reset(options={"start": start})
    np.testing.assert_array_equal(bits(obs), bits(c_obs[0]))
    for k, (reward_c, term_c, trunc_c) in enumerate(c_steps):
        obs, reward, term, trunc, _ = env.step(actions[k])
        np.testing.assert_array_equal(bits(obs), bits(c_obs[k + 1]), err_msg=f"step {k}")
        assert bits(reward) == bits(reward_c), f"step {k}"
        assert (term, trunc) == (term_c, trunc_c)
    assert len(c_steps) > 30


def nearest_unserved_action(env):
    pos, gus, served = env._env.position, env.scenario.gus, env._env.served
    todo = gus[~served]
    d = todo - pos
    target = d[np.argmin(np.hypot(d[:, 0], d[:, 1]))]
    return (target / max(np.hypot(*target), 1e-9)).astype(np.float32)


def test_reset_and_step_follow_gymnasiums_signatures_and_types():
    env = UavVlcEnv(6, 2)
    sig = inspect.signature(env.reset)
    assert sig.parameters["seed"].kind is inspect.Parameter.KEYWORD_ONLY and sig.parameters["seed"].default is None
    assert sig.parameters["options"].kind is inspect.Parameter.KEYWORD_ONLY
    obs, info = env.reset(seed=0)
    assert isinstance(info, dict)
    assert obs.dtype == np.float32 and obs.shape == env.observation_space.shape
    assert env.observation_space.dtype == np.float32 and env.action_space.dtype == np.float32
    assert env.action_space.shape == (2,)
    np.testing.assert_array_equal(env.action_space.low, [-1, -1])
    np.testing.assert_array_equal(env.action_space.high, [1, 1])
    out = env.step(env.action_space.sample())
    assert len(out) == 5
    o, r, term, trunc, info = out
    assert o.dtype == np.float32 and type(r) is float and type(term) is bool and type(trunc) is bool
    assert env.observation_space.contains(o)


def test_both_encodings_have_their_state_sizes_and_bounds():
    paper, ours = UavVlcEnv(7, 1, planner="td3-paper"), UavVlcEnv(7, 1, planner="td3")
    assert paper.observation_space.shape == (2 * 7 + 3,)
    assert ours.observation_space.shape == (2 * 7 + 3 + 3 * 3,)
    assert ours.observation_space.low[2 * 7 + 2] == -1.0 and ours.observation_space.high[2 * 7 + 2] == 1.0


def test_completion_terminates_without_truncating_and_ends_the_episode():
    env = UavVlcEnv(5, 4)
    obs, info = env.reset(seed=1)
    for _ in range(env.step_cap):
        obs, r, term, trunc, info = env.step(nearest_unserved_action(env))
        assert env.observation_space.contains(obs)
        if term or trunc:
            break
    assert term and not trunc and info["complete"] and info["served_count"] == 5
    with pytest.raises(RuntimeError, match="reset"):
        env.step(np.zeros(2, np.float32))


def test_the_step_cap_truncates_without_terminating():
    env = UavVlcEnv(5, 4, planner_params={"step_cap": 7})
    env.reset()
    for k in range(7):
        _, _, term, trunc, _ = env.step(np.zeros(2, np.float32))  # the vector action (0, 0) hovers
        assert not term and trunc == (k == 6)


def test_reset_with_a_seed_is_deterministic():
    env = UavVlcEnv(6, 2, random_start=1.0)
    a, _ = env.reset(seed=42)
    b, _ = env.reset(seed=42)
    c, _ = env.reset(seed=43)
    np.testing.assert_array_equal(a, b)
    assert not np.array_equal(a, c)
    x, _ = UavVlcEnv(6, 2).reset(seed=42)
    y, _ = UavVlcEnv(6, 2).reset(seed=7)
    np.testing.assert_array_equal(x, y)  # no exploring starts: the scenario's start always


def test_render_returns_an_rgb_array_that_shows_the_flight():
    env = UavVlcEnv(5, 4, render_mode="rgb_array")
    env.reset()
    first = env.render()
    assert first.shape == (256, 256, 3) and first.dtype == np.uint8
    for _ in range(20):
        env.step(np.array([1.0, 1.0], np.float32))
    assert not np.array_equal(first, env.render())
    assert UavVlcEnv(5, 4).render() is None


def test_bad_environment_arguments_are_named():
    with pytest.raises(uavvlc.InputError, match="not a td3 planner"):
        UavVlcEnv(5, 1, planner="scan")
    with pytest.raises(uavvlc.InputError, match="reward_form"):
        UavVlcEnv(5, 1, planner_params={"reward_form": "sum"})
    with pytest.raises(ValueError, match="render_mode"):
        UavVlcEnv(5, 1, render_mode="human")
    env = UavVlcEnv(5, 1)
    env.reset()
    with pytest.raises(ValueError, match="action"):
        env.step(np.zeros(3))


def test_gymnasium_accepts_the_environment_when_installed():
    gymnasium = pytest.importorskip("gymnasium")
    from gymnasium.utils.env_checker import check_env
    env = UavVlcEnv(5, 1)
    assert isinstance(env, gymnasium.Env)
    check_env(env, skip_render_check=True)


def test_info_carries_per_gu_served_and_covered_flags_as_the_judge_sees_them():
    env = UavVlcEnv(6, 2)
    obs, info = env.reset(seed=1)
    path = [info["position"]]
    for _ in range(60):
        obs, r, term, trunc, info = env.step(nearest_unserved_action(env))
        path.append(info["position"])
        assert info["served"].shape == (6,) and info["covered"].shape == (6,)
        assert int(info["served"].sum()) == info["served_count"]
        # A separate judge flying the same slot ends agrees GU by GU.
        m = uavvlc.Mission(env.scenario)
        for a, b in zip(path, path[1:]):
            m.move(float(b[0] - a[0]), float(b[1] - a[1]))
        assert list(m.served) == list(info["served"]) and list(m.covered) == list(info["covered"])
        if term or trunc:
            break
    assert info["served"].all() == info["complete"]


@pytest.mark.parametrize("action", [[float("nan"), 0.0], [0.0, float("inf")], np.array([np.nan, np.nan], np.float32)])
def test_a_non_finite_action_is_refused_naming_it(action):
    env = UavVlcEnv(gu_count=5, seed=1)
    env.reset()
    with pytest.raises(ValueError, match=re.escape("action = [") + ".*must be 2 finite numbers in \\[-1, 1\\]"):
        env.step(action)
    assert env._env.steps == 0 and math.isfinite(env._env.distance_m)  # nothing flown


@pytest.mark.parametrize("start", [(float("nan"), 1.0), (1.0, float("inf")), (-1.0, 5.0), (5.0, 100.5)])
def test_a_non_finite_or_outside_start_is_refused_naming_it(start):
    env = UavVlcEnv(gu_count=5, seed=1)
    with pytest.raises(ValueError, match=re.escape("start = (") + ".*must be finite coordinates in \\[0, 100"):
        env.reset(options={"start": start})


@pytest.mark.parametrize("seed", [0, -1, 100001])
def test_the_environment_takes_the_seeds_bench_all_score_takes(seed):
    with pytest.raises(ValueError, match=re.escape(f"seed = {seed}: must be an integer in [1, 100000]")):
        UavVlcEnv(gu_count=5, seed=seed)
