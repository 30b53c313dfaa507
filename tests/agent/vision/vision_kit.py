"""Helpers for the vision tests: hand-made YUYV frames painted from class colours, and
rendered views of a given scene."""

from __future__ import annotations

import numpy as np

from agent.vision.camera import Camera, Intrinsics, look_pose
from agent.vision.palette import MATERIALS
from agent.vision.render import Effects, Scene, render
from agent.vision.yuv import pack_yuyv, rgb_to_yuv

W, H = 640, 480
CLEAN = Effects(noise=0.0, light=0.0, blur=False)


def paint(materials: np.ndarray, names: list[str]) -> np.ndarray:
    """A YUYV frame from an (H, W) array of indices into ``names`` (palette materials)."""
    rgb = np.array([MATERIALS[n][0] for n in names], dtype=np.float32)[materials]
    return pack_yuyv(rgb_to_yuv(rgb))


def level_camera(height: float = 0.5, pitch: float = 0.3, w: int = W, h: int = H) -> Camera:
    return Camera(Intrinsics(w, h), look_pose(height, pitch))


def view(scene: Scene, robot_pose=(0.0, 0.0, 0.0), pitch=0.2, yaw=0.0, effects=None, seed=0,
         size=(W, H)):  # fmt: skip
    return render(scene, robot_pose, look_pose(0.51, pitch, yaw), Intrinsics(*size),
                  effects if effects is not None else Effects(), np.random.default_rng(seed))  # fmt: skip
