"""With the straight-line walk model (the default) the team planner plans as it did
before it took the walk model.

``tests/data/team_plans_straight.json`` holds the plans of the team planner of
commit 2d0b742 (the last one without the walk model) on 200 layouts (100
``random``, 100 ``attack``, seed 3) in five configurations: every plan must be the
same now — status, every kick's cells, type, kicker, receiver, zones and
contest, the expansion count exactly, the times to 1e-9 s (the float bits may
differ on another CPU). Regenerate it only from a commit that must plan as
2d0b742 did: ``python tests/test_team_straight_line.py``.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import pytest

from kickplan import PlannerParams, TeamPlanner
from kickplan.ballmodel import BallModel
from kickplan.game.layouts import make_layout
from kickplan.team import DEFAULT_KICK_TYPES, LATERAL_KICK, kick_types_from_lengths
from kickplan.walkmodel import WalkModel

GOLDEN = Path(__file__).parent / "data" / "team_plans_straight.json"
N_PER_KIND = 100
SEED = 3

CONFIGS = {
    "{4}": (kick_types_from_lengths((4.0,)), PlannerParams(), "admissible"),
    "{2} zero": (kick_types_from_lengths((2.0,)), PlannerParams(), "zero"),
    "default": (DEFAULT_KICK_TYPES, PlannerParams(), "admissible"),
    "default+lateral": (DEFAULT_KICK_TYPES + (LATERAL_KICK,), PlannerParams(), "admissible"),
    "default decel": (
        DEFAULT_KICK_TYPES,
        PlannerParams(ball_model=BallModel("deceleration", deceleration=0.5)),
        "admissible",
    ),
}


def _layouts() -> list:
    return [make_layout(kind, k, SEED) for k in range(N_PER_KIND) for kind in ("random", "attack")]


def _r(x: float) -> float:
    """12 decimals: the file stays small, the 1e-9 s comparison is untouched."""
    return round(float(x), 12)


def _plan_record(plan) -> dict:
    return {
        "status": plan.status,
        "cost": _r(plan.cost) if plan.ok else None,
        "lost": plan.lost_receptions,
        "zones": plan.zones,
        "expanded": plan.expanded,
        "kicker": plan.kicker,
        "kicks": [
            [
                *map(_r, k.from_xy),
                *map(_r, k.to_xy),
                k.kick_type,
                k.kicker,
                k.receiver,
                _r(k.kick_time_s),
                _r(k.arrival_time_s),
                k.zones,
                k.contested,
                k.goal,
                _r(k.kicker_heading_rad),
            ]
            for k in plan.kicks
        ],
    }


def _records(name: str, params: PlannerParams | None = None) -> list[dict]:
    types, default_params, heuristic = CONFIGS[name]
    planner = TeamPlanner(types, params or default_params, heuristic=heuristic)
    return [
        _plan_record(planner.plan(lay.ball, lay.teammates, lay.opponents, lay.goalkeeper))
        for lay in _layouts()
    ]


def _same(now: dict, then: dict) -> bool:
    if {k: v for k, v in now.items() if k not in ("cost", "kicks")} != {
        k: v for k, v in then.items() if k not in ("cost", "kicks")
    }:
        return False
    if (now["cost"] is None) != (then["cost"] is None) or len(now["kicks"]) != len(then["kicks"]):
        return False
    if now["cost"] is not None and abs(now["cost"] - then["cost"]) > 1e-9:
        return False
    for a, b in zip(now["kicks"], then["kicks"]):
        for x, y in zip(a, b):
            if isinstance(x, float) and not isinstance(y, bool):
                if abs(x - y) > 1e-9:
                    return False
            elif x != y:
                return False
    return True


@pytest.fixture(scope="module")
def golden() -> dict:
    return json.loads(GOLDEN.read_text())


@pytest.mark.parametrize("name", list(CONFIGS))
def test_straight_line_plans_are_those_before_the_walk_model(name: str, golden: dict) -> None:
    then = golden[name]
    now = _records(name)
    assert len(now) == len(then) == 2 * N_PER_KIND
    differ = [k for k, (a, b) in enumerate(zip(now, then)) if not _same(a, b)]
    assert not differ, f"{len(differ)} plans changed, first layout {differ[0]}"


def test_an_explicit_straight_line_model_plans_as_the_default(golden: dict) -> None:
    """A straight-line model given outright (its speed is robot_speed's) changes nothing."""
    params = PlannerParams().with_walk_model(WalkModel.straight_line(0.25))
    now = _records("default", params)
    assert all(_same(a, b) for a, b in zip(now, golden["default"]))


if __name__ == "__main__":
    GOLDEN.parent.mkdir(exist_ok=True)
    out = {name: _records(name) for name in CONFIGS}
    GOLDEN.write_text(json.dumps(out, separators=(",", ":")) + "\n")
    print(f"wrote {GOLDEN} ({GOLDEN.stat().st_size} bytes)", file=sys.stderr)
