"""Where games run: this process, a local process pool, or Ray tasks on a cluster.

Every backend calls :func:`~sim_mujoco.validate.execute.execute_game` on a
:class:`~sim_mujoco.validate.games.GameSpec` and hands each
:class:`~sim_mujoco.validate.execute.GameOutput` to ``on_done`` **in this
process** as soon as it finishes (the driver writes the files, so Ray workers
need no shared disk). Because a game's result depends only on its spec and the
config, all backends give the same records for the same seed.

Workers are reused: a pool worker or a Ray worker plays game after game. That
is safe because a game no longer depends on what its process ran before
(``sim_mujoco/README.md``, "Replay"): placo's walk drew its start-up noise from
the process's one ``rand()`` generator, so a game played after another one came
out about 1e-12 m off (once chaotic contacts grew that, another outcome), and
until that was found every physics game got a process of its own, about 1.2 s
of imports and numba's cache load each. ``tests/test_validate_replay.py``
holds the game to it.

A worker that dies (killed, out of memory, a crash in C) is detected: in the
process pool, the games in flight when the pool broke are replayed one at a
time in fresh single-worker pools, so only the game that kills its worker is
recorded as ``error`` with cause ``worker_died``; under Ray the task fails with
``max_retries=0`` and is recorded the same way.
"""

from __future__ import annotations

import concurrent.futures as cf
import multiprocessing
from collections.abc import Callable, Sequence

from kickplan.errors import InvalidInput
from sim_mujoco.validate.config import ValidateConfig
from sim_mujoco.validate.execute import GameOutput, error_output, execute_game
from sim_mujoco.validate.games import GameSpec

__all__ = ["BACKENDS", "run_games", "execute_in_fresh_process"]

BACKENDS = ("local", "ray")

OnDone = Callable[[GameOutput], None]


def run_games(
    specs: Sequence[GameSpec],
    config: ValidateConfig,
    on_done: OnDone,
    *,
    backend: str = "local",
    workers: int = 1,
    ray_address: str | None = None,
) -> None:
    """Play ``specs``; ``on_done`` gets each output as it finishes (in completion order)."""
    if workers < 1:
        raise InvalidInput("--workers", f"must be >= 1, got {workers}")
    if backend == "local":
        if workers == 1:
            for spec in specs:
                on_done(execute_game(spec, config))
        else:
            _run_pool(specs, config, on_done, workers)
    elif backend == "ray":
        _run_ray(specs, config, on_done, workers, ray_address)
    else:
        raise InvalidInput(
            "--backend", f"unknown backend {backend!r}; choose {', '.join(BACKENDS)}"
        )


def _pool(workers: int) -> cf.ProcessPoolExecutor:
    # spawn: a worker never inherits an OpenGL context or numba threads from the driver.
    return cf.ProcessPoolExecutor(
        max_workers=workers, mp_context=multiprocessing.get_context("spawn")
    )


def execute_in_fresh_process(spec: GameSpec, config: ValidateConfig) -> GameOutput:
    """Play one game in a new spawned process, recording a death of that process.

    How the pool replays the games that were in flight when it broke, one at a
    time, so that only the game that kills its worker is recorded as such.
    """
    pool = _pool(1)
    try:
        return pool.submit(execute_game, spec, config).result()
    except cf.process.BrokenProcessPool as exc:
        return error_output(spec, config, "worker_died", f"the worker process died: {exc}")
    except Exception as exc:  # pickling trouble and the like: this game only
        return error_output(spec, config, "worker_error", repr(exc))
    finally:
        pool.shutdown(wait=True)


def _run_pool(
    specs: Sequence[GameSpec], config: ValidateConfig, on_done: OnDone, workers: int
) -> None:
    suspects: list[GameSpec] = []
    pool = _pool(workers)
    try:
        futures = {pool.submit(execute_game, s, config): s for s in specs}
        for fut in cf.as_completed(futures):
            spec = futures[fut]
            try:
                out = fut.result()
            except cf.process.BrokenProcessPool:
                suspects.append(spec)
                continue
            except Exception as exc:  # pickling trouble and the like: this game only
                out = error_output(spec, config, "worker_error", repr(exc))
            on_done(out)
    finally:
        pool.shutdown(wait=True, cancel_futures=True)
    # Replay the games that were in flight (or queued) when the pool broke, one per pool.
    for spec in suspects:
        on_done(execute_in_fresh_process(spec, config))


def _run_ray(
    specs: Sequence[GameSpec],
    config: ValidateConfig,
    on_done: OnDone,
    workers: int,
    address: str | None,
) -> None:
    try:
        import ray
    except ImportError:
        raise InvalidInput(
            "--backend", "ray is not installed; install the extra: pip install 'kickplan[ray]'"
        ) from None
    started = False
    if not ray.is_initialized():
        if address:
            ray.init(address=address, log_to_driver=False)
        else:
            ray.init(num_cpus=workers, log_to_driver=False, include_dashboard=False)
        started = True
    try:
        task = ray.remote(num_cpus=1, max_retries=0)(execute_game)
        config_ref = ray.put(config)
        pending = {task.remote(s, config_ref): s for s in specs}
        while pending:
            done, _ = ray.wait(list(pending), num_returns=1)
            for ref in done:
                spec = pending.pop(ref)
                try:
                    out = ray.get(ref)
                except ray.exceptions.RayError as exc:
                    cause = "worker_died" if "Worker" in type(exc).__name__ else "worker_error"
                    out = error_output(
                        spec, config, cause, f"{type(exc).__name__}: {exc}".splitlines()[0]
                    )
                on_done(out)
    finally:
        if started:
            ray.shutdown()
