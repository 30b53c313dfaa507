"""The simulator's model of how a robot plays the ball: walking round it to get behind it,
kicking when it stands at the ball facing the goal, turning on the spot to look for it. A real
robot's motion does these for itself; the brain gets them as ``BallSkills``."""

from __future__ import annotations

import math

from coordination.brain import BallSkills, Point, Pose
from playbook.runtime import wrap_angle

BEHIND_TOLERANCE_RAD = 0.45
ORBIT_M = 0.38
KICK_DISTANCE_M = 0.33
KICK_ALIGN_RAD = 0.35
SEARCH_TURN_RAD = 1.0


def approach(pose: Pose, ball: Point, goal: Point) -> Pose:
    """Where to walk to play the ball toward ``goal``: straight through it when already behind
    it, otherwise to a point on a circle round the ball part of the way round toward the spot
    behind it, so the robot swings round without pushing the ball the wrong way."""
    gx, gy = goal[0] - ball[0], goal[1] - ball[1]
    g = math.hypot(gx, gy) or 1.0
    ux, uy = gx / g, gy / g  # ball -> goal
    want = math.atan2(uy, ux)
    rx, ry = pose[0] - ball[0], pose[1] - ball[1]
    dist = math.hypot(rx, ry)
    # Signed angle from "behind the ball" (-u) to where the robot stands.
    off = math.atan2(-uy * rx + ux * ry, -ux * rx - uy * ry) if dist > 1e-9 else 0.0
    if abs(off) < BEHIND_TOLERANCE_RAD:
        return (ball[0] + ux * 0.15, ball[1] + uy * 0.15, want)
    # -u turned half way toward the robot: each step closes half the remaining angle.
    c, s = math.cos(off * 0.5), math.sin(off * 0.5)
    ox, oy = -c * ux + s * uy, -s * ux - c * uy
    radius = min(max(dist, 0.25), ORBIT_M)
    tx, ty = ball[0] + ox * radius, ball[1] + oy * radius
    return (tx, ty, math.atan2(ball[1] - ty, ball[0] - tx))


def ready_to_kick(pose: Pose, ball: Point, goal: Point) -> bool:
    """The robot believes the ball is just in front of it and it faces the goal."""
    dx, dy = ball[0] - pose[0], ball[1] - pose[1]
    c, s = math.cos(pose[2]), math.sin(pose[2])
    fx, fy = c * dx + s * dy, -s * dx + c * dy
    want = math.atan2(goal[1] - ball[1], goal[0] - ball[0])
    facing = abs(wrap_angle(pose[2] - want))
    return (
        math.hypot(fx, fy) < KICK_DISTANCE_M and abs(math.atan2(fy, fx)) < KICK_ALIGN_RAD
        and facing < KICK_ALIGN_RAD
    )  # fmt: skip


def search_turn(pose: Pose) -> Pose:
    """Stay put and keep turning: the target heading is always a little further round."""
    return (pose[0], pose[1], pose[2] + SEARCH_TURN_RAD)


SIM_SKILLS = BallSkills(approach, ready_to_kick, search_turn)
