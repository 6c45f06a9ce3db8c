"""kickplan.timing: time-to-distance errors on synthetic trajectories with known physics."""

from __future__ import annotations

import math

import numpy as np
import pytest

from kickplan.ballmodel import BallModel
from kickplan.errors import InvalidInput
from kickplan.timing import (
    FRACTIONS,
    NamedModel,
    Trajectory,
    Walker,
    first_to_reach,
    model_ball_path,
    models_from_calibration,
    read_trajectory_csv,
    summarize_time_errors,
    time_at_distance,
    time_errors,
    trajectory_ball_path,
    write_trajectory_csv,
)

V0 = 2.0  # [m/s]
A = 0.5  # [m/s²]
D = V0**2 / (2 * A)  # 4 m
T_STOP = V0 / A  # 4 s


def decelerating_roll(
    direction: float = 0.3, rate: float = 1000.0, tail: float = 1.0
) -> Trajectory:
    """A ball from (-1, 0.5) decelerating at A from V0, then lying still for ``tail`` s."""
    t = np.arange(0.0, T_STOP + tail, 1.0 / rate)
    tt = np.minimum(t, T_STOP)
    s = V0 * tt - 0.5 * A * tt**2
    return Trajectory(t, -1.0 + s * math.cos(direction), 0.5 + s * math.sin(direction))


def exact_time(s: float) -> float:
    return (V0 - math.sqrt(max(V0**2 - 2 * A * s, 0.0))) / A


def test_constant_speed_error_matches_closed_form():
    traj = decelerating_roll()
    assert traj.length == pytest.approx(D, abs=1e-9)
    const = NamedModel("constant", BallModel("constant", ball_speed=1.0))
    e = time_errors(traj, const)
    for f, t_sim, t_mod, err in zip(FRACTIONS, e.t_sim, e.t_model, e.error):
        s = f * D
        assert t_mod == pytest.approx(s / 1.0)
        # 1 kHz samples: the last stretch before the dead stop interpolates a parabola.
        assert t_sim == pytest.approx(exact_time(s), abs=2e-3 if f < 1 else 0.07)
        assert err == pytest.approx(s - exact_time(s), abs=2e-3 if f < 1 else 0.07)
    # At 25 % the ball is fast (model late, error > 0); at 100 % the ball took T_STOP for D.
    assert e.error[0] > 0 and e.error[-1] == pytest.approx(D - T_STOP, abs=0.07)
    # RMSE against the closed form over the same samples.
    ss = np.linspace(1e-6, D, 20001)
    ref = math.sqrt(np.mean((ss - np.array([exact_time(v) for v in ss])) ** 2))
    assert e.rmse == pytest.approx(ref, rel=0.02)


def test_matching_deceleration_model_has_no_error():
    traj = decelerating_roll()
    dec = NamedModel("deceleration", BallModel("deceleration", deceleration=A))
    e = time_errors(traj, dec)
    assert max(abs(v) for v in e.error[:3]) < 2e-3
    assert e.rmse < 0.02
    # The planned basis with the right length is the same thing.
    p = time_errors(traj, dec, "planned", planned_edge_length=D, planned_travelled=D)
    assert p.error[:3] == pytest.approx(e.error[:3], abs=1e-9)


def test_planned_basis_gives_nan_where_the_ball_never_got():
    traj = decelerating_roll()
    const = NamedModel("constant", BallModel("constant"))
    p = time_errors(traj, const, "planned", planned_edge_length=5.0, planned_travelled=5.0)
    assert math.isfinite(p.error[2])  # 3.75 m reached
    assert math.isnan(p.error[3])  # 5 m never reached
    with pytest.raises(InvalidInput, match="basis"):
        time_errors(traj, const, "planned")


def test_time_at_distance_interpolates_and_flags_unreached():
    t = np.array([0.0, 1.0, 2.0])
    s = np.array([0.0, 1.0, 1.5])
    got = time_at_distance(t, s, [0.0, 0.5, 1.25, 1.5, 2.0])
    assert got[:4] == pytest.approx([0.0, 0.5, 1.5, 2.0])
    assert math.isnan(got[4])


def test_distance_is_running_max_of_displacement():
    traj = Trajectory([0, 1, 2, 3], [0, 1, 0.5, 2], [0, 0, 0, 0])
    assert traj.distance().tolist() == [0, 1, 1, 2]


def test_csv_round_trip(tmp_path):
    traj = decelerating_roll(rate=50.0)
    p = tmp_path / "trajectories" / "g_0.csv"
    write_trajectory_csv(p, traj)
    assert p.read_text().splitlines()[0] == "t,x,y"
    back = read_trajectory_csv(p)
    assert np.array_equal(back.t, traj.t) and np.array_equal(back.x, traj.x)
    assert back.sample_rate_hz() == pytest.approx(50.0)


@pytest.mark.parametrize(
    "text, match",
    [("a,b,c\n1,2,3\n", "header"), ("t,x,y\n1,2\n", "3 values"), ("t,x,y\n1,x,3\n", "numbers")],
)
def test_bad_csv(tmp_path, text, match):
    p = tmp_path / "bad.csv"
    p.write_text(text)
    with pytest.raises(InvalidInput, match=match):
        read_trajectory_csv(p)


def test_summary_groups_by_model_and_basis():
    traj = decelerating_roll()
    models = [
        NamedModel("constant", BallModel()),
        NamedModel("fitted", BallModel("deceleration", deceleration=A)),
    ]
    rows = [time_errors(traj, m).to_dict() for m in models for _ in range(3)]
    s = summarize_time_errors(rows)
    assert set(s) == {"constant/measured", "fitted/measured"}
    assert s["constant/measured"]["kicks"] == 3
    assert s["fitted/measured"]["error_at"]["50%"]["mean_abs"] < 2e-3
    assert s["constant/measured"]["rmse_mean"] > s["fitted/measured"]["rmse_mean"]


