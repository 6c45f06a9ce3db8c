"""Scenario validation through the API (SPEC §2 valid positions, §4 keys and ranges)."""

from __future__ import annotations

import dataclasses
import json
import math

import pytest
import reference_graph as ref
from conftest import SPEC_EXAMPLE

from kickplan import (
    InvalidScenario,
    KickplanError,
    Planner,
    PlannerParams,
    Scenario,
    load_scenario,
    parse_scenario,
    plan_attack,
)
from kickplan.scenario import parse_scenario_json


@pytest.mark.parametrize(
    "change,fields", [c[1:] for c in ref.BAD_SCENARIOS], ids=[c[0] for c in ref.BAD_SCENARIOS]
)
def test_bad_scenario_raises_a_kickplan_error_naming_the_field(change: dict, fields: tuple) -> None:
    d = ref.bad_scenario(change, SPEC_EXAMPLE)
    with pytest.raises(KickplanError) as exc:
        parse_scenario(d)
    assert isinstance(exc.value, InvalidScenario)
    assert exc.value.field in fields
    assert str(exc.value).startswith(exc.value.field)
    # The same through JSON text (NaN and Infinity are JSON extensions Python reads).
    with pytest.raises(KickplanError):
        parse_scenario_json(json.dumps(d))


@pytest.mark.parametrize(
    "change",
    [
        {"ball": [4.6, 3.1]},  # exactly one cell outside: clamps to the corner cell
        {"ball": [-4.55, -3.05]},
        {"teammates": [[5.5, 0.0], [-5.5, -4.0]]},  # on the outer edge of the 1 m border
        {"opponents": [[4.8, 0.0]]},  # a goalkeeper standing in its goal
        {"opponents": []},
        {"kick_lengths": [0.2, 9.0]},
        {"kick_lengths": [4.0, 4.0, 2.0]},
        {"params": {"opponent_radius": 0.0, "post_clearance": 0.0}},
        {"params": {"ball_model": "deceleration", "deceleration": 0.3}},
        {"opponent_goalkeeper": None},
        {"teammate_headings": [0.0, 1.0, 2.0], "opponent_headings": [3.14, 0.0, 0.0, 3.14]},
    ],
)
def test_valid_edge_cases_are_accepted(change: dict) -> None:
    s = parse_scenario(ref.bad_scenario(change, SPEC_EXAMPLE))
    plan = Planner(s.kick_lengths, s.params, s.field, "admissible").plan(
        s.ball, s.teammates, s.opponents
    )
    assert plan.status in ("ok", "no_path")


def test_round_trip_and_defaults() -> None:
    s = parse_scenario(SPEC_EXAMPLE)
    assert parse_scenario(s.to_dict()) == s
    assert s.params == PlannerParams()  # the example's params are the SPEC defaults
    assert (
        parse_scenario({k: v for k, v in SPEC_EXAMPLE.items() if k != "params"}).params
        == PlannerParams()
    )
    assert parse_scenario(
        ref.bad_scenario({"kick_lengths": [4.0, 2.0, 4.0]}, SPEC_EXAMPLE)
    ).kick_lengths == (
        2.0,
        4.0,
    )


def test_files(tmp_path) -> None:
    good = tmp_path / "s.json"
    good.write_text(json.dumps(SPEC_EXAMPLE))
    assert load_scenario(good) == parse_scenario(SPEC_EXAMPLE)
    for name, data in (
        ("bad.json", b"{not json"),
        ("bin.json", b"\xff\xfe\x00"),
        ("empty.json", b""),
    ):
        path = tmp_path / name
        path.write_bytes(data)
        with pytest.raises(KickplanError) as exc:
            load_scenario(path)
        assert str(path) in str(exc.value)
    with pytest.raises(KickplanError):
        load_scenario(tmp_path / "missing.json")


def test_scenario_dataclass_validates_too() -> None:
    with pytest.raises(KickplanError):
        Scenario(ball=(10.0, 0.0), teammates=((0.0, 0.0),), opponents=())
    with pytest.raises(KickplanError):
        Scenario(ball=(0.0, 0.0), teammates=(), opponents=())


