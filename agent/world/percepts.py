"""What the world model takes from vision besides landmarks: the ball and robots, as
robot-frame distance and bearing with the standard deviations vision claims."""

from __future__ import annotations

from dataclasses import dataclass

from agent.localization.observations import LandmarkFrame, Odometry


@dataclass(frozen=True)
class BallObservation:
    distance: float
    bearing: float
    sigma_distance: float
    sigma_bearing: float


@dataclass(frozen=True)
class RobotObservation:
    """A robot seen; ``opponent`` False for a teammate, None when its colour was unclear."""

    distance: float
    bearing: float
    sigma_distance: float
    sigma_bearing: float
    opponent: bool | None = True


@dataclass(frozen=True)
class Percepts:
    """One frame of what the robot sensed: the walk's odometry since the previous frame and
    what vision saw. dt: seconds since the previous frame."""

    dt: float
    odometry: Odometry
    landmarks: LandmarkFrame
    ball: BallObservation | None = None
    robots: tuple[RobotObservation, ...] = ()
