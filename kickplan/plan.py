"""Plans: the planner's output values (SPEC section 4)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

__all__ = ["Kick", "Plan"]

Point = tuple[float, float]


@dataclass(frozen=True)
class Kick:
    """One kick of a plan, in the field frame.

    Attributes:
        from_xy: the source cell centre [m].
        to_xy: the target cell centre [m]; for a goal edge, the off-field ring cell centre.
        length: segment length ℓ [m] (close to, not exactly, the nominal kick length).
        kick_length: the nominal kick length of the ring this offset belongs to [m].
        time: this edge's cost [s] (approach included on the first kick).
        first: whether this is the first kick (the one the kicker executes now).
        intersects: whether the travelled part of the segment comes within the
            opponent radius of an opponent (only the first kick is penalised for it).
        goal: whether this kick crosses the opponent goal line (always the last one).
        travelled: distance the ball covers [m]: ℓ, or up to the goal line for a goal edge.
    """

    from_xy: Point
    to_xy: Point
    length: float
    kick_length: float
    time: float
    first: bool
    intersects: bool
    goal: bool
    travelled: float

    @property
    def direction_rad(self) -> float:
        """Kick direction in the field frame [rad], atan2 of the segment."""
        return math.atan2(self.to_xy[1] - self.from_xy[1], self.to_xy[0] - self.from_xy[0])

    def to_dict(self) -> dict[str, Any]:
        """SPEC section 4 form (plus ``kick_length`` and ``direction_rad``)."""
        return {
            "from": [self.from_xy[0], self.from_xy[1]],
            "to": [self.to_xy[0], self.to_xy[1]],
            "length": self.length,
            "time": self.time,
            "first": self.first,
            "intersects": self.intersects,
            "goal": self.goal,
            "kick_length": self.kick_length,
            "direction_rad": self.direction_rad,
        }


@dataclass(frozen=True)
class Plan:
    """The result of one search.

    Attributes:
        status: ``"ok"`` or ``"no_path"``.
        cost: sum of the kicks' times [s] (inf when there is no path).
        kicks: the kick sequence, first kick first.
        expanded: number of states expanded by the search.
        plan_ms: wall time of the search alone [ms].
        kicker: index into the teammates of the robot that kicks first (closest to the ball cell).
        heuristic: the heuristic used (``paper``, ``admissible`` or ``zero``).
    """

    status: str
    cost: float
    kicks: tuple[Kick, ...]
    expanded: int
    plan_ms: float
    kicker: int
    heuristic: str

    @property
    def ok(self) -> bool:
        return self.status == "ok"

    @property
    def first_kick(self) -> Kick | None:
        return self.kicks[0] if self.kicks else None

    @property
    def first_kick_direction_rad(self) -> float | None:
        """Direction of the first kick in the field frame [rad], None without a path."""
        return self.kicks[0].direction_rad if self.kicks else None

    def to_dict(self) -> dict[str, Any]:
        """The SPEC section 4 JSON object (extra keys: ``kicker``, ``heuristic``)."""
        return {
            "status": self.status,
            "cost": self.cost if self.ok else None,
            "kicks": [k.to_dict() for k in self.kicks],
            "expanded": self.expanded,
            "plan_ms": self.plan_ms,
            "kicker": self.kicker,
            "heuristic": self.heuristic,
        }
