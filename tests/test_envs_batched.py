"""BatchedVectorEnv: worker processes stepping batches of 2D envs, the same
games as one SyncVectorEnv of all the envs."""

from __future__ import annotations

import numpy as np
import pytest

from kickplan.envs import BatchedVectorEnv, EnvOptionError, UnknownOption
from kickplan.envs.vector import make_vector_env


def test_the_batched_env_plays_the_sync_envs_games() -> None:
    batched = BatchedVectorEnv(5, workers=2, layout="random")  # uneven chunks: 3 + 2
    sync = make_vector_env(5, asynchronous=False, layout="random")
    try:
        assert batched.observation_space == sync.observation_space
        assert batched.action_space == sync.action_space
        obs_b, info_b = batched.reset(seed=11)
        obs_s, info_s = sync.reset(seed=11)
        np.testing.assert_array_equal(obs_b, obs_s)
        np.testing.assert_array_equal(info_b["seed"], info_s["seed"])
        rng = np.random.default_rng(1)
        ended = 0
        for _ in range(60):
            actions = rng.uniform(-np.pi, np.pi, (5, 1))
            out_b, out_s = batched.step(actions), sync.step(actions)
            for b, s in zip(out_b[:4], out_s[:4]):
                np.testing.assert_array_equal(b, s)
            assert set(out_b[4]) == set(out_s[4])
            for key in ("outcome", "_outcome", "kicks", "time_s"):
                if key in out_s[4]:
                    np.testing.assert_array_equal(out_b[4][key], out_s[4][key])
            ended += int(np.sum(out_s[2] | out_s[3]))
        assert ended > 10  # games ended and were reset within the step, in both
    finally:
        batched.close()
        sync.close()


def test_bad_counts_and_options_raise_before_any_worker_starts() -> None:
    with pytest.raises(EnvOptionError):
        BatchedVectorEnv(2, workers=3)
    with pytest.raises(UnknownOption):
        BatchedVectorEnv(2, workers=1, no_such_option=1)
