"""Register kickplan's gymnasium ids as soon as gymnasium is imported.

Gymnasium 1.x no longer loads environments from the ``gymnasium.envs`` entry
point, so ``gymnasium.make("kickplan/KickPlan2D-v0")`` in a fresh process would
not find the id unless ``kickplan.envs`` had been imported. A wheel install of
kickplan ships ``kickplan-gymnasium.pth``, which runs :func:`install` at
interpreter start: it puts a one-shot finder in front of ``sys.meta_path`` that,
once gymnasium's own ``__init__`` has run, registers the ids with *string*
entry points. Nothing of kickplan (numba) or mujoco is imported until an env is
made, and a process that never imports gymnasium pays one dictionary lookup
per import. (An editable install has no ``.pth``: import ``kickplan.envs`` or
use the id ``"kickplan.envs:kickplan/KickPlan2D-v0"`` there.)

This module imports only what the interpreter has already loaded at start-up
(no ``typing``, no ``importlib.abc``): the ``.pth`` runs it in every
interpreter of the environment, so it must cost next to nothing.
"""

from __future__ import annotations

import importlib.machinery
import sys

#: gymnasium id -> "module:class" (strings: making the env imports the module).
ENTRY_POINTS = {
    "kickplan/KickPlan2D-v0": "kickplan.envs.kick2d:KickPlan2DEnv",
    "kickplan/KickPlanMujoco-v0": "sim_mujoco.gym_env:KickPlanMujocoEnv",
}


def register(gymnasium) -> None:
    """Register every id not yet in ``gymnasium.registry`` (idempotent)."""
    for env_id, entry_point in ENTRY_POINTS.items():
        if env_id not in gymnasium.registry:
            gymnasium.register(id=env_id, entry_point=entry_point)


class _AfterGymnasiumImport:
    """A ``sys.meta_path`` finder: finds ``gymnasium`` on the path, registers after it loads."""

    def find_spec(self, fullname, path=None, target=None):
        if fullname != "gymnasium":
            return None
        sys.meta_path.remove(self)  # one shot, and no recursion into ourselves
        spec = importlib.machinery.PathFinder.find_spec(fullname, path)
        loader = getattr(spec, "loader", None)
        if spec is None or loader is None or not hasattr(loader, "exec_module"):
            return spec
        run_module = loader.exec_module

        def exec_module(module) -> None:
            run_module(module)
            try:
                register(module)
            except Exception as exc:  # never break `import gymnasium` for its other users
                print(f"kickplan: could not register gymnasium envs: {exc}", file=sys.stderr)

        loader.exec_module = exec_module  # this loader instance serves this one import
        return spec


def install() -> None:
    """Register now if gymnasium is already imported, else right after its import."""
    gymnasium = sys.modules.get("gymnasium")
    if gymnasium is not None and hasattr(gymnasium, "registry"):
        register(gymnasium)
    elif not any(isinstance(f, _AfterGymnasiumImport) for f in sys.meta_path):
        sys.meta_path.insert(0, _AfterGymnasiumImport())
