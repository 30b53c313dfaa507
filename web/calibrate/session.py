"""One calibration session, apart from the page: the frame shown, how it is viewed, the
colour and the segmentation settings, and the table being calibrated. The viser page
(``web.calibrate.app``) only turns clicks and widgets into calls on it."""

from __future__ import annotations

import os
from dataclasses import dataclass

import numpy as np

from agent.vision.calibration import Calibrator, segment
from agent.vision.camera import Camera, Intrinsics
from agent.vision.colors import Color, display_palette
from agent.vision.dataset import load_frame, save_frame, truth_of
from agent.vision.overlay import draw
from agent.vision.process import process
from agent.vision.render import Effects, Rendered, render
from agent.vision.scenes import random_view
from agent.vision.table import ColorTable, shipped_table
from agent.vision.yuv import frame_to_rgb, unpack_yuyv

VIEWS = ("Camera", "Segmentation", "Classified", "Overlay")
_PALETTE = display_palette()


@dataclass
class Settings:
    colour: Color = Color.GREEN
    threshold: int = 12  # adjacent-pixel variation that makes a segment edge (Y, U or V)
    limit: float = 8.0  # px from the clicked pixel the region may grow
    view: str = "Camera"


class CalibrationSession:
    def __init__(self, table: ColorTable | None = None, width: int = 640, height: int = 480):
        self.calibrator = Calibrator(table if table is not None else shipped_table())
        self.settings = Settings()
        self.render_size = (width, height)
        self.rendered: Rendered | None = None
        self.truth = None
        self.frame = np.zeros((height, width, 2), dtype=np.uint8)
        self.camera = Camera(Intrinsics(width, height), np.eye(4))
        self.yuv = unpack_yuyv(self.frame)
        self.last_region: np.ndarray | None = None
        self.status = "no frame yet"

    # -- frames -----------------------------------------------------------------------------

    def render_frame(self, seed: int, fault: str | None = None) -> None:
        """A seeded rendered view (the same seed gives the same frame)."""
        rng = np.random.default_rng(seed)
        view = random_view(rng)
        w, h = self.render_size
        self.rendered = render(view.scene, view.robot_pose, view.camera_pose, Intrinsics(w, h),
                               Effects(fault=fault), rng)  # fmt: skip
        self.truth = truth_of(view.scene, view.robot_pose, self.rendered)
        self._show(self.rendered.frame, self.rendered.camera)
        self.status = f"rendered frame of seed {seed}"

    def load_frame(self, path: str | os.PathLike) -> None:
        """A frame saved with ``save_frame`` (raises ValueError naming the file)."""
        saved = load_frame(path)
        self.rendered, self.truth = None, saved.truth
        self._show(saved.frame, saved.camera)
        self.status = f"loaded {path}"

    def save_frame(self, path: str | os.PathLike) -> None:
        if self.rendered is None or self.truth is None:
            raise ValueError("only a rendered frame can be saved with its ground truth")
        save_frame(path, self.rendered, self.truth)
        self.status = f"saved frame to {path}"

    def _show(self, frame: np.ndarray, camera: Camera) -> None:
        self.frame = frame
        self.camera = camera
        self.yuv = unpack_yuyv(frame)
        self.last_region = None

    @property
    def size(self) -> tuple[int, int]:
        """(width, height) of the frame shown."""
        return int(self.frame.shape[1]), int(self.frame.shape[0])

    # -- calibration ------------------------------------------------------------------------

    def click(self, col: int, row: int) -> int:
        """Label the region grown from pixel (col, row) with the current colour."""
        s = self.settings
        region, changed = self.calibrator.click(self.yuv, row, col, s.colour, s.threshold, s.limit)
        self.last_region = region
        self.status = (
            f"{s.colour.name}: {int(region.sum())} pixels at ({col}, {row}), {changed} bins changed"
        )
        return changed

    def undo(self) -> bool:
        done = self.calibrator.undo()
        self.status = "undone" if done else "nothing to undo"
        return done

    def save_table(self, path: str | os.PathLike) -> None:
        self.calibrator.save(path)
        self.status = f"saved table to {path}"

    def load_table(self, path: str | os.PathLike) -> None:
        self.calibrator.load(path)
        self.status = f"loaded table {path}"

    # -- views ------------------------------------------------------------------------------

    def image(self) -> np.ndarray:
        """RGB (H, W, 3) of the frame as the current view shows it."""
        view = self.settings.view
        if view == "Segmentation":
            img = frame_to_rgb(self.frame)
            img[segment(self.yuv, self.settings.threshold)] = (255, 0, 255)
        elif view == "Classified":
            img = _PALETTE[self.calibrator.classify(self.yuv)]
        elif view == "Overlay":
            result = process(self.frame, self.camera, self.calibrator.table)
            img = draw(self.frame, result)
        else:
            img = frame_to_rgb(self.frame)
        if self.last_region is not None and view != "Overlay":
            img = img.copy()
            img[self.last_region] = (img[self.last_region] // 2) + np.array([0, 0, 127], np.uint8)
        return np.ascontiguousarray(img)
