"""The kid-size humanoid: generated files, MuJoCo model, placo model, conventions."""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest
from kickplan_models import kidsize
from kickplan_models.kidsize import constants as c
from kickplan_models.kidsize import generate

pytestmark = pytest.mark.physics


def _scene() -> tuple[mujoco.MjModel, mujoco.MjData]:
    model = mujoco.MjModel.from_xml_path(str(kidsize.scene_path()))
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, model.key("stand").id)
    mujoco.mj_forward(model, data)
    return model, data


def _warnings(data: mujoco.MjData) -> list[str]:
    return [mujoco.mjtWarning(i).name for i, w in enumerate(data.warning) if w.number > 0]


@pytest.mark.parametrize("name", generate.FILES)
def test_committed_files_match_the_generator(name: str) -> None:
    assert kidsize.mjcf_path().with_name(name).read_text() == generate.texts()[name], (
        f"{name} is stale: run python -m kickplan_models.kidsize.generate"
    )


def test_readme_exists() -> None:
    assert kidsize.mjcf_path().with_name("README.md").stat().st_size > 500


@pytest.mark.parametrize("path", [kidsize.mjcf_path(), kidsize.scene_path()])
def test_model_steps_one_second_under_noisy_controls_without_warnings(path) -> None:
    model = mujoco.MjModel.from_xml_path(str(path))
    data = mujoco.MjData(model)
    rng = np.random.default_rng(0)
    lo, hi = model.actuator_ctrlrange.T
    for _ in range(round(1.0 / model.opt.timestep)):
        data.ctrl = np.clip(data.ctrl + rng.normal(0.0, 0.05, model.nu), lo, hi)
        mujoco.mj_step(model, data)
    assert _warnings(data) == []
    assert np.all(np.isfinite(data.qpos))


def test_names_and_orders_follow_the_constants() -> None:
    model, _ = _scene()
    assert model.nu == len(c.JOINT_NAMES) == 20
    assert [model.actuator(i).name for i in range(model.nu)] == list(c.ACTUATOR_NAMES)
    assert [model.joint(model.actuator_trnid[i, 0]).name for i in range(model.nu)] == list(
        c.JOINT_NAMES
    )
    # qpos after the free joint is in actuator order, so controllers can slice it.
    assert model.joint(0).name == c.FREE_JOINT
    assert [model.joint(i).name for i in range(1, model.njnt)] == list(c.JOINT_NAMES)
    assert set(c.JOINT_NAMES).isdisjoint(model.body(i).name for i in range(model.nbody))
    for name in (c.TRUNK, c.HEAD, c.LEFT_FOOT, c.RIGHT_FOOT, c.LEFT_HIP_YAW, c.RIGHT_HIP_YAW):
        model.body(name)
    for name in (c.IMU_SITE, c.LEFT_SOLE_SITE, c.RIGHT_SOLE_SITE):
        model.site(name)
    for name in (
        c.GYRO_SENSOR,
        c.ACCEL_SENSOR,
        c.IMU_QUAT_SENSOR,
        c.LEFT_FOOT_TOUCH_SENSOR,
        c.RIGHT_FOOT_TOUCH_SENSOR,
    ):
        model.sensor(name)
    model.geom(c.LEFT_FOOT_GEOM)
    model.geom(c.RIGHT_FOOT_GEOM)


def test_servo_figures_reach_the_model() -> None:
    model, _ = _scene()
    for i, name in enumerate(c.JOINT_NAMES):
        servo = c.JOINT_SERVO[name]
        dof = model.joint(name).dofadr[0]
        assert model.dof_damping[dof] == pytest.approx(servo.damping, rel=1e-5)
        assert model.dof_armature[dof] == pytest.approx(servo.armature)
        assert model.dof_frictionloss[dof] == pytest.approx(servo.frictionloss)
        assert model.actuator_gainprm[i, 0] == pytest.approx(servo.kp)
        assert model.actuator_forcerange[i, 1] == pytest.approx(servo.stall_torque)
        assert tuple(model.actuator_ctrlrange[i]) == pytest.approx(c.JOINT_RANGES[name])
    assert c.MX106.damping == pytest.approx(1.74, abs=0.01)


def test_dimensions_and_masses_are_kid_size() -> None:
    model, data = _scene()
    assert float(model.body_mass.sum()) == pytest.approx(c.TOTAL_MASS)
    assert 4.5 <= c.TOTAL_MASS <= 6.0
    assert 0.65 <= c.HEIGHT <= 0.75
    assert data.subtree_com[model.body(c.TRUNK).id][2] == pytest.approx(
        c.STAND_COM_HEIGHT, abs=2e-3
    )
    for foot in (c.LEFT_FOOT, c.RIGHT_FOOT):
        assert data.xpos[model.body(foot).id][2] == pytest.approx(0.0, abs=1e-5)


