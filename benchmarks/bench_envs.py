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
4. ``BatchedVectorEnv`` of 64 envs in 2 worker processes (32 each, one message
   per worker per step), on 2 cores.

The vector envs reset finished games within the step (``SAME_STEP``), so every
step of every env is a kick. Warm-up: numba kernels compiled or loaded from
their cache, and one untimed pass, before timing. Median of ``--repeats``.
Target: >= 5,000 kicks/s on 2 cores.

Each line gives the wall-clock rate and the CPU time per kick, summed over the
processes involved (the parent and, for async, its workers, read from
/proc/<pid>/stat). On a machine shared with other jobs the wall rate falls and
the CPU time does not; ``cores / CPU per kick`` is then the rate the same
processes would reach with those cores to themselves, if nothing else waits
(an estimate, marked as one).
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
from kickplan.envs.batched import BatchedVectorEnv
from kickplan.envs.vector import make_vector_env


def pin(cores: set[int]) -> str:
    """Pin this process (and the workers it forks later) to ``cores``."""
    if not hasattr(os, "sched_setaffinity"):
        return "not pinned (no sched_setaffinity)"
    os.sched_setaffinity(0, cores)
    return f"cores {sorted(cores)}"


def directions(n: int, seed: int = 0) -> np.ndarray:
    return np.random.default_rng(seed).uniform(-np.pi, np.pi, (n, 1))


def cpu_seconds(pids: list[int]) -> float:
    """CPU time [s] of this process plus the processes ``pids`` (user + system)."""
    total = time.process_time()
    tick = os.sysconf("SC_CLK_TCK")
    for pid in pids:
        with open(f"/proc/{pid}/stat") as f:
            fields = f.read().rsplit(")", 1)[1].split()
        total += (int(fields[11]) + int(fields[12])) / tick  # utime, stime
    return total


def timed_passes(run_pass, kicks: int, repeats: int, pids: list[int]) -> tuple[float, float]:
    """Median wall rate [kicks/s] and CPU time per kick [µs] over ``repeats`` passes."""
    run_pass()  # warm-up pass
    rates, cpus = [], []
    for _ in range(repeats):
        c0, t0 = cpu_seconds(pids), time.perf_counter()
        run_pass()
        wall, cpu = time.perf_counter() - t0, cpu_seconds(pids) - c0
        rates.append(kicks / wall)
        cpus.append(cpu / kicks * 1e6)
    return statistics.median(rates), statistics.median(cpus)


def bench_single(env, n: int, repeats: int) -> tuple[float, float]:
    acts = directions(n)
    env.reset(seed=0)

    def run_pass() -> None:
        for a in acts:
            _, _, terminated, truncated, _ = env.step(a)
            if terminated or truncated:
                env.reset()

    return timed_passes(run_pass, n, repeats, [])


def bench_vector(envs: gym.vector.VectorEnv, n: int, repeats: int) -> tuple[float, float]:
    k = envs.num_envs
    steps = n // k
    acts = directions(steps * k).reshape(steps, k, 1)
    envs.reset(seed=0)
    pids = [p.pid for p in getattr(envs, "processes", [])]

    def run_pass() -> None:
        for a in acts:
            envs.step(a)

    try:
        return timed_passes(run_pass, steps * k, repeats, pids)
    finally:
        envs.close()


def line(label: str, rate: float, cpu_us: float, cores: int) -> str:
    return (
        f"{label}: {rate:,.0f} kicks/s wall | {cpu_us:.0f} us CPU per kick "
        f"-> {cores * 1e6 / cpu_us:,.0f} kicks/s on {cores} free core(s) (estimate)"
    )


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
    print(f"load average before: {os.getloadavg()[0]:.2f} (other jobs slow the wall figures)")
    where = pin(one)
    r = bench_single(KickPlan2DEnv(**opts), args.kicks, args.repeats)
    print(line(f"1 env, unwrapped, {where}", *r, 1))
    r = bench_single(gym.make(ENV_2D, **opts), args.kicks, args.repeats)
    print(line(f"1 env, gymnasium.make (checker wrappers), {where}", *r, 1))
    r = bench_vector(make_vector_env(2, asynchronous=False, **opts), args.kicks, args.repeats)
    print(line(f"SyncVectorEnv, 2 envs, {where}", *r, 1))
    where = pin(set(all_cores))
    r = bench_vector(make_vector_env(2, asynchronous=True, **opts), args.kicks, args.repeats)
    print(line(f"AsyncVectorEnv, 2 envs in 2 workers, {where}", *r, 2) + " [target 5,000]")
    r = bench_vector(BatchedVectorEnv(64, workers=2, **opts), args.kicks, args.repeats)
    print(line(f"BatchedVectorEnv, 64 envs in 2 workers, {where}", *r, 2) + " [target 5,000]")
    print(f"load average after: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
