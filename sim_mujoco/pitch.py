"""The field built from :class:`kickplan.field.Field`: turf, lines, goals, cameras, lights.

Layout, in the field frame (SPEC section 1):

* ``turf``: a static body holding the ground plane, which covers the field and
  its border strip (for collisions the plane is infinite).
* ``markings``: a static body with the draw-only geoms (``contype = conaffinity
  = 0``): mowing stripes, white lines a few millimetres thick centred on the
  nominal line coordinates, and the floor around the border.
* ``goal_opponent`` (x > 0) and ``goal_own`` (x < 0): static bodies with two
  posts and a crossbar (hard collision geoms) and a net (back, sides and roof:
  collision boxes with a soft, strongly damped contact that stops the ball).
  The inner edges of the posts are ``goal_width`` apart and the posts stand on
  the goal line.
* Cameras ``broadcast`` (side view from the grandstand) and ``top`` (straight
  down, the whole field and border in view).

``python -m sim_mujoco.model_files`` regenerates ``models/field/field.xml`` from it.
"""

from __future__ import annotations

import math

from kickplan.field import DEFAULT_FIELD, Field
from sim_mujoco import names
from sim_mujoco.turf import TurfConfig

__all__ = ["add_pitch", "field_spec", "POST_RADIUS", "LINE_HEIGHT", "CIRCLE_SEGMENTS"]

POST_RADIUS = 0.05  # [m] KidSize goal posts are 0.1 m across
LINE_HEIGHT = 0.002  # [m] thickness of painted lines; they never touch anything
STRIPE_HEIGHT = 0.001  # [m] mowing stripes lie under the lines
NET_HALF_THICKNESS = 0.02  # [m] thick enough that a fast ball cannot tunnel through
CIRCLE_SEGMENTS = 48  # straight pieces of the centre circle
#: Nets: a soft, over-damped spring–damper (ζ ≈ 1.1) so the ball drops instead of bouncing out.
NET_SOLREF = (-2.0e4, -300.0)

_WHITE = [0.95, 0.95, 0.95, 1.0]


def _defaults(spec):
    import mujoco

    line = spec.add_default("field_line", spec.default)
    line.geom.type = mujoco.mjtGeom.mjGEOM_BOX
    line.geom.contype = 0
    line.geom.conaffinity = 0
    line.geom.group = 2
    line.geom.rgba = _WHITE
    frame = spec.add_default("goal_frame", spec.default)
    frame.geom.type = mujoco.mjtGeom.mjGEOM_CYLINDER
    frame.geom.rgba = _WHITE
    frame.geom.group = 0
    net = spec.add_default("goal_net", spec.default)
    net.geom.type = mujoco.mjtGeom.mjGEOM_BOX
    net.geom.rgba = [0.9, 0.9, 0.9, 0.35]
    net.geom.priority = 3
    net.geom.solref = list(NET_SOLREF)
    net.geom.friction = [0.8, 0.005, 0.0001]
    return line, frame, net


def _line(body, d, name, x0, y0, x1, y1, width):
    """A straight line of ``width`` [m] from (x0, y0) to (x1, y1), ends squared off."""
    length = math.hypot(x1 - x0, y1 - y0)
    yaw = math.atan2(y1 - y0, x1 - x0)
    body.add_geom(
        name=name,
        default=d,
        size=[length / 2.0 + width / 2.0, width / 2.0, LINE_HEIGHT / 2.0],
        pos=[(x0 + x1) / 2.0, (y0 + y1) / 2.0, STRIPE_HEIGHT + LINE_HEIGHT / 2.0],
        quat=[math.cos(yaw / 2.0), 0.0, 0.0, math.sin(yaw / 2.0)],
    )


