"""Counts in words for the command line and the reports: "1 kick", "2 kicks"."""

from __future__ import annotations

__all__ = ["counted"]


def counted(count: int, noun: str, plural: str | None = None) -> str:
    """``count`` followed by ``noun``, in the plural unless ``count`` is 1.

    ``plural`` is for nouns that do not take an "s" (``counted(2, "index", "indices")``).
    """
    return f"{count} {noun if count == 1 else (plural or noun + 's')}"
