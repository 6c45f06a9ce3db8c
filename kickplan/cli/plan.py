"""``kickplan plan``: plan one scenario, or a JSON-lines batch (formats: docs/formats.md).

The formats it reads and writes are described for users in docs/formats.md.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import sys
from pathlib import Path
from typing import Any, TextIO

from kickplan.cli.common import (
    add_ball_model_option,
    add_walk_model_option,
    resolve_ball_model,
    resolve_walk_model,
)
from kickplan.cli.plan_team import (
    PLANNERS,
    TeamPlannerCache,
    format_team_plan,
    team_heuristic,
    team_kick_types,
)
from kickplan.cli.values import image_file
from kickplan.data import EXAMPLE_SCENARIO, data_path
from kickplan.errors import InvalidInput, KickplanError
from kickplan.plan import Plan
from kickplan.planner import HEURISTICS, Planner
from kickplan.scenario import Scenario, load_scenario, parse_scenario_json
from kickplan.wording import counted

__all__ = ["add_parser", "run", "format_plan", "scenario_json"]

EXAMPLES = """examples:
  kickplan plan --example --plot plan.png      # the bundled example scenario, with its picture
  kickplan plan scenario.json --json            # one JSON object
  kickplan plan --batch scenarios.jsonl --json  # one result per input line
  kickplan plan --example --planner team        # the team planner (receivers, opponents, waiting)
  kickplan plan --example --planner team --kick-types default,lateral   # with the lateral kick
  kickplan plan --example --print-scenario > scenario.json  # a copy to edit

