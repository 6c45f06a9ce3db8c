"""The kick action: space, checking and decoding into ``(direction_rad, kick_length)``.

Encoding (the same for the 2D and the MuJoCo env):

* one kick length, no trim: ``Box(-π, π, shape=(1,), float64)``, the kick
  direction in the field frame [rad];
* otherwise a ``Dict`` with ``"direction_rad"`` (that Box), ``"length_index"``
  (``Discrete(K)``, an index into the env's ascending ``kick_lengths``; present
  only when K > 1) and ``"length_trim_m"`` (``Box(-cell/2, cell/2, (1,))``,
  present only with ``length_trim=True``): the kick rests at
  ``kick_lengths[length_index] + length_trim_m`` [m].

The trim exists because the planner's kicks are grid offsets: a "4 m" edge is
between 3.95 and 4.05 m long, and ``kickplan evaluate`` executes that edge
length. With ``length_trim=True`` a policy can do the same, which is what makes
the strategies' episodes equal to evaluate's games.

The angle is in radians rather than normalised to [-1, 1] (gymnasium's checker
recommends the latter) so a policy's direction reaches the simulator unchanged.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from gymnasium import spaces

from kickplan.envs.errors import InvalidKickAction

__all__ = ["KickActions"]

_PI = math.pi


@dataclass(frozen=True)
class KickActions:
    """The action encoding of one env configuration.

    Attributes:
        kick_lengths: the kick lengths the action chooses from, ascending [m].
        length_trim: whether the action carries a length trim [m].
        max_trim: the trim's bound, half a grid cell [m].
    """

    kick_lengths: tuple[float, ...]
    length_trim: bool = False
    max_trim: float = 0.05

    @property
    def is_box(self) -> bool:
        return len(self.kick_lengths) == 1 and not self.length_trim

    def space(self) -> spaces.Space[Any]:
        direction = spaces.Box(-_PI, _PI, shape=(1,), dtype=np.float64)
        if self.is_box:
            return direction
        parts: dict[str, spaces.Space[Any]] = {"direction_rad": direction}
        if len(self.kick_lengths) > 1:
            parts["length_index"] = spaces.Discrete(len(self.kick_lengths))
        if self.length_trim:
            parts["length_trim_m"] = spaces.Box(
                -self.max_trim, self.max_trim, shape=(1,), dtype=np.float64
            )
        return spaces.Dict(parts)

    # -- decoding ------------------------------------------------------------------------
    @staticmethod
    def _scalar(value: Any, name: str, bound: float) -> float:
        """The single float of a shape-(1,) array within [-bound, bound]."""
        arr = np.asarray(value)
        if arr.shape != (1,) or arr.dtype.kind not in "fiu":
            raise InvalidKickAction(
                f"action {name!r} must be a numeric array of shape (1,), got {value!r}"
            )
        x = float(arr[0])
        if not (math.isfinite(x) and -bound <= x <= bound):
            raise InvalidKickAction(f"action {name!r} = {x!r} is outside [{-bound:g}, {bound:g}]")
        return x

    def decode(self, action: Any) -> tuple[float, float]:
        """``(direction_rad, kick_length [m])`` of an action; raises :class:`InvalidKickAction`."""
        if self.is_box:
            return self._scalar(action, "direction_rad", _PI), self.kick_lengths[0]
        if not isinstance(action, dict):
            raise InvalidKickAction(
                f"action must be a dict with keys {sorted(self.keys)}, got {type(action).__name__}"
            )
        if set(action) != set(self.keys):
            raise InvalidKickAction(
                f"action keys {sorted(action)} differ from the space's {sorted(self.keys)}"
            )
        direction = self._scalar(action["direction_rad"], "direction_rad", _PI)
        k = 0
        if len(self.kick_lengths) > 1:
            raw = action["length_index"]
            arr = np.asarray(raw)
            if arr.shape != () or arr.dtype.kind not in "iu":
                raise InvalidKickAction(f"action 'length_index' must be an integer, got {raw!r}")
            k = int(arr)
            if not 0 <= k < len(self.kick_lengths):
                raise InvalidKickAction(
                    f"action 'length_index' = {k} is outside 0..{len(self.kick_lengths) - 1}"
                )
        length = self.kick_lengths[k]
        if self.length_trim:
            length += self._scalar(action["length_trim_m"], "length_trim_m", self.max_trim)
        return direction, length

    @property
    def keys(self) -> tuple[str, ...]:
        out = ["direction_rad"]
        if len(self.kick_lengths) > 1:
            out.append("length_index")
        if self.length_trim:
            out.append("length_trim_m")
        return tuple(out)

    # -- encoding ------------------------------------------------------------------------
    def encode(self, direction_rad: float, kick_length: float) -> Any:
        """The action that kicks along ``direction_rad`` as close to ``kick_length`` as it can.

        The direction is wrapped into [-π, π]; the length index is the nearest
        kick length; with a trim, the rest (clipped to ±``max_trim``). This is
        how a ``(GameState) -> (direction, length)`` strategy becomes a policy.
        """
        d = math.remainder(float(direction_rad), 2.0 * _PI)
        d = min(max(d, -_PI), _PI)
        direction = np.array([d])
        if self.is_box:
            return direction
        lengths = self.kick_lengths
        k = min(range(len(lengths)), key=lambda i: abs(lengths[i] - kick_length))
        out: dict[str, Any] = {"direction_rad": direction}
        if len(lengths) > 1:
            out["length_index"] = np.int64(k)
        if self.length_trim:
            # Sterbenz: the difference of two lengths within a factor 2 is exact in
            # floating point, so lengths[k] + trim gives back kick_length exactly.
            trim = min(max(float(kick_length) - lengths[k], -self.max_trim), self.max_trim)
            out["length_trim_m"] = np.array([trim])
        return out

    @classmethod
    def for_lengths(
        cls, kick_lengths: Sequence[float], length_trim: bool, cell: float
    ) -> KickActions:
        return cls(tuple(sorted(float(L) for L in kick_lengths)), bool(length_trim), cell / 2.0)
