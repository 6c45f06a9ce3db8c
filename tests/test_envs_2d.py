"""kickplan/KickPlan2D-v0: gymnasium API, evaluate's games through the env, bad input, vectors."""

from __future__ import annotations

import math
import subprocess
import sys
import warnings

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import kickplan.envs
from kickplan.ballmodel import BallModel
from kickplan.envs import (
    ENV_2D,
    EnvOptionError,
    EpisodeOver,
    InvalidKickAction,
    KickPlan2DEnv,
    StrategyPolicy,
    UnknownOption,
)
from kickplan.errors import KickplanError
from kickplan.game import Layout
from kickplan.game.evaluation import EvalConfig, run_tasks

#: The one warning check_env gives: the action is an angle in radians, not [-1, 1] (on purpose).
NORMALISED_BOX = "recommend using a symmetric and normalized space"


def checker_warnings(env) -> list[str]:
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(env)
    return [str(w.message) for w in caught]


@pytest.mark.parametrize(
    "options",
    [
        {},
        {"kick_lengths": (2.0, 4.0)},
        {"kick_lengths": (2.0,), "length_trim": True, "layout": "random"},
        {"render_mode": "rgb_array", "ball_model": "deceleration"},
    ],
    ids=["one-length", "two-lengths", "trim", "render-decel"],
)
def test_check_env_passes(options):
    env = gym.make(ENV_2D, **options).unwrapped
    assert env.spec is not None  # so check_env also tries every render mode
    others = [w for w in checker_warnings(env) if NORMALISED_BOX not in w]
    assert others == []


def test_spaces_and_observation_layout():
    env = KickPlan2DEnv()
    assert env.action_space == gym.spaces.Box(-math.pi, math.pi, (1,), np.float64)
    assert env.observation_space.shape == (32,)
    obs, info = env.reset(seed=5)
    lay, game = env.layout, env.game
    assert obs.dtype == np.float64 and obs in env.observation_space
    assert tuple(obs[lay.ball]) == tuple(game.ball)
    assert np.array_equal(obs[lay.teammates].reshape(-1, 2), game.teammates)
    assert np.array_equal(obs[lay.opponents].reshape(-1, 2), game.opponents)
    assert list(obs[lay.teammate_mask]) == [1, 1, 1] and list(obs[lay.opponent_mask]) == [1] * 4
    assert list(obs[lay.goalkeeper]) == [0, 0, 0, 1]  # the layouts' keeper is the last opponent
    assert obs[lay.kicker].sum() == 1 and obs[lay.kicker][game.kicker] == 1
    state, truth = env.state(obs), game.observe()
    assert state.ball == truth.ball and state.kicker == truth.kicker
    assert np.array_equal(state.teammates, truth.teammates) and state.goalkeeper == 3
    both = KickPlan2DEnv(kick_lengths=(4.0, 2.0), length_trim=True)
    assert set(both.action_space.spaces) == {"direction_rad", "length_index", "length_trim_m"}
    assert both.kick_lengths == (2.0, 4.0)
    assert both.action_space["length_trim_m"].high[0] == pytest.approx(0.05)


def test_fewer_robots_than_slots_are_masked():
    small = Layout("custom", 0, (1.0, 0.0), ((0.8, 0.0),), ((-3.0, 2.0),), 0, (0.0,), (math.pi,))
    env = KickPlan2DEnv()
    obs, info = env.reset(seed=0, options={"layout": small})
    lay = env.layout
    assert list(obs[lay.teammate_mask]) == [1, 0, 0] and list(obs[lay.opponent_mask]) == [
        1,
        0,
        0,
        0,
    ]
    assert list(obs[lay.teammates][2:]) == [0.0] * 4 and info["layout"] == "custom"
    state = env.state(obs)
    assert state.teammates.shape == (1, 2) and state.opponents.shape == (1, 2)
    # Straight at the goal from 3.5 m with nobody in the way: one kick scores.
    obs, reward, terminated, truncated, info = env.step(np.array([0.0]))
    assert terminated and not truncated and info["outcome"] == "goal" and info["kicks"] == 1
    assert reward == pytest.approx(1.0 - 0.005 * info["time_s"])


