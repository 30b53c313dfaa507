"""Vision benchmark: renders a fixed, seeded set of frames with ground truth, runs the vision
pipeline on each, and prints (and with --json writes) detection quality and speed.

    python benchmarks/vision.py --seed 1 --frames 300 --json vision.json

Definitions (issue #13): ball recall over frames with at least 20 visible ball pixels;
precision over all ball detections (a detection is right when its centre lies within the
ball's true image radius + 3 px of the true centre); distance error |estimated - true| / true
over the true positives; post side accuracy over detected posts matched to a true post (by the
pixels inside the detected rectangle) that were given a side; corner id accuracy over
detected corners matched to a visible concrete corner of the same shape (within 12 px), right
when the candidate list is that one corner alone (also given over the corners seen with an
identified post, which is what the seed's identification works from). Time: the pipeline alone (rendering
excluded), median over frames, as CPU time of the one thread that runs it (numpy limited to
one thread), so other work on a shared machine does not count; the wall-clock median is
printed beside it.
"""

from __future__ import annotations

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")  # one core, as the issue asks

import argparse  # noqa: E402
import json  # noqa: E402
import math  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from agent.vision.camera import Camera, Intrinsics  # noqa: E402
from agent.vision.dataset import truth_of  # noqa: E402
from agent.vision.params import VisionParams  # noqa: E402
from agent.vision.process import process  # noqa: E402
from agent.vision.render import Effects, render  # noqa: E402
from agent.vision.scenes import random_view  # noqa: E402
from agent.vision.table import shipped_table  # noqa: E402


def _ball_match(res, truth) -> bool:
    if res.ball is None or truth.ball is None:
        return False
    du = res.ball.centre[0] - truth.ball.centre[0]
    dv = res.ball.centre[1] - truth.ball.centre[1]
    return math.hypot(du, dv) <= truth.ball.radius + 3.0


def _post_of(rect, ids, posts):
    left, top, right, bottom = rect
    patch = ids[top : bottom + 1, left : right + 1]
    best, best_n = None, 0
    for p in posts:
        n = int((patch == p.obj).sum())
        if n > best_n:
            best, best_n = p, n
    return best if best_n >= 0.3 * patch.size else None


def _pitched(pose: np.ndarray, error: float) -> np.ndarray:
    """The camera pose pitched down by ``error`` rad more than it is: a kinematics error."""
    c, s = math.cos(error), math.sin(error)
    r = np.eye(4)
    r[:3, :3] = [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]]
    return pose @ r


def _ratio(a, b):
    return round(a / b, 4) if b else None


class _Tally:
    """Counts over the frames, one method per kind of object."""

    def __init__(self, width: int):
        self.width = width
        self.n = dict.fromkeys(
            ("recall_n", "recall_hit", "det_n", "det_hit", "post_n", "post_ok", "post_unknown",
             "post_false", "corner_n", "corner_ok", "corner_contains", "corner_false",
             "with_post_n", "with_post_ok"), 0)  # fmt: skip
        self.dist_err: list[float] = []

    def ball(self, res, truth) -> None:
        n, hit = self.n, _ball_match(res, truth)
        if truth.ball is not None and truth.ball.pixels >= 20:
            n["recall_n"] += 1
            n["recall_hit"] += hit
        if res.ball is not None:
            n["det_n"] += 1
            n["det_hit"] += hit
            if hit:
                self.dist_err.append(
                    abs(res.ball.distance - truth.ball.distance) / truth.ball.distance
                )

    def posts(self, res, truth, ids) -> None:
        n = self.n
        for post in res.posts:
            match = _post_of(post.rect, ids, truth.posts)
            if match is None:
                n["post_false"] += 1
            elif post.side == "unknown":
                n["post_unknown"] += 1
            else:
                n["post_n"] += 1
                n["post_ok"] += post.side == match.side

    def corners(self, res, truth) -> None:
        n = self.n
        for vc in res.corners:
            near = [c for c in truth.corners if c.shape == vc.shape.value
                    and math.dist(c.pixel, vc.pixel) <= 12.0 * self.width / 640]  # fmt: skip
            if not near:
                n["corner_false"] += 1
                continue
            n["corner_n"] += 1
            true = min(near, key=lambda c: math.dist(c.pixel, vc.pixel))
            unique = vc.candidates == (true.name,)
            n["corner_ok"] += unique
            n["corner_contains"] += true.name in vc.candidates
            if any(p.side != "unknown" for p in res.posts):
                n["with_post_n"] += 1
                n["with_post_ok"] += unique

    def figures(self) -> dict:
        n = self.n
        err = np.array(self.dist_err) if self.dist_err else np.array([np.nan])
        return {
            "ball_recall": _ratio(n["recall_hit"], n["recall_n"]),
            "ball_precision": _ratio(n["det_hit"], n["det_n"]),
            "ball_distance_error_median": round(float(np.median(err)), 4),
            "ball_distance_error_p90": round(float(np.percentile(err, 90)), 4),
            "post_side_accuracy": _ratio(n["post_ok"], n["post_n"]),
            "corner_id_accuracy": _ratio(n["corner_ok"], n["corner_n"]),
            "ball_frames_20px": n["recall_n"],
            "ball_detections": n["det_n"],
            "posts_with_side": n["post_n"],
            "posts_side_unknown": n["post_unknown"],
            "posts_false": n["post_false"],
            "corners_matched": n["corner_n"],
            "corners_false": n["corner_false"],
            "corner_candidates_contain_truth": _ratio(n["corner_contains"], n["corner_n"]),
            "corners_matched_with_identified_post": n["with_post_n"],
            "corner_id_accuracy_with_identified_post": _ratio(n["with_post_ok"], n["with_post_n"]),
        }


