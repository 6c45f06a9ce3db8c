"""Benchmark: the full default `kickplan evaluate` run and the bare simulator's kicks per second.

    python benchmarks/bench_evaluate.py [--workers 2] [--games 100] [--kicks 200000]

Prints the wall time of the default run (2 layouts x 100 games x 2 kick lengths x
5 strategies, the paper's four and team = 2000 games, ``--workers`` processes; the
target is 60 s on 2 cores)
and the simulator's kicks per second on one core, with a policy that costs
nothing (precomputed random kicks), for the gymnasium environment.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from kickplan.game import Game, GameConfig, make_layout
from kickplan.game.evaluation import EvalConfig, expert_tables, game_tasks, run_tasks


def bench_evaluate(workers: int, games: int) -> None:
    cfg = EvalConfig(games=games)
    t0 = time.perf_counter()
    tables = expert_tables(cfg)
    records = run_tasks(cfg, game_tasks(cfg), workers=workers, tables=tables)
    wall = time.perf_counter() - t0
    kicks = sum(r["kicks"] for r in records)
    print(
        f"evaluate: {len(records)} games ({kicks} kicks) with {workers} workers in {wall:.2f} s "
        f"({len(records) / wall:.0f} games/s)"
    )


def bench_simulator(n_kicks: int) -> None:
    cfg = GameConfig()
    rng = np.random.default_rng(0)
    directions = rng.uniform(-np.pi, np.pi, n_kicks)
    lengths = rng.choice([2.0, 4.0], n_kicks)
    layouts = [make_layout("random", k, seed=0) for k in range(100)]
    # Warm the numba kernels (compiled or loaded from cache) outside the timing.
    Game(cfg, layouts[0], np.random.default_rng(0)).kick(0.0, 1.0)
    done = games = 0
    t0 = time.perf_counter()
    while done < n_kicks:
        g = Game(cfg, layouts[games % 100], np.random.default_rng(games))
        games += 1
        while not g.done and done < n_kicks:
            g.observe()
            g.kick(directions[done], lengths[done])
            done += 1
    wall = time.perf_counter() - t0
    print(
        f"simulator: {done} kicks in {games} games in {wall:.2f} s on one core: "
        f"{done / wall:.0f} kicks/s ({games / wall:.0f} games/s, observe() included)"
    )


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--games", type=int, default=100)
    ap.add_argument("--kicks", type=int, default=200_000)
    args = ap.parse_args()
    bench_simulator(args.kicks)
    bench_evaluate(args.workers, args.games)


if __name__ == "__main__":
    main()
