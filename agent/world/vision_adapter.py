"""From vision's frame result to the world model's percepts: the landmarks (see
``agent.localization.vision_adapter``), the ball and the robots (an opponent is a robot whose
marking is not the own team's colour)."""

from __future__ import annotations

from dataclasses import dataclass

from agent.localization.observations import LandmarkFrame, Odometry
from agent.localization.vision_adapter import VisionErrors, landmarks_from_vision
from agent.vision.camera import Camera
from agent.vision.process import FrameResult
from agent.world.percepts import BallObservation, Percepts, RobotObservation
from playbook.field import FieldGeometry

DEFAULT_LANDMARK_ERRORS = VisionErrors()


@dataclass(frozen=True)
class ObjectErrors:
    ball: tuple[float, float] = (0.03, 0.05)
    ball_bearing: float = 0.03
    robot: tuple[float, float] = (0.1, 0.1)
    robot_bearing: float = 0.05


def percepts_from_vision(
    result: FrameResult | None,
    camera: Camera | None,
    *,
    dt: float,
    odometry: Odometry,
    field: FieldGeometry,
    goals: dict[int, str],
    own_colour: str,
    landmark_errors: VisionErrors = DEFAULT_LANDMARK_ERRORS,
    errors: ObjectErrors = ObjectErrors(),
) -> Percepts:
    """``result`` None: no camera frame this step (the filters only predict)."""
    if result is None or camera is None:
        return Percepts(dt, odometry, LandmarkFrame())
    ball = None
    if result.ball is not None:
        b = result.ball
        a, k = errors.ball
        ball = BallObservation(b.distance, b.bearing, a + k * b.distance, errors.ball_bearing)
    a, k = errors.robot
    robots = tuple(
        RobotObservation(
            r.distance, r.bearing, a + k * r.distance, errors.robot_bearing, r.team != own_colour
        )
        for r in result.robots
    )
    landmarks = landmarks_from_vision(result, camera, field, goals, landmark_errors)
    return Percepts(dt, odometry, landmarks, ball, robots)
