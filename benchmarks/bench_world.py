"""Benchmark of the physics world on one CPU core.

1. The full match scene: 4 + 4 kid-size robots (3 field players and a goalkeeper
   each) and the ball, at the robot model's timestep, robots holding their stand
   pose: steps/s and × real time, through ``World.step`` (touch tracking after
   every step, Python loop) and through raw ``mj_step(nstep=…)`` in C.
   Target: ≥ 20× real time.
2. Where a step's time goes: MuJoCo's ``data.timer`` stages, contacts (ncon),
   constraint rows (nefc) and solver iterations, from a separate profiling pass
   (the timer callback itself costs a little, so its total is not the figure).
3. Optionally (``--walk SECONDS``) the same scene with all 8 robots walking under
   the placo walk controller: the physics time alone (``World.step``) as × real time.
4. Batched ball launches: 100 launches of 5 s each in one ``mujoco.rollout``
   call, on the pinned core and then on all cores. Target: within 2 s.

Each figure is the median of ``--repeats`` runs after a warm-up, in wall-clock
time and in this thread's CPU time (``time.thread_time``). On a shared machine
the wall figure drops whenever other processes take the core; the CPU figure
counts only the time this thread ran (cache and SMT sharing with other jobs
still slow it). For the match scene the fastest tenth of many 50-step chunks is
printed too: the speed on a core nobody else used meanwhile. Run:

    python benchmarks/bench_world.py [--repeats 5] [--seconds 2] [--timestep DT]
        [--walk 3] [--json]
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


def _timed(fn) -> tuple[float, float]:
    """(wall [s], this thread's CPU time [s]) of ``fn()``."""
    w0, c0 = time.perf_counter(), time.thread_time()
    fn()
    return time.perf_counter() - w0, time.thread_time() - c0


def _rates(label: str, samples: list[tuple[float, float]], steps: int, dt: float) -> dict:
    wall = statistics.median(s[0] for s in samples)
    cpu = statistics.median(s[1] for s in samples)
    return {
        f"{label}_steps_per_s": steps / wall,
        f"{label}_x_real_time": steps * dt / wall,
        f"{label}_cpu_steps_per_s": steps / cpu,
        f"{label}_cpu_x_real_time": steps * dt / cpu,
    }


def _profile(model, data, steps: int) -> dict:
    """Share of each ``data.timer`` stage [%], µs/step under the timer, ncon, nefc, iterations."""
    import mujoco
    import numpy as np

    previous = mujoco.get_mjcb_time()
    mujoco.set_mjcb_time(time.perf_counter)
    try:
        for t in data.timer:
            t.duration, t.number = 0.0, 0
        iters = []
        for _ in range(steps):
            mujoco.mj_step(model, data)
            iters.append(int(data.solver_niter[: max(1, data.nisland)].max()))
    finally:
        mujoco.set_mjcb_time(previous)
    total = data.timer[int(mujoco.mjtTimer.mjTIMER_STEP)].duration
    stages = {}
    for name in (
        "POS_KINEMATICS",
        "POS_INERTIA",
        "COL_BROAD",
        "COL_NARROW",
        "POS_MAKE",
        "POS_PROJECT",
        "VELOCITY",
        "ACTUATION",
        "CONSTRAINT",
        "ADVANCE",
    ):
        t = data.timer[int(getattr(mujoco.mjtTimer, "mjTIMER_" + name))].duration
        stages[name.lower()] = 100.0 * t / total
    stages["other"] = 100.0 - sum(stages.values())
    return {
        "us_per_step_under_timer": 1e6 * total / steps,
        "stage_percent": stages,
        "ncon": int(data.ncon),
        "nefc": int(data.nefc),
        "solver_iterations_median": float(np.median(iters)),
        "solver_iterations_max": int(max(iters)),
    }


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
        api.append(_timed(lambda: world.step(n)))
        raw.append(_timed(lambda: mujoco.mj_step(world.model, world.data, nstep=n)))
    # Short chunks: the fastest tenth shows the cost when no other process
    # shared the core (CPU time alone still counts cache and SMT sharing).
    chunk = 50
    chunks = sorted(
        _timed(lambda: world.step(chunk))[0] for _ in range(max(20, round(40 * seconds)))
    )
    fast = chunks[len(chunks) // 10]
    fallen = world.fallen_robots()
    return {
        "world_step_fastest_tenth_x_real_time": chunk * world.timestep / fast,
        "robots": len(world.robot_names),
        "timestep": world.timestep,
        "nv": int(world.model.nv),
        "contacts": int(world.data.ncon),
        **_rates("world_step", api, n, world.timestep),
        **_rates("mj_step", raw, n, world.timestep),
        "fallen_after_run": list(fallen),
        "profile": _profile(world.model, world.data, min(n, 500)),
    }


def bench_walk(seconds: float, timestep: float | None) -> dict:
    """All 8 robots walk 1 m (and turn 0.5 rad); physics time in ``World.step`` only."""
    from controllers import Pose2D, WalkController
    from kickplan.scenario import parse_scenario
    from sim_mujoco.runner import controller_observation
    from sim_mujoco.scene import SceneConfig
    from sim_mujoco.world import World

    world = World.from_scenario(parse_scenario(MATCH), SceneConfig(timestep=timestep))
    walkers = {}
    for name in world.robot_names:
        p = world.placements[name]
        c = WalkController()
        c.reset(controller_observation(world, name))
        c.set_target(
            Pose2D(
                p.position[0] + math.cos(p.heading),
                p.position[1] + math.sin(p.heading),
                p.heading + 0.5,
            )
        )
        walkers[name] = c
    per_tick = max(1, round(next(iter(walkers.values())).control_dt / world.timestep))
    wall = cpu = 0.0
    steps = 0
    while world.time < seconds - 1e-9:
        for name, c in walkers.items():
            world.set_targets(name, c.step(controller_observation(world, name)))
        w, c_ = _timed(lambda: world.step(per_tick))
        wall, cpu, steps = wall + w, cpu + c_, steps + per_tick
    return {
        "seconds": world.time,
        "world_step_x_real_time": steps * world.timestep / wall,
        "world_step_cpu_x_real_time": steps * world.timestep / cpu,
        "fallen_after_run": list(world.fallen_robots()),
    }


def bench_launches(repeats: int, count: int = 100, duration: float = 5.0, nthread: int = 1) -> dict:
    from sim_mujoco.launch import plan_launches, run_launches

    speeds = [0.5 + 3.5 * k / (count - 1) for k in range(count)]
    launches = plan_launches(speeds, [0.3])
    run_launches(launches[:4], duration=0.5)  # warm-up
    times = []
    trajs = []
    for _ in range(repeats):
        t0, c0 = time.perf_counter(), time.thread_time()
        trajs = run_launches(launches, duration=duration, nthread=nthread)
        times.append((time.perf_counter() - t0, time.thread_time() - c0))
    t = statistics.median(x[0] for x in times)
    return {
        "launches": count,
        "threads": nthread,
        "seconds_each": duration,
        "wall_s": t,
        # With nthread > 1 the work runs on pool threads: the caller's CPU time says nothing.
        "cpu_s": statistics.median(x[1] for x in times) if nthread == 1 else None,
        "steps_per_s": count * math.ceil(duration / 0.002) / t,
        "rest_distance_range_m": [
            min(x.rest_distance for x in trajs),
            max(x.rest_distance for x in trajs),
        ],
    }


def _print(pinned: str, repeats: int, match: dict, walk, launches: dict, threaded) -> None:
    print(f"one core ({pinned}); median of {repeats} after warm-up; wall clock | CPU time")
    print(
        f"match scene: {match['robots']} robots + ball, dt {match['timestep']} s, "
        f"nv {match['nv']}, {match['contacts']} contacts"
    )
    rows = (("World.step (touch tracking)", "world_step"), ("raw mj_step(nstep)", "mj_step"))
    for label, key in rows:
        print(
            f"  {label:27s}: {match[key + '_steps_per_s']:6.0f} steps/s = "
            f"{match[key + '_x_real_time']:5.1f}x real time | "
            f"{match[key + '_cpu_steps_per_s']:6.0f} steps/s = "
            f"{match[key + '_cpu_x_real_time']:5.1f}x (target >= 20x)"
        )
    print(
        "  World.step, fastest tenth of 50-step chunks (an idle core): "
        f"{match['world_step_fastest_tenth_x_real_time']:5.1f}x real time"
    )
    print(f"  fallen after the runs: {match['fallen_after_run'] or 'none'}")
    prof = match["profile"]
    stages = ", ".join(f"{k} {v:.0f}%" for k, v in prof["stage_percent"].items() if v >= 0.5)
    print(
        f"  profile: ncon {prof['ncon']}, nefc {prof['nefc']}, solver iterations "
        f"median {prof['solver_iterations_median']:g} max {prof['solver_iterations_max']}; "
        f"{stages}"
    )
    if walk is not None:
        print(
            f"walking ({walk['seconds']:.1f} s, 8 placo walks, physics only): "
            f"{walk['world_step_x_real_time']:.1f}x real time | "
            f"{walk['world_step_cpu_x_real_time']:.1f}x CPU; "
            f"fallen: {walk['fallen_after_run'] or 'none'}"
        )
    print(
        f"ball launches: {launches['launches']} x {launches['seconds_each']} s in "
        f"{launches['wall_s']:.2f} s wall | {launches['cpu_s']:.2f} s CPU "
        f"({launches['steps_per_s']:.0f} steps/s; target <= 2 s); rest "
        f"{launches['rest_distance_range_m'][0]:.2f}-{launches['rest_distance_range_m'][1]:.2f} m"
    )
    if threaded is not None:
        print(
            f"ball launches on {threaded['threads']} threads (unpinned): {threaded['wall_s']:.2f} s"
        )


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--repeats", type=int, default=5)
    p.add_argument("--seconds", type=float, default=2.0, help="simulated seconds per repeat")
    p.add_argument("--timestep", type=float, default=None, help="override the model's timestep [s]")
    p.add_argument(
        "--walk", type=float, default=0.0, help="also time SECONDS of 8 robots walking (placo)"
    )
    p.add_argument("--json", action="store_true")
    args = p.parse_args()
    pinned, before = pin_to_one_core()
    match = bench_match(args.repeats, args.seconds, args.timestep)
    walk = bench_walk(args.walk, args.timestep) if args.walk > 0 else None
    launches = bench_launches(args.repeats)
    threaded = None
    if before is not None and len(before) > 1:
        os.sched_setaffinity(0, before)
        threaded = bench_launches(args.repeats, nthread=len(before))
    if args.json:
        out = {"pinned": pinned, "match": match, "walk": walk, "launches": launches}
        print(json.dumps({**out, "launches_all_cores": threaded}))
        return
    _print(pinned, args.repeats, match, walk, launches, threaded)


if __name__ == "__main__":
    main()
