"""The kick in physics: direction, strength, balance (MuJoCo pitch with a ball)."""

from __future__ import annotations

import pytest

from controllers import KickConfig, KickController, Observation
from controllers.calibration import BallSpec, kick_trial
from controllers.kick_table import KickTable

pytestmark = pytest.mark.physics


def test_one_kick_moves_the_ball_in_the_commanded_direction() -> None:
    plan = KickTable.load().plan(2.0)
    trial = kick_trial(
        plan.strength, "right", direction_rad=0.6, aim_bias_deg=plan.direction_mean_deg
    )
    assert trial.touched and not trial.fell
    assert abs(trial.direction_deg) < 10.0
    assert trial.distance > 1.0


@pytest.mark.slow
def test_left_kick_mirrors_the_right_and_strength_orders_distance() -> None:
    weak = kick_trial(0.6, "left", roll_time=6.0)
    strong = kick_trial(1.0, "left", roll_time=6.0)
    assert not weak.fell and not strong.fell
    assert weak.distance < strong.distance
    assert strong.direction_deg < 0.0  # the left foot's bias mirrors the right one's


@pytest.mark.slow
def test_kick_converges_at_a_smaller_timestep() -> None:
    coarse = kick_trial(1.0, "right", timestep=0.002)
    fine = kick_trial(1.0, "right", timestep=0.0005)
    assert fine.distance == pytest.approx(coarse.distance, rel=0.1)


def test_ball_rolling_friction_gives_the_configured_deceleration() -> None:
    ball = BallSpec()
    assert 0.6 * ball.rolling_friction * 9.81 / ball.radius == pytest.approx(0.5)


def test_kick_rejects_bad_arguments() -> None:
    kick = KickController()
    obs = Observation.from_free_joint_state(0.0, [0, 0, 0.34, 1, 0, 0, 0] + [0.0] * 20, [0.0] * 26)
    with pytest.raises(ValueError, match="side must be one of"):
        kick.reset(obs, "middle")
    with pytest.raises(ValueError, match="strength must lie in"):
        kick.reset(obs, "left", 1.5)
    with pytest.raises(ValueError, match="must be positive"):
        KickConfig(strike_duration=0.0)
