"""Vision's frame result as localization observations: by hand on a built result, and end to
end on a rendered frame."""

import math

import numpy as np
import pytest

from agent.localization.models import landmark_likelihood
from agent.localization.observations import Odometry
from agent.localization.vision_adapter import camera_yaw, landmarks_from_vision
from agent.vision.camera import Camera, Intrinsics, look_pose
from agent.vision.corners import VisualCorner
from agent.vision.goals import Certainty, PostPercept
from agent.vision.lines import VisualLine
from agent.vision.objects import CornerShape, goal_colours
from agent.vision.process import FrameResult, process
from agent.vision.render import Scene, render
from agent.world.vision_adapter import percepts_from_vision
from playbook.field import NAO2008

GOALS = goal_colours()  # own blue, opponent yellow


def post(colour, side, certainty=Certainty.SURE, distance_from="foot"):
    return PostPercept(
        colour, side, certainty, Certainty.SURE, 2.0, 0.1, (2.0, 0.2), (0, 0, 1, 1), distance_from
    )


def result(posts=(), corners=(), lines=()):
    return FrameResult(
        None, tuple(posts), tuple(lines), tuple(corners), (), False, None, (), (None, None)
    )


CAMERA = Camera(Intrinsics(320, 240), look_pose(0.51, 0.25, 0.4))


def test_posts_name_their_goal_and_side():
    frame = landmarks_from_vision(
        result([post("yellow", "left"), post("blue", "left"), post("yellow", "right", Certainty.UNSURE)]),
        CAMERA, NAO2008, GOALS,
    )  # fmt: skip
    a, b, c = frame.landmarks
    # Facing the opponent (yellow, +x) goal its left post is at +y; facing the own goal, -y.
    assert (a.goal, a.candidates) == (1, ((3.0, 0.75),))
    assert (b.goal, b.candidates) == (-1, ((-3.0, -0.75),))
    # Unsure which post: both hypotheses.
    assert set(c.candidates) == {(3.0, 0.75), (3.0, -0.75)}
    # Foot distances: 0.05 + 0.05 * 2 m.
    assert a.sigma_distance == pytest.approx(0.15)


def test_corners_take_their_candidates_or_every_corner_of_the_shape():
    named = VisualCorner((0, 0), CornerShape.T, None, (1.0, 1.0), (0, 1), ("centre_line_plus_y",))
    unnamed = VisualCorner((0, 0), CornerShape.T, None, (1.0, -1.0), (0, 1), ())
    frame = landmarks_from_vision(result(corners=[named, unnamed]), CAMERA, NAO2008, GOALS)
    a, b = frame.landmarks
    assert a.candidates == ((0.0, 2.0),)
    assert a.distance == pytest.approx(math.sqrt(2)) and a.bearing == pytest.approx(math.pi / 4)
    assert len(b.candidates) == 6  # the seed's six T corners


def test_lines_and_the_view():
    line = VisualLine(np.zeros(3), np.zeros(3), (0, 0), (1, 0), 0, 1, ((1.0, -0.5), (1.0, 0.5)))
    short = VisualLine(np.zeros(3), np.zeros(3), (0, 0), (1, 0), 0, 1, ((1.0, 0.0), (1.05, 0.0)))
    frame = landmarks_from_vision(result(lines=[line, short]), CAMERA, NAO2008, GOALS)
    (obs,) = frame.lines
    assert obs.distance == pytest.approx(1.0) and obs.normal == pytest.approx(0.0, abs=1e-12)
    assert frame.view.yaw == pytest.approx(0.4) and camera_yaw(CAMERA) == pytest.approx(0.4)
    assert frame.view.half_fov == pytest.approx(math.radians(61.0) / 2)


def test_a_rendered_frame_explains_the_true_pose():
    truth = (1.0, 0.2, 0.0)  # facing the yellow goal, 2 m off
    shot = render(
        Scene(NAO2008, None, (), GOALS), truth, look_pose(0.51, 0.2, 0.0), Intrinsics(320, 240)
    )
    r = process(shot.frame, shot.camera)
    p = percepts_from_vision(
        r, shot.camera, dt=0.1, odometry=Odometry(), field=NAO2008, goals=GOALS, own_colour="blue"
    )
    posts = [o for o in p.landmarks.landmarks if o.kind == "post"]
    assert posts and all(o.goal == 1 for o in posts)
    poses = np.array([truth, (-1.0, -0.2, math.pi)])  # the truth and its mirror image
    for o in posts:
        like = landmark_likelihood(poses, o, floor=0.0)
        assert like[0] > 0.3 and like[1] < 1e-3
