"""An independent reference for the team planner: a plain-Python time-dependent Dijkstra.

Nothing here imports kickplan: the explicit graph comes from reference_graph.py
(rings, snapping, goal edges and ball travel written again from SPEC §2–3), and
the team rules are written again from the team planner's documented model:

* every robot walks straight from where it stands at the robot speed and has the
  ball within ``reach``; the keeper only moves along its line x = its x, within
  the goal mouth;
* the label of a cell is (lost receptions, zones, kick time), compared
  lexicographically; a kick from a cell kicked at t reaches its target at
  t + travel and the target is kicked at max(that, our first receiver's time);
* a reception is lost when an opponent's time to the target is strictly smaller
  than our first receiver's (by more than 1e-12 s); zones are counted on the
  ball's travelled segment against every opponent where it stands for the first
  kick (that segment shifted to start at the ball itself, where the game kicks
  from), and against the field opponents plus the keeper at (its x, the kicking
  cell's y clamped to the mouth) for later kicks;
* a lateral kick (length, angle α between the kicker's heading and the ball) is
  made when the ball is there and one of ours stands at a stance: ``reach`` from
  the kicking cell's centre, on the side away from the kick turned by 90° − α
  either way (the ball beside its foot); it leaves at max(label, that walk);
* with a walk model's set-up terms (overhead, s/rad, detour, walk; any > 0), a
  straight kick is made by the cell's first receiver (the start's: ours nearest
  the ball cell) once it has walked there and set up: overhead + s/rad · turn +
  detour if turn > 90° + walk unless it started within 0.45 m of the ball and
  30° of the kick, the turn being the angle between its way from where it stood
  to the cell centre and the kick's direction (0 from closer than 1 mm); a
  lateral kick by whoever of ours has the least stance walk + set-up, its
  heading the kick's turned by α away from the stance's side. The kick leaves at
  max(label, done). At every cell but the start an opponent strictly first
  before done (and not already first before our receiver) steals the ball: one
  more lost reception, charged on the kick that leaves the cell.

The whole graph is built as Python adjacency lists (one entry per edge), and the
search is heapq Dijkstra over it: no heuristic, no lazy edges, no numba.
"""

from __future__ import annotations

import heapq
import math
from dataclasses import dataclass

import numpy as np
import reference_graph as ref

START = "start"
GOAL = "goal"


@dataclass(frozen=True)
class TeamProblem:
    ball: tuple[float, float]
    teammates: tuple[tuple[float, float], ...]
    opponents: tuple[tuple[float, float], ...]
    keeper: int | None
    kick_lengths: tuple[float, ...]
    lateral_kicks: tuple[tuple[float, float], ...] = ()  # (length [m], ball offset [deg])
    robot_speed: float = 0.25
    opponent_radius: float = 0.20
    reach: float = 0.20
    model: ref.Model = ref.Model()
    geo: ref.Geometry = ref.Geometry()
    # The walk model's set-up terms [s], [s/rad], [s], [s]; all 0: the straight line.
    setup_overhead: float = 0.0
    setup_per_rad: float = 0.0
    setup_detour: float = 0.0
    setup_walk: float = 0.0

    @property
    def has_setup(self) -> bool:
        return (
            self.setup_overhead > 0
            or self.setup_per_rad > 0
            or self.setup_detour > 0
            or self.setup_walk > 0
        )


def _walk_time(p: TeamProblem, rx: float, ry: float, x: float, y: float) -> float:
    return max(math.hypot(rx - x, ry - y) - p.reach, 0.0) / p.robot_speed


def _keeper_time(p: TeamProblem, kx: float, ky: float, x: float, y: float) -> float:
    dx = abs(x - kx)
    if dx > p.reach:
        return math.inf
    half = math.sqrt(max(p.reach**2 - dx**2, 0.0))
    lo = max(y - half, -p.geo.goal_half_width)
    hi = min(y + half, p.geo.goal_half_width)
    if lo > hi:
        return math.inf
    return max(lo - ky, ky - hi, 0.0) / p.robot_speed


def receiver_time(p: TeamProblem, x: float, y: float) -> tuple[float, bool]:
    """Our first receiver's time to (x, y) [s] and whether an opponent is strictly first."""
    ours, _, theirs = _race(p, x, y)
    return ours, theirs < ours - 1e-12


