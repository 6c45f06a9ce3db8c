"""Paired comparison of two strategies over the same layouts: the exact McNemar test.

Every strategy of a ``kickplan evaluate`` run plays the same layouts with the
same stream of pass-through draws, so two strategies' outcomes pair up by
layout. Only discordant pairs carry information: ``a_only`` layouts that the
first strategy wins and the second loses, ``b_only`` the reverse. Under the
null hypothesis (equal success rates) each discordant pair is a fair coin, so
the two-sided exact p-value is the binomial tail P(X <= min(a_only, b_only))
doubled, X ~ Bin(a_only + b_only, 1/2) (the exact McNemar test, i.e. a sign
test on the paired outcomes).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

__all__ = ["PairedResult", "mcnemar_exact_p", "paired_outcomes", "paired_markdown"]


def mcnemar_exact_p(a_only: int, b_only: int) -> float:
    """Two-sided exact McNemar p-value from the discordant counts (1.0 with none)."""
    n = a_only + b_only
    if n == 0:
        return 1.0
    k = min(a_only, b_only)
    tail = sum(math.comb(n, i) for i in range(k + 1)) / 2.0**n
    return min(1.0, 2.0 * tail)


@dataclass(frozen=True)
class PairedResult:
    """Strategy ``a`` against ``b`` on one setup's shared layouts.

    Attributes:
        layout, kick_length: the setup ([m] for the length).
        a, b: the strategies.
        pairs: layouts both played.
        a_wins, b_wins: goals of each over those layouts.
        a_only, b_only: discordant layouts (only ``a`` scored / only ``b`` scored).
        p_value: two-sided exact McNemar p-value.
    """

    layout: str
    kick_length: float
    a: str
    b: str
    pairs: int
    a_wins: int
    b_wins: int
    a_only: int
    b_only: int
    p_value: float

    @property
    def difference_points(self) -> float:
        """Success of ``a`` minus that of ``b`` [percentage points]."""
        return 100.0 * (self.a_wins - self.b_wins) / self.pairs if self.pairs else 0.0


def paired_outcomes(
    records: Sequence[dict[str, Any]], layout: str, kick_length: float, a: str, b: str
) -> PairedResult:
    """Pair the games of ``a`` and ``b`` on ``(layout, kick_length)`` by layout index."""
    won: dict[str, dict[int, bool]] = {a: {}, b: {}}
    for r in records:
        if (
            r["layout"] == layout
            and r["kick_length"] == float(kick_length)
            and r["strategy"] in won
        ):
            won[r["strategy"]][int(r["layout_index"])] = bool(r["success"])
    shared = sorted(set(won[a]) & set(won[b]))
    wa = [won[a][k] for k in shared]
    wb = [won[b][k] for k in shared]
    a_only = sum(x and not y for x, y in zip(wa, wb))
    b_only = sum(y and not x for x, y in zip(wa, wb))
    return PairedResult(
        layout,
        float(kick_length),
        a,
        b,
        len(shared),
        sum(wa),
        sum(wb),
        a_only,
        b_only,
        mcnemar_exact_p(a_only, b_only),
    )


def paired_markdown(records: Sequence[dict[str, Any]], cfg: Any, strategy: str) -> str:
    """A markdown table: ``strategy`` against every other strategy of ``cfg``, per setup."""
    lines = [
        f"# `{strategy}` against the other strategies, paired by layout",
        "",
        "Exact McNemar test (two-sided) on the paired outcomes of the same layouts and "
        f"draws: `{strategy} only` / `other only` count the layouts only one of the two won.",
        "",
        f"| layout | kick | other | pairs | {strategy} | other | difference, points "
        f"| {strategy} only | other only | p |",
        "|---|---:|---|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for kind in cfg.layouts:
        for L in cfg.kick_lengths:
            for other in cfg.strategies:
                if other == strategy:
                    continue
                r = paired_outcomes(records, kind, L, strategy, other)
                if not r.pairs:
                    continue
                lines.append(
                    f"| {kind} | {L:g} m | {other} | {r.pairs} | {r.a_wins} | {r.b_wins} "
                    f"| {r.difference_points:+.0f} | {r.a_only} | {r.b_only} | {r.p_value:.2g} |"
                )
    return "\n".join(lines) + "\n"
