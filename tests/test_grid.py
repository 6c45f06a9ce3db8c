"""The grid and snapping (SPEC §2)."""

from __future__ import annotations

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from kickplan import Field
from kickplan.grid import Grid

GRID = Grid()


def spec_snap(x: float, y: float) -> tuple[int, int]:
    """SPEC §2, default field, float64."""
    i = min(max(math.floor((x + 4.5) / 0.1), 0), 89)
    j = min(max(math.floor((y + 3.0) / 0.1), 0), 59)
    return i, j


def test_default_grid_has_5400_cells() -> None:
    assert (GRID.nx, GRID.ny, GRID.n_cells) == (90, 60, 5400)


def test_spec_snapping_example() -> None:
    assert GRID.snap(-3.0, 0.2) == (15, 32)
    assert GRID.centre(*GRID.snap(-3.0, 0.2)) == pytest.approx((-2.95, 0.25), abs=1e-12)


@pytest.mark.parametrize("i,j", [(0, 0), (89, 59), (15, 32), (90, 30), (-1, 0), (95, 61)])
def test_cell_centre_formula(i: int, j: int) -> None:
    """Centre (-4.5 + cell·(i + 0.5), -3 + cell·(j + 0.5)), off-field ring cells included."""
    assert GRID.centre(i, j) == (-4.5 + 0.1 * (i + 0.5), -3.0 + 0.1 * (j + 0.5))


@settings(max_examples=300, deadline=None)
@given(x=st.floats(-4.6, 4.6), y=st.floats(-3.1, 3.1))
def test_snap_matches_the_spec_formula_and_contains_the_point(x: float, y: float) -> None:
    i, j = GRID.snap(x, y)
    assert (i, j) == spec_snap(x, y)
    assert isinstance(i, int) and isinstance(j, int)
    assert 0 <= i < 90 and 0 <= j < 60
    cx, cy = GRID.centre(i, j)
    eps = 1e-12
    if -4.5 <= x < 4.5:
        assert cx - 0.05 - eps <= x <= cx + 0.05 + eps  # the cell contains the point
    else:
        assert i == (0 if x < -4.5 else 89)  # clamped to the border column
    if -3.0 <= y < 3.0:
        assert cy - 0.05 - eps <= y <= cy + 0.05 + eps
    else:
        assert j == (0 if y < -3.0 else 59)


@settings(max_examples=100, deadline=None)
@given(i=st.integers(0, 89), j=st.integers(0, 59))
def test_a_cell_centre_snaps_to_its_cell(i: int, j: int) -> None:
    assert GRID.snap(*GRID.centre(i, j)) == (i, j)


def test_snap_on_the_lines() -> None:
    assert GRID.snap(4.5, 3.0) == (89, 59)  # the far lines belong to the last cells
    assert GRID.snap(-4.5, -3.0) == (0, 0)
    assert GRID.snap(4.6, -3.1) == (89, 0)  # one cell outside clamps


@settings(max_examples=100, deadline=None)
@given(x=st.floats(-2.1, 2.1), y=st.floats(-1.6, 1.6))
def test_snap_on_another_field(x: float, y: float) -> None:
    """The general formula uses the field's half sizes and cell counts."""
    g = Grid(Field(length=4.0, width=3.0, goal_width=1.2))
    assert (g.nx, g.ny) == (40, 30)
    i = min(max(math.floor((x + 2.0) / 0.1), 0), 39)
    j = min(max(math.floor((y + 1.5) / 0.1), 0), 29)
    assert g.snap(x, y) == (i, j)
