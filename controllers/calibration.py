"""Offline physics checks of the controllers: kick trials and the kick table.

This is the one module of the package that uses MuJoCo (imported inside the
functions; nothing else in :mod:`controllers` imports this module). It builds
a bare test pitch: the shipped ``scene.xml`` floor and robot plus a ball, with

* ball–turf contact: condim 6, elliptic cone, rolling friction μr chosen so a
  rolling hollow shell decelerates at ``deceleration`` (a = 3/5·μr·g/r);
* foot–ball contact: a direct spring-damper ``solref = (-1e5, -100)``
  (restitution about 0.6; MuJoCo's default makes a dead, sticky kick).

The shipped kick table is not made here: ``kickplan calibrate kick``
(:mod:`sim_mujoco.cli_calibrate_kick`) measures it in the full physics world on
the default field, turf and ball. This bare pitch stays for fast controller
tests and benchmarks; ``python -m controllers.calibration --out PATH`` writes a
table measured on it, for comparison.
"""

from __future__ import annotations

import argparse
import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from kickplan_models.kidsize import constants as robot
from kickplan_models.kidsize import scene_path

from .kick import KickConfig, KickController
from .kick_table import FORMAT
from .observation import Observation, Pose2D, wrap_angle
from .walk import WalkController

__all__ = ["BallSpec", "make_pitch", "walk_ready_qpos", "KickTrial", "kick_trial", "build_table"]

GRAVITY = 9.81
ROBOT_NQ, ROBOT_NV = 7 + len(robot.JOINT_NAMES), 6 + len(robot.JOINT_NAMES)


@dataclass(frozen=True)
class BallSpec:
    """The ball: radius [m], mass [kg] (hollow shell), turf deceleration [m/s²], friction."""

    radius: float = 0.10
    mass: float = 0.37
    deceleration: float = 0.5
    sliding_friction: float = 0.6
    foot_friction: float = 0.3

    @property
    def rolling_friction(self) -> float:
        """μr [m] for which a rolling shell decelerates at ``deceleration``."""
        return self.deceleration * self.radius / (0.6 * GRAVITY)


def make_pitch(
    ball_xy: tuple[float, float], ball: BallSpec | None = None, timestep: float = 0.002
) -> Any:
    """Compile the robot scene with a ball at ``ball_xy``; returns a ``mujoco.MjModel``.

    The robot's qpos/qvel come first (27/26 values), the ball's free joint after.
    """
    import mujoco

    ball = ball or BallSpec()
    spec = mujoco.MjSpec.from_file(str(scene_path()))
    spec.option.timestep = timestep
    body = spec.worldbody.add_body(name="ball", pos=[ball_xy[0], ball_xy[1], ball.radius])
    body.add_freejoint(name="ball_free")
    inertia = 2.0 / 3.0 * ball.mass * ball.radius**2  # thin shell
    body.mass, body.inertia, body.explicitinertial = ball.mass, [inertia] * 3, True
    body.ipos, body.iquat = [0.0, 0.0, 0.0], [1.0, 0.0, 0.0, 0.0]
    geom = body.add_geom(name="ball", type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[ball.radius, 0, 0])
    geom.rgba = [1.0, 1.0, 1.0, 1.0]
    # Explicit pairs replace the default contacts of the ball with the turf and the soles.
    spec.add_exclude(bodyname1="world", bodyname2="ball")
    turf = spec.add_pair(geomname1="floor", geomname2="ball")
    turf.condim = 6
    mu_r = ball.rolling_friction
    turf.friction = [ball.sliding_friction, ball.sliding_friction, 0.005, mu_r, mu_r]
    for side, foot_geom in (("left", robot.LEFT_FOOT_GEOM), ("right", robot.RIGHT_FOOT_GEOM)):
        spec.add_exclude(bodyname1=f"{side}_foot_plate", bodyname2="ball")
        pair = spec.add_pair(geomname1=foot_geom, geomname2="ball")
        pair.condim = 3
        pair.friction = [ball.foot_friction, ball.foot_friction, 0.005, 1e-4, 1e-4]
        pair.solref = [-1e5, -100.0]
    return spec.compile()


