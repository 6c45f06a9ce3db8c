"""Gymnasium environments for learned kick planners, registered on import.

* ``kickplan/KickPlan2D-v0`` (:class:`KickPlan2DEnv`): the 2D game of
  ``kickplan evaluate``, one step per kick.
* ``kickplan/KickPlanMujoco-v0`` (``sim_mujoco.gym_env.KickPlanMujocoEnv``): the
  same spaces under the physics of ``kickplan validate``. Its entry point is a
  string, so importing this package never imports mujoco.

::

    import gymnasium as gym
    import kickplan.envs  # registers both ids

    env = gym.make("kickplan/KickPlan2D-v0", layout="attack", kick_lengths=(4.0,))
    obs, info = env.reset(seed=0)

Gymnasium 1.x no longer reads the ``gymnasium.envs`` entry point that
pyproject.toml declares. A wheel install registers the ids when gymnasium is
imported (``kickplan-gymnasium.pth`` and ``_kickplan_gym.py``); in an editable
install, without this import use the module-prefixed id
``gym.make("kickplan.envs:kickplan/KickPlan2D-v0")``: gymnasium imports this
package first.
"""

from __future__ import annotations

import gymnasium

import _kickplan_gym
from kickplan.envs.actions import KickActions
from kickplan.envs.batched import BatchedVectorEnv
from kickplan.envs.errors import EnvOptionError, EpisodeOver, InvalidKickAction, UnknownOption
from kickplan.envs.kick2d import KickPlan2DEnv
from kickplan.envs.observation import ObservationLayout
from kickplan.envs.options import RewardConfig
from kickplan.envs.policies import StrategyPolicy
from kickplan.envs.vector import make_vector_env

__all__ = [
    "ENV_2D",
    "ENV_MUJOCO",
    "register_envs",
    "KickPlan2DEnv",
    "KickActions",
    "ObservationLayout",
    "RewardConfig",
    "StrategyPolicy",
    "make_vector_env",
    "BatchedVectorEnv",
    "EnvOptionError",
    "EpisodeOver",
    "InvalidKickAction",
    "UnknownOption",
]

ENV_2D = "kickplan/KickPlan2D-v0"
ENV_MUJOCO = "kickplan/KickPlanMujoco-v0"


def register_envs() -> None:
    """Register both envs with gymnasium; a second call (or a second import) does nothing."""
    _kickplan_gym.register(gymnasium)


register_envs()
