"""Ball models (SPEC §3 "Ball models"): travel times, launch speeds, validation, files."""

from __future__ import annotations

import json
import math

import pytest
import reference_graph as ref
from hypothesis import given, settings
from hypothesis import strategies as st

from kickplan import (
    BallModel,
    BallModelError,
    KickplanError,
    Planner,
    PlannerParams,
    load_ball_model,
)
from kickplan.ballmodel import distance_at

lengths = st.floats(0.05, 12.0)
fractions = st.floats(0.0, 1.0)


@settings(max_examples=60, deadline=None)
@given(speed=st.floats(0.05, 10.0), ell=lengths, f=fractions)
def test_constant_model_is_distance_over_speed(speed: float, ell: float, f: float) -> None:
    m = BallModel("constant", ball_speed=speed)
    assert m.travel_time(ell, f * ell) == pytest.approx(f * ell / speed, rel=1e-12, abs=1e-15)
    assert m.travel_time(ell) == pytest.approx(ell / speed, rel=1e-12)
    assert m.max_speed(ell) == speed


@settings(max_examples=60, deadline=None)
@given(a=st.floats(0.05, 5.0), ell=lengths, f=st.floats(0.0, 0.95))
def test_deceleration_model_follows_the_spec_formula(a: float, ell: float, f: float) -> None:
    """t = (v0 - sqrt(v0² - 2as)) / a with v0 = sqrt(2aℓ), away from s = ℓ."""
    m = BallModel("deceleration", deceleration=a)
    s = f * ell
    v0 = math.sqrt(2 * a * ell)
    assert m.launch_speed(ell) == pytest.approx(v0, rel=1e-14)
    assert m.max_speed(ell) == pytest.approx(v0, rel=1e-14)
    expected = (v0 - math.sqrt(v0 * v0 - 2 * a * s)) / a
    assert m.travel_time(ell, s) == pytest.approx(expected, rel=1e-9, abs=1e-12)
    assert m.travel_time(ell, s) == pytest.approx(
        ref.travel_exact(ref.Model("deceleration", 1.0, a), ell, s), rel=1e-9, abs=1e-12
    )


@settings(max_examples=40, deadline=None)
@given(a=st.floats(0.05, 5.0), ell=lengths)
def test_deceleration_full_edge_time_is_close(a: float, ell: float) -> None:
    """The ball stops at the target after v0 / a = sqrt(2ℓ/a) (to 1e-6 s, see the xfail below)."""
    assert BallModel("deceleration", deceleration=a).travel_time(ell) == pytest.approx(
        math.sqrt(2 * ell / a), abs=1e-6
    )


RING_LENGTHS = sorted({0.1 * math.sqrt(di * di + dj * dj) for di, dj in ref.ring(2.0)})


def test_deceleration_full_edge_time_is_exact() -> None:
    m = BallModel("deceleration", deceleration=0.5)
    worst = max(abs(m.travel_time(ell) - math.sqrt(2 * ell / 0.5)) for ell in RING_LENGTHS)
    assert worst <= 1e-12


def test_deceleration_plan_cost_is_exact_to_1e_9() -> None:
    params = PlannerParams(ball_model=BallModel("deceleration", deceleration=0.5))
    planner = Planner(kick_lengths=(2.0,), params=params, heuristic="admissible")
    plan = planner.plan((-3.0, 0.2), [(-3.2, 0.2)], [])
    model = ref.Model("deceleration", 1.0, 0.5)
    exact = 0.0
    for k in plan.kicks:
        exact += ref.travel_exact(model, k.length, k.travelled)
    exact += math.hypot(-3.2 - (-2.95), 0.2 - 0.25) / 0.25
    assert len(plan.kicks) > 2
    assert plan.cost == pytest.approx(exact, abs=1e-9, rel=0)


@settings(max_examples=30, deadline=None)
@given(a=st.floats(0.1, 3.0), k=st.floats(0.01, 2.0), ell=st.floats(0.2, 9.0))
def test_deceleration_drag_model_brings_the_ball_to_rest_at_the_target(a, k, ell) -> None:
    m = BallModel("deceleration_drag", deceleration=a, drag=k)
    kind, speed, decel, drag = m.kernel_args()
    v0 = m.launch_speed(ell)
    t_full = m.travel_time(ell)
    assert math.isfinite(t_full) and t_full > 0
    assert distance_at(kind, speed, decel, drag, v0, t_full) == pytest.approx(ell, rel=1e-9)
    assert distance_at(kind, speed, decel, drag, v0, 10 * t_full) == pytest.approx(ell, rel=1e-9)
    half = m.travel_time(ell, ell / 2)
    assert 0 < half < t_full
    assert distance_at(kind, speed, decel, drag, v0, half) == pytest.approx(ell / 2, rel=1e-9)


@pytest.mark.parametrize(
    "kwargs",
    [
        {"kind": "linear_drag"},
        {"kind": "drag"},
        {"kind": "nonsense"},
        {"kind": "constant", "ball_speed": 0.0},
        {"kind": "constant", "ball_speed": -1.0},
        {"kind": "deceleration", "deceleration": -0.5},
        {"kind": "deceleration", "deceleration": 0.0},
        {"kind": "deceleration_drag", "deceleration": 0.5, "drag": -1.0},
        {"kind": "constant", "ball_speed": math.nan},
    ],
)
def test_unusable_models_are_rejected(kwargs: dict) -> None:
    with pytest.raises(BallModelError) as exc:
        BallModel(**kwargs)
    assert isinstance(exc.value, KickplanError)


def test_model_files(tmp_path) -> None:
    good = tmp_path / "ball_model.json"
    good.write_text(json.dumps({"type": "deceleration", "deceleration": 0.4}))
    m = load_ball_model(good)
    assert m.kind == "deceleration" and m.deceleration == 0.4
    assert m.travel_time(2.0, 1.0) == pytest.approx(
        (math.sqrt(1.6) - math.sqrt(1.6 - 0.8)) / 0.4, rel=1e-12
    )
    wrapped = tmp_path / "calibrated.json"
    wrapped.write_text(json.dumps({"planner": {"type": "constant", "ball_speed": 1.5}}))
    assert load_ball_model(wrapped).ball_speed == 1.5
    for text in (
        "not json {",
        json.dumps({"type": "linear_drag", "drag": 0.3}),
        "[]",
        json.dumps({"deceleration": 0.5}),
    ):
        bad = tmp_path / "bad.json"
        bad.write_text(text)
        with pytest.raises(BallModelError):
            load_ball_model(bad)
    with pytest.raises(BallModelError):
        load_ball_model(tmp_path / "missing.json")


def test_constant_params_speed_is_the_models_speed() -> None:
    """One truth for the constant model's speed: params.ball_speed."""
    assert PlannerParams(ball_speed=2.0).ball_model.travel_time(4.0) == pytest.approx(2.0)