_ORIGIN = Pose2D(0.0, 0.0, 0.0)


def walk_ready_qpos(pose: Pose2D = _ORIGIN) -> np.ndarray:
    """Robot qpos (27) in the walk's initial pose, feet centre at ``pose``, soles on z = 0."""
    walk = WalkController()
    qpos = np.zeros(ROBOT_NQ)
    qpos[3] = 1.0
    qpos[7:] = [robot.STAND_POSE[n] for n in robot.JOINT_NAMES]
    qpos[2] = robot.STAND_TRUNK_HEIGHT
    walk.reset(Observation.from_free_joint_state(0.0, qpos, np.zeros(ROBOT_NV)))
    model = walk.robot
    model.update_kinematics()
    T_left, T_right = model.get_T_world_left(), model.get_T_world_right()
    center = Pose2D(
        0.5 * (T_left[0, 3] + T_right[0, 3]),
        0.5 * (T_left[1, 3] + T_right[1, 3]),
        0.0,
    )
    T_base = model.get_T_world_fbase()
    offset = pose.compose(center.inverse())
    c, s = math.cos(offset.yaw), math.sin(offset.yaw)
    R = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    position = R @ T_base[:3, 3] + [offset.x, offset.y, 0.0]
    position[2] -= 0.5 * (T_left[2, 3] + T_right[2, 3])
    rot = R @ T_base[:3, :3]
    qpos[:3] = position
    qpos[3:7] = _quaternion(rot)
    qpos[7:] = [model.get_joint(n) for n in robot.JOINT_NAMES]
    return qpos


def _quaternion(R: np.ndarray) -> np.ndarray:
    w = math.sqrt(max(0.0, 1.0 + R[0, 0] + R[1, 1] + R[2, 2])) / 2.0
    x = math.copysign(
        math.sqrt(max(0.0, 1.0 + R[0, 0] - R[1, 1] - R[2, 2])) / 2.0, R[2, 1] - R[1, 2]
    )
    y = math.copysign(
        math.sqrt(max(0.0, 1.0 - R[0, 0] + R[1, 1] - R[2, 2])) / 2.0, R[0, 2] - R[2, 0]
    )
    z = math.copysign(
        math.sqrt(max(0.0, 1.0 - R[0, 0] - R[1, 1] + R[2, 2])) / 2.0, R[1, 0] - R[0, 1]
    )
    q = np.array([w, x, y, z])
    return q / np.linalg.norm(q)


@dataclass(frozen=True)
class KickTrial:
    """One kick in physics: rest distance [m], direction error [deg], peak ball speed [m/s]."""

    distance: float
    direction_deg: float
    ball_speed: float
    max_tilt_deg: float
    fell: bool
    touched: bool


