"""The agent's ball skills, as the team brain asks for them (``coordination.brain``'s
``BallSkills``): the player FSA's own geometry, so the brain's walk target and kick advice
agree with what the chaser states do."""

from __future__ import annotations

import math

from agent.behavior.geometry import Point, Pose, behind, to_robot, wrap
from coordination.brain import BallSkills

KICK_SPOT_M = 0.2  # where positionForKick stands, behind the ball
KICK_REACH_M = 0.32
KICK_ALIGN_RAD = 0.3
SEARCH_TURN_RAD = 1.0


def kick_spot(pose: Pose, ball: Point, goal: Point) -> Pose:
    return behind(ball, goal, KICK_SPOT_M)


def ready_to_kick(pose: Pose, ball: Point, goal: Point) -> bool:
    """The ball is within reach in front of the robot, and the robot faces ``goal``."""
    fx, fy = to_robot(pose, ball[0], ball[1])
    want = math.atan2(goal[1] - ball[1], goal[0] - ball[0])
    return (math.hypot(fx, fy) < KICK_REACH_M and abs(math.atan2(fy, fx)) < KICK_ALIGN_RAD
            and abs(wrap(pose[2] - want)) < KICK_ALIGN_RAD)  # fmt: skip


def search_turn(pose: Pose) -> Pose:
    return (pose[0], pose[1], pose[2] + SEARCH_TURN_RAD)


AGENT_SKILLS = BallSkills(kick_spot, ready_to_kick, search_turn)
