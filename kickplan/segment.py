"""One kick of a plan as a segment on the grid: where it starts, ends and how far the ball goes.

Both planners rebuild their kicks from the search's path (a cell and a ring
offset per kick) with these formulas, so the paper planner and the team
planner measure a kick the same way.
"""

from __future__ import annotations

from dataclasses import dataclass

from kickplan.grid import Grid

__all__ = ["KickSegment", "kick_segment"]


@dataclass(frozen=True)
class KickSegment:
    """A ring edge from the centre of cell (i, j) [field frame, m].

    ``target_cell`` is the ring cell the edge points at (off the grid for a goal
    edge); ``to_xy`` its centre; ``length`` the segment length ℓ. A goal edge is
    travelled only up to the goal line: ``travelled`` and ``end_xy`` stop at the
    crossing; for an ordinary edge they are ℓ and ``to_xy``.
    """

    target_cell: tuple[int, int]
    from_xy: tuple[float, float]
    to_xy: tuple[float, float]
    length: float
    goal: bool
    travelled: float
    end_xy: tuple[float, float]


def kick_segment(
    grid: Grid, cell: tuple[int, int], offset: tuple[int, int], length: float, goal_x: float
) -> KickSegment:
    """The edge from ``cell`` by ring ``offset`` (di, dj) of segment length ``length`` [m];
    ``goal_x`` is the opponent goal line."""
    ci, cj = cell
    ti, tj = ci + offset[0], cj + offset[1]
    x0, y0 = grid.centre(ci, cj)
    x1, y1 = grid.centre(ti, tj)
    is_goal = not grid.in_grid(ti, tj)
    if is_goal:
        t = (goal_x - x0) / (x1 - x0)
        travelled = t * length
        end_xy = (x0 + t * (x1 - x0), y0 + t * (y1 - y0))
    else:
        travelled = length
        end_xy = (x1, y1)
    return KickSegment((ti, tj), (x0, y0), (x1, y1), length, is_goal, travelled, end_xy)
