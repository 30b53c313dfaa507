"""The simulated body's camera: goal colours agree between the teams, the head follows its
requests, one picture per truth at the camera's rate, the ball's pixels counted."""

import math

import numpy as np
import pytest

from agent.platform.base import HeadRequest
from agent.platform.sim_camera import SimCamera, goals_for
from playbook.field import NAO2008

TRUTH = {"pose": [-1.0, 0.0, 0.0], "ball": [-0.2, 0.0], "robots": [[1.0, 0.5, False]]}


def test_both_teams_paint_each_real_goal_in_one_colour():
    home, away = goals_for(0), goals_for(1)
    assert home[-1] == away[1] and home[1] == away[-1] and home[-1] != home[1]


def test_head_moves_toward_its_request_at_its_speed():
    cam = SimCamera(NAO2008, 0)
    cam.move_head(HeadRequest(1.0, 0.3, speed=2.0), 0.1)
    assert cam.head == (0.2, 0.2)
    for _ in range(10):
        cam.move_head(HeadRequest(1.0, 0.3, speed=2.0), 0.1)
    assert cam.head == (1.0, 0.3)
    # The camera pose turns with the head: its optical axis points along the yaw.
    pose = cam.pose()
    assert math.atan2(pose[1, 0], pose[0, 0]) == pytest.approx(1.0)


def test_one_picture_per_truth_at_the_camera_rate_and_the_ball_counted():
    cam = SimCamera(NAO2008, 0, stride=2, rng=np.random.default_rng(0))
    cam.move_head(HeadRequest(0.0, 0.4, speed=10.0), 1.0)  # look down at the ball ahead
    cam.see_world(TRUTH)
    shot = cam.capture()
    assert shot is not None and shot.image.shape == (240, 320, 2)
    assert shot.ball_visible  # a ball 0.8 m ahead fills many pixels
    assert cam.capture() is None  # the truth was used up (and a frame between)
    cam.see_world(TRUTH)
    assert cam.capture() is not None
    cam.see_world(TRUTH)
    assert cam.capture() is None  # between frames at half the rate
    cam.see_world({**TRUTH, "ball": [-5.0, 3.0]})  # behind the robot
    shot = cam.capture()
    assert shot is not None and shot.ball_pixels == 0
