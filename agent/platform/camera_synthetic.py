"""The synthetic camera: renders what a simulated robot's camera sees (``agent.vision.render``)
behind the ``Camera`` interface. The world is handed in as a callable returning the scene,
the robot's pose and the camera pose of this moment, so this module never asks a simulator
anything."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from agent.platform.camera import CameraFrame
from agent.vision.camera import Intrinsics
from agent.vision.render import Effects, Rendered, Scene, render

#: () -> (scene, robot pose (x, y, heading) in the field, camera -> ground pose 4x4, time s)
WorldView = Callable[[], tuple[Scene, tuple[float, float, float], np.ndarray, float]]


class SyntheticCamera:
    def __init__(self, world: WorldView, name: str = "top", width: int = 320, height: int = 240,
                 effects: Effects | None = None, rng: np.random.Generator | None = None):  # fmt: skip
        self.name, self.width, self.height = name, width, height
        self._world = world
        self._effects = effects if effects is not None else Effects()
        self._rng = rng if rng is not None else np.random.default_rng(0)
        self._n = 0
        self.last: Rendered | None = None  # with the id image, for ground truth

    def capture(self) -> CameraFrame:
        scene, robot_pose, camera_pose, t = self._world()
        self.last = render(scene, robot_pose, camera_pose, Intrinsics(self.width, self.height),
                           self._effects, self._rng)  # fmt: skip
        self._n += 1
        return CameraFrame(self.last.frame, t, self.name, self._n - 1)

    def close(self) -> None:
        self.last = None
