"""Walk calibration in physics: the walk's primitives and approaches to a kick, and the fit.

Every trial stages a :class:`~sim_mujoco.world.World` on the default field,
turf and ball with one robot, ``ours_0``, and runs the match engine's own
controllers on it (:class:`sim_mujoco.match.walking.HorizonWalk`, the
kid-size :class:`controllers.KickController`, the shipped kick table and
:class:`sim_mujoco.match.teamplay.StrikerWay`'s way round the ball when the
engine's default ``MatchConfig.striker_way`` takes it, else the behaviour's own
detour, as the games do). Nothing is
moved by hand after staging.

* **Primitives** (:data:`PRIMITIVES`): walk to a pose given in the robot's own
  frame (straight ahead, sideways, a turn on the spot, a walk with a turn) with
  :class:`controllers.GoToPose`; the time to arrival gives the walk's speeds.
* **Approaches** (:func:`draw_approaches`): the robot starts ``distance`` [m]
  from the ball at ``bearing`` [rad] around it (measured from the kick
  direction: π is straight behind the ball) with its heading ``heading`` [rad]
  off facing the ball, and kicks the ball along +x with
  :class:`controllers.ApproachAndKick`, as the engine's kicker does. The time
  from the start to the foot's first touch of the ball is what validate records
  as ``approach_s`` and what the planner's approach time predicts.

:func:`fit_walk_model` fits :class:`kickplan.walkmodel.WalkModel`'s four
parameters to the approaches by non-negative least squares, robustly reweighted
(a median fit) by default.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

__all__ = [
    "PRIMITIVES",
    "ApproachTrial",
    "TrialResult",
    "draw_approaches",
    "run_primitive",
    "run_approach",
    "fit_walk_model",
    "engine_waypoints",
    "FitReport",
    "TRIAL_CSV_HEADER",
]

#: The robot that walks.
WALKER = "ours_0"
#: Where the ball lies in approach trials [m] (the field's centre: room on every side).
BALL_IN_FIELD = (0.0, 0.0)
#: The kick's length [m] in approach trials (inside the shipped strong table).
KICK_LENGTH_M = 2.0
#: Simulated time [s] after which a trial gives up (recorded as not reached).
TRIAL_CAP_S = 40.0
#: Distances [m] drawn for approaches: in validate's games the kicker mostly starts
#: 0.3-2.5 m from the ball (the first kicker beside it, a receiver at its next spot).
DISTANCE_RANGE_M = (0.25, 2.5)
#: Start headings are drawn within this [rad] of facing the ball: a kicker in a game
#: has walked towards the ball or waits facing it (its behaviours face the ball).
HEADING_SPREAD_RAD = math.radians(30.0)
#: One approach in this many starts at the kick pose (see :func:`draw_approaches`).
AT_POSE_EVERY = 4
#: Distances [m] of those starts: the kid-size feet centre stands about 0.3 m behind
#: the ball at its kick pose (kickplan.walkmodel.AT_POSE_M bounds "at the pose").
AT_POSE_RANGE_M = (0.28, 0.42)

#: name -> (dx [m] ahead, dy [m] to the left, dyaw [rad]), in the robot's start frame.
PRIMITIVES: dict[str, tuple[float, float, float]] = {
    "straight": (1.0, 0.0, 0.0),
    "sideways": (0.0, 0.5, 0.0),
    "turn": (0.0, 0.0, math.pi / 2),
    "walk_turn": (1.0, 0.0, math.pi / 2),
}

TRIAL_CSV_HEADER = (
    "kind,distance_m,bearing_deg,heading_deg,turn_deg,dx_m,dy_m,dyaw_deg,reached,fell,time_s"
)

#: Called once per finished trial (a progress bar's update).
Progress = Callable[[], None]


@dataclass(frozen=True)
class ApproachTrial:
    """Where an approach starts, around the ball at :data:`BALL_IN_FIELD`, kicking along +x.

    Attributes:
        distance_m: robot centre to ball [m].
        bearing_rad: direction [rad] from the ball to the robot (π: behind the ball).
        heading_rad: the robot's heading [rad] relative to facing the ball.
    """

    distance_m: float
    bearing_rad: float
    heading_rad: float

    @property
    def robot_in_field(self) -> tuple[float, float]:
        bx, by = BALL_IN_FIELD
        return (
            bx + self.distance_m * math.cos(self.bearing_rad),
            by + self.distance_m * math.sin(self.bearing_rad),
        )

    @property
    def yaw_rad(self) -> float:
        """The robot's start heading in the field frame [rad]."""
        return self.bearing_rad + math.pi + self.heading_rad


