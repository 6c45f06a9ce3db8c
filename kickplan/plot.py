"""Pictures of the field, robots and plans (matplotlib), in the style of the paper's Fig. 4.

Imported only when a picture is asked for, so planning never loads matplotlib.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")  # headless: the toolkit runs on laptops and CI without a display
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Arc, Circle, Rectangle  # noqa: E402

from kickplan.field import Field  # noqa: E402
from kickplan.grid import Grid  # noqa: E402
from kickplan.plan import Plan  # noqa: E402
from kickplan.rings import kick_rings  # noqa: E402
from kickplan.scenario import Scenario  # noqa: E402
from kickplan.wording import counted  # noqa: E402

__all__ = ["draw_field", "draw_robots", "draw_plan", "plot_plan", "COLOURS"]

COLOURS = {
    "turf": "#3f8f3f",
    "line": "white",
    "ours": "#1f5fd0",
    "theirs": "#d03030",
    "zone": "#ff9090",
    "ball": "#ffa500",
    "kick": "#ffe14d",
    "ring": "#ffffff",
}


def draw_field(ax: Any, field: Field, border: bool = True) -> None:
    """Turf, lines, centre circle, goal and penalty areas and the goals on ``ax``."""
    hl, hw = field.half_length, field.half_width
    b = field.border_strip if border else 0.2
    ax.add_patch(
        Rectangle((-hl - b, -hw - b), 2 * (hl + b), 2 * (hw + b), color=COLOURS["turf"], zorder=0)
    )
    lw = 1.5
    style: dict[str, Any] = {
        "fill": False,
        "edgecolor": COLOURS["line"],
        "linewidth": lw,
        "zorder": 1,
    }
    ax.add_patch(Rectangle((-hl, -hw), field.length, field.width, **style))
    ax.plot([0, 0], [-hw, hw], color=COLOURS["line"], lw=lw, zorder=1)
    ax.add_patch(Circle((0, 0), field.centre_circle_diameter / 2, **style))
    for sign in (-1, 1):
        x_line = sign * hl
        for depth, width in (
            (field.goal_area_length, field.goal_area_width),
            (field.penalty_area_length, field.penalty_area_width),
        ):
            x0 = x_line if sign < 0 else x_line - depth
            ax.add_patch(Rectangle((x0, -width / 2), depth, width, **style))
        ax.plot(
            sign * (hl - field.penalty_mark_distance), 0, "+", color=COLOURS["line"], ms=6, zorder=1
        )
        x0 = x_line if sign > 0 else x_line - field.goal_depth
        ax.add_patch(
            Rectangle(
                (x0, -field.goal_half_width),
                field.goal_depth,
                field.goal_width,
                facecolor="#dddddd" if sign > 0 else "#bbbbbb",
                edgecolor="black",
                hatch="///",
                linewidth=1.0,
                alpha=0.6,
                zorder=1,
            )
        )
    ax.add_patch(Arc((0, 0), 0.1, 0.1, color=COLOURS["line"], zorder=1))
    ax.set_xlim(-hl - b, hl + b)
    ax.set_ylim(-hw - b, hw + b)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m] (towards the opponent goal)")
    ax.set_ylabel("y [m]")


def draw_robots(
    ax: Any,
    ball: Sequence[float],
    teammates: Sequence[Sequence[float]],
    opponents: Sequence[Sequence[float]],
    opponent_radius: float,
    ball_diameter: float = 0.2,
) -> None:
    """Our robots (blue), opponents (red) with their zones, and the ball."""
    for k, (x, y) in enumerate(teammates):
        ax.add_patch(
            Circle((x, y), 0.12, color=COLOURS["ours"], zorder=4, label="ours" if k == 0 else None)
        )
        ax.annotate(str(k), (x, y), color="white", ha="center", va="center", fontsize=7, zorder=5)
    for k, (x, y) in enumerate(opponents):
        ax.add_patch(
            Circle(
                (x, y),
                opponent_radius,
                facecolor=COLOURS["zone"],
                edgecolor=COLOURS["theirs"],
                alpha=0.45,
                linestyle="--",
                zorder=2,
            )
        )
        ax.add_patch(
            Circle(
                (x, y),
                0.12,
                color=COLOURS["theirs"],
                zorder=4,
                label="opponents" if k == 0 else None,
            )
        )
    ax.add_patch(
        Circle(
            (ball[0], ball[1]),
            ball_diameter / 2,
            facecolor=COLOURS["ball"],
            edgecolor="black",
            zorder=6,
            label="ball",
        )
    )


def draw_plan(ax: Any, plan: Plan, colour: str = COLOURS["kick"], label: str = "plan") -> None:
    """The kicks of ``plan`` as numbered arrows."""
    for n, k in enumerate(plan.kicks, 1):
        (x0, y0), (x1, y1) = k.from_xy, k.to_xy
        if k.goal:
            # Draw a goal edge only to where it crosses the goal line.
            t = k.travelled / k.length
            x1, y1 = x0 + t * (x1 - x0), y0 + t * (y1 - y0)
        ax.annotate(
            "",
            xy=(x1, y1),
            xytext=(x0, y0),
            arrowprops={
                "arrowstyle": "-|>",
                "color": colour,
                "lw": 2.2,
                "shrinkA": 0,
                "shrinkB": 0,
            },
            zorder=7,
        )
        ax.annotate(
            str(n),
            ((x0 + x1) / 2, (y0 + y1) / 2),
            color="black",
            fontsize=8,
            ha="center",
            va="center",
            bbox={"boxstyle": "circle,pad=0.15", "fc": colour, "ec": "none"},
            zorder=8,
        )
    ax.plot([], [], color=colour, lw=2.2, label=label)


def draw_ring(ax: Any, scenario: Scenario) -> None:
    """The cells reachable by the first kick (the ring of the start cell)."""
    grid = Grid(scenario.field, scenario.params.cell)
    ring = kick_rings(scenario.kick_lengths, scenario.params.cell)
    si, sj = grid.snap(*scenario.ball)
    xs, ys = [], []
    for di, dj in zip(ring.di, ring.dj):
        ti, tj = si + int(di), sj + int(dj)
        if grid.in_grid(ti, tj):  # only in-field targets are ordinary edges
            x, y = grid.centre(ti, tj)
            xs.append(x)
            ys.append(y)
    ax.scatter(
        xs,
        ys,
        s=4,
        c=COLOURS["ring"],
        edgecolors="#555555",
        linewidths=0.3,
        zorder=3,
        label="first-kick ring",
    )


def plot_plan(scenario: Scenario, plan: Plan, out: str | Path, title: str | None = None) -> Path:
    """Write a PNG of the scenario and its plan; returns the path."""
    fig, ax = plt.subplots(figsize=(10, 7))
    draw_field(ax, scenario.field)
    draw_ring(ax, scenario)
    draw_robots(
        ax, scenario.ball, scenario.teammates, scenario.opponents, scenario.params.opponent_radius
    )
    if plan.ok:
        draw_plan(ax, plan)
    if title is None:
        lengths = ", ".join(f"{k:g}" for k in scenario.kick_lengths)
        status = (
            f"{counted(len(plan.kicks), 'kick')}, cost {plan.cost:.2f} s"
            if plan.ok
            else "no path to the goal"
        )
        title = f"kickplan: {status} (kick length {lengths} m, heuristic {plan.heuristic})"
    ax.set_title(title)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.08), ncol=5, fontsize=8, frameon=False)
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out