def _lines(body, d, f: Field) -> None:
    hl, hw, w = f.half_length, f.half_width, f.line_width
    _line(body, d, "line_touch_left", -hl, hw, hl, hw, w)
    _line(body, d, "line_touch_right", -hl, -hw, hl, -hw, w)
    _line(body, d, "line_goal_own", -hl, -hw, -hl, hw, w)
    _line(body, d, "line_goal_opponent", hl, -hw, hl, hw, w)
    _line(body, d, "line_halfway", 0.0, -hw, 0.0, hw, w)
    for side, sx in (("own", -1.0), ("opponent", 1.0)):
        for area, length, width in (
            ("goal_area", f.goal_area_length, f.goal_area_width),
            ("penalty_area", f.penalty_area_length, f.penalty_area_width),
        ):
            x_in = sx * (hl - length)
            _line(body, d, f"line_{area}_{side}_front", x_in, -width / 2, x_in, width / 2, w)
            _line(body, d, f"line_{area}_{side}_left", sx * hl, width / 2, x_in, width / 2, w)
            _line(body, d, f"line_{area}_{side}_right", sx * hl, -width / 2, x_in, -width / 2, w)
        # Penalty mark: a small cross, as in the KidSize rules.
        xm = sx * (hl - f.penalty_mark_distance)
        mark = 0.05  # [m] half-length of each arm
        _line(body, d, f"mark_penalty_{side}_x", xm - mark, 0.0, xm + mark, 0.0, w)
        _line(body, d, f"mark_penalty_{side}_y", xm, -mark, xm, mark, w)
    _line(body, d, "mark_centre", -0.05, 0.0, 0.05, 0.0, w)
    radius = f.centre_circle_diameter / 2.0
    step = 2.0 * math.pi / CIRCLE_SEGMENTS
    # Each chord is lengthened so neighbouring pieces overlap instead of leaving notches.
    for k in range(CIRCLE_SEGMENTS):
        a0, a1 = k * step, (k + 1) * step
        _line(
            body,
            d,
            f"line_centre_circle_{k}",
            radius * math.cos(a0),
            radius * math.sin(a0),
            radius * math.cos(a1),
            radius * math.sin(a1),
            w,
        )


def _stripes(body, f: Field, turf: TurfConfig) -> None:
    import mujoco

    count = max(1, round(f.length / turf.stripe_width))
    width = f.length / count
    for k in range(0, count, 2):
        x = -f.half_length + width * (k + 0.5)
        body.add_geom(
            name=f"stripe_{k}",
            type=mujoco.mjtGeom.mjGEOM_BOX,
            size=[width / 2.0, f.half_width, STRIPE_HEIGHT / 2.0],
            pos=[x, 0.0, STRIPE_HEIGHT / 2.0],
            contype=0,
            conaffinity=0,
            group=2,
            rgba=list(turf.rgba_dark),
        )


def _goal(spec, frame_d, net_d, f: Field, side: str, sx: float) -> None:
    import mujoco

    body = spec.worldbody.add_body(name=names.goal_name(side))
    r = POST_RADIUS
    y_post = f.goal_half_width + r
    x_line = sx * f.half_length
    h = f.goal_height
    for label, y in (("left", y_post), ("right", -y_post)):
        body.add_geom(
            name=f"{names.goal_name(side)}_post_{label}",
            default=frame_d,
            size=[r, (h + r) / 2.0, 0.0],
            pos=[x_line + sx * r, y, (h + r) / 2.0],
        )
    body.add_geom(
        name=f"{names.goal_name(side)}_crossbar",
        default=frame_d,
        size=[r, y_post, 0.0],
        pos=[x_line + sx * r, 0.0, h + r / 2.0],
        quat=[math.sqrt(0.5), math.sqrt(0.5), 0.0, 0.0],
    )
    depth = f.goal_depth
    t = NET_HALF_THICKNESS
    x_back = sx * (f.half_length + depth + t)
    x_mid = sx * (f.half_length + (depth + 2 * r) / 2.0)
    half_depth = (depth - 2 * r) / 2.0 + r
    body.add_geom(
        name=f"{names.goal_name(side)}_net_back",
        default=net_d,
        size=[t, y_post + r, h / 2.0],
        pos=[x_back, 0.0, h / 2.0],
    )
    for label, y in (("left", y_post + r + t), ("right", -(y_post + r + t))):
        body.add_geom(
            name=f"{names.goal_name(side)}_net_{label}",
            default=net_d,
            size=[half_depth, t, h / 2.0],
            pos=[x_mid, y, h / 2.0],
        )
    body.add_geom(
        name=f"{names.goal_name(side)}_net_roof",
        default=net_d,
        size=[half_depth, y_post + r, t],
        pos=[x_mid, 0.0, h + t],
    )
    del mujoco


