"""Scenarios: the planner's input as SPEC section 4 defines it, validated.

A scenario is a plain JSON object::

    {"ball": [x, y], "teammates": [[x, y], ...], "opponents": [[x, y], ...],
     "kick_lengths": [4.0], "params": {...},
     "teammate_headings": [...], "opponent_headings": [...], "opponent_goalkeeper": 3}

Every error names the offending field (``teammates[1]``, ``params.ball_speed``).
"""

from __future__ import annotations

import difflib
import json
import math
import numbers
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from kickplan.errors import InvalidInput, InvalidScenario
from kickplan.field import DEFAULT_FIELD, Field
from kickplan.params import PlannerParams

__all__ = [
    "Scenario",
    "load_scenario",
    "parse_scenario",
    "validate_kick_lengths",
    "validate_positions",
    "MIN_KICK_LENGTH",
    "MAX_KICK_LENGTH",
]

MIN_KICK_LENGTH = 0.2  # [m] SPEC section 4
MAX_KICK_LENGTH = 9.0  # [m]

_REQUIRED = ("ball", "teammates", "opponents", "kick_lengths")
_OPTIONAL = ("params", "teammate_headings", "opponent_headings", "opponent_goalkeeper")

Point = tuple[float, float]


def _is_number(v: Any) -> bool:
    # numbers.Real covers numpy scalars too, so behaviour code may pass arrays.
    return isinstance(v, numbers.Real) and not isinstance(v, bool | np.bool_)


def _point(value: Any, name: str) -> Point:
    # Fast path for the common [x, y] of plain floats: a batch validates
    # thousands of points, so the general checks below run only when needed.
    if (type(value) is list or type(value) is tuple) and len(value) == 2:
        x, y = value
        tx, ty = type(x), type(y)
        if (tx is float or tx is int) and (ty is float or ty is int):
            fx, fy = float(x), float(y)
            if math.isfinite(fx) and math.isfinite(fy):
                return (fx, fy)
    if (
        not isinstance(value, list | tuple | np.ndarray)
        or len(value) != 2
        or not all(_is_number(v) for v in value)
    ):
        raise InvalidScenario(name, f"must be a pair of numbers [x, y], got {value!r}")
    x, y = float(value[0]), float(value[1])
    if not (math.isfinite(x) and math.isfinite(y)):
        raise InvalidScenario(name, f"coordinates must be finite, got {value!r}")
    return (x, y)


def _points(value: Any, name: str) -> tuple[Point, ...]:
    if not isinstance(value, list | tuple | np.ndarray):
        raise InvalidScenario(name, "must be a list of [x, y] pairs")
    return tuple(_point(p, f"{name}[{k}]") for k, p in enumerate(value))


def validate_positions(
    ball: Any, teammates: Any, opponents: Any, field: Field, cell: float
) -> tuple[Point, tuple[Point, ...], tuple[Point, ...]]:
    """Check SPEC section 2's valid positions; returns the points as float pairs.

    The ball may be at most one cell outside the field (it clamps to the border
    cell); robots must stand within the field and its border strip.
    """
    bx, by = _point(ball, "ball")
    if not field.contains(bx, by, margin=cell):
        raise InvalidScenario(
            "ball",
            f"({bx}, {by}) is more than one cell ({cell} m) outside the "
            f"{field.length} x {field.width} m field",
        )
    mates = _points(teammates, "teammates")
    if not mates:
        raise InvalidScenario("teammates", "at least one of our robots is needed to kick")
    opps = _points(opponents, "opponents")
    for name, pts in (("teammates", mates), ("opponents", opps)):
        for k, (x, y) in enumerate(pts):
            if not field.contains(x, y, margin=field.border_strip):
                raise InvalidScenario(
                    f"{name}[{k}]",
                    f"({x}, {y}) is outside the field and its {field.border_strip} m border strip",
                )
    return (bx, by), mates, opps


def validate_kick_lengths(value: Any, name: str = "kick_lengths") -> tuple[float, ...]:
    """Check a non-empty list of kick lengths, each in [0.2, 9] m; sorted, duplicates removed."""
    if isinstance(value, int | float) and not isinstance(value, bool):
        value = [value]
    if not isinstance(value, list | tuple) or not value:
        raise InvalidScenario(name, "must be a non-empty list of lengths [m]")
    out = []
    for k, v in enumerate(value):
        if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v):
            raise InvalidScenario(f"{name}[{k}]", f"must be a finite number, got {v!r}")
        if not (MIN_KICK_LENGTH <= v <= MAX_KICK_LENGTH):
            raise InvalidScenario(
                f"{name}[{k}]",
                f"kick length {v!r} m is outside [{MIN_KICK_LENGTH}, {MAX_KICK_LENGTH}] m",
            )
        out.append(float(v))
    return tuple(sorted(set(out)))


def _headings(value: Any, name: str, count: int) -> tuple[float, ...] | None:
    if value is None:
        return None
    if not isinstance(value, list | tuple) or len(value) != count:
        raise InvalidScenario(name, f"must be a list of {count} angles [rad], one per robot")
    out = []
    for k, v in enumerate(value):
        if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v):
            raise InvalidScenario(f"{name}[{k}]", f"must be a finite angle [rad], got {v!r}")
        out.append(float(v))
    return tuple(out)


