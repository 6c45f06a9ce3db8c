"""Kick rings: the grid offsets a kick of a given length reaches (SPEC section 2)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from kickplan.scenario import validate_kick_lengths

__all__ = ["Ring", "ring_offsets", "kick_rings"]


@lru_cache(maxsize=64)
def ring_offsets(kick_length: float, cell: float = 0.1) -> tuple[tuple[int, int], ...]:
    """All (di, dj) with (R - 0.5)² <= di² + dj² < (R + 0.5)², R = round(L / cell, 6).

    Ordered by angle (atan2(dj, di) from -π), then by radius, so the search
    expands them in a fixed order. 264 offsets for 4 m, 112 for 2 m.
    """
    radius = round(kick_length / cell, 6)
    lo2 = (radius - 0.5) ** 2
    hi2 = (radius + 0.5) ** 2
    reach = math.ceil(radius + 0.5)
    out = []
    for di in range(-reach, reach + 1):
        for dj in range(-reach, reach + 1):
            d2 = di * di + dj * dj
            if lo2 <= d2 < hi2:
                out.append((di, dj))
    out.sort(key=lambda o: (math.atan2(o[1], o[0]), o[0] * o[0] + o[1] * o[1]))
    return tuple(out)


@dataclass(frozen=True)
class Ring:
    """The union of the rings of several kick lengths, as arrays for the search.

    Attributes:
        di, dj: cell offsets (int64).
        length: segment length ℓ = cell·sqrt(di² + dj²) of each offset [m].
        kick_length: the nominal kick length each offset belongs to [m].
    """

    di: np.ndarray
    dj: np.ndarray
    length: np.ndarray
    kick_length: np.ndarray

    def __len__(self) -> int:
        return len(self.di)

    @property
    def longest(self) -> float:
        """ℓ_max [m], used by the deceleration models' heuristic speed."""
        return float(self.length.max())


@lru_cache(maxsize=64)
def kick_rings(kick_lengths: tuple[float, ...], cell: float = 0.1) -> Ring:
    """Union of the rings of ``kick_lengths``; an offset in two rings keeps the shorter kick."""
    lengths = validate_kick_lengths(list(kick_lengths))
    seen: dict[tuple[int, int], float] = {}
    for kl in lengths:  # ascending: the first ring to claim an offset keeps it
        for off in ring_offsets(kl, cell):
            seen.setdefault(off, kl)
    offs = sorted(seen, key=lambda o: (math.atan2(o[1], o[0]), o[0] * o[0] + o[1] * o[1]))
    di = np.array([o[0] for o in offs], dtype=np.int64)
    dj = np.array([o[1] for o in offs], dtype=np.int64)
    length = np.array([cell * math.sqrt(o[0] * o[0] + o[1] * o[1]) for o in offs])
    kick = np.array([seen[o] for o in offs])
    for a in (di, dj, length, kick):
        a.setflags(write=False)
    return Ring(di=di, dj=dj, length=length, kick_length=kick)