@pytest.mark.parametrize(
    "kwargs,field",
    [
        ({"ball": (math.nan, 0.0)}, "ball"),
        ({"ball": (0.0, math.inf)}, "ball"),
        ({"teammates": []}, "teammates"),
        ({"teammates": [(math.nan, 0.0)]}, "teammates"),
        ({"opponents": [(0.0, -math.inf)]}, "opponents"),
    ],
)
def test_planner_plan_rejects_bad_positions(kwargs: dict, field: str) -> None:
    args = {"ball": (0.0, 0.0), "teammates": [(-0.2, 0.0)], "opponents": [(1.0, 1.0)]} | kwargs
    with pytest.raises(KickplanError) as exc:
        Planner().plan(**args)
    assert exc.value.field.startswith(field)


@pytest.mark.parametrize(
    "kwargs",
    [
        {"kick_lengths": (0.1,)},
        {"kick_lengths": (9.01,)},
        {"kick_lengths": ()},
        {"heuristic": "astar"},
        {"params": {"ball_speed": -1.0}},
        {"params": {"robot_speed": -1.0}},
        {"params": {"opponent_radius": -0.1}},
        {"params": {"ball_speed": math.nan}},
        {"params": {"post_clearance": 1.3}},  # no goal mouth left
    ],
)
def test_planner_construction_rejects_bad_settings(kwargs: dict) -> None:
    with pytest.raises(KickplanError):
        if "params" in kwargs:
            Planner(params=PlannerParams(**kwargs["params"]))
        else:
            Planner(**kwargs)


def test_plan_attack_validates_positions() -> None:
    with pytest.raises(KickplanError) as exc:
        plan_attack((100.0, 0.0), [(0.0, 0.0)])
    assert exc.value.field == "ball"
    with pytest.raises(KickplanError) as exc:
        plan_attack((0.0, 0.0), [(0.0, 9.0)])
    assert exc.value.field == "teammates[0]"


def test_planner_plan_rejects_a_ball_far_outside_the_field() -> None:
    with pytest.raises(KickplanError):
        Planner().plan((100.0, 0.0), [(4.0, 0.0)], [])


@pytest.mark.parametrize(
    "teammates,opponents", [([(50.0, 0.0)], []), ([(0.2, 0.0)], [(0.0, 60.0)])]
)
def test_planner_plan_rejects_robots_outside_the_border(teammates, opponents) -> None:
    with pytest.raises(KickplanError):
        Planner().plan((0.0, 0.0), teammates, opponents)


@pytest.mark.parametrize(
    "ball,teammates",
    [((0.0,), [(0.2, 0.0)]), ((0.0, 0.0), [(0.2, 0.0, 1.0)]), ((0.0, 0.0), [(0.2, "a")])],
)
def test_planner_plan_rejects_malformed_points(ball, teammates) -> None:
    with pytest.raises(KickplanError):
        Planner().plan(ball, teammates, [])


def test_a_misspelt_required_key_is_named_with_what_was_written() -> None:
    d = {k: v for k, v in SPEC_EXAMPLE.items() if k != "kick_lengths"}
    d["kick_length"] = [4.0]
    with pytest.raises(InvalidScenario) as info:
        parse_scenario(d)
    assert info.value.field == "kick_lengths"
    assert "'kick_length'" in str(info.value)


def test_planner_plan_scenario_matches_plan_from_positions() -> None:
    s = parse_scenario(SPEC_EXAMPLE)
    planner = Planner(s.kick_lengths, s.params, s.field)
    by_scenario = planner.plan_scenario(s)
    by_positions = planner.plan(s.ball, s.teammates, s.opponents)
    assert by_scenario.kicks == by_positions.kicks
    assert by_scenario.cost == by_positions.cost
    # A planner for a smaller field re-checks the scenario's positions.
    small = Planner(s.kick_lengths, s.params, dataclasses.replace(s.field, length=4.0))
    with pytest.raises(InvalidScenario):
        small.plan_scenario(s)
