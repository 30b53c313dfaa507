"""Perception: what a robot can see, how noisy it is, and the world model it keeps."""

import math

import numpy as np
import pytest

from coordination.sim.perception import (
    BallTracker,
    Perception,
    PerceptionConfig,
    relative_to_field,
    visible,
)

EXACT = PerceptionConfig(
    miss_probability=0.0, miss_per_m=0.0, range_sigma_m=0.0, range_sigma_per_m=0.0,
    bearing_sigma_rad=0.0, pose_sigma_xy_m=0.0, pose_sigma_theta_rad=0.0,
)  # fmt: skip


def see(poses, ball, config=EXACT, can_see=None):
    n = len(poses)
    can = [True] * n if can_see is None else can_see
    return [ok for ok, _, _ in visible(poses, can, [True] * n, ball, config)]


def test_ball_in_front_is_seen():
    assert see([(0, 0, 0)], (2, 0)) == [True]


def test_ball_occluded_by_another_robot_is_not_seen():
    # Robot 1 stands on the line from robot 0 to the ball; robot 1 itself sees it.
    assert see([(0, 0, 0), (1.0, 0.05, 0)], (2, 0)) == [False, True]


def test_a_robot_beside_the_line_of_sight_does_not_occlude():
    assert see([(0, 0, 0), (1.0, 0.5, 0)], (2, 0)) == [True, True]


def test_a_robot_behind_the_ball_does_not_occlude():
    assert see([(0, 0, 0), (3.0, 0.0, math.pi)], (2, 0)) == [True, True]


def test_ball_outside_the_field_of_view_is_not_seen():
    narrow = PerceptionConfig(fov_rad=math.radians(60))
    assert see([(0, 0, 0)], (1, 1), narrow) == [False]  # 45 degrees off the nose
    assert see([(0, 0, 0)], (-1, 0)) == [False]  # behind, default 180 degrees
    assert see([(0, 0, math.pi)], (-1, 0)) == [True]


def test_ball_out_of_range_is_not_seen():
    assert see([(0, 0, 0)], (EXACT.max_range_m + 0.1, 0)) == [False]


def test_a_fallen_robot_sees_nothing():
    assert see([(0, 0, 0)], (1, 0), can_see=[False]) == [False]


def test_range_noise_grows_with_distance():
    config = PerceptionConfig(miss_probability=0.0, miss_per_m=0.0)
    n = 400
    poses = [(0.0, 0.0, 0.0)] * n
    errors = {}
    for d in (0.5, 3.0):
        p = Perception(n, replace_pose_noise(config), np.random.default_rng(11))
        obs = p.observe(poses, [True] * n, [False] * n, (d, 0.0), 1 / 30)
        measured = np.hypot(*np.array(obs.ball_relative).T)
        errors[d] = float(np.std(measured - d))
    assert errors[3.0] > 3 * errors[0.5]
    expected = config.range_sigma_m + config.range_sigma_per_m * 3.0
    assert errors[3.0] == pytest.approx(expected, rel=0.15)


def replace_pose_noise(config: PerceptionConfig) -> PerceptionConfig:
    from dataclasses import replace

    return replace(config, pose_sigma_xy_m=0.0, pose_sigma_theta_rad=0.0)


def test_misses_are_more_likely_far_away():
    config = replace_pose_noise(PerceptionConfig(miss_probability=0.05, miss_per_m=0.1))
    n = 2000
    rates = []
    for d in (0.5, 4.0):
        p = Perception(n, config, np.random.default_rng(3))
        obs = p.observe([(0.0, 0.0, 0.0)] * n, [True] * n, [False] * n, (d, 0.0), 0.1)
        rates.append(1.0 - float(np.mean(obs.ball_seen)))
    assert rates[0] == pytest.approx(0.05 + 0.05, abs=0.03)
    assert rates[1] == pytest.approx(0.05 + 0.4, abs=0.05)


def test_pose_error_keeps_its_spread_and_robots_disagree():
    config = PerceptionConfig()
    n = 500
    p = Perception(n, config, np.random.default_rng(8))
    poses = [(0.0, 0.0, 0.0)] * n
    for _ in range(300):
        obs = p.observe(poses, [True] * n, [False] * n, (1.0, 0.0), 1 / 30)
    err = np.array(obs.pose_estimate)
    assert np.std(err[:, 0]) == pytest.approx(config.pose_sigma_xy_m, rel=0.15)
    # The same ball, seen by robots in the same place, lands in different places.
    balls = [
        relative_to_field(pose, rel)
        for pose, rel, seen in zip(obs.pose_estimate, obs.ball_relative, obs.ball_seen, strict=True)
        if seen
    ]
    assert np.std([b[0] for b in balls]) > 0.02


def test_same_seed_same_observations():
    a = Perception(3, PerceptionConfig(), np.random.default_rng(4))
    b = Perception(3, PerceptionConfig(), np.random.default_rng(4))
    poses = [(0.0, 0.0, 0.0), (1.0, 1.0, 1.0), (-1.0, 0.0, 3.0)]
    for _ in range(5):
        oa = a.observe(poses, [True] * 3, [True] * 3, (0.5, 0.5), 0.1)
        ob = b.observe(poses, [True] * 3, [True] * 3, (0.5, 0.5), 0.1)
        assert oa == ob


def test_tracker_follows_sightings_and_ages_without_them():
    tracker = BallTracker(1)
    p = Perception(1, EXACT, np.random.default_rng(0))
    poses = [(0.0, 0.0, 0.0)]
    for k in range(30):
        obs = p.observe(poses, [True], [False], (1.0, 0.5), 1 / 30)
        tracker.update(k / 30, 1 / 30, obs)
    assert tracker.ball[0] == pytest.approx((1.0, 0.5), abs=1e-6)
    assert tracker.age(29 / 30)[0] == 0.0
    assert tracker.frames_seen[0] == 30
    obs = p.observe(poses, [False], [False], (1.0, 0.5), 1 / 30)
    tracker.update(1.0 + 1 / 30, 1 / 30, obs)
    assert tracker.age(2.0)[0] == pytest.approx(2.0 - 29 / 30)
    assert tracker.frames_seen[0] == 29
    tracker.forget(0)
    assert math.isinf(tracker.age(3.0)[0])


def test_tracker_estimates_stay_on_the_carpet():
    tracker = BallTracker(1, bounds=(1.0, 1.0))
    p = Perception(1, EXACT, np.random.default_rng(0))
    obs = p.observe([(0.0, 0.0, 0.0)], [True], [False], (0.5, 0.0), 1 / 30)
    tracker.update(0.0, 1 / 30, obs)
    tracker.velocity[0] = (3.0, 3.0)
    blind = p.observe([(0.0, 0.0, 0.0)], [False], [False], (0.5, 0.0), 1 / 30)
    for k in range(60):
        tracker.update((k + 1) / 30, 1 / 30, blind)
    x, y = tracker.ball[0]
    assert abs(x) <= 1.0 and abs(y) <= 1.0
