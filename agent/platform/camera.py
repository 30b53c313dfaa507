"""The camera interface the agent reads frames through, whatever delivers them: the synthetic
camera (``camera_synthetic``), a Nao's V4L2 devices (``camera_v4l2``), or recorded frames
played back (``RecordedCamera``). LoLA carries no images, so cameras sit beside ``Platform``.

A frame is YUYV, ``(H, W, 2)`` uint8 (layout: ``agent.vision.yuv``).
"""

from __future__ import annotations

import os
import time
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Protocol, runtime_checkable

import numpy as np

CAMERAS = ("top", "bottom")


@dataclass(frozen=True, eq=False)
class CameraFrame:
    image: np.ndarray  # YUYV (H, W, 2) uint8
    time_s: float  # when it was taken (the source's clock)
    camera: str  # "top" or "bottom"
    sequence: int  # frame counter of the source


@runtime_checkable
class Camera(Protocol):
    """A source of frames: ``capture()`` waits for and returns the next one."""

    name: str
    width: int
    height: int

    def capture(self) -> CameraFrame: ...

    def close(self) -> None: ...


class RecordedCamera:
    """Plays frames saved by the vision data sets (``agent.vision.dataset``) or raw YUYV
    files of ``width * height * 2`` bytes, in order, then from the start again."""

    def __init__(self, paths: Sequence[str | os.PathLike], name: str = "top",
                 width: int = 640, height: int = 480):  # fmt: skip
        if not paths:
            raise ValueError("a recorded camera needs at least one frame")
        self.name, self.width, self.height = name, width, height
        self._frames = [self._read(p) for p in paths]
        self._n = 0

    def _read(self, path) -> np.ndarray:
        p = os.fspath(path)
        if p.endswith(".npz"):
            from agent.vision.dataset import load_frame

            frame = load_frame(p).frame
        else:
            data = np.fromfile(p, dtype=np.uint8)
            if data.size != self.width * self.height * 2:
                raise ValueError(
                    f"{p}: {data.size} bytes, a {self.width}x{self.height} YUYV frame has {self.width * self.height * 2}"
                )
            frame = data.reshape(self.height, self.width, 2)
        if frame.shape != (self.height, self.width, 2):
            raise ValueError(
                f"{p}: a {frame.shape[1]}x{frame.shape[0]} frame, expected {self.width}x{self.height}"
            )
        return frame

    def capture(self) -> CameraFrame:
        frame = self._frames[self._n % len(self._frames)]
        self._n += 1
        return CameraFrame(frame, time.monotonic(), self.name, self._n - 1)

    def close(self) -> None:
        self._frames = []
