"""Reports of an evaluation: the paper's Table 1 as Markdown, Fig. 5 and Fig. 4 style pictures.

matplotlib is imported only here, when a picture is asked for.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from kickplan.game.evaluation import EvalConfig, game_rng
from kickplan.game.expert_table import ExpertTable
from kickplan.game.simulator import Game, GameState, KickOutcome
from kickplan.game.strategies import make_policy
from kickplan.wording import counted

__all__ = [
    "table_markdown",
    "plot_success",
    "play_recorded",
    "plot_game_comparison",
    "pick_comparison_layout",
]

STRATEGY_COLOURS = {
    "planning": "#1f5fd0",
    "reactive": "#7aa6e8",
    "forward": "#999999",
    "expert": "#e08a1e",
    "team": "#2a9d4b",
}


def _fmt(v: float | None, spec: str) -> str:
    return "–" if v is None else format(v, spec)


def _lengths_in_report_order(lengths: Sequence[float]) -> list[float]:
    # The paper's Table 1 is for 4 m kicks: 4 m first, then 2 m, then the rest.
    pref = {4.0: 0, 2.0: 1}
    return sorted({float(L) for L in lengths}, key=lambda L: (pref.get(L, 2), L))


def table_markdown(summary: dict[str, Any], cfg: EvalConfig) -> str:
    """One table per kick length, rows grouped by layout, as the paper's Table 1."""
    out = [
        "# Results of `kickplan evaluate`",
        "",
        f"{counted(cfg.games, 'layout')} of each kind, seed {cfg.seed}. Success with its 95 %"
        " Wilson interval; time to goal, kicks and possession over won games; intersected"
        " (kicks through an opponent zone) over all games.",
        "",
    ]
    for L in _lengths_in_report_order(cfg.kick_lengths):
        out += [
            f"## Kick length {L:g} m",
            "",
            "| Layout | Strategy | Success, % | 95 % CI | Time to goal, s | Kicks "
            "| Possession, % | Intersected |",
            "|---|---|---:|---:|---:|---:|---:|---:|",
        ]
        for s in summary["setups"]:
            if s["kick_length"] != L:
                continue
            lo, hi = s["success_ci95"]
            poss = None if s["possession"] is None else 100 * s["possession"]
            out.append(
                f"| {s['layout']} | {s['strategy']} | {100 * s['success_rate']:.0f} | "
                f"{100 * lo:.0f}–{100 * hi:.0f} | {_fmt(s['time_s'], '.1f')} | "
                f"{_fmt(s['kicks'], '.2f')} | {_fmt(poss, '.0f')} | {s['intersected']:.2f} |"
            )
        out.append("")
    out += [
        "Columns: *Success, %*: games scored, of the games played; *95 % CI*: its Wilson score"
        " interval; *Time to goal, s*: mean game time at the goal [s]; *Kicks*: mean kicks per"
        f" won game; *Possession, %*: mean fraction of the game time one of our robots is within"
        f" {cfg.game.reach:g} m (the game's reach) of the ball; *Intersected*: mean number of"
        " kicks per game whose path entered an opponent's zone.",
        "",
    ]
    return "\n".join(out)


