"""The MuJoCo game runner: plan, walk, kick and roll under physics until the game ends.

One game (:func:`play`):

1. **Decide** from the true state read from the simulator (perfect perception,
   ground truth: ball centre, trunks of the robots that have not fallen): the
   ``planning`` strategy plans with A* (our closest robot
   kicks; ``no_path`` ends the game with its own cause), the other strategies
   are ``kickplan evaluate``'s policies. The planner is given the kick length
   the robot really reaches: the requested one, or, when the kick table does
   not reach it, the longest it does (rounded down to the grid), said in the
   record's ``kick_length_note``.
2. **Approach**: the kicker runs ``controllers.ApproachAndKick`` (walk to the
   kick pose behind the ball, turned by the table's mean direction error, then
   the kick at the table's strength for the planned edge length); opponents
   run ``GoToBall`` (chasers) and ``Goalkeeper``; team-mates walk
   (``GoToPose``) to where the plan expects the next kick. An opponent that
   touches the ball, or comes within ``PHYSICS_REACH`` of it before our kicker
   does, intercepts.
3. **Roll**: from the foot's first contact, the ball's centre is sampled at
   ``record_hz`` until it stops, another robot touches it, it scores or leaves
   the field, or the time cap.

Nothing is moved by hand: robots and ball move only through servos, contacts
and gravity. The world's own checks turn MuJoCo warnings and non-finite states
into :class:`~sim_mujoco.errors.PhysicsUnstable`, which the executor records
as an ``error`` game.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from kickplan.errors import KickplanError
from kickplan.planner import Planner
from kickplan.timing import Trajectory
from sim_mujoco.names import team_of
from sim_mujoco.validate.config import ValidateConfig
from sim_mujoco.validate.execute import GameOutput, first_reacher
from sim_mujoco.validate.games import GameSpec

if TYPE_CHECKING:
    from sim_mujoco.validate.video import GameVideo

__all__ = [
    "play",
    "PhysicsGame",
    "KickDecision",
    "KickTurn",
    "usable_kick_length",
    "PHYSICS_REACH",
    "ControllerTimeout",
    "WallLimit",
]

#: A robot "has" the ball in physics when its trunk is within this distance of the
#: ball's centre [m]: the stand-off from which the kid-size robot kicks (its kick
#: pose puts the feet centre about 0.31 m from the ball; GoToBall stops at 0.35 m).
PHYSICS_REACH = 0.40
#: The ball has stopped when slower than this [m/s] ...
STOP_SPEED = 0.02
#: ... for this long [s].
STOP_HOLD = 0.25
#: A chaser's walk is sent to the ball again once the ball is this far [m] from where
#: the chaser last aimed.
CHASE_RETARGET = 0.15
#: The goalkeeper's line in the 2D rules and in physics: this far in front of its goal line [m].
GOALKEEPER_DEPTH = 0.2


class ControllerTimeout(KickplanError):
    """A behaviour ended as ``timed_out`` (the approach or the kick ran past its limit)."""


class WallLimit(KickplanError):
    """The game ran past the run's wall-clock limit per game."""


def usable_kick_length(
    requested: float, shortest: float, longest: float
) -> tuple[float, str | None]:
    """The kick length to plan with [m], and a note when it is not the requested one."""
    if requested > longest:
        used = math.floor(longest * 10.0) / 10.0
        return used, (
            f"the robot's kick table reaches at most {longest:.2f} m: planned with {used:g} m "
            f"kicks instead of {requested:g} m"
        )
    if requested < shortest:
        used = math.ceil(shortest * 10.0) / 10.0
        return used, (
            f"the robot's kick table reaches no less than {shortest:.2f} m: planned with "
            f"{used:g} m kicks instead of {requested:g} m"
        )
    return requested, None