def play_strategy(env, policy, seed: int, games: int) -> list[dict]:
    """Episodes of ``env`` after ``reset(seed)``, one record per game (skipped ones included)."""
    records: list[dict] = []
    obs, info = env.reset(seed=seed)
    while True:
        records += info.get("skipped", [])
        if len(records) >= games:
            return records[:games]
        done = False
        while not done:
            obs, _, terminated, truncated, info = env.step(policy(obs))
            done = terminated or truncated
        records.append(info)
        obs, info = env.reset()


@pytest.mark.parametrize("kind", ["attack", "random"])
@pytest.mark.parametrize("length", [2.0, 4.0])
def test_strategies_through_the_env_are_evaluates_games(kind, length):
    games, seed = 6, 11
    cfg = EvalConfig(games=games, seed=seed, layouts=(kind,), kick_lengths=(length,))
    evaluated = run_tasks(cfg, workers=1)
    keys = ("outcome", "cause", "kicks", "time_s", "possession", "intersected")
    for strategy in ("planning", "reactive", "forward", "expert", "team"):
        env = KickPlan2DEnv(layout=kind, kick_lengths=(length,), length_trim=True)
        got = play_strategy(env, StrategyPolicy(strategy, env), seed, games)
        want = [r for r in evaluated if r["strategy"] == strategy]
        assert [tuple(g[k] for k in keys) for g in got] == [
            tuple(w[k] for k in keys) for w in want
        ], strategy
        assert [g["layout_index"] for g in got] == list(range(games))


def test_seeds_reproduce_episodes():
    def episode(env, seed):
        obs, _ = env.reset(seed=seed)
        out = [obs]
        rng = np.random.default_rng(0)
        done = False
        while not done:
            obs, reward, terminated, truncated, info = env.step(rng.uniform(-0.5, 0.5, 1))
            out += [obs, reward]
            done = terminated or truncated
        return out, info

    a = KickPlan2DEnv(game={"kick_direction_noise": 0.05})
    b = KickPlan2DEnv(game={"kick_direction_noise": 0.05})
    ea, ia = episode(a, 3)
    eb, ib = episode(b, 3)
    assert all(np.array_equal(x, y) for x, y in zip(ea, eb)) and ia == ib
    assert not np.array_equal(episode(a, 4)[0][0], ea[0])
    # reset() moves on to the run's next game; reset(seed) starts the run again.
    first, _ = a.reset(seed=3)
    second, info = a.reset()
    assert info["layout_index"] == 1 and not np.array_equal(first, second)
    assert np.array_equal(a.reset(seed=3)[0], first)
    assert np.array_equal(a.reset(options={"layout_index": 1})[0], second)


def test_reward_truncation_and_ball_model():
    alone = Layout("custom", 0, (0.0, 0.0), ((-0.2, 0.0),), (), None, (0.0,), ())
    env = KickPlan2DEnv(kick_lengths=(0.5,), game={"time_cap": 5.0}, reward={"kick_cost": 0.1})
    env.reset(seed=0, options={"layout": alone})
    rewards, truncated = [], False
    while not truncated:  # short kicks backwards, never out, until the time cap
        _, reward, terminated, truncated, info = env.step(np.array([math.pi]))
        assert not terminated
        rewards.append(reward)
    assert info["outcome"] == "timeout" and info["time_s"] == 5.0 and info["event"] == "timeout"
    assert sum(rewards) == pytest.approx(-0.1 * len(rewards) - 0.005 * 5.0)
    # An interception: straight into the opponent standing 1 m ahead.
    lay = Layout("custom", 0, (0.0, 0.0), ((-0.2, 0.0),), ((1.0, 0.0),), None, (0.0,), (math.pi,))
    env = KickPlan2DEnv(game={"pass_through_probability": 0.0})
    env.reset(seed=0, options={"layout": lay})
    _, reward, terminated, _, info = env.step(np.array([0.0]))
    assert terminated and info["outcome"] == "interception"
    assert reward == pytest.approx(-1.0 - 0.005 * info["time_s"])
    # A slow ball: the 2 m kick rolls sqrt(2 * 2 / 0.05) s, longer than the robot's walk.
    assert KickPlan2DEnv(ball_model="deceleration").config.params.ball_model.kind == "deceleration"
    slow = BallModel("deceleration", deceleration=0.05)
    env = KickPlan2DEnv(kick_lengths=(2.0,), ball_model=slow)
    env.reset(seed=0, options={"layout": alone})
    assert env.step(np.array([math.pi]))[4]["time_s"] == pytest.approx(math.sqrt(80.0))


