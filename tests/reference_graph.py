"""An independent, explicit version of the planner's graph, built with networkx from SPEC §2–3.

Nothing here imports the planner: rings, snapping, goal edges and Alg. 1 costs are
written again from the SPEC text so that the tests compare two implementations.

Graph (SPEC §2–3):

* nodes: ``START`` (the ball's cell before any kick), ``GOAL``, and ``(cell, flag)``
  encoded as integers: ``c`` for (cell c, reached by a later kick) and
  ``n_cells + c`` for (cell c, reached by the first kick), with c = i·ny + j;
* ordinary edges between cell centres whose target lies in the field, goal edges
  to ``GOAL`` whose segment crosses x = half_length at |y| <= goal_half_y + 1e-9;
* weights: the first kick (edges leaving ``START``) costs
  approach + travel·(intersect_factor if the travelled part comes within the
  opponent radius of an opponent), later kicks travel; a goal edge travels only
  up to the crossing.

Building the whole graph of the default field in Python is slow (a million edges
per layer), so :class:`LaterLayer` holds the scenario-independent part (the
"reached by a later kick" layer and the goal) per kick-length set and ball model,
with its all-to-goal Dijkstra distances; :func:`optimal_cost` adds a scenario's
start and first-kick states and runs Dijkstra on that. :func:`full_graph` builds
the entire explicit graph for one scenario (used on small fields and to check
that the two agree).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cache, lru_cache

import networkx as nx
import numpy as np

START = "start"
GOAL = "goal"
GOAL_EPS = 1e-9


@dataclass(frozen=True)
class Geometry:
    """Field and grid: half sizes [m], cell [m], goal segment half-width [m]."""

    half_length: float = 4.5
    half_width: float = 3.0
    goal_half_width: float = 1.3
    post_clearance: float = 0.10
    cell: float = 0.1

    @property
    def nx(self) -> int:
        return int(round(2 * self.half_length / self.cell))

    @property
    def ny(self) -> int:
        return int(round(2 * self.half_width / self.cell))

    @property
    def n_cells(self) -> int:
        return self.nx * self.ny

    @property
    def goal_half_y(self) -> float:
        return self.goal_half_width - self.post_clearance

    def snap(self, x: float, y: float) -> tuple[int, int]:
        """SPEC §2 float64 formula."""
        i = min(max(math.floor((x + self.half_length) / self.cell), 0), self.nx - 1)
        j = min(max(math.floor((y + self.half_width) / self.cell), 0), self.ny - 1)
        return i, j

    def centre(self, i, j):
        """Cell centre [m] (arrays welcome)."""
        return (-self.half_length + self.cell * (i + 0.5), -self.half_width + self.cell * (j + 0.5))


#: How :meth:`Model.travel` evaluates the SPEC deceleration formula. "exact" writes
#: v0² - 2as as 2a(ℓ - s) (equal by definition of v0), which is exact at s = ℓ; "literal"
#: evaluates v0*v0 - 2*a*s with v0 = sqrt(2aℓ) already rounded, which is off by up to
#: ~4e-8 s at s = ℓ, as kickplan did when these tests were written (the xfail BUG tests in
#: test_ballmodel.py). conftest.py picks the form the planner uses, so that the graph
#: comparisons stay at 1e-9 before and after that fix; test_ballmodel.py checks exactness.
DECEL_FORM = "exact"


@dataclass(frozen=True)
class Model:
    """Ball model: ``constant`` at ``ball_speed`` or ``deceleration`` at ``deceleration``."""

    kind: str = "constant"
    ball_speed: float = 1.0
    deceleration: float = 0.5

    def travel(self, ell, s):
        """Time [s] to cover s [m] of an edge of length ell [m] (arrays welcome)."""
        ell = np.asarray(ell, dtype=np.float64)
        s = np.asarray(s, dtype=np.float64)
        if self.kind == "constant":
            return s / self.ball_speed
        a = self.deceleration
        v0 = np.sqrt(2.0 * a * ell)
        if DECEL_FORM == "literal":
            return (v0 - np.sqrt(np.maximum(v0 * v0 - 2.0 * a * s, 0.0))) / a
        return (v0 - np.sqrt(np.maximum(2.0 * a * (ell - s), 0.0))) / a

    def heuristic_speed(self, longest_edge: float) -> float:
        if self.kind == "constant":
            return self.ball_speed
        return math.sqrt(2.0 * self.deceleration * longest_edge)


@cache
def ring(kick_length: float, cell: float = 0.1) -> tuple[tuple[int, int], ...]:
    """SPEC §2: (R - 0.5)² <= di² + dj² < (R + 0.5)², R = round(L / cell, 6)."""
    r = round(kick_length / cell, 6)
    reach = int(math.ceil(r + 0.5)) + 1
    d = np.arange(-reach, reach + 1)
    di, dj = np.meshgrid(d, d, indexing="ij")
    d2 = di * di + dj * dj
    mask = ((r - 0.5) ** 2 <= d2) & (d2 < (r + 0.5) ** 2)
    return tuple(sorted(zip(di[mask].tolist(), dj[mask].tolist())))


def union_ring(kick_lengths, cell: float = 0.1) -> np.ndarray:
    """The union of the rings as an (n, 2) int array (each offset once)."""
    offs = set()
    for kl in kick_lengths:
        offs.update(ring(float(kl), cell))
    return np.array(sorted(offs), dtype=np.int64).reshape(-1, 2)


def segment_point_distance(ax, ay, bx, by, px, py):
    """Distance from points p to segments a–b (numpy broadcasting)."""
    vx, vy = bx - ax, by - ay
    wx, wy = px - ax, py - ay
    vv = vx * vx + vy * vy
    with np.errstate(invalid="ignore", divide="ignore"):
        t = np.where(vv > 0, (wx * vx + wy * vy) / np.where(vv > 0, vv, 1.0), 0.0)
    t = np.clip(t, 0.0, 1.0)
    return np.hypot(wx - t * vx, wy - t * vy)


def edges_from(geo: Geometry, offs: np.ndarray, ci: np.ndarray, cj: np.ndarray):
    """All edges leaving cells (ci, cj) through offsets ``offs``.

    Returns a dict of flat arrays: source cell (i, j), target (i, j), segment end
    points, ℓ, travelled s, the travelled end point and ``goal`` (bool). Offsets to
    cells outside the field that are not goal edges are dropped.
    """
    ci = np.asarray(ci, dtype=np.int64).reshape(-1, 1)
    cj = np.asarray(cj, dtype=np.int64).reshape(-1, 1)
    ti = ci + offs[None, :, 0]
    tj = cj + offs[None, :, 1]
    si = np.broadcast_to(ci, ti.shape)
    sj = np.broadcast_to(cj, tj.shape)
    x0, y0 = geo.centre(si, sj)
    x1, y1 = geo.centre(ti, tj)
    # ℓ = cell·|offset|. (Evaluated as cell·sqrt(di² + dj²): the SPEC deceleration formula is
    # ill-conditioned at s = ℓ, so a 1-ulp change of ℓ moves t by ~1e-8 s; see
    # test_ballmodel.py for that bug, which these reference costs deliberately leave aside.)
    ell = np.broadcast_to(geo.cell * np.sqrt(offs[:, 0] ** 2 + offs[:, 1] ** 2)[None, :], ti.shape)
    inside = (ti >= 0) & (ti < geo.nx) & (tj >= 0) & (tj < geo.ny)
    with np.errstate(invalid="ignore", divide="ignore"):
        t = (geo.half_length - x0) / (x1 - x0)
    yc = y0 + t * (y1 - y0)
    goal = (~inside) & (x1 > geo.half_length) & (np.abs(yc) <= geo.goal_half_y + GOAL_EPS)
    keep = inside | goal
    xc = np.where(goal, geo.half_length, x1)
    yc = np.where(goal, yc, y1)
    s = np.where(goal, np.hypot(xc - x0, yc - y0), ell)
    out = {
        "si": si[keep],
        "sj": sj[keep],
        "ti": ti[keep],
        "tj": tj[keep],
        "x0": x0[keep],
        "y0": y0[keep],
        "x1": x1[keep],
        "y1": y1[keep],
        "ex": xc[keep],
        "ey": yc[keep],
        "ell": ell[keep],
        "s": s[keep],
        "goal": goal[keep],
    }
    return out


def _later_edges(geo: Geometry, offs: np.ndarray, model: Model, cells: np.ndarray):
    """Later kicks from ``cells``: (src_cell, dst_cell, weight) arrays, dst -1 for GOAL."""
    ci, cj = np.divmod(cells, geo.ny)
    e = edges_from(geo, offs, ci, cj)
    w = model.travel(e["ell"], e["s"])
    src = e["si"] * geo.ny + e["sj"]
    dst = np.where(e["goal"], -1, e["ti"] * geo.ny + e["tj"])
    return src, dst, w


def _add_layer_edges(
    g: nx.DiGraph, src: np.ndarray, dst: np.ndarray, w: np.ndarray, base: int
) -> None:
    """Add later-kick edges from nodes ``base + src``: to flag-0 node dst, or to GOAL (the
    cheapest of a source's goal edges: only those can be parallel)."""
    plain = dst >= 0
    g.add_weighted_edges_from(
        zip((src[plain] + base).tolist(), dst[plain].tolist(), w[plain].tolist())
    )
    gs, gw = src[~plain], w[~plain]
    if gs.size:
        uniq, inv = np.unique(gs, return_inverse=True)
        best = np.full(uniq.size, np.inf)
        np.minimum.at(best, inv, gw)
        g.add_weighted_edges_from(((int(u) + base, GOAL, float(c)) for u, c in zip(uniq, best)))


def layer_graph(geo: Geometry, offs: np.ndarray, model: Model) -> nx.DiGraph:
    """The flag-0 states (cell, reached by a later kick) of every cell, and GOAL."""
    g = nx.DiGraph()
    g.add_node(GOAL)
    g.add_nodes_from(range(geo.n_cells))
    src, dst, w = _later_edges(geo, offs, model, np.arange(geo.n_cells))
    _add_layer_edges(g, src, dst, w, 0)
    return g


@dataclass
class LaterLayer:
    """All-to-GOAL distances of the flag-0 layer (its graph kept only for small fields)."""

    geo: Geometry
    kick_lengths: tuple[float, ...]
    model: Model
    offs: np.ndarray = field(init=False)
    graph: nx.DiGraph | None = field(init=False)
    to_goal: dict = field(init=False)

    def __post_init__(self) -> None:
        self.offs = union_ring(self.kick_lengths, self.geo.cell)
        g = layer_graph(self.geo, self.offs, self.model)
        # Distances to GOAL from every flag-0 state: Dijkstra on the reversed graph.
        self.to_goal = nx.single_source_dijkstra_path_length(g.reverse(copy=False), GOAL)
        self.graph = g if g.number_of_edges() < 300_000 else None  # memory: ~1 GB per big layer

    def full_layer(self) -> nx.DiGraph:
        return (
            self.graph if self.graph is not None else layer_graph(self.geo, self.offs, self.model)
        )


@lru_cache(maxsize=64)
def later_layer(geo: Geometry, kick_lengths: tuple[float, ...], model: Model) -> LaterLayer:
    return LaterLayer(geo, tuple(sorted(set(kick_lengths))), model)


@dataclass(frozen=True)
class Problem:
    """A scenario in plain numbers (SPEC §4 names)."""

    ball: tuple[float, float]
    teammates: tuple[tuple[float, float], ...]
    opponents: tuple[tuple[float, float], ...]
    kick_lengths: tuple[float, ...]
    robot_speed: float = 0.25
    opponent_radius: float = 0.20
    intersect_factor: float = 2.0
    model: Model = Model()
    geo: Geometry = Geometry()

    @property
    def start_cell(self) -> tuple[int, int]:
        return self.geo.snap(*self.ball)

    def approach0(self) -> float:
        sx, sy = self.geo.centre(*self.start_cell)
        return min(math.hypot(px - sx, py - sy) for px, py in self.teammates) / self.robot_speed

    def first_kick_edges(self, offs: np.ndarray):
        """(dst_node, weight, edge dict) of the first kick; dst GOAL or a flag-1 node."""
        geo = self.geo
        si, sj = self.start_cell
        e = edges_from(geo, offs, np.array([si]), np.array([sj]))
        hits = self.intersects(e["x0"], e["y0"], e["ex"], e["ey"])
        w = self.model.travel(e["ell"], e["s"]) * np.where(hits, self.intersect_factor, 1.0)
        w = w + self.approach0()
        dst = [
            GOAL if g else geo.n_cells + int(a) * geo.ny + int(b)
            for g, a, b in zip(e["goal"].tolist(), e["ti"].tolist(), e["tj"].tolist())
        ]
        return dst, w.tolist(), e

    def intersects(self, x0, y0, x1, y1):
        hit = np.zeros(np.shape(x0), dtype=bool)
        for ox, oy in self.opponents:
            hit |= segment_point_distance(x0, y0, x1, y1, ox, oy) <= self.opponent_radius
        return hit


def _first_layer_graph(p: Problem, offs: np.ndarray) -> nx.DiGraph:
    """START, the flag-1 states it reaches, and their out-edges (to flag-0 states or GOAL)."""
    geo = p.geo
    g = nx.DiGraph()
    g.add_node(START)
    g.add_node(GOAL)
    dst, w, _ = p.first_kick_edges(offs)
    best_goal = min((c for d, c in zip(dst, w) if d == GOAL), default=None)
    g.add_weighted_edges_from((START, d, c) for d, c in zip(dst, w) if d != GOAL)
    if best_goal is not None:
        g.add_edge(START, GOAL, weight=best_goal)
    flag1 = np.array(sorted(d - geo.n_cells for d in dst if d != GOAL), dtype=np.int64)
    if flag1.size:
        src, dst2, w2 = _later_edges(geo, offs, p.model, flag1)
        _add_layer_edges(g, src, dst2, w2, geo.n_cells)
    return g


def optimal_cost(p: Problem) -> float:
    """Dijkstra from START to GOAL; the later-kick layer enters by its exact distances to GOAL.

    The flag-0 states are a scenario-independent sub-graph whose only exit is GOAL,
    so a shortest path that enters it at state u continues with ``to_goal[u]``.
    The scenario-specific part (START and the flag-1 states) is explicit.
    """
    layer = later_layer(p.geo, p.kick_lengths, p.model)
    g = _first_layer_graph(p, layer.offs)
    for u in [n for n in g.nodes if isinstance(n, int) and n < p.geo.n_cells]:
        if u in layer.to_goal:
            g.add_edge(u, GOAL, weight=layer.to_goal[u])
    try:
        return nx.dijkstra_path_length(g, START, GOAL)
    except nx.NetworkXNoPath:
        return math.inf


def full_graph(p: Problem) -> nx.DiGraph:
    """The whole explicit graph of one scenario (all flag-0 states, START, flag-1, GOAL)."""
    layer = later_layer(p.geo, p.kick_lengths, p.model)
    g = nx.DiGraph(layer.full_layer())
    first = _first_layer_graph(p, layer.offs)
    g.add_nodes_from(first.nodes)
    g.add_edges_from(first.edges(data=True))
    return g


def full_optimal_cost(p: Problem) -> float:
    try:
        return nx.dijkstra_path_length(full_graph(p), START, GOAL)
    except nx.NetworkXNoPath:
        return math.inf


def heuristic(p: Problem, kind: str):
    """h(node) of SPEC §3 for networkx's astar_path (``paper``, ``admissible`` or ``zero``)."""
    geo = p.geo
    offs = union_ring(p.kick_lengths, geo.cell)
    v = p.model.heuristic_speed(float(geo.cell * np.hypot(offs[:, 0], offs[:, 1]).max()))

    def goal_distance(x: float, y: float) -> float:
        dx = max(geo.half_length - x, 0.0)
        dy = max(abs(y) - geo.goal_half_y, 0.0)
        return math.hypot(dx, dy)

    def h(node, _target=None) -> float:
        if kind == "zero" or node == GOAL:
            return 0.0
        if node == START:
            x, y = geo.centre(*p.start_cell)
            return goal_distance(x, y) / v
        first = node >= geo.n_cells
        i, j = divmod(node - geo.n_cells if first else node, geo.ny)
        x, y = geo.centre(i, j)
        out = goal_distance(x, y) / v
        if kind == "paper" and first:
            out += min(math.hypot(px - x, py - y) for px, py in p.teammates) / p.robot_speed
        return out

    return h


def travel_exact(model: Model, ell: float, s: float) -> float:
    """Travel time without cancellation: v0² - 2as written as 2a(ℓ - s) (v0² = 2aℓ by
    definition), so t = (sqrt(2aℓ) - sqrt(2a(ℓ - s))) / a is exact at s = ℓ too."""
    if model.kind == "constant":
        return s / model.ball_speed
    a = model.deceleration
    return (math.sqrt(2.0 * a * ell) - math.sqrt(max(2.0 * a * (ell - s), 0.0))) / a


# --------------------------------------------------------------------------------------
# Scenarios as SPEC §4 dicts, and their conversion to a Problem.


def problem_from_dict(d: dict, geo: Geometry | None = None) -> Problem:
    """A SPEC §4 scenario dict as a :class:`Problem` (SPEC defaults for absent params)."""
    prm = d.get("params") or {}
    base = geo or Geometry()
    geo = Geometry(
        base.half_length,
        base.half_width,
        base.goal_half_width,
        float(prm.get("post_clearance", 0.10)),
        base.cell,
    )
    kind = prm.get("ball_model", "constant")
    model = Model(kind, float(prm.get("ball_speed", 1.0)), float(prm.get("deceleration", 0.5)))
    return Problem(
        ball=tuple(map(float, d["ball"])),
        teammates=tuple(tuple(map(float, p)) for p in d["teammates"]),
        opponents=tuple(tuple(map(float, p)) for p in d["opponents"]),
        kick_lengths=tuple(sorted(set(float(k) for k in d["kick_lengths"]))),
        robot_speed=float(prm.get("robot_speed", 0.25)),
        opponent_radius=float(prm.get("opponent_radius", 0.20)),
        intersect_factor=float(prm.get("intersect_factor", 2.0)),
        model=model,
        geo=geo,
    )


def random_scenario(
    rng: np.random.Generator, kick_lengths, params: dict | None = None, geo: Geometry | None = None
) -> dict:
    """A random scenario dict: the ball anywhere (up to one cell outside), one robot
    0.2 m from it, 0–2 more robots on the field or its border, 0–5 opponents (often one
    on the ball's way to the goal), random cost parameters unless ``params`` fixes them."""
    geo = geo or Geometry()
    hl, hw, c = geo.half_length, geo.half_width, geo.cell
    ball = [
        float(rng.uniform(-hl - 0.9 * c, hl + 0.9 * c)),
        float(rng.uniform(-hw - 0.9 * c, hw + 0.9 * c)),
    ]
    a = rng.uniform(-math.pi, math.pi)
    mates = [[ball[0] + 0.2 * math.cos(a), ball[1] + 0.2 * math.sin(a)]]
    for _ in range(int(rng.integers(0, 3))):
        mates.append(
            [float(rng.uniform(-hl - 0.5, hl + 0.5)), float(rng.uniform(-hw - 0.5, hw + 0.5))]
        )
    opps = [
        [float(rng.uniform(-hl, hl)), float(rng.uniform(-hw, hw))]
        for _ in range(int(rng.integers(0, 5)))
    ]
    if rng.random() < 0.6:  # an opponent on the straight line to the goal centre
        t = rng.uniform(0.05, 0.6)
        opps.append([ball[0] + t * (hl - ball[0]), ball[1] * (1 - t) + float(rng.normal(0, 0.1))])
    rng.shuffle(mates)
    prm = {
        "robot_speed": float(rng.uniform(0.1, 0.5)),
        "opponent_radius": float(rng.choice([0.0, rng.uniform(0.05, 0.4)])),
        "intersect_factor": float(rng.uniform(0.5, 3.0)),
    }
    prm.update(params or {})
    return {
        "ball": ball,
        "teammates": [[float(x), float(y)] for x, y in mates],
        "opponents": opps,
        "kick_lengths": [float(k) for k in kick_lengths],
        "params": prm,
    }


# --------------------------------------------------------------------------------------
# A SPEC checker for plans in their JSON form (Plan.to_dict() or `kickplan plan --json`).


def check_plan(plan: dict, p: Problem, time_tol: float = 1e-9) -> None:
    """Assert that ``plan`` is a valid path of ``p``'s graph with exact SPEC costs."""
    geo = p.geo
    assert plan["status"] == "ok", plan
    kicks = plan["kicks"]
    assert kicks, "an ok plan has at least one kick"
    sx, sy = geo.centre(*p.start_cell)
    assert kicks[0]["from"] == [sx, sy] or np.allclose(
        kicks[0]["from"], [sx, sy], atol=1e-12, rtol=0
    )
    total = 0.0
    for n, k in enumerate(kicks):
        x0, y0 = k["from"]
        x1, y1 = k["to"]
        if n + 1 < len(kicks):
            assert np.allclose(k["to"], kicks[n + 1]["from"], atol=1e-12, rtol=0), (
                "kicks must chain"
            )
        di, dj = (x1 - x0) / geo.cell, (y1 - y0) / geo.cell
        odi, odj = round(di), round(dj)
        assert abs(di - odi) < 1e-6 and abs(dj - odj) < 1e-6, "kicks join cell centres"
        kl = k.get("kick_length")
        rings = [kl] if kl is not None else list(p.kick_lengths)
        assert kl is None or kl in p.kick_lengths
        assert any((odi, odj) in ring(L, geo.cell) for L in rings), (
            f"({odi}, {odj}) not in ring {rings}"
        )
        # Source cells are field cells (their centre snaps back to themselves).
        i0, j0 = geo.snap(x0, y0)
        assert np.allclose(geo.centre(i0, j0), (x0, y0), atol=1e-12, rtol=0)
        ell = math.hypot(x1 - x0, y1 - y0)
        assert abs(k["length"] - ell) < 1e-9
        assert abs(k["length"] - geo.cell * math.hypot(odi, odj)) < 1e-12
        ti, tj = i0 + odi, j0 + odj
        inside = 0 <= ti < geo.nx and 0 <= tj < geo.ny
        assert k["first"] == (n == 0)
        last = n == len(kicks) - 1
        assert k["goal"] == last, "only the last kick is a goal edge, and the last one is"
        if k["goal"]:
            assert not inside and x1 > geo.half_length
            t = (geo.half_length - x0) / (x1 - x0)
            yc = y0 + t * (y1 - y0)
            assert abs(yc) <= geo.goal_half_y + GOAL_EPS, f"crosses the goal line at y={yc}"
            ex, ey = geo.half_length, yc
        else:
            assert inside, "an ordinary kick ends in the field"
            ex, ey = x1, y1
        # SPEC: s = ℓ for an ordinary edge, the distance to the crossing for a goal edge.
        ell = k["length"]
        s = math.hypot(ex - x0, ey - y0) if k["goal"] else ell
        hit = bool(p.intersects(np.array(x0), np.array(y0), np.array(ex), np.array(ey)))
        expected = float(p.model.travel(ell, s))
        if n == 0:
            assert k["intersects"] == hit
            if hit:
                expected *= p.intersect_factor
            expected += p.approach0()
        assert abs(k["time"] - expected) <= time_tol, (n, k["time"], expected)
        total += k["time"]
    assert abs(plan["cost"] - total) <= 1e-9


DECEL = {"ball_model": "deceleration", "deceleration": 0.5}

#: (kick lengths, fixed params, number of random scenarios) on the default field. The fixed
#: params are those that shape the scenario-independent layer (cached per combination).
DEFAULT_FIELD_CASES = (
    ((4.0,), {}, 12),
    ((4.0,), DECEL, 8),
    ((2.0,), {}, 8),
    ((2.0, 4.0), {}, 10),
    ((2.0, 4.0), DECEL, 6),
    ((1.55,), {}, 6),  # R = 15.5: a half-integer ring
    ((1.55,), DECEL, 4),
)


def default_field_scenarios() -> list[tuple[str, dict]]:
    """The tests' fixed list of random default-field scenarios, as (id, scenario dict)."""
    out = []
    for kls, fixed, count in DEFAULT_FIELD_CASES:
        for seed in range(count):
            rng = np.random.default_rng([len(out), 2020])
            d = random_scenario(rng, kls, fixed)
            model = fixed.get("ball_model", "constant")
            out.append((f"{'+'.join(map(str, kls))}-{model}-{seed}", d))
    return out


# --------------------------------------------------------------------------------------
# Invalid scenarios (SPEC §2 "valid positions", §4): (id, change to the SPEC example,
# accepted names of the bad field). A change maps keys to new values; None deletes a key.

INF = float("inf")
NAN = float("nan")

BAD_SCENARIOS = [
    ("missing-ball", {"ball": None}, ("ball",)),
    ("missing-teammates", {"teammates": None}, ("teammates",)),
    ("missing-opponents", {"opponents": None}, ("opponents",)),
    ("missing-kick-lengths", {"kick_lengths": None}, ("kick_lengths",)),
    (
        "misspelt-opponents",
        {"opponents": None, "oponents": [[0.5, 0.0]]},
        ("opponents", "oponents"),
    ),
    (
        "misspelt-kick-lengths",
        {"kick_lengths": None, "kick_length": [4.0]},
        ("kick_lengths", "kick_length"),
    ),
    ("unknown-key", {"balls": [0.0, 0.0]}, ("balls",)),
    ("misspelt-param", {"params": {"ball_sped": 1.0}}, ("params.ball_sped",)),
    ("nan-ball", {"ball": [NAN, 0.2]}, ("ball",)),
    ("inf-teammate", {"teammates": [[-3.2, 0.2], [INF, 1.5]]}, ("teammates[1]",)),
    ("minus-inf-opponent", {"opponents": [[0.5, 0.0], [1.0, 1.0], [2.0, -INF]]}, ("opponents[2]",)),
    ("nan-kick-length", {"kick_lengths": [NAN]}, ("kick_lengths[0]",)),
    ("ball-beyond-goal-line", {"ball": [4.75, 0.0]}, ("ball",)),
    ("ball-beyond-touch-line", {"ball": [0.0, -3.2]}, ("ball",)),
    ("ball-behind-own-line", {"ball": [-4.65, 1.0]}, ("ball",)),
    ("ball-not-a-pair", {"ball": [1.0]}, ("ball",)),
    ("ball-not-numbers", {"ball": ["a", "b"]}, ("ball",)),
    ("teammate-beyond-border", {"teammates": [[5.6, 0.0]]}, ("teammates[0]",)),
    ("opponent-beyond-border", {"opponents": [[0.5, 0.0], [0.0, 4.05]]}, ("opponents[1]",)),
    ("no-teammates", {"teammates": []}, ("teammates",)),
    ("kick-too-short", {"kick_lengths": [0.1]}, ("kick_lengths[0]",)),
    ("kick-too-long", {"kick_lengths": [4.0, 9.5]}, ("kick_lengths[1]",)),
    ("kick-negative", {"kick_lengths": [-4.0]}, ("kick_lengths[0]",)),
    ("no-kick-lengths", {"kick_lengths": []}, ("kick_lengths",)),
    ("negative-ball-speed", {"params": {"ball_speed": -1.0}}, ("params.ball_speed",)),
    ("zero-ball-speed", {"params": {"ball_speed": 0.0}}, ("params.ball_speed",)),
    ("negative-robot-speed", {"params": {"robot_speed": -0.25}}, ("params.robot_speed",)),
    (
        "negative-opponent-radius",
        {"params": {"opponent_radius": -0.2}},
        ("params.opponent_radius",),
    ),
    (
        "negative-intersect-factor",
        {"params": {"intersect_factor": -1.0}},
        ("params.intersect_factor",),
    ),
    ("negative-post-clearance", {"params": {"post_clearance": -0.1}}, ("params.post_clearance",)),
    (
        "negative-deceleration",
        {"params": {"ball_model": "deceleration", "deceleration": -0.5}},
        ("params.deceleration",),
    ),
    ("unknown-ball-model", {"params": {"ball_model": "drag"}}, ("params.ball_model",)),
    ("string-speed", {"params": {"ball_speed": "fast"}}, ("params.ball_speed",)),
    ("headings-count", {"teammate_headings": [0.0]}, ("teammate_headings",)),
    ("goalkeeper-index", {"opponent_goalkeeper": 7}, ("opponent_goalkeeper",)),
]


def bad_scenario(change: dict, base: dict) -> dict:
    """``base`` with ``change`` applied (a value None deletes the key)."""
    import copy

    d = copy.deepcopy(base)
    for key, value in change.items():
        if value is None:
            d.pop(key, None)
        else:
            d[key] = copy.deepcopy(value)
    return d