The scenario keys, the plan's JSON and the batch lines are described in
docs/formats.md of the kickplan source tree.
"""


def add_parser(subparsers: Any) -> argparse.ArgumentParser:
    p = subparsers.add_parser(
        "plan",
        help="plan an attack (A* over kicks) for a scenario",
        description=(
            "Plan the ball's path to the opponent goal as a sequence of kicks (A* over a "
            "10 cm grid, costs in seconds). The default 'paper' heuristic is the paper's "
            "Alg. 2 and is not admissible; 'admissible' returns the optimal plan, 'zero' "
            "is Dijkstra."
        ),
        epilog=EXAMPLES,
    )
    p.add_argument(
        "scenario", nargs="?", help="scenario JSON file (keys: docs/formats.md, section 1)"
    )
    p.add_argument(
        "--planner",
        choices=PLANNERS,
        default="paper",
        help="paper: the paper's A* (Alg. 1 costs, Alg. 2 heuristic); team: the team planner, "
        "which times every kick by when its receiver gets there and counts opponents on "
        "every kick",
    )
    p.add_argument(
        "--heuristic",
        choices=HEURISTICS,
        default=None,
        help="A* heuristic (default: paper; with --planner team: admissible, and paper is "
        "not available)",
    )
    p.add_argument(
        "--kick-types",
        default=None,
        metavar="SPEC",
        help="with --planner team: the kicks it may use, comma-separated "
        "NAME:LENGTH_M[:BALL_OFFSET_DEG], 'default' (strong:4,short:2) or 'lateral' "
        "(lateral:1.8:75, the ball 75 deg off the kicker's heading), e.g. default,lateral "
        "(default: one straight kick per scenario kick length)",
    )
    p.add_argument(
        "--example",
        action="store_true",
        help=f"plan the bundled example scenario (kickplan/data/{EXAMPLE_SCENARIO})",
    )
    p.add_argument(
        "--print-scenario",
        action="store_true",
        help="print the scenario as JSON, every key with its value (defaults filled in), "
        "and plan nothing; alone or with --example, a copy of the bundled one to edit",
    )
    p.add_argument("--json", action="store_true", help="print one JSON object per plan")
    p.add_argument(
        "--batch",
        metavar="FILE.jsonl",
        help="plan one scenario per line ('-' for stdin; default: one SCENARIO)",
    )
    p.add_argument(
        "--plot",
        metavar="OUT.png",
        type=image_file,
        help="draw the field, robots and plan (one scenario) into this picture "
        "(.png, .pdf, .svg or .jpg; default: no picture)",
    )
    add_ball_model_option(p)
    add_walk_model_option(p)
    p.set_defaults(func=run)
    return p


def format_plan(plan: Plan, scenario: Scenario) -> str:
    """Human-readable plan."""
    lines = []
    if not plan.ok:
        lines.append(
            f"no path to the goal (expanded {plan.expanded} states, {plan.plan_ms:.2f} ms)"
        )
        return "\n".join(lines)
    kx, ky = scenario.teammates[plan.kicker]
    lines.append(
        f"plan: {counted(len(plan.kicks), 'kick')}, cost {plan.cost:.3f} s "
        f"(heuristic {plan.heuristic}, ball model {scenario.params.ball_model.kind}, "
        f"expanded {plan.expanded}, {plan.plan_ms:.2f} ms)"
    )
    lines.append(f"kicker: teammate {plan.kicker} at ({kx:.2f}, {ky:.2f})")
    lines.append("  #   from            to              length  dir[deg]  time[s]  notes")
    for n, k in enumerate(plan.kicks, 1):
        notes = []
        if k.first:
            notes.append("first (incl. approach)")
        if k.intersects:
            notes.append("crosses opponent zone")
        if k.goal:
            notes.append("GOAL")
        lines.append(
            f"  {n:<3} ({k.from_xy[0]:5.2f}, {k.from_xy[1]:5.2f})"
            f"  ({k.to_xy[0]:5.2f}, {k.to_xy[1]:5.2f})"
            f"  {k.length:6.3f}  {math.degrees(k.direction_rad):8.2f}  {k.time:7.3f}"
            f"  {', '.join(notes)}"
        )
    return "\n".join(lines)


def scenario_json(scenario: Scenario) -> str:
    """A scenario as JSON text, one top-level key per line (it parses back to the same)."""
    items = [f"  {json.dumps(k)}: {json.dumps(v)}" for k, v in scenario.to_dict().items()]
    return "{\n" + ",\n".join(items) + "\n}"


class _PlannerCache:
    """One Planner per (kick lengths, params, heuristic): a batch reuses them."""

    def __init__(
        self,
        heuristic: str,
        ball_model: str | None,
        planner: str = "paper",
        kick_types: str | None = None,
        walk_model: str | None = None,
    ) -> None:
        self.heuristic = heuristic
        self.ball_model = ball_model
        self.walk_model = walk_model
        self._cache: dict[Any, Planner] = {}
        if kick_types is not None and planner != "team":
            raise InvalidInput("--kick-types", "needs --planner team")
        self.team = (
            TeamPlannerCache(team_heuristic(heuristic), team_kick_types(kick_types))
            if planner == "team"
            else None
        )

    def scenario(self, scenario: Scenario) -> Scenario:
        params = resolve_walk_model(
            self.walk_model, resolve_ball_model(self.ball_model, scenario.params)
        )
        return (
            dataclasses.replace(scenario, params=params)
            if params is not scenario.params
            else scenario
        )

    def plan(self, scenario: Scenario) -> Any:
        if self.team is not None:
            return self.team.plan(scenario)
        key = (scenario.kick_lengths, scenario.params, scenario.field)
        planner = self._cache.get(key)
        if planner is None:
            planner = Planner(
                scenario.kick_lengths, scenario.params, scenario.field, self.heuristic or "paper"
            )
            self._cache[key] = planner
        return planner.plan_scenario(scenario)


def _open_batch(name: str) -> TextIO:
    if name == "-":
        return sys.stdin
    try:
        return Path(name).open()  # noqa: SIM115 - closed by the caller's `with`
    except OSError as exc:
        raise InvalidInput("--batch", f"cannot read {name} ({exc.strerror})") from None


def _run_batch(args: argparse.Namespace, cache: _PlannerCache) -> int:
    bad = 0
    out = sys.stdout
    with _open_batch(args.batch) as stream:
        for lineno, line in enumerate(stream, 1):
            if not line.strip():
                continue
            try:
                scenario = cache.scenario(parse_scenario_json(line, source=f"line {lineno}"))
                plan = cache.plan(scenario)
            except KickplanError as exc:
                bad += 1
                if args.json:
                    out.write(
                        json.dumps({"status": "error", "error": f"line {lineno}: {exc}"}) + "\n"
                    )
                else:
                    out.write(f"line {lineno}: error: {exc}\n")
                continue
            if args.json:
                out.write(json.dumps(plan.to_dict()) + "\n")
            else:
                status = (
                    f"cost {plan.cost:.3f} s, {counted(len(plan.kicks), 'kick')}"
                    if plan.ok
                    else "no path"
                )
                out.write(f"line {lineno}: {status}\n")
    out.flush()
    if bad:
        print(f"kickplan plan: {counted(bad, 'bad line')} in {args.batch}", file=sys.stderr)
        return 2
    return 0


def run(args: argparse.Namespace) -> int:
    cache = _PlannerCache(
        args.heuristic, args.ball_model, args.planner, args.kick_types, args.walk_model
    )
    if args.batch:
        if args.scenario or args.example or args.plot or args.print_scenario:
            raise InvalidInput(
                "--batch", "takes no SCENARIO, --example, --plot or --print-scenario"
            )
        return _run_batch(args, cache)
    if args.example or (args.print_scenario and not args.scenario):
        # --print-scenario alone prints the bundled example: the starting point to edit.
        if args.scenario:
            raise InvalidInput("scenario", "give a SCENARIO file or --example, not both")
        path = data_path(EXAMPLE_SCENARIO)
    elif args.scenario:
        path = Path(args.scenario)
    else:
        raise InvalidInput("scenario", "give a SCENARIO file, --example or --batch FILE")
    if args.print_scenario:
        if args.plot or args.ball_model or args.walk_model:
            # --ball-model FILE may hold a drag term that scenario params cannot express;
            # a walk model is not a scenario parameter at all.
            raise InvalidInput("--print-scenario", "takes no --plot, --ball-model or --walk-model")
        print(scenario_json(load_scenario(path)))
        return 0
    scenario = cache.scenario(load_scenario(path))
    plan = cache.plan(scenario)
    if args.plot:
        # Drawn before anything is printed, so a picture that cannot be written leaves
        # one error line and no plan on stdout. matplotlib loads only when asked for.
        from kickplan.plot import plot_plan

        try:
            plot_plan(scenario, plan, args.plot)
        except OSError as exc:
            raise InvalidInput("--plot", f"cannot write {args.plot} ({exc.strerror})") from None
    if args.json:
        print(json.dumps(plan.to_dict()))
    else:
        team = cache.team is not None
        print(format_team_plan(plan, scenario) if team else format_plan(plan, scenario))
        if args.plot:
            print(f"picture: {args.plot}")
    return 0