@dataclass(frozen=True)
class TrialResult:
    """One trial's outcome.

    Attributes:
        kind: ``approach`` or a :data:`PRIMITIVES` name.
        distance_m: straight distance [m] walked to the goal (approach: to the ball).
        turn_rad: |angle| [rad] between the way to the ball and the kick (approach) or
            the commanded turn (primitives).
        time_s: simulated time [s] to the foot's touch (approach) or to arrival.
        reached: the touch or the arrival happened before the cap and without a fall.
        fell: the robot fell.
        trial: the approach's start (None for primitives).
        target: (dx, dy, dyaw) of a primitive (None for approaches).
    """

    kind: str
    distance_m: float
    turn_rad: float
    time_s: float
    reached: bool
    fell: bool
    trial: ApproachTrial | None = None
    target: tuple[float, float, float] | None = None

    def csv_row(self) -> str:
        t = self.trial
        g = self.target or (0.0, 0.0, 0.0)
        cells = (
            self.kind,
            f"{self.distance_m:.4f}",
            "" if t is None else f"{math.degrees(t.bearing_rad):.2f}",
            "" if t is None else f"{math.degrees(t.heading_rad):.2f}",
            f"{math.degrees(self.turn_rad):.2f}",
            f"{g[0]:.3f}",
            f"{g[1]:.3f}",
            f"{math.degrees(g[2]):.2f}",
            str(int(self.reached)),
            str(int(self.fell)),
            f"{self.time_s:.3f}",
        )
        return ",".join(cells)


def draw_approaches(n: int, rng: np.random.Generator) -> list[ApproachTrial]:
    """``n`` approach starts. Every :data:`AT_POSE_EVERY`-th stands at the kick pose
    (distance uniform in :data:`AT_POSE_RANGE_M`, within ±20° of straight behind the
    ball, facing it within ±10°), as a receiver that waited at the plan's next kick
    spot does; the others: distance uniform in :data:`DISTANCE_RANGE_M`, bearing
    uniform round the ball, heading uniform within ±:data:`HEADING_SPREAD_RAD` of
    facing the ball."""
    lo, hi = DISTANCE_RANGE_M
    out = []
    for i in range(n):
        if i % AT_POSE_EVERY == AT_POSE_EVERY - 1:
            d = float(rng.uniform(*AT_POSE_RANGE_M))
            bearing = math.pi + float(rng.uniform(-math.radians(20), math.radians(20)))
            heading = float(rng.uniform(-math.radians(10), math.radians(10)))
            out.append(ApproachTrial(d, bearing, heading))
            continue
        d = float(rng.uniform(lo, hi))
        bearing = float(rng.uniform(-math.pi, math.pi))
        heading = float(rng.uniform(-HEADING_SPREAD_RAD, HEADING_SPREAD_RAD))
        out.append(ApproachTrial(d, bearing, heading))
    return out


def _world(robot_xy: tuple[float, float], yaw: float, ball_xy: tuple[float, float]):
    from kickplan.scenario import Scenario
    from sim_mujoco.scene import SceneConfig
    from sim_mujoco.world import World

    scenario = Scenario(ball=ball_xy, teammates=(robot_xy,), opponents=(), teammate_headings=(yaw,))
    return World.from_scenario(scenario, SceneConfig())


def _observe(world):
    from kickplan_models.kidsize.description import DESCRIPTION

    from controllers import Observation

    return Observation.from_free_joint_state(
        world.time, world.robot_qpos(WALKER), world.robot_qvel(WALKER), DESCRIPTION
    )


def _fell(world, behaviour) -> bool:
    from controllers import Status

    return behaviour.status is Status.FELL or world.is_fallen(WALKER)


def run_primitive(name: str) -> TrialResult:
    """Walk :data:`PRIMITIVES` ``[name]`` from a standing start at the field's centre."""
    from kickplan_models.kidsize.description import DESCRIPTION

    from controllers import GameObservation, Pose2D, Status
    from controllers.behaviours import GoToPose
    from sim_mujoco.match.walking import HorizonWalk

    dx, dy, dyaw = PRIMITIVES[name]
    start = (-0.5, 0.0)  # the centre, less half the longest walk
    world = _world(start, 0.0, (3.5, 2.5))  # the ball well out of the way
    walk = HorizonWalk(robot=DESCRIPTION)
    goto = GoToPose(walk=walk, timeout=TRIAL_CAP_S)
    s = world.robot_state(WALKER)
    here = Pose2D(s.position[0], s.position[1], s.heading)
    goto.reset(_observe(world), here.compose(Pose2D(dx, dy, dyaw)))
    substeps = max(1, round(walk.config.control_dt / world.timestep))
    t0 = world.time
    while goto.status is Status.RUNNING and world.time - t0 < TRIAL_CAP_S:
        world.set_targets(WALKER, goto.step(GameObservation(_observe(world), None)))
        world.step(substeps)
    fell = _fell(world, goto)
    return TrialResult(
        kind=name,
        distance_m=math.hypot(dx, dy),
        turn_rad=abs(dyaw),
        time_s=world.time - t0,
        reached=goto.status is Status.DONE and not fell,
        fell=fell,
        target=(dx, dy, dyaw),
    )


