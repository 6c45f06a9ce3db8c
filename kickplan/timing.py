"""Ball trajectories against ball models: time-to-distance errors and interception predictions.

Pure numpy (no physics imports): ``kickplan validate`` records each kick's ball
trajectory in MuJoCo as ``t,x,y`` samples (t [s] from the foot's contact, the
ball centre [m] in the field frame), and this module asks, for every point of
it, *when would the planner's ball model have said the ball gets here?*

Definitions (used by the reports and the README):

* **Distance covered** s(t): the straight-line distance of the ball from its
  position at contact, made non-decreasing by a running maximum (a ball that
  bounces back off a robot does not "un-cover" distance). For a straight roll
  this is the path length.
* **Measured length** D: s at the trajectory's last sample (the rest distance
  when the ball came to rest).
* **Simulated time** t_sim(s): the first time s(t) reaches s, interpolated
  linearly between samples.
* **Model time** t_model(s; L): the ball model's time to cover s on a kick whose
  model length is L (:meth:`kickplan.ballmodel.BallModel.travel_time`; the
  constant model ignores L). NaN where the model says the ball never gets there
  (s > L for a decelerating model).
* **Error** = t_model - t_sim [s]: positive when the model is late (the ball is
  faster than the model thinks).

Two bases are reported:

``measured``
    L = D and the probe points are 25/50/75/100 % of D: how well the model's
    *shape* of the roll matches physics, whatever the kick's length error.
``planned``
    L = the planned edge length ℓ and the probe points are 25/50/75/100 % of the
    planned travelled distance: the error the plan actually carried (includes
    the kick's length error; a point the ball never reached gives NaN).

RMSE is taken over every sample while the ball moves (0 < s <= the basis length),
NaN samples left out.

Interception prediction: the 2D simulator decides who reaches the ball first
with straight-line walkers at the robot speed that "reach" the ball within a
radius (SPEC section 5), the goalkeeper moving along its goal line.
:func:`first_to_reach` applies that rule to any ball path: the model's
(constant speed, fitted) along the planned line, or the physical trajectory
itself, so a report can tell the ball model's share of a wrong prediction from
the walking model's.
"""

from __future__ import annotations

import csv
import math
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from kickplan.ballmodel import BallModel, ball_model_from_dict, distance_at
from kickplan.errors import BallModelError, InvalidInput

__all__ = [
    "FRACTIONS",
    "BASES",
    "Trajectory",
    "read_trajectory_csv",
    "write_trajectory_csv",
    "time_at_distance",
    "NamedModel",
    "models_from_calibration",
    "model_times",
    "TimeErrors",
    "time_errors",
    "summarize_time_errors",
    "Walker",
    "Reach",
    "model_ball_path",
    "trajectory_ball_path",
    "first_to_reach",
]

#: Probe points, as fractions of the basis length.
FRACTIONS: tuple[float, ...] = (0.25, 0.5, 0.75, 1.0)
#: The two bases of the comparison (see the module docstring).
BASES: tuple[str, ...] = ("measured", "planned")

CSV_HEADER = ("t", "x", "y")