def test_visual_geoms_do_not_collide_and_collision_geoms_are_simple() -> None:
    model, _ = _scene()
    for g in range(model.ngeom):
        if model.geom_contype[g] or model.geom_conaffinity[g]:
            assert mujoco.mjtGeom(model.geom_type[g]) in (
                mujoco.mjtGeom.mjGEOM_BOX,
                mujoco.mjtGeom.mjGEOM_CAPSULE,
                mujoco.mjtGeom.mjGEOM_PLANE,
            )
        else:
            assert model.geom_group[g] == 2


def test_stand_pose_stays_upright_for_five_seconds() -> None:
    model, data = _scene()
    trunk = model.body(c.TRUNK).id
    for _ in range(round(5.0 / model.opt.timestep)):
        mujoco.mj_step(model, data)
    up = data.xmat[trunk].reshape(3, 3)[:, 2]
    assert math.degrees(math.acos(up[2])) < 5.0
    assert data.xpos[trunk][2] > c.STAND_TRUNK_HEIGHT - 0.02
    assert _warnings(data) == []
    # Both soles carry the weight.
    touch = [data.sensor(n).data[0] for n in (c.LEFT_FOOT_TOUCH_SENSOR, c.RIGHT_FOOT_TOUCH_SENSOR)]
    assert sum(touch) == pytest.approx(c.TOTAL_MASS * 9.81, rel=0.05)
    assert min(touch) > 0.3 * sum(touch)


def test_team_colour_can_be_overridden() -> None:
    spec = kidsize.robot_spec(team_rgba=(0.9, 0.1, 0.1, 1.0))
    model = spec.compile()
    assert tuple(model.material(c.TEAM_MATERIAL).rgba) == pytest.approx((0.9, 0.1, 0.1, 1.0))


def test_urdf_loads_in_mujoco_with_the_foot_frames() -> None:
    model = mujoco.MjModel.from_xml_path(str(kidsize.urdf_path()))
    assert model.njnt == 20
    model.body(c.LEFT_FOOT)
    assert float(model.body_mass.sum()) == pytest.approx(c.TOTAL_MASS)


@pytest.fixture(scope="module")
def placo_robot():
    placo = pytest.importorskip("placo")
    return placo.HumanoidRobot(str(kidsize.urdf_path()))


def test_placo_reaches_the_initial_walk_pose(placo_robot) -> None:
    import placo

    robot = placo_robot
    solver = placo.KinematicsSolver(robot)
    solver.enable_velocity_limits(True)
    solver.dt = 0.02
    tasks = placo.WalkTasks()
    tasks.initialize_tasks(solver, robot)
    spacing, com_height = 0.12, 0.31
    tasks.reach_initial_pose(np.eye(4), spacing, com_height, 0.1)
    assert robot.get_T_world_left()[:3, 3] == pytest.approx([0, 0, 0], abs=1e-3)
    assert robot.get_T_world_right()[:3, 3] == pytest.approx([0, -spacing, 0], abs=1e-3)
    assert robot.com_world() == pytest.approx([0.0, -spacing / 2, com_height], abs=2e-3)
    assert robot.total_mass() == pytest.approx(c.TOTAL_MASS)


def test_placo_and_mujoco_agree_on_the_kinematics(placo_robot) -> None:
    robot = placo_robot
    model = mujoco.MjModel.from_xml_path(str(kidsize.mjcf_path()))
    data = mujoco.MjData(model)
    rng = np.random.default_rng(1)
    lo, hi = np.array([c.JOINT_RANGES[n] for n in c.JOINT_NAMES]).T
    q = rng.uniform(lo, hi)
    for name, angle in zip(c.JOINT_NAMES, q):
        robot.set_joint(name, angle)
    robot.update_kinematics()
    data.qpos[7:] = q
    mujoco.mj_kinematics(model, data)
    T_trunk = robot.get_T_world_frame(c.TRUNK)
    R_mj = data.xmat[model.body(c.TRUNK).id].reshape(3, 3)
    for frame in (c.LEFT_FOOT, c.RIGHT_FOOT, c.HEAD):
        p_placo = T_trunk[:3, :3].T @ (robot.get_T_world_frame(frame)[:3, 3] - T_trunk[:3, 3])
        b = model.body(frame).id
        p_mj = R_mj.T @ (data.xpos[b] - data.xpos[model.body(c.TRUNK).id])
        assert p_placo == pytest.approx(p_mj, abs=1e-6)
