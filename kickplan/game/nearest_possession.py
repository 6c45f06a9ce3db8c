"""Nearest-robot possession: the share of game time in which the robot nearest the ball is ours.

The paper's possession (93–99 % in its Table 1) counts "our robot close to the
ball"; the simulator's own ``possession`` (one of ours within ``reach``) gives
2–16 % because most of a game is the ball rolling and robots walking to it.
This is the definition that matches the paper's reading: at each moment, is the
robot nearest the ball one of ours (ours on a tie)?

It is computed after the game from its record (the kick log) and its layout:
the 2D game is event-driven and every robot walks straight towards the kick's
rest point while the ball rolls and until the next kick (the keeper along its
line), so the positions at every moment follow from the log; the walking is
replayed with the game's own ``Game._move_all``. Time is sampled by the
midpoint rule at ``possession_dt``.
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Mapping, Sequence
from typing import Any

import numpy as np

from kickplan.ballmodel import distance_at, launch_speed, travel_time
from kickplan.game.config import GameConfig, GameError
from kickplan.game.layouts import Layout
from kickplan.game.simulator import Game
from kickplan.jit import kernel

__all__ = ["nearest_possession", "nearest_ours_time", "replay_positions"]


@kernel()
def _walked(px, py, tx, ty, step, stop_at):
    dx = tx - px
    dy = ty - py
    d = math.sqrt(dx * dx + dy * dy)
    left = d - stop_at
    if left <= 0.0:
        return px, py
    m = step if step < left else left
    return px + dx / d * m, py + dy / d * m


@kernel()
def nearest_ours_time(
    bx, by, ux, uy, v0, s_end, t_end, kind, speed, decel, drag,
    mates, opps, keeper, keeper_x, goal_half_width, target_x, target_y,
    robot_speed, reach, dt,
):  # fmt: skip
    """Time [s] within ``[0, t_end]`` during which the robot nearest the ball is ours.

    The ball leaves (bx, by) along (ux, uy) at ``v0`` and stops after ``s_end``
    (``v0 = 0``: it rests at (bx, by)); every robot walks towards the target,
    stopping ``reach`` short; the keeper (row ``keeper`` of ``opps``, -1 for
    none) moves along x = ``keeper_x`` towards the target's y within the mouth.
    """
    if t_end <= 0.0:
        return 0.0
    n = int(math.ceil(t_end / dt))
    h = t_end / n
    ours = 0.0
    gy_target = min(max(target_y, -goal_half_width), goal_half_width)
    for k in range(n):
        t = (k + 0.5) * h
        s = distance_at(kind, speed, decel, drag, v0, t) if v0 > 0.0 else 0.0
        if s > s_end:
            s = s_end
        x = bx + ux * s
        y = by + uy * s
        step = robot_speed * t
        best_ours = math.inf
        for i in range(mates.shape[0]):
            qx, qy = _walked(mates[i, 0], mates[i, 1], target_x, target_y, step, reach)
            best_ours = min(best_ours, math.hypot(qx - x, qy - y))
        best_theirs = math.inf
        for i in range(opps.shape[0]):
            if i == keeper:
                gy = opps[i, 1]
                gy = (
                    gy_target
                    if abs(gy_target - gy) <= step
                    else gy + math.copysign(step, gy_target - gy)
                )
                d = math.hypot(keeper_x - x, gy - y)
            else:
                qx, qy = _walked(opps[i, 0], opps[i, 1], target_x, target_y, step, reach)
                d = math.hypot(qx - x, qy - y)
            best_theirs = min(best_theirs, d)
        if best_ours <= best_theirs:
            ours += h
    return ours


def replay_positions(
    log: Sequence[Mapping[str, Any]], layout: Layout, config: GameConfig
) -> Iterator[tuple[int, str, np.ndarray, np.ndarray, float]]:
    """The game's phases: ``(kick index, "roll" | "rest", ours, theirs, duration [s])``.

    Positions are those at the phase's start; during a ``roll`` everyone walks
    to the kick's rest point, during a ``rest`` to where the ball lies. The
    arrays are the replay's own: they move on once the next phase is taken.
    """
    if not config.teammates_follow:
        raise GameError(
            "game.teammates_follow", "nearest-robot possession assumes our robots follow the ball"
        )
    scratch = Game(config, layout, np.random.default_rng(0))  # its walking, not its draws
    kind, speed, decel, drag = config.params.ball_model.kernel_args()
    for k, kick in enumerate(log):
        bx, by = kick["from"]
        ex, ey = kick["to"]
        length = float(kick["length"])
        ux, uy = math.cos(kick["direction_rad"]), math.sin(kick["direction_rad"])
        # A kick that came to rest rolled its whole length (the log's end point is rounded).
        s_end = length if kick["event"] == "rest" else math.hypot(ex - bx, ey - by)
        span = float(kick["time_end"]) - float(kick["time_start"])
        t_roll = min(travel_time(kind, speed, decel, drag, length, min(s_end, length)), span)
        yield k, "roll", scratch.teammates, scratch.opponents, t_roll
        scratch._move_all(bx + ux * length, by + uy * length, t_roll)
        yield k, "rest", scratch.teammates, scratch.opponents, span - t_roll
        scratch._move_all(ex, ey, span - t_roll)


def nearest_possession(
    log: Sequence[Mapping[str, Any]], layout: Layout, config: GameConfig
) -> float:
    """Share of a game's time [0, 1] in which the robot nearest the ball is ours.

    Args:
        log: the game's kicks, as :meth:`KickOutcome.to_dict` writes them (a
            ``kickplan evaluate`` record's ``"log"``).
        layout: the layout the game started from.
        config: the rules it was played with (our robots must follow the ball, the default).
    """
    kind, speed, decel, drag = config.params.ball_model.kernel_args()
    keeper = -1 if layout.goalkeeper is None else int(layout.goalkeeper)
    rules = (config.goalkeeper_x, config.field.goal_half_width)
    walk = (config.robot_speed, config.reach, config.possession_dt)
    total = ours = 0.0
    for k, phase, mates, opps, duration in replay_positions(log, layout, config):
        kick = log[k]
        bx, by = kick["from"]
        ex, ey = kick["to"]
        length = float(kick["length"])
        if phase == "roll":
            ux, uy = math.cos(kick["direction_rad"]), math.sin(kick["direction_rad"])
            v0 = launch_speed(kind, speed, decel, drag, length)
            s_end = length if kick["event"] == "rest" else math.hypot(ex - bx, ey - by)
            ball = (bx, by, ux, uy, v0, s_end)
            target = (bx + ux * length, by + uy * length)
        else:  # the ball lies at its end
            ball = (ex, ey, 0.0, 0.0, 0.0, 0.0)
            target = (ex, ey)
        ours += nearest_ours_time(
            *ball, duration, kind, speed, decel, drag, mates, opps, keeper, *rules, *target, *walk
        )
        total += duration
    return ours / total if total > 0 else 1.0
