"""The kick in physics: direction, strength, balance (MuJoCo pitch with a ball)."""

from __future__ import annotations

import numpy as np
import pytest

from controllers import KickConfig, KickController, Observation
from controllers.calibration import (
    ROBOT_NQ,
    ROBOT_NV,
    BallSpec,
    kick_trial,
    make_pitch,
    walk_ready_qpos,
)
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


@pytest.mark.parametrize("deceleration", [0.5, 0.8])
def test_ball_rolling_friction_gives_the_configured_deceleration(deceleration: float) -> None:
    """The kick trials' pitch: a ball launched rolling slows at the configured rate in
    MuJoCo (measured from its speed, so a wrong rolling-friction formula fails here)."""
    import mujoco

    ball = BallSpec(deceleration=deceleration)
    # The ball 2 m in front of the standing robot, rolling away from it along +x.
    model = make_pitch((2.0, 0.0), ball)
    data = mujoco.MjData(model)
    qpos0 = walk_ready_qpos()
    data.qpos[:ROBOT_NQ] = qpos0
    data.ctrl[:] = qpos0[7:]
    data.qpos[ROBOT_NQ : ROBOT_NQ + 7] = [2.0, 0.0, ball.radius, 1.0, 0.0, 0.0, 0.0]
    v0 = 2.0
    data.qvel[ROBOT_NV : ROBOT_NV + 6] = [v0, 0.0, 0.0, 0.0, v0 / ball.radius, 0.0]
    mujoco.mj_forward(model, data)
    times, speeds = [], []
    while data.time < 1.5:
        mujoco.mj_step(model, data, nstep=10)
        times.append(data.time)
        speeds.append(float(np.linalg.norm(data.qvel[ROBOT_NV : ROBOT_NV + 2])))
    slope = np.polyfit(times, speeds, 1)[0]
    assert min(speeds) > 0.5  # still rolling: the fit is over the rolling phase only
    assert -slope == pytest.approx(deceleration, rel=0.03)


def test_kick_rejects_bad_arguments() -> None:
    kick = KickController()
    obs = Observation.from_free_joint_state(0.0, [0, 0, 0.34, 1, 0, 0, 0] + [0.0] * 20, [0.0] * 26)
    with pytest.raises(ValueError, match="side must be one of"):
        kick.reset(obs, "middle")
    with pytest.raises(ValueError, match="strength must lie in"):
        kick.reset(obs, "left", 1.5)
    with pytest.raises(ValueError, match="must be positive"):
        KickConfig(strike_duration=0.0)
