"""The environments' exceptions: kickplan's error root and gymnasium's own classes at once.

A gymnasium user catches ``gymnasium.error.InvalidAction`` or
``gymnasium.error.ResetNeeded`` as with any other env; a kickplan user catches
:class:`kickplan.errors.KickplanError`. Both work because each class derives
from both.
"""

from __future__ import annotations

from gymnasium import error as gym_error

from kickplan.errors import InvalidInput, KickplanError

__all__ = ["EnvOptionError", "UnknownOption", "InvalidKickAction", "EpisodeOver"]


class EnvOptionError(InvalidInput):
    """A constructor or ``reset`` option has an unusable value (a ``ValueError``)."""


class UnknownOption(KickplanError, TypeError):
    """A constructor or ``reset`` option the env does not have (a ``TypeError``, as Python's)."""

    def __init__(
        self, where: str, unknown: list[str] | None = None, valid: list[str] | None = None
    ) -> None:
        # gymnasium.make re-raises a constructor's TypeError as type(e)(message): one argument.
        if unknown is None:
            self.unknown: tuple[str, ...] = ()
            super().__init__(where)
            return
        self.unknown = tuple(unknown)
        super().__init__(
            f"{where}: unknown option(s) {', '.join(map(repr, unknown))}; "
            f"valid options are {', '.join(valid or [])}"
        )


class InvalidKickAction(KickplanError, gym_error.InvalidAction, ValueError):
    """An action outside the env's ``action_space`` (the message says which part)."""


class EpisodeOver(KickplanError, gym_error.ResetNeeded):
    """``step`` called before ``reset`` or after the episode terminated or was truncated."""
