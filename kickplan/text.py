"""Wording shared by the reports: counts with the right noun form."""

from __future__ import annotations

__all__ = ["count"]


def count(n: int, noun: str, plural: str | None = None) -> str:
    """``n`` and ``noun`` agreeing in number: ``count(1, "kick")`` is "1 kick", ``count(2, "kick")``
    "2 kicks"; ``plural`` for nouns that do not take an "s" (``count(3, "cross", "crosses")``)."""
    return f"{n} {noun if n == 1 else (plural or noun + 's')}"
