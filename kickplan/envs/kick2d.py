"""``kickplan/KickPlan2D-v0``: the 2D game of ``kickplan evaluate`` as a gymnasium env."""

from __future__ import annotations

from dataclasses import replace
from typing import Any

import gymnasium as gym
import numpy as np

from kickplan.envs.actions import KickActions
from kickplan.envs.episodes import EpisodeCursor, check_reset_options
from kickplan.envs.errors import EnvOptionError, EpisodeOver
from kickplan.envs.observation import ObservationLayout
from kickplan.envs.options import (
    RewardConfig,
    check_env_options,
    check_kick_lengths,
    override,
    with_ball_model,
)
from kickplan.game.config import GameConfig
from kickplan.game.evaluation import game_rng
from kickplan.game.layouts import Layout, make_layout
from kickplan.game.simulator import Game, KickOutcome

__all__ = ["KickPlan2DEnv", "MAX_KICKS"]

#: An episode is truncated after this many kicks (``kickplan.game.play``'s bound;
#: the time cap ends every real game long before).
MAX_KICKS = 10_000


class KickPlan2DEnv(gym.Env):
    """One episode is one game of the paper's 2D simulator; one step is one kick.

    **Action** (:mod:`kickplan.envs.actions`): the kick direction in the field
    frame, ``Box(-π, π, (1,), float64)`` [rad]; with several ``kick_lengths`` (or
    ``length_trim=True``) a ``Dict`` of ``direction_rad``, ``length_index``
    (``Discrete``, into the ascending kick lengths) and ``length_trim_m``.

    **Observation** (:mod:`kickplan.envs.observation`): a ``float64`` vector of
    ``2 + 2N + 2M + N + M + N + M + 2`` entries (32 with the default N = 3 team-mate
    and M = 4 opponent slots): ball (x, y) [m], our robots' (x, y) [m], the
    opponents' (x, y) [m], presence masks, one-hot kicker and goalkeeper, game
    time [s] and kicks made. :meth:`state` (or ``ObservationLayout.decode``)
    turns it back into the :class:`~kickplan.game.GameState` policies read.

    **Reward** (:class:`~kickplan.envs.options.RewardConfig`): +1 for the kick
    that scores, -1 for one that is intercepted or goes out, minus
    ``time_cost_per_s`` (0.005) times the game seconds each kick took.

    **Episode end**: ``terminated`` on goal, interception or out; ``truncated``
    at the game's time cap (``game.time_cap``, 120 s) or after :data:`MAX_KICKS`.

    **Episodes and seeds**: after ``reset(seed=s)`` the episodes are
    ``kickplan evaluate --seed s``'s games 0, 1, 2, ... of the layout kind (the
    same layout and the same pass-through draws: :func:`make_layout` and
    :func:`~kickplan.game.evaluation.game_rng`). ``reset()`` without a seed moves
    to the next game; the first one draws the run seed from ``np_random``. A game
    that ends before its first kick (an opponent closer to the ball than our
    robot) is skipped and listed in ``info["skipped"]``. Reset options:
    ``layout_index`` (play that game of the run), ``layout`` (a
    :class:`~kickplan.game.Layout` of your own; draws from the run seed).

    **info**: after ``reset``, ``layout``, ``layout_index`` and ``seed`` (the
    ``kickplan evaluate`` game being played; ``skipped`` if games were skipped);
    after ``step``, the game's record as ``kickplan evaluate`` writes it,
    ``outcome`` (``running`` until the end), ``cause``, ``success``, ``time_s``,
    ``kicks``, ``possession``, ``intersected``, plus ``event`` (``rest``,
    ``goal``, ``interception``, ``out``, ``timeout``) and ``layout_index``. The
    executed kicks (noise included) are in ``env.unwrapped.game.log``.

    Args:
        layout: layout kind, ``"attack"`` or ``"random"`` (SPEC section 5).
        kick_lengths: the kick lengths a kick chooses from [m], in [0.2, 9].
        ball_model: ``"constant"`` (the paper's), ``"deceleration"``, a
            :class:`~kickplan.ballmodel.BallModel` or a ``ball_model.json`` path;
            None keeps ``game``'s.
        game: the simulator's rules, a :class:`~kickplan.game.GameConfig` or a
            dict of its fields to change (``time_cap``, ``kick_direction_noise``,
            ``pass_through_probability``, ...).
        ball_offset: the ball's distance from our first robot in the layouts [m].
        length_trim: add a kick-length trim of ±half a cell to the action (see
            :mod:`kickplan.envs.actions`).
        reward: a :class:`RewardConfig` or a dict of its fields.
        teammate_slots, opponent_slots: N and M of the observation.
        render_mode: None or ``"rgb_array"`` (a top-down picture, numpy raster).
        pixels_per_m: scale of the picture [px/m] (50: 550 × 400 px).

    Errors: an unknown option raises :class:`~kickplan.envs.errors.UnknownOption`
    (a ``TypeError``); a bad value :class:`~kickplan.envs.errors.EnvOptionError`
    (a ``ValueError``); an action outside the space
    :class:`~kickplan.envs.errors.InvalidKickAction` (``gymnasium.error.InvalidAction``,
    ``ValueError``); a step before reset or after the end
    :class:`~kickplan.envs.errors.EpisodeOver` (``gymnasium.error.ResetNeeded``).
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 2}

    def __init__(
        self,
        layout: str = "attack",
        kick_lengths: Any = (4.0,),
        ball_model: Any = None,
        game: Any = None,
        ball_offset: float = 0.2,
        length_trim: bool = False,
        reward: Any = None,
        teammate_slots: int = 3,
        opponent_slots: int = 4,
        render_mode: str | None = None,
        pixels_per_m: float = 50.0,
        **unknown: Any,
    ) -> None:
        check_env_options(self, unknown, layout, render_mode)
        self.layout_kind = layout
        self.kick_lengths = check_kick_lengths(kick_lengths)
        config = override(game, GameConfig(), "game")
        self.config: GameConfig = replace(config, params=with_ball_model(config.params, ball_model))
        self.ball_offset = float(ball_offset)
        self.reward_config: RewardConfig = override(reward, RewardConfig(), "reward")
        self.layout = ObservationLayout(teammate_slots, opponent_slots)
        self.actions = KickActions.for_lengths(
            self.kick_lengths, length_trim, self.config.params.cell
        )
        self.action_space = self.actions.space()
        self.observation_space = self.layout.space(
            self.config.field, self.config.time_cap, MAX_KICKS
        )
        self.render_mode = render_mode
        self.pixels_per_m = float(pixels_per_m)
        self._raster: Any = None
        self._game: Game | None = None
        self._over = True
        self._cursor = EpisodeCursor()
        self._index = 0
        self._last_kick: KickOutcome | None = None

    # -- gymnasium API ---------------------------------------------------------------------
    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        super().reset(seed=seed)
        opts = check_reset_options(options)
        self._cursor.start(seed, self.np_random, opts.get("layout_index"))
        skipped: list[dict[str, Any]] = []
        custom = opts.get("layout")
        if custom is not None and not isinstance(custom, Layout):
            raise EnvOptionError("layout", f"expected a kickplan.game.Layout, got {custom!r}")
        while True:
            k = self._cursor.take()
            if custom is not None:
                layout = custom
                rng = np.random.default_rng([self._cursor.seed, 0, k])
            else:
                layout = self._make_layout(k)
                rng = game_rng(self._cursor.seed, self.layout_kind, k)
            self.layout.check_fits(len(layout.teammates), len(layout.opponents))
            game = Game(self.config, layout, rng)
            if not game.done:
                break
            # Our robot never touched the ball: nothing to decide in this game.
            skipped.append({"layout_index": k, **game.metrics})
            if custom is not None:
                raise EnvOptionError("layout", f"the game ends before the first kick: {skipped}")
        self._game, self._index, self._over, self._last_kick = game, k, False, None
        info = self._reset_info()
        if skipped:
            info["skipped"] = skipped
        return self._observation(), info

    def step(self, action: Any) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        game = self._game
        if game is None or self._over:
            raise EpisodeOver(
                "step() needs a running episode: call reset() first"
                if game is None
                else f"the episode is over ({game.outcome or 'truncated'}): call reset()"
            )
        direction, length = self.actions.decode(action)
        t0 = game.time
        kick = game.kick(direction, length)
        self._last_kick = kick
        terminated = kick.event in ("goal", "interception", "out")
        truncated = kick.event == "timeout" or (not terminated and game.kicks >= MAX_KICKS)
        self._over = terminated or truncated
        reward = self.reward_config.kick_reward(kick.event, game.time - t0)
        info = self._step_info(kick.event)
        return self._observation(), float(reward), terminated, truncated, info

    def render(self) -> np.ndarray | None:
        if self.render_mode != "rgb_array" or self._game is None:
            return None
        if self._raster is None:
            from kickplan.envs.raster import FieldRaster

            self._raster = FieldRaster(self.config.field, self.pixels_per_m)
        g, k = self._game, self._last_kick
        return self._raster.frame(
            g.ball,
            g.teammates,
            g.opponents,
            None if g.done else g.kicker,
            self.config.opponent_radius,
            None if k is None else (k.from_xy, k.to_xy),
        )

    # -- helpers ---------------------------------------------------------------------------
    def state(self, obs: np.ndarray | None = None):
        """The :class:`~kickplan.game.GameState` of ``obs`` (default: the current one)."""
        if obs is None:
            if self._game is None:
                raise EpisodeOver("no episode yet: call reset() first")
            return self._game.observe()
        return self.layout.decode(obs)

    @property
    def game(self) -> Game | None:
        """The running :class:`~kickplan.game.Game` (read it, do not kick it)."""
        return self._game

    def _make_layout(self, index: int) -> Layout:
        c = self.config
        seed = self._cursor.seed
        return make_layout(
            self.layout_kind, index, seed, self.ball_offset, c.field, c.goalkeeper_depth
        )

    def _observation(self) -> np.ndarray:
        g = self._game
        assert g is not None
        return self.layout.encode(
            g.ball,
            g.teammates,
            g.opponents,
            None if g.done else g.kicker,
            g.goalkeeper,
            g.time,
            g.kicks,
        )

    def _reset_info(self) -> dict[str, Any]:
        g = self._game
        assert g is not None
        return {"layout": g.layout.kind, "layout_index": self._index, "seed": self._cursor.seed}

    def _step_info(self, event: str) -> dict[str, Any]:
        # Few keys on purpose: vector envs turn every key into arrays at every step.
        g = self._game
        assert g is not None
        info = g.metrics
        info["event"] = event
        info["layout_index"] = self._index
        return info
