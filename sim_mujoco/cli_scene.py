"""``kickplan scene``: stage a scenario in MuJoCo and write one self-contained MJCF file.

The file holds everything inline (no includes, no meshes): the field, the ball
(body ``ball``, free joint) and the robots ``ours_<i>`` / ``theirs_<i>`` (root
bodies ``ours_0/trunk`` ... with free joints, directly under the world body), and
the keyframe ``initial`` (stand pose, ball at rest). ``--frame`` renders a PNG of
the staged scene and ``--video`` an MP4 or GIF of it simulated for
``--duration`` seconds with the robots holding their stand pose.
"""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path

__all__ = ["add_parser", "run"]


def add_parser(subparsers) -> argparse.ArgumentParser:
    p = subparsers.add_parser(
        "scene",
        help="write a MuJoCo scene (MJCF) of a scenario; optionally render a frame or a video",
        description=__doc__.split("\n\n")[0],
    )
    p.add_argument("scenario", type=Path, help="scenario JSON (keys: docs/formats.md, section 1)")
    p.add_argument(
        "--out", type=Path, required=True, metavar="SCENE.xml", help="MJCF file to write"
    )
    p.add_argument(
        "--frame", type=Path, default=None, metavar="OUT.png", help="render the staged scene"
    )
    p.add_argument(
        "--video",
        type=Path,
        default=None,
        metavar="OUT.mp4",
        help="render a video (.mp4 or .gif) of --duration seconds",
    )
    p.add_argument(
        "--camera",
        choices=("broadcast", "top"),
        default="broadcast",
        help="camera for --frame/--video (default broadcast)",
    )
    p.add_argument("--duration", type=float, default=3.0, help="video length [s] (default 3)")
    p.add_argument("--fps", type=float, default=30.0, help="video frame rate (default 30)")
    p.add_argument(
        "--size", default="1280x720", metavar="WxH", help="image size (default 1280x720)"
    )
    p.add_argument(
        "--deceleration",
        type=float,
        default=0.5,
        metavar="A",
        help="rolling deceleration of the ball on the turf [m/s²] (default 0.5)",
    )
    p.add_argument(
        "--ball-velocity",
        type=float,
        nargs=2,
        default=None,
        metavar=("VX", "VY"),
        help="launch the ball at this velocity [m/s] at t=0 of the video",
    )
    p.add_argument(
        "--robot-model",
        type=Path,
        default=None,
        metavar="FILE",
        help="robot MJCF instead of the shipped kid-size robot",
    )
    p.add_argument("--json", action="store_true", help="print a JSON summary of the scene")
    p.set_defaults(func=run)
    return p


def _size(text: str) -> tuple[int, int]:
    from kickplan.errors import InvalidInput

    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise InvalidInput("size", f"expected WIDTHxHEIGHT, got {text!r}") from None
    if not (16 <= w <= 4096 and 16 <= h <= 4096):
        raise InvalidInput("size", f"width and height must be in [16, 4096], got {text!r}")
    return w, h


def run(args) -> int:
    from kickplan.errors import InvalidInput
    from kickplan.scenario import load_scenario
    from sim_mujoco.render import select_gl_backend

    rendering = args.frame is not None or args.video is not None
    if rendering:
        select_gl_backend()  # before mujoco is imported
    size = _size(args.size)
    if not (math.isfinite(args.duration) and args.duration > 0):
        raise InvalidInput("duration", f"must be > 0 s, got {args.duration!r}")
    if not (math.isfinite(args.fps) and args.fps > 0):
        raise InvalidInput("fps", f"must be > 0, got {args.fps!r}")
    if args.video is not None and args.video.suffix.lower() not in (".mp4", ".gif"):
        raise InvalidInput("video", f"{args.video}: use a .mp4 or .gif file name")

    from sim_mujoco.scene import SceneConfig, build_scene
    from sim_mujoco.turf import TurfConfig

    scenario = load_scenario(args.scenario)
    config = SceneConfig(
        turf=TurfConfig(deceleration=args.deceleration), robot_model=args.robot_model
    )
    scene = build_scene(scenario, config)
    scene.write(args.out)
    root = scene.template.root_body if scene.template is not None else ""
    summary = {
        "scene": str(args.out),
        "ball": "ball",
        "robots": [
            {
                "name": r.name,
                "root_body": f"{r.name}/{root}",
                "team": r.team,
                "position": list(r.position),
                "heading": r.heading,
                "goalkeeper": r.goalkeeper,
            }
            for r in scene.robots
        ],
        "timestep": scene.spec.option.timestep,
        "deceleration": args.deceleration,
    }
    if rendering:
        summary.update(_render(args, scene, size))
    if args.json:
        print(json.dumps(summary))
    else:
        print(
            f"wrote {args.out}: ball + {len(scene.robots)} robots "
            f"({', '.join(r.name for r in scene.robots)}), timestep {summary['timestep']} s"
        )
        for key in ("frame", "video"):
            if key in summary:
                print(f"wrote {summary[key]}")
    return 0


def _render(args, scene, size) -> dict:
    from sim_mujoco.render import Renderer, VideoWriter, write_png
    from sim_mujoco.world import World

    world = World(scene)
    out = {}
    with Renderer(world.model, *size) as renderer:
        if args.frame is not None:
            write_png(args.frame, renderer.render(world.data, args.camera))
            out["frame"] = str(args.frame)
        if args.video is not None:
            if args.ball_velocity is not None:
                world.set_ball(velocity=tuple(args.ball_velocity))
            frames = max(1, round(args.duration * args.fps))
            steps = max(1, round(1.0 / (args.fps * world.timestep)))
            with VideoWriter(args.video, fps=args.fps) as video:
                for _ in range(frames):
                    video.add(renderer.render(world.data, args.camera))
                    world.step(steps)
            out["video"] = str(args.video)
    return out
