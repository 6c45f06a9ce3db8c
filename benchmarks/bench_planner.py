"""Planner timing: kickplan's numba A* against networkx on the same explicit graph.

Run from the repository root (prints a table; not a test)::

    python benchmarks/bench_planner.py              # 1000 scenarios, 100 for networkx
    python benchmarks/bench_planner.py --n 200 --nx 20 --skip-cli   # a quick look
    python benchmarks/bench_planner.py --team-only --walk-model calibrated

What it measures, pinned to one core (``os.sched_setaffinity(0, {0})``, inherited by
the subprocesses):

1. ``Planner.plan`` on N scenarios drawn like the paper's layouts (half ``random``,
   half ``attack``; ``kickplan.game.layouts`` when present, else the local generator
   below), after a warm-up, for kick lengths {4}, {2}, {2, 4} with the default
   ``paper`` heuristic and with ``admissible``: p50/p99 of ``Plan.plan_ms`` (the
   search alone), of the wall time around ``Planner.plan`` (snapping, kicker, plan
   rebuild included), and of the expansions.
2. networkx ``astar_path`` over the explicit graph of tests/reference_graph.py (built
   from the SPEC; build time excluded) with the same heuristic on the first ``--nx``
   scenarios: the ratio of medians networkx / kickplan (kickplan wall time).
3. The first plan in a new process with the numba cache warm (subprocess).
4. ``kickplan plan --batch`` on the N scenarios against the in-process API time plus
   the start of ``python -c "import kickplan.cli.main"``.

5. The team planner (``kickplan.TeamPlanner``, issue 16) on the same layouts, with
   their goalkeeper: kick types {4}, {2}, the default set {strong 4 m, short 2 m}
   and the full set with the lateral kick (1.8 m, 75°), heuristics ``admissible``
   and ``zero``; the same columns, plus the
   share of plans that must take a risk (their search first proves that no
   risk-free plan exists), and ``Planner`` ``paper`` {4} timed again in the same
   run as the peer. ``--walk-model calibrated`` (or a walk_model.json) plans the
   team rows with that walk model's set-up on every kick (the peer keeps the
   straight line).

Targets (from the issue): p50 <= 0.5 ms (4 m), <= 2 ms ({2}, {2, 4}); p99 <= 5 ms;
networkx ratio >= 100x; first plan in a new process <= 1.5 s. Team (issue 16):
p50 <= 1 ms and p99 <= 5 ms for 4 m kicks, p50 <= 3 ms for the full kick set. The team
section also prints the CPU time of each plan (``time.process_time``), which the other
processes of a shared machine inflate less than the wall time.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))  # the SPEC reference graph

import networkx as nx  # noqa: E402
import reference_graph as ref  # noqa: E402

from kickplan import Planner, PlannerParams, TeamPlanner  # noqa: E402
from kickplan.cli.common import resolve_walk_model  # noqa: E402
from kickplan.team import DEFAULT_KICK_TYPES, LATERAL_KICK, kick_types_from_lengths  # noqa: E402

KICK_SETS = ((4.0,), (2.0,), (2.0, 4.0))
P50_TARGET_MS = {(4.0,): 0.5, (2.0,): 2.0, (2.0, 4.0): 2.0}
P99_TARGET_MS = 5.0
RATIO_TARGET = 100.0
FIRST_PLAN_TARGET_S = 1.5
TEAM_SETS = (("{4}", kick_types_from_lengths((4.0,))), ("{2}", kick_types_from_lengths((2.0,))),
             ("{4, 2} default", DEFAULT_KICK_TYPES),
             ("{4, 2, lateral}", (*DEFAULT_KICK_TYPES, LATERAL_KICK)))  # fmt: skip
TEAM_P50_TARGET_MS = {"{4}": 1.0, "{4, 2} default": 3.0, "{4, 2, lateral}": 3.0}
TEAM_P99_TARGET_MS = {"{4}": 5.0}


# --------------------------------------------------------------------------------------
# Scenarios.


def _local_layouts(n: int, seed: int) -> list[dict]:
    """The paper's two layouts (SPEC §5), used when kickplan.game is not there."""
    rng = np.random.default_rng(seed)
    out = []
    for k in range(n):
        if k % 2 == 0:  # random: 3 of ours, 3 opponents uniform, keeper in its goal
            mates = [(rng.uniform(-4.5, 4.5), rng.uniform(-3, 3)) for _ in range(3)]
            opps = [(rng.uniform(-4.5, 4.5), rng.uniform(-3, 3)) for _ in range(3)]
            while True:
                a = rng.uniform(-math.pi, math.pi)
                ball = (mates[0][0] + 0.2 * math.cos(a), mates[0][1] + 0.2 * math.sin(a))
                if abs(ball[0]) <= 4.5 and abs(ball[1]) <= 3.0:
                    break
        else:  # attack
            carrier = (rng.uniform(-3.5, -2.5), rng.uniform(-1.5, 1.5))
            mates = [
                carrier,
                (rng.uniform(-0.5, 0.5), rng.uniform(0.5, 2.5)),
                (rng.uniform(-0.5, 0.5), rng.uniform(-2.5, -0.5)),
            ]
            opps = [
                (rng.uniform(-4.5, -2.5), rng.uniform(-2.5, 2.5)),
                (rng.uniform(-0.5, 1.0), rng.uniform(-1.0, 1.0)),
                (rng.uniform(-4.5, 4.5), rng.uniform(-3, 3)),
            ]
            ball = (carrier[0] + 0.2, carrier[1])
        out.append(
            {
                "ball": [float(v) for v in ball],
                "teammates": [[float(x), float(y)] for x, y in mates],
                "opponents": [[float(x), float(y)] for x, y in opps] + [[4.3, 0.0]],
            }
        )
    return out


