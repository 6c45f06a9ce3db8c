"""Scenes staged from scenarios: naming, free joints, self-contained MJCF, headings, bad input."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

mujoco = pytest.importorskip("mujoco")

from kickplan.cli.main import main  # noqa: E402
from kickplan.errors import InvalidInput, KickplanError  # noqa: E402
from kickplan.scenario import parse_scenario  # noqa: E402
from sim_mujoco.errors import ModelFileError, SceneError  # noqa: E402
from sim_mujoco.scene import INITIAL_KEY, SceneConfig, build_scene  # noqa: E402
from sim_mujoco.turf import TurfConfig  # noqa: E402

pytestmark = pytest.mark.physics

SPEC_EXAMPLE = {
    "ball": [-3.0, 0.2],
    "teammates": [[-3.2, 0.2], [0.0, 1.5], [0.0, -1.5]],
    "opponents": [[-3.8, 0.0], [0.5, 0.0], [2.0, -1.0], [4.3, 0.0]],
    "kick_lengths": [4.0],
    "opponent_goalkeeper": 3,
}
ROBOTS = ["ours_0", "ours_1", "ours_2", "theirs_0", "theirs_1", "theirs_2", "theirs_3"]


@pytest.fixture(scope="module")
def scene():
    return build_scene(parse_scenario(SPEC_EXAMPLE))


@pytest.fixture(scope="module")
def loaded(scene, tmp_path_factory):
    path = tmp_path_factory.mktemp("scene") / "scene.xml"
    scene.write(path)
    return path, mujoco.MjModel.from_xml_path(str(path))


def _free_bodies(model):
    return {
        model.body(int(model.jnt_bodyid[j])).name: int(model.body_parentid[model.jnt_bodyid[j]])
        for j in range(model.njnt)
        if model.jnt_type[j] == mujoco.mjtJoint.mjJNT_FREE
    }


def test_written_scene_is_self_contained_and_loads(loaded):
    path, model = loaded
    text = path.read_text()
    assert "<include" not in text and "file=" not in text
    assert model.nkey == 1 and model.key(INITIAL_KEY).id == 0


def test_ball_and_robots_are_free_bodies_directly_under_the_world(loaded):
    _, model = loaded
    free = _free_bodies(model)
    assert free == {"ball": 0, **{f"{r}/trunk": 0 for r in ROBOTS}}
    assert model.joint("ball").type == mujoco.mjtJoint.mjJNT_FREE
    assert model.nu == 20 * len(ROBOTS)
    assert model.actuator("theirs_3/left_knee").id >= 0


def test_initial_keyframe_stands_robots_at_their_places_with_default_headings(loaded, scene):
    _, model = loaded
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, 0)
    mujoco.mj_forward(model, data)
    np.testing.assert_allclose(data.xpos[model.body("ball").id], [-3.0, 0.2, 0.1], atol=1e-3)
    for r in scene.robots:
        b = model.body(f"{r.name}/trunk").id
        np.testing.assert_allclose(data.xpos[b][:2], r.position, atol=1e-9)
        heading = math.atan2(data.xmat[b][3], data.xmat[b][0])
        expected = 0.0 if r.team == "ours" else math.pi
        assert abs(math.remainder(heading - expected, 2 * math.pi)) < 1e-6
        knee = model.actuator(f"{r.name}/left_knee").id
        assert data.ctrl[knee] == pytest.approx(0.9)
        assert data.qpos[model.jnt_qposadr[model.actuator_trnid[knee, 0]]] == pytest.approx(
            0.9, abs=0.05
        )
    assert [r.goalkeeper for r in scene.robots] == [False] * 6 + [True]


def test_explicit_headings_are_used():
    d = dict(
        SPEC_EXAMPLE, teammate_headings=[0.5, 0.0, 0.0], opponent_headings=[0.0, 1.0, 2.0, 3.0]
    )
    s = build_scene(parse_scenario(d))
    assert [r.heading for r in s.robots] == [0.5, 0.0, 0.0, 0.0, 1.0, 2.0, 3.0]


def test_robot_touching_the_ball_is_rejected():
    d = dict(SPEC_EXAMPLE, teammates=[[-3.1, 0.2]])
    with pytest.raises(SceneError) as exc:
        build_scene(parse_scenario(d))
    assert str(exc.value).startswith(
        "teammates[0]: robot at (-3.1, 0.2) overlaps the ball at (-3.0, 0.2) (collision geoms "
    )
    assert str(exc.value).endswith("deep into each other, centres 0.100 m apart)")


def test_overlapping_robots_are_rejected_with_both_names():
    d = dict(SPEC_EXAMPLE, opponents=[[0.0, 1.6]], opponent_goalkeeper=None)
    with pytest.raises(SceneError) as exc:
        build_scene(parse_scenario(d))
    msg = str(exc.value)
    assert msg.startswith(
        "opponents[0]: robot at (0.0, 1.6) overlaps teammates[1] at (0.0, 1.5) (collision geoms "
    )
    assert msg.endswith("centres 0.100 m apart)")


def test_min_gap_is_enforced():
    d = dict(SPEC_EXAMPLE)
    with pytest.raises(SceneError, match=r"at least 0.5 m needed"):
        build_scene(parse_scenario(d), SceneConfig(min_gap=0.5))


def test_robot_outside_field_and_border_is_rejected():
    with pytest.raises(InvalidInput) as exc:
        parse_scenario(dict(SPEC_EXAMPLE, opponents=[[6.0, 0.0]]))
    assert (
        str(exc.value) == "opponents[0]: (6.0, 0.0) is outside the field and its 1.0 m border strip"
    )


def test_unreadable_robot_model_is_a_clear_error(tmp_path):
    with pytest.raises(ModelFileError) as exc:
        build_scene(parse_scenario(SPEC_EXAMPLE), SceneConfig(robot_model=tmp_path / "none.xml"))
    assert str(exc.value) == f"robot_model: cannot load {tmp_path / 'none.xml'}: no such file"
    bad = tmp_path / "bad.xml"
    bad.write_text("<mujoco><worldbody><body><geom type='sphere'/></worldbody></mujoco>")
    with pytest.raises(ModelFileError, match=r"^robot_model: cannot load .*bad.xml: "):
        build_scene(parse_scenario(SPEC_EXAMPLE), SceneConfig(robot_model=bad))


def test_nonpositive_deceleration_is_rejected():
    with pytest.raises(KickplanError, match=r"^deceleration: must be > 0 m/s², got -0.1$"):
        SceneConfig(turf=TurfConfig(deceleration=-0.1))


@pytest.fixture()
def scenario_file(tmp_path):
    p = tmp_path / "scenario.json"
    p.write_text(json.dumps(SPEC_EXAMPLE))
    return p


def test_cli_scene_round_trip(scenario_file, tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)  # the file must not depend on the working directory
    out = tmp_path / "sub" / "scene.xml"
    out.parent.mkdir()
    assert main(["scene", str(scenario_file), "--out", str(out), "--json"]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert [r["name"] for r in summary["robots"]] == ROBOTS
    assert summary["robots"][0]["root_body"] == "ours_0/trunk"
    monkeypatch.chdir("/")
    model = mujoco.MjModel.from_xml_path(str(out))
    assert set(_free_bodies(model)) == {"ball", *(f"{r}/trunk" for r in ROBOTS)}


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        (["--deceleration", "0"], "kickplan scene: error: --deceleration: must be > 0, got 0"),
        (
            ["--robot-model", "/nonexistent/robot.xml"],
            "kickplan scene: error: --robot-model: no such file: /nonexistent/robot.xml",
        ),
        (
            ["--video", "clip.avi"],
            "kickplan scene: error: --video: clip.avi: the file name must end with .mp4 or .gif",
        ),
    ],
)
def test_cli_scene_bad_input_exits_2_with_one_line(scenario_file, tmp_path, capsys, extra, message):
    assert main(["scene", str(scenario_file), "--out", str(tmp_path / "s.xml"), *extra]) == 2
    err = capsys.readouterr().err
    assert err == message + "\n"


def test_cli_scene_overlap_exits_2(tmp_path, capsys):
    p = tmp_path / "bad.json"
    p.write_text(json.dumps(dict(SPEC_EXAMPLE, teammates=[[-3.1, 0.2]])))
    assert main(["scene", str(p), "--out", str(tmp_path / "s.xml")]) == 2
    err = capsys.readouterr().err
    assert err.startswith(
        "kickplan scene: error: teammates[0]: robot at (-3.1, 0.2) overlaps the ball"
    )
    assert err.count("\n") == 1


def test_robot_or_ball_inside_a_goal_post_is_rejected():
    d = dict(SPEC_EXAMPLE, opponents=[[4.55, 1.35]], opponent_goalkeeper=None)
    with pytest.raises(SceneError) as exc:
        build_scene(parse_scenario(d))
    assert str(exc.value).startswith(
        "opponents[0]: robot at (4.55, 1.35) overlaps the goal_opponent frame or net "
        "(collision geoms "
    )
    d = dict(SPEC_EXAMPLE, ball=[4.55, -1.35])
    with pytest.raises(
        SceneError, match=r"^ball: ball at \(4.55, -1.35\) overlaps the goal_opponent"
    ):
        build_scene(parse_scenario(d))


def test_goalkeeper_may_stand_in_its_goal():
    d = dict(SPEC_EXAMPLE, opponents=[[4.8, 0.0]], opponent_goalkeeper=0)
    scene = build_scene(parse_scenario(d))
    assert scene.robots[-1].goalkeeper and scene.robots[-1].position == (4.8, 0.0)


def test_written_scene_steps_one_second_from_its_keyframe_without_warnings(loaded):
    _, model = loaded
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, model.key(INITIAL_KEY).id)
    mujoco.mj_step(model, data, nstep=round(1.0 / model.opt.timestep))
    assert [w.number for w in data.warning] == [0] * len(data.warning)
    for r in ROBOTS:
        up = data.xmat[model.body(f"{r}/trunk").id][8]  # z of the trunk's z axis
        assert up > math.cos(0.1)
    np.testing.assert_allclose(data.xpos[model.body("ball").id][:2], [-3.0, 0.2], atol=1e-4)


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (
            {"opponents": [[0.0, 1.6]], "opponent_goalkeeper": None},
            "kickplan scene: error: opponents[0]: robot at (0.0, 1.6) overlaps teammates[1] at "
            "(0.0, 1.5)",
        ),
        (
            {"opponents": [[0.0, 4.5]], "opponent_goalkeeper": None},
            "kickplan scene: error: opponents[0]: (0.0, 4.5) is outside the field and its 1.0 m "
            "border strip",
        ),
    ],
)
def test_cli_scene_bad_placements_exit_2_with_one_line(tmp_path, capsys, change, message):
    p = tmp_path / "bad.json"
    p.write_text(json.dumps(dict(SPEC_EXAMPLE, **change)))
    assert main(["scene", str(p), "--out", str(tmp_path / "s.xml")]) == 2
    err = capsys.readouterr().err
    assert err.startswith(message)
    assert err.count("\n") == 1
    assert not (tmp_path / "s.xml").exists()


def test_cli_scene_unreadable_robot_file_exits_2(scenario_file, tmp_path, capsys):
    bad = tmp_path / "robot.xml"
    bad.write_text("<mujoco><worldbody><body>")  # truncated XML
    assert (
        main(
            [
                "scene",
                str(scenario_file),
                "--out",
                str(tmp_path / "s.xml"),
                "--robot-model",
                str(bad),
            ]
        )
        == 2
    )
    err = capsys.readouterr().err
    assert err.startswith(f"kickplan scene: error: robot_model: cannot load {bad}: ")
    assert err.count("\n") == 1


def test_robots_wear_their_team_colours(loaded, scene):
    from sim_mujoco.robots import TEAM_RGBA

    _, model = loaded
    for r in scene.robots:
        rgba = model.material(f"{r.name}/team").rgba
        assert tuple(rgba) == pytest.approx(TEAM_RGBA[r.team])
        trunk_geoms = [
            g
            for g in range(model.ngeom)
            if model.geom_bodyid[g] == model.body(f"{r.name}/trunk").id
            and model.geom_matid[g] == model.material(f"{r.name}/team").id
        ]
        assert trunk_geoms, r.name
    assert TEAM_RGBA["ours"] != TEAM_RGBA["theirs"]