def kick_trial(
    strength: float = 1.0,
    side: str = "right",
    ball_offset: tuple[float, float] = (0.0, 0.0),
    timestep: float = 0.002,
    config: KickConfig | None = None,
    ball: BallSpec | None = None,
    roll_time: float = 8.0,
    direction_rad: float = 0.0,
    aim_bias_deg: float = 0.0,
) -> KickTrial:
    """Stand in the walk pose at the kick pose of a ball, kick it, let it roll out.

    The robot faces ``direction_rad`` minus the expected direction error
    ``aim_bias_deg`` (a right-foot figure, mirrored for the left foot), as
    :class:`~controllers.behaviours.ApproachAndKick` aims; the ball lies where
    :meth:`KickController.kick_pose` expects it, moved by ``ball_offset`` [m] (in
    the robot's frame). The result's direction is measured from ``direction_rad``.
    """
    import mujoco

    kick = KickController(config)
    sign = 1.0 if side == "right" else -1.0
    aim = direction_rad - sign * math.radians(aim_bias_deg)
    # The ball's nominal spot is the field origin; the robot stands at its kick pose.
    feet = kick.kick_pose((0.0, 0.0), aim, side)
    qpos0 = walk_ready_qpos(feet)
    c, s_ = math.cos(feet.yaw), math.sin(feet.yaw)
    ball_xy = (c * ball_offset[0] - s_ * ball_offset[1], s_ * ball_offset[0] + c * ball_offset[1])
    ball = ball or BallSpec()
    model = make_pitch(ball_xy, ball, timestep)
    data = mujoco.MjData(model)
    data.qpos[:ROBOT_NQ] = qpos0
    data.qpos[ROBOT_NQ : ROBOT_NQ + 3] = [ball_xy[0], ball_xy[1], ball.radius]
    data.qpos[ROBOT_NQ + 3 : ROBOT_NQ + 7] = [1.0, 0.0, 0.0, 0.0]
    data.ctrl[:] = qpos0[7:]
    mujoco.mj_forward(model, data)
    substeps = round(kick.config.control_dt / timestep)

    def observe() -> Observation:
        return Observation.from_free_joint_state(
            data.time, data.qpos[:ROBOT_NQ], data.qvel[:ROBOT_NV]
        )

    hold = WalkController()
    hold.reset(observe())
    while data.time < 0.6:
        data.ctrl[:] = hold.step(observe())
        mujoco.mj_step(model, data, nstep=substeps)
    kick.reset(observe(), side, strength)
    max_tilt, peak, fell = 0.0, 0.0, False
    start = np.array(ball_xy)
    t_end = data.time + kick.config.duration(strength) + roll_time
    while data.time < t_end:
        obs = observe()
        if not kick.done:
            data.ctrl[:] = kick.step(obs)
        mujoco.mj_step(model, data, nstep=substeps)
        max_tilt = max(max_tilt, obs.trunk_tilt)
        fell = fell or obs.trunk_tilt > 0.8
        peak = max(peak, float(np.linalg.norm(data.qvel[ROBOT_NV : ROBOT_NV + 2])))
    moved = data.qpos[ROBOT_NQ : ROBOT_NQ + 2] - start
    distance = float(np.linalg.norm(moved))
    direction = 0.0
    if distance > 1e-3:
        direction = math.degrees(wrap_angle(math.atan2(moved[1], moved[0]) - direction_rad))
    return KickTrial(distance, direction, peak, math.degrees(max_tilt), fell, distance > 0.02)


def build_table(
    strengths: list[float],
    trials: int,
    seed: int,
    placement_noise: float = 0.01,
    side: str = "right",
) -> dict:
    """Measure ``trials`` kicks per strength, the ball placed within ±``placement_noise`` [m]."""
    rng = np.random.default_rng(seed)
    rows = []
    for strength in strengths:
        results = [
            kick_trial(strength, side, tuple(rng.uniform(-placement_noise, placement_noise, 2)))
            for _ in range(trials)
        ]
        ok = [r for r in results if not r.fell and r.touched]
        d = np.array([r.distance for r in ok]) if ok else np.zeros(1)
        a = np.array([r.direction_deg for r in ok]) if ok else np.zeros(1)
        rows.append(
            {
                "strength": strength,
                "trials": trials,
                "falls": sum(r.fell for r in results),
                "distance_mean": round(float(d.mean()), 4),
                "distance_std": round(float(d.std()), 4),
                "direction_mean_deg": round(float(a.mean()), 3),
                "direction_std_deg": round(float(a.std()), 3),
            }
        )
    ball = BallSpec()
    return {
        "format": FORMAT,
        "robot": robot.ROBOT_NAME,
        "kick": "forward",
        "side": side,
        "conditions": {
            "ball_diameter": 2 * ball.radius,
            "ball_mass": ball.mass,
            "deceleration": ball.deceleration,
            "timestep": 0.002,
            "placement_noise": placement_noise,
            "seed": seed,
        },
        "rows": rows,
    }


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description="Measure the kick on the bare test pitch.")
    parser.add_argument("--strengths", default="0.5,0.6,0.7,0.8,0.9,1.0")
    parser.add_argument("--trials", type=int, default=8)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", type=Path, required=True, help="where to write the table")
    args = parser.parse_args(argv)
    strengths = [float(s) for s in args.strengths.split(",")]
    table = build_table(strengths, args.trials, args.seed)
    args.out.write_text(json.dumps(table, indent=2) + "\n")
    print(json.dumps(table["rows"], indent=1))


if __name__ == "__main__":
    main()
