"""`kickplan evaluate` end to end, determinism, bad input and worker faults."""

from __future__ import annotations

import json
import os
import time

import pytest

from kickplan import BallModel
from kickplan.cli.main import main
from kickplan.game import evaluation
from kickplan.game.evaluation import EvalConfig, WorkerDied, run_tasks, summarize, wilson_interval

SPEC_KEYS = {
    "layout",
    "kick_length",
    "strategy",
    "games",
    "success_rate",
    "time_s",
    "kicks",
    "possession",
    "intersected",
}


def run_json(capsys, *args):
    code = main(["evaluate", *args, "--json"])
    captured = capsys.readouterr()
    return code, (json.loads(captured.out) if code == 0 else None), captured.err


def test_small_evaluation_end_to_end(tmp_path, capsys):
    out = tmp_path / "eval"
    code, summary, _ = run_json(capsys, "--games", "2", "--seed", "4", "--out", str(out))
    assert code == 0
    setups = summary["setups"]
    assert len(setups) == 2 * 2 * 5  # the paper's four strategies and team
    assert [(s["layout"], s["kick_length"], s["strategy"]) for s in setups[:6]] == [
        ("random", 2.0, "planning"),
        ("random", 2.0, "reactive"),
        ("random", 2.0, "forward"),
        ("random", 2.0, "expert"),
        ("random", 2.0, "team"),
        ("random", 4.0, "planning"),
    ]
    for s in setups:
        assert set(s) >= SPEC_KEYS and s["games"] == 2
        assert 0.0 <= s["success_rate"] <= 1.0
        if s["successes"] == 0:
            assert s["time_s"] is None and s["kicks"] is None and s["possession"] is None
    for name in (
        "results.json",
        "results.jsonl",
        "summary.json",
        "table.md",
        "success.png",
        "game_planning_vs_expert.png",
        "paired.md",
    ):
        assert (out / name).stat().st_size > 0, name
    doc = json.loads((out / "results.json").read_text())
    assert doc["complete"] and len(doc["games"]) == 40 and len(doc["layouts"]) == 4
    assert doc["layouts"][0]["opponent_goalkeeper"] == 3
    assert len((out / "results.jsonl").read_text().splitlines()) == 40
    table = (out / "table.md").read_text()
    assert table.index("## Kick length 4 m") < table.index("## Kick length 2 m")


def test_results_do_not_depend_on_workers(capsys):
    args = ("--games", "3", "--seed", "9", "--layouts", "attack", "--kick-lengths", "4")
    _, one, _ = run_json(capsys, *args, "--workers", "1")
    _, two, _ = run_json(capsys, *args, "--workers", "2")
    one.pop("wall_s"), two.pop("wall_s")
    assert one == two
    _, other, _ = run_json(
        capsys,
        *args[:-4],
        "--seed",
        "10",
        "--layouts",
        "attack",
        "--kick-lengths",
        "4",
        "--workers",
        "1",
    )
    other.pop("wall_s")
    assert other != one


@pytest.mark.parametrize(
    "args, message",
    [
        (
            ["--strategies", "planning,greedy"],
            "--strategies: unknown strategy 'greedy'; choose planning, reactive, forward, expert",
        ),
        (["--layouts", "corner"], "--layouts: unknown layout 'corner'; choose random, attack"),
        (["--games", "0"], "--games: must be >= 1, got 0"),
        (["--kick-lengths", "4,x"], "--kick-lengths: expected a number, got 'x'"),
        (["--kick-lengths", "12"], "--kick-lengths: kick length 12.0 m is outside [0.2, 9.0] m"),
        (["--workers", "0"], "--workers: must be >= 1, got 0"),
        (["--expert-table", "/nonexistent/table.json"], "--expert-table: no such file"),
        (["--ball-model", "wobbly"], "--ball-model: 'wobbly' is neither"),
    ],
)
def test_bad_input_is_one_line_exit_2(capsys, args, message):
    code = main(["evaluate", "--games", "1", *args])
    err = capsys.readouterr().err
    assert code == 2
    assert err.startswith(f"kickplan evaluate: error: {message}")
    assert err.count("\n") == 1 and "Traceback" not in err


