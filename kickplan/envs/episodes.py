"""Which game an episode plays: ``kickplan evaluate``'s run seed and layout index.

After ``reset(seed=s)`` the episodes are the run's games 0, 1, 2, ...; a reset
without a seed moves on to the next game (the first draws the run seed from
the env's ``np_random``); ``layout_index`` jumps to a game of the run.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from kickplan.envs.errors import EnvOptionError, UnknownOption

__all__ = ["EpisodeCursor", "RESET_OPTIONS", "check_reset_options"]

#: The reset options both kick envs take.
RESET_OPTIONS = ("layout_index", "layout")


def check_reset_options(options: dict[str, Any] | None) -> dict[str, Any]:
    """A copy of ``options``; unknown keys raise :class:`UnknownOption`."""
    opts = dict(options or {})
    unknown = sorted(set(opts) - set(RESET_OPTIONS))
    if unknown:
        raise UnknownOption("reset", unknown, list(RESET_OPTIONS))
    return opts


class EpisodeCursor:
    """The run seed and the next layout index of an env (see the module docstring)."""

    def __init__(self) -> None:
        self.run_seed: int | None = None
        self.next_index = 0

    def start(self, seed: int | None, np_random: np.random.Generator, layout_index: Any) -> None:
        """Apply ``reset``'s seed and ``layout_index`` option (None: not given)."""
        if seed is not None:
            self.run_seed, self.next_index = int(seed), 0
        elif self.run_seed is None:
            self.run_seed, self.next_index = int(np_random.integers(2**31)), 0
        if layout_index is not None:
            k = layout_index
            if isinstance(k, bool) or not isinstance(k, int | np.integer) or k < 0:
                raise EnvOptionError("layout_index", f"must be an integer >= 0, got {k!r}")
            self.next_index = int(k)

    def take(self) -> int:
        """The index of the game to play now; the next call gives the one after."""
        k = self.next_index
        self.next_index += 1
        return k

    @property
    def seed(self) -> int:
        assert self.run_seed is not None, "start() comes first"
        return self.run_seed
