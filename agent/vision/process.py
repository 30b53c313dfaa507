"""``process(image, camera)``: the whole pipeline on one frame, in the order of section 2.1
(field edge and scanlines, goals, ball, lines and corners) plus robots."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from agent.vision.ball import BallPercept, Blob, find_ball
from agent.vision.camera import Camera, Intrinsics
from agent.vision.corners import (
    VisualCorner,
    at_centre_circle,
    identify,
    intersect_lines,
    line_candidates,
)
from agent.vision.goals import PostPercept, find_posts
from agent.vision.lines import VisualLine, find_lines
from agent.vision.params import VisionParams
from agent.vision.robots import RobotPercept, find_robots
from agent.vision.scan import Scan, scan
from agent.vision.table import ColorTable, shipped_table
from agent.vision.yuv import as_frame


@dataclass(frozen=True, eq=False)
class FrameResult:
    """What one frame shows. Positions, distances and bearings are in the robot's ground
    frame (metres, radians); pixels are (column, row)."""

    ball: BallPercept | None
    posts: tuple[PostPercept, ...]
    lines: tuple[VisualLine, ...]
    corners: tuple[VisualCorner, ...]
    robots: tuple[RobotPercept, ...]
    at_centre_circle: bool
    # For the debug overlay:
    scan: Scan | None
    blobs: tuple[Blob, ...]
    line_points: tuple[np.ndarray, np.ndarray]
    camera_fault: str | None = None  # "black": the camera gave no image (section 2.7.2)


def as_camera(camera, frame_shape) -> Camera:
    """A ``Camera``, or a bare 4x4 pose taken with the Nao's field of view at the frame's size."""
    if isinstance(camera, Camera):
        return camera
    h, w = frame_shape[:2]
    return Camera(Intrinsics(w, h), np.asarray(camera, dtype=float))


def is_black(frame: np.ndarray, threshold: float = 12.0) -> bool:
    """A frame with next to no light anywhere (the second camera fault of section 2.7.2),
    judged on a sparse grid of pixels."""
    return float(frame[::16, ::16, 0].mean()) < threshold


def process(
    image: np.ndarray,
    camera: Camera | np.ndarray,
    table: ColorTable | None = None,
    params: VisionParams | None = None,
) -> FrameResult:
    """Everything one YUYV frame shows (layout: ``agent.vision.yuv``).

    ``camera``: a ``Camera`` or the 4x4 camera -> ground pose from the kinematics.
    ``table``: the colour table (the shipped default when None); a robot whose camera swaps
    U and V passes ``table.swapped()`` (see ``uvswap``).
    """
    frame = as_frame(image)
    cam = as_camera(camera, frame.shape)
    if (cam.intrinsics.width, cam.intrinsics.height) != (frame.shape[1], frame.shape[0]):
        raise ValueError("the camera's intrinsics and the frame differ in size")
    table = table if table is not None else shipped_table()
    p = params if params is not None else VisionParams()
    if is_black(frame):
        empty = np.zeros(0)
        return FrameResult(None, (), (), (), (), False, None, (), (empty, empty), "black")
    step = max(2, int(round(p.scaled(frame.shape[1], p.column_step))) & ~1)
    s = scan(frame, cam, table, step)
    posts = find_posts(frame, cam, table, s, p)
    ball, blobs = find_ball(frame, cam, table, s, p)
    lines, xs, ys = find_lines(frame, cam, table, s, p)
    corners = intersect_lines(frame, table, cam, lines, p)
    centre = at_centre_circle(lines, corners) if corners and not p.goalie else False
    if centre:
        corners = []
    corners = identify(corners, posts, p)
    lines = line_candidates(lines, corners, p.field)
    robots = find_robots(frame, cam, table, s, p)
    return FrameResult(
        ball, posts, tuple(lines), tuple(corners), robots, centre, s, blobs, (xs, ys)
    )


class Vision:
    """The pipeline as a robot runs it: the colour table, the U/V order found at start, and
    ``process`` per frame. ``start`` runs the ball test of section 2.7.2 until it decides."""

    def __init__(self, table: ColorTable | None = None, params: VisionParams | None = None):
        self.table = table if table is not None else shipped_table()
        self.params = params if params is not None else VisionParams()
        self.uv_swapped: bool | None = None
        self._active = self.table

    def start(self, image: np.ndarray, camera: Camera | np.ndarray) -> bool | None:
        """Decide the U/V order from a frame that shows the ball; None while undecided."""
        from agent.vision.uvswap import uv_swapped

        frame = as_frame(image)
        swapped = uv_swapped(frame, as_camera(camera, frame.shape), self.table, self.params)
        if swapped is not None:
            self.uv_swapped = swapped
            self._active = self.table.swapped() if swapped else self.table
        return swapped

    def process(self, image: np.ndarray, camera: Camera | np.ndarray) -> FrameResult:
        return process(image, camera, self._active, self.params)
