"""Constructor options shared by the 2D and the MuJoCo kick envs: rewards, ball model, lengths."""

from __future__ import annotations

import inspect
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, fields, replace
from pathlib import Path
from typing import Any

from kickplan.ballmodel import BallModel, load_ball_model
from kickplan.envs.errors import EnvOptionError, UnknownOption
from kickplan.game.layouts import LAYOUT_KINDS
from kickplan.params import PlannerParams

__all__ = [
    "RewardConfig",
    "with_ball_model",
    "check_kick_lengths",
    "check_env_options",
    "override",
]

#: Kick lengths the env accepts [m] (``kickplan evaluate``'s range).
KICK_LENGTH_RANGE = (0.2, 9.0)


@dataclass(frozen=True)
class RewardConfig:
    """The reward of one step (one kick).

    ``reward = <outcome reward> - time_cost_per_s * (game seconds the kick took)
    - kick_cost``, where the outcome reward is ``goal`` (+1), ``interception`` (-1),
    ``out`` (-1) or ``timeout`` (0) for the kick that ends the game, and 0 for a
    kick after which we keep the ball. The seconds a kick takes run from the kick
    to the moment the next kicker is at the ball (or the game ends): roll plus walk.

    Attributes:
        goal, interception, out, timeout: outcome rewards.
        time_cost_per_s: cost per second of game time [1/s] (0.005: a 30 s
            attack costs 0.15, so a faster goal is worth more).
        kick_cost: a constant cost per kick.
    """

    goal: float = 1.0
    interception: float = -1.0
    # Out loses the ball as surely as an interception; at 0, kicking it out would be
    # the cheap way for a learner to avoid every interception.
    out: float = -1.0
    timeout: float = 0.0
    time_cost_per_s: float = 0.005
    kick_cost: float = 0.0

    def __post_init__(self) -> None:
        for f in fields(self):
            v = getattr(self, f.name)
            if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v):
                raise EnvOptionError(f"reward.{f.name}", f"must be a finite number, got {v!r}")

    def outcome_reward(self, event: str) -> float:
        """The outcome part for a kick that ended with ``event`` (``rest``: 0).

        The physics env's own ends (``fall``: our robots fell; ``error``: the
        kicker missed the ball three times or a controller gave up) earn ``out``'s
        reward: the ball is lost without an opponent winning it.
        """
        if event == "rest":
            return 0.0
        return {
            "goal": self.goal,
            "interception": self.interception,
            "timeout": self.timeout,
        }.get(event, self.out)

    def kick_reward(self, event: str, seconds: float) -> float:
        """The step's reward for a kick that ended with ``event`` and took ``seconds`` [s]."""
        return self.outcome_reward(event) - self.time_cost_per_s * seconds - self.kick_cost


def with_ball_model(params: PlannerParams, ball_model: Any) -> PlannerParams:
    """``params`` with ``ball_model``: None (keep), ``"constant"``, ``"deceleration"``,
    a :class:`BallModel`, or a ``ball_model.json`` path (as ``kickplan calibrate ball`` writes)."""
    if ball_model is None:
        return params
    if isinstance(ball_model, BallModel):
        return params.with_ball_model(ball_model)
    if ball_model == "constant":
        return params.with_ball_model(BallModel("constant", ball_speed=params.ball_speed))
    if ball_model == "deceleration":
        return params.with_ball_model(
            BallModel("deceleration", deceleration=params.ball_model.deceleration)
        )
    if isinstance(ball_model, str | Path) and Path(ball_model).is_file():
        return params.with_ball_model(load_ball_model(ball_model))
    raise EnvOptionError(
        "ball_model",
        f"{ball_model!r} is neither 'constant', 'deceleration', a BallModel nor an existing file",
    )


def check_env_options(
    env: Any, unknown: Mapping[str, Any], layout: str, render_mode: str | None
) -> None:
    """The constructor checks both kick envs share: no unknown option (the valid
    ones are read off ``type(env).__init__``), a known layout and render mode."""
    if unknown:
        params = inspect.signature(type(env).__init__).parameters
        valid = [p for p in params if p not in ("self", "unknown")]
        raise UnknownOption(type(env).__name__, sorted(unknown), valid)
    if layout not in LAYOUT_KINDS:
        raise EnvOptionError(
            "layout", f"unknown layout {layout!r}; choose {', '.join(LAYOUT_KINDS)}"
        )
    if render_mode is not None and render_mode not in env.metadata["render_modes"]:
        raise EnvOptionError(
            "render_mode", f"unknown render mode {render_mode!r}; choose None or 'rgb_array'"
        )


def check_kick_lengths(kick_lengths: Any) -> tuple[float, ...]:
    """The kick lengths [m], ascending and distinct, each within :data:`KICK_LENGTH_RANGE`."""
    if isinstance(kick_lengths, int | float):
        kick_lengths = (kick_lengths,)
    if not isinstance(kick_lengths, Sequence) or not kick_lengths:
        raise EnvOptionError("kick_lengths", f"give one or more lengths [m], got {kick_lengths!r}")
    lo, hi = KICK_LENGTH_RANGE
    out = []
    for L in kick_lengths:
        if isinstance(L, bool) or not isinstance(L, int | float) or not lo <= L <= hi:
            raise EnvOptionError("kick_lengths", f"{L!r} is not a length in [{lo}, {hi}] m")
        out.append(float(L))
    if len(set(out)) != len(out):
        raise EnvOptionError("kick_lengths", f"lengths repeat: {list(kick_lengths)}")
    return tuple(sorted(out))


def override(value: Any, base: Any, name: str) -> Any:
    """``base`` (a frozen dataclass) overridden by ``value``: an instance, a dict, or None."""
    if value is None:
        return base
    if isinstance(value, type(base)):
        return value
    if isinstance(value, Mapping):
        valid = [f.name for f in fields(base)]
        unknown = sorted(set(value) - set(valid))
        if unknown:
            raise UnknownOption(name, unknown, valid)
        return replace(base, **value)
    raise EnvOptionError(
        name, f"expected a {type(base).__name__} or a dict of its fields, got {value!r}"
    )
