"""``kickplan expert-table``: build the expert's kick table by value iteration.

The shipped tables were made with::

    kickplan expert-table --kick-length 2 --out kickplan/data/expert_table_2m.json
    kickplan expert-table --kick-length 4 --out kickplan/data/expert_table_4m.json

``--check FILE`` rebuilds a table from the parameters recorded in its
``generator`` key and says whether the result is identical.
"""

from __future__ import annotations

import argparse
import sys
from dataclasses import fields
from pathlib import Path

from kickplan.cli.values import SEED, input_file, integer, kick_length, output_file, real
from kickplan.errors import InvalidInput

__all__ = ["add_parser", "run", "MAX_ROWS", "MAX_SAMPLES"]

#: Most ranked rows per lattice point: there are 360 / 5 = 72 candidate headings.
MAX_ROWS = 72
#: Most noise samples per kick (the default is 16; the build time grows with it).
MAX_SAMPLES = 1024


def add_parser(subparsers: argparse._SubParsersAction) -> argparse.ArgumentParser:
    from kickplan.game.expert_builder import ExpertTableConfig

    d = ExpertTableConfig()
    p = subparsers.add_parser(
        "expert-table",
        help="build the expert strategy's kick table (value iteration, Rhoban's JSON format)",
        description=(
            "Build a Rhoban-style kick table offline: value iteration over 0.2 m blocks, kick "
            "headings every 5 degrees, a Gaussian kick noise model, a cost per kick plus the "
            "kicker's walk, the ball out of the field penalised. Written in Rhoban's format."
        ),
    )
    p.add_argument(
        "--kick-length",
        type=kick_length,
        default=d.kick_length,
        help="kick length, in [0.2, 9] m",
    )
    p.add_argument(
        "--out",
        metavar="PATH",
        type=output_file,
        help="where to write the table (required unless --check)",
    )
    p.add_argument(
        "--check",
        metavar="PATH",
        type=input_file,
        help="rebuild PATH from its recorded parameters; exit 1 if the result differs "
        "(default: build a new table into --out)",
    )
    p.add_argument("--seed", type=SEED, default=d.seed, help="seed of the noise samples (>= 0)")
    p.add_argument(
        "--rows",
        type=integer(1, MAX_ROWS),
        default=d.rows,
        help=f"ranked headings kept per point, 1 to {MAX_ROWS}",
    )
    p.add_argument(
        "--samples",
        type=integer(1, MAX_SAMPLES),
        default=d.samples,
        help=f"noise samples per kick, 1 to {MAX_SAMPLES}",
    )
    p.add_argument(
        "--direction-noise-deg",
        type=real(minimum=0),
        default=d.direction_noise_deg,
        help="std of the direction error [deg]",
    )
    p.add_argument(
        "--length-noise",
        type=real(minimum=0),
        default=d.length_noise,
        help="relative std of the length error",
    )
    p.add_argument(
        "--kick-cost",
        type=real(above=0),
        default=d.kick_cost,
        help="time per kick besides walking [s]",
    )
    p.add_argument(
        "--out-penalty",
        type=real(minimum=0),
        default=d.out_penalty,
        help="extra cost of a ball out of the field [s]",
    )
    p.set_defaults(func=run)
    return p


def run(args: argparse.Namespace) -> int:
    from kickplan.game.expert_builder import ExpertTableConfig, build_expert_table
    from kickplan.game.expert_table import load_expert_table

    if args.check and args.out:
        raise InvalidInput("--check", "give --check FILE or --out FILE, not both")
    if args.check:
        have = load_expert_table(args.check)
        gen = (have.meta or {}).get("generator")
        if not isinstance(gen, dict):
            raise InvalidInput(
                "--check", f"{args.check} has no 'generator' parameters to rebuild from"
            )
        names = {f.name for f in fields(ExpertTableConfig)}
        cfg = ExpertTableConfig(**{k: v for k, v in gen.items() if k in names})
        rebuilt = build_expert_table(cfg)
        same = rebuilt.to_json() == Path(args.check).read_text()
        print(f"{args.check}: {'identical' if same else 'DIFFERS from'} rebuild", file=sys.stderr)
        return 0 if same else 1
    if not args.out:
        raise InvalidInput("--out", "give the file to write (or --check FILE)")
    cfg = ExpertTableConfig(
        kick_length=args.kick_length,
        seed=args.seed,
        rows=args.rows,
        samples=args.samples,
        direction_noise_deg=args.direction_noise_deg,
        length_noise=args.length_noise,
        kick_cost=args.kick_cost,
        out_penalty=args.out_penalty,
    )
    table = build_expert_table(cfg)
    try:
        args.out.parent.mkdir(parents=True, exist_ok=True)
        table.save(args.out)
    except OSError as exc:
        raise InvalidInput("--out", f"cannot write {args.out}: {exc.strerror}") from None
    print(
        f"wrote {args.out}: {len(table.rows)} rows on a "
        f"{table.shape[0]} x {table.shape[1]} lattice",
        file=sys.stderr,
    )
    return 0
