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


def test_height_measured_from_the_geoms_is_kid_size() -> None:
    """Sole to top of the head with straight legs, from the compiled geoms (not the constants)."""
    model = mujoco.MjModel.from_xml_path(str(kidsize.mjcf_path()))
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)  # qpos0: straight legs, arms down
    top, bottom = -math.inf, math.inf
    for g in range(model.ngeom):
        centre, half = model.geom_aabb[g, :3], model.geom_aabb[g, 3:]
        rot = data.geom_xmat[g].reshape(3, 3)
        for corner in np.array(np.meshgrid(*[[-1, 1]] * 3)).T.reshape(-1, 3):
            z = (rot @ (centre + corner * half) + data.geom_xpos[g])[2]
            top, bottom = max(top, z), min(bottom, z)
    assert 0.65 <= top - bottom <= 0.75
    assert top - bottom == pytest.approx(c.HEIGHT, abs=0.005)
    assert 4.5 <= float(model.body_mass.sum()) <= 6.0


def test_servo_classes_follow_the_issue_figures() -> None:
    """Legs MX-106 (8-10 N m), arms and head MX-64 (6-7 N m); damping = stall / no-load speed."""
    model, _ = _scene()
    for i, name in enumerate(c.JOINT_NAMES):
        limit = model.actuator_forcerange[i]
        assert limit[0] == -limit[1]
        low, high = (8.0, 10.0) if name in c.LEG_JOINTS else (6.0, 7.0)
        assert low <= limit[1] <= high, name
        servo = c.JOINT_SERVO[name]
        assert servo.damping == pytest.approx(servo.stall_torque / servo.no_load_speed)
        dof = model.joint(name).dofadr[0]
        assert model.dof_armature[dof] > 0 and model.dof_frictionloss[dof] > 0
    assert 5.0 <= c.MX106.no_load_speed <= 6.0
    assert set(c.LEG_JOINTS) | set(c.ARM_JOINTS) | set(c.HEAD_JOINTS) == set(c.JOINT_NAMES)


def test_joint_ranges_are_those_of_a_real_robot() -> None:
    model, _ = _scene()
    for name in c.JOINT_NAMES:
        lo, hi = model.jnt_range[model.joint(name).id]
        assert -math.pi <= lo < hi <= math.pi, name
        assert lo <= c.STAND_POSE.get(name, 0.0) <= hi, name
    # A knee only bends one way; ankles and hip rolls move far less than a full turn.
    knee = model.jnt_range[model.joint(c.joint("left", "knee")).id]
    assert knee[0] >= 0.0
    for part in ("ankle_roll", "hip_roll"):
        lo, hi = model.jnt_range[model.joint(c.joint("left", part)).id]
        assert hi - lo < 2.0, part


def test_imu_and_foot_sensors_sit_where_a_robot_has_them() -> None:
    model, data = _scene()
    trunk = model.body(c.TRUNK).id
    imu = model.site(c.IMU_SITE).id
    assert model.site_bodyid[imu] == trunk
    kinds = {
        c.GYRO_SENSOR: mujoco.mjtSensor.mjSENS_GYRO,
        c.ACCEL_SENSOR: mujoco.mjtSensor.mjSENS_ACCELEROMETER,
        c.LEFT_FOOT_TOUCH_SENSOR: mujoco.mjtSensor.mjSENS_TOUCH,
        c.RIGHT_FOOT_TOUCH_SENSOR: mujoco.mjtSensor.mjSENS_TOUCH,
    }
    for name, kind in kinds.items():
        s = model.sensor(name)
        assert s.type[0] == kind, name
    assert model.sensor(c.GYRO_SENSOR).objid[0] == imu
    assert model.sensor(c.ACCEL_SENSOR).objid[0] == imu
    for sensor, foot in (
        (c.LEFT_FOOT_TOUCH_SENSOR, c.LEFT_FOOT_GEOM),
        (c.RIGHT_FOOT_TOUCH_SENSOR, c.RIGHT_FOOT_GEOM),
    ):
        site = model.sensor(sensor).objid[0]
        assert model.site_bodyid[site] == model.geom_bodyid[model.geom(foot).id]
    mujoco.mj_step(model, data, nstep=round(0.5 / model.opt.timestep))
    # Standing still, the accelerometer reads gravity upwards and the gyro nothing.
    assert data.sensor(c.ACCEL_SENSOR).data[2] == pytest.approx(9.81, abs=0.3)
    assert np.abs(data.sensor(c.GYRO_SENSOR).data).max() < 0.05


@pytest.mark.parametrize(("part", "servo"), [("knee", c.MX106), ("elbow", c.MX64)])
def test_a_joint_with_a_far_target_moves_at_about_the_servos_no_load_speed(part, servo) -> None:
    """The speed limit is in the model: damping (back-EMF) caps the speed at full torque."""
    spec = kidsize.robot_spec()
    trunk = spec.body(c.TRUNK)
    spec.delete(trunk.first_joint())  # hang the robot in the air, trunk fixed
    trunk.pos = [0.0, 0.0, 1.0]
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST  # as in scene.xml
    model = spec.compile()
    data = mujoco.MjData(model)
    name = c.joint("left", part)
    i = list(c.JOINT_NAMES).index(name)
    lo, hi = c.JOINT_RANGES[name]
    start, goal = (lo, hi) if part == "knee" else (hi, lo)
    stand = [c.STAND_POSE.get(n, 0.0) for n in c.JOINT_NAMES]
    data.qpos[:] = stand  # every other joint already at its target: no coupled swing
    data.qpos[model.joint(name).qposadr[0]] = start
    data.ctrl[:] = stand
    data.ctrl[i] = goal
    dof = model.joint(name).dofadr[0]
    peak = 0.0
    for _ in range(round(0.4 / model.opt.timestep)):
        mujoco.mj_step(model, data)
        peak = max(peak, abs(float(data.qvel[dof])))
    assert 0.85 * servo.no_load_speed < peak < 1.02 * servo.no_load_speed
