"""Train a linear kick policy on kickplan/KickPlan2D-v0 by cross-entropy search, plain numpy.

    python examples/train_linear_cem.py [--minutes 3] [--layout attack] [--kick-length 4]
                                        [--population 32] [--train-games 32] [--test-games 200]

The policy kicks at the opponent goal's centre turned by ``π · tanh(w · φ(obs))``:
with w = 0 it is the ``forward`` strategy, and the search learns when and how
far to turn away from it. φ holds a bias, the ball's position, and for each
opponent and team-mate (nearest the ball first) its offset from the ball in the
frame of the ball-to-goal line, with 1/(1 + distance). Cross-entropy search:
each generation draws ``--population`` weight vectors from a Gaussian, plays
each on the same ``--train-games`` games (fresh ones every generation), and
refits the Gaussian to the best fifth (the current mean is one of the candidates).

Afterwards the best mean weights, ``team`` (the team planner, the reference to
beat), ``planning`` and ``reactive`` (and ``forward``, the policy's starting
point) play the same ``--test-games`` held-out games
(``kickplan evaluate --seed <test seed>``'s games, never seen in training) and
a table compares them.
"""

from __future__ import annotations

import argparse
import math
import time
from dataclasses import dataclass

import numpy as np
from tqdm import tqdm

from kickplan.envs import KickPlan2DEnv, StrategyPolicy
from kickplan.game.evaluation import wilson_interval

TRAIN_SEED = 1
TEST_SEED = 1_000_000


@dataclass(frozen=True)
class Features:
    """φ(obs) for an env's observation layout (see the module docstring)."""

    env: KickPlan2DEnv

    @property
    def size(self) -> int:
        lay = self.env.layout
        return 3 + 3 * (lay.opponent_slots + lay.teammate_slots)

    def goal_direction(self, obs: np.ndarray) -> float:
        f = self.env.config.field
        return math.atan2(-obs[1], f.half_length - obs[0])

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        lay, f = self.env.layout, self.env.config.field
        bx, by = obs[0], obs[1]
        a = self.goal_direction(obs)
        c, s = math.cos(a), math.sin(a)
        out = [1.0, bx / f.half_length, by / f.half_width]
        for part, mask in ((lay.opponents, lay.opponent_mask), (lay.teammates, lay.teammate_mask)):
            xy = obs[part].reshape(-1, 2)
            on = obs[mask] > 0.5
            dx, dy = xy[:, 0] - bx, xy[:, 1] - by
            d = np.hypot(dx, dy)
            order = np.argsort(np.where(on, d, np.inf), kind="stable")
            for j in order:
                if not on[j]:
                    out += [0.0, 0.0, 0.0]
                    continue
                # Offset along and across the ball-to-goal line [m / 5], closeness.
                out += [(c * dx[j] + s * dy[j]) / 5.0, (-s * dx[j] + c * dy[j]) / 5.0]
                out.append(1.0 / (1.0 + d[j]))
        return np.array(out)


class LinearPolicy:
    """Kick direction = goal direction + π · tanh(w · φ(obs))."""

    def __init__(self, env: KickPlan2DEnv, weights: np.ndarray) -> None:
        self.features = Features(env)
        self.actions = env.actions
        self.kick_length = env.kick_lengths[0]
        self.weights = weights

    def __call__(self, obs: np.ndarray):
        turn = math.pi * math.tanh(float(self.weights @ self.features(obs)))
        return self.actions.encode(self.features.goal_direction(obs) + turn, self.kick_length)


def play(env: KickPlan2DEnv, policy, seed: int, first: int, games: int) -> list[dict]:
    """Games ``first .. first + games - 1`` of run ``seed``: one record each, return included."""
    records = []
    k = first
    while len(records) < games:
        obs, info = env.reset(seed=seed, options={"layout_index": k})
        k = info["layout_index"] + 1  # past any game skipped for ending before a kick
        total, done = 0.0, False
        while not done:
            obs, reward, terminated, truncated, info = env.step(policy(obs))
            total += reward
            done = terminated or truncated
        records.append({**info, "return": total})
    return records


