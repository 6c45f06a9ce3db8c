"""Ball-model fitting on synthetic rolls (no MuJoCo): each model recovers its own parameters."""

from __future__ import annotations

import numpy as np
import pytest

from kickplan.ballmodel import BallModel
from sim_mujoco.ballfit import (
    Roll,
    choose_planner_model,
    fit_models,
    kick_report,
    rolling_deceleration,
)


def _roll(
    model: BallModel, v0: float, slide: float = 0.0, dt: float = 0.01, T: float = 12.0
) -> Roll:
    t = np.arange(0.0, T, dt)
    kind, speed, a, k = model.kernel_args()
    from kickplan.ballmodel import distance_at

    s = np.array([distance_at(kind, speed, a, k, v0, ti) for ti in t])
    return Roll(t=t, s=s, slide_end=slide, launch_speed=v0)


@pytest.fixture(scope="module")
def decel_rolls():
    m = BallModel(kind="deceleration", deceleration=0.45)
    return [_roll(m, v) for v in (0.8, 1.5, 2.2, 3.0)]


def test_rolling_deceleration_of_pure_deceleration_rolls(decel_rolls):
    assert rolling_deceleration(decel_rolls) == pytest.approx(0.45, rel=1e-6)
    # Without the slide's end (CSV input) the rolling window is estimated.
    assert rolling_deceleration([Roll(r.t, r.s) for r in decel_rolls]) == pytest.approx(
        0.45, rel=1e-6
    )


def test_fits_recover_their_generating_model(decel_rolls):
    models = fit_models(decel_rolls)
    assert models["deceleration"]["deceleration"] == pytest.approx(0.45, rel=1e-4)
    assert models["deceleration"]["errors"]["time_rmse_s"] < 1e-3
    assert models["deceleration"]["errors"]["rest_error_mean_abs_m"] < 1e-3
    assert models["deceleration_drag"]["drag"] == pytest.approx(0.0, abs=1e-3)
    assert models["constant"]["errors"]["time_rmse_s"] > 0.1
    assert models["drag"]["errors"]["stops"] is False
    assert choose_planner_model(models) == {
        "type": "deceleration",
        "deceleration": pytest.approx(0.45, rel=1e-4),
    }
    lengths = [p["length"] for p in models["constant"]["speed_by_length"]]
    assert lengths == sorted(lengths)


def test_deceleration_drag_is_recovered_and_chosen():
    m = BallModel(kind="deceleration_drag", deceleration=0.3, drag=0.4)
    rolls = [_roll(m, v) for v in (1.0, 2.0, 3.0, 4.0)]
    models = fit_models(rolls)
    dd = models["deceleration_drag"]
    assert dd["deceleration"] == pytest.approx(0.3, rel=1e-3)
    assert dd["drag"] == pytest.approx(0.4, rel=1e-3)
    assert choose_planner_model(models)["type"] == "deceleration_drag"


def test_kick_report_compares_constant_speed_with_the_simulated_times(decel_rolls):
    models = fit_models(decel_rolls)
    report = kick_report(decel_rolls[2], models)
    row = next(r for r in report["by_fraction"] if r["fraction"] == 0.75)
    # a decelerating ball reaches 75 % of its length sooner than its average speed says
    assert row["error_rel"]["deceleration"] == pytest.approx(0.0, abs=1e-3)
    early = report["by_fraction"][0]
    assert early["error_rel"]["constant_best_speed_for_this_length"] > 0.1
