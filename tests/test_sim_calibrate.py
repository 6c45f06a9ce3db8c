"""``kickplan calibrate ball``: JSON keys, the configured deceleration recovered, --from, errors."""

from __future__ import annotations

import json

import pytest

pytest.importorskip("mujoco")

from kickplan.ballmodel import load_ball_model  # noqa: E402
from kickplan.cli.main import main  # noqa: E402

pytestmark = pytest.mark.physics

FAST = ["--speeds", "1,2.5,4", "--directions", "1"]


@pytest.fixture(scope="module")
def calibration(tmp_path_factory):
    out = tmp_path_factory.mktemp("cal")
    import contextlib
    import io

    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        code = main(["calibrate", "ball", "--json", "--out", str(out), "--seed", "1", *FAST])
    assert code == 0
    return out, json.loads(buf.getvalue())


def test_json_has_the_spec_keys_and_recovers_the_deceleration(calibration):
    _, result = calibration
    assert result["configured_deceleration"] == 0.5
    assert result["fitted_deceleration"] == pytest.approx(0.5, rel=0.03)
    assert set(result["models"]) >= {"constant", "deceleration", "drag", "deceleration_drag"}
    for m in result["models"].values():
        assert m["errors"]["time_rmse_s"] >= 0
    assert result["planner"]["type"] in ("deceleration", "deceleration_drag")
    assert set(result["kicks"]) == {"2", "4"}
    for kick in result["kicks"].values():
        row = next(r for r in kick["by_fraction"] if r["fraction"] == 0.75)
        assert set(row["time_predicted_s"]) >= {
            "constant_default_speed",
            "constant_best_speed_for_this_length",
        }


def test_ball_model_file_loads_for_the_planner_and_plot_exists(calibration):
    out, result = calibration
    model = load_ball_model(out / "ball_model.json")
    assert model.kind == result["planner"]["type"]
    assert (out / "ball_fit.png").stat().st_size > 10_000
    assert len(list((out / "trajectories").glob("*.csv"))) == 3 + 2


def test_from_dir_fits_recorded_csv_trajectories(calibration, tmp_path, capsys):
    src, result = calibration
    assert main(["calibrate", "ball", "--from", str(src), "--out", str(tmp_path), "--json"]) == 0
    again = json.loads(capsys.readouterr().out)
    assert again["launches"]["source"].endswith("trajectories")
    assert again["fitted_deceleration"] == pytest.approx(result["fitted_deceleration"], rel=0.01)


def test_from_dir_without_trajectories_is_an_input_error(tmp_path, capsys):
    assert main(["calibrate", "ball", "--from", str(tmp_path), "--out", str(tmp_path)]) == 2
    assert capsys.readouterr().err == (
        f"kickplan calibrate ball: error: from: no trajectories in {tmp_path / 'trajectories'} "
        "(*.csv with header t,x,y)\n"
    )


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--deceleration", "0"], "--deceleration: must be > 0, got 0"),
        (["--speeds", "1,-2"], "--speeds: must be > 0, got -2"),
        (["--speeds", "1,50"], "--speeds: must be <= 20, got 50"),
        (["--directions", "0"], "--directions: must be >= 1, got 0"),
    ],
)
def test_bad_options_exit_2(tmp_path, capsys, args, message):
    assert main(["calibrate", "ball", "--out", str(tmp_path), *args]) == 2
    assert capsys.readouterr().err == f"kickplan calibrate ball: error: {message}\n"


def test_seed_picks_the_launch_directions(calibration, tmp_path, capsys):
    _, first = calibration
    assert first["seed"] == 1
    assert main(["calibrate", "ball", "--json", "--out", str(tmp_path), "--seed", "2", *FAST]) == 0
    other = json.loads(capsys.readouterr().out)
    assert other["launches"]["directions_rad"] != first["launches"]["directions_rad"]
    assert other["fitted_deceleration"] == pytest.approx(0.5, rel=0.03)


def test_progress_bar_on_a_terminal(tmp_path):
    """A tqdm bar on stderr when it is a terminal (a pseudo-terminal here)."""
    import fcntl
    import os
    import pty
    import struct
    import subprocess
    import sys
    import termios

    leader, follower = pty.openpty()
    # A terminal 100 columns wide: tqdm draws nothing on a 0-column one.
    fcntl.ioctl(follower, termios.TIOCSWINSZ, struct.pack("HHHH", 24, 100, 0, 0))
    code = "import sys; from kickplan.cli.main import main; sys.exit(main(sys.argv[1:]))"
    args = ["calibrate", "ball", "--out", str(tmp_path), "--speeds", "1,2", "--directions", "1"]
    proc = subprocess.run(
        [sys.executable, "-c", code, *args],
        stdout=subprocess.PIPE,
        stderr=follower,
        timeout=120,
    )
    os.close(follower)
    chunks = []
    while True:
        try:
            data = os.read(leader, 65536)
        except OSError:  # the terminal closes once the child has gone
            break
        if not data:
            break
        chunks.append(data)
    os.close(leader)
    assert proc.returncode == 0
    bar = b"".join(chunks).decode(errors="replace")
    assert "launches" in bar and "100%" in bar
    assert "fitted" in proc.stdout.decode()
