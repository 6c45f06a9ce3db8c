"""The strategy of a game, by name or import path, with the run's parameters.

Every strategy decides through :mod:`kickplan.game.strategies` (the public
decision interface, ``docs/strategies.md``); this only builds it for a game:
its kick length, the run's planner parameters and heuristic, the scenario's
field, and for ``expert`` its table.
"""

from __future__ import annotations

from kickplan.game.decision import StrategyContext
from kickplan.game.strategies import Strategy, load_strategy
from kickplan.scenario import Scenario
from sim_mujoco.match.config import MatchConfig

__all__ = ["strategy_for"]


def strategy_for(
    strategy: str, kick_length: float, config: MatchConfig, scenario: Scenario
) -> Strategy:
    """The strategy ``strategy`` for a game of ``scenario`` planned with ``kick_length`` [m].

    Raises:
        StrategyError: an import path that cannot be imported or built.
        GameError: an unknown name.
    """
    table = None
    if strategy == "expert":
        from kickplan.game.expert_builder import expert_table_for
        from kickplan.game.expert_table import load_expert_table

        # The robot's kick table caps the length (3.4 m for 4 m asked), for which no
        # table ships: one is built the way the shipped ones were, as evaluate does.
        table = (
            load_expert_table(config.expert_table)
            if config.expert_table
            else expert_table_for(kick_length, config.params.ball_model)
        )
    context = StrategyContext(
        kick_lengths=(float(kick_length),),
        params=config.params,
        field=scenario.field,
        heuristic=config.heuristic,
    )
    return load_strategy(strategy, context, table)
