"""Exceptions raised by the controllers, all under :class:`ControllerError`."""

from __future__ import annotations

from kickplan.errors import KickplanError

__all__ = ["ControllerError", "KickLengthOutOfRange", "KickTableError", "WalkPlanningError"]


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
