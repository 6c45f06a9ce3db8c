"""Numba kernels of the game simulator: the ball's roll and the robots' walk.

The ball's motion comes from :mod:`kickplan.ballmodel` (``distance_at``), the
same formulas the planner's costs use.
"""

from __future__ import annotations

import math

import numpy as np

from kickplan.ballmodel import distance_at
from kickplan.jit import kernel

__all__ = ["walk", "walk_rows", "arrival_times", "roll_possession", "zone_entries"]


@kernel()
def _walk_one(pos, i, target_x, target_y, step, stop_at):
    """Move row ``i`` of ``pos`` up to ``step`` [m] towards the target, ``stop_at`` [m] short."""
    dx = target_x - pos[i, 0]
    dy = target_y - pos[i, 1]
    d = math.sqrt(dx * dx + dy * dy)
    left = d - stop_at
    if left <= 0.0:
        return
    m = step if step < left else left
    pos[i, 0] += dx / d * m
    pos[i, 1] += dy / d * m


@kernel()
def walk(pos, target_x, target_y, speed, stop_at, duration):
    """Move each robot of ``pos`` (n×2, in place) straight towards the target.

    Each walks at ``speed`` [m/s] for ``duration`` [s] and stops ``stop_at`` [m]
    short of the target.
    """
    step = speed * duration
    for i in range(pos.shape[0]):
        _walk_one(pos, i, target_x, target_y, step, stop_at)


@kernel()
def walk_rows(pos, rows, target_x, target_y, speed, stop_at, duration):
    """:func:`walk` for the rows ``rows`` of ``pos`` only (in place, no copy)."""
    step = speed * duration
    for k in range(rows.shape[0]):
        _walk_one(pos, rows[k], target_x, target_y, step, stop_at)


@kernel()
def arrival_times(pos, x, y, reach, at_reach, speed):
    """Time [s] each robot of ``pos`` (n×2) needs to come within ``reach`` [m] of (x, y).

    Robots closer than ``at_reach`` [m] (reach plus a rounding margin) are there
    (time 0). ``math.hypot`` under numba is C's ``hypot``, as ``np.hypot``: the
    same bits as the numpy expression it replaces.
    """
    out = np.empty(pos.shape[0])
    for i in range(pos.shape[0]):
        d = math.hypot(pos[i, 0] - x, pos[i, 1] - y)
        out[i] = 0.0 if d <= at_reach else (d - reach) / speed
    return out


@kernel()
def roll_possession(
    bx,
    by,
    ux,
    uy,
    v0,
    s_end,
    t_end,
    kind,
    speed,
    decel,
    drag,
    mates,
    target_x,
    target_y,
    robot_speed,
    reach,
    dt,
):
    """Time [s] within ``[0, t_end]`` during which one of ``mates`` is within ``reach`` of the ball.

    The ball rolls from (bx, by) along the unit vector (ux, uy), launched at
    ``v0`` [m/s], and stops at ``s_end`` [m]; our robots walk towards
    (target_x, target_y) meanwhile, stopping ``reach`` short of it. Midpoint
    rule with steps of at most ``dt`` [s].
    """
    if t_end <= 0.0:
        return 0.0
    n = int(math.ceil(t_end / dt))
    h = t_end / n
    r2 = reach * reach * (1.0 + 1e-12) + 1e-18
    m = mates.shape[0]
    sx = np.empty(m)
    sy = np.empty(m)
    left = np.empty(m)
    for i in range(m):
        dx = target_x - mates[i, 0]
        dy = target_y - mates[i, 1]
        d = math.sqrt(dx * dx + dy * dy)
        left[i] = d - reach
        if d > 0.0:
            sx[i] = dx / d
            sy[i] = dy / d
        else:
            sx[i] = 0.0
            sy[i] = 0.0
    total = 0.0
    for k in range(n):
        t = (k + 0.5) * h
        s = distance_at(kind, speed, decel, drag, v0, t)
        if s > s_end:
            s = s_end
        px = bx + ux * s
        py = by + uy * s
        walked = robot_speed * t
        for i in range(m):
            w = walked if walked < left[i] else left[i]
            if w < 0.0:
                w = 0.0
            rx = mates[i, 0] + sx[i] * w - px
            ry = mates[i, 1] + sy[i] * w - py
            if rx * rx + ry * ry <= r2:
                total += h
                break
    return total


@kernel()
def zone_entries(bx, by, ux, uy, s_end, opp, radius):
    """Where the ball's path from 0 to ``s_end`` [m] enters each opponent's zone.

    Returns an array with, per opponent, the path distance [m] at which the ball
    first comes within ``radius`` (<=) of it, or -1 where it never does.
    """
    out = np.full(opp.shape[0], -1.0)
    for j in range(opp.shape[0]):
        wx = opp[j, 0] - bx
        wy = opp[j, 1] - by
        proj = wx * ux + wy * uy
        t = proj
        if t < 0.0:
            t = 0.0
        elif t > s_end:
            t = s_end
        dx = wx - t * ux
        dy = wy - t * uy
        d2 = dx * dx + dy * dy
        if d2 <= radius * radius:
            perp2 = wx * wx + wy * wy - proj * proj
            if perp2 < 0.0:
                perp2 = 0.0
            entry = proj - math.sqrt(max(radius * radius - perp2, 0.0))
            if entry < 0.0:
                entry = 0.0
            out[j] = entry
    return out
