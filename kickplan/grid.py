"""The planning grid: square cells over the field, snapping (SPEC section 2)."""

from __future__ import annotations

import math
from dataclasses import dataclass

from kickplan.errors import InvalidInput
from kickplan.field import DEFAULT_FIELD, Field

__all__ = ["Grid"]


@dataclass(frozen=True)
class Grid:
    """Cells of side ``cell`` [m] covering ``field``; cell (i, j) has i along x, j along y."""

    field: Field = DEFAULT_FIELD
    cell: float = 0.1

    def __post_init__(self) -> None:
        if not (math.isfinite(self.cell) and self.cell > 0):
            raise InvalidInput("params.cell", f"must be > 0, got {self.cell!r}")

    @property
    def nx(self) -> int:
        """Cells along x (90 for the default field)."""
        return round(self.field.length / self.cell)

    @property
    def ny(self) -> int:
        """Cells along y (60 for the default field)."""
        return round(self.field.width / self.cell)

    @property
    def n_cells(self) -> int:
        return self.nx * self.ny

    def snap(self, x: float, y: float) -> tuple[int, int]:
        """The cell containing (x, y) [m], clamped to the border cells (SPEC formula, float64)."""
        i = min(max(math.floor((x + self.field.half_length) / self.cell), 0), self.nx - 1)
        j = min(max(math.floor((y + self.field.half_width) / self.cell), 0), self.ny - 1)
        return int(i), int(j)

    def centre(self, i: int, j: int) -> tuple[float, float]:
        """Centre [m] of cell (i, j); also valid for off-field ring cells (goal edges)."""
        return (
            -self.field.half_length + self.cell * (i + 0.5),
            -self.field.half_width + self.cell * (j + 0.5),
        )

    def in_grid(self, i: int, j: int) -> bool:
        return 0 <= i < self.nx and 0 <= j < self.ny
