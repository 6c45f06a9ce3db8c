"""Fitting ball models to recorded rolls (pure numpy/scipy: no MuJoCo here).

Input: trajectories of the ball's distance from its launch point over time. Two
questions are answered:

* **Rolling deceleration** (``fitted_deceleration``): a pooled least-squares fit
  of s(t) = c_i + b_i t - a t²/2 with one shared ``a`` over the rolling phase of
  every trajectory (after the slide ends, before the ball stops).
* **Models of the whole distance–time relation, slide included**, judged as the
  planner uses them: a kick whose rest distance is L (the kick length) covers
  s <= L in t_model(s; L). The errors reported are those of the time to reach
  5 %, 10 %, ..., 95 % of L, over all trajectories, and of the rest point
  predicted from the launch speed.

  - ``constant``: t = s / v with the best speed for each kick length
    (``speed_by_length``) and one best speed for all (``ball_speed``).
  - ``deceleration``: v0 = sqrt(2 a L), t = (v0 - sqrt(v0² - 2 a s)) / a; one ``a``.
  - ``drag``: dv/dt = -k v, s(t) = v0/k (1 - e^{-kt}) with a free v0 per
    trajectory and one ``k``; it never stops, so it is reported, never planned with.
  - ``deceleration_drag``: dv/dt = -a - k v (kickplan.ballmodel's closed form).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from kickplan.ballmodel import BallModel

__all__ = [
    "Roll",
    "FRACTIONS",
    "rolling_deceleration",
    "fit_models",
    "time_to_reach",
    "model_time",
    "kick_report",
    "choose_planner_model",
]

#: Fractions of the kick length at which times are compared.
FRACTIONS = np.round(np.arange(0.05, 0.951, 0.05), 2)
#: Smallest time-RMSE gain [s] for which the two-parameter model is preferred.
MIN_RMSE_GAIN = 0.002
#: Below this speed the ball counts as stopped [m/s].
STOP_SPEED = 0.02


@dataclass(frozen=True)
class Roll:
    """One ball roll: ``t`` [s] from the launch, ``s`` distance from the launch point [m].

    Attributes:
        slide_end: time the slide ended [s], None if unknown (then it is estimated).
        launch_speed: ball speed at t = 0 [m/s], None if unknown (then it is estimated).
        label: for plots and reports.
    """

    t: np.ndarray
    s: np.ndarray
    slide_end: float | None = None
    launch_speed: float | None = None
    label: str = ""

    @property
    def rest(self) -> float:
        """Rest distance (the last sample) [m]."""
        return float(self.s[-1])

    def speed(self) -> np.ndarray:
        """Speed by central differences [m/s]."""
        return np.gradient(self.s, self.t)

    def stop_time(self) -> float:
        """First time after which the ball stays below :data:`STOP_SPEED` [s]."""
        v = self.speed()
        moving = np.nonzero(v >= STOP_SPEED)[0]
        return (
            float(self.t[moving[-1] + 1])
            if moving.size and moving[-1] + 1 < len(self.t)
            else float(self.t[-1])
        )

    def estimated_launch_speed(self) -> float:
        """``launch_speed`` or the mean speed over the first 40 ms [m/s]."""
        if self.launch_speed is not None:
            return float(self.launch_speed)
        k = max(1, int(np.searchsorted(self.t, self.t[0] + 0.04)))
        return float((self.s[k] - self.s[0]) / (self.t[k] - self.t[0]))


def time_to_reach(roll: Roll, s: np.ndarray) -> np.ndarray:
    """Time [s] at which ``roll`` first reaches each distance ``s`` [m] (linear interpolation)."""
    reach = np.maximum.accumulate(roll.s)
    # np.interp needs increasing x; a plateau keeps the first time it was reached.
    keep = np.concatenate([[True], np.diff(reach) > 0])
    return np.interp(s, reach[keep], roll.t[keep])


def _rolling_window(roll: Roll) -> tuple[float, float]:
    t_stop = roll.stop_time()
    start = (roll.slide_end + 0.05) if roll.slide_end is not None else 0.4 * t_stop
    end = 0.9 * t_stop
    return start, end


def rolling_deceleration(rolls: list[Roll]) -> float:
    """The rolling deceleration a [m/s²] shared by all rolls (pooled fit after the slides)."""
    rows, rhs, n = [], [], len(rolls)
    for i, r in enumerate(rolls):
        t0, t1 = _rolling_window(r)
        sel = (r.t >= t0) & (r.t <= t1)
        if sel.sum() < 5:
            continue
        t = r.t[sel]
        block = np.zeros((t.size, 2 * n + 1))
        block[:, 2 * i] = 1.0
        block[:, 2 * i + 1] = t
        block[:, -1] = -0.5 * t * t
        rows.append(block)
        rhs.append(r.s[sel])
    if not rows:
        raise ValueError("no roll has a rolling phase long enough to fit")
    A, b = np.concatenate(rows), np.concatenate(rhs)
    used = np.abs(A).sum(axis=0) > 0
    sol, *_ = np.linalg.lstsq(A[:, used], b, rcond=None)
    return float(sol[-1])


# ----------------------------------------------------------------- model times
def model_time(
    name: str, params: dict, L: float, s: np.ndarray, v0: float | None = None
) -> np.ndarray:
    """t_model(s) [s] for a kick of length ``L`` [m].

    ``drag`` needs its launch speed ``v0`` [m/s] and gives inf where unreachable.
    """
    s = np.asarray(s, dtype=float)
    if name == "constant":
        return s / params["ball_speed"]
    if name == "deceleration":
        a = params["deceleration"]
        u0 = math.sqrt(2.0 * a * L)
        return (u0 - np.sqrt(np.maximum(u0 * u0 - 2.0 * a * s, 0.0))) / a
    if name == "drag":
        k = params["drag"]
        x = 1.0 - k * s / v0
        with np.errstate(divide="ignore", invalid="ignore"):
            return np.where(x > 0, -np.log(np.where(x > 0, x, 1.0)) / k, np.inf)
    if name == "deceleration_drag":
        m = BallModel(
            kind="deceleration_drag", deceleration=params["deceleration"], drag=params["drag"]
        )
        return np.array([m.travel_time(L, float(si)) for si in s])
    raise ValueError(name)


def _rest_prediction(name: str, params: dict, v0: float) -> float | None:
    if name == "deceleration":
        return v0 * v0 / (2.0 * params["deceleration"])
    if name == "deceleration_drag":
        a, k = params["deceleration"], params["drag"]
        if k <= 0:
            return v0 * v0 / (2.0 * a)
        return v0 / k - a / (k * k) * math.log1p(k * v0 / a)
    return None  # constant speed and pure drag never stop on their own


def _samples(rolls: list[Roll]):
    out = []
    for r in rolls:
        s = FRACTIONS * r.rest
        out.append((r, s, time_to_reach(r, s)))
    return out


def _errors(name: str, params: dict, samples, per_roll_params=None) -> dict:
    errs, rel, rest_err, rest_rel, unreachable = [], [], [], [], 0
    for k, (r, s, t_sim) in enumerate(samples):
        p = per_roll_params[k] if per_roll_params is not None else params
        v0 = p.get("v0") if isinstance(p, dict) else None
        t_mod = model_time(name, p, r.rest, s, v0=v0)
        ok = np.isfinite(t_mod)
        unreachable += int((~ok).sum())
        errs.append(t_mod[ok] - t_sim[ok])
        rel.append((t_mod[ok] - t_sim[ok]) / t_sim[ok])
        pred = _rest_prediction(name, params, r.estimated_launch_speed())
        if pred is not None:
            rest_err.append(pred - r.rest)
            rest_rel.append((pred - r.rest) / r.rest)
    e = np.concatenate(errs) if errs else np.zeros(0)
    rr = np.concatenate(rel) if rel else np.zeros(0)
    out = {
        "time_rmse_s": float(np.sqrt(np.mean(e * e))) if e.size else None,
        "time_max_abs_s": float(np.max(np.abs(e))) if e.size else None,
        "time_mean_rel": float(np.mean(np.abs(rr))) if rr.size else None,
        "unreachable_samples": unreachable,
        "stops": name in ("deceleration", "deceleration_drag"),
    }
    if rest_err:
        out["rest_error_mean_abs_m"] = float(np.mean(np.abs(rest_err)))
        out["rest_error_mean_rel"] = float(np.mean(np.abs(rest_rel)))
    else:
        out["rest_error_mean_abs_m"] = None
        out["rest_error_mean_rel"] = None
    return out


def _fit_constant(samples) -> dict:
    per = []
    for r, s, t in samples:
        u = float(np.dot(s, t) / np.dot(s, s))  # least squares in 1/v
        per.append({"length": r.rest, "speed": 1.0 / u, "label": r.label})
    S = np.concatenate([s for _, s, _ in samples])
    T = np.concatenate([t for _, _, t in samples])
    speed = float(np.dot(S, S) / np.dot(S, T))
    per_params = [{"ball_speed": p["speed"]} for p in per]
    res = {
        "ball_speed": speed,
        "speed_by_length": sorted(
            ({"length": p["length"], "speed": p["speed"]} for p in per), key=lambda d: d["length"]
        ),
    }
    res["errors"] = _errors("constant", {"ball_speed": speed}, samples)
    res["errors_best_speed_per_length"] = _errors("constant", {}, samples, per_params)
    return res


def _fit_deceleration(samples) -> dict:
    from scipy.optimize import least_squares

    def resid(p):
        a = p[0]
        return np.concatenate(
            [model_time("deceleration", {"deceleration": a}, r.rest, s) - t for r, s, t in samples]
        )

    sol = least_squares(resid, [0.5], bounds=([1e-4], [50.0]))
    params = {"deceleration": float(sol.x[0])}
    return {**params, "errors": _errors("deceleration", params, samples)}


def _fit_deceleration_drag(samples, a0: float) -> dict:
    from scipy.optimize import least_squares

    def resid(p):
        params = {"deceleration": p[0], "drag": p[1]}
        return np.concatenate(
            [model_time("deceleration_drag", params, r.rest, s) - t for r, s, t in samples]
        )

    sol = least_squares(resid, [a0, 0.05], bounds=([1e-4, 0.0], [50.0, 20.0]), x_scale=[0.5, 0.1])
    params = {"deceleration": float(sol.x[0]), "drag": float(sol.x[1])}
    return {**params, "errors": _errors("deceleration_drag", params, samples)}


def _fit_drag(samples) -> dict:
    """Fit s(t) = v0_i/k (1 - e^{-kt}) on the distance samples (k shared, v0 per roll)."""
    from scipy.optimize import least_squares

    n = len(samples)

    def resid(p):
        k = p[0]
        out = []
        for i, (_, s, t) in enumerate(samples):
            v0 = p[1 + i]
            out.append(v0 / k * (-np.expm1(-k * t)) - s)
        return np.concatenate(out)

    x0 = [0.5] + [max(r.rest * 0.5 + 0.5 * r.estimated_launch_speed(), 0.1) for r, _, _ in samples]
    sol = least_squares(resid, x0, bounds=([1e-4] + [1e-3] * n, [50.0] + [100.0] * n))
    k = float(sol.x[0])
    per = [{"drag": k, "v0": float(v)} for v in sol.x[1:]]
    return {"drag": k, "errors": _errors("drag", {"drag": k}, samples, per)}


def fit_models(rolls: list[Roll]) -> dict:
    """Fit the four models to ``rolls``; returns ``{model: {params..., "errors": {...}}}``."""
    samples = _samples([r for r in rolls if r.rest > 0.05])
    if not samples:
        raise ValueError("no roll moved more than 5 cm")
    dec = _fit_deceleration(samples)
    return {
        "constant": _fit_constant(samples),
        "deceleration": dec,
        "drag": _fit_drag(samples),
        "deceleration_drag": _fit_deceleration_drag(samples, dec["deceleration"]),
    }


def choose_planner_model(models: dict) -> dict:
    """The best model that stops in finite time, in ``kickplan.ballmodel`` JSON form.

    ``deceleration_drag`` is chosen only if it cuts the time RMSE of ``deceleration``
    by more than 10 % and by more than :data:`MIN_RMSE_GAIN` (one parameter more must
    pay for itself).
    """
    d, dd = models["deceleration"], models["deceleration_drag"]
    gain = d["errors"]["time_rmse_s"] - dd["errors"]["time_rmse_s"]
    if dd["drag"] > 0 and gain > 0.1 * d["errors"]["time_rmse_s"] and gain > MIN_RMSE_GAIN:
        return {"type": "deceleration_drag", "deceleration": dd["deceleration"], "drag": dd["drag"]}
    return {"type": "deceleration", "deceleration": d["deceleration"]}


def kick_report(
    roll: Roll, models: dict, fractions=(0.25, 0.5, 0.75, 0.95), default_speed: float = 1.0
) -> dict:
    """Time to reach each fraction of the kick length: simulated vs each model's prediction [s].

    The constant model is shown three ways: the SPEC default speed, the speed fitted
    to all rolls, and the best speed for this very kick length (its best case).
    """
    L = roll.rest
    s = np.asarray(fractions, dtype=float) * L
    t_sim = time_to_reach(roll, s)
    grid = FRACTIONS * L
    best_speed = float(np.dot(grid, grid) / np.dot(grid, time_to_reach(roll, grid)))
    pred = {
        "constant_default_speed": s / default_speed,
        "constant_fitted_speed": s / models["constant"]["ball_speed"],
        "constant_best_speed_for_this_length": s / best_speed,
        "deceleration": model_time("deceleration", models["deceleration"], L, s),
        "deceleration_drag": model_time("deceleration_drag", models["deceleration_drag"], L, s),
    }
    rows = []
    for k, f in enumerate(fractions):
        rows.append(
            {
                "fraction": float(f),
                "distance": float(s[k]),
                "time_simulated_s": float(t_sim[k]),
                "time_predicted_s": {m: float(v[k]) for m, v in pred.items()},
                "error_rel": {m: float((v[k] - t_sim[k]) / t_sim[k]) for m, v in pred.items()},
            }
        )
    return {
        "length": L,
        "launch_speed": roll.estimated_launch_speed(),
        "rest_time_s": roll.stop_time(),
        "best_constant_speed": best_speed,
        "default_speed": default_speed,
        "by_fraction": rows,
    }
