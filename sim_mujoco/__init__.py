"""Physics world in MuJoCo: scenes, the world API, rendering and ball calibration.

Importing this package does not import MuJoCo; the functions that need it do.
Layers: ``kickplan`` (planning) ← ``controllers`` ← ``sim_mujoco``; the world
never imports controllers (see :mod:`sim_mujoco.runner`).
"""

from sim_mujoco.ball import BallConfig
from sim_mujoco.errors import (
    ModelFileError,
    PhysicsUnstable,
    RenderUnavailable,
    SceneError,
    UnknownRobot,
)
from sim_mujoco.scene import RobotPlacement, Scene, SceneConfig, build_scene
from sim_mujoco.state import BallState, BallStatus, RobotObservation, RobotState, Touch
from sim_mujoco.turf import TurfConfig, rolling_coefficient
from sim_mujoco.world import World, WorldConfig

__all__ = [
    "BallConfig",
    "TurfConfig",
    "rolling_coefficient",
    "SceneConfig",
    "Scene",
    "RobotPlacement",
    "build_scene",
    "World",
    "WorldConfig",
    "BallState",
    "BallStatus",
    "RobotState",
    "RobotObservation",
    "Touch",
    "SceneError",
    "ModelFileError",
    "PhysicsUnstable",
    "RenderUnavailable",
    "UnknownRobot",
]
