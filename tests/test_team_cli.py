"""The team planner on the command line: `plan --planner team`, evaluate, the paired test."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest
from conftest import SPEC_EXAMPLE

from kickplan.cli.main import main
from kickplan.game.paired import mcnemar_exact_p, paired_outcomes


def _write(tmp_path: Path, d: dict, name: str = "scenario.json") -> Path:
    path = tmp_path / name
    path.write_text(json.dumps(d))
    return path


def test_plan_with_the_team_planner_json(tmp_path, capsys) -> None:
    path = _write(tmp_path, {**SPEC_EXAMPLE, "opponent_goalkeeper": 3})
    assert main(["plan", str(path), "--planner", "team", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["status"] == "ok" and d["planner"] == "team" and d["heuristic"] == "admissible"
    assert [k["type"] for k in d["kicks"]] == ["4m", "4m"]
    assert d["kicks"][0]["kicker"] == 0 and d["kicks"][0]["receiver"] == 1
    assert d["cost"] == d["kicks"][-1]["arrival_time"] and d["success_probability"] == 1.0


def test_plan_team_human_output_and_zero_heuristic(tmp_path, capsys) -> None:
    path = _write(tmp_path, SPEC_EXAMPLE)
    assert main(["plan", str(path), "--planner", "team", "--heuristic", "zero"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("team plan: 2 kick(s)") and "heuristic zero" in out and "GOAL" in out


def test_team_batch_lines_carry_plan_ms(tmp_path, capsys) -> None:
    lines = [json.dumps(SPEC_EXAMPLE), "{not json", json.dumps(SPEC_EXAMPLE)]
    path = tmp_path / "batch.jsonl"
    path.write_text("\n".join(lines) + "\n")
    assert main(["plan", "--batch", str(path), "--json", "--planner", "team"]) == 2
    rows = [json.loads(x) for x in capsys.readouterr().out.splitlines()]
    assert [r["status"] for r in rows] == ["ok", "error", "ok"]
    assert all(isinstance(r["plan_ms"], float) for r in (rows[0], rows[2]))
    assert rows[0]["kicks"] == rows[2]["kicks"]


def test_the_paper_heuristic_with_the_team_planner_is_one_line_exit_2(tmp_path, capsys) -> None:
    path = _write(tmp_path, SPEC_EXAMPLE)
    assert main(["plan", str(path), "--planner", "team", "--heuristic", "paper"]) == 2
    out, err = capsys.readouterr()
    assert out == "" and len(err.splitlines()) == 1 and "--heuristic" in err
    assert "choose admissible, zero" in err


def test_evaluate_plays_team_and_writes_the_paired_table(tmp_path, capsys) -> None:
    out = tmp_path / "eval"
    argv = ["evaluate", "--strategies", "planning,team", "--layouts", "attack", "--kick-lengths",
            "4", "--games", "6", "--workers", "1", "--out", str(out), "--json"]  # fmt: skip
    assert main(argv) == 0
    summary = json.loads(capsys.readouterr().out)
    assert [s["strategy"] for s in summary["setups"]] == ["planning", "team"]
    paired = (out / "paired.md").read_text()
    assert "| attack | 4 m | planning | 6 |" in paired
    records = json.loads((out / "results.json").read_text())["games"]
    r = paired_outcomes(records, "attack", 4.0, "team", "planning")
    team = next(s for s in summary["setups"] if s["strategy"] == "team")
    assert r.pairs == 6 and r.a_wins == team["successes"]


@pytest.mark.parametrize(
    "a_only,b_only,p",
    [(0, 0, 1.0), (0, 5, 2 / 32), (5, 0, 2 / 32), (1, 9, 2 * 11 / 1024), (3, 3, 1.0)],
)
def test_exact_mcnemar_p_values(a_only: int, b_only: int, p: float) -> None:
    assert mcnemar_exact_p(a_only, b_only) == pytest.approx(p, rel=1e-12)


def test_plan_team_with_the_lateral_kick_set(tmp_path, capsys) -> None:
    """--kick-types lateral: every kick is lateral, and its kicker faces 75 deg off the ball's
    direction (one side per foot); the default set's straight kicks face their direction."""
    path = _write(tmp_path, SPEC_EXAMPLE)
    assert main(["plan", str(path), "--planner", "team", "--kick-types", "lateral", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["status"] == "ok" and len(d["kicks"]) >= 2
    for k in d["kicks"]:
        assert k["type"] == "lateral"
        off = math.remainder(k["kicker_heading_rad"] - k["direction_rad"], 2 * math.pi)
        assert abs(abs(off) - math.radians(75.0)) < 1e-9
    assert main(["plan", str(path), "--planner", "team", "--kick-types", "default", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert {k["type"] for k in d["kicks"]} <= {"strong", "short"}
    assert all(abs(k["kicker_heading_rad"] - k["direction_rad"]) < 1e-12 for k in d["kicks"])


@pytest.mark.parametrize(
    "argv,message",
    [
        (["--planner", "team", "--kick-types", "fast:x"], "--kick-types: kick_types[0]: length"),
        (["--planner", "team", "--kick-types", "a:1:2:3"], "expected NAME:LENGTH_M"),
        (["--planner", "team", "--kick-types", "side:1.8:95"], "ball_offset_deg: must lie in"),
        (["--planner", "team", "--kick-types", "lateral,lateral"], "duplicate kick type"),
        (["--kick-types", "lateral"], "--kick-types: needs --planner team"),
    ],
)
def test_plan_team_bad_kick_types(tmp_path, capsys, argv, message) -> None:
    path = _write(tmp_path, SPEC_EXAMPLE)
    assert main(["plan", str(path), *argv]) == 2
    captured = capsys.readouterr()
    assert message in captured.err and captured.out == ""


def test_plan_team_with_a_walk_model(tmp_path, capsys) -> None:
    """--walk-model reaches the team planner: every kick waits for its kicker's set-up;
    with a 3 s overhead the first kick leaves 3 s later."""
    wm = tmp_path / "wm.json"
    wm.write_text('{"speed_m_s": 0.25, "overhead_s": 3.0}')
    path = _write(tmp_path, {**SPEC_EXAMPLE, "opponent_goalkeeper": 3})
    assert main(["plan", str(path), "--planner", "team", "--json"]) == 0
    bare = json.loads(capsys.readouterr().out)
    assert main(["plan", str(path), "--planner", "team", "--json", "--walk-model", str(wm)]) == 0
    walk = json.loads(capsys.readouterr().out)
    assert walk["status"] == "ok"
    assert walk["kicks"][0]["kick_time"] == pytest.approx(bare["kicks"][0]["kick_time"] + 3.0)
    # Every kick of any plan leaves at least 3 s later than it did without the set-up
    # (by induction over its kicks), so the optimum is at least 3 s later too.
    assert walk["cost"] >= bare["cost"] + 3.0 - 1e-9