def scenarios(n: int, seed: int) -> tuple[list[dict], str]:
    try:
        from kickplan.game.layouts import make_layout
    except ImportError:
        return _local_layouts(n, seed), "local generator (benchmarks/bench_planner.py)"
    out = []
    for k in range(n):
        lay = make_layout("random" if k % 2 == 0 else "attack", k // 2, seed)
        out.append(
            {
                "ball": list(lay.ball),
                "teammates": [list(p) for p in lay.teammates],
                "opponents": [list(p) for p in lay.opponents],
            }
        )
    return out, "kickplan.game.layouts.make_layout (random/attack alternating)"


# --------------------------------------------------------------------------------------
# Measurements.


def pct(values, q: float) -> float:
    return float(np.percentile(np.asarray(values, dtype=np.float64), q))


def time_kickplan(kls, heuristic: str, scen: list[dict], warmup: int = 50) -> dict:
    planner = Planner(kick_lengths=kls, heuristic=heuristic)
    for d in scen[:warmup]:
        planner.plan(d["ball"], d["teammates"], d["opponents"])
    plan_ms, wall_ms, cpu_ms, expanded, costs = [], [], [], [], []
    for d in scen:
        c0 = time.process_time()
        t0 = time.perf_counter()
        plan = planner.plan(d["ball"], d["teammates"], d["opponents"])
        wall_ms.append((time.perf_counter() - t0) * 1e3)
        cpu_ms.append((time.process_time() - c0) * 1e3)
        plan_ms.append(plan.plan_ms)
        expanded.append(plan.expanded)
        costs.append(plan.cost)
    return {
        "plan_ms": plan_ms,
        "wall_ms": wall_ms,
        "cpu_ms": cpu_ms,
        "expanded": expanded,
        "cost": costs,
    }


_LAYERS: dict = {}


def time_networkx(kls, heuristic: str, scen: list[dict]) -> dict:
    """networkx.astar_path on the explicit graph; graph building is not timed."""
    offs = ref.union_ring(kls)
    if kls not in _LAYERS:  # the scenario-independent layer, built once per kick set
        _LAYERS.clear()
        _LAYERS[kls] = ref.layer_graph(ref.Geometry(), offs, ref.Model())
    g = _LAYERS[kls]
    wall_ms, costs = [], []
    for d in scen:
        p = ref.Problem(
            tuple(d["ball"]),
            tuple(map(tuple, d["teammates"])),
            tuple(map(tuple, d["opponents"])),
            tuple(kls),
        )
        first = ref._first_layer_graph(p, offs)  # START and the states of the first kick
        added = [n for n in first.nodes if n not in g]
        g.add_nodes_from(added)
        g.add_edges_from(first.edges(data=True))
        h = ref.heuristic(p, heuristic)
        t0 = time.perf_counter()
        path = nx.astar_path(g, ref.START, ref.GOAL, heuristic=h, weight="weight")
        wall_ms.append((time.perf_counter() - t0) * 1e3)
        costs.append(nx.path_weight(g, path, "weight"))
        g.remove_nodes_from(added)  # every added edge leaves START or a first-kick state
    return {"wall_ms": wall_ms, "cost": costs}


FIRST_PLAN = (
    "import time; t0 = time.perf_counter(); from kickplan import Planner; "
    "p = Planner(kick_lengths=(4.0,)).plan((-3.0, 0.2), [(-3.2, 0.2), (0.0, 1.5)], [(0.5, 0.0)]); "
    "print(time.perf_counter() - t0, p.cost)"
)


def time_first_plan(repeats: int = 5) -> tuple[list[float], list[float]]:
    """(in-process import+first plan [s], whole subprocess wall [s]) per run."""
    subprocess.run(
        [sys.executable, "-c", FIRST_PLAN], check=True, capture_output=True
    )  # warm cache
    inner, outer = [], []
    for _ in range(repeats):
        t0 = time.perf_counter()
        r = subprocess.run(
            [sys.executable, "-c", FIRST_PLAN], check=True, capture_output=True, text=True
        )
        outer.append(time.perf_counter() - t0)
        inner.append(float(r.stdout.split()[0]))
    return inner, outer


def time_cli_batch(scen: list[dict], repeats: int = 5) -> dict:
    """Best-of-``repeats`` wall times [s] of `kickplan plan --batch` (N lines and 1 line), of
    the N API calls in this process, and of `python -c "import kickplan.cli.main"`."""

    def best(cmd) -> float:
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)  # warm caches
        runs = []
        for _ in range(repeats):
            t0 = time.perf_counter()
            subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
            runs.append(time.perf_counter() - t0)
        return min(runs)

    out = {}
    with tempfile.TemporaryDirectory() as tmp:
        for key, lines in (("batch", scen), ("batch_1", scen[:1])):
            path = Path(tmp) / f"{key}.jsonl"
            path.write_text("".join(json.dumps({**d, "kick_lengths": [4.0]}) + "\n" for d in lines))
            out[key] = best(
                [sys.executable, "-m", "kickplan", "plan", "--batch", str(path), "--json"]
            )
    out["start"] = best([sys.executable, "-c", "import kickplan.cli.main"])
    api = []
    for _ in range(repeats):
        planner = Planner(kick_lengths=(4.0,))
        planner.plan(scen[0]["ball"], scen[0]["teammates"], scen[0]["opponents"])
        t0 = time.perf_counter()
        for d in scen:
            planner.plan(d["ball"], d["teammates"], d["opponents"])
        api.append(time.perf_counter() - t0)
    out["api"] = min(api)
    return out


