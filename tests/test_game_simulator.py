"""Rules of the 2D game simulator (kickplan.game.simulator)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from kickplan import BallModel, PlannerParams
from kickplan.game import Game, GameConfig, GameError, Layout, make_layout, play
from kickplan.game.strategies import ForwardPolicy, PlanningPolicy


class ScriptedRng:
    """Stands in for numpy's Generator: ``random()`` returns the scripted values."""

    def __init__(self, values):
        self.values = list(values)
        self.calls = 0

    def random(self):
        self.calls += 1
        return self.values.pop(0)

    def normal(self, loc, scale):  # pragma: no cover - noise is off in these tests
        raise AssertionError("no noise expected")


def layout(ball, mates, opps, goalkeeper=None):
    return Layout(
        kind="random",
        index=0,
        ball=tuple(ball),
        teammates=tuple(tuple(p) for p in mates),
        opponents=tuple(tuple(p) for p in opps),
        goalkeeper=goalkeeper,
        teammate_headings=tuple(0.0 for _ in mates),
        opponent_headings=tuple(math.pi for _ in opps),
    )


FAR = (-4.0, -2.8)  # an opponent out of every path below


def test_goal_scores_at_the_line_crossing():
    g = Game(GameConfig(), layout((3.0, 0.5), [(2.8, 0.5)], [FAR]), ScriptedRng([]))
    out = g.kick(0.0, 4.0)
    assert out.event == "goal" and g.done and g.outcome == "goal"
    assert out.to_xy == pytest.approx((4.5, 0.5))
    assert g.result().time_s == pytest.approx(1.5)  # 1.5 m at 1 m/s
    with pytest.raises(GameError, match="game is over"):
        g.kick(0.0, 4.0)


def test_post_margin_decides_a_ball_grazing_the_post():
    lay = layout((3.5, 1.25), [(3.3, 1.25)], [FAR])
    assert Game(GameConfig(), lay, ScriptedRng([])).kick(0.0, 2.0).event == "goal"
    out = Game(GameConfig(post_margin=0.1), lay, ScriptedRng([])).kick(0.0, 2.0)
    assert (out.event, out.cause) == ("out", "post")


@pytest.mark.parametrize(
    "direction, cause, exit_xy",
    [
        (math.pi / 2, "touch_line", (0.0, 3.1)),
        (0.0, "goal_line", (4.6, 2.0)),
        (math.pi, "own_goal", (-4.5, 0.0)),
    ],
)
def test_ball_out_of_the_field(direction, cause, exit_xy):
    ball = {"touch_line": (0.0, 1.5), "goal_line": (2.0, 2.0), "own_goal": (-3.0, 0.0)}[cause]
    g = Game(GameConfig(), layout(ball, [(ball[0] - 0.2, ball[1])], [FAR]), ScriptedRng([]))
    out = g.kick(direction, 4.0)
    assert (out.event, out.cause, g.outcome) == ("out", cause, "out")
    assert out.to_xy == pytest.approx(exit_xy)


def test_pass_through_draw_one_per_zone_in_path_order():
    # Zones met at x ≈ 0.87 (opponent 2) then x ≈ 1.83 (opponent 0).
    lay = layout((-2.0, 0.0), [(-2.2, 0.0)], [(2.0, 0.1), (0.0, 2.5), (1.0, -0.15), FAR])
    rng = ScriptedRng([0.3, 0.3])  # both draws < 0.5: through
    g = Game(GameConfig(), lay, rng)
    out = g.kick(0.0, 4.5)  # ends at x = 2.5, past both zones
    assert rng.calls == 2 and out.zones == 2 and out.cause != "zone"
    assert g.intersected == 1
    # A failed first draw stops the ball where it enters the first zone it meets.
    rng = ScriptedRng([0.7])
    g = Game(GameConfig(), lay, rng)
    out = g.kick(0.0, 4.5)
    assert rng.calls == 1
    assert (out.event, out.cause, out.interceptor) == ("interception", "zone", 2)
    assert out.to_xy[0] == pytest.approx(1.0 - math.sqrt(0.2**2 - 0.15**2))


def test_pass_through_probability_extremes():
    lay = layout((-2.0, 0.0), [(-2.2, 0.0)], [(0.0, 0.0)])
    rng = np.random.default_rng(0)
    assert Game(GameConfig(pass_through_probability=0.0), lay, rng).kick(0.0, 3.0).cause == "zone"
    assert Game(GameConfig(pass_through_probability=1.0), lay, rng).kick(0.0, 3.0).cause != "zone"


