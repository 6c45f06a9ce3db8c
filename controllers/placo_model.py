"""placo's model of the kid-size robot, and the conversions between it and MuJoCo targets."""

from __future__ import annotations

import numpy as np
import pinocchio
import placo
from kickplan_models import kidsize
from kickplan_models.kidsize import constants as robot

from controllers.native_stderr import native_stderr_silenced

__all__ = [
    "load_robot",
    "joint_vector",
    "set_joints",
    "gravity_feedforward",
    "reseed_q_noise",
    "Q_NOISE_SEED",
    "KP",
    "DAMPING",
]

#: Position gain of each actuator [N·m/rad], in actuator order.
KP = np.array([robot.JOINT_SERVO[n].kp for n in robot.JOINT_NAMES])
#: Viscous joint damping of each servo [N·m·s/rad], in actuator order.
DAMPING = np.array([robot.JOINT_SERVO[n].damping for n in robot.JOINT_NAMES])


def load_robot() -> placo.HumanoidRobot:
    """A fresh placo model of the robot, built from the shipped URDF."""
    with native_stderr_silenced():  # placo's head-camera warning (see native_stderr)
        return placo.HumanoidRobot(str(kidsize.urdf_path()))


#: Seed given to the random generator behind placo's configuration noise before each
#: use. 1 is the C library's own initial seed, so the first draw of a fresh process
#: is what it always was.
Q_NOISE_SEED = 1


def reseed_q_noise(seed: int = Q_NOISE_SEED) -> None:
    """Re-seed the generator that placo's ``RobotWrapper.add_q_noise`` draws from.

    ``WalkTasks.reach_initial_pose`` nudges the model towards
    ``pinocchio::randomConfiguration`` "to avoid singularities", and that draws
    from the C library's ``rand()``, one generator for the whole process. Without
    a re-seed, a controller's targets depend on how many draws every controller
    made before it in the process (two fresh walks fed the same observations
    differed from their second tick, about 1e-14 rad, and whole games drifted
    apart). ``pinocchio.seed`` is ``srand``; it changes the process's ``rand()``
    for every other caller too, which nothing in this project uses.
    """
    pinocchio.seed(seed)


_OFFSETS: tuple[np.ndarray, np.ndarray] | None = None


def _offsets(model: placo.RobotWrapper) -> tuple[np.ndarray, np.ndarray]:
    """Indices of the actuated joints, in actuator order, in ``state.q`` and in the
    velocity/torque vectors (the same for every model of the robot; cached on first use)."""
    global _OFFSETS
    if _OFFSETS is None:
        q = np.array([model.get_joint_offset(n) for n in robot.JOINT_NAMES])
        v = np.array([model.get_joint_v_offset(n) for n in robot.JOINT_NAMES])
        _OFFSETS = (q, v)
    return _OFFSETS


def joint_vector(model: placo.RobotWrapper) -> np.ndarray:
    """The model's joint angles [rad] in actuator order."""
    # One indexed read of the configuration instead of 20 get_joint calls (5x faster,
    # the same values: a game calls this for every robot every tick).
    return model.state.q[_offsets(model)[0]]


def set_joints(model: placo.RobotWrapper, q: np.ndarray) -> None:
    """Set the model's joint angles [rad] from a vector in actuator order (no kinematics update)."""
    state = model.state.q
    state[_offsets(model)[0]] = q
    model.state.q = state


def gravity_feedforward(
    model: placo.RobotWrapper, support_frame: str | None, support_share: float = 1.0
) -> np.ndarray:
    """Target offsets [rad] that let position servos hold the model's pose against gravity.

    A position servo only pushes in proportion to its error, so under load it
    sags by torque / kp; aiming ahead by that much cancels the static part. The
    torques are pinocchio's, with ``support_frame`` fixed to the ground.

    ``support_frame=None`` means double support: the mean of the two single-support
    solutions, so each leg carries about half the weight. ``support_share`` in
    [0, 1] blends from that (0) to ``support_frame`` alone (1), for weight shifts.
    """

    def single(frame: str) -> np.ndarray:
        return model.static_gravity_compensation_torques(frame)[_offsets(model)[1]]

    if support_frame is not None and support_share >= 1.0:
        return single(support_frame) / KP
    both = 0.5 * (single(robot.LEFT_FOOT) + single(robot.RIGHT_FOOT))
    if support_frame is None:
        return both / KP
    return ((1.0 - support_share) * both + support_share * single(support_frame)) / KP
