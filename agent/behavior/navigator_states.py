"""The navigator's states. Each sets ``nav.request``, the motion request of this frame."""

from __future__ import annotations

import math

from agent.behavior.geometry import to_robot_pose, wrap
from agent.platform.base import MotionKind, MotionRequest

ARRIVE_M = 0.08
ARRIVE_RAD = 0.15
FACING_RAD = 0.25  # spin-walk-spin: walk once facing the goal within this
RESPIN_RAD = 0.6  # ... and spin again if walking has turned it further off

#: The states that are on their way to ``nav.goal``: a new goal does not restart them.
GOING = frozenset(("omniWalk", "spin", "walkStraight", "finalSpin", "atGoal"))


def _walk_to(nav, goal):
    nav.request = MotionRequest(MotionKind.WALK_TO, target=to_robot_pose(nav.pose, goal))


def sit(nav):
    nav.request = MotionRequest(MotionKind.SIT)
    return nav.stay()


def stop(nav):
    nav.request = MotionRequest(MotionKind.STAND)
    return nav.stay()


def kick(nav):
    nav.request = MotionRequest(MotionKind.KICK)
    return nav.stay()


def omniWalk(nav):
    if nav.mode != "omni":
        return nav.goNow("spin")
    if nav.arrived():
        return nav.goNow("atGoal")
    _walk_to(nav, nav.goal)
    return nav.stay()


def atGoal(nav):
    if not nav.arrived() and nav.distance() > 2 * ARRIVE_M:
        return nav.goNow("omniWalk" if nav.mode == "omni" else "spin")
    nav.request = MotionRequest(MotionKind.STAND)
    return nav.stay()


def _bearing(nav):
    gx, gy = nav.goal[0] - nav.pose[0], nav.goal[1] - nav.pose[1]
    return math.atan2(gy, gx)


def spin(nav):
    """Turn on the spot to face the goal (or to its heading when already there)."""
    if nav.distance() < ARRIVE_M:
        return nav.goNow("finalSpin")
    face = _bearing(nav)
    if abs(wrap(face - nav.pose[2])) < FACING_RAD:
        return nav.goNow("walkStraight")
    _walk_to(nav, (nav.pose[0], nav.pose[1], face))
    return nav.stay()


def walkStraight(nav):
    if nav.distance() < ARRIVE_M:
        return nav.goNow("finalSpin")
    face = _bearing(nav)
    if abs(wrap(face - nav.pose[2])) > RESPIN_RAD:
        return nav.goLater("spin")
    _walk_to(nav, (nav.goal[0], nav.goal[1], face))
    return nav.stay()


def finalSpin(nav):
    if nav.distance() > 2 * ARRIVE_M:
        return nav.goLater("spin")
    if abs(wrap(nav.goal[2] - nav.pose[2])) < ARRIVE_RAD:
        return nav.goNow("atGoal")
    _walk_to(nav, (nav.pose[0], nav.pose[1], nav.goal[2]))
    return nav.stay()


def walkStraightForever(nav):
    nav.request = MotionRequest(MotionKind.WALK, velocity=nav.forever)
    return nav.stay()


def spinForever(nav):
    nav.request = MotionRequest(MotionKind.WALK, velocity=nav.forever)
    return nav.stay()
