"""Plane geometry the behaviours share: frames, bearings, the spot behind the ball, the
field's edge. Team frame as in DESIGN.md (+x toward the goal the robot attacks)."""

from __future__ import annotations

import math

from playbook.runtime import wrap_angle

Pose = tuple[float, float, float]
Point = tuple[float, float]


# The project's one angle wrap, under the name the behaviours use.
wrap = wrap_angle


def to_robot(pose: Pose, x: float, y: float) -> Point:
    """Team-frame point (x, y) in the robot frame of ``pose``."""
    dx, dy = x - pose[0], y - pose[1]
    c, s = math.cos(pose[2]), math.sin(pose[2])
    return (c * dx + s * dy, -s * dx + c * dy)


def to_robot_pose(pose: Pose, target: Pose) -> Pose:
    """Team-frame ``target`` as a pose in the robot frame of ``pose``."""
    x, y = to_robot(pose, target[0], target[1])
    return (x, y, wrap(target[2] - pose[2]))


def from_robot_pose(pose: Pose, rel: Pose) -> Pose:
    """Robot-frame ``rel`` of ``pose`` back in the team frame."""
    c, s = math.cos(pose[2]), math.sin(pose[2])
    return (pose[0] + c * rel[0] - s * rel[1], pose[1] + s * rel[0] + c * rel[1],
            wrap(pose[2] + rel[2]))  # fmt: skip


def behind(ball: Point, goal: Point, distance: float) -> Pose:
    """The pose ``distance`` behind the ball on the line from ``goal`` through it, facing
    the goal: where a robot stands to kick the ball toward ``goal``."""
    gx, gy = goal[0] - ball[0], goal[1] - ball[1]
    n = math.hypot(gx, gy) or 1.0
    ux, uy = gx / n, gy / n
    return (ball[0] - ux * distance, ball[1] - uy * distance, math.atan2(uy, ux))


def angle_behind(pose: Pose, ball: Point, goal: Point) -> float:
    """How far round the ball (rad) the robot stands from the spot behind it."""
    want = math.atan2(goal[1] - ball[1], goal[0] - ball[0])
    at = math.atan2(pose[1] - ball[1], pose[0] - ball[0])
    return abs(wrap(at - (want + math.pi)))


def clamp_to_rect(x: float, y: float, x_min: float, y_min: float, x_max: float, y_max: float
                  ) -> Point:  # fmt: skip
    return (min(max(x, x_min), x_max), min(max(y, y_min), y_max))
