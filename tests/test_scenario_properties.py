"""Property tests (hypothesis) for SPEC section 2 and 4 bad inputs: each gives
an InvalidScenario naming the offending field, from the API and the CLI parser."""

from __future__ import annotations

import copy
import json
import math

import pytest
from conftest import SPEC_EXAMPLE
from hypothesis import given
from hypothesis import strategies as st

from kickplan import InvalidScenario, Planner, parse_scenario
from kickplan.scenario import parse_scenario_json

NON_FINITE = st.sampled_from([math.nan, math.inf, -math.inf])
POSITION_KEYS = st.sampled_from(["ball", "teammates", "opponents"])
NUMERIC_PARAMS = st.sampled_from(
    ["ball_speed", "robot_speed", "opponent_radius", "intersect_factor", "post_clearance"]
)


def _with(change) -> dict:
    d = copy.deepcopy(SPEC_EXAMPLE)
    change(d)
    return d


def _field_of(d: dict) -> str:
    with pytest.raises(InvalidScenario) as info:
        parse_scenario(d)
    # The CLI path decodes JSON first (NaN/Infinity are extensions Python reads).
    with pytest.raises(InvalidScenario) as info_json:
        parse_scenario_json(json.dumps(d))
    assert info_json.value.field == info.value.field
    assert str(info.value).startswith(info.value.field)
    return info.value.field


def _point_field(key: str, axis: int, value: float, d: dict) -> str:
    if key == "ball":
        d["ball"][axis] = value
        return "ball"
    d[key][0][axis] = value
    return f"{key}[0]"


@given(key=POSITION_KEYS, axis=st.integers(0, 1), value=NON_FINITE)
def test_a_non_finite_coordinate_names_its_point(key: str, axis: int, value: float) -> None:
    d = copy.deepcopy(SPEC_EXAMPLE)
    expected = _point_field(key, axis, value, d)
    assert _field_of(d) == expected


@given(
    x=st.floats(4.5 + 0.1 + 1e-6, 50.0) | st.floats(-50.0, -(4.5 + 0.1 + 1e-6)),
    y=st.floats(-3.0, 3.0),
)
def test_a_ball_more_than_one_cell_outside_is_rejected(x: float, y: float) -> None:
    d = _with(lambda d: d.__setitem__("ball", [x, y]))
    assert _field_of(d) == "ball"
    with pytest.raises(InvalidScenario):
        Planner((4.0,)).plan((x, y), [(0.0, 0.0)])


@given(
    key=st.sampled_from(["teammates", "opponents"]),
    x=st.floats(-3.0, 3.0),
    dy=st.floats(1e-6, 40.0),
    sign=st.sampled_from([-1.0, 1.0]),
)
def test_a_robot_beyond_the_border_strip_is_rejected(
    key: str, x: float, dy: float, sign: float
) -> None:
    y = sign * (3.0 + 1.0 + dy)  # SPEC: field half-width 3 m, border strip 1 m
    d = _with(lambda d: d[key].__setitem__(0, [x, y]))
    assert _field_of(d) == f"{key}[0]"


@given(length=st.floats(-100.0, 0.2, exclude_max=True) | st.floats(9.0, 100.0, exclude_min=True))
def test_a_kick_length_outside_the_range_is_rejected(length: float) -> None:
    d = _with(lambda d: d.__setitem__("kick_lengths", [length]))
    assert _field_of(d) == "kick_lengths[0]"


@given(name=NUMERIC_PARAMS, value=st.floats(-1e6, -1e-9) | NON_FINITE)
def test_a_negative_or_non_finite_parameter_is_rejected(name: str, value: float) -> None:
    d = _with(lambda d: d.setdefault("params", {}).__setitem__(name, value))
    assert _field_of(d) == f"params.{name}"


@given(
    key=st.sampled_from(["ball", "teammates", "opponents", "kick_lengths"]),
    typo=st.sampled_from(["", "s", "_", "X"]),
)
def test_a_missing_or_misspelt_key_is_named(key: str, typo: str) -> None:
    def change(d: dict) -> None:
        value = d.pop(key)
        if typo:
            d[key.rstrip("s") + typo if typo != "s" else key + "s"] = value

    d = _with(change)
    assert _field_of(d) == key  # a missing required key is reported before unknown ones


@given(text=st.text(max_size=40).filter(lambda t: not _is_json(t)))
def test_text_that_is_not_json_is_rejected(text: str) -> None:
    with pytest.raises(InvalidScenario) as info:
        parse_scenario_json(text, source="line 1")
    assert info.value.field == "line 1"


def _is_json(text: str) -> bool:
    try:
        json.loads(text)
    except ValueError:
        return False
    return True
