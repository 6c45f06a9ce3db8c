"""The striker's way to its kick pose, round the ball and round other robots.

:func:`striker_waypoints` extends ``controllers.ApproachAndKick``'s detour
(one waypoint 0.45 m beside the ball) to other robots:

1. A striker at least ``behind_ball_m`` behind the ball (along the kick) whose
   straight line to the kick pose passes the ball by ``ball_pass_m`` (or comes
   no nearer the ball than the kick pose itself, which may lie nearer than
   that) and enters no robot's clearance walks straight there.
2. Otherwise it walks the shortest path, among polygons of ``detour_vertices``
   corners circumscribing discs of ``clearance_m`` round every other robot and
   ``detour_radius_m`` round the ball, to a point ``detour_run_up_m`` behind the
   kick pose, and from there straight along the kick direction to the kick pose.

A robot that is already inside a disc (another robot came within the clearance)
may leave it but not go deeper: a leg that starts inside a disc may come no
nearer its centre than its start is. A goal inside a disc (a robot stands
within the clearance of the kick pose or of its run-up point) is replaced by
the nearest point clear of every disc: the striker stops at the clearance and
waits; which striker yields is the meeting rule's business
(:mod:`kickplan.teamplay.meeting`).

:func:`clear_path` is the same search for any walker (supporters, keepers) and
any discs.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from kickplan.field import DEFAULT_FIELD, Field
from kickplan.teamplay.clearance import keep_clear
from kickplan.teamplay.config import DEFAULT_TEAM_PLAY, TeamPlayConfig
from kickplan.teamplay.errors import NoClearPath, NoClearTarget
from kickplan.teamplay.values import Disc, FieldPose, Point, segment_distance

__all__ = ["clear_path", "striker_waypoints"]

# Polygon corners sit this far [m] beyond the circumscribed radius, so that legs
# along the polygon clear the disc despite rounding.
_SLACK_M = 1e-6


def _segment_distances(nodes: np.ndarray, centres: np.ndarray) -> np.ndarray:
    """Distances (N, N, M) from every centre to every segment nodes[i]-nodes[j]."""
    ax, ay = nodes[:, 0][:, None, None], nodes[:, 1][:, None, None]
    vx = nodes[:, 0][None, :, None] - ax
    vy = nodes[:, 1][None, :, None] - ay
    wx, wy = centres[:, 0][None, None, :] - ax, centres[:, 1][None, None, :] - ay
    vv = vx * vx + vy * vy
    t = np.clip((wx * vx + wy * vy) / np.where(vv > 0.0, vv, 1.0), 0.0, 1.0)
    return np.hypot(wx - t * vx, wy - t * vy)


def _turf(field: Field) -> Field:
    """The field grown by its border strip: the walk may go there, so paths may too."""
    b = field.border_strip
    return Field(length=field.length + 2 * b, width=field.width + 2 * b, border_strip=0.0)


def clear_path(
    start_in_field: Point,
    goal_in_field: Point,
    obstacles: Sequence[Disc],
    *,
    field: Field | None = None,
    config: TeamPlayConfig | None = None,
) -> tuple[Point, ...]:
    """Shortest way from ``start_in_field`` to ``goal_in_field`` [m] round ``obstacles``.

    The way runs along polygons of ``detour_vertices`` corners circumscribing
    the discs, within the field and its border strip. A start inside a disc may
    leave it but no leg goes deeper into it than the start is; a goal inside a
    disc is first moved to the nearest point outside every disc grown to its
    polygon's corner radius (the walker stops at the clearance, 8 % farther with
    8 corners, and waits there).

    Returns:
        The waypoints after the start, the (possibly moved) goal last.

    Raises:
        NoClearPath: the discs wall the start in.
    """
    c = config or DEFAULT_TEAM_PLAY
    f = field or DEFAULT_FIELD
    start = (float(start_in_field[0]), float(start_in_field[1]))
    goal = (float(goal_in_field[0]), float(goal_in_field[1]))
    centres = np.array([d.centre_in_field for d in obstacles], dtype=float).reshape(-1, 2)
    radii = np.array([d.radius_m for d in obstacles], dtype=float)
    k = c.detour_vertices
    if len(obstacles) and np.any(np.hypot(*(centres - goal).T) < radii):
        # Out to the polygons' corner radius, not only the disc's: a point just outside
        # two touching discs may be seen from no polygon corner, while every point
        # outside the polygons is reached along them.
        grown = [Disc(d.centre_in_field, d.radius_m / math.cos(math.pi / k)) for d in obstacles]
        try:
            goal = keep_clear(goal, (), field=_turf(f), config=c, keep_out=grown)
        except NoClearTarget as exc:
            raise NoClearPath(str(exc)) from exc
    if _legs_clear(np.array([start, goal]), centres, radii)[0, 1]:
        return (goal,)  # the common case, without building the graph
    angles = 2.0 * math.pi * np.arange(k) / k
    ring = np.stack([np.cos(angles), np.sin(angles)], axis=1)
    corners = np.vstack(
        [np.empty((0, 2))]
        + [
            centre + (r / math.cos(math.pi / k) + _SLACK_M) * ring
            for centre, r in zip(centres, radii)
        ]
    )
    if len(corners):
        inside = (
            np.hypot(
                corners[:, None, 0] - centres[None, :, 0], corners[:, None, 1] - centres[None, :, 1]
            )
            < radii[None, :]
        )
        reach = f.border_strip
        on_turf = (np.abs(corners[:, 0]) <= f.half_length + reach) & (
            np.abs(corners[:, 1]) <= f.half_width + reach
        )
        corners = corners[~inside.any(axis=1) & on_turf]
    nodes = np.vstack([[start, goal], corners])
    path = _shortest(nodes, _legs_clear(nodes, centres, radii))
    if path is None:
        raise NoClearPath(
            f"no way from ({start[0]:.2f}, {start[1]:.2f}) to ({goal[0]:.2f}, {goal[1]:.2f}) "
            f"keeps clear of {len(obstacles)} discs"
        )
    return tuple((float(nodes[i][0]), float(nodes[i][1])) for i in path[1:])


def striker_waypoints(
    robot_in_field: Point,
    kick_pose: FieldPose,
    ball_in_field: Point,
    others_in_field: Sequence[Point],
    *,
    field: Field | None = None,
    config: TeamPlayConfig | None = None,
) -> tuple[FieldPose, ...]:
    """Waypoints from the striker's position to ``kick_pose``, the kick pose last.

    Args:
        robot_in_field: the striker's centre (x, y) [m].
        kick_pose: the feet-centre pose it kicks from (heading along the kick).
        ball_in_field: the ball's centre [m].
        others_in_field: centres of every other robot [m].
        field: waypoints stay within its lines and border strip (where the walk may go).
        config: ``clearance_m``, ``detour_*``, ``behind_ball_m``, ``ball_pass_m``.

    Intermediate waypoints face their next waypoint; the run-up point and the
    last waypoint face along the kick. When a robot stands within the clearance
    of the kick pose, the last waypoint is instead the nearest point clear of
    every robot: the striker waits there (the meeting rule says who yields).

    Raises:
        NoClearPath: the other robots' discs wall the striker in.
    """
    c = config or DEFAULT_TEAM_PLAY
    f = field or DEFAULT_FIELD
    start = (float(robot_in_field[0]), float(robot_in_field[1]))
    goal = kick_pose.position
    heading = kick_pose.heading_rad
    ux, uy = math.cos(heading), math.sin(heading)
    bx, by = ball_in_field
    robots = [Disc((float(x), float(y)), c.clearance_m) for x, y in others_in_field]
    ball = Disc((bx, by), c.detour_radius_m)
    occupied = any(math.dist(d.centre_in_field, goal) < d.radius_m for d in robots)
    behind = (start[0] - bx) * ux + (start[1] - by) * uy <= -c.behind_ball_m
    # The kid-size kick pose (feet centre) stands about 0.21 m behind the ball, nearer
    # than ball_pass_m: a leg that comes no nearer the ball than the kick pose itself
    # walks in from behind it without sweeping past the ball. Without this a striker
    # already standing behind the ball backed off to the run-up point first (3-6 s).
    pose_to_ball = math.dist(goal, (bx, by))
    passes_ball = (
        segment_distance(start, goal, ball_in_field) >= min(c.ball_pass_m, pose_to_ball) - 1e-9
    )
    if not occupied and behind and passes_ball and _leg_clear(start, goal, robots):
        return (kick_pose,)
    if occupied:
        points = clear_path(start, goal, [*robots, ball], field=f, config=c)
        return _poses(start, points, heading)
    run_up = (goal[0] - c.detour_run_up_m * ux, goal[1] - c.detour_run_up_m * uy)
    points = clear_path(start, run_up, [*robots, ball], field=f, config=c)
    if points[-1] != run_up or not _leg_clear(run_up, goal, robots):
        # The run-up point is taken: go as near as the robots allow and wait there.
        return _poses(start, points, heading)
    return (*_poses(start, points, heading), kick_pose)


def _leg_clear(a: Point, b: Point, robots: Sequence[Disc]) -> bool:
    nodes = np.array([a, b], dtype=float)
    centres = np.array([d.centre_in_field for d in robots], dtype=float).reshape(-1, 2)
    radii = np.array([d.radius_m for d in robots], dtype=float)
    return bool(_legs_clear(nodes, centres, radii)[0, 1])


def _poses(start: Point, points: Sequence[Point], last_heading_rad: float) -> tuple[FieldPose, ...]:
    """Waypoints facing the next one; the last faces ``last_heading_rad``."""
    out = []
    for i, (x, y) in enumerate(points):
        if i + 1 < len(points):
            nx, ny = points[i + 1]
            out.append(FieldPose(x, y, math.atan2(ny - y, nx - x)))
        else:
            out.append(FieldPose(x, y, last_heading_rad))
    return tuple(out)


def _legs_clear(nodes: np.ndarray, centres: np.ndarray, radii: np.ndarray) -> np.ndarray:
    """(N, N) whether the leg from node i to node j keeps out of every disc."""
    if len(centres) == 0:
        return np.ones((len(nodes), len(nodes)), dtype=bool)
    d = _segment_distances(nodes, centres)  # (N, N, M)
    end = np.linalg.norm(nodes[:, None, :] - centres[None, :, :], axis=-1)  # (N, M)
    # Only a leg's start may lie inside a disc (the walker is already too close);
    # the leg may then not get nearer the centre than its start is.
    limit = np.minimum(radii[None, None, :], end[:, None, :])
    return np.all(d >= limit - 1e-9, axis=-1)


def _shortest(nodes: np.ndarray, ok: np.ndarray) -> list[int] | None:
    """Dijkstra from node 0 to node 1 over the legs ``ok``; node indices, or None."""
    n = len(nodes)
    length = np.linalg.norm(nodes[:, None, :] - nodes[None, :, :], axis=-1)
    cost = np.where(ok, length, np.inf)
    dist = np.full(n, np.inf)
    dist[0] = 0.0
    prev = np.full(n, -1)
    done = np.zeros(n, dtype=bool)
    for _ in range(n):
        open_ = np.where(done, np.inf, dist)
        i = int(np.argmin(open_))  # argmin takes the lowest index of equal costs
        if not math.isfinite(open_[i]):
            return None
        if i == 1:
            break
        done[i] = True
        better = dist[i] + cost[i] < dist
        better &= ~done
        dist[better] = dist[i] + cost[i][better]
        prev[better] = i
    if not math.isfinite(dist[1]):
        return None
    path = [1]
    while path[-1] != 0:
        path.append(int(prev[path[-1]]))
    return path[::-1]
