"""`kickplan plan` (SPEC §4): JSON output, errors, --batch, determinism, --plot, import hygiene."""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import pytest
import reference_graph as ref
from conftest import SPEC_EXAMPLE

from kickplan.cli.main import main

SPEC_KEYS = {"status", "cost", "kicks", "expanded", "plan_ms"}
SPEC_KICK_KEYS = {"from", "to", "length", "time", "first", "intersects", "goal"}
KICKPLAN = [sys.executable, "-m", "kickplan"]
CONSOLE_SCRIPT = Path(sys.executable).with_name("kickplan")


def _write(tmp_path: Path, d: dict, name: str = "scenario.json") -> Path:
    path = tmp_path / name
    path.write_text(json.dumps(d))
    return path


def _without_plan_ms(text: str) -> str:
    return re.sub(r'"plan_ms": [0-9.eE+-]+', '"plan_ms": X', text)


def _assert_one_line_error(rc: int, out: str, err: str, names: tuple[str, ...]) -> None:
    assert rc == 2
    assert out == ""
    lines = err.splitlines()
    assert len(lines) == 1, err
    assert "Traceback" not in err
    assert any(n in lines[0] for n in names), (names, lines[0])


def test_json_output_of_the_spec_example(tmp_path, capsys) -> None:
    rc = main(["plan", str(_write(tmp_path, SPEC_EXAMPLE)), "--heuristic", "admissible", "--json"])
    out = capsys.readouterr().out
    assert rc == 0
    assert len(out.splitlines()) == 1
    d = json.loads(out)
    assert set(d) >= SPEC_KEYS
    assert d["status"] == "ok"
    assert d["cost"] == pytest.approx(8.469803902718557, abs=1e-12)
    assert isinstance(d["expanded"], int) and d["expanded"] >= 1
    assert isinstance(d["plan_ms"], float) and d["plan_ms"] >= 0
    assert len(d["kicks"]) == 2
    for k in d["kicks"]:
        assert set(k) >= SPEC_KICK_KEYS
    assert [k["goal"] for k in d["kicks"]] == [False, True]
    assert d["kicks"][1]["to"] == pytest.approx([5.050000000000001, 0.25], abs=1e-12)
    ref.check_plan(d, ref.problem_from_dict(SPEC_EXAMPLE))
    # Floats at full precision, as repr writes them.
    assert repr(d["cost"]) in out and repr(d["kicks"][0]["time"]) in out


