"""Batched ball launches on the turf (``mujoco.rollout``), for calibration and benchmarks.

A launch puts the ball at rest on the turf and gives it a horizontal speed
without spin, as a flat kick does: it first slides (sliding friction spins it
up), then rolls at a constant deceleration, then stops dead.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from kickplan.field import DEFAULT_FIELD, Field
from sim_mujoco import names
from sim_mujoco.ball import BallConfig
from sim_mujoco.turf import TurfConfig

__all__ = [
    "Launch",
    "Trajectory",
    "launch_start",
    "plan_launches",
    "run_launches",
    "SLIP_TOLERANCE",
]

#: Contact-point slip speed below which the ball counts as rolling [m/s].
SLIP_TOLERANCE = 0.01


@dataclass(frozen=True)
class Launch:
    """One launch: ``speed`` [m/s] along ``direction`` [rad] from ``start`` (x, y) [m]."""

    speed: float
    direction: float
    start: tuple[float, float]


@dataclass(frozen=True)
class Trajectory:
    """A recorded launch.

    Attributes:
        launch: what was launched.
        t: sample times from the launch [s], shape (n,).
        xy: ball centre in the field frame [m], shape (n, 2).
        slide_end: time the slide ended (contact-point slip below
            :data:`SLIP_TOLERANCE`) [s], or None when unknown (trajectories read from CSV).
    """

    launch: Launch | None
    t: np.ndarray
    xy: np.ndarray
    slide_end: float | None = None

    @property
    def distance(self) -> np.ndarray:
        """Distance from the start point [m], shape (n,)."""
        return np.hypot(self.xy[:, 0] - self.xy[0, 0], self.xy[:, 1] - self.xy[0, 1])

    @property
    def rest_distance(self) -> float:
        """Distance at the last sample [m] (the rest point once the ball has stopped)."""
        return float(self.distance[-1])


def launch_start(direction: float, back: float = 3.0) -> tuple[float, float]:
    """A start ``back`` [m] behind the centre spot: the roll crosses the middle of the field."""
    return (-back * math.cos(direction), -back * math.sin(direction))


def plan_launches(speeds, directions) -> list[Launch]:
    """Every speed [m/s] in every direction [rad], started by :func:`launch_start`."""
    return [Launch(float(v), float(a), launch_start(float(a))) for a in directions for v in speeds]


def _rest_time(speed: float, deceleration: float) -> float:
    # The shell rolls on at 3/5 of the launch speed after the slide; add a margin.
    return 0.3 + 1.15 * 0.6 * speed / deceleration


def run_launches(
    launches: list[Launch],
    turf: TurfConfig | None = None,
    ball: BallConfig | None = None,
    field: Field = DEFAULT_FIELD,
    timestep: float = 0.002,
    duration: float | None = None,
    sample_period: float = 0.01,
    nthread: int = 1,
) -> list[Trajectory]:
    """Roll out every launch in one batch; returns trajectories sampled every ``sample_period`` [s].

    ``duration`` [s] defaults to long enough for the fastest launch to stop.
    """
    import mujoco
    import mujoco.rollout

    from sim_mujoco.scene import SceneConfig, ball_only_spec

    turf = turf or TurfConfig()
    ball = ball or BallConfig()
    spec = ball_only_spec(SceneConfig(ball=ball, turf=turf, with_robots=False), field, timestep)
    # Lines and stripes are drawn only; without them each step is about 1.7x faster.
    for geom in list(spec.geoms):
        if geom.contype == 0 and geom.conaffinity == 0:
            spec.delete(geom)
    model = spec.compile()
    data = mujoco.MjData(model)
    if duration is None:
        duration = max(_rest_time(la.speed, turf.deceleration) for la in launches)
    nstep = int(math.ceil(duration / timestep))
    qa = model.jnt_qposadr[model.joint(names.BALL_JOINT).id]
    va = model.jnt_dofadr[model.joint(names.BALL_JOINT).id]
    kind = mujoco.mjtState.mjSTATE_FULLPHYSICS
    size = mujoco.mj_stateSize(model, kind)
    init = np.zeros((len(launches), size))
    # Settle once so every launch starts from the turf's static penetration.
    mujoco.mj_resetData(model, data)
    mujoco.mj_step(model, data, nstep=200)
    z_rest = float(data.qpos[qa + 2])
    for k, la in enumerate(launches):
        mujoco.mj_resetData(model, data)
        data.qpos[qa : qa + 3] = [la.start[0], la.start[1], z_rest]
        data.qvel[va : va + 3] = [
            la.speed * math.cos(la.direction),
            la.speed * math.sin(la.direction),
            0.0,
        ]
        mujoco.mj_forward(model, data)
        mujoco.mj_getState(model, data, init[k], kind)
    datas = [mujoco.MjData(model) for _ in range(max(1, nthread))]
    state, _ = mujoco.rollout.rollout(model, datas if nthread > 1 else data, init, nstep=nstep)
    # State layout (FULLPHYSICS): time, qpos, qvel, ...
    every = max(1, round(sample_period / timestep))
    q0 = 1 + qa
    v0 = 1 + model.nq + va
    out = []
    r = ball.radius
    for k, la in enumerate(launches):
        st = np.concatenate([init[k : k + 1], state[k]], axis=0)
        t = st[::every, 0] - st[0, 0]
        xy = st[::every, q0 : q0 + 2].copy()
        # Slip of the contact point: v + w x (-r z); the free joint's w is in the body frame.
        vel = st[:, v0 : v0 + 3]
        quat = st[:, q0 + 3 : q0 + 7]
        w_body = st[:, v0 + 3 : v0 + 6]
        w = _rotate(quat, w_body)
        slip = np.hypot(vel[:, 0] - w[:, 1] * r, vel[:, 1] + w[:, 0] * r)
        rolling = np.nonzero((slip < SLIP_TOLERANCE) & (np.arange(len(slip)) > 0))[0]
        slide_end = float(st[rolling[0], 0] - st[0, 0]) if rolling.size else None
        out.append(Trajectory(launch=la, t=t, xy=xy, slide_end=slide_end))
    return out


def _rotate(quat: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Rotate vectors ``v`` (n, 3) by unit quaternions ``quat`` (n, 4; w, x, y, z)."""
    w, u = quat[:, :1], quat[:, 1:]
    t = 2.0 * np.cross(u, v)
    return v + w * t + np.cross(u, t)
