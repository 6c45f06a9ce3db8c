"""The 2D twin of a physics game: its layout and strategy in ``kickplan evaluate``'s simulator.

The twin uses the kick length the physics game planned with (the one the
robot's kick table reaches), the run's planner parameters and ball model, and
the game's own seed for the pass-through draws, so physics and 2D differ only
by what the 2D rules leave out.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from kickplan.scenario import Scenario
from sim_mujoco.validate.config import ValidateConfig
from sim_mujoco.validate.games import GameSpec

__all__ = ["play_2d", "layout_of", "policy_for"]


def layout_of(scenario: Scenario, kind: str = "scenario", index: int = 0):
    """A :class:`kickplan.game.layouts.Layout` with the scenario's positions."""
    from kickplan.game.layouts import Layout

    gk = scenario.opponent_goalkeeper
    if gk is None:
        gk = len(scenario.opponents) - 1 if scenario.opponents else 0
    heads_ours = scenario.teammate_headings or tuple(0.0 for _ in scenario.teammates)
    heads_theirs = scenario.opponent_headings or tuple(np.pi for _ in scenario.opponents)
    return Layout(
        kind=kind,
        index=index,
        ball=scenario.ball,
        teammates=scenario.teammates,
        opponents=scenario.opponents,
        goalkeeper=gk,
        teammate_headings=tuple(heads_ours),
        opponent_headings=tuple(heads_theirs),
    )


def policy_for(strategy: str, kick_length: float, config: ValidateConfig, scenario: Scenario):
    """The ``kickplan evaluate`` policy of ``strategy`` with the run's parameters."""
    from kickplan.game.strategies import make_policy

    table = None
    if strategy == "expert":
        from kickplan.game.expert_table import default_table_path, load_expert_table

        path = config.expert_table or default_table_path(kick_length)
        if path is None:
            from kickplan.game.config import GameError

            raise GameError(
                "expert_table",
                f"no expert table ships for {kick_length:g} m kicks; give --expert-table",
            )
        table = load_expert_table(path)
    return make_policy(strategy, kick_length, config.params, scenario.field, table)


def _reachable_length(spec: GameSpec, config: ValidateConfig) -> float:
    """The kick length a physics game of ``spec`` plans with (for a game that never started,
    so its twin still plays what physics would have played, not the requested length)."""
    if config.runner != "physics":
        return spec.kick_length
    try:
        from controllers import KickTable
        from sim_mujoco.validate.physics_game import usable_kick_length

        table = KickTable.load(config.kick_table)
    except Exception:  # an unreadable table: the physics record says why
        return spec.kick_length
    return usable_kick_length(spec.kick_length, table.shortest, table.longest)[0]


def play_2d(spec: GameSpec, config: ValidateConfig, record: dict[str, Any]) -> dict[str, Any]:
    """Play the 2D twin; returns the simulator's result (``outcome``, ``cause``, ``time_s`` ...)."""
    from kickplan.game.config import GameConfig
    from kickplan.game.simulator import Game, play

    scenario = spec.scenario_value()
    length = float(record.get("kick_length_used") or _reachable_length(spec, config))
    gc = GameConfig(
        params=config.params, field=scenario.field, reach=config.reach, time_cap=config.time_cap
    )
    game = Game(gc, layout_of(scenario, spec.source, spec.index), np.random.default_rng(spec.seed))
    result = play(game, policy_for(spec.strategy, length, config, scenario))
    d = result.to_dict(with_log=False)
    d["kick_length"] = length
    # The 2D game's possession counts one of ours within its reach of the ball.
    d["possession_radius_m"] = config.reach
    d["kick_events"] = [k.event for k in result.log]
    return d
