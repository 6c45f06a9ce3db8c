"""Vectorised 2D envs: ``gymnasium.vector`` Sync/Async over :class:`KickPlan2DEnv`.

::

    envs = make_vector_env(2, asynchronous=True, layout="random")
    obs, info = envs.reset(seed=0)          # env i plays evaluate's seed 0 + i
    obs, reward, terminated, truncated, info = envs.step(envs.action_space.sample())

The default autoreset mode here is gymnasium's ``SAME_STEP``: an env whose game
ends is reset within that step (the final observation and info are in
``info["final_obs"]`` / ``info["final_info"]``), so every step of every env is
a kick. gymnasium's own default (``NEXT_STEP``) spends one step on the reset.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym

from kickplan.envs.kick2d import KickPlan2DEnv

__all__ = ["make_vector_env"]


def make_vector_env(
    num_envs: int = 2,
    asynchronous: bool = True,
    autoreset_mode: str | gym.vector.AutoresetMode = gym.vector.AutoresetMode.SAME_STEP,
    **options: Any,
) -> gym.vector.VectorEnv:
    """``num_envs`` copies of ``KickPlan2DEnv(**options)``, in worker processes if asynchronous.

    Bad options raise in this process (one env is built to check them) before
    any worker starts.
    """
    KickPlan2DEnv(**options).close()
    fns = [lambda: KickPlan2DEnv(**options) for _ in range(int(num_envs))]
    if asynchronous:
        return gym.vector.AsyncVectorEnv(fns, autoreset_mode=autoreset_mode)
    return gym.vector.SyncVectorEnv(fns, autoreset_mode=autoreset_mode)
