"""Run the paper's experiment: every (layout, kick length, strategy) game, in a process pool.

Game ``(kind, k, kick_length, strategy)`` plays layout ``make_layout(kind, k,
seed)`` with the generator :func:`game_rng` ``(seed, kind, k)``: every strategy
meets the same layouts and the same stream of draws, and results do not depend
on the number of workers or on the order games finish in. Finished games are
handed to ``on_result`` as they come (the CLI appends them to a file), so a run
that stops early keeps them.
"""

from __future__ import annotations

import math
import multiprocessing as mp
from collections.abc import Callable, Sequence
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from kickplan.errors import InvalidInput
from kickplan.game.config import GameConfig, GameError
from kickplan.game.expert_builder import expert_table_for
from kickplan.game.expert_table import ExpertTable, load_expert_table
from kickplan.game.layouts import LAYOUT_KINDS, Layout, make_layout, seeded_rng
from kickplan.game.nearest_possession import nearest_possession
from kickplan.game.simulator import Game, play
from kickplan.game.strategies import STRATEGIES, Policy, check_strategy_name, make_policy

__all__ = [
    "EvalConfig",
    "GameTask",
    "WorkerDied",
    "game_rng",
    "game_tasks",
    "play_task",
    "run_tasks",
    "summarize",
    "wilson_interval",
    "expert_tables",
]


class WorkerDied(InvalidInput):
    """A worker process of the pool ended abruptly; the games finished before are kept."""


@dataclass(frozen=True)
class EvalConfig:
    """What to play.

    Attributes:
        strategies: strategy names (:data:`~kickplan.game.strategies.STRATEGIES`).
        layouts: layout kinds (:data:`~kickplan.game.layouts.LAYOUT_KINDS`).
        kick_lengths: kick lengths [m], one setup each.
        games: layouts of each kind.
        seed: seed of layouts and draws.
        game: the rules.
        ball_offset: the ball's distance from our robot in the layouts [m].
        expert_table: a table file for ``expert`` (all kick lengths), or None for
            the shipped table of each kick length.
    """

    strategies: tuple[str, ...] = STRATEGIES
    layouts: tuple[str, ...] = ("random", "attack")
    kick_lengths: tuple[float, ...] = (2.0, 4.0)
    games: int = 100
    seed: int = 0
    game: GameConfig = field(default_factory=GameConfig)
    ball_offset: float = 0.2
    expert_table: str | None = None

    def __post_init__(self) -> None:
        if not self.strategies:
            raise GameError("--strategies", f"choose at least one of {', '.join(STRATEGIES)}")
        for s in self.strategies:
            check_strategy_name(s, "--strategies")
        if not self.layouts:
            raise GameError("--layouts", f"choose at least one of {', '.join(LAYOUT_KINDS)}")
        for k in self.layouts:
            if k not in LAYOUT_KINDS:
                raise GameError(
                    "--layouts", f"unknown layout {k!r}; choose {', '.join(LAYOUT_KINDS)}"
                )
        if isinstance(self.games, bool) or not isinstance(self.games, int) or self.games < 1:
            raise GameError("--games", f"must be an integer >= 1, got {self.games!r}")
        if not self.kick_lengths:
            raise GameError("--kick-lengths", "give at least one kick length [m]")
        for L in self.kick_lengths:
            if not (math.isfinite(L) and 0.2 <= L <= 9.0):
                raise GameError("--kick-lengths", f"kick length {L!r} m is outside [0.2, 9.0] m")

    def layout(self, kind: str, index: int) -> Layout:
        return make_layout(
            kind, index, self.seed, self.ball_offset, self.game.field, self.game.goalkeeper_depth
        )


@dataclass(frozen=True)
class GameTask:
    """One game: layout ``index`` of ``layout``, played by ``strategy`` with ``kick_length`` [m]."""

    layout: str
    index: int
    kick_length: float
    strategy: str

    @property
    def game_id(self) -> str:
        return f"{self.layout}-{self.index:03d}-{self.kick_length:g}m-{self.strategy}"


def game_rng(seed: int, kind: str, index: int) -> np.random.Generator:
    """The draws of the games on layout ``index`` of ``kind`` (the same for every strategy)."""
    return seeded_rng((seed, LAYOUT_KINDS[kind], index, 0x9A3E))


def game_tasks(cfg: EvalConfig) -> list[GameTask]:
    """All games, setup by setup (layout, then kick length, then strategy)."""
    return [
        GameTask(kind, k, float(L), s)
        for kind in cfg.layouts
        for L in cfg.kick_lengths
        for s in cfg.strategies
        for k in range(cfg.games)
    ]


def expert_tables(cfg: EvalConfig) -> dict[float, ExpertTable]:
    """The expert's table per kick length (``--expert-table``, shipped, or built now)."""
    if "expert" not in cfg.strategies:
        return {}
    if cfg.expert_table is not None:
        table = load_expert_table(cfg.expert_table)
        return {float(L): table for L in cfg.kick_lengths}
    # No shipped table for a length: one built the way the shipped ones were.
    return {float(L): expert_table_for(L, cfg.game.params.ball_model) for L in cfg.kick_lengths}


PolicyFactory = Callable[[str, float, GameConfig, "ExpertTable | None"], Policy]


def default_policy_factory(
    strategy: str, kick_length: float, game: GameConfig, table: ExpertTable | None
) -> Policy:
    return make_policy(strategy, kick_length, game.params, game.field, table)


