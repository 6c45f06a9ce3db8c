"""The team planner returns the optimum of its model, against an independent reference.

tests/reference_team.py is a plain-Python time-dependent Dijkstra over the
explicit graph (built from reference_graph.py's SPEC rings and edges, with the
team rules written again). On small fields it must agree with the numba A*
(both heuristics, both ball models, with and without lateral kicks) on the
plan's risk exactly and on its time to 1e-9; the plan's own kicks must add up to
what it reports.
"""

from __future__ import annotations

import dataclasses
import math
from functools import cache

import numpy as np
import pytest
import reference_graph as ref
import reference_team as rt

from kickplan import Field, PlannerParams, TeamPlanner
from kickplan.ballmodel import BallModel
from kickplan.team import KickType, kick_types_from_lengths
from kickplan.walkmodel import WalkModel

SMALL = ref.Geometry(half_length=2.0, half_width=1.5, goal_half_width=0.6, post_clearance=0.1)
SMALL_FIELD = Field(length=4.0, width=3.0, goal_width=1.2)


def _random_problem(
    seed: int, kick_lengths, decel: float | None, lateral=(), setup=None
) -> tuple[rt.TeamProblem, dict]:
    rng = np.random.default_rng(seed)
    hl, hw = SMALL.half_length, SMALL.half_width
    ball = (float(rng.uniform(-hl, 0.5)), float(rng.uniform(-hw, hw)))
    a = rng.uniform(-math.pi, math.pi)
    mates = [(ball[0] + 0.2 * math.cos(a), ball[1] + 0.2 * math.sin(a))]
    for _ in range(int(rng.integers(1, 3))):
        mates.append((float(rng.uniform(-hl, hl)), float(rng.uniform(-hw, hw))))
    opps = [(float(rng.uniform(-hl, hl)), float(rng.uniform(-hw, hw))) for _ in range(3)]
    keeper = None
    if rng.random() < 0.7:  # a keeper on its line in front of the goal
        opps.append((hl - 0.2, float(rng.uniform(-0.5, 0.5))))
        keeper = len(opps) - 1
    speed = float(rng.choice([0.25, 0.5]))
    model = ref.Model("deceleration", deceleration=decel) if decel else ref.Model()
    problem = rt.TeamProblem(
        ball,
        tuple(mates),
        tuple(opps),
        keeper,
        tuple(kick_lengths),
        lateral_kicks=tuple(lateral),
        robot_speed=speed,
        model=model,
        geo=SMALL,
        **_setup_terms(setup),
    )
    ball_model = BallModel("deceleration", deceleration=decel) if decel else BallModel()
    params = PlannerParams(robot_speed=speed, ball_model=ball_model)
    if setup is not None:
        # The model's own speed is not the team planner's (both teams walk at
        # robot_speed): a different one here must change nothing.
        overhead, per_rad, detour, walk = setup
        params = params.with_walk_model(
            WalkModel(0.7, overhead, per_rad, detour, walk, source="test")
        )
    return problem, {"params": params, "ball": ball, "mates": mates, "opps": opps, "keeper": keeper}


def _setup_terms(setup) -> dict:
    if setup is None:
        return {}
    keys = ("setup_overhead", "setup_per_rad", "setup_detour", "setup_walk")
    return dict(zip(keys, setup))


@cache
def _reference(seed: int, lengths: tuple[float, ...], decel: float | None, lateral=(), setup=None):
    return rt.optimum(_random_problem(seed, lengths, decel, lateral, setup)[0])


def _kick_types(lengths, lateral) -> tuple[KickType, ...]:
    lat = tuple(KickType(f"lateral{n}", length, off) for n, (length, off) in enumerate(lateral))
    return kick_types_from_lengths(lengths) + lat


def _check_plan(plan, expected, problem, mates) -> None:
    lost, zones, time_s = expected
    assert plan.ok
    assert (plan.lost_receptions, plan.zones) == (lost, zones)
    assert plan.cost == pytest.approx(time_s, abs=1e-9, rel=0)
    # The plan's kicks chain: each starts once the last one's ball is there, and a
    # straight kick is made by the last kick's receiver (a lateral one by whoever of
    # ours stands at its stance first), no earlier than that robot could walk there.
    first = plan.kicks[0]
    walk = min(rt._walk_time(problem, mx, my, *first.from_xy) for mx, my in mates)
    if first.kick_type.startswith("lateral") or problem.has_setup:
        assert first.kick_time_s >= walk - 1e-12
    else:
        assert first.kick_time_s == pytest.approx(walk, abs=1e-12)
    for a, b in zip(plan.kicks, plan.kicks[1:]):
        assert b.from_xy == a.to_xy
        if not b.kick_type.startswith("lateral"):
            assert b.kicker == a.receiver
        assert b.kick_time_s >= a.arrival_time_s
    assert plan.kicks[-1].goal and plan.kicks[-1].receiver is None


