"""``kickplan calibrate kick``: SPEC section 6 keys, the written table, the shipped one, errors."""

from __future__ import annotations

import contextlib
import io
import json

import pytest

pytest.importorskip("mujoco")

from controllers.kick_table import DEFAULT_KICK_TABLE, FORMAT, KickTable  # noqa: E402
from kickplan.cli.main import main  # noqa: E402

SPEC_KEYS = {"length", "trials", "distance_mean", "distance_std", "direction_std_deg", "falls"}


def _run(argv: list[str]) -> tuple[int, str]:
    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        code = main(["calibrate", "kick", *argv])
    return code, buf.getvalue()


@pytest.fixture(scope="module")
def tiny_calibration(tmp_path_factory):
    """Two strengths, one kick each, one wanted length: about 2 s of physics."""
    out = tmp_path_factory.mktemp("kick")
    code, text = _run(
        ["--strengths", "0.5,1.0", "--trials", "1", "--length", "1.5", "--out", str(out), "--json"]
    )
    assert code == 0
    return out, json.loads(text)


@pytest.mark.physics
def test_json_has_the_spec_keys_for_the_wanted_length(tiny_calibration) -> None:
    _, result = tiny_calibration
    assert set(result) >= SPEC_KEYS
    assert result["length"] == 1.5 and result["trials"] == 1
    assert result["falls"] == 0
    # Strength 0.5 kicks well under 1.5 m and strength 1 well over: the table's
    # interpolated strength must land within 30 % of the wanted length.
    assert result["distance_mean"] == pytest.approx(1.5, rel=0.3)
    assert [r["strength"] for r in result["rows"]] == [0.5, 1.0]
    assert result["rows"][0]["distance_mean"] < 1.5 < result["rows"][1]["distance_mean"]
    # Aimed by the table's mean direction error, the kick goes where it is sent.
    assert abs(result["lengths"][0]["direction_mean_deg"]) < 10.0
    assert result["lengths"][0]["misses"] == 0


@pytest.mark.physics
def test_the_written_table_loads_and_lists_every_trial(tiny_calibration) -> None:
    out, result = tiny_calibration
    table = KickTable.load(out / "kick_table.json")
    assert table.shortest == result["range_m"][0] and table.longest == result["range_m"][1]
    lines = (out / "kick_trials.csv").read_text().splitlines()
    assert lines[0].startswith("kind,value,trial,distance_m,direction_deg")
    assert [line.split(",")[0] for line in lines[1:]] == ["strength", "strength", "length"]


@pytest.mark.physics
def test_the_shipped_table_has_the_format_the_command_writes(tiny_calibration) -> None:
    out, _ = tiny_calibration
    written = json.loads((out / "kick_table.json").read_text())
    shipped = json.loads(DEFAULT_KICK_TABLE.read_text())
    assert shipped["format"] == written["format"] == FORMAT
    assert set(shipped) == set(written)
    assert set(shipped["conditions"]) == set(written["conditions"])
    assert all(set(r) == set(written["rows"][0]) for r in shipped["rows"])
    assert shipped["generator"]["command"].startswith("kickplan calibrate kick ")
    assert shipped["conditions"]["deceleration"] == 0.5


def test_a_length_outside_the_table_is_one_line_and_exit_2(tmp_path, capsys) -> None:
    code, text = _run(
        ["--table", str(DEFAULT_KICK_TABLE), "--length", "4", "--out", str(tmp_path), "--json"]
    )
    err = capsys.readouterr().err.strip()
    assert code == 2 and text == ""
    assert len(err.splitlines()) == 1
    assert "kick length 4.000 m is outside the kick table's range" in err
    assert not (tmp_path / "kick_trials.csv").exists()  # rejected before any physics


@pytest.mark.parametrize(
    "argv, message",
    [
        (["--trials", "0"], "trials: must be >= 1"),
        (["--length", "two"], "length: expected comma-separated numbers"),
        (["--strengths", "0.2,1.0"], "strengths: every value must lie in [0.5, 1]"),
        (["--strengths", "1.0"], "strengths: a kick table needs at least two strengths"),
        (["--placement-noise", "0.5"], "--placement-noise: must be <= 0.05, got 0.5"),
        (["--timestep", "0.5"], "--timestep: must be <= 0.02, got 0.5"),
        (["--trials", "5000"], "--trials: must be <= 1000, got 5000"),
    ],
)
def test_bad_options_are_one_line_errors(argv, message, tmp_path, capsys) -> None:
    code, _ = _run([*argv, "--out", str(tmp_path)])
    err = capsys.readouterr().err.strip()
    assert code == 2 and len(err.splitlines()) == 1
    assert message in err


def test_a_missing_table_file_is_a_clear_error(tmp_path, capsys) -> None:
    code, _ = _run(["--table", str(tmp_path / "none.json"), "--out", str(tmp_path)])
    assert code == 2
    assert "--table: no such file: " in capsys.readouterr().err
