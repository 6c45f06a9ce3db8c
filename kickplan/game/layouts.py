"""Starting layouts of the paper's experiment (SPEC section 5), reproducible from a seed.

Layout ``k`` of a kind depends only on ``(seed, kind, k)``, never on how many
layouts are drawn, so the physics validation can replay any of them.

Conventions: our robots face +x (heading 0), the opponents face -x (heading π);
the opponent goalkeeper is the last opponent, standing in the middle of its goal
on its line (``GameConfig.goalkeeper_x``).

``random``: our 3 robots and the 3 field opponents uniform on the field; the ball
``ball_offset`` from our first robot in a uniform direction (redrawn until it
lies in the field).

``attack``: our first robot near the front of our penalty area,
x ∈ [-3.5, -2.5], |y| ≤ 1.5, facing the opponent goal with the ball
``ball_offset`` in front of it; our other two in the middle of the field waiting
for a pass, |x| ≤ 0.5, one at y ∈ [0.5, 2.5] and one at y ∈ [-2.5, -0.5].
Opponents: one in our penalty area (x ∈ [-4.5, -2.5], |y| ≤ 2.5), one in the
middle of the field (x ∈ [-0.5, 1.0], |y| ≤ 1.0), one uniform on the field.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from kickplan.field import DEFAULT_FIELD, Field
from kickplan.game.config import GameError
from kickplan.params import PlannerParams
from kickplan.scenario import Scenario

__all__ = ["Layout", "LAYOUT_KINDS", "make_layout", "make_layouts", "layout_rng", "seeded_rng"]

#: Layout kinds and the stream number each seeds its generator with.
LAYOUT_KINDS: dict[str, int] = {"random": 1, "attack": 2}

Point = tuple[float, float]


@dataclass(frozen=True)
class Layout:
    """A starting position in the field frame.

    Attributes:
        kind: ``"random"`` or ``"attack"``.
        index: its number within the run's layouts of that kind.
        ball: ball position [m].
        teammates: our robots [m]; the first one has the ball.
        opponents: the opponents [m]; the goalkeeper is ``opponents[goalkeeper]``.
        goalkeeper: index of the opponent goalkeeper in ``opponents``.
        teammate_headings, opponent_headings: headings [rad].
    """

    kind: str
    index: int
    ball: Point
    teammates: tuple[Point, ...]
    opponents: tuple[Point, ...]
    goalkeeper: int
    teammate_headings: tuple[float, ...]
    opponent_headings: tuple[float, ...]

    def to_scenario(
        self, kick_lengths: Sequence[float] = (4.0,), params: PlannerParams | None = None
    ) -> Scenario:
        """The SPEC section 4 scenario of this layout (``opponent_goalkeeper`` set)."""
        return Scenario(
            ball=self.ball,
            teammates=self.teammates,
            opponents=self.opponents,
            kick_lengths=tuple(kick_lengths),
            params=params or PlannerParams(),
            teammate_headings=self.teammate_headings,
            opponent_headings=self.opponent_headings,
            opponent_goalkeeper=self.goalkeeper,
        )

    def to_dict(self, kick_lengths: Sequence[float] = (4.0,)) -> dict:
        """Scenario dict (SPEC section 4) plus ``layout`` and ``layout_index``."""
        d = self.to_scenario(kick_lengths).to_dict()
        d.pop("params")
        return {"layout": self.kind, "layout_index": self.index, **d}


def seeded_rng(words: Sequence[int]) -> np.random.Generator:
    """``np.random.default_rng(list(words))``, faster when every word fits 32 bits.

    SeedSequence splits each int into 32-bit words; for ints below 2**32 that is
    the int itself, so a uint32 array is the same entropy without the per-call
    coercion of a Python list (a third of the cost; the env resets per game).
    """
    ints = [int(w) for w in words]
    if all(0 <= w < 2**32 for w in ints):
        return np.random.default_rng(np.array(ints, dtype=np.uint32))
    return np.random.default_rng(ints)


def layout_rng(seed: int, kind: str, index: int) -> np.random.Generator:
    """The generator layout ``index`` of ``kind`` is drawn from."""
    return seeded_rng((seed, LAYOUT_KINDS[kind], index))


def _uniform(rng: np.random.Generator, x0: float, x1: float, y0: float, y1: float) -> Point:
    """A uniform point of [x0, x1] × [y0, y1].

    The same numbers as ``rng.uniform((x0, y0), (x1, y1))`` (numpy computes
    ``low + (high - low) * random()``), without its argument checks, which cost
    most of a layout's time and matter to the gymnasium env's resets.
    """
    if x1 < x0 or y1 < y0:
        raise GameError("field", f"empty region [{x0}, {x1}] x [{y0}, {y1}] for a layout")
    u, v = rng.random(2)
    return (x0 + (x1 - x0) * float(u), y0 + (y1 - y0) * float(v))


def _ball_near(rng: np.random.Generator, robot: Point, offset: float, f: Field) -> Point:
    for _ in range(1000):
        a = -math.pi + 2.0 * math.pi * rng.random()  # rng.uniform(-pi, pi)'s number, faster
        b = (robot[0] + offset * math.cos(a), robot[1] + offset * math.sin(a))
        if f.contains(*b):
            return b
    raise GameError("ball_offset", f"{offset} m leaves no room for the ball in the field")


def make_layout(
    kind: str,
    index: int,
    seed: int = 0,
    ball_offset: float = 0.2,
    field: Field = DEFAULT_FIELD,
    goalkeeper_depth: float = 0.2,
) -> Layout:
    """Layout ``index`` of ``kind`` for ``seed`` (see the module docstring)."""
    if kind not in LAYOUT_KINDS:
        raise GameError("layout", f"unknown layout {kind!r}; choose {', '.join(LAYOUT_KINDS)}")
    if not (math.isfinite(ball_offset) and ball_offset >= 0):
        raise GameError("ball_offset", f"must be >= 0, got {ball_offset!r}")
    rng = layout_rng(seed, kind, index)
    hx, hy = field.half_length, field.half_width
    pa_x = -hx + field.penalty_area_length
    pa_y = field.penalty_area_width / 2
    keeper = (hx - goalkeeper_depth, 0.0)
    if kind == "random":
        mates = tuple(_uniform(rng, -hx, hx, -hy, hy) for _ in range(3))
        opps = tuple(_uniform(rng, -hx, hx, -hy, hy) for _ in range(3))
        ball = _ball_near(rng, mates[0], ball_offset, field)
    else:
        carrier = _uniform(rng, pa_x - 1.0, pa_x, -1.5, 1.5)
        mates = (
            carrier,
            _uniform(rng, -0.5, 0.5, 0.5, min(2.5, hy)),
            _uniform(rng, -0.5, 0.5, -min(2.5, hy), -0.5),
        )
        opps = (
            _uniform(rng, -hx, pa_x, -pa_y, pa_y),
            _uniform(rng, -0.5, 1.0, -1.0, 1.0),
            _uniform(rng, -hx, hx, -hy, hy),
        )
        ball = (min(carrier[0] + ball_offset, hx), carrier[1])
    opponents = (*opps, keeper)
    return Layout(
        kind=kind,
        index=int(index),
        ball=ball,
        teammates=mates,
        opponents=opponents,
        goalkeeper=len(opponents) - 1,
        teammate_headings=tuple(0.0 for _ in mates),
        opponent_headings=tuple(math.pi for _ in opponents),
    )


def make_layouts(
    kind: str,
    count: int,
    seed: int = 0,
    ball_offset: float = 0.2,
    field: Field = DEFAULT_FIELD,
    goalkeeper_depth: float = 0.2,
) -> list[Layout]:
    """Layouts ``0 .. count-1`` of ``kind``."""
    return [make_layout(kind, k, seed, ball_offset, field, goalkeeper_depth) for k in range(count)]
