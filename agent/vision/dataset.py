"""Ground truth of rendered frames, and saving / loading frames with it to build data sets.

Truth is taken from the renderer's id image and the scene, never from the vision pipeline:
which pixels show the ball and each post, where the concrete corners project, and where
each object is relative to the robot.
"""

from __future__ import annotations

import io
import json
import math
import os
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from agent.vision.camera import Camera, Intrinsics, planar_pose
from agent.vision.render import ID_BALL, ID_LINE, ID_POST0, Rendered, Scene

FORMAT = "nbplaybook-vision-frame-1"


@dataclass(frozen=True)
class BallTruth:
    pixels: int  # visible pixels
    centre: tuple[float, float]  # projection of the ball's centre
    radius: float  # px, apparent
    position: tuple[float, float]  # robot ground frame
    distance: float


@dataclass(frozen=True)
class PostTruth:
    obj: int  # id in the id image
    colour: str
    side: str  # as seen facing its goal: "left" or "right"
    pixels: int
    position: tuple[float, float]  # robot ground frame
    distance: float


@dataclass(frozen=True)
class CornerTruth:
    name: str
    shape: str
    pixel: tuple[float, float]
    position: tuple[float, float]


@dataclass(frozen=True)
class Truth:
    robot_pose: tuple[float, float, float]
    ball: BallTruth | None
    posts: tuple[PostTruth, ...]
    corners: tuple[CornerTruth, ...]

    def to_json(self) -> str:
        return json.dumps(asdict(self))

    @classmethod
    def from_json(cls, text: str) -> Truth:
        d = json.loads(text)
        ball = (
            BallTruth(**{k: tuple(v) if isinstance(v, list) else v for k, v in d["ball"].items()})
            if d["ball"]
            else None
        )
        posts = tuple(
            PostTruth(**{k: tuple(v) if isinstance(v, list) else v for k, v in p.items()})
            for p in d["posts"]
        )
        corners = tuple(
            CornerTruth(**{k: tuple(v) if isinstance(v, list) else v for k, v in c.items()})
            for c in d["corners"]
        )
        return cls(tuple(d["robot_pose"]), ball, posts, corners)


def _relative(robot_pose, x, y) -> tuple[float, float]:
    inv = np.linalg.inv(planar_pose(*robot_pose))
    p = inv @ np.array([x, y, 0.0, 1.0])
    return float(p[0]), float(p[1])


def truth_of(scene: Scene, robot_pose, rendered: Rendered) -> Truth:
    ids = rendered.ids
    cam_f = Camera(rendered.camera.intrinsics, rendered.camera_field)
    f = scene.field
    ball = None
    if scene.ball is not None:
        r = f.ball_diameter / 2.0
        u, v, front = cam_f.project(np.array([[scene.ball[0], scene.ball[1], r]]))
        n = int((ids == ID_BALL).sum())
        if front[0] and n > 0:
            rel = _relative(robot_pose, *scene.ball)
            rng = float(
                np.linalg.norm(np.array([scene.ball[0], scene.ball[1], r]) - cam_f.position)
            )
            rad = cam_f.intrinsics.fx * math.tan(math.asin(min(1.0, r / rng)))
            ball = BallTruth(n, (float(u[0]), float(v[0])), rad, rel, math.hypot(*rel))
    posts = []
    for side in (-1, 1):
        centres = f.goal_post_centres(side)
        pts = np.array([[x, y, 0.0] for x, y in centres])
        u, _, front = cam_f.project(pts)
        for k, (x, y) in enumerate(centres):
            obj = ID_POST0 + 2 * (side > 0) + k
            n = int((ids == obj).sum())
            if n == 0:
                continue
            seen_left = (x, y) == f.goal_post_seen(side, "left")
            rel = _relative(robot_pose, x, y)
            posts.append(
                PostTruth(
                    obj,
                    scene.goals[side],
                    "left" if seen_left else "right",
                    n,
                    rel,
                    math.hypot(*rel),
                )
            )
    corners = []
    h, w = ids.shape
    for c in f.concrete_corners:
        u, v, front = cam_f.project(np.array([[c.position[0], c.position[1], 0.0]]))
        if not front[0] or not (3 <= u[0] < w - 3 and 3 <= v[0] < h - 3):
            continue
        ui, vi = int(u[0]), int(v[0])
        if not (ids[vi - 1 : vi + 2, ui - 1 : ui + 2] == ID_LINE).any():
            continue  # hidden behind something
        corners.append(
            CornerTruth(
                c.name,
                c.kind,
                (float(u[0]), float(v[0])),
                _relative(robot_pose, *c.position),
            )
        )
    return Truth(tuple(robot_pose), ball, tuple(posts), tuple(corners))


def save_frame(path: str | os.PathLike, rendered: Rendered, truth: Truth) -> None:
    """One frame with its camera and truth, as a compressed .npz (written atomically)."""
    from playbook.io import write_atomic

    k = rendered.camera.intrinsics
    buf = io.BytesIO()
    np.savez_compressed(
        buf,
        format=np.array(FORMAT),
        frame=rendered.frame,
        ids=rendered.ids,
        pose=rendered.camera.pose,
        camera_field=rendered.camera_field,
        intrinsics=np.array([k.width, k.height, k.hfov, k.vfov]),
        truth=np.array(truth.to_json()),
    )
    write_atomic(path, buf.getvalue(), backup=False)


@dataclass(frozen=True, eq=False)
class SavedFrame:
    frame: np.ndarray
    camera: Camera
    truth: Truth | None
    ids: np.ndarray | None


def load_frame(path: str | os.PathLike) -> SavedFrame:
    """A saved frame; raises ValueError naming the file when it is not one."""
    try:
        with np.load(Path(path), allow_pickle=False) as z:
            if str(z["format"]) != FORMAT:
                raise ValueError(f"format {str(z['format'])!r}, expected {FORMAT!r}")
            w, h, hfov, vfov = z["intrinsics"].tolist()
            cam = Camera(Intrinsics(int(w), int(h), hfov, vfov), z["pose"])
            truth = Truth.from_json(str(z["truth"])) if "truth" in z else None
            return SavedFrame(z["frame"], cam, truth, z["ids"] if "ids" in z else None)
    except (OSError, KeyError, ValueError, EOFError) as err:
        raise ValueError(f"{path}: not a saved vision frame ({err})") from None