@pytest.mark.parametrize("heuristic", ["paper", "admissible", "zero"])
def test_every_heuristic_and_the_human_output(tmp_path, capsys, heuristic: str) -> None:
    path = str(_write(tmp_path, SPEC_EXAMPLE))
    assert main(["plan", path, "--heuristic", heuristic, "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    ref.check_plan(d, ref.problem_from_dict(SPEC_EXAMPLE))
    assert main(["plan", path, "--heuristic", heuristic]) == 0
    text = capsys.readouterr().out
    assert "cost" in text and "GOAL" in text


def test_example_flag_plans_the_bundled_scenario(capsys) -> None:
    assert main(["plan", "--example", "--json", "--heuristic", "admissible"]) == 0
    assert json.loads(capsys.readouterr().out)["cost"] == pytest.approx(
        8.469803902718557, abs=1e-12
    )


def test_ball_model_option(tmp_path, capsys) -> None:
    path = str(_write(tmp_path, SPEC_EXAMPLE))
    assert (
        main(["plan", path, "--json", "--heuristic", "admissible", "--ball-model", "deceleration"])
        == 0
    )
    d = json.loads(capsys.readouterr().out)
    decel = ref.bad_scenario(
        {"params": {"ball_model": "deceleration", "deceleration": 0.5}}, SPEC_EXAMPLE
    )
    p = ref.problem_from_dict(decel)
    ref.check_plan(d, p)
    assert d["cost"] == pytest.approx(ref.optimal_cost(p), abs=1e-9)
    model = tmp_path / "ball_model.json"
    model.write_text(json.dumps({"type": "constant", "ball_speed": 2.0}))
    assert (
        main(["plan", path, "--json", "--heuristic", "admissible", "--ball-model", str(model)]) == 0
    )
    d = json.loads(capsys.readouterr().out)
    fast = ref.bad_scenario({"params": {"ball_speed": 2.0}}, SPEC_EXAMPLE)
    ref.check_plan(d, ref.problem_from_dict(fast))
    rc = main(["plan", path, "--ball-model", str(tmp_path / "nope.json")])
    err = capsys.readouterr()
    _assert_one_line_error(rc, err.out, err.err, ("--ball-model",))


@pytest.mark.parametrize(
    "change,fields", [c[1:] for c in ref.BAD_SCENARIOS], ids=[c[0] for c in ref.BAD_SCENARIOS]
)
def test_bad_scenario_exits_2_with_one_line(tmp_path, capsys, change: dict, fields: tuple) -> None:
    path = _write(tmp_path, ref.bad_scenario(change, SPEC_EXAMPLE))
    rc = main(["plan", str(path), "--json"])
    cap = capsys.readouterr()
    _assert_one_line_error(rc, cap.out, cap.err, fields)


@pytest.mark.parametrize("content", [b"{not json", b"", b"\xff\xfe\x00\x01", b"[1, 2]", b'"ball"'])
def test_a_file_that_is_not_a_scenario_object(tmp_path, capsys, content: bytes) -> None:
    path = tmp_path / "broken.json"
    path.write_bytes(content)
    rc = main(["plan", str(path)])
    cap = capsys.readouterr()
    _assert_one_line_error(rc, cap.out, cap.err, (str(path), "scenario"))


def test_a_missing_file(tmp_path, capsys) -> None:
    path = tmp_path / "missing.json"
    rc = main(["plan", str(path)])
    cap = capsys.readouterr()
    _assert_one_line_error(rc, cap.out, cap.err, (str(path),))


@pytest.mark.parametrize(
    "name,content,field",
    [
        ("notjson", "this is not JSON", "notjson.json"),
        ("nan-ball", json.dumps(ref.bad_scenario({"ball": [ref.NAN, 0.0]}, SPEC_EXAMPLE)), "ball"),
        (
            "no-teammates",
            json.dumps(ref.bad_scenario({"teammates": []}, SPEC_EXAMPLE)),
            "teammates",
        ),
        (
            "long-kick",
            json.dumps(ref.bad_scenario({"kick_lengths": [12.0]}, SPEC_EXAMPLE)),
            "kick_lengths[0]",
        ),
    ],
)
def test_errors_through_the_console_script(tmp_path, name: str, content: str, field: str) -> None:
    path = tmp_path / f"{name}.json"
    path.write_text(content)
    exe = [str(CONSOLE_SCRIPT)] if CONSOLE_SCRIPT.exists() else KICKPLAN
    r = subprocess.run(
        [*exe, "plan", str(path), "--json"], capture_output=True, text=True, timeout=60
    )
    _assert_one_line_error(r.returncode, r.stdout, r.stderr, (field,))


def _batch_lines() -> list[str]:
    good = [json.dumps(d) for _, d in ref.default_field_scenarios()[:4]]
    bad = json.dumps(ref.bad_scenario({"ball": [9.0, 0.0]}, SPEC_EXAMPLE))
    return [good[0], good[1], bad, "{oops", good[2], "", good[3]]


def test_batch_with_bad_lines_in_the_middle(tmp_path, capsys) -> None:
    lines = _batch_lines()
    batch = tmp_path / "batch.jsonl"
    batch.write_text("\n".join(lines) + "\n")
    rc = main(["plan", "--batch", str(batch), "--json", "--heuristic", "admissible"])
    cap = capsys.readouterr()
    assert rc == 2
    assert "Traceback" not in cap.err
    out = [json.loads(x) for x in cap.out.splitlines()]
    inputs = [x for x in lines if x.strip()]
    assert len(out) == len(inputs) == 6
    assert [o["status"] for o in out] == ["ok", "ok", "error", "error", "ok", "ok"]
    assert set(out[2]) >= {"status", "error"} and "ball" in out[2]["error"]
    assert "line 3" in out[2]["error"] and "line 4" in out[3]["error"]
    # Each good line is planned exactly as on its own.
    for text, result in zip(inputs, out):
        if result["status"] != "ok":
            continue
        d = json.loads(text)
        p = ref.problem_from_dict(d)
        ref.check_plan(result, p)
        assert result["cost"] == pytest.approx(ref.optimal_cost(p), abs=1e-9)
        single = tmp_path / "one.json"
        single.write_text(text)
        assert main(["plan", str(single), "--json", "--heuristic", "admissible"]) == 0
        alone = json.loads(capsys.readouterr().out)
        alone.pop("plan_ms"), result.pop("plan_ms")
        assert alone == result


def test_batch_of_good_lines_exits_0(tmp_path, capsys) -> None:
    batch = tmp_path / "good.jsonl"
    batch.write_text("\n".join(json.dumps(d) for _, d in ref.default_field_scenarios()[:3]) + "\n")
    assert main(["plan", "--batch", str(batch), "--json"]) == 0
    assert [json.loads(x)["status"] for x in capsys.readouterr().out.splitlines()] == ["ok"] * 3


def test_output_is_deterministic_except_plan_ms(tmp_path, capsys) -> None:
    lines = _batch_lines()
    batch = tmp_path / "batch.jsonl"
    batch.write_text("\n".join(lines) + "\n")
    runs = []
    for _ in range(2):
        main(["plan", "--batch", str(batch), "--json"])
        runs.append(_without_plan_ms(capsys.readouterr().out))
    r = subprocess.run(
        [*KICKPLAN, "plan", "--batch", "-", "--json"],
        input=batch.read_text(),
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert r.returncode == 2
    runs.append(_without_plan_ms(r.stdout))
    assert runs[0] == runs[1] == runs[2]
    assert runs[0].count('"plan_ms": X') == 4
    single = _write(tmp_path, SPEC_EXAMPLE)
    outs = []
    for _ in range(2):
        main(["plan", str(single), "--json"])
        outs.append(_without_plan_ms(capsys.readouterr().out))
    assert outs[0] == outs[1]


def test_help_mentions_the_options(capsys) -> None:
    with pytest.raises(SystemExit) as exc:
        main(["plan", "--help"])
    assert exc.value.code == 0
    text = capsys.readouterr().out
    for option in ("--heuristic", "--json", "--batch", "paper", "admissible", "zero"):
        assert option in text


@pytest.mark.skipif(
    not (Path(__file__).parents[1] / "kickplan" / "plot.py").exists(),
    reason="kickplan/plot.py absent",
)
def test_plot_writes_a_png(tmp_path, capsys) -> None:
    out = tmp_path / "plan.png"
    assert main(["plan", str(_write(tmp_path, SPEC_EXAMPLE)), "--plot", str(out)]) == 0
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert str(out) in capsys.readouterr().out


HYGIENE = """
import sys
import kickplan, kickplan.planner, kickplan.cli.main
kickplan.cli.main.build_parser()
from kickplan.cli.main import main
assert main(["plan", "--example", "--json"]) == 0
heavy = sorted(m for m in sys.modules if m.split(".")[0] in ("mujoco", "placo", "matplotlib"))
print("HEAVY", heavy, file=sys.stderr)
"""


def test_planning_never_imports_physics() -> None:
    r = subprocess.run([sys.executable, "-c", HYGIENE], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    heavy = r.stderr.strip().splitlines()[-1]
    assert "mujoco" not in heavy and "placo" not in heavy, heavy
    assert "matplotlib" not in heavy, "matplotlib only for --plot"
