"""Headless rendering of scenes (skipped, with the reason, where no OpenGL platform exists)."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import numpy as np
import pytest

pytest.importorskip("mujoco")

pytestmark = pytest.mark.physics

SCENARIO = {
    "ball": [-3.0, 0.2],
    "teammates": [[-3.3, 0.2], [0.0, 1.5]],
    "opponents": [[0.5, 0.0], [4.3, 0.0]],
    "kick_lengths": [4.0],
    "opponent_goalkeeper": 1,
}


def _run(tmp_path, *extra, gl=None):
    scenario = tmp_path / "scenario.json"
    scenario.write_text(json.dumps(SCENARIO))
    env = {
        k: v for k, v in os.environ.items() if k not in ("MUJOCO_GL", "DISPLAY")
    }  # let kickplan choose EGL/OSMesa
    if gl is not None:
        env["MUJOCO_GL"] = gl
    code = "import sys; from kickplan.cli.main import main; sys.exit(main(sys.argv[1:]))"
    return subprocess.run(
        [
            sys.executable,
            "-c",
            code,
            "scene",
            str(scenario),
            "--out",
            str(tmp_path / "scene.xml"),
            *extra,
        ],
        capture_output=True,
        text=True,
        env=env,
        timeout=120,
    )


def _skip_without_gl(proc):
    if proc.returncode == 2 and "no OpenGL for headless rendering" in proc.stderr:
        pytest.skip(proc.stderr.strip().splitlines()[-1])


def test_frames_from_both_cameras_show_the_field(tmp_path):
    import imageio.v3 as iio

    for camera in ("broadcast", "top"):
        png = tmp_path / f"{camera}.png"
        proc = _run(tmp_path, "--frame", str(png), "--camera", camera, "--size", "320x180")
        _skip_without_gl(proc)
        assert proc.returncode == 0, proc.stderr
        image = iio.imread(png)
        assert image.shape == (180, 320, 3)
        # Mostly turf green in the middle of the frame, and not a blank image.
        centre = image[60:120, 100:220].reshape(-1, 3).astype(int)
        green = (centre[:, 1] > centre[:, 0] + 30) & (centre[:, 1] > centre[:, 2] + 30)
        assert green.mean() > 0.5, f"{camera}: only {green.mean():.0%} green in the centre"
        assert image.std() > 10


def test_gif_video(tmp_path):
    gif = tmp_path / "clip.gif"
    proc = _run(
        tmp_path,
        "--video",
        str(gif),
        "--duration",
        "0.2",
        "--fps",
        "10",
        "--size",
        "160x90",
        "--ball-velocity",
        "2",
        "0",
    )
    _skip_without_gl(proc)
    assert proc.returncode == 0, proc.stderr
    import imageio.v3 as iio

    frames = iio.imread(gif, index=None)
    assert frames.shape[0] == 2
    assert not np.array_equal(frames[0], frames[-1]) or frames.shape[0] == 1


def test_mp4_video(tmp_path):
    mp4 = tmp_path / "clip.mp4"
    proc = _run(
        tmp_path, "--video", str(mp4), "--duration", "0.2", "--fps", "10", "--size", "160x96"
    )
    _skip_without_gl(proc)
    assert proc.returncode == 0, proc.stderr
    import imageio.v3 as iio

    assert iio.imread(mp4, index=None).shape[1:] == (96, 160, 3)


@pytest.mark.parametrize(
    ("gl", "message"),
    [
        # glfw needs a display: there is none in a headless run.
        ("glfw", "kickplan scene: error: no OpenGL for headless rendering (MUJOCO_GL=glfw): "),
        ("nonsense", "kickplan scene: error: MUJOCO_GL=nonsense is not an OpenGL backend"),
    ],
)
def test_no_usable_gl_is_a_one_line_error(tmp_path, gl, message):
    proc = _run(tmp_path, "--frame", str(tmp_path / "f.png"), gl=gl)
    assert proc.returncode == 2
    assert proc.stderr.startswith(message)
    assert proc.stderr.count("\n") == 1
    assert not (tmp_path / "f.png").exists()
