#!/usr/bin/env python3
"""td3-torch: TD3 (Fujimoto, van Hoof, Meger 2018, the authors' TD3.py) in PyTorch, trained on
uavvlc.gym.UavVlcEnv with the C++ `td3` planner's defaults, read from that planner's declared
parameters through the binding (network sizes, noise, warm-up, budget, exploring starts,
best-snapshot selection). Writes its greedy roll-outs as a paths file for
`bench_all score PATHS.json --out OUT.json` (planner name `td3-torch`).

    PYTHONPATH=build/python /usr/bin/python3 tools/td3_torch.py --gu-counts 10,20,30 --seeds 5 \
        --out paths.json
    build/bench_all score paths.json --out td3_torch.json

The paths file is rewritten after every run, and runs already in it are skipped (--resume is
the default), so an interrupted sweep loses at most the run in progress.

    PYTHONPATH=build/python /usr/bin/python3 tools/td3_torch.py updates --state-dim 72 --hidden 256

times the same update on a full buffer of random transitions (micro_bench's BM_Td3Update in
PyTorch) and prints updates_per_s; `compare` joins C++ and torch runs (see compare()).
Exit codes: 0 done, 2 bad input, 130 interrupted.
"""
import argparse
import copy
import json
import os
import sys
import time

# One thread means one: the BLAS behind Debian's torch and NumPy otherwise starts a thread per
# core, which spins beside the torch thread (measured: 6.0 vs 3.0 ms CPU per update).
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS", "BLIS_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import numpy as np  # noqa: E402 (after the thread settings)
import torch
import torch.nn.functional as F
from torch import nn

import uavvlc
from uavvlc.gym import UavVlcEnv

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from td3_torch_report import PLANNER, blas_kernel, compare, provenance  # noqa: E402 (the peer's record)



class Actor(nn.Module):
    """pi(s): ReLU hidden layers, tanh output in [-1, 1]^2 (TD3.py's Actor, max_action = 1)."""

    def __init__(self, sd, ad, hidden):
        super().__init__()
        dims = [sd] + hidden
        self.hidden = nn.ModuleList(nn.Linear(a, b) for a, b in zip(dims, dims[1:]))
        self.out = nn.Linear(dims[-1], ad)

    def forward(self, s):
        for layer in self.hidden:
            s = F.relu(layer(s))
        return torch.tanh(self.out(s))


class Critic(nn.Module):
    """Twin Q(s, a) networks (TD3.py's Critic)."""

    def __init__(self, sd, ad, hidden):
        super().__init__()

        def q():
            dims = [sd + ad] + hidden
            layers = []
            for a, b in zip(dims, dims[1:]):
                layers += [nn.Linear(a, b), nn.ReLU()]
            return nn.Sequential(*layers, nn.Linear(dims[-1], 1))

        self.q1, self.q2 = q(), q()

    def forward(self, s, a):
        sa = torch.cat([s, a], 1)
        return self.q1(sa), self.q2(sa)


class Td3:
    """TD3.train() of the reference: clipped double Q, target smoothing, delayed actor and
    soft target updates."""

    def __init__(self, sd, ad, p):
        hidden = [int(x) for x in p["hidden"].split(",")]
        self.actor = Actor(sd, ad, hidden)
        self.actor_t = copy.deepcopy(self.actor)
        self.critic = Critic(sd, ad, hidden)
        self.critic_t = copy.deepcopy(self.critic)
        self.opt_a = torch.optim.Adam(self.actor.parameters(), lr=p["lr"])
        self.opt_c = torch.optim.Adam(self.critic.parameters(), lr=p["lr"])
        self.p = p
        self.it = 0
        cap = p["buffer_capacity"]
        self.S = np.zeros((cap, sd), np.float32)
        self.A = np.zeros((cap, ad), np.float32)
        self.R = np.zeros((cap, 1), np.float32)
        self.S2 = np.zeros((cap, sd), np.float32)
        self.ND = np.zeros((cap, 1), np.float32)
        self.size = self.next = 0

    def remember(self, s, a, r, s2, done):
        i = self.next
        self.S[i], self.A[i], self.R[i], self.S2[i], self.ND[i] = s, a, r, s2, 0.0 if done else 1.0
        self.next = (i + 1) % len(self.S)
        self.size = min(self.size + 1, len(self.S))

    def act(self, s):
        with torch.no_grad():
            return self.actor(torch.from_numpy(s).unsqueeze(0))[0].numpy()

    def update(self, rng):
        p = self.p
        self.it += 1
        idx = rng.integers(0, self.size, size=p["batch"])
        s, a, r, s2, nd = (torch.from_numpy(x[idx]) for x in (self.S, self.A, self.R, self.S2, self.ND))
        with torch.no_grad():
            noise = (torch.randn_like(a) * p["policy_noise"]).clamp(-p["noise_clip"], p["noise_clip"])
            a2 = (self.actor_t(s2) + noise).clamp(-1.0, 1.0)
            q1t, q2t = self.critic_t(s2, a2)
            y = r + nd * p["gamma"] * torch.min(q1t, q2t)
        q1, q2 = self.critic(s, a)
        loss = F.mse_loss(q1, y) + F.mse_loss(q2, y)
        self.opt_c.zero_grad()
        loss.backward()
        self.opt_c.step()
        if self.it % p["policy_delay"] == 0:
            actor_loss = -self.critic(s, self.actor(s))[0].mean()
            self.opt_a.zero_grad()
            actor_loss.backward()
            self.opt_a.step()
            with torch.no_grad():
                for net, tgt in ((self.critic, self.critic_t), (self.actor, self.actor_t)):
                    for w, wt in zip(net.parameters(), tgt.parameters()):
                        wt.mul_(1.0 - p["tau"]).add_(p["tau"] * w)