@dataclass(frozen=True)
class KickDecision:
    """One kick to play: who kicks, where to, and what the 2D model expects of it.

    Attributes:
        kicker: the robot that kicks (``ours_<i>``).
        direction: kick direction in the field frame [rad].
        length: planned edge length ℓ [m] (the kick table's strength is looked up for it).
        travelled: how far the ball travels along the edge before it ends [m]
            (less than ``length`` for a shot that crosses the goal line).
        planned_time: the ball model's time for ``travelled`` [s].
        planned_approach: the planner's approach time of the kicker [s].
        plan: the plan (``Plan.to_dict()``) when the ``planning`` strategy decided, else None.
        next_spots: where free team-mates wait for the next kicks: (x [m], y [m], heading [rad]).
    """

    kicker: str
    direction: float
    length: float
    travelled: float
    planned_time: float
    planned_approach: float
    plan: dict[str, Any] | None
    next_spots: list[tuple[float, float, float]] = field(default_factory=list)


@dataclass(frozen=True)
class KickTurn:
    """What one kick did under physics (:meth:`PhysicsGame.play_turn`).

    Attributes:
        approach: the approach's end (``event``: ``contact``, ``miss``,
            ``interception``, ``fall``, ``ball``, ``time_cap``; with ``time`` [s] and
            the event's details).
        roll: the roll after the foot's contact (``ended_by``, ``toucher``,
            ``trajectory``, ``time``), or None when the approach ended the turn.
        robots_at_contact: positions [m] of the robots still up at the contact, or None.
        outcome: how the game ends with this kick (``goal``, ``interception``,
            ``fall``, ``out``, ``timeout``), or None when it goes on.
        cause: the outcome's cause; when the game goes on, ``rest``, ``touch`` (a
            team-mate stopped the ball) or ``miss`` (the foot never touched the ball).
    """

    approach: dict[str, Any]
    roll: dict[str, Any] | None
    robots_at_contact: dict[str, list[float]] | None
    outcome: str | None
    cause: str


