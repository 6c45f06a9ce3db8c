"""Nearest-robot possession: the replay matches the game, and the share is what it says."""

from __future__ import annotations

import numpy as np
import pytest

from kickplan.game import Game, GameConfig, make_layout, make_policy
from kickplan.game.nearest_possession import (
    nearest_ours_time,
    nearest_possession,
    replay_positions,
)


@pytest.mark.parametrize("strategy", ["team", "planning", "forward"])
def test_the_replay_puts_every_robot_where_the_game_had_it(strategy: str) -> None:
    config = GameConfig()
    for k in range(4):
        layout = make_layout("attack", k, 0)
        game = Game(config, layout, np.random.default_rng(k))
        policy = make_policy(strategy, 4.0)
        seen = []
        while not game.done:
            state = game.observe()
            seen.append((state.teammates.copy(), state.opponents.copy()))
            game.kick(*policy(state))
        log = [kick.to_dict() for kick in game.result().log]
        replayed = [
            (m.copy(), o.copy())
            for _, phase, m, o, _ in replay_positions(log, layout, config)
            if phase == "roll"
        ]
        assert len(replayed) == len(seen)
        for (m0, o0), (m1, o1) in zip(seen, replayed):
            np.testing.assert_allclose(m1, m0, atol=1e-12, rtol=0)
            np.testing.assert_allclose(o1, o0, atol=1e-12, rtol=0)
        share = nearest_possession(log, layout, config)
        assert 0.0 <= share <= 1.0


def test_nearest_ours_time_at_a_resting_ball() -> None:
    """Ball resting at the origin; ours 1 m away, theirs 2 m away, all walking in at
    0.25 m/s and stopping 0.2 m short: ours stays nearest all along (a tie would be
    ours too); swap them and it never is."""
    near = np.array([[1.0, 0.0]])
    far = np.array([[-2.0, 0.0]])
    args = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 6.0, 0, 1.0, 0.5, 0.0)
    tail = (-1, 4.3, 1.3, 0.0, 0.0, 0.25, 0.2, 0.02)
    assert nearest_ours_time(*args, near, far, *tail) == pytest.approx(6.0)
    assert nearest_ours_time(*args, far, near, *tail) == pytest.approx(0.0, abs=1e-12)