def engine_waypoints():
    """The ``waypoints`` hook the match engine's default :class:`MatchConfig` gives our
    kicker: :class:`~sim_mujoco.match.teamplay.StrikerWay` (no other robot on the field)
    when ``striker_way`` is on, else None (``ApproachAndKick``'s own detour).

    The calibration once took StrikerWay while the games took the behaviour's own
    detour, so it timed a walk the games never walk (from the kick pose 7-20 s against
    the games' 4-6 s)."""
    from kickplan.field import DEFAULT_FIELD
    from sim_mujoco.match.config import MatchConfig
    from sim_mujoco.match.teamplay import StrikerWay

    if not MatchConfig().striker_way:
        return None
    return StrikerWay(WALKER, lambda _name: [], DEFAULT_FIELD)


def run_approach(trial: ApproachTrial) -> TrialResult:
    """Approach the ball from ``trial``'s start and kick it along +x; time to the touch."""
    from kickplan_models.kidsize.description import DESCRIPTION

    from controllers import GameObservation, KickTable, Status
    from controllers.behaviours import ApproachAndKick, ApproachTimeouts
    from controllers.kick import KickController
    from kickplan.field import DEFAULT_FIELD
    from kickplan.walkmodel import approach_turn
    from sim_mujoco.match.walking import HorizonWalk

    rx, ry = trial.robot_in_field
    world = _world((rx, ry), trial.yaw_rad, BALL_IN_FIELD)
    walk = HorizonWalk(robot=DESCRIPTION)
    kicker = ApproachAndKick(
        walk=walk,
        kick=KickController(robot=DESCRIPTION),
        table=KickTable.load(),
        timeouts=ApproachTimeouts(approach=TRIAL_CAP_S),
        field=DEFAULT_FIELD,
        detour_clearance=DESCRIPTION.detour_clearance,
        waypoints=engine_waypoints(),
    )
    p = world.ball_state().position
    ball = (float(p[0]), float(p[1]))
    # The start is the robot's trunk; the planner measures from there too.
    s = world.robot_state(WALKER)
    start = (float(s.position[0]), float(s.position[1]))
    kicker.reset(_observe(world), ball, 0.0, length=KICK_LENGTH_M)
    substeps = max(1, round(walk.config.control_dt / world.timestep))
    t0 = world.time
    touch: float | None = None
    n_touch = 0
    while kicker.status is Status.RUNNING and world.time - t0 < TRIAL_CAP_S:
        p = world.ball_state().position
        # The ball as the engine gives it: where it lies now (a brushed ball moves the pose).
        game = GameObservation(_observe(world), (float(p[0]), float(p[1])))
        world.set_targets(WALKER, kicker.step(game))
        world.step(substeps)
        # As the engine: the approach ends at the foot's first touch in the kick phase.
        new = [t for t in world.touches[n_touch:] if t.robot == WALKER]
        n_touch = len(world.touches)
        if new and kicker.phase == "kick":
            touch = new[0].first_time
            break
    fell = _fell(world, kicker)
    return TrialResult(
        kind="approach",
        distance_m=math.hypot(ball[0] - start[0], ball[1] - start[1]),
        turn_rad=float(approach_turn(start[0], start[1], ball[0], ball[1], 0.0)),
        time_s=(touch if touch is not None else world.time) - t0,
        reached=touch is not None and not fell,
        fell=fell,
        trial=trial,
    )


@dataclass(frozen=True)
class FitReport:
    """A fitted walk model's parameters and how well it fits.

    Attributes:
        overhead_s, speed_m_s, turn_s_per_rad, detour_s, walk_s: the model
            (kickplan.walkmodel).
        n: approaches fitted.
        rms_s: root-mean-square residual [s].
        median_abs_s: median |residual| [s].
        max_abs_s: largest |residual| [s].
        r2: coefficient of determination.
        predicted_s: the model's time of each fitted approach [s].
    """

    overhead_s: float
    speed_m_s: float
    turn_s_per_rad: float
    detour_s: float
    walk_s: float
    n: int
    rms_s: float
    median_abs_s: float
    max_abs_s: float
    r2: float
    predicted_s: tuple[float, ...]

    def model(self, source: str = "fit"):
        """The fitted :class:`kickplan.walkmodel.WalkModel`."""
        from kickplan.walkmodel import WalkModel

        return WalkModel(
            speed_m_s=self.speed_m_s,
            overhead_s=self.overhead_s,
            turn_s_per_rad=self.turn_s_per_rad,
            detour_s=self.detour_s,
            walk_s=self.walk_s,
            source=source,
        )