def greedy_rollout(actor, env):
    """The policy without noise from the scenario's start, until completion or the step cap."""
    s, info = env.reset(options={"start": None})
    path = [info["position"]]
    done = info["complete"]
    with torch.no_grad():
        while not done:
            a = actor(torch.from_numpy(s).unsqueeze(0))[0].numpy()
            s, _, term, trunc, info = env.step(a)
            path.append(info["position"])
            done = term or trunc
    return {"path": np.array(path), "served": info["served_count"], "complete": info["complete"],
            "distance_m": info["distance_m"]}


def better(a, b):
    """More GUs served, then shorter (the C++ planner's selection rule)."""
    if a["served"] != b["served"]:
        return a["served"] > b["served"]
    return a["distance_m"] < b["distance_m"]


def exploration_sigma(p, ep):
    """Exploration std of episode ep: max(expl_floor, expl_noise * expl_decay^k), k = ep, or
    ep * 8000 / episodes under expl_schedule = budget (the C++ planner's sigma)."""
    k = ep * 8000.0 / p["episodes"] if p["expl_schedule"] == "budget" else float(ep)
    return max(p["expl_floor"], p["expl_noise"] * p["expl_decay"] ** k)


def explore_action(agent, s, sigma, rng, p, vector, transitions):
    """Warm-up: uniform actions; then pi(s) + N(0, sigma^2), clipped to the box (or the heading
    wrapped, heading_noise = wrap under the angle action), as the C++ planner does."""
    if transitions < p["warmup"]:
        return rng.uniform(-1.0, 1.0, 2).astype(np.float32)
    a = agent.act(s) + sigma * rng.standard_normal(2)
    a[1] = np.clip(a[1], -1.0, 1.0)
    if p["heading_noise"] == "wrap" and not vector:
        a[0] = (a[0] + 1.0) % 2.0 - 1.0
    else:
        a[0] = np.clip(a[0], -1.0, 1.0)
    return a.astype(np.float32)


def run_episode(agent, env, start, sigma, rng, p, vector, transitions):
    """One training episode (the authors' TD3.py loop): returns its return, its slots and the
    transition count after it."""
    s, info = env.reset(options={"start": start})
    ret, done = 0.0, info["complete"]
    while not done:
        a = explore_action(agent, s, sigma, rng, p, vector, transitions)
        transitions += 1
        s2, r, term, trunc, info = env.step(a)
        agent.remember(s, a, r, s2, term or (trunc and p["at_cap"] == "terminal"))  # at_cap = bootstrap: truncation bootstraps
        for _ in range(p["updates_per_step"]):
            if agent.size > p["learning_starts"]:
                agent.update(rng)
        ret += r
        s, done = s2, term or trunc
    return ret, info["slots"], transitions


