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
from kickplan.walkmodel import AT_POSE_M, turn_time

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
    "opponent_first",
    "pose_to",
    "setup_time",
    "lateral_setup",
    "setup_floor",
    "shot_setup_floor",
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
    and, when none is, the first opponent's time [s] (inf without opponents).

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
        if t < best - _TIE_EPS:
            break  # lost: the first opponent's time is then not needed (nothing races it)
    return best, who, theirs < best - _TIE_EPS, theirs


@kernel()
def touch(c, x, y, ready, receiver, contested, opp_time, known, mate_x, mate_y, opp_x, opp_y,
           keeper, goal_half_width, reach, speed):  # fmt: skip
    """Fill cell ``c``'s entries (centre x, y) of the lazily computed per-cell arrays."""
    ready[c], receiver[c], contested[c], opp_time[c] = cell_time(
        x, y, mate_x, mate_y, opp_x, opp_y, keeper, goal_half_width, reach, speed
    )
    known[c] = True


@kernel()
def opponent_first(opp_time, done):
    """Whether an opponent at ``opp_time`` [s] touches the ball before our kicker is done
    at ``done`` [s] (strictly first, the 2D game's margin): the search's steal and the
    plan's rebuild of it."""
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
    """Distance [m] from a robot at (rx, ry) to the ball at (x, y) and the unit vector of
    that way (cos, sin; (1, 0) on the ball): what the walk model measures its turn from.
    One kernel for the search and the plan's rebuild, so both see the same bits."""
    d = math.hypot(x - rx, y - ry)
    if d > 0.0:
        return d, (x - rx) / d, (y - ry) / d
    return d, 1.0, 0.0


@kernel()
def setup_time(overhead_s, turn_s_per_rad, detour_s, walk_s, distance, way_c, way_s, head_c,
               head_s):  # fmt: skip
    """The walk model's set-up [s] of a kick with the kicker's heading (``head_c``,
    ``head_s``: its unit vector), for a robot that started ``distance`` [m] from the ball
    along the unit vector (``way_c``, ``way_s``) (:func:`pose_to`): ``overhead_s`` plus
    :func:`kickplan.walkmodel.turn_time` of the turn [rad, 0..π] between the two.
    Everything of the model but the walk itself, which the team planner races at
    ``robot_speed`` (opponents too). The turn is atan2(|cross|, dot) of the two unit
    vectors: one atan2 per edge, no sin or cos (the search calls it on every edge).
    """
    turn = 0.0
    if distance >= _ON_BALL_M:
        turn = math.atan2(abs(head_s * way_c - head_c * way_s), head_c * way_c + head_s * way_s)
    return overhead_s + turn_time(turn_s_per_rad, detour_s, walk_s, distance, turn)


@kernel()
def lateral_setup(x, y, ux1, uy1, ux2, uy2, hc1, hs1, hc2, hs2, mate_x, mate_y, mate_dist,
                  mate_c, mate_s, reach, speed, overhead_s, turn_s_per_rad, detour_s,
                  walk_s):  # fmt: skip
    """With a walk model: when our first robot is done setting up a lateral kick from the
    cell at (x, y) [s], its index, and its stance (0 or 1).

    Each robot walks to a stance (:func:`stance_time`'s) and sets up facing the kick
    turned by the type's ball offset away from that stance's side: heading unit vector
    (``hc1``, ``hs1``) at the first stance, (``hc2``, ``hs2``) at the second;
    ``mate_dist``, ``mate_c``, ``mate_s`` are each robot's :func:`pose_to` the cell.
    The least sum wins; the first stance, then the first index, on a tie.
    """
    best = math.inf
    who = 0
    side = 0
    for m in range(mate_x.shape[0]):
        t1 = math.hypot(x + reach * ux1 - mate_x[m], y + reach * uy1 - mate_y[m]) / speed
        t1 += setup_time(overhead_s, turn_s_per_rad, detour_s, walk_s, mate_dist[m],
                         mate_c[m], mate_s[m], hc1, hs1)  # fmt: skip
        t2 = math.hypot(x + reach * ux2 - mate_x[m], y + reach * uy2 - mate_y[m]) / speed
        t2 += setup_time(overhead_s, turn_s_per_rad, detour_s, walk_s, mate_dist[m],
                         mate_c[m], mate_s[m], hc2, hs2)  # fmt: skip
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


#: Slack [rad] and [s] of the set-up floors below: a floor must never exceed a time the
#: search computes another way, whatever the rounding.
_FLOOR_SLACK = 1e-9


@kernel()
def setup_floor(overhead_s, walk_s, distance, any_lateral):
    """The least set-up [s] of any kick from a cell whose first receiver started
    ``distance`` [m] from it: the overhead, and the walk term from beyond the kick pose
    (:data:`kickplan.walkmodel.AT_POSE_M`; not with lateral kicks, whose kicker may be
    another robot, never earlier at its stance than the receiver at the cell)."""
    t = overhead_s
    if distance > AT_POSE_M and not any_lateral:
        t += walk_s
    return t - _FLOOR_SLACK


@kernel()
def shot_setup_floor(overhead_s, turn_s_per_rad, detour_s, walk_s, distance, way_c, way_s, x,
                     y, goal_x, goal_half_y, any_lateral):  # fmt: skip
    """The least set-up [s] of a shot from the cell at (x, y) by its first receiver
    (:func:`pose_to` gives ``distance`` and the way's unit vector): a goal edge's heading
    lies between the directions to the two ends of the goal segment |y| <=
    ``goal_half_y`` at ``goal_x``, so its turn is at least the way's angle to that
    interval, and :func:`setup_time` grows with the turn. With lateral kicks:
    :func:`setup_floor`."""
    if any_lateral or distance < _ON_BALL_M:
        return setup_floor(overhead_s, walk_s, distance, any_lateral)
    bearing = math.atan2(way_s, way_c)
    half = goal_half_y + 1e-6  # the goal-line test's own tolerance is 1e-9 m
    lo = math.atan2(-half - y, goal_x - x)
    hi = math.atan2(half - y, goal_x - x)
    turn = 0.0
    if bearing < lo or bearing > hi:
        d_lo = bearing - lo
        d_hi = bearing - hi
        turn = min(abs(math.atan2(math.sin(d_lo), math.cos(d_lo))),
                   abs(math.atan2(math.sin(d_hi), math.cos(d_hi))))  # fmt: skip
        turn = max(turn - _FLOOR_SLACK, 0.0)
    return overhead_s + turn_time(turn_s_per_rad, detour_s, walk_s, distance, turn) - _FLOOR_SLACK