@dataclass(frozen=True)
class Scenario:
    """A validated planning problem in the field frame.

    Attributes:
        ball: ball position [m].
        teammates: our robots' positions [m] (at least one).
        opponents: opponents' positions [m] (the goalkeeper among them).
        kick_lengths: allowed kick lengths [m], sorted.
        params: planner parameters.
        teammate_headings, opponent_headings: optional headings [rad] for physics staging
            (default: ours face +x, theirs -x).
        opponent_goalkeeper: index into ``opponents`` of their goalkeeper, or None.
        field: the field geometry.
    """

    ball: Point
    teammates: tuple[Point, ...]
    opponents: tuple[Point, ...]
    kick_lengths: tuple[float, ...] = (4.0,)
    params: PlannerParams = field(default_factory=PlannerParams)
    teammate_headings: tuple[float, ...] | None = None
    opponent_headings: tuple[float, ...] | None = None
    opponent_goalkeeper: int | None = None
    field: Field = DEFAULT_FIELD

    def __post_init__(self) -> None:
        validate_positions(self.ball, self.teammates, self.opponents, self.field, self.params.cell)
        validate_kick_lengths(list(self.kick_lengths))
        if self.opponent_goalkeeper is not None and not (
            0 <= self.opponent_goalkeeper < len(self.opponents)
        ):
            raise InvalidScenario(
                "opponent_goalkeeper",
                f"must index opponents (0..{len(self.opponents) - 1}) or be null",
            )

    def to_dict(self) -> dict[str, Any]:
        """The SPEC JSON form (round-trips through :func:`parse_scenario`)."""
        d: dict[str, Any] = {
            "ball": list(self.ball),
            "teammates": [list(p) for p in self.teammates],
            "opponents": [list(p) for p in self.opponents],
            "kick_lengths": list(self.kick_lengths),
            "params": self.params.to_dict(),
        }
        if self.teammate_headings is not None:
            d["teammate_headings"] = list(self.teammate_headings)
        if self.opponent_headings is not None:
            d["opponent_headings"] = list(self.opponent_headings)
        d["opponent_goalkeeper"] = self.opponent_goalkeeper
        return d


def parse_scenario(d: Any, field_geometry: Field = DEFAULT_FIELD) -> Scenario:
    """Validate a scenario object (already decoded from JSON)."""
    if not isinstance(d, dict):
        raise InvalidScenario("scenario", "must be a JSON object")
    unknown = sorted(set(d) - set(_REQUIRED) - set(_OPTIONAL))
    for key in _REQUIRED:
        if key not in d:
            # A misspelt key is the usual cause: name what was written instead.
            close = difflib.get_close_matches(key, unknown, n=1)
            hint = f" (found {close[0]!r}: misspelt?)" if close else ""
            raise InvalidScenario(key, f"missing required key{hint}")
    if unknown:
        raise InvalidScenario(
            unknown[0], f"unknown key; valid keys are {', '.join(_REQUIRED + _OPTIONAL)}"
        )
    ball = _point(d["ball"], "ball")
    teammates = _points(d["teammates"], "teammates")
    opponents = _points(d["opponents"], "opponents")
    kick_lengths = validate_kick_lengths(d["kick_lengths"])
    try:
        params = PlannerParams.from_dict(d.get("params"))
    except InvalidInput as exc:
        raise InvalidScenario(exc.field, exc.reason) from None
    gk = d.get("opponent_goalkeeper")
    if gk is not None and (isinstance(gk, bool) or not isinstance(gk, int)):
        raise InvalidScenario(
            "opponent_goalkeeper", f"must be an integer index or null, got {gk!r}"
        )
    return Scenario(
        ball=ball,
        teammates=teammates,
        opponents=opponents,
        kick_lengths=kick_lengths,
        params=params,
        teammate_headings=_headings(
            d.get("teammate_headings"), "teammate_headings", len(teammates)
        ),
        opponent_headings=_headings(
            d.get("opponent_headings"), "opponent_headings", len(opponents)
        ),
        opponent_goalkeeper=gk,
        field=field_geometry,
    )


def parse_scenario_json(text: str, source: str = "scenario") -> Scenario:
    """Decode and validate one scenario from JSON text."""
    try:
        d = json.loads(text)
    except json.JSONDecodeError as exc:
        raise InvalidScenario(source, f"not valid JSON ({exc.msg} at line {exc.lineno})") from None
    return parse_scenario(d)


def load_scenario(path: str | Path) -> Scenario:
    """Read and validate a scenario file."""
    p = Path(path)
    try:
        text = p.read_text()
    except OSError as exc:
        raise InvalidScenario(str(p), f"cannot read file ({exc.strerror})") from None
    except UnicodeDecodeError:
        raise InvalidScenario(str(p), "not a JSON text file") from None
    return parse_scenario_json(text, source=str(p))
