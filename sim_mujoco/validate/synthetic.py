"""A stand-in game runner with **no physics**: analytic ball, straight-line walkers.

It exists to test the validate pipeline (records, trajectories, timing analysis,
report, backends, resume) quickly and deterministically. The "physical" ball is
the 2D simulator's with a decelerating roll (0.5 m/s², the default turf), kick
noise on length (5 %) and direction (0.03 rad); robots follow the 2D rules.
Records it produces carry ``"runner": "synthetic"`` and every report built
from them says in its first line that no physics was run.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from kickplan.ballmodel import BallModel, distance_at
from kickplan.params import PlannerParams
from kickplan.planner import Planner
from kickplan.timing import Trajectory
from sim_mujoco.validate.config import ValidateConfig
from sim_mujoco.validate.execute import GameOutput, first_reacher
from sim_mujoco.validate.games import GameSpec
from sim_mujoco.validate.twod import layout_of, policy_for

__all__ = ["play", "SYNTHETIC_DECELERATION"]

#: Rolling deceleration of the synthetic ball [m/s²].
SYNTHETIC_DECELERATION = 0.5


def _names(n_ours: int, n_theirs: int) -> tuple[list[str], list[str]]:
    return [f"ours_{i}" for i in range(n_ours)], [f"theirs_{j}" for j in range(n_theirs)]


def play(spec: GameSpec, config: ValidateConfig) -> GameOutput:
    from kickplan.game.config import GameConfig
    from kickplan.game.simulator import Game

    scenario = spec.scenario_value()
    length = float(spec.kick_length)
    truth = BallModel("deceleration", deceleration=SYNTHETIC_DECELERATION, source="synthetic")
    gc = GameConfig(
        params=PlannerParams(robot_speed=config.params.robot_speed, ball_model=truth),
        field=scenario.field,
        reach=config.reach,
        time_cap=config.time_cap,
        kick_direction_noise=0.03,
        kick_length_noise=0.05,
    )
    game = Game(gc, layout_of(scenario, spec.source, spec.index), np.random.default_rng(spec.seed))
    policy = policy_for(spec.strategy, length, config, scenario)
    planner = Planner((length,), config.params, scenario.field, config.heuristic)
    ours, theirs = _names(len(scenario.teammates), len(scenario.opponents))
    kicks: list[dict[str, Any]] = []
    trajectories: dict[int, Trajectory] = {}
    args = truth.kernel_args()
    last_rest_time = 0.0
    outcome, cause = "timeout", "time_cap"
    while not game.done:
        st = game.observe()
        plan = planner.plan(st.ball, st.teammates.tolist(), st.opponents.tolist())
        if spec.strategy == "planning" and not plan.ok:
            outcome, cause = "no_path", "no_path"
            break
        direction, kick_len = policy(st)
        kicker = st.kicker
        out = game.kick(direction, kick_len)
        # The executed kick (noise included) as a trajectory sampled at record_hz.
        v0 = truth.launch_speed(out.length)
        s_end = math.hypot(out.to_xy[0] - out.from_xy[0], out.to_xy[1] - out.from_xy[1])
        t_end = truth.travel_time(out.length, min(s_end, out.length))
        t_end = max(t_end, 1.0 / config.record_hz)  # a kick stopped at once still has two samples
        n = max(2, int(math.ceil(t_end * config.record_hz)) + 1)
        t = np.linspace(0.0, t_end, n)
        d = np.minimum([distance_at(*args, v0, float(v)) for v in t], s_end)
        ux, uy = math.cos(out.direction_rad), math.sin(out.direction_rad)
        trajectories[len(kicks)] = Trajectory(t, out.from_xy[0] + ux * d, out.from_xy[1] + uy * d)
        first = plan.kicks[0] if plan.ok and spec.strategy == "planning" else None
        model = config.params.ball_model
        planned_len = first.length if first else float(kick_len)
        travelled = first.travelled if first else float(kick_len)
        approach_planned = (
            math.hypot(st.teammates[kicker][0] - st.ball[0], st.teammates[kicker][1] - st.ball[1])
            / config.params.robot_speed
        )
        seconds = out.time_end - out.time_start
        if out.event == "interception" and out.interceptor is not None:
            reacher = first_reacher("reach", theirs[out.interceptor], seconds)
        elif out.event == "rest":
            reacher = first_reacher("reach", ours[game.kicker], seconds)
        else:
            reacher = first_reacher("goal" if out.event == "goal" else "none", seconds=seconds)
        kicks.append(
            {
                "kicker": ours[kicker],
                "planned_length": planned_len,
                "planned_kick_length": float(length),
                "planned_travelled": travelled,
                "planned_direction_rad": float(direction),
                "planned_end": [
                    out.from_xy[0] + math.cos(direction) * travelled,
                    out.from_xy[1] + math.sin(direction) * travelled,
                ],
                "planned_time_s": model.travel_time(planned_len, travelled),
                "planned_approach_s": approach_planned,
                "approach_s": out.time_start - last_rest_time,
                "contact_time": out.time_start,
                "from": list(out.from_xy),
                "rest": list(out.to_xy),
                "ended_by": {"rest": "rest", "interception": "touch"}.get(out.event, out.event),
                "roll_s": t_end,
                "robots_at_contact": {
                    **{ours[i]: [float(p[0]), float(p[1])] for i, p in enumerate(st.teammates)},
                    **{theirs[j]: [float(p[0]), float(p[1])] for j, p in enumerate(st.opponents)},
                },
                "goalkeeper": theirs[st.goalkeeper] if st.goalkeeper is not None else None,
                "goalkeeper_line_x": gc.goalkeeper_x,
                "first_reacher": reacher,
                "plan": plan.to_dict() if spec.strategy == "planning" else None,
            }
        )
        last_rest_time = out.time_end
        if out.done:
            outcome, cause = out.event, out.cause
    res = game.result()
    record = {
        "outcome": outcome,
        "cause": cause,
        "success": outcome == "goal",
        "time_s": res.time_s,
        "kicks": kicks,
        "possession": res.possession,
        "possession_radius_m": gc.reach,
        "falls": [],
        "kick_length_used": length,
        "kick_length_note": "synthetic runner: kicks reach any length (5 % noise)",
    }
    return GameOutput(record, trajectories)