def test_corrupt_expert_table_is_reported(tmp_path, capsys):
    bad = tmp_path / "bad.json"
    bad.write_text('{"accuracy": 0.2, "actions": [[0, 0]]}')
    code = main(["evaluate", "--games", "1", "--expert-table", str(bad)])
    err = capsys.readouterr().err
    assert code == 2 and f"expert_table: {bad}: actions[0] must be" in err


def _dying_make_policy(name, kick_length, params=None, field=None, expert_table=None):
    from kickplan.game.strategies import make_policy

    if name == "forward":

        def die(state):
            time.sleep(1.0)  # let the other worker's games finish first
            os._exit(3)

        return die
    return make_policy(name, kick_length, params, expert_table=expert_table)


def test_worker_death_keeps_finished_games(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(evaluation, "make_policy", _dying_make_policy)
    out = tmp_path / "eval"
    code = main(
        [
            "evaluate",
            "--strategies",
            "planning,forward",
            "--layouts",
            "random",
            "--kick-lengths",
            "4",
            "--games",
            "30",
            "--workers",
            "2",
            "--out",
            str(out),
        ]
    )
    err = capsys.readouterr().err
    assert code == 2
    assert "kickplan evaluate: error: workers: a worker process died;" in err
    doc = json.loads((out / "results.json").read_text())
    assert not doc["complete"] and doc["games_planned"] == 60
    kept = doc["games"]
    assert kept and all(g["strategy"] == "planning" for g in kept)
    assert len((out / "results.jsonl").read_text().splitlines()) == len(kept)


def test_worker_death_through_the_api(monkeypatch):
    monkeypatch.setattr(evaluation, "make_policy", _dying_make_policy)
    cfg = EvalConfig(
        strategies=("planning", "forward"), layouts=("random",), kick_lengths=(4.0,), games=4
    )
    seen = []
    with pytest.raises(WorkerDied, match="games had finished and are kept"):
        run_tasks(cfg, workers=2, on_result=seen.append, chunk=4)
    assert all(r["strategy"] == "planning" for r in seen)


def test_summary_statistics():
    cfg = EvalConfig(strategies=("forward",), layouts=("random",), kick_lengths=(2.0,), games=6)
    records = run_tasks(cfg, workers=1)
    s = summarize(records, cfg)["setups"][0]
    won = [r for r in records if r["success"]]
    assert s["success_rate"] == len(won) / 6
    assert s["intersected"] == pytest.approx(sum(r["intersected"] for r in records) / 6)
    if won:
        assert s["kicks"] == pytest.approx(sum(r["kicks"] for r in won) / len(won))
    lo, hi = wilson_interval(63, 100)
    assert (round(lo, 4), round(hi, 4)) == (0.5322, 0.7182)
    assert wilson_interval(0, 10)[0] == 0.0
    assert wilson_interval(10, 10)[1] == pytest.approx(1.0)


def test_ball_model_option_reaches_the_simulator(tmp_path, capsys):
    args = (
        "--games",
        "2",
        "--layouts",
        "random",
        "--kick-lengths",
        "4",
        "--strategies",
        "forward",
        "--workers",
        "1",
    )
    runs = {}
    for model in ("constant", "deceleration"):
        out = tmp_path / model
        _, summary, _ = run_json(capsys, *args, "--ball-model", model, "--out", str(out))
        assert summary["setups"][0]["games"] == 2
        runs[model] = json.loads((out / "results.json").read_text())
    assert runs["deceleration"]["config"]["ball_model"] == {
        "type": "deceleration",
        "deceleration": 0.5,
    }
    # Both games are one 4 m kick that crosses the goal line mid-roll: at the constant
    # 1 m/s the goal comes after s seconds for a goal line s metres away; a decelerating
    # ball (2 m/s off the foot) gets there sooner, at the deceleration model's time for s.
    # The same times in both runs would mean --ball-model never reached the simulator.
    decelerating = BallModel("deceleration", deceleration=0.5)
    pairs = list(zip(runs["constant"]["games"], runs["deceleration"]["games"]))
    assert len(pairs) == 2
    for c, d in pairs:
        assert (c["outcome"], c["kicks"]) == (d["outcome"], d["kicks"]) == ("goal", 1)
        assert c["layout_index"] == d["layout_index"]
        s = c["time_s"] * 1.0  # the roll's distance to the goal line [m]
        assert d["time_s"] == pytest.approx(decelerating.travel_time(4.0, s), rel=1e-9)
        assert d["time_s"] < c["time_s"]
