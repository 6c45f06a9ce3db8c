"""The grass: ball–turf rolling resistance and bounce, and the robots' foot friction.

A rolling ball on turf decelerates at a roughly constant rate (B-Human models
0.30–0.35 m/s², a Webots calibration measured about 0.57 m/s²). MuJoCo models
this with a condim-6 contact whose rolling coefficient μr [m] is a length: for
rolling without slip, a ball with k = I/(m r²) decelerates at

    a = μr g / (r (1 + k)),

so the hollow shell (k = 2/3) needs μr = (5/3) a r / g. The elliptic friction
cone is required: the pyramidal one leaves a persistent slip and 6–21 % less
deceleration (measured, see the project's physics notes).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from kickplan.errors import InvalidInput
from sim_mujoco import names

__all__ = ["TurfConfig", "rolling_coefficient", "SHELL_K", "add_ball_turf_contact"]

#: I / (m r²) of a thin spherical shell.
SHELL_K = 2.0 / 3.0


def rolling_coefficient(
    deceleration: float, radius: float, gravity: float = 9.81, k: float = SHELL_K
) -> float:
    """μr [m] that makes a ball of ``radius`` [m] roll to rest at ``deceleration`` [m/s²]."""
    if not (math.isfinite(deceleration) and deceleration > 0):
        raise InvalidInput("deceleration", f"must be > 0 m/s², got {deceleration!r}")
    return deceleration * radius * (1.0 + k) / gravity


@dataclass(frozen=True)
class TurfConfig:
    """Turf contact parameters.

    Attributes:
        deceleration: target rolling deceleration of the ball [m/s²] (default 0.5,
            the planner's default; must be > 0).
        ball_friction: sliding friction ball–turf; it ends the slide phase of a kick.
        ball_spin_friction: torsional friction ball–turf [m].
        bounce_stiffness, bounce_damping: the ball–turf spring–damper
            (``solref = -stiffness -damping``, [1/s²], [1/s]). The default gives a
            coefficient of restitution of about 0.5: dropped from 2 m, the ball
            rebounds to about 0.5 m, with about 2 cm of penetration at impact.
        foot_friction: sliding friction of every robot contact with the turf (the
            turf geom's priority makes it win over the robot's own value).
        rgba_light, rgba_dark: the two greens of the mowing stripes.
        stripe_width: width of one mowing stripe across x [m].
    """

    deceleration: float = 0.5
    ball_friction: float = 0.8
    ball_spin_friction: float = 0.005
    bounce_stiffness: float = 5.0e4
    bounce_damping: float = 98.0
    foot_friction: float = 1.0
    rgba_light: tuple[float, float, float, float] = (0.20, 0.52, 0.20, 1.0)
    rgba_dark: tuple[float, float, float, float] = (0.17, 0.45, 0.17, 1.0)
    stripe_width: float = 0.5

    def __post_init__(self) -> None:
        if isinstance(self.deceleration, bool) or not (
            isinstance(self.deceleration, int | float)
            and math.isfinite(self.deceleration)
            and self.deceleration > 0
        ):
            raise InvalidInput("deceleration", f"must be > 0 m/s², got {self.deceleration!r}")
        for key in (
            "ball_friction",
            "ball_spin_friction",
            "bounce_stiffness",
            "bounce_damping",
            "foot_friction",
            "stripe_width",
        ):
            v = getattr(self, key)
            if not (math.isfinite(v) and v > 0):
                raise InvalidInput(f"turf.{key}", f"must be > 0, got {v!r}")


def add_ball_turf_contact(spec, turf: TurfConfig, ball_radius: float) -> None:
    """Replace the generic ball–turf contact by one explicit condim-6 pair.

    The generic contact would mix the ball's and the turf's parameters; an
    excluded body pair plus an explicit ``<pair>`` gives the ball exactly the
    rolling resistance and bounce computed here. Needs the elliptic cone
    (set by :func:`sim_mujoco.scene.configure_options`).
    """
    mu_r = rolling_coefficient(turf.deceleration, ball_radius)
    spec.add_exclude(bodyname1=names.TURF_BODY, bodyname2=names.BALL_BODY)
    spec.add_pair(
        name="ball_turf",
        geomname1=names.TURF_GEOM,
        geomname2=names.BALL_GEOM,
        condim=6,
        friction=[turf.ball_friction, turf.ball_friction, turf.ball_spin_friction, mu_r, mu_r],
        solref=[-turf.bounce_stiffness, -turf.bounce_damping],
    )
