"""``kickplan plan --planner team``: the team planner behind the plan command.

Kept apart from :mod:`kickplan.cli.plan` so the paper planner's path there is
unchanged. A scenario's ``kick_lengths`` become one kick type each (named after
the length) unless ``--kick-types`` names the set, and its
``opponent_goalkeeper`` is the keeper the planner keeps on its line.
"""

from __future__ import annotations

import math
from typing import Any

from kickplan.errors import InvalidInput
from kickplan.scenario import Scenario
from kickplan.team import (
    TEAM_HEURISTICS,
    KickType,
    TeamPlan,
    TeamPlanner,
    kick_types_from_lengths,
    parse_kick_types,
)

__all__ = ["PLANNERS", "team_heuristic", "team_kick_types", "TeamPlannerCache", "format_team_plan"]

#: Planner names of ``--planner`` (SPEC section 6).
PLANNERS = ("paper", "team")


def team_heuristic(heuristic: str | None) -> str:
    """The team planner's heuristic for ``--heuristic`` (default ``admissible``)."""
    if heuristic is None:
        return "admissible"
    if heuristic not in TEAM_HEURISTICS:
        raise InvalidInput(
            "--heuristic",
            f"{heuristic!r} is not available with --planner team; choose "
            f"{', '.join(TEAM_HEURISTICS)} (both return the optimal plan)",
        )
    return heuristic


def team_kick_types(spec: str | None) -> tuple[KickType, ...] | None:
    """The kick set of ``--kick-types`` (None: each scenario's kick lengths)."""
    if spec is None:
        return None
    try:
        return parse_kick_types(spec)
    except InvalidInput as exc:
        raise InvalidInput("--kick-types", f"{exc.field}: {exc.reason}") from None


class TeamPlannerCache:
    """One :class:`TeamPlanner` per (kick set, params, field): a batch reuses them."""

    def __init__(self, heuristic: str, kick_types: tuple[KickType, ...] | None = None) -> None:
        self.heuristic = heuristic
        self.kick_types = kick_types
        self._cache: dict[Any, TeamPlanner] = {}

    def plan(self, scenario: Scenario) -> TeamPlan:
        key = (scenario.kick_lengths, scenario.params, scenario.field)
        planner = self._cache.get(key)
        if planner is None:
            planner = TeamPlanner(
                self.kick_types or kick_types_from_lengths(scenario.kick_lengths),
                scenario.params,
                scenario.field,
                self.heuristic,
            )
            self._cache[key] = planner
        return planner.plan_scenario(scenario)


def format_team_plan(plan: TeamPlan, scenario: Scenario) -> str:
    """Human-readable team plan."""
    if not plan.ok:
        return f"no path to the goal (expanded {plan.expanded} states, {plan.plan_ms:.2f} ms)"
    lines = [
        f"team plan: {len(plan.kicks)} kick(s), ball in the goal at {plan.cost:.3f} s, "
        f"success probability {plan.success_probability:.3f} "
        f"(heuristic {plan.heuristic}, ball model {scenario.params.ball_model.kind}, "
        f"expanded {plan.expanded}, {plan.plan_ms:.2f} ms)",
        "  #   type     kicker  receiver  from            to              length  dir[deg]"
        "  heading[deg]  kick[s]  arrive[s]  notes",
    ]
    for n, k in enumerate(plan.kicks, 1):
        notes = []
        if k.zones:
            notes.append(f"enters {k.zones} opponent zone(s)")
        if k.contested:
            notes.append("an opponent gets there before our kick")
        if k.goal:
            notes.append("GOAL")
        receiver = "-" if k.receiver is None else str(k.receiver)
        lines.append(
            f"  {n:<3} {k.kick_type:<8} {k.kicker:<7} {receiver:<9}"
            f" ({k.from_xy[0]:5.2f}, {k.from_xy[1]:5.2f})  ({k.to_xy[0]:5.2f}, {k.to_xy[1]:5.2f})"
            f"  {k.length:6.3f}  {math.degrees(k.direction_rad):8.2f}"
            f"  {math.degrees(k.kicker_heading_rad):12.2f}  {k.kick_time_s:7.3f}"
            f"  {k.arrival_time_s:9.3f}  {', '.join(notes)}"
        )
    return "\n".join(lines)