def _plan_checked(seed, lengths, decel, heuristic, lateral=(), setup=None):
    """Plan the random problem and check the plan against the reference optimum; returns
    the plan, the problem and its inputs, or None where both find no path."""
    problem, d = _random_problem(seed, lengths, decel, lateral, setup)
    expected = _reference(seed, lengths, decel, lateral, setup)
    planner = TeamPlanner(
        _kick_types(lengths, lateral), d["params"], SMALL_FIELD, heuristic=heuristic
    )
    plan = planner.plan(d["ball"], d["mates"], d["opps"], d["keeper"])
    if expected is None:
        assert plan.status == "no_path"
        return None
    _check_plan(plan, expected, problem, d["mates"])
    return plan, problem, d


CASES = [
    (seed, lengths, decel)
    for seed, (lengths, decel) in enumerate(
        [((1.0,), None), ((0.5, 1.0), None), ((1.0,), 0.5), ((0.55, 1.25), 0.8)] * 2
    )
]


@pytest.mark.parametrize("heuristic", ["admissible", "zero"])
@pytest.mark.parametrize("seed,lengths,decel", CASES)
def test_team_plan_is_the_reference_optimum(seed, lengths, decel, heuristic) -> None:
    _plan_checked(seed, lengths, decel, heuristic)


#: Lateral kicks alone, beside a straight kick, and with the very ring of a straight
#: kick (the planner keeps the straight kick on a shared offset; the reference has both).
LATERAL_CASES = [
    (seed, lengths, decel, lateral)
    for seed, (lengths, decel, lateral) in enumerate(
        [
            ((1.0,), None, ((0.7, 75.0),)),
            ((), None, ((0.9, 75.0),)),
            ((1.0,), 0.5, ((1.0, 75.0),)),
            ((0.55, 1.25), 0.8, ((0.8, 40.0),)),
            ((1.0,), None, ((0.6, 90.0),)),
            ((1.25,), None, ((0.75, 75.0),)),
        ],
        start=20,
    )
]


@pytest.mark.parametrize("heuristic", ["admissible", "zero"])
@pytest.mark.parametrize("seed,lengths,decel,lateral", LATERAL_CASES)
def test_team_plan_with_lateral_kicks_is_the_reference_optimum(
    seed, lengths, decel, lateral, heuristic
) -> None:
    _plan_checked(seed, lengths, decel, heuristic, lateral)


def test_lateral_cases_use_the_lateral_kick() -> None:
    """The lateral cases are not won by straight kicks alone: in some of them the optimum
    changes when the lateral kick is taken away, so the lateral rule is what is tested."""
    changed = 0
    for seed, lengths, decel, lateral in LATERAL_CASES:
        with_lateral = _reference(seed, lengths, decel, lateral)
        without = _reference(seed, lengths, decel) if lengths else None
        changed += with_lateral != without
    assert changed >= 2


def test_reference_cases_cover_risky_and_safe_optima() -> None:
    """The cases above include plans that must take a risk and plans that need none."""
    risks = []
    for seed, lengths, decel in CASES:
        best = _reference(seed, lengths, decel)
        assert best is not None
        risks.append(best[0] + best[1])
    assert min(risks) == 0 and max(risks) > 0


@pytest.mark.parametrize("heuristic", ["admissible", "zero"])
def test_every_shooting_cell_taken_by_an_opponent(heuristic: str) -> None:
    """Three opponents near the goal are first at every cell a 1 m kick can shoot from:
    each plan pays a lost reception, the case where ``admissible`` bounds the risk still
    to come (cells out of shooting range start at one lost reception). Same optimum."""
    problem = rt.TeamProblem(
        ball=(-1.5, 0.0),
        teammates=((-1.7, 0.0), (-1.0, 1.0)),
        opponents=((1.5, 0.0), (1.4, 0.9), (1.4, -0.9)),
        keeper=None,
        kick_lengths=(1.0,),
        geo=SMALL,
    )
    lost, zones, time_s = rt.optimum(problem)
    assert lost == 1
    plan = TeamPlanner(
        kick_types_from_lengths((1.0,)), field=SMALL_FIELD, heuristic=heuristic
    ).plan(problem.ball, problem.teammates, problem.opponents)
    assert (plan.lost_receptions, plan.zones) == (lost, zones)
    assert plan.cost == pytest.approx(time_s, abs=1e-9, rel=0)


