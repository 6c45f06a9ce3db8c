"""Driving a :class:`~sim_mujoco.world.World` with controllers.

A controller is any callable ``controller(observation) -> targets`` (positions
[rad] in actuator order), or an object with a ``step(observation)`` method. The
observation is built by ``observe(world, robot_name)``, by default
:func:`controller_observation` (the ``controllers`` package's ``Observation``,
imported only when a run starts); :meth:`World.observe` gives a richer one
with the ball and sensors. The world itself never imports controllers.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any

from sim_mujoco.world import World

__all__ = ["run_controllers", "controller_observation"]


def controller_observation(world: World, name: str):
    """The ``controllers`` package's :class:`~controllers.Observation` of robot ``name``."""
    from controllers import Observation  # imported only where controllers are run

    return Observation.from_free_joint_state(
        world.time, world.robot_qpos(name), world.robot_qvel(name)
    )


def _as_callable(controller: Any) -> Callable[[Any], Any]:
    return (
        controller.step if hasattr(controller, "step") and not callable(controller) else controller
    )


def run_controllers(
    world: World,
    controllers: Mapping[str, Any],
    duration: float,
    control_period: float = 0.02,
    observe: Callable[[World, str], Any] | None = None,
    stop: Callable[[World], bool] | None = None,
) -> float:
    """Run ``controllers`` (robot name -> controller) for ``duration`` [s], one tick per
    ``control_period`` [s].

    Robots without a controller keep their last targets. ``stop(world)``, checked
    after every control tick, ends the run early. Returns the simulated time [s].
    """
    observe = observe or controller_observation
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
