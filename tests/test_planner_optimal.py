"""Optimality: A* with `admissible` and `zero` equals an independent networkx Dijkstra.

The reference graph (tests/reference_graph.py) is written from SPEC §2–3 without the
planner's code; both sides must agree to 1e-9 on random scenarios with one and two
kick lengths (a half-integer ring R = 15.5 among them) and both ball models.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import reference_graph as ref
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from kickplan import Field, Planner, parse_scenario
from kickplan.planner import plan_scenario

SCENARIOS = ref.default_field_scenarios()


@pytest.mark.parametrize("heuristic", ["admissible", "zero"])
@pytest.mark.parametrize("name,scenario", SCENARIOS, ids=[n for n, _ in SCENARIOS])
def test_cost_equals_networkx_dijkstra(name: str, scenario: dict, heuristic: str) -> None:
    plan = plan_scenario(parse_scenario(scenario), heuristic)
    expected = ref.optimal_cost(ref.problem_from_dict(scenario))
    assert plan.ok and math.isfinite(expected)
    assert plan.cost == pytest.approx(expected, abs=1e-9, rel=0)


def test_enough_random_scenarios() -> None:
    assert len(SCENARIOS) >= 50
    kinds = {
        (tuple(d["kick_lengths"]), d["params"].get("ball_model", "constant")) for _, d in SCENARIOS
    }
    assert ((2.0, 4.0), "deceleration") in kinds and ((1.55,), "constant") in kinds


@pytest.mark.parametrize("index", [0, 20])
def test_reference_shortcut_equals_full_explicit_graph(index: int) -> None:
    """The reference's cached later-kick layer gives the same optimum as the whole graph."""
    p = ref.problem_from_dict(SCENARIOS[index][1])
    assert ref.optimal_cost(p) == pytest.approx(ref.full_optimal_cost(p), abs=1e-12)


# A small field keeps the whole explicit graph cheap, so hypothesis can vary everything.
SMALL = ref.Geometry(half_length=2.0, half_width=1.5, goal_half_width=0.6)
SMALL_FIELD = Field(length=4.0, width=3.0, goal_width=1.2)


@st.composite
def small_field_scenarios(draw):
    seed = draw(st.integers(0, 2**32 - 1))
    kls = draw(st.sets(st.sampled_from([0.5, 0.85, 1.0, 1.55, 2.05]), min_size=1, max_size=2))
    params = {"post_clearance": draw(st.sampled_from([0.0, 0.1, 0.25]))}
    if draw(st.booleans()):
        params.update(ball_model="deceleration", deceleration=draw(st.sampled_from([0.3, 1.0])))
    else:
        params["ball_speed"] = draw(st.sampled_from([0.5, 2.0]))
    return ref.random_scenario(np.random.default_rng(seed), sorted(kls), params, SMALL)


@settings(max_examples=20, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(scenario=small_field_scenarios(), heuristic=st.sampled_from(["admissible", "zero"]))
def test_small_field_cost_equals_full_graph_dijkstra(scenario: dict, heuristic: str) -> None:
    p = ref.problem_from_dict(scenario, SMALL)
    expected = ref.full_optimal_cost(p)
    plan = plan_scenario(parse_scenario(scenario, SMALL_FIELD), heuristic)
    if math.isinf(expected):
        assert plan.status == "no_path"
        return
    assert plan.ok
    assert plan.cost == pytest.approx(expected, abs=1e-9, rel=0)
    ref.check_plan(plan.to_dict(), p)


def test_no_path_when_no_kick_reaches_the_goal() -> None:
    """On a 1 x 1 m field every 9 m kick leaves the field; with a 2 mm goal mouth no ring
    offset from this corner crosses it, so the reference has no path either."""
    field = Field(length=1.0, width=1.0, goal_width=0.2)
    geo = ref.Geometry(0.5, 0.5, 0.1, post_clearance=0.099)
    scenario = {
        "ball": [-0.45, 0.45],
        "teammates": [[-0.45, 0.35]],
        "opponents": [],
        "kick_lengths": [9.0],
        "params": {"post_clearance": 0.099},
    }
    assert math.isinf(ref.full_optimal_cost(ref.problem_from_dict(scenario, geo)))
    for heuristic in ("paper", "admissible", "zero"):
        plan = plan_scenario(parse_scenario(scenario, field), heuristic)
        assert plan.status == "no_path" and plan.kicks == () and not plan.ok
        assert plan.to_dict()["status"] == "no_path"


def test_one_planner_reused_across_calls() -> None:
    """Behaviour code keeps one Planner; each call must still give the optimum."""
    planner = Planner(kick_lengths=(2.0, 4.0), heuristic="admissible")
    rng = np.random.default_rng(7)
    for _ in range(5):
        d = ref.random_scenario(
            rng, (2.0, 4.0), {"robot_speed": 0.25, "opponent_radius": 0.2, "intersect_factor": 2.0}
        )
        first = planner.plan(d["ball"], d["teammates"], d["opponents"])
        again = planner.plan(d["ball"], d["teammates"], d["opponents"])
        assert first.kicks == again.kicks and first.cost == again.cost
        expected = ref.optimal_cost(ref.problem_from_dict(d))
        assert first.cost == pytest.approx(expected, abs=1e-9, rel=0)
