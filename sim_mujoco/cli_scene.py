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

from kickplan.cli.values import input_file, output_file, output_file_named, real

__all__ = ["add_parser", "run", "MAX_DURATION", "MAX_FPS"]

#: Longest video [s] and highest frame rate: each frame is a render, so a typo there
#: (an extra zero or three) would mean hours of rendering rather than an answer.
MAX_DURATION = 600.0
MAX_FPS = 240.0


def add_parser(subparsers) -> argparse.ArgumentParser:
    p = subparsers.add_parser(
        "scene",
        help="write a MuJoCo scene (MJCF) of a scenario; optionally render a frame or a video",
        description=__doc__.split("\n\n")[0],
    )
    p.add_argument(
        "scenario", type=input_file, help="scenario JSON (keys: docs/formats.md, section 1)"
    )
    p.add_argument(
        "--out", type=output_file, required=True, metavar="SCENE.xml", help="MJCF file to write"
    )
    p.add_argument(
        "--frame",
        type=output_file_named(".png"),
        default=None,
        metavar="OUT.png",
        help="render the staged scene to this PNG (default: no picture)",
    )
    p.add_argument(
        "--video",
        type=output_file_named(".mp4", ".gif"),
        default=None,
        metavar="OUT.mp4",
        help="render a video (.mp4 or .gif) of --duration seconds (default: no video)",
    )
    p.add_argument(
        "--camera",
        choices=("broadcast", "top"),
        default="broadcast",
        help="camera for --frame/--video",
    )
    p.add_argument(
        "--duration",
        type=real(above=0, maximum=MAX_DURATION),
        default=3.0,
        help=f"video length [s], at most {MAX_DURATION:g}",
    )
    p.add_argument(
        "--fps",
        type=real(above=0, maximum=MAX_FPS),
        default=30.0,
        help=f"video frame rate [1/s], at most {MAX_FPS:g}",
    )
    p.add_argument(
        "--size",
        type=_size,
        default="1280x720",
        metavar="WxH",
        help="image size [pixels], each side 16 to 4096",
    )
    p.add_argument(
        "--deceleration",
        type=real(above=0),
        default=0.5,
        metavar="A",
        help="rolling deceleration of the ball on the turf [m/s²]",
    )
    p.add_argument(
        "--ball-velocity",
        type=real(),
        nargs=2,
        default=None,
        metavar=("VX", "VY"),
        help="launch the ball at this velocity [m/s] at t=0 of the video (default: at rest)",
    )
    p.add_argument(
        "--robot-model",
        type=input_file,
        default=None,
        metavar="FILE",
        help="robot MJCF instead of the shipped kid-size robot (default: the shipped one)",
    )
    p.add_argument("--json", action="store_true", help="print a JSON summary of the scene")
    p.set_defaults(func=run)
    return p


def _size(text: str) -> tuple[int, int]:
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected WIDTHxHEIGHT, got {text!r}") from None
    if not (16 <= w <= 4096 and 16 <= h <= 4096):
        raise argparse.ArgumentTypeError(f"width and height must be in [16, 4096], got {text!r}")
    return w, h


def run(args) -> int:
    from kickplan.scenario import load_scenario
    from sim_mujoco.render import select_gl_backend

    rendering = args.frame is not None or args.video is not None
    if rendering:
        select_gl_backend()  # before mujoco is imported
    size = args.size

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
