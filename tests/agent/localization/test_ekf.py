"""The EKF against one predict and one correction worked out by hand."""

import math

import numpy as np
import pytest

from agent.localization.ekf import EKFConfig, ExtendedKalmanLocalizer
from agent.localization.models import MotionNoise
from agent.localization.observations import LandmarkFrame, LandmarkObservation, Odometry
from playbook.field import NAO2008

QUIET = MotionNoise(0.0, 0.0, 0.0, 0.0, 0.0, 0.0)


def ekf(mean, sigmas):
    f = ExtendedKalmanLocalizer(NAO2008, EKFConfig(noise=QUIET))
    f.mean = np.array(mean, dtype=float)
    f.cov = np.diag(np.square(sigmas))
    return f


def test_predict_by_hand():
    # Facing +y, 1 m forward: to (0, 1). The heading's variance spreads into x by the lever
    # arm: dx/dtheta = -sin(th) dx - cos(th) dy = -1, so var x = 0.01 + 1 * 0.04.
    f = ekf([0.0, 0.0, math.pi / 2], [0.1, 0.1, 0.2])
    f.predict(Odometry(1.0, 0.0, 0.0))
    assert f.mean == pytest.approx([0.0, 1.0, math.pi / 2])
    assert f.cov[0, 0] == pytest.approx(0.05)
    assert f.cov[1, 1] == pytest.approx(0.01)
    assert f.cov[0, 2] == pytest.approx(-0.04)


def test_one_landmark_update_by_hand():
    # At the origin facing +x, a landmark at (2, 0) is seen at 2.1 m, bearing 0.
    # H = [[-1, 0, 0], [0, -1/2, -1]]; P = diag(0.01, 0.01, 0.04); R = diag(0.01, 0.0025).
    # S = diag(0.02, 0.25 * 0.01 + 0.04 + 0.0025 = 0.045); K[0, 0] = -0.01 / 0.02 = -0.5.
    # The robot moves back by 0.5 * 0.1 m; P'xx = 0.005, P'yy = (1 - 0.0025 / 0.045) 0.01,
    # P'thth = (1 - 0.04 / 0.045) 0.04, P'y,th = -(0.005 / 0.045) 0.04.
    f = ekf([0.0, 0.0, 0.0], [0.1, 0.1, 0.2])
    obs = LandmarkObservation("post", 2.1, 0.0, ((2.0, 0.0),), 0.1, 0.05, goal=1)
    f.update(LandmarkFrame((obs,)))
    assert f.mean == pytest.approx([-0.05, 0.0, 0.0])
    assert f.cov[0, 0] == pytest.approx(0.005)
    assert f.cov[1, 1] == pytest.approx(0.01 * (1 - 0.0025 / 0.045))
    assert f.cov[2, 2] == pytest.approx(0.04 * (1 - 0.04 / 0.045))
    assert f.cov[1, 2] == pytest.approx(-0.04 * 0.005 / 0.045)


def test_an_ambiguous_post_is_committed_to_the_nearer_candidate():
    # The robot at the origin facing +x sees a post 3 m dead ahead; candidates (3, 0.75)
    # and (3, -0.75). Believing itself at y = -0.5 it picks (3, -0.75) and pulls toward y -0.75.
    f = ekf([0.0, -0.5, 0.0], [0.3, 0.3, 0.05])
    obs = LandmarkObservation("post", 3.0, 0.0, ((3.0, 0.75), (3.0, -0.75)), 0.1, 0.02, goal=1)
    f.update(LandmarkFrame((obs,)))
    assert f.mean[1] < -0.5


def test_a_sighting_outside_the_gate_is_ignored_then_resets():
    f = ExtendedKalmanLocalizer(NAO2008, EKFConfig(reset_after=3), start=(0.0, 0.0, 0.0))
    far = LandmarkObservation("post", 0.5, 0.0, ((3.0, 0.75),), 0.05, 0.02, goal=1)
    f.update(LandmarkFrame((far,)))
    assert f.mean == pytest.approx([0.0, 0.0, 0.0]) and f.rejected == 1
    f.update(LandmarkFrame((far, far)))
    # The third rejection resets the position to where the sighting puts it.
    assert f.mean[:2] == pytest.approx([2.5, 0.75]) and f.estimate().lost
