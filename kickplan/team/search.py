"""The team planner's search kernel, compiled with numba.

A label-setting time-dependent A*. The label of a cell is the pair
(risk, kick time): the time the ball is kicked *from* that cell, which is when
both the ball has come to rest there and our first receiver has walked there
(every robot walks from t = 0; waiting is allowed). An edge (a kick of one type
along one ring offset) from a cell kicked at time t reaches its target at
t + travel, and the target is kicked at max(t + travel, ready[target]). That map
is non-decreasing in t (arriving earlier never hurts), and each edge's risk does
not depend on t, so the lexicographic order (risk, time) is preserved along
edges and one label per cell is exact, as in Dijkstra.

Risk of an edge: ``LOSS_RISK`` if an opponent reaches the target cell strictly
before our first receiver (the 2D game's interception at rest, a sure loss),
plus one per opponent zone the ball's path enters (each a 0.5 pass-through draw
in the 2D game). Minimising risk lexicographically first therefore maximises
the plan's success probability under the game's rules; time breaks ties.

Heuristic ``admissible``: distance to the goal segment over the fastest launch
speed of the rings. The ball never moves faster, and the kick time only adds
waiting, so it never overestimates; it is also consistent (triangle
inequality), so the first time the goal is popped its label is optimal. It
also bounds the risk still to come (``far_risk`` in :func:`team_search`): the
heap orders states by (risk + that bound, f), which stays consistent.
"""

from __future__ import annotations

import math

import numpy as np

from kickplan.ballmodel import travel_time
from kickplan.jit import kernel

# The paper search's goal-segment distance: the heuristic's and the shot range's.
from kickplan.search import _goal_distance as goal_distance  # noqa: PLC2701
from kickplan.search import walk_back
from kickplan.team.heap import heap_compact, heap_pop, heap_push
from kickplan.team.rules import (
    count_zones_first,
    lateral_departure,
    lateral_setup,
    opponent_first,
    pose_to,
    setup_floor,
    setup_time,
    shot_setup_floor,
    touch,
    zones_near,
)

__all__ = ["team_search", "TEAM_HEURISTIC_CODES", "LOSS_RISK"]

#: Heuristic names and kernel codes.
TEAM_HEURISTIC_CODES = {"admissible": 1, "zero": 0}

#: Risk of a kick whose target an opponent reaches first; larger than any zone count,
#: so one lost reception outweighs every number of zone crossings.
LOSS_RISK = 1 << 20

_GOAL_EPS = 1e-9  # SPEC: goal-line crossing tolerance at the posts
_TIE_EPS = 1e-12  # the 2D game's tie margin (rules.py): an opponent must be strictly first


@kernel()
def setup_departure(o, gs, raced, theirs, x0, y0, ready_s, dist_s, way_c, way_s, off_lateral,
                    stance_x1, stance_y1, stance_x2, stance_y2, head_c1, head_s1, head_c2,
                    head_s2, mate_x, mate_y, mate_dist, mate_c, mate_s, reach, robot_speed,
                    walk_overhead, walk_turn, walk_detour, walk_walk):  # fmt: skip
    """With a walk model: when offset ``o``'s kick from the cell at (x0, y0), labelled
    ``gs`` [s], leaves (the later of the label and our kicker's set-up) and whether it is
    stolen (the cell is ``raced`` and an opponent is there, at ``theirs`` [s], strictly
    before the set-up is done). A straight kick's kicker is the state's, ready at
    ``ready_s``, having walked ``dist_s`` along (``way_c``, ``way_s``); a lateral kick's:
    :func:`lateral_setup`. The field and the goal edges both leave this way."""
    if off_lateral[o]:
        done, _, _ = lateral_setup(x0, y0, stance_x1[o], stance_y1[o], stance_x2[o],
                                   stance_y2[o], head_c1[o], head_s1[o], head_c2[o],
                                   head_s2[o], mate_x, mate_y, mate_dist, mate_c, mate_s, reach,
                                   robot_speed, walk_overhead, walk_turn, walk_detour,
                                   walk_walk)  # fmt: skip
    else:
        done = ready_s + setup_time(walk_overhead, walk_turn, walk_detour, walk_walk, dist_s,
                                    way_c, way_s, head_c1[o], head_s1[o])  # fmt: skip
    return (done if done > gs else gs), (raced and opponent_first(theirs, done))


