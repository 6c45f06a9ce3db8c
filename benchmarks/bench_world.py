"""Benchmark of the physics world on one CPU core.

1. The full match scene: 4 + 4 kid-size robots (3 field players and a goalkeeper
   each) and the ball, at the robot model's timestep, robots holding their stand
   pose: steps/s and × real time, through ``World.step`` (touch tracking after
   every step, Python loop) and through raw ``mj_step(nstep=…)`` in C.
   Target: ≥ 20× real time.
2. Batched ball launches: 100 launches of 5 s each in one ``mujoco.rollout``
   call, on the pinned core and then on all cores. Target: within 2 s.

Median of ``--repeats`` runs after a warm-up. Run:

    python benchmarks/bench_world.py [--repeats 5] [--seconds 2] [--timestep DT] [--json]
"""

from __future__ import annotations

import argparse
import json
import math
import os
import statistics
import time

MATCH = {
    "ball": [0.0, 0.0],
    "teammates": [[-4.2, 0.0], [-2.0, 1.5], [-2.0, -1.5], [-0.8, 0.0]],
    "opponents": [[4.2, 0.0], [2.0, 1.5], [2.0, -1.5], [0.8, 0.0]],
    "kick_lengths": [4.0],
    "opponent_goalkeeper": 0,
}


def pin_to_one_core() -> tuple[str, set[int] | None]:
    """Pin this process to one core; returns a description and the previous affinity."""
    if hasattr(os, "sched_setaffinity"):
        before = os.sched_getaffinity(0)
        core = min(before)
        os.sched_setaffinity(0, {core})
        return f"core {core}", before
    return "not pinned (no sched_setaffinity)", None


def bench_match(repeats: int, seconds: float, timestep: float | None) -> dict:
    import mujoco

    from kickplan.scenario import parse_scenario
    from sim_mujoco.scene import SceneConfig
    from sim_mujoco.world import World

    world = World.from_scenario(parse_scenario(MATCH), SceneConfig(timestep=timestep))
    n = round(seconds / world.timestep)
    stand = world.stand_targets()
    for name in world.robot_names:
        world.set_targets(name, stand)
    world.step(round(0.5 / world.timestep))  # warm-up
    api, raw = [], []
    for _ in range(repeats):
        t0 = time.perf_counter()
        world.step(n)
        api.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        mujoco.mj_step(world.model, world.data, nstep=n)
        raw.append(time.perf_counter() - t0)
    fallen = world.fallen_robots()
    t_api, t_raw = statistics.median(api), statistics.median(raw)
    return {
        "robots": len(world.robot_names),
        "timestep": world.timestep,
        "nv": int(world.model.nv),
        "contacts": int(world.data.ncon),
        "world_step_steps_per_s": n / t_api,
        "world_step_x_real_time": n * world.timestep / t_api,
        "mj_step_steps_per_s": n / t_raw,
        "mj_step_x_real_time": n * world.timestep / t_raw,
        "fallen_after_run": list(fallen),
    }


def bench_launches(repeats: int, count: int = 100, duration: float = 5.0, nthread: int = 1) -> dict:
    from sim_mujoco.launch import plan_launches, run_launches

    speeds = [0.5 + 3.5 * k / (count - 1) for k in range(count)]
    launches = plan_launches(speeds, [0.3])
    run_launches(launches[:4], duration=0.5)  # warm-up
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        trajs = run_launches(launches, duration=duration, nthread=nthread)
        times.append(time.perf_counter() - t0)
    t = statistics.median(times)
    return {
        "launches": count,
        "threads": nthread,
        "seconds_each": duration,
        "wall_s": t,
        "steps_per_s": count * math.ceil(duration / 0.002) / t,
        "rest_distance_range_m": [
            min(x.rest_distance for x in trajs),
            max(x.rest_distance for x in trajs),
        ],
    }


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--repeats", type=int, default=5)
    p.add_argument("--seconds", type=float, default=2.0, help="simulated seconds per repeat")
    p.add_argument("--timestep", type=float, default=None, help="override the model's timestep [s]")
    p.add_argument("--json", action="store_true")
    args = p.parse_args()
    pinned, before = pin_to_one_core()
    match = bench_match(args.repeats, args.seconds, args.timestep)
    launches = bench_launches(args.repeats)
    threaded = None
    if before is not None and len(before) > 1:
        os.sched_setaffinity(0, before)
        threaded = bench_launches(args.repeats, nthread=len(before))
    if args.json:
        print(
            json.dumps(
                {
                    "pinned": pinned,
                    "match": match,
                    "launches": launches,
                    "launches_all_cores": threaded,
                }
            )
        )
        return
    print(f"one core ({pinned}); median of {args.repeats} after warm-up")
    print(
        f"match scene: {match['robots']} robots + ball, dt {match['timestep']} s, "
        f"nv {match['nv']}, "
        f"{match['contacts']} contacts"
    )
    print(
        f"  World.step (touch tracking): {match['world_step_steps_per_s']:8.0f} steps/s = "
        f"{match['world_step_x_real_time']:5.1f}x real time (target >= 20x)"
    )
    print(
        f"  raw mj_step(nstep)         : {match['mj_step_steps_per_s']:8.0f} steps/s = "
        f"{match['mj_step_x_real_time']:5.1f}x real time"
    )
    print(f"  fallen after the runs: {match['fallen_after_run'] or 'none'}")
    print(
        f"ball launches: {launches['launches']} x {launches['seconds_each']} s in "
        f"{launches['wall_s']:.2f} s ({launches['steps_per_s']:.0f} steps/s; target <= 2 s); rest "
        f"{launches['rest_distance_range_m'][0]:.2f}-{launches['rest_distance_range_m'][1]:.2f} m"
    )
    if threaded is not None:
        print(
            f"ball launches on {threaded['threads']} threads (unpinned): {threaded['wall_s']:.2f} s"
        )


if __name__ == "__main__":
    main()
