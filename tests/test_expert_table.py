"""Expert tables: Rhoban's format, the shipped tables and their rebuild."""

from __future__ import annotations

import json
import math
import os
from pathlib import Path

import pytest

from kickplan.cli.main import main
from kickplan.game import ExpertTableError, default_table_path, load_expert_table
from kickplan.game.expert_builder import ExpertTableConfig, build_expert_table

#: Reference data outside the project (never copied into it); the test skips without it.
RHOBAN_DIR = Path(
    os.environ.get(
        "KICKPLAN_RHOBAN_DATA", Path(__file__).resolve().parents[2] / "shared" / "data" / "rhoban"
    )
)
RHOBAN_TABLE = RHOBAN_DIR / "2019_with_grass.json"


def test_round_trip(tmp_path):
    table = build_expert_table(ExpertTableConfig(kick_length=3.0, samples=4, rows=3))
    p = tmp_path / "t.json"
    table.save(p)
    back = load_expert_table(p)
    assert back.rows == table.rows and back.accuracy == 0.2 and back.meta == table.meta
    assert back.shape == (46, 31)
    assert json.loads(p.read_text())["actions"][0] == list(table.rows[0])


@pytest.mark.parametrize("kick_length", [2.0, 4.0])
def test_shipped_table_is_reproduced_by_the_command(kick_length, tmp_path):
    shipped = default_table_path(kick_length)
    assert shipped is not None and shipped.name == f"expert_table_{kick_length:g}m.json"
    out = tmp_path / shipped.name
    assert main(["expert-table", "--kick-length", f"{kick_length:g}", "--out", str(out)]) == 0
    assert out.read_text() == shipped.read_text()
    assert main(["expert-table", "--check", str(shipped)]) == 0


def test_check_reports_a_changed_table(tmp_path):
    d = json.loads(default_table_path(4.0).read_text())
    d["actions"][0][5] -= 1.0
    p = tmp_path / "changed.json"
    p.write_text(json.dumps(d))
    assert main(["expert-table", "--check", str(p)]) == 1


def test_shipped_tables_rank_several_headings_best_first():
    table = load_expert_table(default_table_path(4.0))
    scores: dict = {}
    for ix, iy, _, _, tol, score in table.rows:
        scores.setdefault((ix, iy), []).append(score)
        assert tol == 0.0
    assert len(scores) == 46 * 31
    assert all(len(s) == 8 and s == sorted(s, reverse=True) for s in scores.values())
    # In front of the goal the best kick is at the goal, and scoring there is quick.
    best = table.candidates(3.5, 0.0)[0]
    assert abs(best) <= math.radians(15)
    assert scores[table.lattice_index(3.5, 0.0)][0] > scores[table.lattice_index(-4.0, 2.5)][0]


@pytest.mark.skipif(
    not RHOBAN_TABLE.exists(), reason=f"Rhoban reference table absent ({RHOBAN_TABLE})"
)
def test_loads_rhobans_own_table():
    table = load_expert_table(RHOBAN_TABLE)
    raw = json.loads(RHOBAN_TABLE.read_text())
    assert table.accuracy == pytest.approx(0.2)
    assert len(table.rows) == len(raw["actions"]) == 46 * 31
    assert table.shape == (46, 31)
    assert {r[2] for r in table.rows} >= {"classic"}
    for ix, iy, _, orientation, tolerance, _ in raw["actions"][::97]:
        x, y = -4.5 + 0.2 * ix, -3.0 + 0.2 * iy
        got = table.candidates(x, y)
        assert got[0] == orientation
        assert len(got) == 1 + 2 * int(tolerance / math.radians(5.0) + 1e-9)


@pytest.mark.skipif(
    not RHOBAN_TABLE.exists(), reason=f"Rhoban reference table absent ({RHOBAN_TABLE})"
)
def test_evaluate_runs_the_expert_on_rhobans_table(capsys):
    code = main(
        [
            "evaluate",
            "--strategies",
            "expert",
            "--layouts",
            "attack",
            "--kick-lengths",
            "4",
            "--games",
            "3",
            "--workers",
            "1",
            "--expert-table",
            str(RHOBAN_TABLE),
            "--json",
        ]
    )
    assert code == 0
    setups = json.loads(capsys.readouterr().out)["setups"]
    assert [s["strategy"] for s in setups] == ["expert"] and setups[0]["games"] == 3


@pytest.mark.parametrize(
    "text, message",
    [
        ("{not json", "is not JSON"),
        ("[1, 2]", "expected a JSON object"),
        ('{"accuracy": 0, "actions": []}', "'accuracy' must be a positive number"),
        ('{"accuracy": 0.2, "actions": []}', "'actions' must be a non-empty list"),
        ('{"accuracy": 0.2, "actions": [[0, 0, "classic", 0.1, 0]]}', r"actions\[0\] must be"),
        (
            '{"accuracy": 0.2, "actions": [[0, -1, "classic", 0.1, 0, -3]]}',
            "ix, iy must be integers",
        ),
        ('{"accuracy": 0.2, "actions": [[0, 0, 3, 0.1, 0, -3]]}', "kickName must be a string"),
        ('{"accuracy": 0.2, "actions": [[0, 0, "small", "x", 0, -3]]}', "finite numbers"),
        ('{"accuracy": 0.2, "actions": [[0, 0, "small", 0.1, -1, -3]]}', "tolerance must be >= 0"),
    ],
)
def test_corrupt_tables_are_named(tmp_path, text, message):
    p = tmp_path / "bad.json"
    p.write_text(text)
    with pytest.raises(ExpertTableError, match=message) as info:
        load_expert_table(p)
    assert str(info.value).startswith(f"expert_table: {p}")


def test_missing_table_file(tmp_path):
    with pytest.raises(ExpertTableError, match="cannot read"):
        load_expert_table(tmp_path / "none.json")
