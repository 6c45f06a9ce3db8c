"""Benchmark: kicks per second through the gymnasium 2D env, alone and vectorised.

    python benchmarks/bench_envs.py [--kicks 40000] [--repeats 3] [--layout random]

Every step is one kick with a precomputed random direction (a policy that costs
nothing), so the figure is the env's own cost: the simulator's kick, the
observation, info, and the resets of finished games (random kicks end games
after one or two kicks, so resets, layout drawing included, weigh heavily).

1. One env (``KickPlan2DEnv`` unwrapped, and through ``gymnasium.make`` with its
   checker wrappers), this process pinned to one core.
2. ``SyncVectorEnv`` of 2 envs, pinned to the same core.
3. ``AsyncVectorEnv`` of 2 envs (2 worker processes), on 2 cores.

The vector envs reset finished games within the step (``SAME_STEP``), so every
step of every env is a kick. Warm-up: numba kernels compiled or loaded from
their cache, and a few thousand kicks, before timing. Median of ``--repeats``.
Target: >= 5,000 kicks/s on 2 cores.
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

import gymnasium as gym
import numpy as np

import kickplan.envs  # noqa: F401  (registers the ids)
from kickplan.envs import ENV_2D, KickPlan2DEnv
from kickplan.envs.vector import make_vector_env


def pin(cores: set[int]) -> str:
    """Pin this process (and the workers it forks later) to ``cores``."""
    if not hasattr(os, "sched_setaffinity"):
        return "not pinned (no sched_setaffinity)"
    os.sched_setaffinity(0, cores)
    return f"cores {sorted(cores)}"


def directions(n: int, seed: int = 0) -> np.ndarray:
    return np.random.default_rng(seed).uniform(-np.pi, np.pi, (n, 1))


def bench_single(env, n: int, repeats: int) -> float:
    acts = directions(n)
    env.reset(seed=0)
    rates = []
    for _ in range(repeats + 1):  # the first pass warms up
        t0 = time.perf_counter()
        for a in acts:
            _, _, terminated, truncated, _ = env.step(a)
            if terminated or truncated:
                env.reset()
        rates.append(n / (time.perf_counter() - t0))
    return statistics.median(rates[1:])


def bench_vector(envs: gym.vector.VectorEnv, n: int, repeats: int) -> float:
    k = envs.num_envs
    steps = n // k
    acts = directions(steps * k).reshape(steps, k, 1)
    envs.reset(seed=0)
    rates = []
    for _ in range(repeats + 1):
        t0 = time.perf_counter()
        for a in acts:
            envs.step(a)
        rates.append(steps * k / (time.perf_counter() - t0))
    envs.close()
    return statistics.median(rates[1:])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--kicks", type=int, default=40_000, help="kicks per timed pass")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--layout", default="random", choices=("random", "attack"))
    args = ap.parse_args()
    all_cores = os.sched_getaffinity(0) if hasattr(os, "sched_getaffinity") else {0}
    one = {min(all_cores)}
    opts = {"layout": args.layout}
    print(f"{args.kicks} random kicks per pass, median of {args.repeats}, layout {args.layout}")
    where = pin(one)
    rate = bench_single(KickPlan2DEnv(**opts), args.kicks, args.repeats)
    print(f"1 env, unwrapped, {where}: {rate:,.0f} kicks/s")
    rate = bench_single(gym.make(ENV_2D, **opts), args.kicks, args.repeats)
    print(f"1 env, gymnasium.make (checker wrappers), {where}: {rate:,.0f} kicks/s")
    rate = bench_vector(make_vector_env(2, asynchronous=False, **opts), args.kicks, args.repeats)
    print(f"SyncVectorEnv, 2 envs, {where}: {rate:,.0f} kicks/s")
    where = pin(set(all_cores))
    rate = bench_vector(make_vector_env(2, asynchronous=True, **opts), args.kicks, args.repeats)
    print(f"AsyncVectorEnv, 2 envs in 2 workers, {where}: {rate:,.0f} kicks/s (target 5,000)")


if __name__ == "__main__":
    main()