def _race(p: TeamProblem, x: float, y: float) -> tuple[float, int, float]:
    """Our first receiver's time to (x, y) [s], its index (first on a tie), the first
    opponent's time [s]."""
    times = [_walk_time(p, mx, my, x, y) for mx, my in p.teammates]
    who = times.index(min(times))
    theirs = math.inf
    for k, (ox, oy) in enumerate(p.opponents):
        t = _keeper_time(p, ox, oy, x, y) if k == p.keeper else _walk_time(p, ox, oy, x, y)
        theirs = min(theirs, t)
    return times[who], who, theirs


def _setup(p: TeamProblem, robot: tuple[float, float], x: float, y: float, heading: float):
    """The set-up [s] of a robot that started at ``robot`` kicking from (x, y) facing
    ``heading`` [rad]."""
    d = math.hypot(x - robot[0], y - robot[1])
    turn = 0.0
    if d >= 1e-3:
        way = math.atan2(y - robot[1], x - robot[0])
        turn = abs((heading - way + math.pi) % (2 * math.pi) - math.pi)
    t = p.setup_overhead + p.setup_per_rad * turn
    if turn > math.pi / 2:
        t += p.setup_detour
    if d > 0.45 or turn > math.pi / 6:
        t += p.setup_walk
    return t


def _zones(p: TeamProblem, e: dict, first: bool) -> np.ndarray:
    """Zones each edge of ``e`` enters (its travelled segment within the radius, <=)."""
    if first:
        centres = [(ox, oy) for ox, oy in p.opponents]
    else:
        centres = [q for k, q in enumerate(p.opponents) if k != p.keeper]
    count = np.zeros(len(e["ell"]), dtype=np.int64)
    x0, y0, ex, ey = e["x0"], e["y0"], e["ex"], e["ey"]
    if first:  # the first kick leaves from the ball itself, not from its cell centre
        sx, sy = p.geo.centre(*p.geo.snap(*p.ball))
        dx, dy = p.ball[0] - sx, p.ball[1] - sy
        x0, y0, ex, ey = x0 + dx, y0 + dy, ex + dx, ey + dy
    for ox, oy in centres:
        d = ref.segment_point_distance(x0, y0, ex, ey, ox, oy)
        count += d <= p.opponent_radius
    if p.keeper is not None and not first:
        ghw = p.geo.goal_half_width
        kx = p.opponents[p.keeper][0]
        ky = np.clip(e["y0"], -ghw, ghw)  # the keeper tracks the kicking cell's y
        d = ref.segment_point_distance(x0, y0, ex, ey, kx, ky)
        count += d <= p.opponent_radius
    return count


def _stance_ready(p: TeamProblem, e: dict, offset_deg: float) -> np.ndarray:
    """Per edge: our first robot's walk to either stance of a lateral kick along it [s]."""
    theta = np.arctan2(e["y1"] - e["y0"], e["x1"] - e["x0"])
    best = np.full(len(e["ell"]), math.inf)
    for sign in (1.0, -1.0):
        side = theta + sign * math.radians(90.0 - offset_deg)
        sx = e["x0"] - p.reach * np.cos(side)
        sy = e["y0"] - p.reach * np.sin(side)
        for mx, my in p.teammates:
            best = np.minimum(best, np.hypot(sx - mx, sy - my) / p.robot_speed)
    return best


def _done_times(p: TeamProblem, e: dict, offset_deg, ready: float, who: int) -> list[float]:
    """Per edge, with set-up terms: when our kicker is done setting up [s]. A straight
    kick (``offset_deg`` None): robot ``who``, ready at ``ready``; a lateral one: the
    best of ours over both stances."""
    out = []
    for k in range(len(e["ell"])):
        x0, y0 = float(e["x0"][k]), float(e["y0"][k])
        theta = math.atan2(float(e["y1"][k]) - y0, float(e["x1"][k]) - x0)
        if offset_deg is None:
            out.append(ready + _setup(p, p.teammates[who], x0, y0, theta))
            continue
        alpha = math.radians(offset_deg)
        best = math.inf
        for sign in (1.0, -1.0):  # the first stance faces theta - alpha
            side = theta + sign * math.radians(90.0 - offset_deg)
            sx, sy = x0 - p.reach * math.cos(side), y0 - p.reach * math.sin(side)
            for mate in p.teammates:
                walk = math.hypot(sx - mate[0], sy - mate[1]) / p.robot_speed
                best = min(best, walk + _setup(p, mate, x0, y0, theta - sign * alpha))
        out.append(best)
    return out