def test_opponent_reaching_the_stopped_ball_first_intercepts():
    # The ball rests at (2, 0); the opponent 0.5 m from it, our other robot 1.5 m away.
    lay = layout((-2.0, 0.0), [(-2.2, 0.0), (2.0, 1.5)], [(2.0, -0.5)])
    g = Game(GameConfig(teammates_follow=False), lay, ScriptedRng([]))
    out = g.kick(0.0, 4.0)
    assert (out.event, out.cause, out.interceptor) == ("interception", "reached", 0)
    # While the ball rolled (4 s) the opponent walked its 0.3 m: it was there as the ball stopped.
    assert g.time == pytest.approx(4.0)


def test_our_closest_robot_walks_in_and_kicks_next():
    lay = layout((-2.0, 0.0), [(-2.2, 0.0), (2.0, 1.5)], [(2.0, -2.9)])
    g = Game(GameConfig(teammates_follow=False), lay, ScriptedRng([]))
    out = g.kick(0.0, 4.0)
    assert out.event == "rest"
    st = g.observe()
    assert st.kicker == 1 and st.ball == pytest.approx((2.0, 0.0))
    assert math.dist(st.teammates[1], st.ball) == pytest.approx(0.2)
    assert st.time == pytest.approx(4.0 + 1.3 / 0.25)
    assert not st.teammates.flags.writeable


def test_goalkeeper_keeps_to_its_line_between_the_posts():
    cfg = GameConfig()
    lay = layout((2.0, 2.5), [(1.8, 2.5)], [FAR, (cfg.goalkeeper_x, 0.0)], goalkeeper=1)
    g = Game(cfg, lay, ScriptedRng([]))
    g.kick(math.pi / 2 + 0.3, 1.0)  # a short kick; ball rests near (1.7, 3.0)
    gx, gy = g.opponents[1]
    assert gx == cfg.goalkeeper_x
    assert 0.0 < gy <= cfg.field.goal_half_width
    for _ in range(5):
        if g.done:
            break
        g.kick(-math.pi / 2, 0.5)
    assert g.opponents[1][0] == cfg.goalkeeper_x
    assert abs(g.opponents[1][1]) <= cfg.field.goal_half_width


def test_goalkeeper_reaches_only_balls_near_its_line():
    cfg = GameConfig(teammates_follow=False)
    lay = layout((1.0, 0.0), [(0.8, 0.0)], [(cfg.goalkeeper_x, 1.0)], goalkeeper=0)
    # Rest at (cfg.goalkeeper_x, 0): on its line, 1 m along it, our robot 3.3 m behind.
    out = Game(cfg, lay, ScriptedRng([])).kick(0.0, cfg.goalkeeper_x - 1.0)
    assert (out.event, out.cause) == ("interception", "reached")
    # Rest 1 m in front of its line: out of its reach, so ours gets there.
    out = Game(cfg, lay, ScriptedRng([])).kick(0.0, cfg.goalkeeper_x - 2.0)
    assert out.event == "rest"


def test_time_cap_ends_a_stalled_game():
    lay = layout((0.0, 0.0), [(-0.2, 0.0)], [FAR])
    g = Game(GameConfig(time_cap=10.0), lay, ScriptedRng([]))
    while not g.done:
        g.kick(math.pi / 2 if g.ball[1] < 0 else -math.pi / 2, 1.0)  # back and forth
    assert (g.outcome, g.cause) == ("timeout", "time_cap")
    assert g.time == pytest.approx(10.0)


def test_possession_integrates_time_within_reach():
    # Static teammate 0.1 m beside the path at x = 0: the ball is within 0.2 m of it for
    # 2·sqrt(0.2² - 0.1²) m of its 1 m/s roll; then it walks to the rest point.
    lay = layout((-2.0, 0.0), [(-2.2, 0.0), (0.0, 0.1)], [FAR])
    g = Game(GameConfig(teammates_follow=False), lay, ScriptedRng([]))
    g.kick(0.0, 4.0)
    inside = 2 * math.sqrt(0.2**2 - 0.1**2)
    assert g.time == pytest.approx(4.0 + (math.hypot(2.0, 0.1) - 0.2) / 0.25)
    assert g.possession_time == pytest.approx(inside, abs=0.03)
    assert g.result().possession == pytest.approx(inside / g.time, abs=0.003)


