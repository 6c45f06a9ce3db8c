"""Options and helpers shared by several subcommands."""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

from kickplan.ballmodel import BallModel, load_ball_model
from kickplan.errors import InvalidInput
from kickplan.params import PlannerParams
from kickplan.walkmodel import load_walk_model

__all__ = [
    "add_ball_model_option",
    "resolve_ball_model",
    "add_walk_model_option",
    "resolve_walk_model",
    "stderr_is_tty",
    "make_out_folder",
    "write_into",
    "usable_cpus",
    "MAX_GAMES",
    "MAX_WORKERS",
]

#: Most layouts of each kind one ``evaluate`` or ``validate`` run takes: 16 setups of
#: 100,000 layouts already hold 1.6 million games in memory; beyond that a typo (an
#: extra zero or three) would fill the memory instead of answering.
MAX_GAMES = 100_000
#: Most workers of a run: one per core is what pays; thousands would fork-bomb.
MAX_WORKERS = 256


def add_ball_model_option(parser: argparse.ArgumentParser) -> None:
    """``--ball-model constant|deceleration|FILE`` (FILE as ``kickplan calibrate ball`` writes)."""
    parser.add_argument(
        "--ball-model",
        metavar="MODEL",
        default=None,
        type=_ball_model_choice,
        help=(
            "ball model for the planner: 'constant' (the paper's constant speed), "
            "'deceleration' (params.deceleration, default 0.5 m/s^2), or a ball_model.json "
            "written by `kickplan calibrate ball` (default: the scenario's params)"
        ),
    )


def _ball_model_choice(text: str) -> str:
    """``--ball-model``'s value, checked while parsing (the file is read later)."""
    if text in ("constant", "deceleration"):
        return text
    if Path(text).is_dir():
        raise argparse.ArgumentTypeError(f"{text} is a folder, expected a ball_model.json file")
    if not Path(text).exists():
        raise argparse.ArgumentTypeError(
            f"{text!r} is neither 'constant', 'deceleration' nor an existing file"
        )
    return text


def resolve_ball_model(value: str | None, params: PlannerParams) -> PlannerParams:
    """Apply ``--ball-model`` to ``params`` (None keeps them)."""
    if value is None:
        return params
    if value == "constant":
        return params.with_ball_model(BallModel("constant", ball_speed=params.ball_speed))
    if value == "deceleration":
        decel = params.ball_model.deceleration
        return params.with_ball_model(BallModel("deceleration", deceleration=decel))
    if not Path(value).exists():
        raise InvalidInput(
            "--ball-model", f"{value!r} is neither 'constant', 'deceleration' nor an existing file"
        )
    return params.with_ball_model(load_ball_model(value))


def add_walk_model_option(parser: argparse.ArgumentParser) -> None:
    """``--walk-model calibrated|FILE`` (FILE as ``kickplan calibrate walk`` writes)."""
    parser.add_argument(
        "--walk-model",
        metavar="MODEL",
        default=None,
        type=_walk_model_choice,
        help=(
            "approach-time model for the planner: 'calibrated' (the one shipped in "
            "kickplan/data/walk_model.json, measured by `kickplan calibrate walk`) or a "
            "walk_model.json that command wrote (overhead + distance / speed + turn to "
            "face the kick; docs/formats.md). The paper planner prices the first kick's "
            "approach with it; the team planner (--planner team, strategy team) adds its "
            "set-up (all but d / speed) to our kicker's straight walk on every kick, "
            "opponents keep their bare walk. By default none: the paper's straight line "
            "at robot_speed (0.25 m/s)"
        ),
    )


def _walk_model_choice(text: str) -> str:
    """``--walk-model``'s value, checked while parsing (the file is read later)."""
    if text == "calibrated":
        return text
    if Path(text).is_dir():
        raise argparse.ArgumentTypeError(f"{text} is a folder, expected a walk_model.json file")
    if not Path(text).exists():
        raise argparse.ArgumentTypeError(f"{text!r} is not an existing file")
    return text


def resolve_walk_model(value: str | None, params: PlannerParams) -> PlannerParams:
    """Apply ``--walk-model`` to ``params`` (None keeps them)."""
    if value is None:
        return params
    if value == "calibrated":
        from kickplan.data import CALIBRATED_WALK_MODEL, data_path

        return params.with_walk_model(load_walk_model(data_path(CALIBRATED_WALK_MODEL)))
    return params.with_walk_model(load_walk_model(value))


def make_out_folder(folder: Path) -> Path:
    """Create ``--out``'s folder (and its parents); a failure is one ``--out`` error line."""
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise InvalidInput("--out", f"cannot write to {folder}: {exc.strerror}") from None
    return folder


def write_into(folder: Path, name: str, text: str) -> Path:
    """Write ``text`` to ``folder/name`` (creating ``folder``); returns the file's path."""
    path = make_out_folder(folder) / name
    try:
        path.write_text(text)
    except OSError as exc:
        raise InvalidInput("--out", f"cannot write to {folder}: {exc.strerror}") from None
    return path


def stderr_is_tty() -> bool:
    """Progress bars only on a terminal."""
    return sys.stderr.isatty()


def usable_cpus() -> int:
    """The CPUs this process may run on (its affinity mask, which a container or
    ``taskset`` narrows; ``os.cpu_count`` would count the whole machine)."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # macOS and Windows have no affinity call
        return max(1, os.cpu_count() or 1)
