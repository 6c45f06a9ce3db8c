"""The fixed-size observation of the kick envs: layout, encoding and decoding.

One flat ``float64`` vector (float64 so that a policy reading it sees the
simulator's positions exactly: the paper's strategies then reproduce
``kickplan evaluate`` bit for bit). With ``N`` slots for our robots and ``M``
for the opponents (defaults 3 and 4), in order:

=========================  ======  ==============================================
slice                      size    content
=========================  ======  ==============================================
``ball``                   2       ball centre (x, y) in the field frame [m]
``teammates``              2N      our robots (x0, y0, x1, y1, ...) [m]
``opponents``              2M      the opponents (x, y) pairs [m]
``teammate_mask``          N       1 where the slot holds a robot, else 0
``opponent_mask``          M       1 where the slot holds a robot, else 0
``kicker``                 N       one-hot: our robot at the ball, about to kick
``goalkeeper``             M       one-hot: the opponent goalkeeper (all 0: none)
``time``                   1       game time [s]
``kicks``                  1       kicks made so far
=========================  ======  ==============================================

Absent robots (a layout with fewer robots than slots, or a robot that fell in
physics) have mask 0 and position (0, 0). The field frame has its origin at
the centre spot and +x towards the opponent goal.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np
from gymnasium import spaces

from kickplan.envs.errors import EnvOptionError
from kickplan.field import Field
from kickplan.game.simulator import GameState

__all__ = ["ObservationLayout"]


@dataclass(frozen=True)
class ObservationLayout:
    """Where each quantity sits in the observation vector (see the module docstring).

    Attributes:
        teammate_slots: N, the number of our robots the vector can hold.
        opponent_slots: M, the number of opponents it can hold.
    """

    teammate_slots: int = 3
    opponent_slots: int = 4

    def __post_init__(self) -> None:
        for name, least in (("teammate_slots", 1), ("opponent_slots", 0)):
            slots = getattr(self, name)
            if isinstance(slots, bool) or not isinstance(slots, int) or slots < least:
                raise EnvOptionError(name, f"must be an integer >= {least}, got {slots!r}")

    # Offsets, in the order of the table above.
    @property
    def ball(self) -> slice:
        return slice(0, 2)

    @property
    def teammates(self) -> slice:
        return slice(2, 2 + 2 * self.teammate_slots)

    @property
    def opponents(self) -> slice:
        start = self.teammates.stop
        return slice(start, start + 2 * self.opponent_slots)

    @property
    def teammate_mask(self) -> slice:
        start = self.opponents.stop
        return slice(start, start + self.teammate_slots)

    @property
    def opponent_mask(self) -> slice:
        start = self.teammate_mask.stop
        return slice(start, start + self.opponent_slots)

    @property
    def kicker(self) -> slice:
        start = self.opponent_mask.stop
        return slice(start, start + self.teammate_slots)

    @property
    def goalkeeper(self) -> slice:
        start = self.kicker.stop
        return slice(start, start + self.opponent_slots)

    @property
    def time(self) -> int:
        return self.goalkeeper.stop

    @property
    def kicks(self) -> int:
        return self.time + 1

    @property
    def size(self) -> int:
        return self.kicks + 1

    def check_fits(self, teammates: int, opponents: int) -> None:
        """Raise :class:`EnvOptionError` (option ``layout``) unless a layout with this
        many robots fits the slots."""
        if teammates > self.teammate_slots or opponents > self.opponent_slots:
            raise EnvOptionError(
                "layout",
                f"{teammates} team-mates and {opponents} opponents do not fit the "
                f"observation's {self.teammate_slots} and {self.opponent_slots} slots "
                "(raise teammate_slots / opponent_slots)",
            )

    def space(self, field: Field, time_cap: float, max_kicks: int) -> spaces.Box:
        """The observation space: positions within the field and its border strip [m]."""
        hx = field.half_length + field.border_strip
        hy = field.half_width + field.border_strip
        low = np.zeros(self.size)
        high = np.ones(self.size)
        for part in (self.ball, self.teammates, self.opponents):
            low[part][0::2], high[part][0::2] = -hx, hx
            low[part][1::2], high[part][1::2] = -hy, hy
        low[self.time], high[self.time] = 0.0, time_cap
        low[self.kicks], high[self.kicks] = 0.0, float(max_kicks)
        return spaces.Box(low, high, dtype=np.float64)

    def encode(
        self,
        ball: np.ndarray,
        teammates: np.ndarray,
        opponents: np.ndarray,
        kicker: int | None,
        goalkeeper: int | None,
        time_s: float,
        kicks: int,
        teammate_present: np.ndarray | None = None,
        opponent_present: np.ndarray | None = None,
    ) -> np.ndarray:
        """The observation vector (a new array).

        ``teammates`` (n×2) and ``opponents`` (m×2) fill the first slots in order;
        ``*_present`` (boolean per robot, default all) mask robots out in place,
        so a slot keeps naming the same robot through an episode.
        """
        n, m = teammates.shape[0], opponents.shape[0]
        t0, o0, tm, om, k0, g0, ti, size = self._offsets
        if n > self.teammate_slots or m > self.opponent_slots:
            raise ValueError(
                f"{n} team-mates and {m} opponents do not fit {self.teammate_slots} and "
                f"{self.opponent_slots} slots"
            )
        obs = np.zeros(size)
        obs[0] = ball[0]
        obs[1] = ball[1]
        obs[t0 : t0 + 2 * n] = teammates.ravel()
        obs[o0 : o0 + 2 * m] = opponents.ravel()
        if teammate_present is None:
            obs[tm : tm + n] = 1.0
        else:
            obs[tm : tm + n] = teammate_present
            obs[t0 : t0 + 2 * n] *= np.repeat(teammate_present, 2)
        if opponent_present is None:
            obs[om : om + m] = 1.0
        else:
            obs[om : om + m] = opponent_present
            obs[o0 : o0 + 2 * m] *= np.repeat(opponent_present, 2)
        if kicker is not None:
            obs[k0 + kicker] = 1.0
        if goalkeeper is not None:
            obs[g0 + goalkeeper] = 1.0
        obs[ti] = time_s
        obs[ti + 1] = kicks
        return obs

    @cached_property
    def _offsets(self) -> tuple[int, ...]:
        """Start of each part, as plain ints (encode runs once per step)."""
        return (
            self.teammates.start,
            self.opponents.start,
            self.teammate_mask.start,
            self.opponent_mask.start,
            self.kicker.start,
            self.goalkeeper.start,
            self.time,
            self.size,
        )

    def decode(self, obs: np.ndarray) -> GameState:
        """The :class:`~kickplan.game.GameState` an observation shows (absent robots dropped).

        This is what the paper's strategies read; indices (kicker, goalkeeper)
        count present robots only.
        """
        obs = np.asarray(obs, dtype=np.float64)
        if obs.shape != (self.size,):
            raise ValueError(f"expected an observation of shape ({self.size},), got {obs.shape}")
        t_on = obs[self.teammate_mask] > 0.5
        o_on = obs[self.opponent_mask] > 0.5
        mates = obs[self.teammates].reshape(-1, 2)[t_on]
        opps = obs[self.opponents].reshape(-1, 2)[o_on]
        kick_hot = obs[self.kicker] > 0.5
        kicker = int(np.cumsum(t_on)[np.argmax(kick_hot)] - 1) if kick_hot.any() else 0
        gk_hot = obs[self.goalkeeper] > 0.5
        gk_slot = int(np.argmax(gk_hot))
        goalkeeper = int(np.cumsum(o_on)[gk_slot] - 1) if gk_hot.any() and o_on[gk_slot] else None
        mates.setflags(write=False)
        opps.setflags(write=False)
        return GameState(
            ball=(float(obs[0]), float(obs[1])),
            teammates=mates,
            opponents=opps,
            goalkeeper=goalkeeper,
            kicker=kicker,
            time=float(obs[self.time]),
            kicks=int(round(obs[self.kicks])),
        )
