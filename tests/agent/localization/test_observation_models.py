"""The motion and observation models against values worked out by hand."""

import math

import numpy as np
import pytest

from agent.localization.models import (
    LineTable,
    MotionNoise,
    apply_odometry,
    landmark_likelihood,
    line_likelihood,
    negative_likelihood,
    posts_in_view,
    sample_motion,
)
from agent.localization.observations import LandmarkObservation, LineObservation, Odometry, View
from playbook.field import ConcreteLine

ZERO = MotionNoise(0.0, 0.0, 0.0, 0.0, 1e-12, 1e-12)


def test_odometry_is_applied_in_the_robot_frame():
    # Facing +y (heading pi/2): forward 0.5 goes to +y, left 0.1 goes to -x.
    p = np.array([[1.0, 2.0, math.pi / 2]])
    apply_odometry(p, 0.5, 0.1, 0.2)
    assert p[0] == pytest.approx([0.9, 2.5, math.pi / 2 + 0.2])


def test_motion_noise_grows_with_distance_and_turn():
    # dist 0.5, turn 0.5: 0.003 + 0.1 * 0.5 + 0.02 * 0.5 and 0.003 + 0.1 * 0.5 + 0.1 * 0.5
    sx, sy, sr = MotionNoise().sigmas(Odometry(0.3, 0.4, 0.5))
    assert (sx, sy, sr) == pytest.approx((0.063, 0.063, 0.103))


def test_sampled_motion_spreads_around_the_delta():
    rng = np.random.default_rng(3)
    p = np.zeros((20000, 3))
    odo = Odometry(0.3, 0.4, 0.5)
    sample_motion(p, odo, MotionNoise(), rng)
    # At heading 0 the robot frame is the field frame; the heading moves by dtheta only.
    assert p[:, 0].mean() == pytest.approx(0.3, abs=0.002)
    assert p[:, 1].mean() == pytest.approx(0.4, abs=0.002)
    assert p[:, 0].std() == pytest.approx(0.063, rel=0.03)
    assert p[:, 2].std() == pytest.approx(0.103, rel=0.03)
    q = np.zeros((3, 3))
    sample_motion(q, odo, ZERO, rng)
    assert q[:, 0] == pytest.approx([0.3] * 3) and q[:, 2] == pytest.approx([0.5] * 3)


def post(d, b, candidates, sd=0.1, sb=0.05):
    return LandmarkObservation("post", d, b, tuple(candidates), sd, sb, goal=1)


def test_landmark_likelihood_by_hand():
    # Expected 2.0 m at bearing 0; seen 2.1 m at 0.05 rad: one sigma off in each, exp(-1).
    p = np.array([[0.0, 0.0, 0.0]])
    got = landmark_likelihood(p, post(2.1, 0.05, [(2.0, 0.0)]), floor=0.02)
    assert got[0] == pytest.approx(0.02 + 0.98 * math.exp(-1.0))


def test_an_ambiguous_post_fits_both_hypotheses():
    # Facing +x the candidate (2, 0) is dead ahead; facing +y the candidate (0, 2) is.
    p = np.array([[0.0, 0.0, 0.0], [0.0, 0.0, math.pi / 2]])
    both = landmark_likelihood(p, post(2.0, 0.0, [(2.0, 0.0), (0.0, 2.0)]), floor=0.0)
    assert both == pytest.approx([1.0, 1.0])
    one = landmark_likelihood(p, post(2.0, 0.0, [(2.0, 0.0)]), floor=0.0)
    # The second particle sees (2, 0) at -pi/2: (pi/2) / 0.05 sigmas off.
    assert one[0] == pytest.approx(1.0)
    assert one[1] == pytest.approx(math.exp(-0.5 * (math.pi / 2 / 0.05) ** 2))


LINE_X1 = LineTable.of((ConcreteLine("x=1", 1.0, -1.0, 1.0, 1.0),))


def test_line_table_normal_form():
    # The line x = 1 from (1,-1) to (1,1): direction +y, normal turned +90 degrees is -x.
    assert LINE_X1.phi[0] == pytest.approx(math.pi)
    assert LINE_X1.rho[0] == pytest.approx(-1.0)
    assert (LINE_X1.t0[0], LINE_X1.t1[0]) == pytest.approx((-1.0, 1.0))


def test_line_likelihood_by_hand():
    obs = LineObservation.from_segment((1.0, -0.5), (1.0, 0.5), 0.1, 0.05)
    p = np.array([[0.0, 0.0, 0.0], [0.2, 0.0, 0.0], [0.0, 0.0, 0.1]])
    got = line_likelihood(p, obs, LINE_X1, floor=0.05)
    assert got[0] == pytest.approx(1.0)
    # 0.8 m instead of 1.0: two sigmas, exp(-2).
    assert got[1] == pytest.approx(0.05 + 0.95 * math.exp(-2.0))
    # Turned by 0.1 rad the normal is seen at -0.1: two sigmas; the distance is still 1.
    assert got[2] == pytest.approx(0.05 + 0.95 * math.exp(-2.0))


def test_a_line_does_not_explain_a_segment_beyond_its_end():
    # From (0, 3) the seen segment's midpoint lands at (1, 3), 2 m past the line's end.
    obs = LineObservation.from_segment((1.0, -0.5), (1.0, 0.5), 0.1, 0.05)
    p = np.array([[0.0, 3.0, 0.0]])
    assert line_likelihood(p, obs, LINE_X1, margin=0.3, floor=0.05)[0] == pytest.approx(0.05)


def test_negative_information_counts_missing_posts():
    posts = np.array([[2.0, 0.3], [2.0, -0.3]])
    view = View(yaw=0.0, half_fov=0.5, max_range=4.0)
    p = np.array([[0.0, 0.0, 0.0], [0.0, 0.0, math.pi], [0.0, 0.0, 0.4]])
    # Facing the goal both posts are in view; facing away none; turned 0.4 rad the post at
    # -0.3 is 0.4 + atan(0.15) = 0.549 rad off centre, beyond 0.9 * 0.5.
    assert posts_in_view(p, posts, view).tolist() == [2, 0, 1]
    assert negative_likelihood(p, posts, 0, view, miss=0.3) == pytest.approx([0.09, 1.0, 0.3])
    assert negative_likelihood(p, posts, 1, view, miss=0.3) == pytest.approx([0.3, 1.0, 1.0])