def _ms(values, q: float = 50.0, digits: int = 3) -> float:
    return round(1e3 * float(np.percentile(values, q)), digits)


def evaluate(seed: int, frames: int, width: int, height: int, fault: str | None = None,
             camera: str = "top", pitch_error: float = 0.0) -> dict:  # fmt: skip
    rng = np.random.default_rng(seed)
    table, params = shipped_table(), VisionParams()
    intr = Intrinsics(width, height)
    fx = Effects(fault=fault)
    times, walls, renders = [], [], []
    tally = _Tally(width)
    warm = random_view(np.random.default_rng(seed + 10_000))
    process(render(warm.scene, warm.robot_pose, warm.camera_pose, intr).frame,
            warm.camera_pose)  # warm-up (imports, first calls), not counted  # fmt: skip
    for _ in range(frames):
        view = random_view(rng, camera=camera)
        r0 = time.thread_time()
        rendered = render(view.scene, view.robot_pose, view.camera_pose, intr, fx, rng)
        renders.append(time.thread_time() - r0)
        truth = truth_of(view.scene, view.robot_pose, rendered)
        seen = Camera(intr, _pitched(rendered.camera.pose, pitch_error))
        c0, t0 = time.thread_time(), time.perf_counter()
        res = process(rendered.frame, seen, table, params)
        walls.append(time.perf_counter() - t0)
        times.append(time.thread_time() - c0)
        tally.ball(res, truth)
        tally.posts(res, truth, rendered.ids)
        tally.corners(res, truth)
    figures = tally.figures()
    return {
        "seed": seed,
        "frames": frames,
        "resolution": f"{width}x{height}",
        **{
            k: figures.pop(k)
            for k in (
                "ball_recall",
                "ball_precision",
                "ball_distance_error_median",
                "ball_distance_error_p90",
                "post_side_accuracy",
                "corner_id_accuracy",
            )
        },  # fmt: skip
        "ms_per_frame_median": _ms(times),
        "ms_per_frame_p90": _ms(times, 90),
        "wall_ms_per_frame_median": _ms(walls),
        **figures,
        "render_ms_per_frame_median": _ms(renders, digits=1),
        "camera": camera,
        "pitch_error_deg": round(math.degrees(pitch_error), 3),
    }


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--frames", type=int, default=200)
    ap.add_argument("--width", type=int, default=640)
    ap.add_argument("--height", type=int, default=480)
    ap.add_argument("--camera", choices=("top", "bottom"), default="top")
    ap.add_argument("--pitch-error", type=float, default=0.0, metavar="DEG",
                    help="hand the vision a camera pose pitched this much off the truth")  # fmt: skip
    ap.add_argument("--json", help="write the figures to this file")
    args = ap.parse_args(argv)
    if args.frames < 1:
        ap.error("--frames must be at least 1")
    out = evaluate(args.seed, args.frames, args.width, args.height, camera=args.camera,
                   pitch_error=math.radians(args.pitch_error))  # fmt: skip
    for k, v in out.items():
        print(f"{k:34s} {v}")
    if args.json:
        from playbook.io import write_atomic

        write_atomic(args.json, json.dumps(out, indent=2) + "\n", backup=False)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