def test_render_rgb_array_and_none():
    env = KickPlan2DEnv(render_mode="rgb_array")
    env.reset(seed=2)
    frame = env.render()
    assert frame.shape == (400, 550, 3) and frame.dtype == np.uint8
    col, row = env._raster.to_pixels(*env.game.ball)
    assert tuple(frame[int(row), int(col)]) == (255, 165, 0)  # the ball
    assert tuple(frame[5, 5]) == (63, 143, 63)  # turf in the border strip
    quiet = KickPlan2DEnv()
    quiet.reset(seed=2)
    assert quiet.render() is None and quiet._raster is None


def test_bad_actions_are_gymnasium_invalid_action():
    env = KickPlan2DEnv()
    env.reset(seed=0)
    for action, message in [
        (np.array([3.5]), r"'direction_rad' = 3.5 is outside \[-3.14159, 3.14159\]"),
        (np.array([np.nan]), "outside"),
        (np.array([0.1, 0.2]), r"shape \(1,\)"),
        (0.3, r"shape \(1,\)"),
    ]:
        with pytest.raises(InvalidKickAction, match=message) as err:
            env.step(action)
        assert isinstance(err.value, gym.error.InvalidAction | ValueError | KickplanError)
    two = KickPlan2DEnv(kick_lengths=(2.0, 4.0))
    two.reset(seed=0)
    with pytest.raises(gym.error.InvalidAction, match=r"'length_index' = 2 is outside 0..1"):
        two.step({"direction_rad": np.array([0.0]), "length_index": 2})
    with pytest.raises(ValueError, match="differ from the space's"):
        two.step({"direction_rad": np.array([0.0])})
    # A refused action leaves the game as it was.
    assert two.game.kicks == 0


def test_step_out_of_order_is_reset_needed():
    env = KickPlan2DEnv()
    with pytest.raises(EpisodeOver, match="call reset"):
        env.step(np.array([0.0]))
    with pytest.raises(gym.error.ResetNeeded):
        gym.make(ENV_2D).step(np.array([0.0]))  # gymnasium's OrderEnforcing
    lay = Layout("custom", 0, (3.5, 0.0), ((3.3, 0.0),), (), None, (0.0,), ())
    env.reset(seed=0, options={"layout": lay})
    assert env.step(np.array([0.0]))[2]  # a goal
    with pytest.raises(gym.error.ResetNeeded, match=r"the episode is over \(goal\)"):
        env.step(np.array([0.0]))