def plot_success(summary: dict[str, Any], cfg: EvalConfig, path: str | Path) -> Path:
    """Success rate per setup and strategy with 95 % Wilson intervals (the paper's Fig. 5)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    lengths = _lengths_in_report_order(cfg.kick_lengths)
    fig, axes = plt.subplots(
        1, len(lengths), figsize=(5.2 * len(lengths), 4.2), sharey=True, squeeze=False
    )
    n_s = len(cfg.strategies)
    width = 0.8 / n_s
    for ax, L in zip(axes[0], lengths):
        x = np.arange(len(cfg.layouts))
        for k, strat in enumerate(cfg.strategies):
            rows = [
                next(
                    s
                    for s in summary["setups"]
                    if s["layout"] == kind and s["kick_length"] == L and s["strategy"] == strat
                )
                for kind in cfg.layouts
            ]
            rate = np.array([100 * r["success_rate"] for r in rows])
            lo = np.array([100 * r["success_ci95"][0] for r in rows])
            hi = np.array([100 * r["success_ci95"][1] for r in rows])
            pos = x - 0.4 + width * (k + 0.5)
            ax.bar(
                pos,
                rate,
                width * 0.92,
                color=STRATEGY_COLOURS.get(strat),
                label=strat,
                edgecolor="black",
                linewidth=0.5,
            )
            ax.errorbar(
                pos,
                rate,
                yerr=np.vstack([rate - lo, hi - rate]),
                fmt="none",
                ecolor="black",
                capsize=3,
                linewidth=1,
            )
            for p_, r_, h_ in zip(pos, rate, hi):
                inside = r_ >= 8
                ax.text(
                    p_,
                    1.5 if inside else h_ + 1.0,
                    f"{r_:.0f}",
                    ha="center",
                    va="bottom",
                    fontsize=7,
                    color="white" if inside else "black",
                )
        ax.set_xticks(x, [f"{kind}" for kind in cfg.layouts])
        ax.set_title(f"{L:g} m kicks")
        ax.grid(axis="y", alpha=0.3)
        ax.set_ylim(0, 100)
    axes[0][0].set_ylabel("success rate, % (95 % Wilson interval)")
    axes[0][-1].legend(loc="upper right", fontsize=8)
    fig.suptitle(f"Goals scored, {counted(cfg.games, 'layout')} per kind (seed {cfg.seed})")
    fig.tight_layout()
    path = Path(path)
    fig.savefig(path, dpi=130)
    plt.close(fig)
    return path


def play_recorded(
    cfg: EvalConfig,
    kind: str,
    index: int,
    kick_length: float,
    strategy: str,
    table: ExpertTable | None,
) -> tuple[list[GameState], list[KickOutcome], Game]:
    """Replay one game of the run, keeping the state before every kick."""
    layout = cfg.layout(kind, index)
    policy = make_policy(strategy, kick_length, cfg.game.params, cfg.game.field, table)
    game = Game(cfg.game, layout, game_rng(cfg.seed, kind, index))
    states, outcomes = [], []
    while not game.done:
        st = game.observe()
        states.append(st)
        outcomes.append(game.kick(*policy(st)))
    return states, outcomes, game


def pick_comparison_layout(records: Sequence[dict[str, Any]], kind: str, kick_length: float) -> int:
    """A layout where planning scores and the expert does not (else one planning wins, else 0)."""
    by = {
        (r["layout_index"], r["strategy"]): r
        for r in records
        if r["layout"] == kind and r["kick_length"] == kick_length
    }
    idx = sorted({i for i, _ in by})
    for want_expert in (False, None):
        for i in idx:
            p, e = by.get((i, "planning")), by.get((i, "expert"))
            if p and p["success"] and (want_expert is None or (e and e["success"] == want_expert)):
                return i
    return idx[0] if idx else 0


def _draw_game(
    ax,
    cfg: EvalConfig,
    states: list[GameState],
    outcomes: list[KickOutcome],
    game: Game,
    title: str,
) -> None:
    from kickplan.plot import COLOURS, draw_field, draw_robots

    f = cfg.game.field
    draw_field(ax, f)
    first = states[0]
    draw_robots(
        ax, first.ball, first.teammates.tolist(), first.opponents.tolist(), cfg.game.opponent_radius
    )
    # Robot tracks: positions before each kick and at the end.
    mates = np.array([s.teammates for s in states] + [game.teammates])
    opps = np.array([s.opponents for s in states] + [game.opponents])
    for k in range(mates.shape[1]):
        ax.plot(
            mates[:, k, 0], mates[:, k, 1], "-", color=COLOURS["ours"], lw=1, alpha=0.8, zorder=3
        )
        ax.plot(
            mates[-1, k, 0], mates[-1, k, 1], "o", mfc="none", mec=COLOURS["ours"], ms=7, zorder=3
        )
    for k in range(opps.shape[1]):
        ax.plot(
            opps[:, k, 0], opps[:, k, 1], "-", color=COLOURS["theirs"], lw=1, alpha=0.8, zorder=3
        )
        ax.plot(
            opps[-1, k, 0], opps[-1, k, 1], "o", mfc="none", mec=COLOURS["theirs"], ms=7, zorder=3
        )
    for n, o in enumerate(outcomes, start=1):
        (x0, y0), (x1, y1) = o.from_xy, o.to_xy
        ax.annotate(
            "",
            (x1, y1),
            (x0, y0),
            zorder=7,
            arrowprops={
                "arrowstyle": "-|>",
                "color": COLOURS["kick"],
                "lw": 2.2,
                "shrinkA": 0,
                "shrinkB": 0,
            },
        )
        ax.annotate(
            str(n),
            # Staggered along the kick, so kicks back and forth over one line label apart.
            (
                x0 + (x1 - x0) * (0.2 + 0.15 * ((n - 1) % 3)),
                y0 + (y1 - y0) * (0.2 + 0.15 * ((n - 1) % 3)),
            ),
            xytext=(0, 0),
            textcoords="offset points",
            color="black",
            fontsize=8,
            ha="center",
            zorder=8,
            bbox={"boxstyle": "circle,pad=0.15", "fc": COLOURS["kick"], "ec": "black", "lw": 0.5},
        )
        if o.event == "interception":
            ax.plot(x1, y1, "x", color="black", ms=10, mew=2.5, zorder=9)
    ax.set_xlim(-f.half_length - 0.8, f.half_length + 0.8)
    ax.set_ylim(-f.half_width - 0.3, f.half_width + 0.3)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    res = game.result()
    ax.set_title(
        f"{title}: {res.outcome} ({res.cause}), {res.time_s:.1f} s, {counted(res.kicks, 'kick')}",
        fontsize=10,
    )


def plot_game_comparison(
    cfg: EvalConfig,
    kind: str,
    index: int,
    kick_length: float,
    table: ExpertTable | None,
    path: str | Path,
    strategies: Sequence[str] = ("planning", "expert"),
) -> Path:
    """The same layout played by two strategies side by side, kick by kick (the paper's Fig. 4)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(strategies), figsize=(6.4 * len(strategies), 4.6))
    for ax, strat in zip(np.atleast_1d(axes), strategies):
        states, outcomes, game = play_recorded(cfg, kind, index, kick_length, strat, table)
        _draw_game(ax, cfg, states, outcomes, game, strat)
    fig.suptitle(
        f"Layout {kind} #{index}, {kick_length:g} m kicks: ball path (numbered kicks, x = "
        "interception), robot tracks from start (filled) to end (rings)",
        fontsize=10,
    )
    fig.tight_layout()
    path = Path(path)
    fig.savefig(path, dpi=130)
    plt.close(fig)
    return path
