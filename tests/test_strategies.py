"""The four strategies as policies over the game state."""

from __future__ import annotations

import math

import numpy as np
import pytest

from kickplan import Planner
from kickplan.game import (
    ExpertPolicy,
    ExpertTable,
    ForwardPolicy,
    Game,
    GameConfig,
    GameError,
    PlanningPolicy,
    ReactivePolicy,
    make_layout,
    make_policy,
)
from kickplan.game.simulator import GameState
from kickplan.grid import Grid
from kickplan.rings import kick_rings
from kickplan.search import segment_point_distance


def state(ball, mates, opps):
    return GameState(
        ball=tuple(ball),
        teammates=np.array(mates, float),
        opponents=np.array(opps, float),
        goalkeeper=None,
        kicker=0,
        time=0.0,
        kicks=0,
    )


def test_forward_kicks_at_the_goal_centre():
    d, L = ForwardPolicy(2.0)(state((0.5, 1.0), [(0.3, 1.0)], []))
    assert d == pytest.approx(math.atan2(-1.0, 4.0)) and L == 2.0


def test_planning_kicks_the_plans_first_edge():
    st = state(
        (-3.0, 0.2),
        [(-3.2, 0.2), (0.0, 1.5), (0.0, -1.5)],
        [(-3.8, 0.0), (0.5, 0.0), (2.0, -1.0), (4.3, 0.0)],
    )
    plan = Planner((4.0,)).plan(st.ball, st.teammates, st.opponents)
    d, L = PlanningPolicy(4.0)(st)
    assert d == plan.kicks[0].direction_rad and plan.kicks[0].length == L


def brute_force_reactive(st, kick_length):
    """cost + paper heuristic of every single kick, straight from SPEC section 3."""
    g, ring = Grid(), kick_rings((kick_length,))
    si, sj = g.snap(*st.ball)
    x0, y0 = g.centre(si, sj)
    approach0 = min(math.dist(m, (x0, y0)) for m in st.teammates) / 0.25
    best = (math.inf, None)
    for o in range(len(ring)):
        ti, tj = si + int(ring.di[o]), sj + int(ring.dj[o])
        x1, y1 = g.centre(ti, tj)
        ell = float(ring.length[o])
        if g.in_grid(ti, tj):
            ex, ey, s, h = x1, y1, ell, math.hypot(max(4.5 - x1, 0), max(abs(y1) - 1.2, 0))
            h += min(math.dist(m, (x1, y1)) for m in st.teammates) / 0.25
        elif x1 > 4.5:
            t = (4.5 - x0) / (x1 - x0)
            ex, ey = 4.5, y0 + t * (y1 - y0)
            if abs(ey) > 1.2 + 1e-9:
                continue
            s, h = t * ell, 0.0
        else:
            continue
        hit = any(segment_point_distance(x0, y0, ex, ey, *p) <= 0.2 for p in st.opponents)
        f = approach0 + s * (2.0 if hit else 1.0) + h
        if f < best[0]:
            best = (f, (math.atan2(y1 - y0, x1 - x0), ell))
    return best[1]


@pytest.mark.parametrize("k", range(8))
@pytest.mark.parametrize("kick_length", [2.0, 4.0])
def test_reactive_is_the_best_single_kick(k, kick_length):
    lay = make_layout("random" if k % 2 else "attack", k, seed=11)
    st = state(lay.ball, lay.teammates, lay.opponents)
    d, L = ReactivePolicy(kick_length)(st)
    bd, bL = brute_force_reactive(st, kick_length)
    assert d == pytest.approx(bd, abs=1e-12) and pytest.approx(bL) == L


def table_at(ball, rows):
    """A table whose lattice point nearest ``ball`` holds ``rows`` (orientation, tolerance)."""
    ix, iy = round((ball[0] + 4.5) / 0.2), round((ball[1] + 3.0) / 0.2)
    return ExpertTable(
        0.2, tuple((ix, iy, "classic", o, t, -1.0 - k) for k, (o, t) in enumerate(rows))
    )


def test_expert_skips_candidates_through_an_opponent_zone():
    ball = (0.0, 0.0)
    table = table_at(ball, [(0.0, 0.0), (0.5, 0.0), (-0.5, 0.0)])
    pol = ExpertPolicy(table, 4.0)
    assert pol(state(ball, [(-0.2, 0)], [(-3, -2)]))[0] == 0.0
    assert pol(state(ball, [(-0.2, 0)], [(2.0, 0.0)]))[0] == 0.5
    blocked = [
        (2.0, 0.0),
        (2.0 * math.cos(0.5), 2.0 * math.sin(0.5)),
        (2.0 * math.cos(0.5), -2.0 * math.sin(0.5)),
    ]
    assert pol(state(ball, [(-0.2, 0)], blocked)) == (0.0, 4.0)  # all blocked: the best-ranked


def test_expert_tolerance_candidates_nearest_first():
    ball = (1.0, 1.0)
    table = table_at(ball, [(0.3, math.radians(10.0))])
    got = table.candidates(*ball)
    step = math.radians(5.0)
    assert got == pytest.approx([0.3, 0.3 + step, 0.3 - step, 0.3 + 2 * step, 0.3 - 2 * step])


def test_expert_only_checks_the_path_up_to_the_goal_line():
    ball = (3.5, 0.0)
    pol = ExpertPolicy(table_at(ball, [(0.0, 0.0), (1.0, 0.0)]), 4.0)
    # An opponent behind the goal line, on the kick's extension: not in the way.
    assert pol(state(ball, [(3.3, 0.0)], [(5.0, 0.0)]))[0] == 0.0


def test_make_policy_names_the_choices():
    with pytest.raises(
        GameError,
        match="strategy: unknown strategy 'greedy'; choose planning, reactive, forward, expert",
    ):
        make_policy("greedy", 4.0)
    with pytest.raises(GameError, match="expert strategy needs a table"):
        make_policy("expert", 4.0)


def test_policies_run_through_the_game_api():
    table = table_at((0, 0), [(0.0, 0.0)])
    for name in ("planning", "reactive", "forward", "expert"):
        pol = make_policy(name, 4.0, expert_table=table)
        g = Game(GameConfig(), make_layout("attack", 0), np.random.default_rng(0))
        d, L = pol(g.observe())
        assert math.isfinite(d) and L > 0
