"""The ball on the turf: rolling deceleration, restitution, firm contacts, inertia."""

from __future__ import annotations

import math

import numpy as np
import pytest

mujoco = pytest.importorskip("mujoco")

from kickplan.errors import InvalidInput  # noqa: E402
from sim_mujoco import names  # noqa: E402
from sim_mujoco.ball import BallConfig, shell_inertia  # noqa: E402
from sim_mujoco.ballfit import Roll, rolling_deceleration  # noqa: E402
from sim_mujoco.launch import plan_launches, run_launches  # noqa: E402
from sim_mujoco.scene import SceneConfig, ball_only_spec  # noqa: E402
from sim_mujoco.turf import TurfConfig, rolling_coefficient  # noqa: E402

pytestmark = pytest.mark.physics


def test_rolling_coefficient_is_the_hollow_shell_formula():
    # a = 3/5 mu_r g / r  <=>  mu_r = 5/3 a r / g
    assert rolling_coefficient(0.5, 0.1, 9.81) == pytest.approx(5.0 / 3.0 * 0.5 * 0.1 / 9.81)


@pytest.mark.parametrize("bad", [0.0, -0.5, math.inf, math.nan])
def test_deceleration_must_be_positive(bad):
    with pytest.raises(InvalidInput) as exc:
        TurfConfig(deceleration=bad)
    assert str(exc.value) == f"deceleration: must be > 0 m/s², got {bad!r}"


def test_ball_is_a_hollow_shell_with_the_configured_size_and_mass():
    ball = BallConfig(diameter=0.14, mass=0.205)
    model = ball_only_spec(SceneConfig(ball=ball, with_robots=False)).compile()
    b = model.body(names.BALL_BODY)
    assert b.mass[0] == pytest.approx(0.205)
    assert b.inertia == pytest.approx([shell_inertia(0.205, 0.07)] * 3)
    assert model.geom(names.BALL_GEOM).size[0] == pytest.approx(0.07)
    assert model.opt.cone == mujoco.mjtCone.mjCONE_ELLIPTIC
    pair = model.pair("ball_turf")
    assert pair.dim[0] == 6
    assert pair.friction[3] == pytest.approx(rolling_coefficient(0.5, 0.07))


@pytest.mark.parametrize("deceleration", [0.5, 0.3])
def test_rolling_deceleration_matches_configured_within_3_percent(deceleration):
    trajs = run_launches(
        plan_launches([1.5, 3.0], [0.0, 2.0]), turf=TurfConfig(deceleration=deceleration)
    )
    rolls = [Roll(t.t, t.distance, t.slide_end, t.launch.speed) for t in trajs]
    fitted = rolling_deceleration(rolls)
    assert fitted == pytest.approx(deceleration, rel=0.03)
    for t in trajs:  # slide first, then a roll at about 3/5 of the launch speed, then a dead stop
        assert t.slide_end is not None and 0.0 < t.slide_end < 1.0
        assert np.all(np.diff(t.distance) >= -1e-6)
        assert np.ptp(t.distance[-10:]) < 1e-3


def test_two_metre_drop_rebounds_about_half_a_metre():
    model = ball_only_spec().compile()
    data = mujoco.MjData(model)
    qa = model.jnt_qposadr[model.joint(names.BALL_JOINT).id]
    data.qpos[qa + 2] = 2.0 + 0.1
    hit, top = False, 0.0
    for _ in range(3000):
        mujoco.mj_step(model, data)
        z, vz = data.qpos[qa + 2] - 0.1, data.qvel[2]
        hit = hit or z < 0.0
        if hit:
            top = max(top, z)
            if vz < 0 and top > 0.05:
                break
    restitution = math.sqrt(top / 2.0)
    assert 0.45 <= top <= 0.56, f"rebound {top:.3f} m (restitution {restitution:.2f})"


def test_ball_bounces_firmly_off_a_post():
    """Firm solref: the ball leaves a hard contact with about 0.6 of its speed.

    (MuJoCo's default solref gives about 0.12.)
    """
    model = ball_only_spec().compile()
    data = mujoco.MjData(model)
    qa = model.jnt_qposadr[model.joint(names.BALL_JOINT).id]
    mujoco.mj_step(model, data, nstep=100)
    y_post = model.geom("goal_opponent_post_left").pos[1]
    data.qpos[qa : qa + 3] = [
        4.55 - 0.5,
        y_post,
        0.1 + 0.3,
    ]  # in the air, so the turf does not interfere
    data.qvel[:] = 0.0
    data.qvel[0] = 3.0
    speeds = []
    for _ in range(150):
        mujoco.mj_step(model, data)
        speeds.append(data.qvel[0])
    assert min(speeds) < -0.4 * 3.0, f"rebound speed {min(speeds):.2f} m/s"
    assert min(speeds) > -0.9 * 3.0


@pytest.mark.parametrize(("firm", "low", "high"), [(True, 0.5, 0.75), (False, 0.0, 0.25)])
def test_drop_on_a_robot_like_box_shows_the_firm_foot_contact(firm, low, high):
    """A robot geom (priority 0, MuJoCo's default solref) takes the ball's firm contact."""
    ball = BallConfig() if firm else BallConfig(contact_stiffness=1.0, contact_damping=1.0)
    spec = ball_only_spec(SceneConfig(ball=ball, with_robots=False))
    if not firm:  # MuJoCo's default solref (0.02, 1), for comparison
        spec.geom(names.BALL_GEOM).solref = [0.02, 1.0]
    sole = spec.worldbody.add_body(name="sole", pos=[2.0, 2.0, 0.3])
    sole.add_geom(type=mujoco.mjtGeom.mjGEOM_BOX, size=[0.2, 0.2, 0.01], friction=[1.0, 0.01, 1e-4])
    model = spec.compile()
    data = mujoco.MjData(model)
    qa = model.jnt_qposadr[model.joint(names.BALL_JOINT).id]
    top = 0.31
    drop = 0.5
    data.qpos[qa : qa + 3] = [2.0, 2.0, top + 0.1 + drop]
    hit, peak = False, 0.0
    for _ in range(1500):
        mujoco.mj_step(model, data)
        z = data.qpos[qa + 2] - 0.1 - top
        hit = hit or z < 0.0
        if hit:
            peak = max(peak, z)
            if data.qvel[2] < 0 and peak > 0.005:
                break
    restitution = math.sqrt(max(peak, 0.0) / drop)
    assert low <= restitution <= high
