"""Kick types: the kicks the team planner may choose from, given as planner input.

The kick-type tables measured in physics (``kickplan calibrate kick --type``)
do not exist yet, so a type is described here by what the search needs: a name
and the distance at which its ball comes to rest. Each type contributes its own
SPEC ring of grid offsets; a plan names the type of every kick.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from kickplan.errors import InvalidInput
from kickplan.scenario import MAX_KICK_LENGTH, MIN_KICK_LENGTH

__all__ = ["KickType", "DEFAULT_KICK_TYPES", "kick_types_from_lengths", "validate_kick_types"]


@dataclass(frozen=True)
class KickType:
    """One kind of kick.

    Attributes:
        name: how plans and reports call it (``"strong"``, ``"short"``, ...).
        length_m: the distance at which the ball comes to rest [m], in [0.2, 9].
    """

    name: str
    length_m: float

    def __post_init__(self) -> None:
        if not isinstance(self.name, str) or not self.name:
            raise InvalidInput("kick_types.name", f"must be a non-empty string, got {self.name!r}")
        length = self.length_m
        if isinstance(length, bool) or not isinstance(length, int | float):
            raise InvalidInput(
                f"kick_types.{self.name}.length_m", f"must be a number, got {length!r}"
            )
        if not (math.isfinite(length) and MIN_KICK_LENGTH <= length <= MAX_KICK_LENGTH):
            raise InvalidInput(
                f"kick_types.{self.name}.length_m",
                f"must lie in [{MIN_KICK_LENGTH}, {MAX_KICK_LENGTH}] m, got {length!r}",
            )
        object.__setattr__(self, "length_m", float(length))


#: The default set: the paper's 4 m kick and a 2 m pass.
DEFAULT_KICK_TYPES: tuple[KickType, ...] = (KickType("strong", 4.0), KickType("short", 2.0))


def kick_types_from_lengths(lengths: Sequence[float]) -> tuple[KickType, ...]:
    """One type per length, named after it (``"4m"``), for callers that think in lengths."""
    return tuple(KickType(f"{float(L):g}m", float(L)) for L in lengths)


def validate_kick_types(kick_types: Sequence[KickType]) -> tuple[KickType, ...]:
    """The types as a tuple; at least one, names unique."""
    types = tuple(kick_types)
    if not types:
        raise InvalidInput("kick_types", "give at least one kick type")
    seen: set[str] = set()
    for k, t in enumerate(types):
        if not isinstance(t, KickType):
            raise InvalidInput(f"kick_types[{k}]", f"must be a KickType, got {t!r}")
        if t.name in seen:
            raise InvalidInput(f"kick_types[{k}]", f"duplicate kick type name {t.name!r}")
        seen.add(t.name)
    return types