class PhysicsGame:
    """One game staged in MuJoCo (settled, ball at rest), played kick by kick.

    :meth:`run` plays it to its end with the spec's strategy; :meth:`decide` and
    :meth:`play_turn` are one turn of that loop, for callers that take the
    decisions themselves (``KickPlanMujoco-v0``).
    """

    def __init__(self, spec: GameSpec, config: ValidateConfig) -> None:
        from controllers import KickTable
        from controllers.behaviours import (
            ApproachAndKick,
            ApproachTimeouts,
            Goalkeeper,
            GoToBall,
            GoToPose,
        )
        from controllers.kick import KickController
        from sim_mujoco.runner import controller_observation
        from sim_mujoco.scene import SceneConfig
        from sim_mujoco.world import World

        self.spec = spec
        self.config = config
        self.scenario = spec.scenario_value()
        self.field = self.scenario.field
        self.table = KickTable.load(config.kick_table)
        self.length, self.length_note = usable_kick_length(
            spec.kick_length, self.table.shortest, self.table.longest
        )
        self.planner = Planner((self.length,), config.params, self.field, config.heuristic)
        self.policy = None
        if spec.strategy != "planning":
            from sim_mujoco.validate.twod import policy_for

            self.policy = policy_for(spec.strategy, self.length, config, self.scenario)
        self.world = World.from_scenario(self.scenario, SceneConfig(timestep=config.physics_dt))
        self.observe = controller_observation
        w = self.world
        self.ours = [n for n in w.robot_names if n.startswith("ours")]
        self.theirs = [n for n in w.robot_names if n.startswith("theirs")]
        gk = self.scenario.opponent_goalkeeper
        self.goalkeeper = f"theirs_{gk}" if gk is not None else None
        from sim_mujoco.validate.walking import HorizonWalk

        # (controllers.placo_model silences placo's head-camera warning per robot model.)
        self.walks = {n: HorizonWalk() for n in w.robot_names}
        kicks = {n: KickController() for n in self.ours}
        self.dt = self.walks[w.robot_names[0]].config.control_dt
        self.substeps = max(1, round(self.dt / w.timestep))
        self.dt = self.substeps * w.timestep
        timeouts = ApproachTimeouts(approach=config.approach_timeout)
        self._kickers = {
            n: ApproachAndKick(
                walk=self.walks[n],
                kick=kicks[n],
                table=self.table,
                timeouts=timeouts,
                field=self.field,
            )
            for n in self.ours
        }
        # Team-mates wait where they were sent for as long as the game lasts.
        self._goto = {
            n: GoToPose(walk=self.walks[n], timeout=math.inf, field=self.field) for n in self.ours
        }
        self.behaviour: dict[str, Any] = {}
        self.mode: dict[str, str] = {}
        for n in self.theirs:
            if n == self.goalkeeper:
                keeper = Goalkeeper(
                    walk=self.walks[n],
                    goal_x=self.field.half_length,
                    line_offset=GOALKEEPER_DEPTH,
                    max_y=self.field.goal_half_width - 0.3,
                )
                keeper.reset(self.observe(w, n))
                self.behaviour[n], self.mode[n] = keeper, "keeper"
            else:
                chaser = GoToBall(walk=self.walks[n], timeout=1e9, retarget=CHASE_RETARGET)
                chaser.reset(self.observe(w, n))
                self.behaviour[n], self.mode[n] = chaser, "chase"
        for n in self.ours:
            hold = self._goto[n]
            s = w.robot_state(n)
            hold.reset(self.observe(w, n), self._pose(s.position[0], s.position[1], s.heading))
            self.behaviour[n], self.mode[n] = hold, "hold"
        self.fallen: dict[str, float] = {}  # robot -> simulated time of its fall [s]
        self.fall_detector: dict[str, str] = {}  # robot -> "world" or "controller"
        self.possession_time = 0.0
        self.t_wall0 = time.perf_counter()
        self.video: GameVideo | None = None

    # ---------------------------------------------------------------- helpers
    @staticmethod
    def _pose(x: float, y: float, yaw: float):
        from controllers import Pose2D

        return Pose2D(float(x), float(y), float(yaw))

    def ball(self) -> tuple[float, float]:
        p = self.world.ball_state().position
        return (p[0], p[1])

    def xy(self, name: str) -> tuple[float, float]:
        p = self.world.robot_state(name).position
        return (p[0], p[1])

    def active(self, names: list[str]) -> list[str]:
        return [n for n in names if n not in self.fallen]

    def positions(self) -> dict[str, list[float]]:
        return {n: list(self.xy(n)) for n in self.world.robot_names if n not in self.fallen}

    # ---------------------------------------------------------------- video
    def start_video(self) -> None:
        from sim_mujoco.validate.video import GameVideo

        w = self.world
        self.video = GameVideo(w.model, w.data, self.spec.game_id, self.config.video_fps)

    def frame(self) -> None:
        if self.video is not None:
            self.video.maybe_add(self.world.time)

    def finish_video(self) -> tuple[bytes | None, str]:
        if self.video is None:
            return None, "mp4"
        return self.video.finish()

    # ---------------------------------------------------------------- stepping
    def tick(self, after_step=None) -> None:
        """One control period: every behaviour's targets, then the physics steps.

        ``after_step()``, if given, runs after every physics step (trajectory sampling).
        """
        w = self.world
        ball = self.ball()
        for n in w.robot_names:
            b = self.behaviour[n]
            obs = self.observe(w, n)
            mode = self.mode[n]
            if mode in ("chase", "keeper"):
                if mode == "chase" and b.status.value == "done" and b.ball_moved(ball):
                    b.reset(obs)  # it had reached the ball, which has gone since: chase again
                q = b.step(obs, ball)
            elif mode == "kick":
                q = b.step(obs, ball if b.phase == "approach" else None)
            else:
                q = b.step(obs)
            w.set_targets(n, q)
        if after_step is None:
            w.step(self.substeps)
        else:
            for _ in range(self.substeps):
                w.step(1)
                after_step()
        for n in w.robot_names:
            if n in self.fallen:
                continue
            # Two detectors: the world's (trunk past 1 rad or sunk to half height) and the
            # behaviour's own (trunk past 0.8 rad), after which the controller gives up
            # and holds its joints. Either one takes the robot out of the game.
            if w.is_fallen(n):
                self.fallen[n], self.fall_detector[n] = w.time, "world"
            elif self.behaviour[n].status.value == "fell":
                self.fallen[n], self.fall_detector[n] = w.time, "controller"
        ball = self.ball()
        if any(
            math.hypot(ball[0] - x, ball[1] - y) <= PHYSICS_REACH
            for x, y in (self.xy(n) for n in self.active(self.ours))
        ):
            self.possession_time += self.dt
        self.frame()
        limit = self.config.wall_limit
        if limit is not None and time.perf_counter() - self.t_wall0 > limit:
            raise WallLimit(f"game ran past the wall-clock limit of {limit:g} s")

    # ---------------------------------------------------------------- decisions
    def decide(self) -> KickDecision | None:
        ball = self.ball()
        mates = self.active(self.ours)
        opps = self.active(self.theirs)
        mates_xy = [self.xy(n) for n in mates]
        opps_xy = [self.xy(n) for n in opps]
        v = self.config.params.robot_speed
        plan = self.planner.plan(ball, mates_xy, opps_xy)
        if self.spec.strategy == "planning":
            if not plan.ok:
                return None
            k0 = plan.kicks[0]
            kicker = mates[plan.kicker]
            spots = []
            for k in plan.kicks[1:]:
                spots.append((k.from_xy[0], k.from_xy[1], k.direction_rad))
            return KickDecision(
                kicker=kicker,
                direction=k0.direction_rad,
                length=k0.length,
                travelled=k0.travelled,
                planned_time=self.config.params.ball_model.travel_time(k0.length, k0.travelled),
                planned_approach=math.hypot(
                    mates_xy[plan.kicker][0] - k0.from_xy[0],
                    mates_xy[plan.kicker][1] - k0.from_xy[1],
                )
                / v,
                plan=plan.to_dict(),
                next_spots=spots,
            )
        from kickplan.game.simulator import GameState

        d = [math.hypot(x - ball[0], y - ball[1]) for x, y in mates_xy]
        i = int(np.argmin(d))
        gk = opps.index(self.goalkeeper) if self.goalkeeper in opps else None
        state = GameState(
            ball=ball,
            teammates=np.array(mates_xy),
            opponents=np.array(opps_xy).reshape(-1, 2),
            goalkeeper=gk,
            kicker=i,
            time=self.world.time,
            kicks=0,
        )
        assert self.policy is not None
        direction, length = self.policy(state)
        end = (ball[0] + length * math.cos(direction), ball[1] + length * math.sin(direction))
        travelled = length
        hx = self.field.half_length
        if end[0] > hx and math.cos(direction) > 0:
            travelled = (hx - ball[0]) / math.cos(direction)
        return KickDecision(
            kicker=mates[i],
            direction=float(direction),
            length=float(length),
            travelled=float(min(travelled, length)),
            planned_time=self.config.params.ball_model.travel_time(length, min(travelled, length)),
            planned_approach=d[i] / v,
            plan=None,
            next_spots=[self._spot_in_field(end)],
        )

    def _spot_in_field(self, end: tuple[float, float]) -> tuple[float, float, float]:
        """Where a team-mate waits for a policy's kick ending at ``end``: the end, pulled
        inside the field (a shot's end lies past the goal line), facing the goal centre."""
        f = self.field
        x = min(max(end[0], -f.half_length), f.half_length - 0.5)
        y = min(max(end[1], -f.half_width), f.half_width)
        return (x, y, math.atan2(-y, f.half_length - x))

    def assign(self, dec: KickDecision) -> None:
        """Behaviours for this kick: the kicker kicks, team-mates go where the next kicks start."""
        w = self.world
        ball = self.ball()
        for n in self.ours:
            if n in self.fallen:
                continue
            obs = self.observe(w, n)
            if n == dec.kicker:
                kicker = self._kickers[n]
                length = min(max(dec.length, self.table.shortest), self.table.longest)
                kicker.reset(obs, ball, dec.direction, length=length)
                self.behaviour[n], self.mode[n] = kicker, "kick"
        free = [n for n in self.active(self.ours) if n != dec.kicker]
        for x, y, heading in dec.next_spots[: len(free)]:
            # The closest free team-mate waits 0.35 m behind the spot, facing the next kick.
            n = min(free, key=lambda m: math.hypot(self.xy(m)[0] - x, self.xy(m)[1] - y))
            free.remove(n)
            target = self._pose(x - 0.35 * math.cos(heading), y - 0.35 * math.sin(heading), heading)
            b = self._goto[n]
            b.reset(self.observe(w, n), target)
            self.behaviour[n], self.mode[n] = b, "goto"
        for n in free:
            if self.mode[n] == "kick":  # the last kicker stands where it is
                b = self._goto[n]
                s = w.robot_state(n)
                b.reset(self.observe(w, n), self._pose(s.position[0], s.position[1], s.heading))
                self.behaviour[n], self.mode[n] = b, "hold"

    # ---------------------------------------------------------------- phases
    def approach(self, kicker: str) -> dict[str, Any]:
        """Run until the kicker's foot touches the ball, or the game ends first."""
        w = self.world
        b = self.behaviour[kicker]
        n_touch = len(w.touches)
        ours_reached = False
        cap = self.config.time_cap
        while True:
            before = self.ball()
            self.tick()
            ball = self.ball()
            for t in w.touches[n_touch:]:
                if t.robot == kicker and b.phase == "kick":
                    return {"event": "contact", "time": t.first_time, "ball": before}
                if t.robot.startswith("theirs"):
                    return {
                        "event": "interception",
                        "cause": "touch",
                        "robot": t.robot,
                        "time": t.first_time,
                    }
            n_touch = len(w.touches)
            kx, ky = self.xy(kicker)
            ours_reached = ours_reached or math.hypot(ball[0] - kx, ball[1] - ky) <= PHYSICS_REACH
            if not ours_reached:
                for n in self.active(self.theirs):
                    x, y = self.xy(n)
                    if math.hypot(ball[0] - x, ball[1] - y) <= PHYSICS_REACH:
                        return {
                            "event": "interception",
                            "cause": "reached",
                            "robot": n,
                            "time": w.time,
                        }
            status = w.ball_status()
            if status != "in_play":
                return {"event": "ball", "status": status, "time": w.time}
            if kicker in self.fallen or b.status.value == "fell":
                return {"event": "fall", "robot": kicker, "time": w.time}
            if b.status.value == "timed_out":
                raise ControllerTimeout(
                    f"{kicker}'s approach-and-kick timed out in phase {b.phase}"
                )
            if b.status.value == "done":
                return {"event": "miss", "time": w.time}
            if w.time >= cap:
                return {"event": "time_cap", "time": w.time}

    def roll(
        self, kicker: str, contact_time: float, ball_at_contact: tuple[float, float]
    ) -> dict[str, Any]:
        """Sample the ball from the contact until it stops, is touched by another robot, or ends.

        The first sample (t = 0) is the ball where it lay when the foot touched it
        (it had not moved yet); then one sample every ``1 / record_hz`` of
        simulated time, on physics steps.
        """
        w = self.world
        period = 1.0 / self.config.record_hz
        ts, xs, ys = [0.0], [ball_at_contact[0]], [ball_at_contact[1]]

        def sample() -> None:
            t = w.time - contact_time
            if t + 1e-9 >= ts[-1] + period:
                bx, by = self.ball()
                ts.append(t)
                xs.append(bx)
                ys.append(by)

        sample()
        n_touch = len(w.touches)
        still_since: float | None = None
        cap = self.config.time_cap
        ended, toucher = "rest", None
        while True:
            self.tick(after_step=sample)
            for t in w.touches[n_touch:]:
                if t.robot != kicker:
                    ended, toucher = "touch", t.robot
            n_touch = len(w.touches)
            if toucher is not None:
                break
            status = w.ball_status()
            if status != "in_play":
                ended = {"goal_opponent": "goal", "goal_own": "own_goal"}.get(status, "out")
                break
            if w.ball_state().speed < STOP_SPEED:
                still_since = w.time if still_since is None else still_since
                if w.time - still_since >= STOP_HOLD:
                    break
            else:
                still_since = None
            if w.time >= cap:
                ended = "time_cap"
                break
        traj = Trajectory(np.array(ts), np.array(xs), np.array(ys))
        return {"ended_by": ended, "toucher": toucher, "trajectory": traj, "time": w.time}

    def play_turn(self, dec: KickDecision) -> KickTurn:
        """Play ``dec``: assign the behaviours, approach and kick, roll the ball.

        Raises:
            ControllerTimeout: the kicker's approach-and-kick timed out.
            WallLimit: the game ran past the run's wall-clock limit.
        """
        self.assign(dec)
        a = self.approach(dec.kicker)
        event = a["event"]
        if event == "interception":
            return KickTurn(a, None, None, "interception", a["cause"])
        if event == "fall":
            return KickTurn(a, None, None, "fall", f"{a['robot']} fell")
        if event == "time_cap":
            return KickTurn(a, None, None, "timeout", "time_cap")
        if event == "ball":
            ended, why = _ball_outcome(a["status"])
            return KickTurn(a, None, None, ended, self._out_cause() if why == "out" else why)
        if event == "miss":
            return KickTurn(a, None, None, None, "miss")
        at_contact = self.positions()
        r = self.roll(dec.kicker, a["time"], a["ball"])
        outcome: str | None = None
        cause = "rest"
        if r["toucher"] is not None:
            if r["toucher"].startswith("theirs"):
                outcome, cause = "interception", "touch"
            else:
                cause = "touch"
        elif r["ended_by"] == "goal":
            outcome, cause = "goal", "goal"
        elif r["ended_by"] == "out":
            outcome, cause = "out", self._out_cause()
        elif r["ended_by"] == "own_goal":
            outcome, cause = "out", "own_goal"
        elif r["ended_by"] == "time_cap":
            outcome, cause = "timeout", "time_cap"
        return KickTurn(a, r, at_contact, outcome, cause)

    # ---------------------------------------------------------------- the game
    def run(self) -> GameOutput:
        cfg = self.config
        if cfg.video:
            self.start_video()
        kicks: list[dict[str, Any]] = []
        trajectories: dict[int, Trajectory] = {}
        outcome = cause = None
        misses = 0
        try:
            while outcome is None:
                if not self.active(self.ours):
                    outcome, cause = "fall", "all_fallen"
                    break
                t_decide = self.world.time
                dec = self.decide()
                if dec is None:
                    outcome, cause = "no_path", "no_path"
                    break
                ball0 = self.ball()
                turn = self.play_turn(dec)
                a = turn.approach
                if kicks and kicks[-1]["first_reacher"] is None:
                    prev = kicks[-1]
                    if a["event"] == "interception":
                        prev["first_reacher"] = first_reacher(
                            "reach", a["robot"], a["time"] - prev["roll_end"]
                        )
                    elif a["event"] == "contact":
                        prev["first_reacher"] = first_reacher(
                            "reach", dec.kicker, a["time"] - prev["roll_end"]
                        )
                r = turn.roll
                if r is None and turn.cause != "miss":
                    outcome, cause = turn.outcome, turn.cause
                    break
                # (The kicker's side and aim, read here, were fixed when the turn began.)
                kick = self._kick_record(dec, ball0, t_decide)
                if r is None:
                    # The kick ended without the foot touching the ball: re-plan and try again.
                    # The keys every kick carries stay present: the ball did not leave
                    # where it lay ("from" = "rest") and there was no contact to time.
                    here = list(self.ball())
                    kick.update(
                        {
                            "trajectory": None,
                            "ended_by": "miss",
                            "from": here,
                            "rest": here,
                            "approach_s": None,
                        }
                    )
                    kick["first_reacher"] = first_reacher("none")
                    kicks.append(kick)
                    misses += 1
                    if misses >= 3:
                        outcome, cause = "error", "kick_missed_ball"
                    continue
                contact = a["time"]
                kick["contact_time"] = contact
                kick["approach_s"] = contact - t_decide
                kick["from"] = list(a["ball"])
                kick["robots_at_contact"] = turn.robots_at_contact
                trajectories[len(kicks)] = r["trajectory"]
                kick["rest"] = list(self.ball())
                kick["ended_by"] = r["ended_by"]
                kick["touched_by"] = r["toucher"]
                kick["roll_end"] = r["time"]
                kick["roll_s"] = r["time"] - contact
                kick["first_reacher"] = None
                kicks.append(kick)
                if r["toucher"] is not None:
                    kick["first_reacher"] = first_reacher(
                        "reach", r["toucher"], r["time"] - contact
                    )
                elif r["ended_by"] == "goal":
                    kick["first_reacher"] = first_reacher("goal", seconds=kick["roll_s"])
                elif r["ended_by"] in ("out", "own_goal"):
                    kick["first_reacher"] = first_reacher("none")
                outcome, cause = turn.outcome, turn.cause
        finally:
            video, ext = self.finish_video()
        w = self.world
        total = w.time
        record = {
            "outcome": outcome,
            "cause": cause,
            "error": (
                "three kicks in a row ended without the foot touching the ball"
                if cause == "kick_missed_ball"
                else None
            ),
            "success": outcome == "goal",
            "time_s": total,
            "kicks": kicks,
            "possession": self.possession_time / total if total > 0 else None,
            # Physics' definition: one of our standing robots' trunk within this of the ball.
            "possession_radius_m": PHYSICS_REACH,
            # Every robot that fell, ours and theirs: "team" lets the reports count them apart.
            "falls": [
                {"robot": n, "team": team_of(n), "time": t, "detected_by": self.fall_detector[n]}
                for n, t in sorted(self.fallen.items(), key=lambda kv: kv[1])
            ],
            "video_error": self.video.error if self.video is not None else None,
            "kick_length_used": self.length,
            "kick_length_note": self.length_note,
            "physics": {
                "timestep": w.timestep,
                "control_dt": self.dt,
                "reach": PHYSICS_REACH,
                "kick_table": str(
                    self.table.metadata.get("source", "controllers/data/kick_table.json")
                ),
                "kick_table_range_m": [self.table.shortest, self.table.longest],
            },
        }
        return GameOutput(record, trajectories, video, ext)

    def _out_cause(self) -> str:
        x, y = self.ball()
        return "touch_line" if abs(y) > self.field.half_width else "goal_line"

    def _kick_record(
        self, dec: KickDecision, ball0: tuple[float, float], t_decide: float
    ) -> dict[str, Any]:
        p = self.table.plan(min(max(dec.length, self.table.shortest), self.table.longest))
        b = self._kickers[dec.kicker]
        c, s = math.cos(dec.direction), math.sin(dec.direction)
        start = dec.plan["kicks"][0]["from"] if dec.plan else list(ball0)
        return {
            "kicker": dec.kicker,
            "decided_at": t_decide,
            "ball_at_decision": list(ball0),
            "planned_length": dec.length,
            "planned_kick_length": self.length,
            "planned_travelled": dec.travelled,
            "planned_direction_rad": dec.direction,
            "planned_from": list(start),
            "planned_end": [start[0] + c * dec.travelled, start[1] + s * dec.travelled],
            "planned_time_s": dec.planned_time,
            "planned_approach_s": dec.planned_approach,
            "strength": p.strength,
            "side": b.side,
            "aim_rad": b.aim_rad,
            "goalkeeper": self.goalkeeper,
            "goalkeeper_line_x": self.field.half_length - GOALKEEPER_DEPTH,
            "plan": dec.plan,
        }


def _ball_outcome(status: str) -> tuple[str, str]:
    if status == "goal_opponent":
        return "goal", "goal"
    if status == "goal_own":
        return "out", "own_goal"
    return "out", "out"


def play(spec: GameSpec, config: ValidateConfig) -> GameOutput:
    """Play ``spec`` under MuJoCo physics (see the module docstring)."""
    return PhysicsGame(spec, config).run()
