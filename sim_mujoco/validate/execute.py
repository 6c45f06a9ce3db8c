"""Playing one game, whatever happens: the unit of work of every backend.

:func:`execute_game` is what a worker process or a Ray task runs. It never
raises for a game's own failure: a scenario that cannot be staged, a model that
goes unstable, a controller error or any bug inside the runner becomes a record
with ``outcome: "error"`` and a ``cause``, so the run goes on. The game's 2D
twin (the same layout through ``kickplan evaluate``'s simulator) is played
here too, so the record puts physics and 2D side by side.
"""

from __future__ import annotations

import importlib
import time
import traceback
from dataclasses import dataclass, field
from typing import Any

from kickplan.timing import Trajectory
from sim_mujoco.validate.config import ValidateConfig
from sim_mujoco.validate.games import GameSpec

__all__ = ["GameOutput", "execute_game", "error_output", "first_reacher", "RUNNER_MODULES"]

#: Runner name -> module with ``play(spec, config) -> GameOutput``.
RUNNER_MODULES = {
    "physics": "sim_mujoco.validate.physics_game",
    "synthetic": "sim_mujoco.validate.synthetic",
}


@dataclass
class GameOutput:
    """What a game gives back to the driver (which writes the files).

    Attributes:
        record: the game's JSON record (SPEC section 6 keys and more); each kick's
            ``trajectory`` key is filled in by the store from ``trajectories``.
        trajectories: kick index -> the ball trajectory after that kick's contact.
        video: the encoded video (mp4 or GIF bytes), if rendered.
        video_ext: ``"mp4"`` or ``"gif"``.
    """

    record: dict[str, Any]
    trajectories: dict[int, Trajectory] = field(default_factory=dict)
    video: bytes | None = None
    video_ext: str = "mp4"


def first_reacher(
    event: str, robot: str | None = None, seconds: float | None = None
) -> dict[str, Any]:
    """A kick's ``first_reacher`` record, as both runners write it.

    ``event`` is ``reach`` (``robot`` got to the ball first), ``goal`` or ``none``
    (the ball went out, or the foot missed it); ``seconds`` [s] from the end of the
    kick's roll (or its contact) to that event, None when nobody reached it.
    """
    team = None if robot is None else ("ours" if robot.startswith("ours") else "theirs")
    return {"event": event, "robot": robot, "team": team, "time": seconds}


def _base_record(spec: GameSpec, config: ValidateConfig) -> dict[str, Any]:
    return {
        "game": spec.game_id,
        "source": spec.source,
        "layout": spec.source if spec.source != "scenario" else None,
        "layout_index": spec.index,
        "kick_length": spec.kick_length,
        "strategy": spec.strategy,
        "seed": spec.seed,
        "origin": spec.origin,
        "scenario": spec.scenario,
        "runner": config.runner,
        "shortcuts": list(config.shortcuts),
    }


def error_output(spec: GameSpec, config: ValidateConfig, cause: str, message: str) -> GameOutput:
    """The record of a game that could not be played to an end."""
    rec = _base_record(spec, config)
    rec.update(
        {
            "outcome": "error",
            "cause": cause,
            "error": message,
            "success": False,
            "time_s": None,
            "kicks": [],
            "possession": None,
            "falls": [],
        }
    )
    return GameOutput(rec)


def _cause_of(exc: BaseException) -> str:
    name = type(exc).__name__
    table = {
        "PhysicsUnstable": "physics_unstable",
        "SceneError": "staging",
        "InvalidScenario": "staging",
        "ModelFileError": "model_file",
        "WalkPlanningError": "controller",
        "KickTableError": "kick_table",
        "KickLengthOutOfRange": "kick_table",
        "ControllerTimeout": "controller_timeout",
        "TargetOffField": "controller_target",
        "RenderUnavailable": "render",
    }
    if name in table:
        return table[name]
    if isinstance(exc, ImportError):
        return "physics_unavailable"
    if isinstance(exc, MemoryError):
        return "memory"
    return "exception"


def execute_game(spec: GameSpec, config: ValidateConfig) -> GameOutput:
    """Play ``spec`` with the configured runner, then its 2D twin; never raises for a game."""
    t0 = time.perf_counter()
    if config.video:
        # MuJoCo reads MUJOCO_GL once, at its first import: choose a headless
        # platform before the runner imports it (a worker process starts bare).
        from sim_mujoco.render import select_gl_backend

        select_gl_backend()
    try:
        name = RUNNER_MODULES.get(config.runner) or config.runner.removeprefix("module:")
        module = importlib.import_module(name)
        out: GameOutput = module.play(spec, config)
    except Exception as exc:  # a game's failure is data, not a crash of the run
        detail = "".join(traceback.format_exception_only(type(exc), exc)).strip()
        out = error_output(spec, config, _cause_of(exc), detail)
    base = _base_record(spec, config)
    out.record = {**base, **out.record}
    out.record["wall_s"] = time.perf_counter() - t0
    try:
        from sim_mujoco.validate.twod import play_2d

        out.record["twod"] = play_2d(spec, config, out.record)
    except Exception as exc:
        out.record["twod"] = {
            "outcome": "error",
            "cause": "exception",
            "error": repr(exc),
            "success": False,  # a key outside tools read on every game
        }
    return out
