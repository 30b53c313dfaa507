import math

import numpy as np
import pytest

from agent.localization.observations import PoseEstimate
from agent.world.ball import BallFilter
from agent.world.kalman import ConstantVelocityKF, sighting_in_field
from agent.world.percepts import BallObservation

AT_ORIGIN = PoseEstimate((0.0, 0.0, 0.0))


def seen_at(x, y, sd=0.02, sb=0.01):
    return BallObservation(math.hypot(x, y), math.atan2(y, x), sd, sb)


def test_the_pose_uncertainty_widens_the_sighting():
    # 2 m ahead; a heading sigma of 0.1 rad adds (2 * 0.1)^2 across the line of sight.
    cov = np.diag([0.0, 0.0, 0.01])
    _, r = sighting_in_field((0.0, 0.0, 0.0), cov, 2.0, 0.0, 0.1, 0.0001)
    assert r[0, 0] == pytest.approx(0.01)
    assert r[1, 1] == pytest.approx(4 * 0.01 + 4 * 1e-8)


def test_one_kalman_update_by_hand():
    # Prior position variance 0.04, measurement variance 0.01: gain 0.8.
    kf = ConstantVelocityKF((0.0, 0.0), 0.2, 1.0, 1.0, 1.0)
    kf.update(np.array([1.0, 0.0]), np.diag([0.01, 0.01]))
    assert kf.position == pytest.approx((0.8, 0.0))
    assert kf.p[0, 0] == pytest.approx(0.04 * 0.2)


def test_the_ball_filter_learns_the_velocity_of_a_rolling_ball():
    f = BallFilter()
    dt = 1.0 / 30.0
    for k in range(60):
        f.predict(dt)
        # A ball rolling at 0.5 m/s along +y, 1 m ahead, seen every frame.
        f.update(AT_ORIGIN, seen_at(1.0, 0.5 * k * dt))
    e = f.estimate()
    assert e.velocity[1] == pytest.approx(0.5, abs=0.1)
    assert e.position[1] == pytest.approx(0.5 * 59 * dt, abs=0.05)
    assert e.age == 0.0 and e.frames == 60


def test_a_ball_that_jumps_restarts_the_filter_after_three_sightings():
    f = BallFilter()
    for _ in range(10):
        f.predict(0.033)
        f.update(AT_ORIGIN, seen_at(1.0, 0.0))
    for k in range(3):
        f.predict(0.033)
        f.update(AT_ORIGIN, seen_at(3.0, 1.0))
        moved = f.estimate().position[0] > 2.0
        assert moved == (k == 2)


def test_age_and_relative_position():
    f = BallFilter()
    assert f.estimate() is None
    f.update(PoseEstimate((1.0, 1.0, math.pi / 2)), seen_at(2.0, 0.0))
    f.predict(0.5)
    f.update(AT_ORIGIN, None)
    e = f.estimate()
    # Seen 2 m ahead of a robot at (1, 1) facing +y: at (1, 3).
    assert e.position == pytest.approx((1.0, 3.0), abs=1e-6)
    assert e.age == pytest.approx(0.5) and e.frames == 0
    assert e.relative((1.0, 1.0, math.pi / 2)) == pytest.approx((2.0, 0.0), abs=1e-6)


def test_the_belief_feeds_the_team_brain():
    from agent.world.model import WorldBelief

    f = BallFilter()
    f.update(AT_ORIGIN, seen_at(1.0, 0.5))
    p = WorldBelief(AT_ORIGIN, f.estimate(), ()).perceived(fallen=False)
    assert p.pose == (0.0, 0.0, 0.0) and p.ball == pytest.approx((1.0, 0.5))
    assert (p.ball_age, p.ball_frames, p.fallen) == (0.0, 1, False)
    never = WorldBelief(AT_ORIGIN, None, ()).perceived(fallen=True)
    assert never.ball_age == math.inf and never.fallen