# --------------------------------------------------------------------------------------


def team_layouts(n: int, seed: int) -> list:
    """The layouts of :func:`scenarios`, kept whole: the team planner reads their keeper."""
    from kickplan.game.layouts import make_layout

    return [make_layout("random" if k % 2 == 0 else "attack", k // 2, seed) for k in range(n)]


def time_team(kick_types, heuristic: str, layouts: list, warmup: int = 50, params=None) -> dict:
    planner = TeamPlanner(
        kick_types=kick_types, heuristic=heuristic, params=params or PlannerParams()
    )
    for lay in layouts[:warmup]:
        planner.plan(lay.ball, lay.teammates, lay.opponents, lay.goalkeeper)
    plan_ms, wall_ms, cpu_ms, expanded, risky = [], [], [], [], []
    for lay in layouts:
        c0 = time.process_time()
        t0 = time.perf_counter()
        plan = planner.plan(lay.ball, lay.teammates, lay.opponents, lay.goalkeeper)
        wall_ms.append((time.perf_counter() - t0) * 1e3)
        # CPU time of this process: what the plan cost us, less inflated by the other
        # processes of a shared machine than the wall time.
        cpu_ms.append((time.process_time() - c0) * 1e3)
        plan_ms.append(plan.plan_ms)
        expanded.append(plan.expanded)
        risky.append(plan.lost_receptions > 0 or plan.zones > 0)
    return {
        "plan_ms": plan_ms,
        "wall_ms": wall_ms,
        "cpu_ms": cpu_ms,
        "expanded": expanded,
        "risky": risky,
    }


def print_team(n: int, seed: int, walk_model: str | None = None) -> None:
    layouts = team_layouts(n, seed)
    params = resolve_walk_model(walk_model, PlannerParams())
    wm = params.walk_model
    model = (
        "the straight-line walk model"
        if wm.is_straight_line
        else f"the walk model {wm.to_dict()} from {wm.source}"
    )
    print(f"5. TeamPlanner.plan after warm-up on the same {n} layouts (times in ms), {model}")
    print(
        f"{'kick types':<17}{'heuristic':<11}{'plan_ms p50':>12}{'p99':>8}{'wall p50':>10}"
        f"{'p99':>8}{'max':>8}{'cpu p50':>9}{'p99':>8}{'exp p50':>9}{'p99':>7}{'risky':>7}"
        "   targets (wall)"
    )
    peer = time_kickplan((4.0,), "paper", scenarios(n, seed)[0])
    for name, types in TEAM_SETS:
        for heur in ("admissible", "zero"):
            if heur == "zero" and name != "{4}":
                continue  # Dijkstra on the larger rings adds nothing but minutes
            r = time_team(types, heur, layouts, params=params)
            w50, w99 = pct(r["wall_ms"], 50), pct(r["wall_ms"], 99)
            targets = []
            if heur == "admissible" and name in TEAM_P50_TARGET_MS:
                targets.append(
                    f"p50 <= {TEAM_P50_TARGET_MS[name]} {ok(w50 <= TEAM_P50_TARGET_MS[name])}"
                )
            if heur == "admissible" and name in TEAM_P99_TARGET_MS:
                targets.append(
                    f"p99 <= {TEAM_P99_TARGET_MS[name]} {ok(w99 <= TEAM_P99_TARGET_MS[name])}"
                )
            print(
                f"{name:<17}{heur:<11}{pct(r['plan_ms'], 50):12.3f}{pct(r['plan_ms'], 99):8.3f}"
                f"{w50:10.3f}{w99:8.3f}{max(r['wall_ms']):8.2f}{pct(r['cpu_ms'], 50):9.3f}"
                f"{pct(r['cpu_ms'], 99):8.3f}{pct(r['expanded'], 50):9.0f}"
                f"{pct(r['expanded'], 99):7.0f}{100 * np.mean(r['risky']):6.1f}%   "
                + ", ".join(targets)
            )
            safe = [w for w, k in zip(r["wall_ms"], r["risky"]) if not k]
            hard = [w for w, k in zip(r["wall_ms"], r["risky"]) if k]
            if heur == "admissible" and hard:
                print(
                    f"{'':<27}risk-free plans: wall p50 {pct(safe, 50):.3f} "
                    f"p99 {pct(safe, 99):.3f}; plans that must take a risk: "
                    f"p50 {pct(hard, 50):.3f} max {max(hard):.2f}"
                )
    print(
        f"{'peer: Planner':<17}{'paper {4}':<11}{pct(peer['plan_ms'], 50):12.3f}"
        f"{pct(peer['plan_ms'], 99):8.3f}{pct(peer['wall_ms'], 50):10.3f}"
        f"{pct(peer['wall_ms'], 99):8.3f}{max(peer['wall_ms']):8.2f}"
        f"{pct(peer['cpu_ms'], 50):9.3f}{pct(peer['cpu_ms'], 99):8.3f}"
    )
    print(f"load average at the end of section 5: {os.getloadavg()[0]:.2f}")
    print()


def ok(flag: bool) -> str:
    return "ok" if flag else "MISSED"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=1000, help="scenarios (default 1000)")
    ap.add_argument("--nx", type=int, default=100, help="scenarios for networkx (default 100)")
    ap.add_argument(
        "--nx-zero",
        type=int,
        default=5,
        help="scenarios for networkx with the zero heuristic (Dijkstra; slow)",
    )
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--skip-networkx", action="store_true")
    ap.add_argument("--skip-cli", action="store_true", help="skip the subprocess timings")
    ap.add_argument(
        "--team-only", action="store_true", help="only section 5 (the team planner, with its peer)"
    )
    ap.add_argument(
        "--walk-model",
        metavar="MODEL",
        default=None,
        help="section 5's team planner with this walk model ('calibrated' or a "
        "walk_model.json; default None: the straight line); the peer keeps the straight line",
    )
    args = ap.parse_args()

    try:
        os.sched_setaffinity(0, {0})
        pinned = "pinned to core 0"
    except (AttributeError, OSError) as exc:
        pinned = f"not pinned ({exc})"
    scen, source = scenarios(args.n, args.seed)
    print(
        f"kickplan planner benchmark: {len(scen)} scenarios from {source}, "
        f"seed {args.seed}, {pinned}"
    )
    print(
        f"python {sys.version.split()[0]}, numpy {np.__version__}, networkx {nx.__version__}, "
        f"load average {os.getloadavg()[0]:.2f} on {os.cpu_count()} CPUs"
    )
    print()
    if args.team_only:
        print_team(len(scen), args.seed, args.walk_model)
        return
    print("1. Planner.plan after warm-up (times in ms)")
    header = (
        f"{'kicks':<9}{'heuristic':<11}{'plan_ms p50':>12}{'p99':>8}{'wall p50':>10}{'p99':>8}"
        f"{'max':>8}{'exp p50':>9}{'p99':>7}   targets (p50, p99 of wall)"
    )
    print(header)
    results = {}
    for kls in KICK_SETS:
        for heur in ("paper", "admissible"):
            r = time_kickplan(kls, heur, scen)
            results[kls, heur] = r
            w50, w99 = pct(r["wall_ms"], 50), pct(r["wall_ms"], 99)
            name = "{" + ", ".join(f"{k:g}" for k in kls) + "}"
            print(
                f"{name:<9}{heur:<11}{pct(r['plan_ms'], 50):12.3f}{pct(r['plan_ms'], 99):8.3f}"
                f"{w50:10.3f}{w99:8.3f}{max(r['wall_ms']):8.2f}{pct(r['expanded'], 50):9.0f}"
                f"{pct(r['expanded'], 99):7.0f}   "
                f"p50 <= {P50_TARGET_MS[kls]} {ok(w50 <= P50_TARGET_MS[kls])}, "
                f"p99 <= {P99_TARGET_MS} {ok(w99 <= P99_TARGET_MS)}"
            )
    print()

    if not args.skip_networkx:
        print(
            "2. networkx astar_path on the explicit graph (graph build excluded) vs kickplan on the"
        )
        print("   same scenarios; ratio = networkx median / kickplan median (wall, and plan_ms)")
        print(
            f"{'kicks':<9}{'heuristic':<11}{'n':>5}{'networkx p50':>14}{'kickplan wall':>15}"
            f"{'plan_ms':>9}{'ratio wall':>12}{'ratio plan_ms':>15}{'same cost':>11}"
        )
        for kls in KICK_SETS:
            for heur in ("paper", "admissible", "zero"):
                sub = scen[: args.nx_zero if heur == "zero" else args.nx]
                r = time_networkx(kls, heur, sub)
                mine = results.get((kls, heur)) or time_kickplan(kls, heur, sub, warmup=3)
                k50 = statistics.median(mine["wall_ms"][: len(sub)])
                p50 = statistics.median(mine["plan_ms"][: len(sub)])
                n50 = statistics.median(r["wall_ms"])
                same = sum(abs(a - b) <= 1e-9 for a, b in zip(r["cost"], mine["cost"]))
                name = "{" + ", ".join(f"{k:g}" for k in kls) + "}"
                print(
                    f"{name:<9}{heur:<11}{len(sub):5d}{n50:12.2f}ms{k50:13.3f}ms{p50:9.3f}"
                    f"{n50 / k50:11.0f}x{n50 / p50:14.0f}x{same:>7}/{len(sub)}"
                    f"   >= {RATIO_TARGET:.0f}x (wall) {ok(n50 / k50 >= RATIO_TARGET)}"
                )
        print()

    print_team(len(scen), args.seed, args.walk_model)

    if not args.skip_cli:
        inner, outer = time_first_plan()
        print("3. First plan in a new process, numba cache warm (5 runs, median)")
        print(
            f"   import + first plan in the process: {statistics.median(inner):.3f} s; "
            f"whole `python -c` subprocess: {statistics.median(outer):.3f} s   "
            f"target <= {FIRST_PLAN_TARGET_S} s "
            f"{ok(statistics.median(outer) <= FIRST_PLAN_TARGET_S)}"
        )
        print()
        t = time_cli_batch(scen)
        n = len(scen)
        print(f"4. `kickplan plan --batch FILE --json` on {n} scenarios ({{4}}, paper), best of 5")
        print(
            f"   batch subprocess: {t['batch']:.3f} s; API calls in process: {t['api']:.3f} s; "
            f'`python -c "import kickplan.cli.main"`: {t["start"]:.3f} s'
        )
        print(
            f"   API + start = {t['api'] + t['start']:.3f} s; batch / (API + start) = "
            f"{t['batch'] / (t['api'] + t['start']):.2f}"
        )
        per_line = (t["batch"] - t["batch_1"]) / max(n - 1, 1) * 1e3
        print(
            f"   a 1-line batch takes {t['batch_1']:.3f} s "
            "(start + numba cache load + one plan), so "
            f"each further line costs {per_line:.3f} ms (API alone: {t['api'] / n * 1e3:.3f} ms)"
        )


if __name__ == "__main__":
    main()
