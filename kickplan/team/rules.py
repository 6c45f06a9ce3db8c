"""The team planner's rules at one cell or on one kick, as numba kernels.

Who of ours gets to a cell first and whether an opponent beats it (every robot
walking straight from where it stands, the keeper held on its line), when our
first robot stands where a lateral kick needs it and so when that kick leaves,
what the walk model's set-up adds to our kicker's time (:func:`setup_time`),
and how many opponent zones a kick's path enters. :mod:`kickplan.team.search`
calls them while it searches; ``tests/reference_team.py`` writes the same rules
again.
"""

from __future__ import annotations

import math

from kickplan.jit import kernel
from kickplan.search import segment_point_distance
from kickplan.walkmodel import turn_time

__all__ = [
    "arrival_time",
    "keeper_time",
    "cell_time",
    "touch",
    "count_zones",
    "count_zones_first",
    "zones_near",
    "stance_time",
    "lateral_departure",
    "pose_to",
    "setup_time",
    "lateral_setup",
]

_TIE_EPS = 1e-12  # the 2D game's tie margin: an opponent must be strictly first


@kernel()
def keeper_time(x, y, kx, ky, goal_half_width, reach, speed):
    """Time [s] the keeper, held on its line x = kx, needs to come within reach of (x, y)."""
    dx = abs(x - kx)
    if dx > reach:
        return math.inf
    half = math.sqrt(max(reach * reach - dx * dx, 0.0))
    lo = max(y - half, -goal_half_width)
    hi = min(y + half, goal_half_width)
    if lo > hi:
        return math.inf
    return max(lo - ky, ky - hi, 0.0) / speed


@kernel()
def arrival_time(x, y, rx, ry, reach, speed):
    """Time [s] a robot at (rx, ry) walking straight needs to come within ``reach`` of (x, y)."""
    d = math.hypot(rx - x, ry - y) - reach
    return (d if d > 0.0 else 0.0) / speed


@kernel()
def cell_time(x, y, mate_x, mate_y, opp_x, opp_y, keeper, goal_half_width, reach, speed):
    """At (x, y): our first receiver's time [s], its index, whether an opponent is first,
    and the first opponent's time [s] (inf without one).

    Every robot walks straight from where it stands at ``speed`` [m/s] and has
    the ball once within ``reach`` [m]; the keeper (index ``keeper`` into the
    opponents, -1 for none) stays on its line. The first index wins a tie among
    ours; an opponent must be strictly first, as in the 2D game.
    """
    best = math.inf
    who = 0
    for m in range(mate_x.shape[0]):
        t = arrival_time(x, y, mate_x[m], mate_y[m], reach, speed)
        if t < best:
            best = t
            who = m
    theirs = math.inf
    for k in range(opp_x.shape[0]):
        if k == keeper:
            t = keeper_time(x, y, opp_x[k], opp_y[k], goal_half_width, reach, speed)
        else:
            t = arrival_time(x, y, opp_x[k], opp_y[k], reach, speed)
        if t < theirs:
            theirs = t
    return best, who, theirs < best - _TIE_EPS, theirs


@kernel()
def touch(c, x, y, ready, receiver, contested, opp_time, known, mate_x, mate_y, opp_x, opp_y,
           keeper, goal_half_width, reach, speed):  # fmt: skip
    """Fill cell ``c``'s entries (centre x, y) of the lazily computed per-cell arrays."""
    ready[c], receiver[c], contested[c], opp_time[c] = cell_time(
        x, y, mate_x, mate_y, opp_x, opp_y, keeper, goal_half_width, reach, speed
    )
    known[c] = True


def opponent_first(opp_time: float, done: float) -> bool:
    """Whether an opponent at ``opp_time`` [s] touches the ball before our kicker is done
    at ``done`` [s] (strictly first, the 2D game's margin); :func:`team_search` writes
    the same test inline."""
    return opp_time < done - _TIE_EPS


@kernel()
def count_zones(ax, ay, bx, by, zx, zy, radius):
    """Opponent zones (centres zx, zy) within ``radius`` (<=) of the segment a–b."""
    return count_zones_first(ax, ay, bx, by, zx, zy, zx.shape[0], radius)


@kernel()
def count_zones_first(ax, ay, bx, by, zx, zy, n_zones, radius):
    """:func:`count_zones` over the first ``n_zones`` centres (no slice: see heap.py)."""
    n = 0
    for k in range(n_zones):
        if segment_point_distance(ax, ay, bx, by, zx[k], zy[k]) <= radius:
            n += 1
    return n


@kernel()
def zones_near(x0, y0, zx, zy, n_in, reach_max, out_x, out_y):
    """Copy those of the first ``n_in`` zone centres within ``reach_max`` of (x0, y0) to
    out_x/out_y; their count."""
    n = 0
    for k in range(n_in):
        if math.hypot(zx[k] - x0, zy[k] - y0) <= reach_max:
            out_x[n] = zx[k]
            out_y[n] = zy[k]
            n += 1
    return n