def _nnls(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Least squares with x >= 0 for a handful of columns: the best feasible solution
    over every set of free columns (2^k small solves, exact for k <= 5)."""
    k = a.shape[1]
    best, best_x = math.inf, np.zeros(k)
    for free in itertools.product((False, True), repeat=k):
        cols = [i for i in range(k) if free[i]]
        x = np.zeros(k)
        if cols:
            sol, *_ = np.linalg.lstsq(a[:, cols], b, rcond=None)
            if np.any(sol < 0):
                continue
            x[cols] = sol
        r = float(np.sum((a @ x - b) ** 2))
        if r < best - 1e-12:
            best, best_x = r, x
    return best_x


#: Residual [s] below which the robust fit weighs an approach as a least-squares one.
ROBUST_SCALE_S = 0.5
#: Reweighting rounds of the robust fit (it settles in far fewer on the calibration).
ROBUST_ROUNDS = 50


def fit_walk_model(
    distances_m: Sequence[float],
    turns_rad: Sequence[float],
    times_s: Sequence[float],
    robust: bool = True,
    max_speed_m_s: float | None = None,
) -> FitReport:
    """Fit kickplan.walkmodel's t = overhead + d / speed + turn_s_per_rad * |turn| +
    detour_s * [|turn| > π/2] + walk_s * [not at the kick pose] (every coefficient
    >= 0) by least squares.

    ``robust`` (the default) reweights the least squares by 1 / max(|residual|,
    :data:`ROBUST_SCALE_S`) until it settles, which minimises the absolute errors
    (a median fit): a few approaches that stall for 10-20 s more than their like
    (the walk stopping short of the kick pose and re-planning) then do not lift
    every other prediction, as they do in plain least squares (measured on the
    shipped calibration: leave-one-out median |error| 2.28 s robust, 3.17 s plain).

    ``max_speed_m_s`` bounds the walking speed (the time per metre from below): the
    calibration passes the speed the robot really walked straight ahead, so that the
    fit cannot explain the approaches with a speed the walk never reached (within
    0.25-2.5 m the approach time barely grows with distance once the turn is known,
    and an unbounded fit then puts every second into the overhead).

    Raises:
        kickplan.errors.WalkModelError: fewer than 4 approaches, or no positive
            time per metre in the fit (the times do not grow with distance).
    """
    from kickplan.errors import WalkModelError

    d = np.asarray(distances_m, dtype=float)
    turn = np.abs(np.asarray(turns_rad, dtype=float))
    t = np.asarray(times_s, dtype=float)
    if d.size < 4:
        raise WalkModelError("trials", f"a fit needs at least 4 approaches, got {d.size}")
    from kickplan.walkmodel import AT_POSE_M, AT_POSE_RAD

    detour = (turn > 0.5 * math.pi).astype(float)
    walks = ((d > AT_POSE_M) | (turn > AT_POSE_RAD)).astype(float)
    a = np.column_stack([np.ones_like(d), d, turn, detour, walks])
    # Time per metre = floor + a free non-negative part: fit what the floor leaves.
    floor = 0.0 if max_speed_m_s is None else 1.0 / float(max_speed_m_s)
    y = t - floor * d
    x = _nnls(a, y)
    if robust:
        for _ in range(ROBUST_ROUNDS):
            w = 1.0 / np.sqrt(np.maximum(np.abs(y - a @ x), ROBUST_SCALE_S))
            nx = _nnls(a * w[:, None], y * w)
            if np.allclose(nx, x, rtol=0.0, atol=1e-9):
                break
            x = nx
    x[1] += floor
    overhead, s_per_m, turn_s, detour_s, walk_s = (float(v) for v in x)
    if s_per_m <= 0:
        raise WalkModelError(
            "trials", "the approach times do not grow with distance: no walking speed to fit"
        )
    pred = a @ x
    res = t - pred
    ss_tot = float(np.sum((t - t.mean()) ** 2))
    return FitReport(
        overhead_s=overhead,
        speed_m_s=1.0 / s_per_m,
        turn_s_per_rad=turn_s,
        detour_s=detour_s,
        walk_s=walk_s,
        n=int(d.size),
        rms_s=float(np.sqrt(np.mean(res**2))),
        median_abs_s=float(np.median(np.abs(res))),
        max_abs_s=float(np.max(np.abs(res))),
        r2=float(1.0 - np.sum(res**2) / ss_tot) if ss_tot > 0 else 1.0,
        predicted_s=tuple(float(v) for v in pred),
    )