def train(gu_count, seed, overrides=None, max_steps=None, log=None):
    """One training run on scenario (seed, I); returns the paths-file entry of its roll-out."""
    p = uavvlc.planner_params("td3", overrides)
    t0 = time.perf_counter()
    torch.manual_seed(1_000_003 * seed + gu_count)
    rng = np.random.default_rng([seed, gu_count, 0x7D3])
    env = UavVlcEnv(gu_count, seed, planner="td3", planner_params=overrides)
    eval_env = UavVlcEnv(gu_count, seed, planner="td3", planner_params=overrides)
    agent = Td3(env.observation_space.shape[0], 2, p)
    vector = p["action"] == "vector"
    best, best_actor, best_ep, first_all = None, None, 0, -1
    returns, lengths, evals, transitions, ep = [], [], [], 0, 0
    area = env.scenario.area_m
    for ep in range(p["episodes"]):
        if max_steps is not None and transitions >= max_steps:
            break
        sigma = exploration_sigma(p, ep)
        start = None
        if p["random_start"] > 0.0 and rng.random() < p["random_start"]:
            start = (rng.uniform(0.0, area), rng.uniform(0.0, area))
        ret, slots, transitions = run_episode(agent, env, start, sigma, rng, p, vector, transitions)
        returns.append(ret)
        lengths.append(slots)
        if (ep + 1) % p["eval_every"] == 0 or ep + 1 == p["episodes"]:
            g = greedy_rollout(agent.actor, eval_env)
            evals.append({"episode": ep + 1, "distance_m": g["distance_m"], "served": g["served"],
                          "complete": g["complete"]})
            if g["complete"] and first_all < 0:
                first_all = ep + 1
            if best is None or better(g, best):
                best, best_actor, best_ep = g, copy.deepcopy(agent.actor), ep + 1
        if log and (ep + 1) % 50 == 0:  # before the first greedy evaluation (eval_every > 50) there is no best
            best_text = f"best {best['served']}/{gu_count} {best['distance_m']:.1f} m" if best else "no evaluation yet"
            log(f"{PLANNER} I={gu_count} seed={seed} episode {ep + 1}: return {ret:.2f}, {best_text}")
    episodes_run = len(returns)
    train_s = time.perf_counter() - t0
    final = greedy_rollout(agent.actor, eval_env)
    if best is None or better(final, best):
        best, best_actor, best_ep = final, agent.actor, episodes_run
    chosen = best if p["select"] == "best" else final
    curve = uavvlc.analyze_curve(returns, lengths)  # the C++ planner's convergence rule, bound
    info = {"episodes_run": episodes_run, "train_time_s": train_s, "updates": agent.it, "transitions": agent.size,
            "state_dim": env.observation_space.shape[0], "convergence_episode": curve["convergence_episode"],
            "convergence_steps": curve["convergence_steps"], "curve": curve,
            "first_greedy_served_all_episode": first_all, "selected": p["select"],
            "selected_episode": best_ep if p["select"] == "best" else episodes_run,
            "greedy_served": chosen["served"], "greedy_complete": chosen["complete"],
            "greedy_distance_m": chosen["distance_m"], "torch_threads": torch.get_num_threads(),
            "torch_version": torch.__version__,
            "learning_curve": {"episode_return": returns, "episode_length": lengths, "greedy_eval": evals}}
    status = "exact" if chosen["complete"] else "approximate"
    return uavvlc.path_entry(PLANNER, gu_count, seed, chosen["path"], plan_time_s=time.perf_counter() - t0,
                             status=status, info=info)


def parse_args(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--gu-counts", default="10", help="comma-separated GU counts (default 10)")
    ap.add_argument("--seeds", type=int, default=1, help="seeds 1..N (default 1)")
    ap.add_argument("--seed-list", help="comma-separated seeds instead of 1..N (one process per seed)")
    ap.add_argument("--episodes", type=int, help="training episodes (default: the td3 planner's)")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                    help="a td3 planner parameter, e.g. reward_form=level (validated by the planner)")
    ap.add_argument("--max-steps", type=int, help="stop each run after this many environment steps (smoke tests)")
    ap.add_argument("--threads", type=int, default=1, help="torch threads (default 1)")
    ap.add_argument("--out", required=True, help="paths file (uavvlc.paths/1), rewritten after every run")
    ap.add_argument("--fresh", action="store_true", help="ignore runs already in --out")
    ap.add_argument("--quiet", action="store_true")
    a = ap.parse_args(argv)
    try:
        gus = [int(x) for x in a.gu_counts.split(",")]
    except ValueError:
        ap.error(f"--gu-counts {a.gu_counts}: must be comma-separated integers")
    if not 1 <= a.seeds <= 100000:
        ap.error(f"--seeds {a.seeds}: must be in [1, 100000]")
    try:
        a.seed_values = [int(x) for x in a.seed_list.split(",")] if a.seed_list else list(range(1, a.seeds + 1))
    except ValueError:
        ap.error(f"--seed-list {a.seed_list}: must be comma-separated integers")
    if not all(1 <= x <= 100000 for x in a.seed_values):
        ap.error(f"--seed-list {a.seed_list}: seeds must be in [1, 100000]")
    if a.threads < 1:
        ap.error(f"--threads {a.threads}: must be >= 1")
    if a.max_steps is not None and a.max_steps < 1:
        ap.error(f"--max-steps {a.max_steps}: must be >= 1")
    overrides = {}
    for kv in a.set:
        if "=" not in kv:
            ap.error(f"--set {kv}: must be KEY=VALUE")
        k, v = kv.split("=", 1)
        try:
            overrides[k] = json.loads(v)
        except json.JSONDecodeError:
            overrides[k] = v
    if a.episodes is not None:
        overrides["episodes"] = a.episodes
    return a, gus, overrides


