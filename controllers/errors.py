"""Exceptions raised by the controllers, all under :class:`ControllerError`."""

from __future__ import annotations

from kickplan.errors import KickplanError

__all__ = [
    "ControllerError",
    "KickLengthOutOfRange",
    "KickTableError",
    "TargetOffField",
    "WalkPlanningError",
]


class ControllerError(KickplanError):
    """Root of the errors raised on purpose by :mod:`controllers`."""


class WalkPlanningError(ControllerError):
    """placo could not plan footsteps or a CoM trajectory for the requested walk."""


class KickTableError(ControllerError, ValueError):
    """A kick table file is missing, malformed or inconsistent."""


class KickLengthOutOfRange(ControllerError, ValueError):
    """A kick length outside the range the kick table covers.

    Attributes:
        length: the requested rest distance [m].
        shortest, longest: the range the table covers [m].
    """

    def __init__(self, length: float, shortest: float, longest: float) -> None:
        self.length = length
        self.shortest = shortest
        self.longest = longest
        super().__init__(
            f"kick length {length:.3f} m is outside the kick table's range "
            f"[{shortest:.3f}, {longest:.3f}] m"
        )


class TargetOffField(ControllerError, ValueError):
    """A behaviour was sent to a pose outside the field and its border strip.

    Attributes:
        what: which target (``"target"``, ``"kick pose"``, ``"ball"``).
        x, y: the offending position [m] in the field frame.
    """

    def __init__(self, what: str, x: float, y: float, half_length: float, half_width: float):
        self.what, self.x, self.y = what, x, y
        super().__init__(
            f"{what} ({x:.3f}, {y:.3f}) m is off the field: robots may stand within "
            f"|x| <= {half_length:g} m and |y| <= {half_width:g} m (lines plus border strip)"
        )
