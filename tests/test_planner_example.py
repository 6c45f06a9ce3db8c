"""The SPEC §4 example, exactly."""

from __future__ import annotations

import json
import math

import pytest
import reference_graph as ref

from kickplan import Planner, PlannerParams, parse_scenario, plan_attack
from kickplan.data import EXAMPLE_SCENARIO, data_path
from kickplan.planner import plan_scenario

SPEC_COST = 8.469803902718557
SPEC_KICKS = [
    {
        "from": [-2.95, 0.25],
        "to": [1.0500000000000007, 0.25],
        "length": 4.0,
        "time": 5.019803902718558,
        "first": True,
        "intersects": False,
        "goal": False,
    },
    {
        "from": [1.0500000000000007, 0.25],
        "to": [5.050000000000001, 0.25],
        "length": 4.0,
        "time": 3.4499999999999984,
        "first": False,
        "intersects": False,
        "goal": True,
    },
]


def _check_spec_plan(d: dict) -> None:
    assert d["status"] == "ok"
    assert d["cost"] == pytest.approx(SPEC_COST, abs=1e-12, rel=0)
    assert len(d["kicks"]) == len(SPEC_KICKS)
    for got, want in zip(d["kicks"], SPEC_KICKS):
        assert got["from"] == pytest.approx(want["from"], abs=1e-12)
        assert got["to"] == pytest.approx(want["to"], abs=1e-12)
        assert got["length"] == pytest.approx(want["length"], abs=1e-12)
        assert got["time"] == pytest.approx(want["time"], abs=1e-12)
        for key in ("first", "intersects", "goal"):
            assert got[key] is want[key]
    assert sum(k["time"] for k in d["kicks"]) == pytest.approx(d["cost"], abs=1e-12)


def test_spec_example_with_admissible_heuristic(example_scenario: dict) -> None:
    plan = plan_scenario(parse_scenario(example_scenario), "admissible")
    _check_spec_plan(plan.to_dict())
    assert plan.kicker == 0
    # The first kick's time is the kicker's walk to the start cell's centre at the robot
    # speed plus the ball's roll at the ball speed (SPEC: 1.02 s + 4.00 s), read from the
    # scenario and the plan, not from literals: a walk measured to the ball instead of the
    # cell centre, or a roll not over the kick's length, fails here.
    params = PlannerParams()
    kicker = example_scenario["teammates"][plan.kicker]
    first = plan.kicks[0]
    walk = math.dist(kicker, first.from_xy) / params.robot_speed
    assert first.time == pytest.approx(walk + first.travelled / params.ball_speed, abs=1e-12)
    assert walk > 1.0 and first.travelled == pytest.approx(4.0, abs=1e-12)
    assert plan.kicks[1].travelled == pytest.approx(3.45, abs=1e-12)
    assert plan.first_kick_direction_rad == 0.0


def test_spec_example_is_optimal_for_every_exact_heuristic(example_scenario: dict) -> None:
    expected = ref.optimal_cost(ref.problem_from_dict(example_scenario))
    assert expected == pytest.approx(SPEC_COST, abs=1e-12)
    for heuristic in ("admissible", "zero"):
        assert plan_scenario(parse_scenario(example_scenario), heuristic).cost == pytest.approx(
            SPEC_COST, abs=1e-12
        )
    paper = plan_scenario(parse_scenario(example_scenario), "paper")
    ref.check_plan(paper.to_dict(), ref.problem_from_dict(example_scenario))
    assert paper.cost >= SPEC_COST - 1e-12


def test_same_result_through_the_positions_api(example_scenario: dict) -> None:
    d = example_scenario
    planner = Planner(kick_lengths=(4.0,), params=PlannerParams(), heuristic="admissible")
    _check_spec_plan(planner.plan(d["ball"], d["teammates"], d["opponents"]).to_dict())
    _check_spec_plan(
        plan_attack(d["ball"], d["teammates"], d["opponents"], heuristic="admissible").to_dict()
    )


def test_bundled_example_is_the_spec_example(example_scenario: dict) -> None:
    bundled = json.loads(data_path(EXAMPLE_SCENARIO).read_text())
    bundled.pop("opponent_goalkeeper", None)  # optional, ignored by the planner
    assert bundled == example_scenario
