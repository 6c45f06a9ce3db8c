"""The striker's way to its kick pose, round the ball and other robots."""

from __future__ import annotations

import math

import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from kickplan.teamplay import DEFAULT_TEAM_PLAY, Disc, FieldPose, NoClearPath, striker_waypoints
from kickplan.teamplay.detour import clear_path
from kickplan.teamplay.values import segment_distance

BALL = (0.0, 0.0)
KICK = FieldPose(-0.305, 0.0, 0.0)  # the kid-size kick pose for a kick along +x
C = DEFAULT_TEAM_PLAY.clearance_m


def _legs(start, waypoints):
    points = [start, *(w.position for w in waypoints)]
    return list(zip(points, points[1:]))


def test_from_behind_it_walks_straight() -> None:
    assert striker_waypoints((-1.0, 0.05), KICK, BALL, []) == (KICK,)


def test_from_just_behind_a_near_kick_pose_it_walks_straight() -> None:
    # The kid-size kick pose (feet centre) stands 0.21 m behind the ball, nearer than
    # ball_pass_m: a striker already behind it must step in, not back off to the
    # run-up point first (that cost 3-6 s per kick in physics).
    near = FieldPose(-0.2, 0.068, 0.0)
    assert math.dist(near.position, BALL) < DEFAULT_TEAM_PLAY.ball_pass_m
    assert striker_waypoints((-0.3, 0.0), near, BALL, []) == (near,)
    assert striker_waypoints((-0.28, -0.05), near, BALL, []) == (near,)
    # A leg that sweeps past the ball nearer than the pose still goes round it.
    way = striker_waypoints((-0.16, -0.3), FieldPose(-0.2, 0.068, 0.0), BALL, [])
    assert len(way) >= 1 and all(
        segment_distance(a, b, BALL) >= 0.2 - 1e-9 for a, b in _legs((-0.16, -0.3), way)
    )


def test_from_in_front_it_goes_round_the_ball_and_ends_with_a_run_up() -> None:
    way = striker_waypoints((1.0, 0.0), KICK, BALL, [])
    assert way[-1] == KICK
    run_up = way[-2]
    assert run_up.position == pytest.approx((-0.305 - DEFAULT_TEAM_PLAY.detour_run_up_m, 0.0))
    assert run_up.heading_rad == KICK.heading_rad
    for a, b in _legs((1.0, 0.0), way)[:-1]:
        assert segment_distance(a, b, BALL) >= DEFAULT_TEAM_PLAY.detour_radius_m - 1e-9


def test_the_old_waypoint_beside_the_ball_is_avoided_when_a_robot_stands_there() -> None:
    # Today's detour passes 0.45 m beside the ball on the robot's side; a chaser there
    # would be walked into. The new way keeps the clearance from it.
    chaser = (-0.2, 0.6)  # 0.15 m from the old waypoint (-0.2, 0.45)
    way = striker_waypoints((1.0, 0.2), KICK, BALL, [chaser])
    for a, b in _legs((1.0, 0.2), way):
        assert segment_distance(a, b, chaser) >= C - 1e-9
    assert way[-1] == KICK


def test_a_robot_on_the_kick_pose_makes_it_wait_at_the_clearance() -> None:
    way = striker_waypoints((-2.0, 0.0), KICK, BALL, [(-0.4, 0.0)])
    last = way[-1].position
    assert last != KICK.position
    assert math.dist(last, (-0.4, 0.0)) >= C
    for a, b in _legs((-2.0, 0.0), way):
        assert segment_distance(a, b, (-0.4, 0.0)) >= C - 1e-9


def test_walled_in_raises() -> None:
    ring = [
        (2.0 + 0.6 * math.cos(a), 0.6 * math.sin(a)) for a in [k * math.pi / 4 for k in range(8)]
    ]
    with pytest.raises(NoClearPath, match="no way from"):
        striker_waypoints((2.0, 0.0), KICK, BALL, ring)


def test_a_robot_inside_a_disc_may_leave_but_not_go_deeper() -> None:
    disc = Disc((0.0, 0.0), C)
    way = clear_path((0.3, 0.0), (-2.0, 0.0), [disc])
    for a, b in zip([(0.3, 0.0), *way], way):
        assert segment_distance(a, b, (0.0, 0.0)) >= 0.3 - 1e-9


_xy = st.tuples(st.floats(-3.0, 3.0), st.floats(-2.5, 2.5))


@settings(max_examples=60, deadline=None)
@given(_xy, st.floats(-math.pi, math.pi), st.lists(_xy, max_size=6))
def test_every_leg_keeps_the_clearance(start, kick_rad, others) -> None:
    kick = FieldPose(-0.305 * math.cos(kick_rad), -0.305 * math.sin(kick_rad), kick_rad)
    run_up_m = 0.305 + DEFAULT_TEAM_PLAY.detour_run_up_m
    run_up = (-run_up_m * math.cos(kick_rad), -run_up_m * math.sin(kick_rad))
    # Robots clear of the striker, the kick pose and its run-up (else it rightly waits).
    for o in others:
        assume(math.dist(o, start) >= C and math.dist(o, kick.position) >= C + 0.05)
        assume(segment_distance(run_up, kick.position, o) >= C + 0.05)
    try:
        way = striker_waypoints(start, kick, BALL, others)
    except NoClearPath:
        return
    assert way == striker_waypoints(start, kick, BALL, list(others))  # deterministic
    for a, b in _legs(start, way):
        assert all(segment_distance(a, b, o) >= C - 1e-9 for o in others)
    assert way[-1] == kick
