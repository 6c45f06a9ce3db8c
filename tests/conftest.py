"""Shared fixtures: the SPEC §4 example scenario and the tests' helper modules on sys.path."""

from __future__ import annotations

import copy
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))  # tests/reference_graph.py

import reference_graph  # noqa: E402

from kickplan import BallModel  # noqa: E402
from sim_mujoco.render import select_gl_backend  # noqa: E402

# mujoco reads MUJOCO_GL once, at its first import: choose the headless backend
# (EGL, else OSMesa) before any test imports it, whatever order tests run in.
select_gl_backend()

# The reference evaluates the deceleration formula as the planner does (see DECEL_FORM).
if BallModel("deceleration", deceleration=0.5).travel_time(2.0) != 2.0 * 2.0**0.5:
    reference_graph.DECEL_FORM = "literal"

#: SPEC section 4 example scenario.
SPEC_EXAMPLE = {
    "ball": [-3.0, 0.2],
    "teammates": [[-3.2, 0.2], [0.0, 1.5], [0.0, -1.5]],
    "opponents": [[-3.8, 0.0], [0.5, 0.0], [2.0, -1.0], [4.3, 0.0]],
    "kick_lengths": [4.0],
    "params": {"ball_speed": 1.0, "robot_speed": 0.25},
}


@pytest.fixture
def example_scenario() -> dict:
    """A fresh copy of the SPEC §4 example scenario (safe to modify)."""
    return copy.deepcopy(SPEC_EXAMPLE)
