"""What the world tells an agent's camera (team frame) and what it makes of the beliefs the
agents report: errors and ball counts checked against hand-computed values."""

import math

import numpy as np
import pytest

from coordination.sim.beliefs import BeliefTally, truth_for

TEAMS = [0, 0, 1]
POSES = np.array([[-1.0, 0.5, 0.25], [1.0, -1.0, 0.0], [2.0, 1.0, math.pi / 2]])
BALL = (0.5, -0.25)
COMMAND = [(0.2, 0.0, 0.1), (0.0, 0.0, 0.0), (0.1, -0.1, -0.5)]


def test_home_truth_is_the_world_and_odometry_the_command_over_the_frame():
    m = truth_for(0, TEAMS, POSES, BALL, [True, True, True], COMMAND, 0.1)
    assert m["truth"]["pose"] == [-1.0, 0.5, 0.25]
    assert m["truth"]["ball"] == [0.5, -0.25]
    assert m["truth"]["robots"] == [[1.0, -1.0, True], [2.0, 1.0, False]]
    assert m["odometry"] == pytest.approx([0.02, 0.0, 0.01])


def test_away_truth_is_turned_half_round_and_robots_off_the_field_are_left_out():
    m = truth_for(2, TEAMS, POSES, BALL, [True, False, True], COMMAND, 0.1)
    x, y, h = m["truth"]["pose"]
    assert (x, y) == (-2.0, -1.0) and h == pytest.approx(-math.pi / 2)
    assert m["truth"]["ball"] == [-0.5, 0.25]
    assert m["truth"]["robots"] == [[1.0, -0.5, False]]  # robot 1 is off the field
    assert m["odometry"] == pytest.approx([0.01, -0.01, -0.05])  # robot frame: not turned


def _belief(pose, seen=None, visible=None, lost=False, particles=None):
    p = np.zeros((0, 3), np.float32) if particles is None else np.asarray(particles, np.float32)
    return {
        "pose": list(pose),
        "cov": [0.04, 0.01, 0.0, 0.01, 0.09, 0.0, 0.0, 0.0, 0.01],
        "lost": lost,
        "particles": p.tobytes(),
        "ball_seen": seen,
        "ball_visible": visible,
    }


def test_tally_measures_error_in_the_robots_team_frame():
    tally = BeliefTally({0: (0, 1), 2: (1, 3)})
    # home 1: 0.3 and 0.4 m off (0.5 m), 0.1 rad; then exact.
    tally.record(0, _belief((-0.7, 0.9, 0.35), True, True), POSES[0], True)
    tally.record(0, _belief((-1.0, 0.5, 0.25), False, True), POSES[0], True)
    tally.record(0, _belief((5.0, 5.0, 0.0)), POSES[0], False)  # off the field: not counted
    # away 3 reports in its frame, where it truly stands at (-2, -1, -pi/2): 1 m off in x.
    tally.record(2, _belief((-1.0, -1.0, -math.pi / 2), None, None, lost=True), POSES[2], True)
    r = tally.report()
    home1 = r["localization"]["home 1"]
    assert home1["mean_error_m"] == pytest.approx(0.25)
    assert home1["heading_error_mean_rad"] == pytest.approx(0.05)
    assert home1["frames"] == 2 and home1["lost_fraction"] == 0.0
    away3 = r["localization"]["away 3"]
    assert away3["mean_error_m"] == pytest.approx(1.0) and away3["lost_fraction"] == 1.0
    assert away3["heading_error_mean_rad"] == pytest.approx(0.0, abs=1e-12)
    assert r["ball_seen"]["home 1"] == {"frames": 2, "seen": 1, "seen_fraction": 0.5,
                                        "visible": 2, "recall": 0.5}  # fmt: skip
    assert r["ball_seen"]["away"]["frames"] == 0  # no camera frame in that report
    assert r["localization"]["home"]["mean_error_m"] == pytest.approx(0.25)


def test_latest_belief_of_the_away_team_is_drawn_in_the_world_frame():
    tally = BeliefTally({2: (1, 3)})
    tally.record(2, _belief((-2.0, -1.0, 0.0), particles=[[-2.0, -1.0, 0.0]]), POSES[2], True)
    b = tally.latest()[2]
    assert b.pose[:2] == (2.0, 1.0) and abs(b.pose[2]) == pytest.approx(math.pi)
    assert b.covariance_xy == ((0.04, 0.01), (0.01, 0.09))
    assert b.particles.tolist() == [[2.0, 1.0, pytest.approx(math.pi)]]