def build_graph(p: TeamProblem) -> dict:
    """Adjacency lists: node -> [(target node, travel time, zones, lost, done), ...];
    ``lost`` counts the lost receptions the edge charges (its target's, and with set-up
    terms a steal at its source), ``done`` when our kicker is ready to kick it [s] (the
    lateral kicker's walk, 0 for a straight kick without set-up terms)."""
    geo = p.geo
    rings = [(ref.union_ring(p.kick_lengths, geo.cell), None)] if p.kick_lengths else []
    rings += [(ref.union_ring((length,), geo.cell), off) for length, off in p.lateral_kicks]
    adj: dict = {}
    cells = [(i, j) for i in range(geo.nx) for j in range(geo.ny)]
    sources = [(START, *geo.snap(*p.ball))] + [(i * geo.ny + j, i, j) for i, j in cells]
    lost_at = {}
    ready_at = {}
    race_at = {}
    for i, j in cells:
        x, y = geo.centre(i, j)
        ready_at[i * geo.ny + j], lost_at[i * geo.ny + j] = receiver_time(p, x, y)
        race_at[i * geo.ny + j] = _race(p, x, y)
    sx, sy = geo.centre(*geo.snap(*p.ball))
    start_d = [math.hypot(mx - sx, my - sy) for mx, my in p.teammates]
    start_who = start_d.index(min(start_d))
    for node, i, j in sources:
        out = []
        if node == START:
            ready, who = _walk_time(p, *p.teammates[start_who], sx, sy), start_who
        else:
            ready, who, theirs = race_at[node]
        for offs, lateral in rings:
            e = ref.edges_from(geo, offs, np.array([i]), np.array([j]))
            travels = p.model.travel(e["ell"], e["s"]).tolist()
            zone_counts = _zones(p, e, node == START).tolist()
            if p.has_setup:
                done = _done_times(p, e, lateral, ready, who)
            elif lateral is not None:
                done = _stance_ready(p, e, lateral).tolist()
            else:
                done = [0.0] * len(travels)
            for k in range(len(e["ell"])):
                travel, zones = travels[k], zone_counts[k]
                stolen = (
                    p.has_setup and node != START and not lost_at[node] and theirs < done[k] - 1e-12
                )
                if bool(e["goal"][k]):
                    out.append((GOAL, travel, zones, int(stolen), done[k]))
                else:
                    target = int(e["ti"][k]) * geo.ny + int(e["tj"][k])
                    out.append((target, travel, zones, lost_at[target] + stolen, done[k]))
        adj[node] = out
    adj[GOAL] = []
    return {"adj": adj, "ready": ready_at}


def optimum(p: TeamProblem) -> tuple[int, int, float] | None:
    """(lost receptions, zones, time at the goal line) of the best plan, None without one."""
    graph = build_graph(p)
    adj, ready = graph["adj"], graph["ready"]
    sx, sy = p.geo.centre(*p.geo.snap(*p.ball))
    t0 = min(_walk_time(p, mx, my, sx, sy) for mx, my in p.teammates)
    best = {START: (0, 0, t0)}
    heap = [(0, 0, t0, 0, START)]
    tie = 1
    done = set()
    while heap:
        lost, zones, t, _, node = heapq.heappop(heap)
        if node in done:
            continue
        done.add(node)
        if node == GOAL:
            return lost, zones, t
        for target, travel, z, n_lost, ready_to_kick in adj[node]:
            arrive = max(t, ready_to_kick) + travel
            kick = arrive if target == GOAL else max(arrive, ready[target])
            label = (lost + int(n_lost), zones + z, kick)
            if target not in best or label < best[target]:
                best[target] = label
                heapq.heappush(heap, (*label, tie, target))
                tie += 1
    return None
