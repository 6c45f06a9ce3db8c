"""kickplan validate: the pipeline (games, records, files, report, resume, backends).

These run the ``synthetic`` runner (no physics) so they are fast; the physics
game itself is in tests/test_validate_physics.py.
"""

from __future__ import annotations

import csv
import json
import math
import os

import pytest

from kickplan.cli.main import main
from sim_mujoco.validate import ValidateConfig, execute_game, game_seed, layout_games
from sim_mujoco.validate.backends import run_games
from sim_mujoco.validate.games import scenario_games

SPEC_OUTCOMES = {"goal", "interception", "fall", "timeout", "error", "out", "no_path"}


WALL_CLOCK_KEYS = {"wall_s", "plan_ms"}


def _strip(rec):
    """A record without what depends on the machine (wall-clock times)."""
    if isinstance(rec, dict):
        return {k: _strip(v) for k, v in rec.items() if k not in WALL_CLOCK_KEYS}
    if isinstance(rec, list):
        return [_strip(v) for v in rec]
    return rec


def _run(tmp_path, *extra, out="run"):
    d = tmp_path / out
    # One worker: the synthetic games play in this process (the default, one worker per
    # usable CPU, would spawn a process pool for games that take milliseconds).
    argv = ["validate", "--runner", "synthetic", "--out", str(d), "--seed", "5", "--workers", "1"]
    code = main([*argv, *extra])
    return code, d


def test_records_trajectories_and_report(tmp_path, capsys):
    code, d = _run(tmp_path, "--layouts", "attack", "--games", "3", "--kick-lengths", "4", "--json")
    assert code == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["results"].endswith("results.json")
    res = json.loads((d / "results.json").read_text())
    assert len(res["games"]) == 3
    n_traj = 0
    for g in res["games"]:
        assert g["outcome"] in SPEC_OUTCOMES
        assert g["runner"] == "synthetic"
        for k in g["kicks"]:
            for key in ("planned_length", "planned_direction_rad", "from", "rest", "trajectory"):
                assert key in k
            if k["trajectory"] is None:
                continue
            n_traj += 1
            p = d / k["trajectory"]
            assert p.name.startswith(g["game"] + "_")
            rows = list(csv.reader(p.open()))
            assert rows[0] == ["t", "x", "y"]
            t = [float(r[0]) for r in rows[1:]]
            assert t[0] == 0.0 and all(b > a for a, b in zip(t, t[1:]))
            assert max(b - a for a, b in zip(t, t[1:])) <= 1 / 50 + 1e-12
            # The analysis of each kick is in results.json.
            errs = k["analysis"]["time_errors"]
            assert {e["model"] for e in errs} >= {"constant", "deceleration"}
    assert n_traj >= 3
    report = (d / "report.md").read_text()
    assert report.startswith("> **SYNTHETIC RUN — no physics.**")
    for heading in ("Physics and 2D, per setup", "Ball timing", "Who reaches the ball first"):
        assert heading in report
    assert (d / "time_error.png").exists() and (d / "endpoints.png").exists()
    assert (d / "success.png").exists()
    setup = res["summary"]["setups"][0]
    assert setup["games"] == 3 and setup["twod_success_rate"] is not None


def test_layouts_are_the_evaluate_generators():
    from kickplan.game.layouts import make_layout

    specs = layout_games(["attack", "random"], 2, [2.0, 4.0], ["planning", "forward"], 7, 0.3)
    assert len(specs) == 2 * 2 * 2 * 2
    a = next(s for s in specs if s.game_id == "random-001-k2-forward")
    lay = make_layout("random", 1, seed=7, ball_offset=0.3)
    assert tuple(a.scenario["ball"]) == lay.ball
    assert a.scenario["kick_lengths"] == [2.0]
    assert a.seed == game_seed(7, "random-001-k2-forward")
    assert len({s.seed for s in specs}) == len(specs)


def test_scenario_files(tmp_path):
    from kickplan.data import EXAMPLE_SCENARIO, data_path

    src = data_path(EXAMPLE_SCENARIO)
    specs = scenario_games([src], None, ["planning"], 0)
    assert [s.game_id for s in specs] == [f"scenario-{src.stem.replace('_', '-')}-k4-planning"]
    code, d = _run(tmp_path, str(src))
    assert code == 0
    res = json.loads((d / "results.json").read_text())
    assert res["games"][0]["source"] == "scenario"


def test_a_failing_game_is_recorded_and_the_run_goes_on(tmp_path):
    d = tmp_path / "run"
    code = main(
        [
            "validate",
            "--runner",
            "module:test_validate_runners",
            "--out",
            str(d),
            "--games",
            "3",
            "--layouts",
            "attack",
        ]
    )
    assert code == 0
    res = json.loads((d / "results.json").read_text())
    by_id = {g["game"]: g for g in res["games"]}
    bad = by_id["attack-001-k4-planning"]
    assert bad["outcome"] == "error" and bad["cause"] == "physics_unstable"
    assert "BADQACC" in bad["error"]
    assert by_id["attack-000-k4-planning"]["outcome"] != "error"
    assert "physics_unstable" in (d / "report.md").read_text()


def test_resume_skips_finished_games(tmp_path):
    code, d = _run(tmp_path, "--layouts", "attack", "--games", "3")
    assert code == 0
    games = sorted((d / "games").glob("*.json"))
    assert len(games) == 3
    first = json.loads((d / "results.json").read_text())
    # Interrupted after two games: one record is missing.
    games[1].unlink()
    stamps = {p.name: p.stat().st_mtime_ns for p in (games[0], games[2])}
    assert main(["validate", "--resume", str(d)]) == 0
    for name, ns in stamps.items():
        assert (d / "games" / name).stat().st_mtime_ns == ns  # not replayed
    assert games[1].exists()
    again = json.loads((d / "results.json").read_text())
    assert [_strip(g) for g in again["games"]] == [_strip(g) for g in first["games"]]
    # Starting a new run over a finished one is refused.
    assert main(["validate", "--runner", "synthetic", "--out", str(d)]) == 2