@kernel()
def team_search(
    nx,
    ny,
    cell,
    x_min,
    y_min,
    start_i,
    start_j,
    start_ready,
    ball_dx,
    ball_dy,
    off_di,
    off_dj,
    off_len,
    off_lateral,
    stance_x1,
    stance_y1,
    stance_x2,
    stance_y2,
    goal_x,
    goal_half_y,
    mate_x,
    mate_y,
    opp_x,
    opp_y,
    keeper,
    reach,
    robot_speed,
    first_zx,
    first_zy,
    later_zx,
    later_zy,
    keeper_x,
    keeper_half_width,
    has_keeper,
    opponent_radius,
    heuristic,
    inv_vmax,
    model_kind,
    model_speed,
    model_decel,
    model_drag,
    has_setup,
    walk_overhead,
    walk_turn,
    walk_detour,
    walk_walk,
    start_kicker,
    head_c1,
    head_s1,
    head_c2,
    head_s2,
):
    """Search from the start cell to the goal.

    ``first_z*``: the opponents where they stand (zones of the first kick, whose
    segment is shifted by (``ball_dx``, ``ball_dy``), the ball's offset from its
    cell centre: the kick leaves from the ball itself, not from the centre).
    ``later_z*``: the field opponents where they stand; for later kicks the
    keeper (if ``has_keeper``) is added on its line x = ``keeper_x`` at the
    kicking cell's y clamped to the goal mouth (it tracks the ball).

    A lateral offset (``off_lateral``) leaves when the ball is there and our first
    robot stands at one of its stances (unit vectors ``stance_*`` from the kicking
    cell's centre, at ``reach``): max(label, stance time), again non-decreasing in
    the label, so the search stays exact.

    With a walk model that has set-up terms (``has_setup``; ``walk_*`` its
    overhead, s/rad, detour and walk terms) a kick leaves when the ball is there
    and our kicker is done setting up for it: max(label, done) with done = the
    kicker's straight walk + :func:`setup_time` for the kicker's heading
    (``head_c1``, ``head_s1``: its unit vector, the kick's direction for a
    straight kick; a lateral kick's at its first and second stance, its kicker
    and stance from :func:`lateral_setup`). A straight kick is made by the cell's
    first receiver (the start's by ``start_kicker``). The label stays the
    reception time, non-decreasing along edges as before, so the search is exact.
    The race at a cell is then judged on the edge that leaves it, since done
    depends on the kick's direction: an opponent there strictly before done
    (``opp_time``) touches the ball first and steals it, a lost reception
    (``LOSS_RISK``) unless the reception is already lost. The start is not raced,
    as without a walk model. Opponents keep their bare walk-and-touch.

    Each cell's receiver time and contest (:func:`cell_time`) is computed the
    first time an edge reaches it: most of the field is never touched.

    Returns ``(found, risk, time, expanded, path_states, path_offsets, ready,
    receiver, contested, opp_time)``; the path lists, from the first kick on, the state
    each kick leaves (the start is ``nx * ny``) and the ring offset it uses; the
    per-cell arrays are valid for the cells the search touched (the path's).
    """
    n_cells = nx * ny
    start = n_cells
    goal = n_cells + 1
    n_states = n_cells + 2
    g = np.full(n_states, np.inf)
    risk = np.full(n_states, np.iinfo(np.int64).max)
    closed = np.zeros(n_states, np.bool_)
    parent = np.full(n_states, -1, np.int64)
    parent_off = np.full(n_states, -1, np.int64)
    n_off = off_di.shape[0]
    ready = np.empty(n_cells)
    receiver = np.empty(n_cells, np.int64)
    contested = np.zeros(n_cells, np.bool_)
    opp_time = np.empty(n_cells)
    known = np.zeros(n_cells, np.bool_)
    n_mates = mate_x.shape[0]
    mate_dist = np.empty(n_mates)
    mate_c = np.empty(n_mates)
    mate_s = np.empty(n_mates)
    any_lateral = False
    for o in range(off_di.shape[0]):
        any_lateral = any_lateral or off_lateral[o]

    off_time = np.empty(n_off)
    longest = 0.0
    for o in range(n_off):
        off_time[o] = travel_time(
            model_kind, model_speed, model_decel, model_drag, off_len[o], off_len[o]
        )
        if off_len[o] > longest:
            longest = off_len[o]
    zone_reach = longest + opponent_radius + 1e-9
    shot_reach = longest + 1e-6  # no goal edge starts farther from the goal segment
    n_z = max(first_zx.shape[0], later_zx.shape[0] + 1)
    near_x = np.empty(n_z)
    near_y = np.empty(n_z)
    later_all_x = np.empty(later_zx.shape[0] + 1)
    later_all_y = np.empty(later_zx.shape[0] + 1)
    later_all_x[: later_zx.shape[0]] = later_zx
    later_all_y[: later_zy.shape[0]] = later_zy
    n_later = later_zx.shape[0] + (1 if has_keeper else 0)

    # Fixed capacity above the state count: compacting a full heap always frees room.
    cap = 2 * n_states
    hr = np.empty(cap, np.int64)
    hf = np.empty(cap, np.float64)
    hc = np.empty(cap, np.int64)
    hs = np.empty(cap, np.int64)
    last = np.full(n_states, -1, np.int64)  # counter of each state's latest push
    size = 0
    counter = 0

    # Risk bound of the admissible heuristic: a goal edge is at most `longest` long, so
    # only cells within `longest` of the goal segment can shoot. If an opponent is
    # first at every one of them, every plan pays a lost reception before its shot
    # unless it shoots from where it is: cells farther away then start at LOSS_RISK.
    # Without it, such a search would first expand every risk-free state on the field.
    far_risk = 0
    if heuristic == 1:
        far_risk = LOSS_RISK
        for i in range(nx - 1, -1, -1):  # nearest the goal first: a free cell ends it soon
            x = x_min + cell * (i + 0.5)
            if goal_x - x > shot_reach:
                break
            for j in range(ny):
                y = y_min + cell * (j + 0.5)
                if goal_distance(x, y, goal_x, goal_half_y) > shot_reach:
                    continue
                c = i * ny + j
                if not known[c]:
                    touch(c, x, y, ready, receiver, contested, opp_time, known, mate_x, mate_y,
                          opp_x, opp_y, keeper, keeper_half_width, reach,
                          robot_speed)  # fmt: skip
                if contested[c]:
                    continue
                if has_setup:
                    # With a walk model a shot from here is stolen during its set-up if an
                    # opponent is there before even the least set-up is done.
                    # The overhead first: it alone decides most cells, and is cheap.
                    if opp_time[c] < ready[c] + walk_overhead - 1e-9 - _TIE_EPS:
                        continue
                    rd, rc, rs_ = pose_to(x, y, mate_x[receiver[c]], mate_y[receiver[c]])
                    floor = shot_setup_floor(walk_overhead, walk_turn, walk_detour, walk_walk,
                                             rd, rc, rs_, x, y, goal_x, goal_half_y,
                                             any_lateral)  # fmt: skip
                    if opp_time[c] < ready[c] + floor - _TIE_EPS:
                        continue
                far_risk = 0
                break
            if far_risk == 0:
                break

    g[start] = start_ready
    risk[start] = 0
    sx = x_min + cell * (start_i + 0.5)
    sy = y_min + cell * (start_j + 0.5)
    h0 = 0.0
    hr0 = 0
    if heuristic == 1:
        d0 = goal_distance(sx, sy, goal_x, goal_half_y)
        h0 = d0 * inv_vmax
        hr0 = far_risk if d0 > shot_reach else 0
    size = heap_push(hr, hf, hc, hs, size, hr0, start_ready + h0, counter, start)
    last[start] = counter
    counter += 1
    expanded = 0
    found = False

    while size > 0:
        s, size = heap_pop(hr, hf, hc, hs, size)
        if closed[s]:
            continue  # stale: this state was expanded with a better label
        if s == goal:
            found = True
            break
        closed[s] = True
        expanded += 1
        if s == start:
            ci = start_i
            cj = start_j
        else:
            ci = s // ny
            cj = s - ci * ny
        gs = g[s]
        rs = risk[s]
        x0 = x_min + cell * (ci + 0.5)
        y0 = y_min + cell * (cj + 0.5)
        if s == start:
            nz = zones_near(
                x0, y0, first_zx, first_zy, first_zx.shape[0], zone_reach, near_x, near_y
            )
        else:
            if has_keeper:
                later_all_x[n_later - 1] = keeper_x
                later_all_y[n_later - 1] = min(max(y0, -keeper_half_width), keeper_half_width)
            nz = zones_near(x0, y0, later_all_x, later_all_y, n_later, zone_reach, near_x, near_y)
        # Zone tests of the first kick start at the ball; later kicks at the cell centre.
        sdx = ball_dx if s == start else 0.0
        sdy = ball_dy if s == start else 0.0
        # The set-up's per-state part: who kicks straight from here, from how far and
        # along which way it came, and whether an opponent can steal during its set-up.
        raced = False
        theirs = np.inf
        ready_s = gs
        dist_s = 0.0
        way_c = 1.0
        way_s = 0.0
        if has_setup:
            who = start_kicker if s == start else receiver[s]
            ready_s = start_ready if s == start else ready[s]
            dist_s, way_c, way_s = pose_to(x0, y0, mate_x[who], mate_y[who])
            if s != start and not contested[s]:
                raced = True
                theirs = opp_time[s]
            if any_lateral:
                for m in range(n_mates):
                    mate_dist[m], mate_c[m], mate_s[m] = pose_to(x0, y0, mate_x[m], mate_y[m])
        for o in range(n_off):
            ti = ci + off_di[o]
            tj = cj + off_dj[o]
            if 0 <= ti < nx and 0 <= tj < ny:
                child = ti * ny + tj
                if closed[child]:
                    continue
                x1 = x_min + cell * (ti + 0.5)
                y1 = y_min + cell * (tj + 0.5)
                if not known[child]:
                    touch(child, x1, y1, ready, receiver, contested, opp_time, known, mate_x,
                          mate_y, opp_x, opp_y, keeper, keeper_half_width, reach,
                          robot_speed)  # fmt: skip
                dep = gs
                stolen = False
                if has_setup:
                    dep, stolen = setup_departure(o, gs, raced, theirs, x0, y0, ready_s, dist_s,
                                                  way_c, way_s, off_lateral, stance_x1,
                                                  stance_y1, stance_x2, stance_y2, head_c1,
                                                  head_s1, head_c2, head_s2, mate_x, mate_y,
                                                  mate_dist, mate_c, mate_s, reach, robot_speed,
                                                  walk_overhead, walk_turn, walk_detour,
                                                  walk_walk)  # fmt: skip
                elif off_lateral[o]:  # only for edges still open: the stance walk costs time
                    dep = lateral_departure(gs, x0, y0, stance_x1[o], stance_y1[o], stance_x2[o],
                                            stance_y2[o], mate_x, mate_y, reach,
                                            robot_speed)  # fmt: skip
                at = dep + off_time[o]
                kick_t = at if at >= ready[child] else ready[child]
                r = rs + LOSS_RISK if contested[child] else rs
                if stolen:
                    r += LOSS_RISK
                # Zones only add risk: count them only when the label could still improve.
                if r > risk[child] or (r == risk[child] and kick_t >= g[child]):
                    continue
                r += count_zones_first(
                    x0 + sdx, y0 + sdy, x1 + sdx, y1 + sdy, near_x, near_y, nz, opponent_radius
                )
                if r < risk[child] or (r == risk[child] and kick_t < g[child]):
                    g[child] = kick_t
                    risk[child] = r
                    parent[child] = s
                    parent_off[child] = o
                    h = 0.0
                    r_key = r
                    f_key = kick_t
                    if heuristic == 1:
                        d1 = goal_distance(x1, y1, goal_x, goal_half_y)
                        h = d1 * inv_vmax
                        if d1 > shot_reach:
                            r_key += far_risk
                        elif has_setup and not contested[child]:
                            # Its own shot is raced too: with no free shooting cell, a
                            # steal is still to come from here as from a far cell.
                            r_key += far_risk
                        if has_setup:
                            rd = math.hypot(x1 - mate_x[receiver[child]],
                                            y1 - mate_y[receiver[child]])  # fmt: skip
                            floor = setup_floor(walk_overhead, walk_walk, rd, any_lateral)
                            # No kick from here leaves before its receiver is set up: the
                            # key max(label, ready + floor) + h still never decreases
                            # along an edge (the edge leaves no earlier than that).
                            if ready[child] + floor > f_key:
                                f_key = ready[child] + floor
                            # Every kick from here is stolen if an opponent is there before
                            # the least set-up of any kick is done.
                            if (
                                r_key == r
                                and not contested[child]
                                and opp_time[child] < ready[child] + floor - _TIE_EPS
                            ):
                                r_key += LOSS_RISK
                    if size == cap:
                        size = heap_compact(hr, hf, hc, hs, size, last, closed)
                    size = heap_push(hr, hf, hc, hs, size, r_key, f_key + h, counter, child)
                    last[child] = counter
                    counter += 1
            elif ti >= nx and x_min + cell * (ti + 0.5) > goal_x:
                x1 = x_min + cell * (ti + 0.5)
                y1 = y_min + cell * (tj + 0.5)
                t = (goal_x - x0) / (x1 - x0)
                yc = y0 + t * (y1 - y0)
                if abs(yc) > goal_half_y + _GOAL_EPS:
                    continue
                s_travel = t * off_len[o]
                dep = gs
                stolen = False
                if has_setup:
                    dep, stolen = setup_departure(o, gs, raced, theirs, x0, y0, ready_s, dist_s,
                                                  way_c, way_s, off_lateral, stance_x1,
                                                  stance_y1, stance_x2, stance_y2, head_c1,
                                                  head_s1, head_c2, head_s2, mate_x, mate_y,
                                                  mate_dist, mate_c, mate_s, reach, robot_speed,
                                                  walk_overhead, walk_turn, walk_detour,
                                                  walk_walk)  # fmt: skip
                elif off_lateral[o]:  # only for edges still open: the stance walk costs time
                    dep = lateral_departure(gs, x0, y0, stance_x1[o], stance_y1[o], stance_x2[o],
                                            stance_y2[o], mate_x, mate_y, reach,
                                            robot_speed)  # fmt: skip
                at = dep + travel_time(
                    model_kind, model_speed, model_decel, model_drag, off_len[o], s_travel
                )
                rg = rs + LOSS_RISK if stolen else rs
                if rg > risk[goal] or (rg == risk[goal] and at >= g[goal]):
                    continue
                xc = x0 + t * (x1 - x0)
                r = rg + count_zones_first(
                    x0 + sdx, y0 + sdy, xc + sdx, yc + sdy, near_x, near_y, nz, opponent_radius
                )
                if r < risk[goal] or (r == risk[goal] and at < g[goal]):
                    g[goal] = at
                    risk[goal] = r
                    parent[goal] = s
                    parent_off[goal] = o
                    if size == cap:
                        size = heap_compact(hr, hf, hc, hs, size, last, closed)
                    size = heap_push(hr, hf, hc, hs, size, r, at, counter, goal)
                    last[goal] = counter
                    counter += 1

    if not found:
        empty = np.empty(0, np.int64)
        return False, 0, np.inf, expanded, empty, empty, ready, receiver, contested, opp_time
    states, offs = walk_back(parent, parent_off, start, goal)
    return True, risk[goal], g[goal], expanded, states, offs, ready, receiver, contested, opp_time
