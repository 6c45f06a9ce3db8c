"""The strong kick from the stance the game's walk leaves (issue 14): the kicking knee
stays bent through the weight shift and the wind-up (``KickConfig.kicking_knee_min``)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from kickplan_models.kidsize import constants as robot

from controllers import KickConfig, KickController, Observation
from controllers.measured_feet import MeasuredFeet
from controllers.placo_model import joint_vector

#: Hip roll [rad] that spreads the stand pose's feet (11 cm apart) to 14.7 and 15.3 cm,
#: the stances the zone hands over after a walk (15-16 cm, benchmarks/
#: measure_kick_after_walk.py); the staged calibration kicks stand 12 cm apart.
WIDE_ROLLS = (0.06, 0.07)


def _wide(time: float, roll: float) -> Observation:
    """The stand pose with both hips rolled out by ``roll`` [rad], the soles kept level."""
    pose = dict(robot.STAND_POSE)
    for side, sign in (("left", 1.0), ("right", -1.0)):
        pose[robot.joint(side, "hip_roll")] += sign * roll
        pose[robot.joint(side, "ankle_roll")] -= sign * roll
    qpos = [0.0, 0.0, robot.STAND_TRUNK_HEIGHT, 1.0, 0.0, 0.0, 0.0]
    qpos += [pose[n] for n in robot.JOINT_NAMES]
    return Observation.from_free_joint_state(time, qpos, [0.0] * 26)


def _to_strike(config: KickConfig, roll: float, side: str) -> tuple[KickController, float]:
    """The kick run open-loop from the wide stance up to its first strike tick; returns it
    and the least kicking-knee angle [rad] its IK planned on the way."""
    kick = KickController(config)
    kick.reset(_wide(0.0, roll), side, 1.0)
    knee = robot.JOINT_NAMES.index(robot.joint(side, "knee"))
    least, t = math.inf, 0.0
    while kick.plan is None:
        t += kick.control_dt
        kick.step(_wide(t, roll))
        if kick.phase != "strike":
            least = min(least, float(joint_vector(kick.robot)[knee]))
    return kick, least


def test_the_wide_stances_are_the_walks() -> None:
    for roll, spacing in zip(WIDE_ROLLS, (0.147, 0.153), strict=True):
        rel = MeasuredFeet()(_wide(0.0, roll)).kicking_in_support("right")
        assert abs(rel.y) == pytest.approx(spacing, abs=0.001)


@pytest.mark.parametrize("roll", WIDE_ROLLS)
def test_without_the_bound_the_wide_stance_winds_up_on_a_straight_leg(roll: float) -> None:
    """The failure the bound removes: the shift straightens the kicking knee to its joint
    limit, the wind-up draws the straight leg back by the hip and the strike planned from
    there takes 0.8 s instead of 0.3 s (it fell in physics, 0.07-0.16 s after contact)."""
    kick, least = _to_strike(KickConfig(kicking_knee_min=0.0), roll, "right")
    knee = robot.JOINT_NAMES.index(robot.joint("right", "knee"))
    assert least == pytest.approx(0.0, abs=1e-6)
    assert kick.plan is not None
    assert kick.plan.q[0][knee] < 0.05
    assert kick.plan.times[-1] > 0.6


@pytest.mark.parametrize("roll", WIDE_ROLLS)
@pytest.mark.parametrize("side", ["right", "left"])
def test_the_kicking_knee_stays_bent_and_the_strike_stays_quick(roll: float, side: str) -> None:
    cfg = KickConfig()
    kick, least = _to_strike(cfg, roll, side)
    knee = robot.JOINT_NAMES.index(robot.joint(side, "knee"))
    assert least >= cfg.kicking_knee_min - 1e-6
    assert kick.plan is not None
    assert kick.plan.q[0][knee] > 1.0  # wound up with the knee bent, as from the staged stance
    assert kick.plan.times[-1] < 0.4


def test_a_knee_measured_straighter_than_the_bound_starts_the_ik_from_there() -> None:
    """The IK must start inside its bounds: the floor is the measured bend where less."""
    obs = _wide(0.0, 0.0)
    knee = robot.JOINT_NAMES.index(robot.joint("right", "knee"))
    q = obs.joint_positions.copy()
    q[knee] = 0.1
    qpos = [0.0, 0.0, robot.STAND_TRUNK_HEIGHT, 1.0, 0.0, 0.0, 0.0, *q]
    straight = Observation.from_free_joint_state(0.0, qpos, [0.0] * 26)
    kick = KickController()
    kick.reset(straight, "right", 1.0)
    lower, _ = kick.robot.get_joint_limits(robot.joint("right", "knee"))
    assert lower == pytest.approx(0.1)
    lower, _ = kick.robot.get_joint_limits(robot.joint("left", "knee"))
    assert lower == pytest.approx(0.0)  # the support knee keeps the URDF's range
    kick.step(Observation.from_free_joint_state(0.01, qpos, [0.0] * 26))
    assert np.isfinite(joint_vector(kick.robot)).all()


def test_kicking_knee_min_must_be_a_non_negative_angle() -> None:
    with pytest.raises(ValueError, match="kicking_knee_min must be >= 0 rad, got -0.1"):
        KickConfig(kicking_knee_min=-0.1)
    with pytest.raises(ValueError, match="kicking_knee_min"):
        KickConfig(kicking_knee_min=math.nan)


@pytest.mark.slow
@pytest.mark.physics
def test_the_games_first_kick_stands_after_the_approach() -> None:
    """The attack layouts' first kicker, 0.3 m straight behind the ball facing +x, kicks
    15 degrees off its heading at the table's longest, through the engine's walk and way
    round the ball. Before the bound this kick (benchmarks/measure_kick_after_walk.py,
    ``behind_0.3m``, 15 deg) wound up on a straight leg and fell on its front 0.15 s
    after the contact."""
    from kickplan_models.kidsize.description import DESCRIPTION

    from controllers import GameObservation, KickTable, Status
    from controllers.behaviours import ApproachAndKick
    from kickplan.field import DEFAULT_FIELD
    from kickplan.scenario import Scenario
    from sim_mujoco.match.teamplay import StrikerWay
    from sim_mujoco.match.walking import HorizonWalk
    from sim_mujoco.world import World

    name, ball = "ours_0", (-2.0, 0.0)
    scenario = Scenario(
        ball=ball, teammates=((ball[0] - 0.3, ball[1]),), opponents=(), teammate_headings=(0.0,)
    )
    world = World.from_scenario(scenario)
    table = KickTable.load()
    kicker = ApproachAndKick(
        walk=HorizonWalk(robot=DESCRIPTION),
        kick=KickController(robot=DESCRIPTION),
        table=table,
        field=DEFAULT_FIELD,
        detour_clearance=DESCRIPTION.detour_clearance,
        waypoints=StrikerWay(name, lambda _name: [], DEFAULT_FIELD),
    )

    def observe() -> Observation:
        return Observation.from_free_joint_state(
            world.time, world.robot_qpos(name), world.robot_qvel(name), DESCRIPTION
        )

    kicker.reset(observe(), ball, math.radians(15.0), length=table.longest)
    substeps = round(kicker.control_dt / world.timestep)
    max_tilt, end = 0.0, math.inf
    while world.time < min(end, 20.0):
        p = world.ball_state().position
        world.set_targets(name, kicker.step(GameObservation(observe(), (p[0], p[1]))))
        world.step(substeps)
        max_tilt = max(max_tilt, world.robot_state(name).tilt)
        if kicker.status is not Status.RUNNING and end == math.inf:
            end = world.time + 1.5  # and stand for 1.5 s after the kick
    assert kicker.status is Status.DONE
    assert max_tilt < 0.5
    assert world.touches, "the kick never reached the ball"
    knee = robot.JOINT_NAMES.index(robot.joint(kicker.side, "knee"))
    assert kicker.kick.plan is not None and kicker.kick.plan.q[0][knee] > 1.0
    assert math.dist(world.ball_state().position[:2], ball) > 1.0  # still rolling: not at rest
