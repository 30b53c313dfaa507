"""The walk's odometry as a simulator's walk model."""

import math

import pytest

from agent.motion.footsteps import compose
from agent.motion.odometer import WalkOdometer
from agent.motion.walk import WalkGenerator
from agent.platform.base import MotionKind, MotionRequest

WALK = MotionRequest(MotionKind.WALK, velocity=(0.2, 0.0, 0.4))


def test_deltas_add_up_to_the_walks_own_path_whatever_the_frame_rate():
    reference = WalkGenerator()
    reference.set_velocity(WALK.velocity)
    for _ in range(500):
        end = reference.sample(0.012)
    for frame_s in (0.012, 0.1, 0.06):
        odo, pose = WalkOdometer(), (0.0, 0.0, 0.0)
        for _ in range(round(6.0 / frame_s)):
            pose = compose(pose, odo.advance(WALK, frame_s))
        assert pose[:2] == pytest.approx(end.torso[:2], abs=1e-6)
        assert math.remainder(pose[2] - end.torso[2], 2 * math.pi) == pytest.approx(0, abs=1e-9)


def test_a_kick_or_stand_request_stops_the_walk():
    odo = WalkOdometer()
    for _ in range(30):
        odo.advance(WALK, 0.1)
    assert odo.command != (0.0, 0.0, 0.0)
    for _ in range(30):
        moved = odo.advance(MotionRequest(MotionKind.KICK), 0.1)
    assert odo.standing and moved == pytest.approx((0.0, 0.0, 0.0), abs=1e-4)


def test_simulator_velocity_commands_drive_the_same_walk():
    by_request, by_velocity = WalkOdometer(), WalkOdometer()
    for _ in range(40):
        a = by_request.advance(WALK, 0.1)
        b = by_velocity.advance_velocity(WALK.velocity, 0.1)
        assert a == pytest.approx(b)
    for _ in range(30):
        by_velocity.advance_velocity((0.0, 0.0, 0.0), 0.1)
    assert by_velocity.standing
