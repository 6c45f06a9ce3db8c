"""Model files: every shipped scene compiles and steps without warnings; READMEs; builders."""

from __future__ import annotations

import math

import numpy as np
import pytest

mujoco = pytest.importorskip("mujoco")

from kickplan_models import model_path  # noqa: E402

from kickplan.field import Field  # noqa: E402
from sim_mujoco import names  # noqa: E402
from sim_mujoco.model_files import model_files  # noqa: E402
from sim_mujoco.pitch import POST_RADIUS, field_spec  # noqa: E402

pytestmark = pytest.mark.physics

MODEL_FILES = [
    "field/field.xml",
    "field/scene.xml",
    "ball/ball.xml",
    "ball/scene.xml",
    "kidsize/scene.xml",
]


def _warnings(data) -> dict[str, int]:
    return {mujoco.mjtWarning(i).name: w.number for i, w in enumerate(data.warning) if w.number}


@pytest.mark.parametrize("rel", MODEL_FILES)
def test_model_file_compiles_and_steps_one_second_without_warnings(rel):
    path = model_path(*rel.split("/"))
    if not path.is_file():
        pytest.skip(f"{rel} not in this checkout")
    model = mujoco.MjModel.from_xml_path(str(path))
    data = mujoco.MjData(model)
    if model.nkey:
        mujoco.mj_resetDataKeyframe(model, data, 0)
    rng = np.random.default_rng(0)
    for _ in range(round(1.0 / model.opt.timestep)):
        if model.nu:  # noisy controls, as menagerie's tests do
            data.ctrl[:] = data.qpos[
                model.jnt_qposadr[model.actuator_trnid[:, 0]]
            ] + 0.02 * rng.standard_normal(model.nu)
        mujoco.mj_step(model, data)
    assert _warnings(data) == {}
    assert np.isfinite(data.qpos).all()


@pytest.mark.parametrize("folder", ["field", "ball", "kidsize"])
def test_model_folder_has_readme(folder):
    readme = model_path(folder, "README.md")
    if folder == "kidsize" and not model_path(folder).is_dir():
        pytest.skip("robot model not in this checkout")
    assert readme.is_file(), f"models/{folder}/README.md missing"
    assert len(readme.read_text()) > 500


@pytest.mark.parametrize("rel", sorted(model_files()))
def test_generated_model_files_are_up_to_date(rel):
    shipped = model_path(*rel.split("/")).read_text()
    assert shipped == model_files()[rel], (
        f"models/{rel} is stale: run python -m sim_mujoco.model_files"
    )


def test_lines_are_visual_only_and_goals_collide():
    model = field_spec().compile()
    lines = [
        g
        for g in range(model.ngeom)
        if model.geom(g).name.startswith(("line_", "mark_", "stripe_"))
    ]
    assert len(lines) > 60
    assert all(model.geom_contype[g] == 0 and model.geom_conaffinity[g] == 0 for g in lines)
    for side in ("opponent", "own"):
        for part in (
            "post_left",
            "post_right",
            "crossbar",
            "net_back",
            "net_left",
            "net_right",
            "net_roof",
        ):
            g = model.geom(f"{names.goal_name(side)}_{part}").id
            assert model.geom_contype[g] and model.geom_conaffinity[g]


@pytest.mark.parametrize(
    "field", [Field(), Field(length=6.0, width=4.0, goal_width=1.8, border_strip=0.7)]
)
def test_field_geometry_follows_parameters(field):
    model = field_spec(field).compile()
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    post = data.geom_xpos[model.geom("goal_opponent_post_left").id]
    assert post[1] - POST_RADIUS == pytest.approx(field.goal_half_width)
    assert post[0] - POST_RADIUS == pytest.approx(field.half_length)
    assert data.geom_xpos[model.geom("goal_own_post_right").id][0] == pytest.approx(
        -field.half_length - POST_RADIUS
    )
    assert data.geom_xpos[model.geom("line_touch_left").id][1] == pytest.approx(field.half_width)
    crossbar_top = data.geom_xpos[model.geom("goal_opponent_crossbar").id][2] + POST_RADIUS / 2
    assert crossbar_top == pytest.approx(field.goal_height + POST_RADIUS)
    turf = model.geom(names.TURF_GEOM)
    assert turf.size[0] == pytest.approx(field.half_length + field.border_strip)
    assert turf.size[1] == pytest.approx(field.half_width + field.border_strip)
    circle = [g for g in range(model.ngeom) if model.geom(g).name.startswith("line_centre_circle_")]
    radii = [math.hypot(*data.geom_xpos[g][:2]) for g in circle]
    assert np.allclose(radii, field.centre_circle_diameter / 2, atol=0.01)
    assert {model.camera(c).name for c in range(model.ncam)} == set(names.CAMERAS)
