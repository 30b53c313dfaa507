"""Seeded random scenes and camera views for data sets, tests and the benchmark: a robot
somewhere on the field, its head turned and pitched, the ball often in view, a few robots
of both teams about. Every random number comes from the generator passed in."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from agent.motion.cameras import camera_pose_ground
from agent.vision.render import Scene, SceneRobot
from playbook.field import NAO2008, FieldGeometry


@dataclass(frozen=True, eq=False)
class View:
    scene: Scene
    robot_pose: tuple[float, float, float]
    camera_pose: np.ndarray  # camera -> robot ground frame


def random_view(rng: np.random.Generator, field: FieldGeometry = NAO2008,
                goals: dict[int, str] | None = None, camera: str = "top") -> View:  # fmt: skip
    """A standing robot's view through ``camera`` ("top" or "bottom"), the camera's pose from
    the head kinematics (``agent.motion.cameras``)."""
    hl, hw = field.half_length, field.half_width
    x = float(rng.uniform(-hl, hl))
    y = float(rng.uniform(-hw, hw))
    heading = float(rng.uniform(-math.pi, math.pi))
    yaw = float(rng.uniform(-0.9, 0.9))
    pitch = float(rng.uniform(0.05, 0.45))
    look = heading + yaw
    if rng.uniform() < 0.85:  # the ball ahead of the camera, as a chasing robot sees it
        d = float(rng.uniform(0.4, 4.0))
        b = look + float(rng.uniform(-0.45, 0.45))
        ball = (x + d * math.cos(b), y + d * math.sin(b))
    else:
        ball = (float(rng.uniform(-hl, hl)), float(rng.uniform(-hw, hw)))
    ball = (float(np.clip(ball[0], -hl, hl)), float(np.clip(ball[1], -hw, hw)))
    robots = []
    for _ in range(int(rng.integers(0, 5))):
        rx, ry = float(rng.uniform(-hl, hl)), float(rng.uniform(-hw, hw))
        if math.hypot(rx - x, ry - y) < 0.5 or math.hypot(rx - ball[0], ry - ball[1]) < 0.3:
            continue
        robots.append(SceneRobot(rx, ry, "red" if rng.uniform() < 0.5 else "blue"))
    kw = {"goals": goals} if goals is not None else {}
    scene = Scene(field=field, ball=ball, robots=tuple(robots), **kw)
    return View(scene, (x, y, heading), camera_pose_ground(camera, yaw, pitch))