#: Walk models with set-up terms (overhead [s], s/rad, detour [s], walk [s]): each term
#: alone, all together, and a large overhead under which most receptions are stolen.
SETUP_CASES = [
    (seed, lengths, decel, lateral, setup)
    for seed, (lengths, decel, lateral, setup) in enumerate(
        [
            ((1.0,), None, (), (2.0, 0.0, 0.0, 0.0)),
            ((0.5, 1.0), None, (), (0.0, 1.5, 0.0, 0.0)),
            ((1.0,), 0.5, (), (0.0, 0.0, 3.0, 0.0)),
            ((0.55, 1.25), 0.8, (), (0.0, 0.0, 0.0, 1.0)),
            ((1.0,), None, (), (1.0, 0.8, 2.5, 0.5)),
            ((0.5, 1.0), 0.5, (), (0.5, 2.0, 1.0, 0.3)),
            ((1.0,), None, (), (9.0, 3.0, 12.0, 0.0)),
            ((1.0,), None, ((0.7, 75.0),), (1.0, 0.8, 2.5, 0.5)),
            ((), None, ((0.9, 75.0),), (0.5, 1.5, 2.0, 0.2)),
            ((0.55, 1.25), 0.8, ((0.8, 40.0),), (2.0, 1.0, 0.0, 0.0)),
        ]
        * 2,
        start=40,
    )
]


@pytest.mark.parametrize("heuristic", ["admissible", "zero"])
@pytest.mark.parametrize("seed,lengths,decel,lateral,setup", SETUP_CASES)
def test_team_plan_with_a_walk_model_is_the_reference_optimum(
    seed, lengths, decel, lateral, setup, heuristic
) -> None:
    checked = _plan_checked(seed, lengths, decel, heuristic, lateral, setup)
    if checked is None:
        return
    plan, problem, d = checked
    # Each kick leaves once its kicker is done setting up: no earlier than its walk
    # there plus the overhead, the one term every kick pays.
    overhead = setup[0]
    for k in plan.kicks:
        walk = min(rt._walk_time(problem, mx, my, *k.from_xy) for mx, my in d["mates"])
        assert k.kick_time_s >= walk + overhead - 1e-9


def test_walk_cases_change_the_optimum() -> None:
    """The set-up is what these cases test: in most of them the optimum differs from the
    straight line's, and in some the set-up costs a reception (an opponent steals the
    ball while our kicker sets up) that the straight line's optimum does not lose."""
    changed = stolen = 0
    for seed, lengths, decel, lateral, setup in SETUP_CASES:
        with_setup = _reference(seed, lengths, decel, lateral, setup)
        without = _reference(seed, lengths, decel, lateral)
        assert with_setup is not None and without is not None
        changed += with_setup != without
        stolen += with_setup[0] > without[0]
    assert changed >= len(SETUP_CASES) // 2
    assert stolen >= 2


def test_a_steal_during_the_set_up_is_a_lost_reception() -> None:
    """Our receiver walks to the pass first (1.0 s against the opponent's 2.0 s), but a
    2 s overhead makes it done at 3.0 s: the opponent touches the ball first, so the
    reception is lost with the walk model and safe without it, in the reference and in
    the planner alike."""
    problem = rt.TeamProblem(
        ball=(-1.5, 0.0),
        teammates=((-1.7, 0.0), (-0.15, 0.0)),
        opponents=((0.6, 0.0),),
        keeper=None,
        kick_lengths=(1.0,),
        geo=SMALL,
    )
    straight = rt.optimum(problem)
    walk = rt.optimum(dataclasses.replace(problem, setup_overhead=2.0))
    params = PlannerParams().with_walk_model(WalkModel(0.25, overhead_s=2.0))
    plan = TeamPlanner(kick_types_from_lengths((1.0,)), params, SMALL_FIELD).plan(
        problem.ball, problem.teammates, problem.opponents
    )
    assert straight is not None and walk is not None
    assert walk[0] > straight[0]
    assert (plan.lost_receptions, plan.zones) == walk[:2]
    assert plan.cost == pytest.approx(walk[2], abs=1e-9, rel=0)
    assert any(k.contested for k in plan.kicks)
