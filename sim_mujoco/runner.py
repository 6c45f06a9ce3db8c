"""Driving a :class:`~sim_mujoco.world.World` with controllers.

A controller is any callable ``controller(observation) -> targets`` (positions
[rad] in actuator order), or an object with a ``step(observation)`` method. The
observation is built by ``observe(world, robot_name)``, by default
:meth:`World.observe`; a controllers package with its own observation
dataclass passes its own ``observe``. Nothing here imports controllers.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any

from sim_mujoco.world import World

__all__ = ["run_controllers"]


def _as_callable(controller: Any) -> Callable[[Any], Any]:
    return controller.step if hasattr(controller, "step") and not callable(controller) else controller


def run_controllers(
    world: World,
    controllers: Mapping[str, Any],
    duration: float,
    control_period: float = 0.02,
    observe: Callable[[World, str], Any] | None = None,
    stop: Callable[[World], bool] | None = None,
) -> float:
    """Run ``controllers`` (robot name -> controller) for ``duration`` [s] at ``control_period`` [s].

    Robots without a controller keep their last targets. ``stop(world)``, checked
    after every control tick, ends the run early. Returns the simulated time [s].
    """
    observe = observe or World.observe
    steps_per_tick = max(1, round(control_period / world.timestep))
    ticks = max(0, round(duration / (steps_per_tick * world.timestep)))
    fns = {name: _as_callable(c) for name, c in controllers.items()}
    start = world.time
    for _ in range(ticks):
        for name, fn in fns.items():
            world.set_targets(name, fn(observe(world, name)))
        world.step(steps_per_tick)
        if stop is not None and stop(world):
            break
    return world.time - start