def test_deceleration_model_times_the_roll():
    model = BallModel("deceleration", deceleration=0.5)
    cfg = GameConfig(params=PlannerParams().with_ball_model(model))
    g = Game(cfg, layout((3.0, 0.5), [(2.8, 0.5)], [FAR]), ScriptedRng([]))
    g.kick(0.0, 2.0)
    assert g.time == pytest.approx(model.travel_time(2.0, 1.5))


def test_games_are_deterministic_from_the_seed():
    cfg = GameConfig(kick_direction_noise=0.05, kick_length_noise=0.05)
    lay = make_layout("attack", 3, seed=5)
    policy = PlanningPolicy(4.0)
    a = play(Game(cfg, lay, np.random.default_rng(1)), policy)
    b = play(Game(cfg, lay, np.random.default_rng(1)), policy)
    assert a.to_dict() == b.to_dict()


def test_kick_rejects_bad_arguments():
    g = Game(GameConfig(), make_layout("random", 0), np.random.default_rng(0))
    with pytest.raises(GameError, match="kick_length: must be > 0"):
        g.kick(0.0, 0.0)
    with pytest.raises(GameError, match="direction_rad: must be finite"):
        g.kick(float("nan"), 1.0)


def test_game_config_rejects_bad_values():
    with pytest.raises(GameError, match=r"game.pass_through_probability: must lie in \[0, 1\]"):
        GameConfig(pass_through_probability=1.5)
    with pytest.raises(GameError, match="game.time_cap: must be > 0"):
        GameConfig(time_cap=0.0)


def test_forward_policy_scores_in_ceil_d_over_2_kicks_with_nobody_in_the_way():
    """Forward kicks 2 m straight at the goal centre, without noise: from a distance d with
    the only opponent far behind, every game is a goal on exactly the ceil(d / 2)-th kick,
    the ball on the goal line at the centre, no sooner than d at the ball speed."""
    cfg = GameConfig()
    goal = (cfg.field.half_length, 0.0)
    rng = np.random.default_rng(3)
    for k in range(12):
        ball = (float(rng.uniform(-2.5, 3.8)), float(rng.uniform(-2.5, 2.5)))
        g = Game(cfg, layout(ball, [(ball[0] - 0.2, ball[1])], [FAR]), ScriptedRng([]))
        r = play(g, ForwardPolicy(2.0))
        d = math.dist(ball, goal)
        assert (r.outcome, r.kicks) == ("goal", math.ceil(d / 2.0)), (k, ball, r)
        assert g.ball == pytest.approx(goal, abs=1e-9)
        assert r.time_s >= d / cfg.params.ball_speed - 1e-9


def test_forward_policy_games_end_in_a_goal_or_an_interception():
    """On the paper's random layouts, aiming at the goal centre never sends the ball out and
    never times out; a goal comes on the ceil(d / 2)-th kick, an interception no later."""
    cfg = GameConfig()
    goal = (cfg.field.half_length, 0.0)
    for k in range(20):
        lay = make_layout("random", k)
        r = play(Game(cfg, lay, np.random.default_rng(k)), ForwardPolicy(2.0))
        needed = math.ceil(math.dist(lay.ball, goal) / 2.0)
        assert r.outcome in ("goal", "interception"), (k, r.outcome, r.cause)
        if r.outcome == "goal":
            assert r.kicks == needed, (k, r.kicks, needed)
        else:
            assert 1 <= r.kicks <= needed and r.cause in ("zone", "reached"), (k, r)


def test_numba_kernels_match_the_numpy_expressions_bit_for_bit():
    """arrival_times and walk_rows replaced numpy code; evaluate's results must not move."""
    from kickplan.game.kernels import arrival_times, walk, walk_rows

    rng = np.random.default_rng(0)
    pos = rng.uniform(-5.0, 5.0, (2000, 2))
    for x, y in rng.uniform(-5.0, 5.0, (20, 2)):
        d = np.hypot(pos[:, 0] - x, pos[:, 1] - y)
        expected = np.where(d <= 0.2 + 1e-9, 0.0, d - 0.2) / 0.25
        assert np.array_equal(arrival_times(pos, x, y, 0.2, 0.2 + 1e-9, 0.25), expected)
    rows = np.flatnonzero(rng.random(2000) < 0.5)
    a, b = pos.copy(), pos.copy()
    sub = a[rows]
    walk(sub, 1.0, -2.0, 0.25, 0.2, 3.0)
    a[rows] = sub
    walk_rows(b, rows, 1.0, -2.0, 0.25, 0.2, 3.0)
    assert np.array_equal(a, b) and not np.array_equal(a, pos)
