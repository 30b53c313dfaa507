"""The agent's own perception on rendered frames: the start prior on the sidelines, the
estimate converging on a robot standing on one, the ball seen, the belief on the wire."""

import math

import numpy as np
import pytest

from agent.platform.base import HeadRequest, SensorFrame
from agent.platform.sim_camera import SimCamera
from agent.world.estimated import WIRE_PARTICLES, EstimatedPerception, sideline_prior
from playbook.field import NAO2008

# Where the referee has a home robot wait in INITIAL: own half, right sideline, facing in.
POSE = (-1.5, -NAO2008.half_width, math.pi / 2)
TRUTH = {"pose": list(POSE), "ball": [0.0, 0.0], "robots": [[-3.0, -2.0, True]]}


def test_the_start_prior_lies_on_the_sidelines_of_the_own_half_facing_in():
    p = sideline_prior(NAO2008, 400, np.random.default_rng(0))
    assert (p[:, 0] <= 0.0).all() and (p[:, 0] >= -NAO2008.half_length).all()
    off = np.abs(np.abs(p[:, 1]) - NAO2008.half_width)
    assert np.median(off) < 0.15
    facing_in = np.cos(p[:, 2] + np.sign(p[:, 1]) * math.pi / 2)  # 1: straight in
    assert np.median(facing_in) > 0.95
    assert 100 < (p[:, 1] > 0).sum() < 300  # both sidelines


def _run(frames: int, side: int = 0):
    cam = SimCamera(NAO2008, side, rng=np.random.default_rng(1))
    per = EstimatedPerception(cam, np.random.default_rng(2))
    seen = []
    for k in range(frames):
        cam.see_world(TRUTH)
        per.perceive(SensorFrame(time_s=k / 10, odometry=(0.0, 0.0, 0.0)))
        seen.append(per.ball_seen)
        cam.move_head(HeadRequest(1.5 * math.sin(k / 4), 0.3), 0.1)  # a slow scan
    return per, seen


@pytest.mark.parametrize("side", [0, 1])  # the away team sees the goals' colours swapped
def test_a_robot_on_the_sideline_localizes_from_its_camera_and_sees_the_ball(side):
    per, seen = _run(30, side)
    x, y, h = per.belief.pose.pose
    # Independent bound: a tenth of the 3 m half length along x, and well under the 4 m
    # between the two sideline hypotheses across.
    assert math.hypot(x - POSE[0], y - POSE[1]) < 0.3
    assert abs(math.remainder(h - POSE[2], 2 * math.pi)) < 0.2
    assert any(seen)  # the scan passed over the ball on the centre spot
    w = per.wire()
    particles = np.frombuffer(w["particles"], dtype=np.float32).reshape(-1, 3)
    assert len(particles) == WIRE_PARTICLES
    assert w["pose"] == list(per.belief.pose.pose) and len(w["cov"]) == 9
    # Asked again for the same moment, the same percept (the body looked ahead).
    again = per.perceive(SensorFrame(time_s=2.9))
    assert again[0] == per.belief.pose.pose