def time_updates(argv):
    """Updates per second of Td3.update at the td3 planner's defaults (but for --hidden and
    --buffer) on a full buffer of standard-normal transitions, one torch thread."""
    ap = argparse.ArgumentParser(prog="td3_torch.py updates", description=time_updates.__doc__)
    ap.add_argument("--state-dim", type=int, default=72, help="state floats (default 72: I = 30, default encoding)")
    ap.add_argument("--hidden", type=int, default=64, help="width of both hidden layers (default 64)")
    ap.add_argument("--buffer", type=int, default=100000, help="transitions in the buffer (default 100000)")
    ap.add_argument("--seconds", type=float, default=8.0, help="timed CPU seconds (default 8)")
    a = ap.parse_args(argv)
    for name, v, lo, hi in (("--state-dim", a.state_dim, 1, 4096), ("--hidden", a.hidden, 1, 4096),
                            ("--buffer", a.buffer, 256, 10000000)):
        if not lo <= v <= hi:
            ap.error(f"{name} {v}: must be in [{lo}, {hi}]")
    if not 0 < a.seconds <= 3600:
        ap.error(f"--seconds {a.seconds}: must be in (0, 3600]")
    torch.set_num_threads(1)
    p = uavvlc.planner_params("td3", {"hidden": f"{a.hidden},{a.hidden}", "buffer_capacity": a.buffer})
    agent, rng = Td3(a.state_dim, 2, p), np.random.default_rng(7)
    for x in (agent.S, agent.A, agent.R, agent.S2):
        x[:] = rng.standard_normal(x.shape, dtype=np.float32)
    agent.ND[:] = 1.0
    agent.size = a.buffer
    for _ in range(20):
        agent.update(rng)
    n, t0 = 0, time.process_time()
    while time.process_time() - t0 < a.seconds:
        agent.update(rng)
        n += 1
    rate = n / (time.process_time() - t0)
    k = blas_kernel()
    print(f"updates_per_s={rate:.1f} ms_per_update={1000.0 / rate:.3f} hidden={a.hidden}x{a.hidden} "
          f"state_dim={a.state_dim} batch={p['batch']} buffer={a.buffer} torch_threads={torch.get_num_threads()} "
          f"torch={torch.__version__} blas={k['blas']} cpu_capability={k['cpu_capability']} "
          f"blas_env={json.dumps(k['environment'], separators=(',', ':'))}")
    return 0


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if argv[:1] == ["compare"]:
        return compare(argv[1:])
    if argv[:1] == ["updates"]:
        return time_updates(argv[1:])
    a, gus, overrides = parse_args(argv)
    torch.set_num_threads(a.threads)
    log = None if a.quiet else (lambda m: print(m, file=sys.stderr, flush=True))
    try:
        p = uavvlc.planner_params("td3", overrides)  # bad parameters: fail before any training
        if p["n_step"] != 1:
            raise ValueError(f"n_step = {p['n_step']}: td3_torch.py implements one-step returns only; allowed: 1")
        if p["grad_clip"] != 0:
            raise ValueError(f"grad_clip = {p['grad_clip']}: td3_torch.py does not clip gradients; allowed: 0")
        for g in gus:
            UavVlcEnv(g, 1, planner="td3", planner_params=overrides)
    except ValueError as e:
        print(f"td3_torch: error: {e}", file=sys.stderr)
        return 2
    done = []
    if os.path.exists(a.out) and not a.fresh:
        with open(a.out) as f:
            done = json.load(f)["paths"]
    have = {(e["gu_count"], e["seed"]) for e in done}
    try:
        for g in gus:
            for seed in a.seed_values:
                if (g, seed) in have:
                    continue
                entry = train(g, seed, overrides or None, a.max_steps, log)
                done.append(entry)
                uavvlc.write_paths(a.out, done, provenance=provenance(argv, p))
                if log:
                    i = entry["info"]
                    log(f"{PLANNER} I={g} seed={seed}: served {i['greedy_served']}/{g}, "
                        f"{i['greedy_distance_m']:.1f} m, {i['train_time_s']:.1f} s")
    except KeyboardInterrupt:
        print(f"td3_torch: interrupted; {len(done)} runs in {a.out} (run again to resume)", file=sys.stderr)
        return 130
    return 0


if __name__ == "__main__":
    sys.exit(main())