def train(env: KickPlan2DEnv, args: argparse.Namespace) -> tuple[np.ndarray, list[float]]:
    n = Features(env).size
    rng = np.random.default_rng(args.seed)
    mean, std = np.zeros(n), np.full(n, args.init_std)
    elites = max(2, int(round(args.population * args.elite_fraction)))
    history: list[float] = []
    deadline = time.monotonic() + 60.0 * args.minutes
    bar = tqdm(total=int(60 * args.minutes), unit="s", desc="CEM", leave=True)
    t_start = time.monotonic()
    generation = 0
    limit = math.inf if args.generations is None else args.generations
    while time.monotonic() < deadline and generation < limit:
        first = generation * args.train_games

        def score(w: np.ndarray, first: int = first) -> float:
            games = play(env, LinearPolicy(env, w), TRAIN_SEED, first, args.train_games)
            return float(np.mean([r["return"] for r in games]))

        cands = mean + std * rng.standard_normal((args.population, n))
        cands[0] = mean  # the current mean competes too, so a generation never loses it
        scores = np.array([score(w) for w in cands])
        best = np.argsort(scores)[::-1][:elites]
        mean = cands[best].mean(axis=0)
        # A noise floor keeps the search from collapsing on noisy scores.
        std = np.maximum(cands[best].std(axis=0), args.min_std)
        history.append(float(scores[best].mean()))
        generation += 1
        bar.n = min(int(time.monotonic() - t_start), bar.total)
        bar.set_postfix(gen=generation, elite_return=f"{history[-1]:+.3f}")
        bar.refresh()
    bar.close()
    return mean, history


def summary(name: str, records: list[dict]) -> str:
    n = len(records)
    won = [r for r in records if r["success"]]
    lo, hi = wilson_interval(len(won), n)
    intercepted = sum(r["outcome"] == "interception" for r in records)
    kicks = np.mean([r["kicks"] for r in won]) if won else float("nan")
    secs = np.mean([r["time_s"] for r in won]) if won else float("nan")
    ret = np.mean([r["return"] for r in records])
    return (
        f"| {name:<10} | {len(won) / n:6.1%} [{lo:5.1%}, {hi:5.1%}] | {ret:+.3f} "
        f"| {kicks:5.2f} | {secs:6.1f} | {intercepted / n:6.1%} |"
    )


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--minutes", type=float, default=3.0, help="training wall time (default 3)")
    ap.add_argument("--generations", type=int, default=None, help="stop after this many instead")
    ap.add_argument("--layout", default="attack", choices=("attack", "random"))
    ap.add_argument("--kick-length", type=float, default=4.0, help="[m] (default 4)")
    ap.add_argument("--population", type=int, default=32)
    ap.add_argument("--elite-fraction", type=float, default=0.2)
    ap.add_argument("--train-games", type=int, default=32, help="games per candidate")
    ap.add_argument("--test-games", type=int, default=200, help="held-out games per policy")
    ap.add_argument("--init-std", type=float, default=0.1)
    ap.add_argument("--min-std", type=float, default=0.02)
    ap.add_argument("--seed", type=int, default=0, help="seed of the search's own draws")
    args = ap.parse_args()

    # length_trim lets planning and reactive kick their exact grid edges, as in evaluate.
    env = KickPlan2DEnv(layout=args.layout, kick_lengths=(args.kick_length,), length_trim=True)
    t0 = time.monotonic()
    weights, history = train(env, args)
    t_train = time.monotonic() - t0
    print(
        f"trained {len(history)} generations x {args.population} candidates x "
        f"{args.train_games} games in {t_train:.0f} s; elite mean return "
        f"{history[0]:+.3f} (first generation) -> {history[-1]:+.3f} (last)"
    )
    print(
        f"\nheld-out: {args.test_games} games of `kickplan evaluate --seed {TEST_SEED} "
        f"--layouts {args.layout} --kick-lengths {args.kick_length:g}`\n"
    )
    print("| policy     | success [95 % CI]       | return | kicks | time s | intercepted |")
    print("|------------|-------------------------|--------|-------|--------|-------------|")
    policies = {
        "linear-cem": LinearPolicy(env, weights),
        "team": StrategyPolicy("team", env),
        "planning": StrategyPolicy("planning", env),
        "reactive": StrategyPolicy("reactive", env),
        "forward": StrategyPolicy("forward", env),
    }
    for name, policy in policies.items():
        print(summary(name, play(env, policy, TEST_SEED, 0, args.test_games)), flush=True)
    print("\n(kicks and time: means over the won games)")


if __name__ == "__main__":
    main()