def test_bad_options():
    with pytest.raises(UnknownOption, match="unknown option.*'speed'.*valid options are layout"):
        KickPlan2DEnv(speed=3)
    with pytest.raises(TypeError, match="'speed'"):
        gym.make(ENV_2D, speed=3)
    cases = [
        ({"layout": "corner"}, ValueError, "unknown layout 'corner'; choose random, attack"),
        ({"kick_lengths": (12.0,)}, ValueError, r"12.0 is not a length in \[0.2, 9.0\] m"),
        ({"kick_lengths": (2.0, 2.0)}, ValueError, "repeat"),
        ({"ball_model": "fast"}, ValueError, "neither 'constant', 'deceleration'"),
        ({"game": {"time_cap": -1.0}}, ValueError, "game.time_cap: must be > 0"),
        ({"game": {"timecap": 1.0}}, TypeError, "'timecap'; valid options are params"),
        ({"reward": {"goal": "big"}}, ValueError, "reward.goal: must be a finite number"),
        ({"render_mode": "human"}, ValueError, "unknown render mode 'human'"),
        ({"teammate_slots": 0}, ValueError, "teammate_slots: must be an integer >= 1"),
    ]
    for options, kind, message in cases:
        with pytest.raises(kind, match=message) as err:
            KickPlan2DEnv(**options)
        assert isinstance(err.value, KickplanError), options
    env = KickPlan2DEnv()
    with pytest.raises(UnknownOption, match="reset: unknown option.*'index'"):
        env.reset(seed=0, options={"index": 3})
    with pytest.raises(EnvOptionError, match="layout_index: must be an integer >= 0"):
        env.reset(seed=0, options={"layout_index": -1})
    crowd = Layout("custom", 0, (0.0, 0.0), ((0.2, 0.0),) * 4, (), None, (0.0,) * 4, ())
    with pytest.raises(EnvOptionError, match="do not fit"):
        env.reset(seed=0, options={"layout": crowd})


def test_registration_guard_and_fresh_process():
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # gymnasium warns when an id is registered twice
        kickplan.envs.register_envs()
        kickplan.envs.register_envs()
    spec = gym.spec(ENV_2D)
    assert spec.entry_point == "kickplan.envs.kick2d:KickPlan2DEnv"
    assert gym.spec("kickplan/KickPlanMujoco-v0").entry_point == (
        "sim_mujoco.gym_env:KickPlanMujocoEnv"
    )
    code = (
        "import sys, gymnasium as gym\n"
        "from importlib.metadata import entry_points\n"
        "(ep,) = [e for e in entry_points(group='gymnasium.envs') if e.name == 'kickplan']\n"
        "assert ep.value == 'kickplan.envs:register_envs'\n"
        "env = gym.make('kickplan.envs:kickplan/KickPlan2D-v0')\n"
        "obs, info = env.reset(seed=0)\n"
        "env.step(env.action_space.sample())\n"
        "gym.make('kickplan/KickPlan2D-v0', layout='random')\n"
        "assert 'mujoco' not in sys.modules, 'importing kickplan.envs imported mujoco'\n"
        "print('ok', obs.shape)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "ok (32,)"


@pytest.mark.parametrize("asynchronous", [False, True], ids=["sync", "async"])
def test_vector_env_plays_the_seeded_games(asynchronous):
    from kickplan.envs.vector import make_vector_env

    envs = make_vector_env(2, asynchronous=asynchronous, layout="random")
    try:
        obs, info = envs.reset(seed=7)
        singles = [KickPlan2DEnv(layout="random") for _ in range(2)]
        for i, env in enumerate(singles):
            assert np.array_equal(obs[i], env.reset(seed=7 + i)[0])
        rng = np.random.default_rng(1)
        ended = 0
        for _ in range(30):
            actions = rng.uniform(-1.0, 1.0, (2, 1))
            obs, reward, terminated, truncated, info = envs.step(actions)
            for i, env in enumerate(singles):
                o, r, te, tr, inf = env.step(actions[i])
                assert r == reward[i] and te == terminated[i] and tr == truncated[i]
                if te or tr:  # SAME_STEP: the vector env already reset this one
                    ended += 1
                    assert np.array_equal(info["final_obs"][i], o)
                    o, _ = env.reset()
                assert np.array_equal(obs[i], o)
        assert ended > 2
    finally:
        envs.close()
    with pytest.raises(UnknownOption):
        make_vector_env(2, asynchronous=asynchronous, colour="red")
