"""``kickplan calibrate ball``: fit ball models to rolls simulated on the turf (or recorded ones).

Launches the ball without spin at several speeds and directions in one batch
(``mujoco.rollout``), fits the rolling deceleration after the slide and four
models of the whole distance–time relation, and writes ``DIR/ball_model.json``
(loadable by ``--ball-model``: its ``planner`` key holds the best model that
stops in finite time), ``DIR/ball_fit.png`` and ``DIR/trajectories/*.csv``.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

from kickplan.cli.values import SEED, input_dir, integer, listed, output_dir, real

__all__ = ["add_parser", "run"]

DEFAULT_SPEEDS = "0.5,1,1.5,2,2.5,3,3.5,4"
#: Most launch directions per speed: each is a batch of physics rolls of 5 s.
MAX_DIRECTIONS = 1000
#: Fastest launch [m/s]: the defaults end at 4 m/s (a 16 m roll at 0.5 m/s²); 20 m/s
#: would roll 400 m, far past any field a kick table is for.
MAX_SPEED = 20.0
KICK_LENGTHS = (2.0, 4.0)


def add_parser(subparsers) -> argparse.ArgumentParser:
    p = subparsers.add_parser(
        "ball",
        help="fit ball models (constant, deceleration, drag, deceleration+drag) to simulated rolls",
        description=__doc__.split("\n\n")[0],
    )
    p.add_argument(
        "--out",
        type=output_dir,
        default="ball_calibration",
        metavar="DIR",
        help="output folder (default: ./ball_calibration)",
    )
    p.add_argument("--json", action="store_true", help="print the result as one JSON object")
    p.add_argument("--seed", type=SEED, default=0, help="seed of the launch directions (>= 0)")
    p.add_argument(
        "--deceleration",
        type=real(above=0),
        default=0.5,
        metavar="A",
        help="turf rolling deceleration to configure [m/s²]",
    )
    p.add_argument(
        "--speeds",
        type=listed(real(above=0, maximum=MAX_SPEED), "speeds [m/s]"),
        default=DEFAULT_SPEEDS,
        metavar="V,V,...",
        help=f"launch speeds [m/s], each in (0, {MAX_SPEED:g}]",
    )
    p.add_argument(
        "--directions",
        type=integer(1, MAX_DIRECTIONS),
        default=4,
        metavar="N",
        help=f"random launch directions per speed, 1 to {MAX_DIRECTIONS}",
    )
    p.add_argument(
        "--timestep",
        type=real(above=0, maximum=0.02),
        default=0.002,
        help="physics step [s], at most 0.02",
    )
    p.add_argument(
        "--from",
        dest="from_dir",
        type=input_dir,
        default=None,
        metavar="DIR",
        help="fit the rolls in DIR/trajectories/*.csv (header t,x,y) instead of simulating "
        "(default: simulate)",
    )
    p.set_defaults(func=run)
    return p


#: A recorded roll counts as having come to rest when its last ``REST_WINDOW`` [s]
#: cover less than ``REST_TRAVEL`` [m] (used for folders without game records).
REST_WINDOW = 0.2
REST_TRAVEL = 0.01
#: Rolls shorter than this [m] are left out: a foot that grazed the ball, not a kick.
MIN_ROLL = 0.25


def _free_roll_files(folder: Path) -> tuple[set[str] | None, int]:
    """Trajectory files of kicks that came to rest untouched, from a validate run's game
    records (``folder/games/*.json``); None when the folder has no records."""
    games = sorted((folder / "games").glob("*.json"))
    if not games:
        return None, 0
    keep: set[str] = set()
    skipped = 0
    for g in games:
        try:
            rec = json.loads(g.read_text())
        except (OSError, json.JSONDecodeError):
            continue
        for kick in rec.get("kicks", []):
            rel = kick.get("trajectory")
            if not rel:
                continue
            if kick.get("ended_by") == "rest":
                keep.add(Path(rel).name)
            else:
                skipped += 1
    return keep, skipped


def read_rolls(folder: Path):
    """Free rolls from ``folder/trajectories/*.csv`` (header ``t,x,y``; t from the launch or
    the kick's contact).

    A ball model is fitted to rolls that end at rest. In a ``kickplan validate`` run
    many kicks end otherwise (a robot touches the ball, it enters the goal or leaves
    the field) and their recording stops there: those are left out, by the game
    records when the folder has them, else by the ball still moving at the end.
    Rolls shorter than :data:`MIN_ROLL` are left out too. Returns ``(rolls, skipped,
    short)``: the rolls, and how many files were left out for each reason.
    """
    import numpy as np

    from kickplan.errors import InvalidInput
    from sim_mujoco.ballfit import Roll

    files = sorted((folder / "trajectories").glob("*.csv"))
    if not files:
        raise InvalidInput(
            "from", f"no trajectories in {folder / 'trajectories'} (*.csv with header t,x,y)"
        )
    keep, skipped = _free_roll_files(folder)
    short = 0
    if keep is not None:
        files = [f for f in files if f.name in keep]
    rolls = []
    for f in files:
        try:
            with f.open() as fh:
                header = fh.readline().strip().replace(" ", "")
                if header != "t,x,y":
                    raise InvalidInput("from", f"{f}: header must be 't,x,y', got {header!r}")
                data = np.loadtxt(fh, delimiter=",", ndmin=2)
        except OSError as exc:
            raise InvalidInput("from", f"cannot read {f}: {exc.strerror}") from None
        except ValueError as exc:
            raise InvalidInput("from", f"{f}: not numeric CSV ({exc})") from None
        if data.shape[0] < 10 or data.shape[1] != 3 or not np.isfinite(data).all():
            raise InvalidInput("from", f"{f}: need at least 10 finite rows of t,x,y")
        t = data[:, 0] - data[0, 0]
        s = np.hypot(data[:, 1] - data[0, 1], data[:, 2] - data[0, 2])
        if keep is None:
            tail = s[t >= t[-1] - REST_WINDOW]
            if t[-1] < REST_WINDOW or tail.max() - tail.min() >= REST_TRAVEL:
                skipped += 1  # still rolling when the recording stopped
                continue
        if s[-1] < MIN_ROLL:
            short += 1
            continue
        rolls.append(Roll(t=t, s=s, label=f.stem))
    if not rolls:
        raise InvalidInput(
            "from",
            f"none of the {skipped + short} trajectories in {folder / 'trajectories'} is a "
            f"free roll to rest of at least {MIN_ROLL:g} m (touched, scored, out or a graze): "
            "nothing to fit",
        )
    return rolls, skipped, short


def _simulate(args, progress):
    import numpy as np

    from sim_mujoco.ballfit import Roll
    from sim_mujoco.launch import plan_launches, run_launches
    from sim_mujoco.turf import TurfConfig

    turf = TurfConfig(deceleration=args.deceleration)
    speeds = args.speeds
    rng = np.random.default_rng(args.seed)
    directions = [float(a) for a in rng.uniform(-math.pi, math.pi, args.directions)]
    launches = plan_launches(speeds, directions)
    trajs = []
    chunks = [launches[i : i + len(speeds)] for i in range(0, len(launches), len(speeds))]
    for chunk in progress(chunks, desc="launches", unit="direction"):
        trajs += run_launches(chunk, turf=turf, timestep=args.timestep)
    # Kicks of exactly 2 m and 4 m: launch speeds interpolated from rest(v0),
    # refined once by the secant.
    rest = np.array([t.rest_distance for t in trajs[: len(speeds)]])
    v = np.array(speeds)
    order = np.argsort(rest)
    kick_trajs = {}
    for L in KICK_LENGTHS:
        v_try = float(np.interp(math.sqrt(L), np.sqrt(rest[order]), v[order]))
        t1 = run_launches(plan_launches([v_try], [0.0]), turf=turf, timestep=args.timestep)[0]
        v_try2 = v_try * math.sqrt(L / t1.rest_distance)
        t2 = run_launches(plan_launches([v_try2], [0.0]), turf=turf, timestep=args.timestep)[0]
        kick_trajs[L] = t2
    rolls = [
        Roll(t.t, t.distance, t.slide_end, t.launch.speed, f"v{t.launch.speed:g}_a{k}")
        for k, t in enumerate(trajs)
    ]
    kicks = {
        L: Roll(t.t, t.distance, t.slide_end, t.launch.speed, f"kick_{L:g}m")
        for L, t in kick_trajs.items()
    }
    meta = {
        "source": "simulation",
        "count": len(launches),
        "speeds": speeds,
        "directions_rad": directions,
        "timestep": args.timestep,
        "ball": {"diameter": 0.2, "mass": 0.37, "inertia": "hollow shell 2/3 m r^2"},
    }
    return rolls, kicks, trajs + list(kick_trajs.values()), meta


def _write_csvs(folder: Path, trajs) -> None:
    import numpy as np

    tdir = folder / "trajectories"
    tdir.mkdir(parents=True, exist_ok=True)
    for k, tr in enumerate(trajs):
        rows = np.column_stack([tr.t, tr.xy])
        np.savetxt(
            tdir / f"launch_{k:03d}.csv",
            rows,
            delimiter=",",
            header="t,x,y",
            comments="",
            fmt="%.6f",
        )


def run(args) -> int:
    from tqdm import tqdm

    from kickplan.errors import InvalidInput
    from sim_mujoco.ballfit import (
        choose_planner_model,
        fit_models,
        kick_report,
        rolling_deceleration,
    )
    from sim_mujoco.ballplot import plot_fits
    from sim_mujoco.turf import TurfConfig

    TurfConfig(deceleration=args.deceleration)  # validates before any work
    tty = sys.stderr.isatty() and not args.json

    def progress(it, **kw):
        return tqdm(it, disable=not tty, file=sys.stderr, **kw)

    if args.from_dir is not None:
        rolls, skipped, short = read_rolls(args.from_dir)
        trajs = []
        # The recorded kicks nearest to 2 m and 4 m (within 15 %), if any.
        kicks = {}
        for L in KICK_LENGTHS:
            near = min(rolls, key=lambda r: abs(r.rest - L))
            if abs(near.rest - L) <= 0.15 * L:
                kicks[L] = near
        meta = {
            "source": str(args.from_dir / "trajectories"),
            "count": len(rolls),
            "skipped_not_at_rest": skipped,
            "skipped_shorter_than_m": {"length": MIN_ROLL, "count": short},
        }
    else:
        rolls, kicks, trajs, meta = _simulate(args, progress)
    try:
        fitted = rolling_deceleration(rolls)
        models = fit_models(rolls)
    except ValueError as exc:
        raise InvalidInput("trajectories", str(exc)) from None
    result = {
        "configured_deceleration": args.deceleration,
        "fitted_deceleration": fitted,
        "fitted_deceleration_error_rel": (fitted - args.deceleration) / args.deceleration,
        "models": models,
        "planner": choose_planner_model(models),
        "kicks": {f"{L:g}": kick_report(r, models) for L, r in kicks.items()},
        "launches": meta,
        "seed": args.seed,
        "note": (
            "fitted_deceleration: rolling phase only (after the slide). models: the whole "
            "distance-time relation including the slide, each kick judged by its rest distance "
            "(the kick length); errors are in the time to reach 5..95 % of it; rest errors "
            "predict the rest point from the launch speed. drag never stops; planner holds the "
            "best model that does."
        ),
    }
    out = args.out
    try:
        out.mkdir(parents=True, exist_ok=True)
        if trajs:
            _write_csvs(out, trajs)
        result["plot"] = str(plot_fits(rolls, models, out / "ball_fit.png"))
        (out / "ball_model.json").write_text(json.dumps(result, indent=2) + "\n")
    except OSError as exc:
        raise InvalidInput("out", f"cannot write to {out}: {exc.strerror}") from None
    if args.json:
        print(json.dumps(result))
    else:
        _print_summary(result, out)
    return 0


def _print_summary(r: dict, out: Path) -> None:
    err = 100 * r["fitted_deceleration_error_rel"]
    print(
        f"configured rolling deceleration {r['configured_deceleration']:.4f} m/s², "
        f"fitted {r['fitted_deceleration']:.4f} m/s² ({err:+.2f} %)"
    )
    head = ("model", "parameters", "time RMSE [s]", "max |err| [s]", "rest err [m]")
    print(f"{head[0]:<20} {head[1]:<36} {head[2]:>14} {head[3]:>14} {head[4]:>13}")
    for name, m in r["models"].items():
        keys = ("ball_speed", "deceleration", "drag")
        params = ", ".join(f"{k}={m[k]:.4g}" for k in keys if k in m)
        e = m["errors"]
        rest_err = e["rest_error_mean_abs_m"]
        rest = "never stops" if rest_err is None else f"{rest_err:.3f}"
        rmse, worst = e["time_rmse_s"], e["time_max_abs_s"]
        print(f"{name:<20} {params:<36} {rmse:>14.4f} {worst:>14.4f} {rest:>13}")
    for L, k in r["kicks"].items():
        row = next(x for x in k["by_fraction"] if x["fraction"] == 0.75)
        p, e = row["time_predicted_s"], row["error_rel"]
        best = "constant_best_speed_for_this_length"
        print(
            f"{L} m kick (launch {k['launch_speed']:.2f} m/s, rest {k['length']:.3f} m): "
            f"75 % reached after {row['time_simulated_s']:.2f} s; constant "
            f"{k['best_constant_speed']:.2f} m/s (best for this length) predicts "
            f"{p[best]:.2f} s ({100 * e[best]:+.0f} %), constant {k['default_speed']:g} m/s "
            f"{p['constant_default_speed']:.2f} s ({100 * e['constant_default_speed']:+.0f} %), "
            f"deceleration {p['deceleration']:.2f} s ({100 * e['deceleration']:+.1f} %)"
        )
        ends = [x for x in k["by_fraction"] if x["fraction"] in (0.25, 0.95)]
        print(
            "    "
            + "; ".join(
                f"{int(100 * x['fraction'])} %: simulated {x['time_simulated_s']:.2f} s, "
                f"constant(best) {x['time_predicted_s'][best]:.2f} s"
                for x in ends
            )
        )
    print(f"planner model: {r['planner']}")
    print(f"wrote {out / 'ball_model.json'}, {r['plot']}")