@dataclass(frozen=True)
class Trajectory:
    """A ball trajectory: ``t`` [s] from contact, ball centre ``x``, ``y`` [m] (field frame)."""

    t: np.ndarray
    x: np.ndarray
    y: np.ndarray

    def __post_init__(self) -> None:
        t = np.asarray(self.t, dtype=np.float64).ravel()
        x = np.asarray(self.x, dtype=np.float64).ravel()
        y = np.asarray(self.y, dtype=np.float64).ravel()
        if not (len(t) == len(x) == len(y)):
            raise InvalidInput("trajectory", "t, x and y must have the same length")
        if len(t) < 1:
            raise InvalidInput("trajectory", "needs at least one sample")
        if not (np.all(np.isfinite(t)) and np.all(np.isfinite(x)) and np.all(np.isfinite(y))):
            raise InvalidInput("trajectory", "samples must be finite")
        if np.any(np.diff(t) <= 0):
            raise InvalidInput("trajectory", "t must be strictly increasing")
        object.__setattr__(self, "t", t)
        object.__setattr__(self, "x", x)
        object.__setattr__(self, "y", y)

    def __len__(self) -> int:
        return len(self.t)

    @property
    def start(self) -> tuple[float, float]:
        return (float(self.x[0]), float(self.y[0]))

    @property
    def end(self) -> tuple[float, float]:
        return (float(self.x[-1]), float(self.y[-1]))

    def distance(self) -> np.ndarray:
        """Distance covered s(t) [m]: running maximum of the displacement from the first sample."""
        d = np.hypot(self.x - self.x[0], self.y - self.y[0])
        return np.maximum.accumulate(d)

    @property
    def length(self) -> float:
        """Measured length D [m] (s at the last sample)."""
        return float(self.distance()[-1])

    def sample_rate_hz(self) -> float:
        """Lowest instantaneous sample rate [Hz] (inf for a single sample)."""
        if len(self.t) < 2:
            return math.inf
        return float(1.0 / np.max(np.diff(self.t)))

    def position_at(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Ball position [m] at times ``t`` [s], linear between samples, held after the last one."""
        tt = np.asarray(t, dtype=np.float64)
        return np.interp(tt, self.t, self.x), np.interp(tt, self.t, self.y)


def write_trajectory_csv(path: str | Path, traj: Trajectory) -> None:
    """Write ``t,x,y`` with full float precision (``repr``)."""
    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    tmp = p.with_name(p.name + ".tmp")
    with tmp.open("w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(CSV_HEADER)
        for t, x, y in zip(traj.t.tolist(), traj.x.tolist(), traj.y.tolist()):
            w.writerow((repr(t), repr(x), repr(y)))
    tmp.replace(p)


def read_trajectory_csv(path: str | Path) -> Trajectory:
    """Read a ``t,x,y`` CSV as ``kickplan validate`` writes it."""
    p = Path(path)
    try:
        with p.open(newline="") as fh:
            rows = list(csv.reader(fh))
    except OSError as exc:
        raise InvalidInput(str(p), f"cannot read trajectory ({exc.strerror})") from None
    if not rows or tuple(c.strip() for c in rows[0]) != CSV_HEADER:
        raise InvalidInput(str(p), "a trajectory CSV starts with the header t,x,y")
    try:
        data = np.array([[float(v) for v in r] for r in rows[1:] if r], dtype=np.float64)
    except ValueError:
        raise InvalidInput(str(p), "trajectory values must be numbers") from None
    if data.ndim != 2 or data.shape[0] == 0 or data.shape[1] != 3:
        raise InvalidInput(str(p), "a trajectory needs at least one row of 3 values")
    return Trajectory(data[:, 0], data[:, 1], data[:, 2])


def time_at_distance(t: np.ndarray, s: np.ndarray, query: np.ndarray | float) -> np.ndarray:
    """First time [s] at which the non-decreasing distance ``s`` [m] reaches each ``query`` [m].

    Linear interpolation between samples; NaN for a distance never reached.
    """
    t = np.asarray(t, dtype=np.float64)
    s = np.asarray(s, dtype=np.float64)
    q = np.atleast_1d(np.asarray(query, dtype=np.float64))
    out = np.full(q.shape, np.nan)
    for k, d in enumerate(q):
        if not math.isfinite(d) or d > s[-1] + 1e-12:
            continue
        i = int(np.searchsorted(s, d, side="left"))
        if i == 0:
            out[k] = t[0]
            continue
        i = min(i, len(s) - 1)
        s0, s1 = s[i - 1], s[i]
        if s1 <= s0:
            out[k] = t[i]
        else:
            out[k] = t[i - 1] + (t[i] - t[i - 1]) * (min(d, s1) - s0) / (s1 - s0)
    return out


@dataclass(frozen=True)
class NamedModel:
    """A ball model under its report name (``constant``, ``fitted``, ``deceleration``...)."""

    name: str
    model: BallModel

    def times(self, length: float, s: np.ndarray) -> np.ndarray:
        return model_times(self.model, length, s)


def models_from_calibration(
    d: Mapping[str, Any], source: str = "ball_model.json"
) -> list[NamedModel]:
    """The planner-usable models of a ``kickplan calibrate ball`` output.

    Its ``planner`` entry becomes ``fitted``; every entry of ``models`` whose
    ``type`` the planner accepts is added as ``fitted_<name>``. Report-only fits
    (pure drag, which never stops) are left out: a kick's model time needs a
    model that brings the ball to rest at the kick's length.
    """
    out: list[NamedModel] = []
    if "planner" in d or "type" in d:
        out.append(NamedModel("fitted", ball_model_from_dict(dict(d), source=source)))
    models = d.get("models")
    if isinstance(models, Mapping):
        for name, entry in models.items():
            if not isinstance(entry, Mapping):
                continue
            # calibrate writes each fit under its model type's name, without a type key.
            keys = {"ball_speed", "deceleration", "drag", "note"}
            d = {"type": entry.get("type", name), **{k: v for k, v in entry.items() if k in keys}}
            try:
                m = ball_model_from_dict(d, source)
            except BallModelError:
                continue
            out.append(NamedModel(f"fitted_{name}", m))
    return out


def model_times(model: BallModel, length: float, s: np.ndarray | float) -> np.ndarray:
    """Model time [s] to cover each ``s`` [m] on a kick of model length ``length`` [m].

    NaN where ``s`` exceeds what a decelerating model lets the ball reach.
    """
    q = np.atleast_1d(np.asarray(s, dtype=np.float64))
    out = np.full(q.shape, np.nan)
    if model.kind == "constant":
        return q / model.ball_speed
    if not (math.isfinite(length) and length > 0):
        return out
    for k, d in enumerate(q):
        if 0.0 <= d <= length * (1.0 + 1e-12):
            out[k] = model.travel_time(length, min(float(d), length))
    return out


@dataclass(frozen=True)
class TimeErrors:
    """One kick's model-vs-physics time errors for one model on one basis.

    Attributes:
        model: the model's report name.
        basis: ``measured`` or ``planned``.
        length: the basis length [m] (D or the planned travelled distance).
        model_length: the length given to the model [m] (D or the planned edge length ℓ).
        fractions: probe fractions of ``length``.
        t_sim, t_model, error: per probe [s] (error = t_model - t_sim; NaN where undefined).
        rmse: root mean square of the error over the moving samples [s] (NaN if none).
        samples: the number of samples in the RMSE.
        distance, sample_error: the moving samples' s [m] and error [s], for plots.
    """

    model: str
    basis: str
    length: float
    model_length: float
    fractions: tuple[float, ...]
    t_sim: tuple[float, ...]
    t_model: tuple[float, ...]
    error: tuple[float, ...]
    rmse: float
    samples: int
    distance: np.ndarray = field(repr=False, compare=False)
    sample_error: np.ndarray = field(repr=False, compare=False)

    def to_dict(self) -> dict[str, Any]:
        """JSON form (NaN written as null)."""

        def f(v: float) -> float | None:
            return None if not math.isfinite(v) else float(v)

        return {
            "model": self.model,
            "basis": self.basis,
            "length": f(self.length),
            "model_length": f(self.model_length),
            "fractions": list(self.fractions),
            "t_sim": [f(v) for v in self.t_sim],
            "t_model": [f(v) for v in self.t_model],
            "error": [f(v) for v in self.error],
            "rmse": f(self.rmse),
            "samples": self.samples,
        }


def time_errors(
    traj: Trajectory,
    model: NamedModel,
    basis: str = "measured",
    *,
    planned_edge_length: float | None = None,
    planned_travelled: float | None = None,
    fractions: Sequence[float] = FRACTIONS,
) -> TimeErrors:
    """Model-vs-physics time errors of one kick (see the module docstring for the bases).

    ``planned_edge_length`` (ℓ) and ``planned_travelled`` (ℓ, or the distance to the
    goal line for a goal edge) are required for the ``planned`` basis.
    """
    s = traj.distance()
    if basis == "measured":
        length = float(s[-1])
        model_length = length
    elif basis == "planned":
        if planned_edge_length is None:
            raise InvalidInput("basis", "the 'planned' basis needs the planned edge length")
        model_length = float(planned_edge_length)
        length = float(planned_travelled if planned_travelled is not None else model_length)
    else:
        raise InvalidInput("basis", f"unknown basis {basis!r}; choose {', '.join(BASES)}")
    probes = np.array([f * length for f in fractions], dtype=np.float64)
    t_sim = time_at_distance(traj.t, s, probes)
    t_mod = model.times(model_length, probes)
    err = t_mod - t_sim
    # RMSE over the samples while the ball moves: s > 0 up to the first sample at the basis length.
    moving = s > 0.0
    if length > 0:
        reached = np.nonzero(s >= length - 1e-12)[0]
        last = int(reached[0]) if len(reached) else len(s) - 1
        moving &= np.arange(len(s)) <= last
    else:
        moving &= False
    ds = s[moving]
    se = model.times(model_length, ds) - traj.t[moving]
    ok = np.isfinite(se)
    rmse = float(np.sqrt(np.mean(se[ok] ** 2))) if np.any(ok) else math.nan
    return TimeErrors(
        model=model.name,
        basis=basis,
        length=length,
        model_length=model_length,
        fractions=tuple(float(f) for f in fractions),
        t_sim=tuple(float(v) for v in t_sim),
        t_model=tuple(float(v) for v in t_mod),
        error=tuple(float(v) for v in err),
        rmse=rmse,
        samples=int(np.count_nonzero(ok)),
        distance=ds[ok],
        sample_error=se[ok],
    )


def _nanstats(values: Iterable[float]) -> dict[str, float | int | None]:
    a = np.array([v for v in values if v is not None], dtype=np.float64)
    a = a[np.isfinite(a)]
    if len(a) == 0:
        return {"n": 0, "mean": None, "mean_abs": None, "rms": None, "max_abs": None}
    return {
        "n": int(len(a)),
        "mean": float(np.mean(a)),
        "mean_abs": float(np.mean(np.abs(a))),
        "rms": float(np.sqrt(np.mean(a**2))),
        "max_abs": float(np.max(np.abs(a))),
    }


def summarize_time_errors(rows: Iterable[Mapping[str, Any]]) -> dict[str, dict[str, Any]]:
    """Aggregate :meth:`TimeErrors.to_dict` rows by ``"<model>/<basis>"``.

    For each group: per-fraction statistics of the error (``mean``, ``mean_abs``,
    ``rms``, ``max_abs``, ``n``) and the mean and RMS of the per-kick RMSEs.
    """
    groups: dict[str, list[Mapping[str, Any]]] = {}
    for r in rows:
        groups.setdefault(f"{r['model']}/{r['basis']}", []).append(r)
    out: dict[str, dict[str, Any]] = {}
    for key, rs in sorted(groups.items()):
        fracs = rs[0]["fractions"]
        per_fraction = {}
        for k, f in enumerate(fracs):
            per_fraction[f"{round(100 * f)}%"] = _nanstats(
                r["error"][k] for r in rs if k < len(r["error"])
            )
        rmses = [r["rmse"] for r in rs]
        st = _nanstats(rmses)
        out[key] = {
            "model": rs[0]["model"],
            "basis": rs[0]["basis"],
            "kicks": len(rs),
            "error_at": per_fraction,
            "rmse_mean": st["mean"],
            "rmse_rms": st["rms"],
        }
    return out


# --- who reaches the ball first --------------------------------------------------------------


@dataclass(frozen=True)
class Walker:
    """A robot as the 2D simulator moves it.

    Attributes:
        name: e.g. ``ours_1``, ``theirs_3``.
        team: ``ours`` or ``theirs``.
        x, y: position [m] at the kick's contact.
        speed: walking speed [m/s].
        line_x: for a goalkeeper, the x [m] of the line it moves along (y only); else None.
        line_half_width: the goalkeeper's |y| bound on its line [m] (None: unbounded).
    """

    name: str
    team: str
    x: float
    y: float
    speed: float
    line_x: float | None = None
    line_half_width: float | None = None


@dataclass(frozen=True)
class Reach:
    """Who reaches the ball first: robot ``name``/``team`` (None: nobody or a goal), ``time`` [s].

    ``event`` is ``"reach"``, ``"goal"`` (the ball crossed the goal mouth first) or ``"none"``.
    """

    event: str
    name: str | None
    team: str | None
    time: float

    def to_dict(self) -> dict[str, Any]:
        return {
            "event": self.event,
            "robot": self.name,
            "team": self.team,
            "time": self.time if math.isfinite(self.time) else None,
        }


BallPath = Callable[[np.ndarray], tuple[np.ndarray, np.ndarray]]


def model_ball_path(
    start: Sequence[float],
    direction_rad: float,
    model: BallModel,
    edge_length: float,
) -> tuple[BallPath, float]:
    """The ball path of the 2D simulator for a kick: ``(position(t), stop_time)``.

    The ball leaves ``start`` along ``direction_rad`` and stops after ``edge_length``
    [m]: at constant speed after ℓ / v, under a decelerating model where the model
    brings it to rest.
    """
    x0, y0 = float(start[0]), float(start[1])
    c, s = math.cos(direction_rad), math.sin(direction_rad)
    args = model.kernel_args()
    v0 = model.launch_speed(edge_length)
    t_stop = model.travel_time(edge_length, edge_length)

    def position(t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        tt = np.minimum(np.asarray(t, dtype=np.float64), t_stop)
        d = np.array([distance_at(*args, v0, float(v)) for v in np.atleast_1d(tt)])
        d = np.minimum(d.reshape(np.shape(tt)), edge_length)
        return x0 + c * d, y0 + s * d

    return position, float(t_stop)


def trajectory_ball_path(traj: Trajectory) -> tuple[BallPath, float]:
    """The physical ball as a path: ``(position(t), time of its last sample)``."""
    return traj.position_at, float(traj.t[-1])


def _walker_gap(w: Walker, bx: np.ndarray, by: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Distance [m] from the ball to the set of places walker ``w`` can be at time ``t``."""
    r = w.speed * t
    if w.line_x is None:
        return np.hypot(bx - w.x, by - w.y) - r
    dy = np.maximum(np.abs(by - w.y) - r, 0.0)
    return np.hypot(bx - w.line_x, dy)


def _rest_arrival(w: Walker, ex: float, ey: float, reach: float) -> float:
    """Time [s] walker ``w`` needs to come within ``reach`` of a ball lying at (ex, ey)."""
    if w.speed <= 0:
        return math.inf
    if w.line_x is None:
        return max(math.hypot(ex - w.x, ey - w.y) - reach, 0.0) / w.speed
    dx = abs(ex - w.line_x)
    if dx > reach:
        return math.inf
    half = math.sqrt(max(reach * reach - dx * dx, 0.0))
    lo, hi = ey - half, ey + half
    if w.line_half_width is not None:
        lo, hi = max(lo, -w.line_half_width), min(hi, w.line_half_width)
        if lo > hi:
            return math.inf
    return max(lo - w.y, w.y - hi, 0.0) / w.speed


def first_to_reach(
    path: BallPath,
    stop_time: float,
    walkers: Sequence[Walker],
    *,
    rule: str = "rest",
    reach_radius: float = 0.2,
    dt: float = 0.01,
    goal_x: float | None = 4.5,
    goal_half_width: float = 1.3,
    horizon: float = 600.0,
) -> Reach:
    """Who the 2D rules say reaches the ball first (within ``reach_radius`` [m]).

    The ball moves along ``path`` until ``stop_time`` [s] and then lies still. A
    ball whose centre crosses x = ``goal_x`` with |y| <= ``goal_half_width``
    before anyone reaches it gives ``event="goal"``.

    ``rule="rest"`` is the 2D simulator's (:mod:`kickplan.game.simulator`): every
    robot walks straight to the rest point (a goalkeeper along its line) and the
    first to come within reach of the resting ball gets it; robots already there
    when the ball stops tie, and a tie goes to our team (an opponent must be
    strictly first), then to the first in ``walkers``.

    ``rule="rolling"`` also lets a robot take the ball while it rolls: the first
    time the ball comes within reach of the disc (segment, for a goalkeeper) the
    robot can have walked to.
    """
    if rule not in ("rest", "rolling"):
        raise InvalidInput("rule", f"unknown rule {rule!r}; choose rest, rolling")
    n = max(2, int(math.ceil(stop_time / dt)) + 1)
    t = np.linspace(0.0, stop_time, n) if stop_time > 0 else np.zeros(2)
    bx, by = path(t)
    goal_t = math.inf
    if goal_x is not None:
        inside = (bx >= goal_x) & (np.abs(by) <= goal_half_width)
        if np.any(inside):
            goal_t = float(t[int(np.argmax(inside))])
    ex, ey = float(bx[-1]), float(by[-1])
    best: Reach = Reach("none", None, None, math.inf)
    best_key = (math.inf, 1)
    for w in walkers:
        tw = math.inf
        if rule == "rolling":
            hit = np.nonzero(_walker_gap(w, bx, by, t) <= reach_radius)[0]
            if len(hit):
                tw = float(t[hit[0]])
        if not math.isfinite(tw):
            tw = max(stop_time, _rest_arrival(w, ex, ey, reach_radius))
        if tw > horizon:
            continue
        key = (tw, 0 if w.team == "ours" else 1)
        if key < best_key:
            best, best_key = Reach("reach", w.name, w.team, tw), key
    if math.isfinite(goal_t) and goal_t <= best.time:
        return Reach("goal", None, None, goal_t)
    return best
