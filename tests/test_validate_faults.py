"""kickplan validate under MuJoCo: a game's own failure is recorded with its cause, the run goes on.

Each test plays (at most) the first simulated second of a real physics game;
bad input to the command is a one-line error and exit code 2.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from kickplan.cli.main import main
from sim_mujoco.validate import GameSpec, ValidateConfig, execute_game

pytestmark = pytest.mark.physics

#: Our kicker 2 m behind the ball, nobody near: a long walk before any kick.
FAR_KICKER = {
    "ball": [0.0, 0.0],
    "teammates": [[-2.0, 0.0]],
    "opponents": [[3.5, 2.5]],
    "kick_lengths": [2.0],
}
#: Our robot standing on the ball: MuJoCo cannot stage it.
ROBOT_ON_BALL = {
    "ball": [0.0, 0.0],
    "teammates": [[0.05, 0.0]],
    "opponents": [[3.5, 2.5]],
    "kick_lengths": [2.0],
}


def _spec(scenario: dict, game_id: str = "scenario-fault-k2-planning") -> GameSpec:
    return GameSpec(
        game_id=game_id,
        source="scenario",
        index=0,
        kick_length=2.0,
        strategy="planning",
        scenario=scenario,
        seed=1,
        origin="test",
    )


def test_a_game_that_cannot_be_staged_is_recorded():
    # What a generated layout with a robot on the ball gives: a record, the run goes on.
    rec = execute_game(_spec(ROBOT_ON_BALL), ValidateConfig()).record
    assert rec["outcome"] == "error" and rec["cause"] == "staging"
    assert "ball" in rec["error"]
    # The 2D twin still played the layout (it has no bodies to overlap).
    assert rec["twod"]["outcome"] in {"goal", "interception", "out", "timeout", "no_path"}


def test_a_scenario_file_that_cannot_be_staged_is_one_line_and_exit_2(tmp_path, capsys):
    # A file the user gave is input to fix: said before the run, nothing written.
    scen = tmp_path / "robot_on_ball.json"
    scen.write_text(json.dumps(ROBOT_ON_BALL))
    out = tmp_path / "run"
    assert main(["validate", str(scen), "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(
        f"kickplan validate: error: {scen}: cannot be staged in physics: teammates[0]: "
    ), err
    assert "overlaps the ball" in err[0]
    assert not out.exists()


def test_a_controller_timeout_is_recorded():
    config = ValidateConfig(approach_timeout=0.5, time_cap=5.0)
    rec = execute_game(_spec(FAR_KICKER), config).record
    assert rec["outcome"] == "error" and rec["cause"] == "controller_timeout"
    assert "approach" in rec["error"]


def test_an_unstable_model_is_recorded(monkeypatch):
    """A state that turns non-finite mid-game (as a diverging model does) is caught by the
    world's check on the next step and becomes the game's cause."""
    from sim_mujoco import world as world_module

    real_step = world_module.World.step

    def diverging_step(self, n=1):
        if self.time > 0.2:
            self.data.qvel[:] = np.nan
        real_step(self, n)

    monkeypatch.setattr(world_module.World, "step", diverging_step)
    rec = execute_game(_spec(FAR_KICKER), ValidateConfig(time_cap=5.0)).record
    assert rec["outcome"] == "error" and rec["cause"] == "physics_unstable"
    assert "physics unstable" in rec["error"]


@pytest.mark.parametrize(
    ("args", "field"),
    [
        (["--workers", "0"], "--workers"),
        (["--ball-model", "/nonexistent/ball_model.json"], "ball-model"),
        (["--compare-model", "/nonexistent/ball_model.json"], "--compare-model"),
        (["--record-hz", "10"], "--record-hz"),
        (["--wall-limit", "0"], "--wall-limit"),
        (["--approach-timeout", "-1"], "--approach-timeout"),
        (["--strategies", "dribble"], "--strategies"),
        (["--games", "0"], "--games"),
    ],
)
def test_unusable_input_is_one_line_and_exit_2(tmp_path, capsys, args, field):
    code = main(["validate", "--out", str(tmp_path / "x"), "--layouts", "attack", *args])
    assert code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and field in err[0], err
    assert not (tmp_path / "x" / "games").exists()  # nothing was played


def test_unknown_gl_backend_with_video_is_one_line_and_exit_2(tmp_path, capsys, monkeypatch):
    monkeypatch.setenv("MUJOCO_GL", "bogus")
    out = tmp_path / "x"
    args = ["--out", str(out), "--layouts", "attack", "--games", "1", "--video"]
    assert main(["validate", *args]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "MUJOCO_GL=bogus" in err[0], err
    assert not out.exists()
