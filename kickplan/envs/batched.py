"""A vector env whose worker processes each step a batch of 2D envs.

gymnasium's ``AsyncVectorEnv`` runs one env per worker and pays a pipe round
trip per env per step. A 2D kick costs about 35 µs, the round trip several
times that, so two async workers measured fewer kicks per second than one
process. Here each of ``workers`` processes holds ``num_envs / workers`` envs in
a ``SyncVectorEnv`` and answers one message per step for all of them; the
parent only slices the actions and joins the results.

The result is the same as one ``SyncVectorEnv`` of ``num_envs`` envs: env ``i``
plays seed ``seed + i`` after ``reset(seed=seed)``, with gymnasium's
``SAME_STEP`` autoreset (tested).
"""

from __future__ import annotations

import contextlib
import multiprocessing as mp
from multiprocessing.connection import Connection
from typing import Any

import gymnasium as gym
import numpy as np

from kickplan.envs.errors import EnvOptionError
from kickplan.envs.kick2d import KickPlan2DEnv

__all__ = ["BatchedVectorEnv"]


def _worker(conn: Connection, count: int, options: dict[str, Any]) -> None:
    envs = gym.vector.SyncVectorEnv(
        [lambda: KickPlan2DEnv(**options) for _ in range(count)],
        autoreset_mode=gym.vector.AutoresetMode.SAME_STEP,
    )
    try:
        while True:
            command, payload = conn.recv()
            if command == "step":
                conn.send(envs.step(payload))
            elif command == "reset":
                seeds, reset_options = payload
                conn.send(envs.reset(seed=seeds, options=reset_options))
            else:  # "close"
                break
    except (EOFError, KeyboardInterrupt):  # the parent went away
        pass
    finally:
        envs.close()
        conn.close()


def _slice(actions: Any, lo: int, hi: int) -> Any:
    if isinstance(actions, dict):
        return {k: _slice(v, lo, hi) for k, v in actions.items()}
    return np.asarray(actions)[lo:hi]


def _merge_infos(parts: list[dict[str, Any]], sizes: list[int]) -> dict[str, Any]:
    """Join the chunks' vector infos: arrays end to end, a key absent from a chunk
    filled with zeros (objects: None) and masked out by its ``_key``."""
    out: dict[str, Any] = {}
    keys = list(dict.fromkeys(k for p in parts for k in p))
    for key in keys:
        present = [p.get(key) for p in parts]
        if any(isinstance(v, dict) for v in present):
            out[key] = _merge_infos([v if isinstance(v, dict) else {} for v in present], sizes)
            continue
        template = next(np.asarray(v) for v in present if v is not None)
        chunks = []
        for value, n in zip(present, sizes):
            if value is None:
                value = np.zeros(n, dtype=template.dtype)
                if template.dtype == object:
                    value[:] = None
            chunks.append(np.asarray(value))
        out[key] = np.concatenate(chunks)
    return out


class BatchedVectorEnv(gym.vector.VectorEnv):
    """``num_envs`` :class:`KickPlan2DEnv` in ``workers`` processes, a batch each.

    Args:
        num_envs: envs in all (at least ``workers``).
        workers: worker processes (one per core is the point).
        **options: :class:`KickPlan2DEnv` options, checked here before any worker starts.
    """

    def __init__(self, num_envs: int = 16, workers: int = 2, **options: Any) -> None:
        if not (
            isinstance(num_envs, int) and isinstance(workers, int) and 1 <= workers <= num_envs
        ):
            raise EnvOptionError(
                "workers", f"need 1 <= workers <= num_envs, got {workers}, {num_envs}"
            )
        probe = KickPlan2DEnv(**options)  # bad options raise here, in the caller's process
        self.num_envs = num_envs
        self.single_observation_space = probe.observation_space
        self.single_action_space = probe.action_space
        self.observation_space = gym.vector.utils.batch_space(probe.observation_space, num_envs)
        self.action_space = gym.vector.utils.batch_space(probe.action_space, num_envs)
        self.metadata = {**probe.metadata, "autoreset_mode": gym.vector.AutoresetMode.SAME_STEP}
        probe.close()
        base, extra = divmod(num_envs, workers)
        self._sizes = [base + (1 if w < extra else 0) for w in range(workers)]
        self._bounds = np.cumsum([0, *self._sizes]).tolist()
        context = mp.get_context("spawn")  # no fork of a parent holding numba/threads
        self._conns: list[Connection] = []
        self.processes: list[Any] = []  # the worker processes (as AsyncVectorEnv names them)
        for size in self._sizes:
            parent, child = context.Pipe()
            proc = context.Process(target=_worker, args=(child, size, options), daemon=True)
            proc.start()
            child.close()
            self._conns.append(parent)
            self.processes.append(proc)
        self.closed = False

    def _gather(self) -> list[Any]:
        return [conn.recv() for conn in self._conns]

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        for w, conn in enumerate(self._conns):
            lo, hi = self._bounds[w], self._bounds[w + 1]
            seeds = None if seed is None else [seed + i for i in range(lo, hi)]
            conn.send(("reset", (seeds, options)))
        parts = self._gather()
        obs = np.concatenate([p[0] for p in parts])
        return obs, _merge_infos([p[1] for p in parts], self._sizes)

    def step(
        self, actions: Any
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, dict[str, Any]]:
        for w, conn in enumerate(self._conns):
            conn.send(("step", _slice(actions, self._bounds[w], self._bounds[w + 1])))
        parts = self._gather()
        obs, reward, terminated, truncated = (
            np.concatenate([p[k] for p in parts]) for k in range(4)
        )
        return obs, reward, terminated, truncated, _merge_infos([p[4] for p in parts], self._sizes)

    def close_extras(self, **kwargs: Any) -> None:
        for conn in self._conns:
            with contextlib.suppress(BrokenPipeError, OSError):  # a worker already gone
                conn.send(("close", None))
        for proc in self.processes:
            proc.join(timeout=5)
            if proc.is_alive():
                proc.terminate()
        for conn in self._conns:
            conn.close()
