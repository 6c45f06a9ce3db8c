"""The team planner: the whole attack, with receivers and opponents on every kick.

Same shape as :class:`kickplan.Planner` (positions in, a plan out, no file
I/O, one :class:`~kickplan.errors.InvalidInput` per bad field)::

    from kickplan import TeamPlanner
    planner = TeamPlanner()
    plan = planner.plan(ball=(-3.0, 0.2), teammates=[(-3.2, 0.2), (0.0, 1.5)],
                        opponents=[(0.5, 0.0), (4.3, 0.0)], goalkeeper=1)
    if plan.ok:
        first = plan.kicks[0]   # first.kick_type, first.receiver, first.direction_rad

The model (each choice is the 2D game's rule where the game has one):

* Every robot walks straight from where it stands now at ``robot_speed`` and
  has the ball within ``reach`` of it; the keeper stays on its line.
* A kick from a cell is made when the ball rests there *and* our first receiver
  (the team-mate with the least walking time to it, the first kicker included)
  has got there; waiting is allowed. The plan's cost is the time the ball
  crosses the goal line.
* A kick is risky if an opponent reaches its target strictly before our
  receiver (a lost ball) or if its path enters opponent zones (a
  ``pass_through_probability`` draw each). The first kick sees the opponents
  where they stand; later kicks see the field opponents where they stand and
  the keeper on its line at the kicking cell's y (it tracks the ball).
* With a walk model that has set-up terms (``params.walk_model``, e.g.
  ``--walk-model calibrated``), our kicker needs more than its walk: a kick
  leaves when the ball rests there *and* the kicker has walked there (straight,
  at ``robot_speed``, as in the race) and then set up for this kick: the
  model's overhead, its turn between the kicker's way to the ball and the
  kick's heading, the detour past 90° and the walk term unless it stood at the
  kick pose (:func:`kickplan.team.rules.setup_time`; the model's own speed is
  not used: both teams walk at ``robot_speed``). Opponents only walk and touch.
  An opponent that reaches a reception strictly before our kicker is done
  setting up for the next kick touches the ball first and steals it, as it does
  in physics: that reception is lost, like one the opponent reaches before our
  receiver. The set-up depends on the next kick's direction, so the search
  judges it on the edge that leaves the cell. The first kick is not raced, with
  or without the model (the planner is asked when the ball is ours to kick).
* The search maximises the plan's success probability (fewest lost receptions,
  then fewest zones), then minimises its time. See :mod:`kickplan.team.search`.
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from functools import cached_property
from typing import Any

import numpy as np

from kickplan.errors import InvalidInput
from kickplan.field import DEFAULT_FIELD, Field
from kickplan.grid import Grid
from kickplan.params import PlannerParams
from kickplan.rings import ring_offsets
from kickplan.scenario import Scenario, validate_positions
from kickplan.segment import kick_segment
from kickplan.team.kick_types import DEFAULT_KICK_TYPES, KickType, validate_kick_types
from kickplan.team.plan import TeamKick, TeamPlan
from kickplan.team.rules import (
    count_zones,
    lateral_setup,
    opponent_first,
    pose_to,
    setup_time,
    stance_time,
)
from kickplan.team.search import LOSS_RISK, TEAM_HEURISTIC_CODES, team_search

__all__ = ["TeamPlanner", "TEAM_HEURISTICS", "TeamRing"]

TEAM_HEURISTICS = tuple(TEAM_HEURISTIC_CODES)

PointLike = Sequence[float]


@dataclass(frozen=True)
class TeamRing:
    """The rings of several kick types, as arrays for the search.

    Attributes:
        di, dj: cell offsets (int64).
        length: segment length ℓ = cell·sqrt(di² + dj²) of each offset [m].
        type_index: index into the planner's kick types of each offset's type.
        lateral: whether the offset's type is a lateral kick (its kicker needs a stance).
        stance_u: (n, 4) unit vectors from the ball to the two stances of a lateral
            kick along the offset (x1, y1, x2, y2; zeros for straight kicks).
        heading_u: (n, 4) unit vectors of the kicker's heading at the kick (cos, sin) at
            the first stance, then at the second: the kick direction atan2(dj, di) turned
            by the type's ball offset α, by −α at the first stance and +α at the second
            (both the kick direction for a straight kick). The walk model's set-up turns
            to it.
    """

    di: np.ndarray
    dj: np.ndarray
    length: np.ndarray
    type_index: np.ndarray
    lateral: np.ndarray
    stance_u: np.ndarray
    heading_u: np.ndarray

    @classmethod
    def build(cls, kick_types: Sequence[KickType], cell: float) -> TeamRing:
        """Each type's SPEC ring in order; an offset two types share keeps the first straight
        type, else the first: a straight kick is never slower to set up than a lateral one
        along the same offset (any point within reach against one stance)."""
        seen: dict[tuple[int, int], int] = {}
        for k, t in enumerate(kick_types):
            for off in ring_offsets(t.length_m, cell):
                if off not in seen or (kick_types[seen[off]].lateral and not t.lateral):
                    seen[off] = k
        offs = list(seen)
        di = np.array([o[0] for o in offs], dtype=np.int64)
        dj = np.array([o[1] for o in offs], dtype=np.int64)
        length = cell * np.sqrt(di.astype(np.float64) ** 2 + dj.astype(np.float64) ** 2)
        type_index = np.array([seen[o] for o in offs], dtype=np.int64)
        lateral = np.array([kick_types[k].lateral for k in type_index], dtype=np.bool_)
        stance_u = np.zeros((len(offs), 4))
        for n, (o, k) in enumerate(zip(offs, type_index)):
            if lateral[n]:
                theta = math.atan2(o[1], o[0])
                b1, b2 = kick_types[k].stance_offsets_rad()
                # The ball lies along θ + β from the stance, so the stance is along θ + β + π.
                stance_u[n] = (-math.cos(theta + b1), -math.sin(theta + b1),
                               -math.cos(theta + b2), -math.sin(theta + b2))  # fmt: skip
        heading_u = np.zeros((len(offs), 4))
        for n, (o, k) in enumerate(zip(offs, type_index)):
            theta = math.atan2(o[1], o[0])
            alpha = math.radians(kick_types[k].ball_offset_deg)
            heading_u[n] = (math.cos(theta - alpha), math.sin(theta - alpha),
                            math.cos(theta + alpha), math.sin(theta + alpha))  # fmt: skip
        return cls(
            di,
            dj,
            length,
            type_index,
            lateral.reshape(-1).astype(np.bool_),
            stance_u,
            heading_u,
        )


@dataclass(frozen=True)
class TeamPlanner:
    """A team planner for one set of kick types and parameters; reuse it across calls.

    Attributes:
        kick_types: the kicks it may use (default: strong 4 m and short 2 m).
        params: speeds, zone radius, post clearance, ball model and walk model (as
            :class:`Planner`'s; ``intersect_factor`` is not used: zones are a risk here,
            not a time factor; of the walk model, the set-up terms, not its speed).
        field: field geometry.
        heuristic: ``admissible`` (default) or ``zero`` (Dijkstra); both return the optimum.
        reach: a robot has the ball within this distance of it [m] (the 2D game's 0.2).
        pass_through_probability: chance a kick gets through one opponent zone,
            for :attr:`TeamPlan.success_probability` (the 2D game's 0.5).
    """

    kick_types: tuple[KickType, ...] = DEFAULT_KICK_TYPES
    params: PlannerParams = field(default_factory=PlannerParams)
    field: Field = DEFAULT_FIELD
    heuristic: str = "admissible"
    reach: float = 0.20
    pass_through_probability: float = 0.5

    def __post_init__(self) -> None:
        object.__setattr__(self, "kick_types", validate_kick_types(self.kick_types))
        if self.heuristic not in TEAM_HEURISTIC_CODES:
            raise InvalidInput(
                "heuristic",
                f"unknown heuristic {self.heuristic!r} for the team planner; "
                f"choose {', '.join(TEAM_HEURISTICS)}",
            )
        if isinstance(self.reach, bool) or not (
            isinstance(self.reach, int | float) and math.isfinite(self.reach) and self.reach >= 0
        ):
            raise InvalidInput("reach", f"must be a number >= 0, got {self.reach!r}")
        p = self.pass_through_probability
        if isinstance(p, bool) or not (isinstance(p, int | float) and 0.0 <= p <= 1.0):
            raise InvalidInput("pass_through_probability", f"must lie in [0, 1], got {p!r}")
        if self.params.post_clearance >= self.field.goal_half_width:
            raise InvalidInput("params.post_clearance", "leaves no goal mouth between the posts")

    @cached_property
    def grid(self) -> Grid:
        return Grid(self.field, self.params.cell)

    @cached_property
    def ring(self) -> TeamRing:
        return TeamRing.build(self.kick_types, self.params.cell)

    @cached_property
    def _inv_vmax(self) -> float:
        return 1.0 / self.params.ball_model.max_speed(float(self.ring.length.max()))

    @property
    def goal_half_y(self) -> float:
        """|y| bound of the goal segment used by goal edges and the heuristic [m]."""
        return self.field.goal_half_width - self.params.post_clearance

    def plan(
        self,
        ball: PointLike,
        teammates: Sequence[PointLike],
        opponents: Sequence[PointLike] = (),
        goalkeeper: int | None = None,
    ) -> TeamPlan:
        """Plan from positions in the field frame [m].

        Args:
            ball: the ball.
            teammates: our robots; the one closest to the ball kicks first.
            opponents: their robots.
            goalkeeper: index into ``opponents`` of their keeper, who stays on its
                line; None treats every opponent as a field player.
        """
        ball_xy, mate_pts, opp_pts = validate_positions(
            ball, teammates, opponents, self.field, self.params.cell
        )
        if goalkeeper is not None and (
            isinstance(goalkeeper, bool)
            or not isinstance(goalkeeper, int | np.integer)
            or not 0 <= goalkeeper < len(opp_pts)
        ):
            raise InvalidInput(
                "goalkeeper",
                f"must be an index into the {len(opp_pts)} opponents, got {goalkeeper!r}",
            )
        return self._plan_valid(ball_xy, mate_pts, opp_pts, goalkeeper)

    def plan_scenario(self, scenario: Scenario) -> TeamPlan:
        """Plan a scenario's positions (its ``opponent_goalkeeper`` is the keeper)."""
        return self.plan(
            scenario.ball, scenario.teammates, scenario.opponents, scenario.opponent_goalkeeper
        )

    def _plan_valid(
        self,
        ball_xy: tuple[float, float],
        mate_pts: Any,
        opp_pts: Any,
        goalkeeper: int | None,
    ) -> TeamPlan:
        p = self.params
        grid = self.grid
        ring = self.ring
        mates = np.ascontiguousarray(np.asarray(mate_pts, dtype=np.float64).reshape(-1, 2))
        opps = np.ascontiguousarray(np.asarray(opp_pts, dtype=np.float64).reshape(-1, 2))
        keeper = -1 if goalkeeper is None else int(goalkeeper)
        si, sj = grid.snap(*ball_xy)
        x_min, y_min = -self.field.half_length, -self.field.half_width
        ghw = self.field.goal_half_width
        kind, speed, decel, drag = p.ball_model.kernel_args()
        field_opps = opps if keeper < 0 else np.delete(opps, keeper, axis=0)
        keeper_x = float(opps[keeper, 0]) if keeper >= 0 else 0.0
        inv_vmax = self._inv_vmax
        t0 = time.perf_counter()
        start_ready, kicker = self._start_ready(grid.centre(si, sj), mates)
        walk = p.walk_model
        has_setup = not walk.is_straight_line
        w_overhead, _, w_turn, w_detour, w_walk = walk.kernel_args()
        found, risk, cost, expanded, states, offs, ready, receiver, contested, opp_time = (
            team_search(
                grid.nx,
                grid.ny,
                p.cell,
                x_min,
                y_min,
                si,
                sj,
                start_ready,
                ball_xy[0] - grid.centre(si, sj)[0],
                ball_xy[1] - grid.centre(si, sj)[1],
                ring.di,
                ring.dj,
                ring.length,
                ring.lateral,
                np.ascontiguousarray(ring.stance_u[:, 0]),
                np.ascontiguousarray(ring.stance_u[:, 1]),
                np.ascontiguousarray(ring.stance_u[:, 2]),
                np.ascontiguousarray(ring.stance_u[:, 3]),
                self.field.half_length,
                self.goal_half_y,
                mates[:, 0].copy(),
                mates[:, 1].copy(),
                opps[:, 0].copy(),
                opps[:, 1].copy(),
                keeper,
                float(self.reach),
                p.robot_speed,
                opps[:, 0].copy(),
                opps[:, 1].copy(),
                field_opps[:, 0].copy(),
                field_opps[:, 1].copy(),
                keeper_x,
                ghw,
                keeper >= 0,
                p.opponent_radius,
                TEAM_HEURISTIC_CODES[self.heuristic],
                inv_vmax,
                kind,
                speed,
                decel,
                drag,
                has_setup,
                w_overhead,
                w_turn,
                w_detour,
                w_walk,
                kicker,
                np.ascontiguousarray(ring.heading_u[:, 0]),
                np.ascontiguousarray(ring.heading_u[:, 1]),
                np.ascontiguousarray(ring.heading_u[:, 2]),
                np.ascontiguousarray(ring.heading_u[:, 3]),
            )
        )
        plan_ms = (time.perf_counter() - t0) * 1e3
        if not found:
            return TeamPlan(
                "no_path", math.inf, 0.0, 0, 0, (), int(expanded), plan_ms, kicker, self.heuristic
            )
        kicks = self._kicks(
            ball_xy,
            states,
            offs,
            si,
            sj,
            start_ready,
            kicker,
            ready,
            receiver,
            contested,
            opp_time,
            opps,
            field_opps,
            keeper,
            mates,
        )
        lost = sum(k.contested for k in kicks)
        zones = sum(k.zones for k in kicks)
        assert int(risk) == lost * LOSS_RISK + zones  # the kernel's label is the plan's risk
        prob = 0.0 if lost else self.pass_through_probability**zones
        return TeamPlan(
            "ok",
            kicks[-1].arrival_time_s,
            prob,
            lost,
            zones,
            kicks,
            int(expanded),
            plan_ms,
            kicks[0].kicker,
            self.heuristic,
        )

    def _start_ready(self, centre: tuple[float, float], mates: np.ndarray) -> tuple[float, int]:
        """Our kicker (closest to the ball cell's centre, first index on a tie) and its time [s]."""
        d = np.hypot(mates[:, 0] - centre[0], mates[:, 1] - centre[1])
        kicker = int(np.argmin(d))
        return max(float(d[kicker]) - self.reach, 0.0) / self.params.robot_speed, kicker

    def _kicks(
        self,
        ball_xy: tuple[float, float],
        states: np.ndarray,
        offs: np.ndarray,
        si: int,
        sj: int,
        start_ready: float,
        kicker: int,
        ready: np.ndarray,
        receiver: np.ndarray,
        contested: np.ndarray,
        opp_time: np.ndarray,
        opps: np.ndarray,
        field_opps: np.ndarray,
        keeper: int,
        mates: np.ndarray,
    ) -> tuple[TeamKick, ...]:
        """Rebuild the kicks from the search's path, recomputing times and risks."""
        grid, ring, p = self.grid, self.ring, self.params
        model = p.ball_model
        walk = p.walk_model
        has_setup = not walk.is_straight_line
        w_overhead, _, w_turn, w_detour, w_walk = walk.kernel_args()
        goal_x = self.field.half_length
        ghw = self.field.goal_half_width
        ny = grid.ny
        n_cells = grid.n_cells
        mx, my = mates[:, 0].copy(), mates[:, 1].copy()
        rows: list[dict[str, Any]] = []
        # Per kick, whether an opponent steals the ball at its kicking cell during our
        # kicker's set-up (the reception of the kick before it is then lost).
        stolen: list[bool] = []
        kick_time = start_ready  # the label: the ball there and our receiver there
        ready_from = start_ready  # our straight kicker's walk to the kicking cell
        who = kicker
        for k in range(len(offs)):
            s = int(states[k])
            ci, cj = (si, sj) if s == n_cells else divmod(s, ny)
            o = int(offs[k])
            seg = kick_segment(
                grid, (ci, cj), (int(ring.di[o]), int(ring.dj[o])), float(ring.length[o]), goal_x
            )
            (ti, tj), (x0, y0), (end_x, end_y) = seg.target_cell, seg.from_xy, seg.end_xy
            ell, is_goal, travelled = seg.length, seg.goal, seg.travelled
            sx, sy = x0, y0
            if k == 0:
                # The first kick leaves from the ball itself (the game kicks from there).
                zx, zy = opps[:, 0], opps[:, 1]
                sx, sy = ball_xy
            else:
                zx, zy = field_opps[:, 0], field_opps[:, 1]
                if keeper >= 0:
                    zx = np.append(zx, opps[keeper, 0])
                    zy = np.append(zy, min(max(y0, -ghw), ghw))
            zones = int(
                count_zones(
                    sx,
                    sy,
                    end_x + (sx - x0),
                    end_y + (sy - y0),
                    zx.copy(),
                    zy.copy(),
                    p.opponent_radius,
                )
            )
            kick_type = self.kick_types[int(ring.type_index[o])]
            heading = math.atan2(seg.to_xy[1] - y0, seg.to_xy[0] - x0)
            alpha = math.radians(kick_type.ball_offset_deg)
            u = ring.stance_u[o]
            if has_setup:
                # The search's own kernels, so the times and the races agree to the bit.
                hu = tuple(map(float, ring.heading_u[o]))
                if kick_type.lateral:
                    pose = np.array(
                        [pose_to(x0, y0, float(mx[m]), float(my[m])) for m in range(len(mx))]
                    )
                    done, who, side = lateral_setup(
                        x0, y0, *map(float, u), *hu, mx, my, pose[:, 0].copy(),
                        pose[:, 1].copy(), pose[:, 2].copy(), self.reach, p.robot_speed,
                        w_overhead, w_turn, w_detour, w_walk,
                    )  # fmt: skip
                    who = int(who)
                    heading = heading - alpha if side == 0 else heading + alpha
                else:
                    dist, way_c, way_s = pose_to(x0, y0, float(mx[who]), float(my[who]))
                    done = ready_from + setup_time(
                        w_overhead, w_turn, w_detour, w_walk, dist, way_c, way_s, hu[0], hu[1]
                    )
                raced = k > 0 and not rows[-1]["contested"]
                stolen.append(raced and opponent_first(float(opp_time[s]), float(done)))
                kick_time = max(kick_time, float(done))
            elif kick_type.lateral:
                # The kick waits for our first robot at a stance beside the ball (the
                # search's own kernel, so the times agree to the bit).
                st, who = stance_time(x0, y0, *map(float, u), mx, my, self.reach, p.robot_speed)
                who = int(who)
                kick_time = max(kick_time, float(st))
                d1 = math.hypot(x0 + self.reach * u[0] - mx[who], y0 + self.reach * u[1] - my[who])
                d2 = math.hypot(x0 + self.reach * u[2] - mx[who], y0 + self.reach * u[3] - my[who])
                heading = heading - alpha if d1 <= d2 else heading + alpha
            if not has_setup:
                stolen.append(False)
            arrival = kick_time + model.travel_time(ell, travelled)
            if is_goal:
                rec, lost, next_kick = None, False, arrival
            else:
                c = ti * ny + tj
                rec, lost = int(receiver[c]), bool(contested[c])
                next_kick = max(arrival, float(ready[c]))
                ready_from = float(ready[c])
            rows.append(
                {
                    "from_xy": seg.from_xy,
                    "to_xy": seg.to_xy,
                    "length": ell,
                    "kick_type": kick_type.name,
                    "kicker": who,
                    "receiver": rec,
                    "kick_time_s": kick_time,
                    "arrival_time_s": arrival,
                    "zones": zones,
                    "contested": lost,
                    "goal": is_goal,
                    "travelled": travelled,
                    "kicker_heading_rad": math.atan2(math.sin(heading), math.cos(heading)),
                }
            )
            kick_time = next_kick
            who = rec if rec is not None else who
        # A reception is lost if the opponent is first at it or steals during the set-up.
        for k in range(len(rows) - 1):
            rows[k]["contested"] = rows[k]["contested"] or stolen[k + 1]
        return tuple(TeamKick(**row) for row in rows)
