"""``kickplan validate``: play attacks under MuJoCo physics, compare with the plans and the 2D game.

Imports mujoco/placo only inside :func:`run` (through the game runner), so
``kickplan --help`` stays light.
"""

from __future__ import annotations

import argparse
import json
import shlex
import sys
from pathlib import Path
from typing import Any

from kickplan.cli.common import (
    add_ball_model_option,
    parse_float_list,
    resolve_ball_model,
    stderr_is_tty,
)
from kickplan.errors import InvalidInput

__all__ = ["add_parser", "run", "DEFAULT_OUT"]

DEFAULT_OUT = "kickplan-validate"

EXAMPLES = """examples:
  kickplan validate                        # the embedded quick run -> ./kickplan-validate/
  kickplan validate --layouts attack --games 20 --kick-lengths 4 --seed 1 --out runs/a --workers 2
  kickplan validate scenario.json --out runs/one --video
  kickplan validate --resume runs/a                  # finish an interrupted run
  kickplan calibrate ball --from runs/a              # fit ball models to the recorded trajectories
  kickplan validate --out runs/b --ball-model ball_model.json --compare-model ball_model.json
"""


def add_parser(subparsers: Any) -> argparse.ArgumentParser:
    p = subparsers.add_parser(
        "validate",
        help="play attacks under MuJoCo physics and compare them with the plans and the 2D game",
        description=(
            "Play each attack in MuJoCo: our closest robot plans, walks to the ball and kicks the "
            "plan's first kick through the kick table; the ball rolls in physics; the next robot "
            "re-plans from the measured positions, until a goal, an interception, a fall, the ball "
            "out or the time cap. Records every kick's ball trajectory, the plan-vs-physics time "
            "errors of the ball models, and the same layouts in the 2D simulator of `kickplan "
            "evaluate`, in DIR/results.json and DIR/report.md."
        ),
        epilog=EXAMPLES,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument(
        "scenarios", nargs="*", metavar="SCENARIO", help="scenario JSON files (instead of layouts)"
    )
    sel = p.add_argument_group("which games (as kickplan evaluate)")
    sel.add_argument(
        "--quick", action="store_true", help="the embedded default run (also with no selection)"
    )
    sel.add_argument(
        "--layouts", metavar="KINDS", help="comma-separated layout kinds: attack, random"
    )
    sel.add_argument("--games", type=int, metavar="N", help="layouts of each kind (default 3)")
    sel.add_argument(
        "--kick-lengths",
        metavar="L",
        help="comma-separated kick lengths [m] (default 4; scenarios: their own)",
    )
    sel.add_argument(
        "--seed", type=int, default=0, help="seed of the layouts and of every game (default 0)"
    )
    sel.add_argument(
        "--strategies",
        "--strategy",
        dest="strategies",
        metavar="S",
        help="comma-separated strategies: planning, reactive, forward, expert, team "
        "(default planning; the embedded default run: planning,forward)",
    )
    sel.add_argument("--expert-table", metavar="PATH", help="the expert strategy's table")
    pl = p.add_argument_group("planner and models")
    pl.add_argument("--heuristic", default="paper", help="planner heuristic (default paper)")
    add_ball_model_option(pl)
    pl.add_argument(
        "--compare-model",
        action="append",
        default=[],
        metavar="FILE",
        help="also report the timing errors of the planner-usable models in FILE "
        "(a `kickplan calibrate ball` output); repeatable",
    )
    ph = p.add_argument_group("physics")
    ph.add_argument(
        "--time-cap",
        type=float,
        default=120.0,
        help="simulated time cap of a game [s] (default 120)",
    )
    ph.add_argument(
        "--ball-offset",
        type=float,
        default=0.3,
        help="ball distance from our first robot in generated layouts [m] (default 0.3, more "
        "than the paper's 0.2 so the ball clears the robot's feet)",
    )
    ph.add_argument(
        "--record-hz", type=float, default=100.0, help="trajectory sample rate [Hz] (>= 50)"
    )
    ph.add_argument(
        "--kick-table",
        metavar="PATH",
        help="the robot's kick table (strength per length; default: the one controllers ships)",
    )
    ph.add_argument(
        "--video", action="store_true", help="render each game from the broadcast camera"
    )
    ph.add_argument(
        "--runner",
        metavar="RUNNER",
        default="physics",
        help="physics (default) or synthetic (no physics: analytic ball and walkers, to test the "
        "pipeline; every report says so), or module:NAME, a module with play(spec, config)",
    )
    ph.add_argument(
        "--wall-limit", type=float, help="wall-clock limit per game [s] (error wall_limit)"
    )
    ph.add_argument(
        "--approach-timeout",
        type=float,
        default=40.0,
        help="simulated time the kicker may take to reach its kick pose [s] (default 40; "
        "past it: error controller_timeout)",
    )
    ex = p.add_argument_group("execution and output")
    ex.add_argument("--out", metavar="DIR", help=f"run folder (default ./{DEFAULT_OUT}/)")
    ex.add_argument(
        "--json", action="store_true", help="print the run's summary as one JSON object"
    )
    ex.add_argument(
        "--resume", metavar="DIR", help="finish the run in DIR (its saved options are used)"
    )
    ex.add_argument(
        "--workers", type=int, default=1, help="games in parallel (local processes or Ray CPUs)"
    )
    ex.add_argument(
        "--backend", choices=("local", "ray"), default="local", help="local (default) or ray"
    )
    ex.add_argument(
        "--ray-address", metavar="ADDR", help="Ray cluster address (default: start a local one)"
    )
    p.set_defaults(func=run)
    return p


def _csv(text: str, name: str) -> list[str]:
    values = [v.strip() for v in text.split(",") if v.strip()]
    if not values:
        raise InvalidInput(name, "expected at least one value")
    return values


def _compare_models(paths: list[str]) -> tuple[tuple[str, dict[str, Any]], ...]:
    from kickplan.timing import models_from_calibration

    out: list[tuple[str, dict[str, Any]]] = []
    for k, path in enumerate(paths):
        try:
            d = json.loads(Path(path).read_text())
        except OSError as exc:
            raise InvalidInput("--compare-model", f"cannot read {path} ({exc.strerror})") from None
        except json.JSONDecodeError as exc:
            raise InvalidInput("--compare-model", f"{path} is not JSON ({exc.msg})") from None
        models = models_from_calibration(d, source=path)
        if not models:
            raise InvalidInput("--compare-model", f"{path} holds no model the planner can use")
        tag = "" if len(paths) == 1 else f"{k}_"
        for m in models:
            out.append((f"{tag}{m.name}", m.model.to_dict()))
    return tuple(out)


def _build(args: argparse.Namespace):
    from kickplan.game.strategies import STRATEGIES
    from kickplan.params import PlannerParams
    from kickplan.planner import HEURISTICS
    from sim_mujoco.validate.config import ValidateConfig
    from sim_mujoco.validate.games import (
        DEFAULT_GAMES,
        DEFAULT_LAYOUT_KINDS,
        DEFAULT_STRATEGIES,
        layout_games,
        scenario_games,
    )

    quick = not args.scenarios and (args.quick or not (args.layouts or args.games))
    if args.strategies is not None:
        strategies = _csv(args.strategies, "--strategies")
    else:
        strategies = list(DEFAULT_STRATEGIES) if quick else ["planning"]
    for s in strategies:
        if s not in STRATEGIES:
            raise InvalidInput(
                "--strategies", f"unknown strategy {s!r}; choose {', '.join(STRATEGIES)}"
            )
    if args.heuristic not in HEURISTICS:
        raise InvalidInput(
            "--heuristic", f"unknown heuristic {args.heuristic!r}; choose {', '.join(HEURISTICS)}"
        )
    if args.scenarios and (args.layouts or args.games):
        raise InvalidInput("--layouts", "give scenario files or --layouts/--games, not both")
    lengths = parse_float_list(args.kick_lengths, "--kick-lengths") if args.kick_lengths else None
    if lengths:
        from kickplan.scenario import validate_kick_lengths

        validate_kick_lengths(list(lengths), "--kick-lengths")
    params = resolve_ball_model(args.ball_model, PlannerParams())
    config = ValidateConfig(
        runner=args.runner,
        heuristic=args.heuristic,
        params=params,
        requested_kick_lengths=tuple(lengths or (4.0,)),
        time_cap=args.time_cap,
        ball_offset=args.ball_offset,
        record_hz=args.record_hz,
        video=args.video,
        expert_table=args.expert_table,
        kick_table=args.kick_table,
        compare_models=_compare_models(args.compare_model),
        wall_limit=args.wall_limit,
        approach_timeout=args.approach_timeout,
    )
    notes = []
    selection: dict[str, Any]
    if args.scenarios:
        specs = scenario_games(args.scenarios, lengths, strategies, args.seed)
        selection = {
            "scenarios": list(args.scenarios),
            "kick_lengths": lengths,
            "strategies": strategies,
        }
    else:
        if quick:
            layouts = list(DEFAULT_LAYOUT_KINDS)
            games = DEFAULT_GAMES
            notes.append(
                f"embedded default run: {games} layouts each of {', '.join(layouts)}, "
                f"strategies {', '.join(strategies)}"
            )
        else:
            layouts = _csv(args.layouts or "attack", "--layouts")
            games = args.games if args.games is not None else 3
        kls = lengths or (4.0,)
        specs = layout_games(layouts, games, kls, strategies, args.seed, config.ball_offset)
        selection = {
            "layouts": layouts,
            "games": games,
            "kick_lengths": list(kls),
            "seed": args.seed,
            "strategies": strategies,
        }
    if args.expert_table and not Path(args.expert_table).exists():
        raise InvalidInput("--expert-table", f"{args.expert_table} does not exist")
    return specs, config, selection, notes


def run(args: argparse.Namespace) -> int:
    from sim_mujoco.validate.run import RunOptions, finish_run, play_missing, resume_run, start_run

    if args.workers < 1:
        raise InvalidInput("--workers", f"must be >= 1, got {args.workers}")
    if args.backend == "ray":
        try:
            import ray  # noqa: F401
        except ImportError:
            raise InvalidInput(
                "--backend", "ray is not installed; install the extra: pip install 'kickplan[ray]'"
            ) from None
    options = RunOptions(args.backend, args.workers, args.ray_address, progress=stderr_is_tty())
    if args.resume:
        root = Path(args.resume)
        run_rec, specs, config = resume_run(root)
    else:
        specs, config, selection, notes = _build(args)
        _choose_gl(config)
        root = Path(args.out or DEFAULT_OUT)
        command = "kickplan validate " + " ".join(shlex.quote(a) for a in sys.argv[2:])
        run_rec = start_run(root, specs, config, selection, command.strip(), notes)
    _choose_gl(config)
    print(f"kickplan validate: {len(specs)} games -> {root}/", file=sys.stderr)
    try:
        play_missing(root, run_rec, specs, config, options)
    except KeyboardInterrupt:
        print(
            f"kickplan validate: interrupted; finished games are kept: --resume {root}",
            file=sys.stderr,
        )
        raise
    results = finish_run(root, run_rec, specs, config)
    summary = results["summary"]
    label = "physics" if config.runner == "physics" else f"{config.runner} (NO PHYSICS)"
    if args.json:
        print(json.dumps({"out": str(root), "results": str(root / "results.json"), **summary}))
    else:
        for s in summary["setups"]:
            print(
                f"{s['layout']} {s['kick_length']:g} m {s['strategy']}: {label} success "
                f"{_rate(s['success_rate'])} ({s['games']} games, {s['errors']} errors), "
                f"2D {_rate(s['twod_success_rate'])}"
            )
        print(f"report: {root / 'report.md'}")
    return 0


def _choose_gl(config) -> None:
    """With --video, pick the headless OpenGL platform before anything imports mujoco
    (worker processes inherit it); an unknown MUJOCO_GL is unusable input (one line, exit 2)."""
    if config.video:
        from sim_mujoco.render import select_gl_backend

        select_gl_backend()


def _rate(v: float | None) -> str:
    return "–" if v is None else f"{100 * v:.0f} %"
