"""Names of the bodies, geoms, joints and cameras of a kickplan scene, in one place.

Robots are named by team and index: ``ours_0``, ``ours_1``, ... for our team
(SPEC "teammates", in scenario order) and ``theirs_0``, ... for the opponents.
Every name inside an attached robot model is prefixed with ``<robot>/``.
"""

from __future__ import annotations

__all__ = [
    "BALL_BODY",
    "BALL_GEOM",
    "BALL_JOINT",
    "TURF_BODY",
    "MARKINGS_BODY",
    "TURF_GEOM",
    "CAMERA_BROADCAST",
    "CAMERA_TOP",
    "CAMERAS",
    "TEAM_OURS",
    "TEAM_THEIRS",
    "TEAMS",
    "robot_name",
    "robot_prefix",
    "team_of",
    "goal_name",
]

BALL_BODY = "ball"
BALL_GEOM = "ball"
BALL_JOINT = "ball"
#: The turf is a static body of its own, so ball–turf contacts can be excluded
#: from the generic collision pass and replaced by one explicit condim-6 pair.
TURF_BODY = "turf"
TURF_GEOM = "turf"
#: Static body with the draw-only field markings (stripes, lines, surround).
MARKINGS_BODY = "markings"

CAMERA_BROADCAST = "broadcast"
CAMERA_TOP = "top"
CAMERAS = (CAMERA_BROADCAST, CAMERA_TOP)

TEAM_OURS = "ours"
TEAM_THEIRS = "theirs"
TEAMS = (TEAM_OURS, TEAM_THEIRS)


def robot_name(team: str, index: int) -> str:
    """``ours_0``, ``theirs_3``, ...: the root body of a robot and the prefix of its names."""
    if team not in TEAMS:
        raise ValueError(f"team must be one of {TEAMS}, got {team!r}")
    return f"{team}_{index}"


def team_of(name: str) -> str:
    """The team (``ours`` or ``theirs``) of robot ``name`` (``ours_0``, ``theirs_3``, ...)."""
    team = name.rsplit("_", 1)[0]
    if team not in TEAMS:
        raise ValueError(f"not a robot name: {name!r} (robots are named ours_<i> or theirs_<i>)")
    return team


def robot_prefix(name: str) -> str:
    """Prefix of every element name of robot ``name`` in the scene."""
    return f"{name}/"


def goal_name(side: str) -> str:
    """``goal_opponent`` (x > 0, where we score) or ``goal_own`` (x < 0)."""
    return f"goal_{side}"
