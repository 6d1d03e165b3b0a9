"""UavVlcEnv: the td3 planners' environment (planners/td3/pheromone_env.*) behind Gymnasium's API.

State, action mapping, reward, termination and truncation are the C++ PheromoneEnv's, bound,
not rewritten: `planner` ("td3", "td3-plain", "td3-large", "td3-paper") and `planner_params`
(any of that planner's parameters, e.g. {"reward_form": "level", "action": "angle",
"nearest_k": 0}) choose the reward options and the encoding exactly as
`--set planners.td3.KEY=VALUE` does for bench_all.

When `gymnasium` is importable the class derives from gymnasium.Env and uses
gymnasium.spaces.Box; otherwise it provides the same attributes itself (Debian 12 has no
gymnasium package).
"""
import numpy as np

from uavvlc import _core

try:  # optional: the module works without it
    import gymnasium as _gymnasium
    from gymnasium.spaces import Box
    _Base = _gymnasium.Env
except ImportError:  # pragma: no cover - depends on the machine
    _gymnasium = None
    _Base = object

    class Box:
        """The subset of gymnasium.spaces.Box this environment uses (float32 boxes)."""

        def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
            self.dtype = np.dtype(dtype)
            shape = tuple(shape) if shape is not None else np.shape(low)
            self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), shape).copy()
            self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), shape).copy()
            self.shape = shape
            self.np_random = np.random.default_rng(seed)

        def seed(self, seed=None):
            self.np_random = np.random.default_rng(seed)
            return [seed]

        def sample(self):
            return self.np_random.uniform(self.low, self.high).astype(self.dtype)

        def contains(self, x):
            x = np.asarray(x)
            return x.shape == self.shape and np.can_cast(x.dtype, self.dtype) and bool(
                np.all(x >= self.low) and np.all(x <= self.high))

        def __repr__(self):
            return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"


def _observation_bounds(gu_count, nearest_k):
    """Bounds of PheromoneEnv's state: b_i, c_i in {0, 1}; w / D in [0, 1]; r_tanh(zeta) in
    (-1, 1); per nearest GU (dx / D, dy / D) in [-1, 1] and a presence flag in {0, 1}."""
    n = 2 * gu_count + 3 + 3 * nearest_k
    low, high = np.zeros(n, np.float32), np.ones(n, np.float32)
    low[2 * gu_count + 2] = -1.0
    for q in range(nearest_k):
        low[2 * gu_count + 3 + 3 * q: 2 * gu_count + 5 + 3 * q] = -1.0
    return low, high


class UavVlcEnv(_Base):
    """One scenario (seed, I, altitude) of the suite as a Gymnasium environment.

    terminated: the mission is complete (every GU served); truncated: the step cap
    (planner parameter `step_cap`) is reached first. `random_start` in [0, 1] is the fraction
    of resets that start at a uniform random position (the td3 planner's exploring starts);
    reset(options={"start": (x, y)}) starts at a given position.

    `env.scenario` is the scenario flown (uavvlc.Scenario: area_m, start, gus, service_radius_m,
    reception_radius_m, d_max_m, K_up, seed). Every `info` holds distance_m, served_count,
    complete, slots, zeta, position, and per GU (in index order) `served` (served so far) and
    `covered` (inside its service disk at this slot end), NumPy bool arrays of length I.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 20}

    def __init__(self, gu_count=10, seed=1, altitude="opt", preset="paper-calibrated", env=None, planner="td3",
                 planner_params=None, random_start=0.0, render_mode=None, scenario=None):
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode = {render_mode!r}: must be None or 'rgb_array'")
        if not 0.0 <= float(random_start) <= 1.0:
            raise ValueError(f"random_start = {random_start}: must be in [0, 1]")
        self.render_mode = render_mode
        self.random_start = float(random_start)
        self.params = _core.params(preset, env)
        self.scenario = scenario if scenario is not None else _core.make_scenario(self.params, gu_count, seed, altitude)
        self._env = _core.PheromoneEnv(self.scenario, planner, planner_params)
        self.planner_params = self._env.params
        self.step_cap = self.planner_params["step_cap"]
        k = min(self.planner_params["nearest_k"], self.scenario.gu_count)
        low, high = _observation_bounds(self.scenario.gu_count, k)
        self.observation_space = Box(low, high, dtype=np.float32)
        self.action_space = Box(-1.0, 1.0, shape=(2,), dtype=np.float32)
        self._rng = np.random.default_rng()
        self._trail = []
        self._done = True

    # gymnasium.Env supplies np_random; the stand-in keeps its own generator.
    def _generator(self, seed):
        if _gymnasium is not None:
            super().reset(seed=seed)
            return self.np_random
        if seed is not None:
            self._rng = np.random.default_rng(seed)
        return self._rng

    def _info(self):
        e = self._env
        return {"distance_m": e.distance_m, "served_count": e.served_count, "complete": e.complete,
                "slots": e.steps, "zeta": e.zeta, "position": e.position, "served": e.served, "covered": e.covered}

    def reset(self, *, seed=None, options=None):
        rng = self._generator(seed)
        start = None if not options else options.get("start")
        if start is None and self.random_start > 0.0 and rng.random() < self.random_start:
            d = self.scenario.area_m
            start = (rng.uniform(0.0, d), rng.uniform(0.0, d))
        obs = self._env.reset(None if start is None else (float(start[0]), float(start[1])))
        self._trail = [self._env.position]
        self._done = self._env.complete  # a GU under the start can complete the mission at slot 0
        return obs, self._info()

    def step(self, action):
        a = np.asarray(action, dtype=np.float32).reshape(-1)
        if a.shape != (2,):
            raise ValueError(f"action: shape {np.shape(action)}, must be (2,) in [-1, 1]")
        if self._done:
            raise RuntimeError("step() after the episode ended: call reset() first")
        obs, reward, terminated, truncated, slot = self._env.step(a)
        self._trail.append(self._env.position)
        self._done = terminated or truncated
        info = self._info()
        info["slot"] = slot
        return obs, float(reward), bool(terminated), bool(truncated), info

    def render(self, size=256):
        """An RGB image (size x size x 3, uint8): GUs as service disks (red unserved, green
        served), the flown trail in blue, the UAV in black; y grows upwards."""
        if self.render_mode != "rgb_array":
            return None
        d = self.scenario.area_m
        img = np.full((size, size, 3), 255, np.uint8)
        ys, xs = np.mgrid[0:size, 0:size]
        px = (xs + 0.5) * d / size
        py = (size - 1 - ys + 0.5) * d / size
        served = self._env.served
        r = max(self.scenario.service_radius_m, 1.5 * d / size)
        for (gx, gy), s in zip(self.scenario.gus, served):
            mask = (px - gx) ** 2 + (py - gy) ** 2 <= r * r
            img[mask] = (60, 180, 75) if s else (230, 25, 75)

        def to_px(p):
            return (int(np.clip(p[0] / d * size, 0, size - 1)), int(np.clip(size - 1 - p[1] / d * size, 0, size - 1)))

        for p in self._trail:
            c, rr = to_px(p)
            img[rr, c] = (0, 90, 220)
        c, rr = to_px(self._env.position)
        img[max(rr - 2, 0):rr + 3, max(c - 2, 0):c + 3] = (0, 0, 0)
        return img

    def close(self):
        pass
