"""The 2D game's rules and their defaults (SPEC section 5), as one frozen dataclass."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from kickplan.errors import InvalidInput
from kickplan.field import DEFAULT_FIELD, Field
from kickplan.params import PlannerParams

__all__ = ["GameConfig", "GameError"]


class GameError(InvalidInput):
    """A game setting, layout or strategy choice is unusable."""


@dataclass(frozen=True)
class GameConfig:
    """Rules of the paper's 2D game; every default is SPEC section 5's.

    Attributes:
        params: planner parameters; the simulator takes from them the robot speed
            [m/s] (both teams), the opponent zone radius [m] and the ball model.
        field: field geometry [m].
        reach: a robot "reaches" (controls) the ball within this distance [m].
        pass_through_probability: chance that a kick crossing an opponent's zone
            gets through it (one draw per zone crossed).
        time_cap: a game still running after this time ends as ``timeout`` [s].
        ball_radius: the ball is out once its centre is more than this beyond a
            touch or goal line (it has wholly crossed it) [m].
        post_margin: the ball scores when its centre crosses the goal line with
            |y| <= goal_half_width - post_margin ("between the posts": 0 by
            default; the ball's radius, 0.1, counts a ball grazing a post as a miss) [m].
        goalkeeper_depth: the goalkeeper's line is this far in front of the goal
            line; it moves along it between the posts at robot speed [m].
        kick_direction_noise: std of a Gaussian error on the kick direction [rad]
            (0: kicks execute exactly as planned).
        kick_length_noise: relative std of a Gaussian error on the kick length
            (0: exact).
        teammates_follow: whether our robots other than the next kicker walk towards
            the ball like everyone else (the issue's rule); False keeps them where
            they stand, for experiments.
        possession_dt: sampling step used to integrate possession while the ball
            rolls [s].
    """

    params: PlannerParams = field(default_factory=PlannerParams)
    field: Field = DEFAULT_FIELD
    reach: float = 0.20
    pass_through_probability: float = 0.5
    time_cap: float = 120.0
    ball_radius: float = 0.10
    post_margin: float = 0.0
    goalkeeper_depth: float = 0.20
    kick_direction_noise: float = 0.0
    kick_length_noise: float = 0.0
    teammates_follow: bool = True
    possession_dt: float = 0.02

    def __post_init__(self) -> None:
        for name in ("reach", "time_cap", "possession_dt"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0):
                raise GameError(f"game.{name}", f"must be > 0, got {value!r}")
        for name in (
            "ball_radius",
            "post_margin",
            "goalkeeper_depth",
            "kick_direction_noise",
            "kick_length_noise",
        ):
            value = getattr(self, name)
            if not (math.isfinite(value) and value >= 0):
                raise GameError(f"game.{name}", f"must be >= 0, got {value!r}")
        if not 0.0 <= self.pass_through_probability <= 1.0:
            raise GameError(
                "game.pass_through_probability",
                f"must lie in [0, 1], got {self.pass_through_probability!r}",
            )
        if self.post_margin >= self.field.goal_half_width:
            raise GameError("game.post_margin", "leaves no goal mouth between the posts")

    @property
    def robot_speed(self) -> float:
        """Walking speed of every robot [m/s]."""
        return self.params.robot_speed

    @property
    def opponent_radius(self) -> float:
        """Radius of an opponent's zone [m]."""
        return self.params.opponent_radius

    @property
    def goal_x(self) -> float:
        """x of the opponent goal line [m]."""
        return self.field.half_length

    @property
    def goal_half_y(self) -> float:
        """|y| bound at the goal line within which the ball scores [m]."""
        return self.field.goal_half_width - self.post_margin

    @property
    def goalkeeper_x(self) -> float:
        """x of the line the opponent goalkeeper keeps to [m]."""
        return self.field.half_length - self.goalkeeper_depth
