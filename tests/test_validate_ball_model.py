"""The ball-model loop: validate's trajectories -> ``calibrate ball --from`` -> ``--ball-model``.

The trajectories are synthetic (constant deceleration, no physics) and written
where ``kickplan validate`` writes them, so this is fast.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from kickplan.cli.main import main
from kickplan.timing import Trajectory, write_trajectory_csv

DECELERATION = 0.4  # [m/s²] of the synthetic turf


def _roll(length: float, cut: float | None = None, rate: float = 100.0) -> Trajectory:
    """A ball decelerating to rest after ``length`` [m] (along +x), then still for 0.5 s;
    ``cut``: the recording stops at that time [s], the ball still moving (a touch)."""
    v0 = math.sqrt(2 * DECELERATION * length)
    t_stop = v0 / DECELERATION
    t = np.arange(0.0, t_stop + 0.5, 1.0 / rate)
    if cut is not None:
        t = t[t <= cut]
    tt = np.minimum(t, t_stop)
    s = v0 * tt - 0.5 * DECELERATION * tt**2
    return Trajectory(t, -2.0 + s, 0.5 + 0.0 * s)


@pytest.fixture
def ball_model(tmp_path, capsys):
    run = tmp_path / "run"
    for k, length in enumerate((1.0, 1.6, 2.2, 2.7)):
        write_trajectory_csv(run / "trajectories" / f"game-{k}_0.csv", _roll(length))
    # A kick a robot stopped after 1 s: not a free roll, left out of the fit.
    write_trajectory_csv(run / "trajectories" / "game-9_0.csv", _roll(2.7, cut=1.0))
    out = tmp_path / "ball"
    assert main(["calibrate", "ball", "--from", str(run), "--out", str(out), "--json"]) == 0
    result = json.loads(capsys.readouterr().out)
    return out / "ball_model.json", result


def test_calibrate_from_a_run_fits_only_rolls_that_came_to_rest(ball_model):
    _, result = ball_model
    assert result["launches"]["count"] == 4
    assert result["launches"]["skipped_not_at_rest"] == 1
    assert result["models"]["deceleration"]["deceleration"] == pytest.approx(DECELERATION, rel=0.02)


def test_game_records_pick_the_free_rolls(tmp_path, capsys):
    run = tmp_path / "run"
    kicks = []
    for k, (length, ended) in enumerate(((1.0, "rest"), (2.0, "rest"), (2.5, "touch"))):
        # The touched one is at rest in its file, yet its record says a robot stopped it.
        write_trajectory_csv(run / "trajectories" / f"g_{k}.csv", _roll(length))
        kicks.append({"trajectory": f"trajectories/g_{k}.csv", "ended_by": ended})
    (run / "games").mkdir()
    (run / "games" / "g.json").write_text(json.dumps({"game": "g", "kicks": kicks}))
    assert (
        main(["calibrate", "ball", "--from", str(run), "--out", str(tmp_path / "b"), "--json"]) == 0
    )
    launches = json.loads(capsys.readouterr().out)["launches"]
    assert launches["count"] == 2 and launches["skipped_not_at_rest"] == 1


def test_plan_evaluate_and_validate_take_the_fitted_file(ball_model, tmp_path, capsys):
    from kickplan.data import EXAMPLE_SCENARIO, data_path

    path, result = ball_model
    planner_type = result["planner"]["type"]
    assert planner_type in ("deceleration", "deceleration_drag")

    example = str(data_path(EXAMPLE_SCENARIO))
    assert main(["plan", example, "--json"]) == 0
    constant = json.loads(capsys.readouterr().out)
    assert main(["plan", example, "--json", "--ball-model", str(path)]) == 0
    fitted = json.loads(capsys.readouterr().out)
    assert fitted["status"] == "ok" and fitted["cost"] != pytest.approx(constant["cost"])

    ev = tmp_path / "ev"
    args = ["--games", "1", "--layouts", "random", "--kick-lengths", "2", "--strategies"]
    args += ["forward", "--workers", "1", "--json", "--out", str(ev), "--ball-model", str(path)]
    assert main(["evaluate", *args]) == 0
    capsys.readouterr()
    assert json.loads((ev / "results.json").read_text())["config"]["ball_model"]["type"] == (
        planner_type
    )

    va = tmp_path / "va"
    args = ["--runner", "synthetic", "--layouts", "attack", "--games", "1", "--out", str(va)]
    args += ["--ball-model", str(path), "--compare-model", str(path), "--json"]
    assert main(["validate", *args]) == 0
    summary = json.loads(capsys.readouterr().out)
    models = {m["name"]: m for m in summary["models"]}
    assert {"constant", "planner", "deceleration", "fitted_constant"} <= set(models)
    # The file's planner model is the planner's: listed once, under "planner".
    assert {"fitted", "fitted_deceleration"} <= set(models["planner"]["same_as"])
    assert models["planner"]["type"] == planner_type
    assert {e["model"] for e in summary["time_errors"].values()} >= {"constant", "planner"}
    assert set(summary["reach"]["models"]) >= {"constant", "planner", "physics_ball"}