@kernel()
def stance_time(x, y, ux1, uy1, ux2, uy2, mate_x, mate_y, reach, speed):
    """Our first robot's walking time [s] to a lateral kick's stance beside the ball at (x, y),
    and its index.

    The stance is at ``reach`` from the ball along (ux1, uy1) or (ux2, uy2) (unit
    vectors from the ball, one per foot); the robot must stand there, not anywhere
    within reach. The first stance, then the first index, wins a tie.
    """
    best = math.inf
    who = 0
    for m in range(mate_x.shape[0]):
        t1 = math.hypot(x + reach * ux1 - mate_x[m], y + reach * uy1 - mate_y[m]) / speed
        t2 = math.hypot(x + reach * ux2 - mate_x[m], y + reach * uy2 - mate_y[m]) / speed
        t = t1 if t1 <= t2 else t2
        if t < best:
            best = t
            who = m
    return best, who


# The search calls it only for a lateral edge still open, with the edge's four numbers
# (benchmarks/bench_team_ab.py --rev main, 18 Dec): called for every edge, the {2}
# search was 1.3 times slower at p50; given the stance arrays and the edge's index
# instead, the full set's was 1.5 times slower at p99.
@kernel()
def lateral_departure(label, x, y, ux1, uy1, ux2, uy2, mate_x, mate_y, reach, speed):
    """When a lateral kick from the cell at (x, y), whose label (kick time) is ``label``
    [s], leaves [s]: the later of the label and our first robot's walk to one of its
    stances (:func:`stance_time`), still non-decreasing in the label, so the search stays
    exact. A straight kick leaves at its label.
    """
    st, _ = stance_time(x, y, ux1, uy1, ux2, uy2, mate_x, mate_y, reach, speed)
    return st if st > label else label


#: A robot closer than this [m] to the ball has no way to turn along
#: (:func:`kickplan.walkmodel.approach_turn`'s 1 mm rule).
_ON_BALL_M = 1e-3


@kernel()
def pose_to(x, y, rx, ry):
    """Distance [m] and bearing [rad] from a robot at (rx, ry) to the ball at (x, y): the
    way the walk model measures its turn from. One kernel for the search and the plan's
    rebuild, so both see the same bits."""
    return math.hypot(x - rx, y - ry), math.atan2(y - ry, x - rx)


@kernel()
def setup_time(overhead_s, turn_s_per_rad, detour_s, walk_s, distance, bearing, heading):
    """The walk model's set-up [s] of a kick with the kicker's heading ``heading`` [rad],
    for a robot that started ``distance`` [m] from the ball along ``bearing`` [rad]
    (:func:`pose_to`): ``overhead_s`` plus :func:`kickplan.walkmodel.turn_time` of the
    turn between its way to the ball and the heading. Everything of the model but the
    walk itself, which the team planner races at ``robot_speed`` (opponents too).
    """
    turn = 0.0
    if distance >= _ON_BALL_M:
        d = heading - bearing
        turn = abs(math.atan2(math.sin(d), math.cos(d)))
    return overhead_s + turn_time(turn_s_per_rad, detour_s, walk_s, distance, turn)


@kernel()
def lateral_setup(x, y, ux1, uy1, ux2, uy2, heading, alpha, mate_x, mate_y, mate_dist,
                  mate_bearing, reach, speed, overhead_s, turn_s_per_rad, detour_s,
                  walk_s):  # fmt: skip
    """With a walk model: when our first robot is done setting up a lateral kick from the
    cell at (x, y) along ``heading`` [rad] [s], its index, and its stance (0 or 1).

    Each robot walks to a stance (:func:`stance_time`'s) and sets up facing the kick
    turned by the type's ball offset ``alpha`` [rad], away from that stance's side
    (heading − alpha at the first stance, + alpha at the second); ``mate_dist`` and
    ``mate_bearing`` are each robot's :func:`pose_to` the cell. The least sum wins;
    the first stance, then the first index, on a tie.
    """
    best = math.inf
    who = 0
    side = 0
    for m in range(mate_x.shape[0]):
        t1 = math.hypot(x + reach * ux1 - mate_x[m], y + reach * uy1 - mate_y[m]) / speed
        t1 += setup_time(overhead_s, turn_s_per_rad, detour_s, walk_s, mate_dist[m],
                         mate_bearing[m], heading - alpha)  # fmt: skip
        t2 = math.hypot(x + reach * ux2 - mate_x[m], y + reach * uy2 - mate_y[m]) / speed
        t2 += setup_time(overhead_s, turn_s_per_rad, detour_s, walk_s, mate_dist[m],
                         mate_bearing[m], heading + alpha)  # fmt: skip
        t = t1
        s = 0
        if t2 < t1:
            t = t2
            s = 1
        if t < best:
            best = t
            who = m
            side = s
    return best, who, side
