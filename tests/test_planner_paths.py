"""Every returned path is a valid path of the SPEC graph, with exact SPEC costs (all heuristics)."""

from __future__ import annotations

import math

import numpy as np
import pytest
import reference_graph as ref
from hypothesis import given, settings
from hypothesis import strategies as st

from kickplan import Planner, PlannerParams, parse_scenario
from kickplan.planner import HEURISTICS, plan_scenario

SCENARIOS = ref.default_field_scenarios()


def test_the_three_heuristics_are_offered() -> None:
    assert set(HEURISTICS) == {"paper", "admissible", "zero"}
    assert Planner().heuristic == "paper"  # SPEC §3: the default, as in the paper


@pytest.mark.parametrize("heuristic", ["paper", "admissible", "zero"])
@pytest.mark.parametrize("name,scenario", SCENARIOS, ids=[n for n, _ in SCENARIOS])
def test_path_is_valid_with_exact_costs(name: str, scenario: dict, heuristic: str) -> None:
    p = ref.problem_from_dict(scenario)
    plan = plan_scenario(parse_scenario(scenario), heuristic)
    ref.check_plan(plan.to_dict(), p)
    # The kicker is our robot closest to the ball's cell centre.
    sx, sy = p.geo.centre(*p.start_cell)
    d = [math.hypot(x - sx, y - sy) for x, y in p.teammates]
    assert plan.kicker == int(np.argmin(d))
    k0 = plan.kicks[0]
    assert plan.first_kick_direction_rad == pytest.approx(
        math.atan2(k0.to_xy[1] - k0.from_xy[1], k0.to_xy[0] - k0.from_xy[0])
    )


@pytest.mark.parametrize("name,scenario", SCENARIOS, ids=[n for n, _ in SCENARIOS])
def test_paper_heuristic_never_beats_the_optimum(name: str, scenario: dict) -> None:
    optimum = ref.optimal_cost(ref.problem_from_dict(scenario))
    plan = plan_scenario(parse_scenario(scenario), "paper")
    assert plan.cost >= optimum - 1e-9


def test_paper_heuristic_is_not_admissible_somewhere() -> None:
    """SPEC §3 says the paper's heuristic may return a costlier path; the set shows it does."""
    worse = 0
    for _, scenario in SCENARIOS:
        s = parse_scenario(scenario)
        worse += plan_scenario(s, "paper").cost > plan_scenario(s, "admissible").cost + 1e-9
    assert worse > 0


@st.composite
def any_scenario(draw):
    """Default field, any parameters (ball speed, deceleration, post clearance included)."""
    seed = draw(st.integers(0, 2**32 - 1))
    kls = draw(
        st.lists(
            st.sampled_from([0.2, 0.75, 1.55, 2.0, 3.3, 4.0, 6.05, 9.0]),
            min_size=1,
            max_size=3,
            unique=True,
        )
    )
    params = {"post_clearance": draw(st.floats(0.0, 1.0))}
    if draw(st.booleans()):
        params.update(ball_model="deceleration", deceleration=draw(st.floats(0.05, 3.0)))
    else:
        params["ball_speed"] = draw(st.floats(0.1, 5.0))
    return ref.random_scenario(np.random.default_rng(seed), kls, params)


@settings(max_examples=40, deadline=None)
@given(scenario=any_scenario(), heuristic=st.sampled_from(["paper", "admissible", "zero"]))
def test_any_parameters_give_valid_paths(scenario: dict, heuristic: str) -> None:
    plan = plan_scenario(parse_scenario(scenario), heuristic)
    p = ref.problem_from_dict(scenario)
    if plan.ok:
        ref.check_plan(plan.to_dict(), p)
    else:
        assert plan.status == "no_path"


@pytest.mark.parametrize("sign", [1, -1])
def test_goal_edge_through_the_cleared_post_corner_is_accepted(sign: int) -> None:
    """From (4.45, ±1.25) the 0.42 m ring offset (3, ∓3) crosses x = 4.5 exactly at
    |y| = 1.3 - 0.1: inside the SPEC bound (+1e-9), and the cheapest way to score."""
    scenario = {
        "ball": [4.45, sign * 1.25],
        "teammates": [[4.2, sign * 1.25]],
        "opponents": [],
        "kick_lengths": [0.42],
    }
    plan = plan_scenario(parse_scenario(scenario), "zero")
    assert len(plan.kicks) == 1
    (k,) = plan.kicks
    assert k.goal and k.first
    assert k.to_xy == pytest.approx((4.75, sign * 0.95), abs=1e-12)
    centre_y = -3.0 + 0.1 * (round((sign * 1.25 + 3.0) / 0.1 - 0.5) + 0.5)
    approach = math.hypot(4.45 - 4.2, centre_y - sign * 1.25) / 0.25
    assert plan.cost == pytest.approx(approach + math.hypot(0.05, 0.05), abs=1e-9)


@pytest.mark.parametrize("sign", [1, -1])
def test_goal_edge_just_outside_the_cleared_post_is_rejected(sign: int) -> None:
    scenario = {
        "ball": [4.45, sign * 1.25],
        "teammates": [[4.2, sign * 1.25]],
        "opponents": [],
        "kick_lengths": [0.42],
        "params": {"post_clearance": 0.1 + 1e-6},
    }
    plan = plan_scenario(parse_scenario(scenario), "zero")
    p = ref.problem_from_dict(scenario)
    ref.check_plan(plan.to_dict(), p)
    assert plan.kicks[-1].to_xy != pytest.approx((4.75, sign * 0.95), abs=1e-9)
    assert plan.cost > p.approach0() + math.hypot(0.05, 0.05) + 1e-6


def test_equidistant_teammates_the_first_kicks() -> None:
    """Both robots are 0.05 m from the ball cell's centre (-2.95, 0.25): the first listed kicks."""
    planner = Planner(kick_lengths=(4.0,), heuristic="admissible")
    plan = planner.plan((-3.0, 0.2), [(-3.0, 0.25), (-2.9, 0.25)], [])
    assert plan.kicker == 0
    assert plan.kicks[0].time == pytest.approx(0.05 / 0.25 + plan.kicks[0].travelled, abs=1e-12)


def test_first_kick_through_an_opponent_zone_is_penalised() -> None:
    """An opponent on the only sensible line: the first kick pays intersect_factor · travel."""
    params = PlannerParams(intersect_factor=3.0)
    planner = Planner(kick_lengths=(4.0,), params=params, heuristic="admissible")
    plan = planner.plan((4.0, 0.0), [(3.8, 0.0)], [(4.2, 0.0)])
    p = ref.Problem((4.0, 0.0), ((3.8, 0.0),), ((4.2, 0.0),), (4.0,), intersect_factor=3.0)
    ref.check_plan(plan.to_dict(), p)
    assert plan.cost == pytest.approx(ref.optimal_cost(p), abs=1e-9)
    if plan.kicks[0].intersects:
        assert plan.kicks[0].time == pytest.approx(
            p.approach0() + 3.0 * plan.kicks[0].travelled, abs=1e-12
        )