def _cameras(spec, f: Field) -> None:
    import mujoco

    outer_hw = f.half_width + f.border_strip
    outer_hl = f.half_length + f.border_strip
    # Broadcast: from the grandstand on the right touch line, 35° down onto the centre spot.
    distance = 1.05 * outer_hl / math.tan(math.radians(45.0 / 2.0)) * 0.75
    pitch = math.radians(35.0)
    y_cam, z_cam = -distance * math.cos(pitch), distance * math.sin(pitch)
    spec.worldbody.add_camera(
        name=names.CAMERA_BROADCAST,
        pos=[0.0, y_cam, z_cam],
        xyaxes=[1.0, 0.0, 0.0, 0.0, math.sin(pitch), math.cos(pitch)],
        fovy=45.0,
    )
    # Top: straight down; height such that field + border fit a 4:3 or 16:9 frame.
    half_fov = math.radians(45.0 / 2.0)
    height = 1.05 * max(outer_hw, outer_hl / (4.0 / 3.0)) / math.tan(half_fov)
    spec.worldbody.add_camera(
        name=names.CAMERA_TOP,
        pos=[0.0, 0.0, height],
        xyaxes=[1.0, 0.0, 0.0, 0.0, 1.0, 0.0],
        fovy=45.0,
    )
    del mujoco


def add_pitch(spec, f: Field = DEFAULT_FIELD, turf: TurfConfig | None = None) -> None:
    """Add turf, lines, goals, cameras, lights and sky for field ``f`` to ``spec``."""
    import mujoco

    turf = turf or TurfConfig()
    line_d, frame_d, net_d = _defaults(spec)
    spec.add_texture(
        name="sky",
        type=mujoco.mjtTexture.mjTEXTURE_SKYBOX,
        builtin=mujoco.mjtBuiltin.mjBUILTIN_GRADIENT,
        rgb1=[0.55, 0.70, 0.90],
        rgb2=[0.10, 0.12, 0.16],
        width=256,
        height=256,
    )
    spec.add_material(name="turf", rgba=list(turf.rgba_light), reflectance=0.0)
    spec.add_material(name="surround", rgba=[0.35, 0.38, 0.40, 1.0])
    outer_hl = f.half_length + f.border_strip
    outer_hw = f.half_width + f.border_strip
    body = spec.worldbody.add_body(name=names.TURF_BODY)
    body.add_geom(
        name=names.TURF_GEOM,
        type=mujoco.mjtGeom.mjGEOM_PLANE,
        size=[outer_hl, outer_hw, 0.05],
        material="turf",
        condim=3,
        priority=1,
        friction=[turf.foot_friction, 0.005, 0.0001],
    )
    # Draw-only geoms live in a body of their own: MuJoCo filters collisions per
    # body pair first and then per geom pair, so ~100 markings in the turf body
    # would be scanned against every robot body standing on it, every step.
    markings = spec.worldbody.add_body(name=names.MARKINGS_BODY)
    # Floor beyond the border strip, drawn only (the turf plane is infinite for collisions).
    markings.add_geom(
        name="surround",
        type=mujoco.mjtGeom.mjGEOM_PLANE,
        size=[outer_hl + 6.0, outer_hw + 6.0, 0.05],
        pos=[0.0, 0.0, -0.002],
        material="surround",
        contype=0,
        conaffinity=0,
        group=2,
    )
    _stripes(markings, f, turf)
    _lines(markings, line_d, f)
    _goal(spec, frame_d, net_d, f, "opponent", 1.0)
    _goal(spec, frame_d, net_d, f, "own", -1.0)
    _cameras(spec, f)
    spec.worldbody.add_light(
        name="sun",
        type=mujoco.mjtLightType.mjLIGHT_DIRECTIONAL,
        pos=[0.0, 0.0, 12.0],
        dir=[0.3, 0.4, -1.0],
        diffuse=[0.75, 0.75, 0.75],
        specular=[0.1, 0.1, 0.1],
        castshadow=True,
    )
    spec.visual.headlight.ambient = [0.35, 0.35, 0.35]
    spec.visual.headlight.diffuse = [0.35, 0.35, 0.35]
    spec.visual.headlight.specular = [0.0, 0.0, 0.0]
    spec.visual.global_.offwidth = 1280
    spec.visual.global_.offheight = 720
    spec.visual.quality.shadowsize = 4096
    spec.visual.map.zfar = 200.0
    spec.stat.extent = 2.0 * math.hypot(outer_hl, outer_hw)
    spec.stat.center = [0.0, 0.0, 0.0]


def field_spec(f: Field = DEFAULT_FIELD, turf: TurfConfig | None = None):
    """A spec with the field alone (no ball, no robots), as in ``models/field/field.xml``."""
    import mujoco

    spec = mujoco.MjSpec()
    spec.modelname = "kickplan_field"
    spec.compiler.degree = False
    spec.option.cone = mujoco.mjtCone.mjCONE_ELLIPTIC
    add_pitch(spec, f, turf)
    return spec