def test_models_from_calibration_keeps_planner_usable_fits():
    cal = {
        "planner": {"type": "deceleration", "deceleration": 0.42},
        "models": {
            "constant": {"type": "constant", "ball_speed": 0.9},
            "drag": {"type": "drag", "drag": 0.8},
            "deceleration": {"type": "deceleration", "deceleration": 0.42, "rmse": 0.1},
        },
    }
    names = [m.name for m in models_from_calibration(cal)]
    assert names == ["fitted", "fitted_constant", "fitted_deceleration"]


def test_first_to_reach_on_model_and_physics_paths():
    const = BallModel("constant", ball_speed=1.0)
    path, t_stop = model_ball_path((0.0, 0.0), 0.0, const, 4.0)
    assert t_stop == pytest.approx(4.0)
    near = Walker("theirs_0", "theirs", 2.0, 1.0, 0.25)  # the ball passes 1 m away at t = 2 s
    far = Walker("ours_1", "ours", 4.5, 0.0, 0.25)  # waits at the rest point
    r = first_to_reach(path, t_stop, [near, far], rule="rolling")
    # ours_1 reaches the ball when it is 0.2 + 0.25 t ahead: 4.5 - t <= 0.2 + 0.25 t -> t = 3.44 s;
    # theirs_0 needs 0.5 - 0.25 t <= 0.2 -> t = 1.2 s, while the ball is at 1.2 m (1.1 m away): no.
    assert r.event == "reach" and r.name == "ours_1"
    assert r.time == pytest.approx(3.44, abs=0.02)
    # The same kick under strong deceleration stops short, next to theirs_0.
    dec = BallModel("deceleration", deceleration=0.5)
    path2, t2 = model_ball_path((0.0, 0.0), 0.0, dec, 2.0)
    assert t2 == pytest.approx(math.sqrt(2 * 2.0 / 0.5))
    r2 = first_to_reach(path2, t2, [near, far], rule="rolling")
    assert r2.name == "theirs_0"
    # A physics trajectory works the same way.
    traj = decelerating_roll(direction=0.0)
    p3, t3 = trajectory_ball_path(traj)
    r3 = first_to_reach(p3, t3, [Walker("theirs_1", "theirs", 1.0, 3.0, 0.25)])
    assert r3.event == "reach" and r3.time > t3  # reaches the ball lying still


def test_goal_and_goalkeeper():
    const = BallModel("constant", ball_speed=1.0)
    path, t_stop = model_ball_path((3.0, 0.0), 0.0, const, 2.0)
    keeper_far = Walker("theirs_3", "theirs", 4.4, 1.2, 0.25, line_x=4.4)
    r = first_to_reach(path, t_stop, [keeper_far])
    assert r.event == "goal" and r.time == pytest.approx(1.5, abs=0.02)
    keeper_near = Walker("theirs_3", "theirs", 4.4, 0.3, 0.25, line_x=4.4)
    assert first_to_reach(path, t_stop, [keeper_near]).event == "goal"  # rest rule: too late
    r = first_to_reach(path, t_stop, [keeper_near], rule="rolling")
    assert r.event == "reach" and r.name == "theirs_3"


def test_rest_rule_matches_the_2d_simulator():
    """Arrival at the rest point; robots already there tie and a tie goes to our team."""
    const = BallModel("constant", ball_speed=1.0)
    path, t_stop = model_ball_path((0.0, 0.0), 0.0, const, 4.0)
    ours = Walker("ours_1", "ours", 4.0, 1.0, 0.25)  # 0.8 m to walk: 3.2 s < 4 s roll
    theirs = Walker("theirs_0", "theirs", 4.0, -0.5, 0.25)  # there even sooner
    r = first_to_reach(path, t_stop, [theirs, ours])
    assert r.name == "ours_1" and r.time == pytest.approx(4.0)
    late = Walker("ours_1", "ours", 4.0, 2.0, 0.25)  # 1.8 m: 7.2 s
    r = first_to_reach(path, t_stop, [late, theirs])
    assert r.name == "theirs_0" and r.time == pytest.approx(4.0)
    # Against the simulator itself, on layouts with our kick as planned.
    game = pytest.importorskip("kickplan.game.simulator")
    from kickplan.game.config import GameConfig
    from kickplan.game.layouts import make_layout

    compared = 0
    for k in range(40):
        layout = make_layout("random", k, seed=3)
        g = game.Game(GameConfig(pass_through_probability=1.0), layout, np.random.default_rng(0))
        st = g.observe()
        direction, length = 0.7 * k, 3.0
        walkers = [
            Walker(f"ours_{i}", "ours", float(p[0]), float(p[1]), 0.25)
            for i, p in enumerate(st.teammates)
        ]
        gk_x = GameConfig().goalkeeper_x
        for j, p in enumerate(st.opponents):
            line = gk_x if j == st.goalkeeper else None
            walkers.append(
                Walker(f"theirs_{j}", "theirs", float(p[0]), float(p[1]), 0.25, line, 1.3)
            )
        path, t_stop = model_ball_path(st.ball, direction, const, length)
        pred = first_to_reach(path, t_stop, walkers, goal_x=None)
        out = g.kick(direction, length)
        if out.cause in ("rest", "reached"):
            assert (pred.team == "theirs") == (out.event == "interception"), k
            compared += 1
    assert compared >= 12
