"""The tracking FSA's states. Each sets ``head.request``."""

from __future__ import annotations

import math

from agent.platform.base import HeadRequest

NECK_HEIGHT_M = 0.45  # camera height above the ground, roughly, for the pitch to a ball
YAW_LIMIT = 2.0  # inside HeadYaw's 2.0857 rad
PITCH_MIN, PITCH_MAX = -0.6, 0.5  # inside HeadPitch's -0.672..0.5149 rad
SCAN_YAW, SCAN_PERIOD_S = 1.5, 3.0
LOOK_YAW, LOOK_PITCH, LOOK_PERIOD_S, LOOK_S = 2.0, -0.3, 4.0, 2.0


def lookStraight(head):
    head.request = HeadRequest(0.0, 0.0)
    return head.stay()


def trackBall(head):
    if head.ballLost():
        return head.goNow("scanBall")
    bx, by = head.ball_relative
    yaw = max(-YAW_LIMIT, min(YAW_LIMIT, math.atan2(by, bx)))
    pitch = math.atan2(NECK_HEIGHT_M, max(math.hypot(bx, by), 0.05))
    head.request = HeadRequest(yaw, max(PITCH_MIN, min(PITCH_MAX, pitch)))
    return head.stay()


def scanBall(head):
    if not head.ballLost() and head.ball_age == 0.0:
        return head.goNow("trackBall")
    phase = 2.0 * math.pi * head.stateTime / SCAN_PERIOD_S
    head.request = HeadRequest(SCAN_YAW * math.sin(phase), 0.35 if math.cos(phase) > 0 else 0.1)
    return head.stay()


def lookAround(head):
    if head.stateTime > LOOK_S:
        return head.goLater("trackBall" if not head.ballLost() else "scanBall")
    phase = 2.0 * math.pi * head.stateTime / LOOK_PERIOD_S
    head.request = HeadRequest(LOOK_YAW * math.sin(phase), LOOK_PITCH)
    return head.stay()
