"""Build an expert table offline by value iteration, the way Rhoban generated theirs.

The state is the ball's lattice point (0.2 m blocks), the action a kick heading
(every 5°) of the run's kick length. A kick's outcome is sampled from a noise
model (Gaussian direction and relative length errors, a fixed set of samples
drawn from ``seed``). Its cost is ``kick_cost`` plus the time the kicker walks
to where the ball rests (the robot follows its own ball, as in Rhoban's
single-robot model); a kick into the goal costs ``kick_cost`` plus the ball's
travel to the line and ends the episode; a ball out of the field costs
``kick_cost + out_penalty`` and ends it. Values between lattice points are
interpolated bilinearly. V is iterated from 0 until it changes by less than
``tolerance`` [s]; each point's rows are its best ``rows`` headings, best
first, with score = −Q (minus the expected time to score [s]). Opponents are
not modelled: the expert avoids them at run time by skipping candidates.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np

from kickplan.ballmodel import BallModel
from kickplan.errors import InvalidInput
from kickplan.field import DEFAULT_FIELD, Field
from kickplan.game.expert_table import ExpertTable

__all__ = ["ExpertTableConfig", "build_expert_table", "expert_table_for"]


@dataclass(frozen=True)
class ExpertTableConfig:
    """Parameters of the offline value iteration (units in brackets).

    Attributes:
        kick_length: nominal kick length [m].
        accuracy: lattice spacing [m].
        heading_step_deg: spacing of the candidate headings [deg].
        direction_noise_deg: std of the kick direction error [deg].
        length_noise: relative std of the kick length error.
        samples: number of noise samples per kick.
        kick_cost: time each kick costs besides walking (placement, the kick) [s].
        robot_speed: walking speed of the kicker following its ball [m/s].
        ball_speed: constant ball speed for the last kick's travel to the goal line [m/s].
        out_penalty: extra cost of a ball leaving the field [s].
        ball_radius: the ball scores with |y| <= goal_half_width - ball_radius at the
            line, and is out once its centre is more than this beyond a line [m].
        rows: ranked headings kept per lattice point.
        seed: seed of the noise samples.
        tolerance: convergence threshold on V [s].
        max_iterations: cap on value-iteration sweeps.
    """

    kick_length: float = 4.0
    accuracy: float = 0.2
    heading_step_deg: float = 5.0
    direction_noise_deg: float = 5.0
    length_noise: float = 0.1
    samples: int = 16
    kick_cost: float = 5.0
    robot_speed: float = 0.25
    ball_speed: float = 1.0
    out_penalty: float = 60.0
    ball_radius: float = 0.1
    rows: int = 8
    seed: int = 0
    tolerance: float = 1e-7
    max_iterations: int = 1000

    def __post_init__(self) -> None:
        for name in (
            "kick_length",
            "accuracy",
            "heading_step_deg",
            "kick_cost",
            "robot_speed",
            "ball_speed",
            "tolerance",
        ):
            v = getattr(self, name)
            if not (math.isfinite(v) and v > 0):
                raise InvalidInput(f"expert_table.{name}", f"must be > 0, got {v!r}")
        for name in ("direction_noise_deg", "length_noise", "out_penalty", "ball_radius"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v >= 0):
                raise InvalidInput(f"expert_table.{name}", f"must be >= 0, got {v!r}")
        for name in ("samples", "rows", "max_iterations"):
            if getattr(self, name) < 1:
                raise InvalidInput(
                    f"expert_table.{name}", f"must be >= 1, got {getattr(self, name)!r}"
                )


def _outcomes(cfg: ExpertTableConfig, field: Field):
    """Per (point, heading, sample): terminal cost or next-state interpolation."""
    acc = cfg.accuracy
    nx = round(field.length / acc) + 1
    ny = round(field.width / acc) + 1
    hx, hy, r = field.half_length, field.half_width, cfg.ball_radius
    n_head = round(360.0 / cfg.heading_step_deg)
    headings = np.radians(cfg.heading_step_deg * np.arange(n_head))
    headings = np.where(headings > math.pi + 1e-12, headings - 2 * math.pi, headings)
    rng = np.random.default_rng(cfg.seed)
    d_theta = rng.normal(0.0, math.radians(cfg.direction_noise_deg), cfg.samples)
    d_len = np.maximum(
        cfg.kick_length * (1.0 + rng.normal(0.0, cfg.length_noise, cfg.samples)), 1e-3
    )
    px = -hx + acc * np.arange(nx)
    py = -hy + acc * np.arange(ny)
    X, Y = np.meshgrid(px, py, indexing="ij")
    X = X.reshape(-1, 1, 1)
    Y = Y.reshape(-1, 1, 1)
    th = headings.reshape(1, -1, 1) + d_theta.reshape(1, 1, -1)
    L = d_len.reshape(1, 1, -1)
    ux, uy = np.cos(th), np.sin(th)
    with np.errstate(divide="ignore", invalid="ignore"):
        s_goal = np.where(ux > 0, (hx - X) / ux, np.inf)
        y_goal = Y + s_goal * uy
        s_out_x = np.where(ux > 0, (hx + r - X) / ux, np.where(ux < 0, (-hx - r - X) / ux, np.inf))
        s_out_y = np.where(uy > 0, (hy + r - Y) / uy, np.where(uy < 0, (-hy - r - Y) / uy, np.inf))
        s_own = np.where(ux < 0, (-hx - X) / ux, np.inf)
        y_own = Y + s_own * uy
    crosses_goal_line = (s_goal <= L) & (np.abs(y_goal) <= field.goal_half_width)
    goal = crosses_goal_line & (np.abs(y_goal) <= field.goal_half_width - r)
    s_exit = np.minimum(s_out_x, s_out_y)
    own = (s_own <= L) & (np.abs(y_own) <= field.goal_half_width)
    out = ~goal & (crosses_goal_line | own | (s_exit < L))
    # Next state: rest point, interpolated on the lattice.
    ex = np.clip((X + L * ux + hx) / acc, 0.0, nx - 1.0)
    ey = np.clip((Y + L * uy + hy) / acc, 0.0, ny - 1.0)
    i0 = np.minimum(np.floor(ex).astype(np.int64), nx - 2)
    j0 = np.minimum(np.floor(ey).astype(np.int64), ny - 2)
    fx = ex - i0
    fy = ey - j0
    base = i0 * ny + j0
    step_cost = cfg.kick_cost + np.broadcast_to(L, base.shape) / cfg.robot_speed
    goal_cost = cfg.kick_cost + np.where(goal, s_goal, 0.0) / cfg.ball_speed
    terminal = goal | out
    term_cost = np.where(goal, goal_cost, cfg.kick_cost + cfg.out_penalty)
    return (nx, ny, headings, terminal, term_cost, step_cost, base, fx, fy)


def build_expert_table(
    cfg: ExpertTableConfig = ExpertTableConfig(),
    field: Field = DEFAULT_FIELD,
    kick_name: str = "classic",
) -> ExpertTable:
    """Run the value iteration and rank each lattice point's headings."""
    nx, ny, headings, terminal, term_cost, step_cost, base, fx, fy = _outcomes(cfg, field)
    live = ~terminal
    b = base[live]
    w00 = ((1 - fx) * (1 - fy))[live]
    w01 = ((1 - fx) * fy)[live]
    w10 = (fx * (1 - fy))[live]
    w11 = (fx * fy)[live]
    fixed = np.where(terminal, term_cost, step_cost)
    v = np.zeros(nx * ny)
    q = fixed.mean(axis=2)
    total = np.empty_like(fixed)
    for _ in range(cfg.max_iterations):
        total[...] = fixed
        total[live] += w00 * v[b] + w01 * v[b + 1] + w10 * v[b + ny] + w11 * v[b + ny + 1]
        q = total.mean(axis=2)
        nv = q.min(axis=1)
        change = float(np.max(np.abs(nv - v)))
        v = nv
        if change < cfg.tolerance:
            break
    # Rank on rounded values so platform-level float noise cannot reorder near-ties.
    qr = np.round(q, 6)
    order = np.lexsort((np.arange(qr.shape[1])[None, :].repeat(qr.shape[0], 0), qr), axis=1)
    order = order[:, : cfg.rows]
    rows = []
    for p in range(nx * ny):
        ix, iy = divmod(p, ny)
        for h in order[p]:
            rows.append((ix, iy, kick_name, round(float(headings[h]), 9), 0.0, -float(qr[p, h])))
    meta = {"generator": {"program": "kickplan expert-table", **asdict(cfg)}}
    return ExpertTable(accuracy=cfg.accuracy, rows=tuple(rows), source="value iteration", meta=meta)


def default_config(kick_length: float, ball_model: BallModel | None = None) -> ExpertTableConfig:
    """The configuration the shipped tables were built with, for ``kick_length`` [m]."""
    speed = (
        ball_model.ball_speed if ball_model is not None and ball_model.kind == "constant" else 1.0
    )
    return ExpertTableConfig(kick_length=float(kick_length), ball_speed=speed)


_BUILT: dict[tuple[float, float], ExpertTable] = {}


def expert_table_for(kick_length: float, ball_model: BallModel | None = None) -> ExpertTable:
    """The expert's table for ``kick_length`` [m]: the shipped one, else one built now
    the way the shipped ones were (:func:`default_config`; about a second).

    A physics run plans with the lengths the robot really kicks (3.4 m where 4 m was
    asked), for which no table ships; every game of a process asks again, so a built
    table is kept per (length, ball speed) for the process's life (deterministic).
    """
    from kickplan.game.expert_table import default_table_path, load_expert_table

    path = default_table_path(kick_length)
    if path is not None:
        return load_expert_table(path)
    cfg = default_config(kick_length, ball_model)
    key = (cfg.kick_length, cfg.ball_speed)
    if key not in _BUILT:
        _BUILT[key] = build_expert_table(cfg)
    return _BUILT[key]
