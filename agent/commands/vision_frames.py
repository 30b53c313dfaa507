"""``playbook vision-frames --out DIR``: a data set of rendered camera frames, each saved with
its ground truth (ball, posts with their side, visible concrete corners, camera and robot
poses) as ``DIR/frame-NNNNN.npz`` (``agent.vision.dataset``), and, with ``--detect``, a line
per frame saying what the vision found. Same seed, same frames.

Exit status: 0 done, 1 the folder cannot be written, 2 bad options.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from playbook.argtypes import whole

SUMMARY = "render camera frames with ground truth (a vision data set)"


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="playbook vision-frames", description=SUMMARY)
    p.add_argument(
        "--out", required=True, metavar="DIR", help="folder for the frames (made if missing)"
    )
    p.add_argument("--frames", type=whole(1, 100_000, what="--frames"), default=20)
    p.add_argument("--seed", type=whole(0, 2**31 - 1, what="a seed"), default=1)
    p.add_argument("--size", choices=("640x480", "320x240"), default="640x480")
    p.add_argument("--camera", choices=("top", "bottom"), default="top")
    p.add_argument("--goals", choices=("coloured", "white"), default="coloured",
                   help="yellow and blue goals (2008), or today's white ones")  # fmt: skip
    p.add_argument("--fault", choices=("none", "uv_swap", "black"), default="none")
    p.add_argument("--detect", action="store_true", help="also run the vision on each frame")
    return p


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    import numpy as np

    from agent.vision.camera import Intrinsics
    from agent.vision.dataset import save_frame, truth_of
    from agent.vision.params import VisionParams
    from agent.vision.process import process
    from agent.vision.render import Effects, render
    from agent.vision.scenes import random_view

    out = Path(args.out)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        print(f"{out}: cannot make the folder ({err.strerror})", file=sys.stderr)
        return 1
    w, h = (int(v) for v in args.size.split("x"))
    goals = {-1: "white", 1: "white"} if args.goals == "white" else None
    params = VisionParams(goals=goals) if goals else VisionParams()
    effects = Effects(fault=None if args.fault == "none" else args.fault)
    rng = np.random.default_rng(args.seed)
    for k in range(args.frames):
        view = random_view(rng, goals=goals, camera=args.camera)
        rendered = render(
            view.scene, view.robot_pose, view.camera_pose, Intrinsics(w, h), effects, rng
        )
        truth = truth_of(view.scene, view.robot_pose, rendered)
        path = out / f"frame-{k:05d}.npz"
        try:
            save_frame(path, rendered, truth)
        except OSError as err:
            print(f"{path}: cannot write ({err.strerror})", file=sys.stderr)
            return 1
        line = f"{path}: ball {'seen ' + str(truth.ball.pixels) + ' px' if truth.ball else 'not in view'}, {len(truth.posts)} posts, {len(truth.corners)} corners"
        if args.detect:
            res = process(rendered.frame, rendered.camera, params=params)
            found = f"{res.ball.distance:.2f} m" if res.ball else "none"
            line += f"; vision: ball {found}, posts {[p.side for p in res.posts]}, {len(res.corners)} corners"
        print(line)
    return 0
