"""The ball: a hollow shell with a free joint (body ``ball``).

The default is the paper's ball, 0.20 m across and 0.37 kg (about a size-3/4
football's mass); KidSize rules use a FIFA size-1 ball (about 0.14 m, 0.205 kg),
which is the same code with other numbers.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from kickplan.errors import InvalidInput
from sim_mujoco import names

__all__ = ["BallConfig", "shell_inertia", "add_ball"]


@dataclass(frozen=True)
class BallConfig:
    """Ball geometry, mass and its contacts with everything but the turf.

    Attributes:
        diameter: [m].
        mass: [kg].
        friction: sliding friction against robots, posts and nets.
        contact_stiffness, contact_damping: the direct spring–damper ``solref``
            (``-stiffness -damping``, [1/s²] and [1/s]) of ball contacts with robots
            and goal posts. The default (1e5, 100) is firm: a foot bounces the ball
            back with restitution about 0.6 and about 7 mm of penetration; MuJoCo's
            default (0.02, 1) is so soft that kicks lose most of their energy.
        rgba: colour multiplying the black-and-white checker texture (which shows spin).
    """

    diameter: float = 0.20
    mass: float = 0.37
    friction: float = 0.5
    contact_stiffness: float = 1.0e5
    contact_damping: float = 100.0
    rgba: tuple[float, float, float, float] = (1.0, 1.0, 1.0, 1.0)

    def __post_init__(self) -> None:
        for key in ("diameter", "mass", "friction", "contact_stiffness", "contact_damping"):
            v = getattr(self, key)
            if not (math.isfinite(v) and v > 0):
                raise InvalidInput(f"ball.{key}", f"must be > 0, got {v!r}")

    @property
    def radius(self) -> float:
        """[m]"""
        return self.diameter / 2.0


def shell_inertia(mass: float, radius: float) -> float:
    """Moment of inertia of a thin spherical shell about any diameter: 2/3 m r² [kg m²]."""
    return 2.0 / 3.0 * mass * radius * radius


def add_ball(spec, ball: BallConfig, position=(0.0, 0.0)):
    """Add the ball body (free joint, explicit shell inertia) resting on the turf at ``position``.

    The geom has priority 2 so that its friction and firm ``solref`` govern its
    contacts with robots (priority 0) and posts; the turf contact is a separate
    explicit pair (see :mod:`sim_mujoco.turf`), and nets (priority 3) override it.
    """
    import mujoco

    r = ball.radius
    body = spec.worldbody.add_body(name=names.BALL_BODY, pos=[position[0], position[1], r])
    body.add_freejoint(name=names.BALL_JOINT)
    # Explicit inertia: a geom's default inertia would be a solid sphere (2/5 m r²).
    body.explicitinertial = True
    body.mass = ball.mass
    i = shell_inertia(ball.mass, r)
    body.inertia = [i, i, i]
    body.ipos = [0.0, 0.0, 0.0]
    spec.add_texture(
        name="ball",
        type=mujoco.mjtTexture.mjTEXTURE_CUBE,
        builtin=mujoco.mjtBuiltin.mjBUILTIN_CHECKER,
        rgb1=[0.95, 0.95, 0.95],
        rgb2=[0.08, 0.08, 0.08],
        width=64,
        height=64,
    )
    mat = spec.add_material(name="ball", rgba=list(ball.rgba), specular=0.3, shininess=0.5)
    mat.textures[mujoco.mjtTextureRole.mjTEXROLE_RGB] = "ball"
    body.add_geom(
        name=names.BALL_GEOM,
        type=mujoco.mjtGeom.mjGEOM_SPHERE,
        size=[r, 0.0, 0.0],
        material="ball",
        condim=3,
        priority=2,
        friction=[ball.friction, 0.005, 0.0001],
        solref=[-ball.contact_stiffness, -ball.contact_damping],
    )
    return body