def play_task(
    task: GameTask,
    cfg: EvalConfig,
    policy: Policy,
) -> dict[str, Any]:
    """Play one game; its record (see :meth:`GameResult.to_dict`) with the task's keys."""
    layout = cfg.layout(task.layout, task.index)
    game = Game(cfg.game, layout, game_rng(cfg.seed, task.layout, task.index))
    result = play(game, policy)
    record = {
        "game": task.game_id,
        "layout": task.layout,
        "layout_index": task.index,
        "kick_length": task.kick_length,
        "strategy": task.strategy,
        **result.to_dict(),
    }
    if cfg.game.teammates_follow:  # the definition assumes our robots follow the ball
        record["possession_nearest"] = nearest_possession(record["log"], layout, cfg.game)
    return record


# -- worker side ------------------------------------------------------------------------
_WORKER: dict[str, Any] = {}


def _init_worker(cfg: EvalConfig, tables: dict[float, ExpertTable], factory: PolicyFactory) -> None:
    _WORKER.clear()
    _WORKER.update(cfg=cfg, tables=tables, factory=factory, policies={})


def _policy(strategy: str, kick_length: float) -> Policy:
    policies = _WORKER["policies"]
    key = (strategy, kick_length)
    if key not in policies:
        policies[key] = _WORKER["factory"](
            strategy, kick_length, _WORKER["cfg"].game, _WORKER["tables"].get(kick_length)
        )
    return policies[key]


def _play_chunk(tasks: Sequence[GameTask]) -> list[dict[str, Any]]:
    cfg = _WORKER["cfg"]
    return [play_task(t, cfg, _policy(t.strategy, t.kick_length)) for t in tasks]


def run_tasks(
    cfg: EvalConfig,
    tasks: Sequence[GameTask] | None = None,
    workers: int = 2,
    on_result: Callable[[dict[str, Any]], None] | None = None,
    policy_factory: PolicyFactory = default_policy_factory,
    tables: dict[float, ExpertTable] | None = None,
    chunk: int = 25,
) -> list[dict[str, Any]]:
    """Play ``tasks`` (default: all of ``cfg``); records in task order.

    ``workers <= 1`` plays in this process. Raises :class:`WorkerDied` if a
    worker process ends abruptly, after passing every finished game to
    ``on_result``.
    """
    tasks = list(game_tasks(cfg) if tasks is None else tasks)
    if tables is None:
        tables = expert_tables(cfg)
    order = {t.game_id: k for k, t in enumerate(tasks)}
    results: list[dict[str, Any]] = []

    def take(records: list[dict[str, Any]]) -> None:
        for r in records:
            results.append(r)
            if on_result is not None:
                on_result(r)

    if workers <= 1:
        _init_worker(cfg, tables, policy_factory)
        for t in tasks:
            take(_play_chunk([t]))
    else:
        chunks = [tasks[i : i + chunk] for i in range(0, len(tasks), chunk)]
        ctx = mp.get_context("fork") if "fork" in mp.get_all_start_methods() else None
        pool = ProcessPoolExecutor(
            max_workers=workers,
            mp_context=ctx,
            initializer=_init_worker,
            initargs=(cfg, tables, policy_factory),
        )
        try:
            pending = {pool.submit(_play_chunk, c) for c in chunks}
            while pending:
                done, pending = wait(pending, return_when=FIRST_COMPLETED)
                for fut in done:
                    try:
                        take(fut.result())
                    except BrokenProcessPool:
                        # Collect what other chunks finished before reporting.
                        for other in pending:
                            if other.done() and not other.exception():
                                take(other.result())
                        raise WorkerDied(
                            "workers",
                            f"a worker process died; {len(results)} of {len(tasks)} games "
                            "had finished and are kept",
                        ) from None
        finally:
            pool.shutdown(wait=True, cancel_futures=True)
    results.sort(key=lambda r: order[r["game"]])
    return results


# -- summaries --------------------------------------------------------------------------
def wilson_interval(successes: int, n: int, z: float = 1.959963984540054) -> tuple[float, float]:
    """95 % Wilson score interval of a success rate."""
    if n == 0:
        return (0.0, 1.0)
    p = successes / n
    denom = 1 + z * z / n
    centre = (p + z * z / (2 * n)) / denom
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / denom
    return (max(0.0, centre - half), min(1.0, centre + half))


def summarize(records: Sequence[dict[str, Any]], cfg: EvalConfig) -> dict[str, Any]:
    """The SPEC section 6 summary: ``{"setups": [...]}`` in setup order (extra keys added)."""
    setups = []
    for kind in cfg.layouts:
        for L in cfg.kick_lengths:
            for s in cfg.strategies:
                rs = [
                    r
                    for r in records
                    if r["layout"] == kind and r["kick_length"] == float(L) and r["strategy"] == s
                ]
                won = [r for r in rs if r["success"]]
                n, w = len(rs), len(won)

                def mean(key: str, rows: list[dict[str, Any]]) -> float | None:
                    return float(np.mean([r[key] for r in rows])) if rows else None

                causes: dict[str, int] = {}
                for r in rs:
                    causes[r["cause"]] = causes.get(r["cause"], 0) + 1
                lo, hi = wilson_interval(w, n)
                setups.append(
                    {
                        "layout": kind,
                        "kick_length": float(L),
                        "strategy": s,
                        "games": n,
                        "success_rate": w / n if n else None,
                        "time_s": mean("time_s", won),
                        "kicks": mean("kicks", won),
                        "possession": mean("possession", won),
                        # The robot nearest the ball is ours (the paper's reading), won games.
                        "possession_nearest": mean("possession_nearest", won)
                        if all("possession_nearest" in r for r in won)
                        else None,
                        "intersected": mean("intersected", rs),
                        "successes": w,
                        "success_ci95": [lo, hi],
                        "causes": dict(sorted(causes.items())),
                    }
                )
    return {"setups": setups}
