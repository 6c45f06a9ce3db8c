"""The RoboCup KidSize field in the field frame (SPEC section 1).

Origin at the centre spot, +x towards the opponent goal, +y to the left looking
along +x. All lengths in metres.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from kickplan.errors import InvalidInput

__all__ = ["Field", "DEFAULT_FIELD"]


@dataclass(frozen=True)
class Field:
    """Field geometry [m]; defaults are the RoboCup Humanoid KidSize dimensions."""

    length: float = 9.0
    width: float = 6.0
    goal_width: float = 2.6  # between the inner edges of the posts
    goal_depth: float = 0.6
    goal_height: float = 1.2
    goal_area_length: float = 1.0
    goal_area_width: float = 3.0
    penalty_area_length: float = 2.0
    penalty_area_width: float = 5.0
    penalty_mark_distance: float = 1.5  # from the goal line
    centre_circle_diameter: float = 1.5
    border_strip: float = 1.0  # turf beyond the lines, where robots may stand
    line_width: float = 0.05

    def __post_init__(self) -> None:
        for name in (
            "length",
            "width",
            "goal_width",
            "goal_depth",
            "goal_height",
            "centre_circle_diameter",
        ):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0):
                raise InvalidInput(
                    f"field.{name}", f"must be a positive finite length, got {value!r}"
                )
        if self.border_strip < 0 or not math.isfinite(self.border_strip):
            raise InvalidInput("field.border_strip", f"must be >= 0, got {self.border_strip!r}")
        if self.goal_width >= self.width:
            raise InvalidInput("field.goal_width", "must be smaller than the field width")

    @property
    def half_length(self) -> float:
        """x of the opponent goal line [m]."""
        return self.length / 2.0

    @property
    def half_width(self) -> float:
        """y of the left touch line [m]."""
        return self.width / 2.0

    @property
    def goal_half_width(self) -> float:
        """|y| of the inner edge of a goal post [m]."""
        return self.goal_width / 2.0

    def contains(self, x: float, y: float, margin: float = 0.0) -> bool:
        """True if (x, y) lies within the field lines grown by ``margin`` [m]."""
        return abs(x) <= self.half_length + margin and abs(y) <= self.half_width + margin

    def in_opponent_goal(self, x: float, y: float) -> bool:
        """True if (x, y) is inside the opponent goal (behind its line, between the posts)."""
        return (
            self.half_length < x <= self.half_length + self.goal_depth
            and abs(y) <= self.goal_half_width
        )

    def in_own_goal(self, x: float, y: float) -> bool:
        """True if (x, y) is inside our goal (x < -half_length, between the posts)."""
        return (
            -self.half_length - self.goal_depth <= x < -self.half_length
            and abs(y) <= self.goal_half_width
        )


DEFAULT_FIELD = Field()
