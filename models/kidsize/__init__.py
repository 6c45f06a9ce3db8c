"""The project's kid-size humanoid (20 servos, about 0.75 m, 5.6 kg).

Files: ``robot.urdf`` (placo), ``robot.xml`` (MuJoCo, actuators and sensors),
``scene.xml`` (robot on a floor). All three are generated from
:mod:`kickplan_models.kidsize.constants` by :mod:`kickplan_models.kidsize.generate`.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from .. import model_path
from . import constants

__all__ = ["constants", "urdf_path", "mjcf_path", "scene_path", "robot_spec"]


def urdf_path() -> Path:
    """The URDF file, for ``placo.HumanoidRobot(str(urdf_path()))``."""
    return model_path("kidsize", "robot.urdf")


def mjcf_path() -> Path:
    """The MJCF robot without a floor (attach or include it)."""
    return model_path("kidsize", "robot.xml")


def scene_path() -> Path:
    """The robot standing on a flat floor, keyframe ``stand``."""
    return model_path("kidsize", "scene.xml")


def robot_spec(team_rgba: tuple[float, float, float, float] | None = None) -> Any:
    """A fresh ``mujoco.MjSpec`` of the robot, team colour set to ``team_rgba`` if given.

    Each call parses the file again, so the spec can be attached to a scene
    (``attach_body`` moves bodies out of the spec it takes them from).
    """
    import mujoco  # physics is loaded lazily: the planner never needs it

    spec = mujoco.MjSpec.from_file(str(mjcf_path()))
    if team_rgba is not None:
        spec.material(constants.TEAM_MATERIAL).rgba = list(team_rgba)
    return spec