def _play_all(specs, config, **kw):
    outs = {}
    run_games(specs, config, lambda o: outs.__setitem__(o.record["game"], o), **kw)
    return outs


def _same(a, b):
    assert set(a) == set(b)
    for gid in a:
        assert _strip(a[gid].record) == _strip(b[gid].record), gid
        ta, tb = a[gid].trajectories, b[gid].trajectories
        assert set(ta) == set(tb)
        for k in ta:
            assert (ta[k].x == tb[k].x).all() and (ta[k].t == tb[k].t).all()


def test_process_pool_gives_the_same_results():
    config = ValidateConfig(runner="synthetic")
    specs = layout_games(["attack"], 3, [4.0], ["planning"], 11, 0.3)
    _same(_play_all(specs, config), _play_all(specs, config, workers=2))


def test_a_dying_worker_is_recorded(monkeypatch):
    monkeypatch.setenv("KICKPLAN_TEST_CRASH", "1")
    config = ValidateConfig(runner="module:test_validate_runners")
    specs = layout_games(["attack"], 4, [4.0], ["planning"], 0, 0.3)
    outs = _play_all(specs, config, workers=2)
    assert len(outs) == 4
    dead = outs["attack-002-k4-planning"].record
    assert dead["outcome"] == "error" and dead["cause"] == "worker_died"
    assert outs["attack-003-k4-planning"].record["outcome"] != "error"


def _play_on_local_ray(specs, config):
    """The games on a Ray instance started (and shut down) for them."""
    ray = pytest.importorskip("ray", reason="ray is not installed (optional extra [ray])")
    try:
        return _play_all(specs, config, backend="ray", workers=1)
    finally:
        if ray.is_initialized():
            ray.shutdown()


def test_ray_backend_matches_local():
    config = ValidateConfig(runner="synthetic")
    specs = layout_games(["attack"], 2, [4.0], ["planning"], 3, 0.3)
    remote = _play_on_local_ray(specs, config)  # first: skips at once without ray
    local = _play_all(specs, config)
    _same(local, remote)


def test_bad_input_is_one_line_and_exit_2(tmp_path, capsys):
    assert (
        main(
            [
                "validate",
                "--runner",
                "synthetic",
                "--out",
                str(tmp_path / "x"),
                "--layouts",
                "nope",
                "--games",
                "1",
            ]
        )
        == 2
    )
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--layouts" in err[0] and "attack" in err[0]
    assert main(["validate", "--kick-lengths", "12", "--games", "1"]) == 2
    assert main(["validate", str(tmp_path / "missing.json")]) == 2
    assert main(["validate", "--resume", str(tmp_path / "nothing")]) == 2


def test_execute_game_records_a_game_that_cannot_start():
    spec = layout_games(["attack"], 1, [4.0], ["expert"], 0, 0.3)[0]
    out = execute_game(
        spec, ValidateConfig(runner="synthetic", expert_table="/nonexistent/table.json")
    )
    assert out.record["outcome"] == "error" and out.record["cause"] == "exception"
    assert "table.json" in out.record["error"]
    assert math.isfinite(out.record["wall_s"])
    # The same game with the packaged table plays.
    assert execute_game(spec, ValidateConfig(runner="synthetic")).record["outcome"] != "error"
    assert os.environ.get("KICKPLAN_TEST_CRASH") != "1"


def test_expert_plays_a_kick_length_no_table_ships_for():
    # Physics plans with the lengths the robot really kicks (3.4 m where 4 m is asked);
    # every expert game of such a run was an error until a table was built for it, as
    # `kickplan evaluate` builds one.
    from kickplan.game.expert_builder import expert_table_for
    from kickplan.game.expert_table import default_table_path

    assert default_table_path(3.4) is None
    spec = layout_games(["attack"], 1, [3.4], ["expert"], 0, 0.3)[0]
    record = execute_game(spec, ValidateConfig(runner="synthetic")).record
    assert record["outcome"] != "error", record["error"]
    assert expert_table_for(3.4) is expert_table_for(3.4)  # built once per process
    assert expert_table_for(3.4).meta["generator"]["kick_length"] == 3.4


# Slow (21 s on 2 cores): Ray's start-up plus two physics games. The default run keeps
# the synthetic Ray test above and the physics process-pool identity test.
@pytest.mark.slow
@pytest.mark.physics
def test_ray_backend_matches_local_under_physics(tmp_path):
    # A game played inside a Ray worker once came out ~1e-12 m off (placo's walk drew
    # noise from the process's rand(), see sim_mujoco/README.md); now the Ray worker
    # plays it itself and the records match.
    scenario = tmp_path / "short.json"
    scenario.write_text(
        '{"ball": [0.0, 0.0], "teammates": [[-0.3, 0.0], [1.5, 1.0]],'
        ' "opponents": [[2.0, -0.5], [4.3, 0.0]], "kick_lengths": [2.0],'
        ' "opponent_goalkeeper": 1}'
    )
    config = ValidateConfig(time_cap=8.0)
    specs = scenario_games([scenario], None, ["planning"], 0)
    remote = _play_on_local_ray(specs, config)  # first: skips at once without ray
    local = _play_all(specs, config)
    (game,) = local.values()
    assert game.record["kicks"], "the game should have a kick to compare"
    _same(local, remote)
