"""The world model: one place that turns a frame of percepts into the robot's belief, from a
localization filter (the particle filter or the EKF, any ``Localizer``), the ball filter and
the opponent tracker, in that order (the ball and the opponents are placed with this frame's
pose)."""

from __future__ import annotations

import math
from dataclasses import dataclass

from agent.localization.interface import Localizer
from agent.localization.observations import LandmarkFrame, Odometry, PoseEstimate
from agent.world.ball import BallEstimate, BallFilter
from agent.world.opponents import OpponentTrack, OpponentTracker
from agent.world.percepts import Percepts
from coordination.brain import Perceived


@dataclass(frozen=True)
class WorldBelief:
    """The robot's belief after one frame, field frame. ball None: never seen."""

    pose: PoseEstimate
    ball: BallEstimate | None
    opponents: tuple[OpponentTrack, ...]

    def perceived(self, fallen: bool) -> Perceived:
        """The team brain's input (``coordination.brain.Perceived``) from this belief."""
        if self.ball is None:
            return Perceived(self.pose.pose, (0.0, 0.0), math.inf, 0, fallen)
        b = self.ball
        return Perceived(self.pose.pose, b.position, b.age, b.frames, fallen)


class WorldModel:
    def __init__(
        self,
        localizer: Localizer,
        ball: BallFilter | None = None,
        opponents: OpponentTracker | None = None,
    ) -> None:
        self.localizer = localizer
        self.ball = ball if ball is not None else BallFilter()
        self.opponents = opponents if opponents is not None else OpponentTracker()

    def step(self, percepts: Percepts) -> WorldBelief:
        self.localizer.predict(percepts.odometry)
        self.localizer.update(percepts.landmarks)
        pose = self.localizer.estimate()
        self.ball.predict(percepts.dt)
        self.ball.update(pose, percepts.ball)
        self.opponents.predict(percepts.dt)
        self.opponents.update(pose, percepts.robots, percepts.landmarks.view)
        return WorldBelief(pose, self.ball.estimate(), self.opponents.tracks())

    def coast(self, dt: float, odometry: Odometry) -> WorldBelief:
        """A frame without a camera image: the filters only predict (the walk's odometry
        moves the pose; the ball and the opponents age), so counts of consecutive sightings
        run on over frames the camera did not take."""
        self.localizer.predict(odometry)
        self.localizer.update(LandmarkFrame())  # nothing seen: the estimate follows the walk
        pose = self.localizer.estimate()
        self.ball.predict(dt)
        self.opponents.predict(dt)
        return WorldBelief(pose, self.ball.estimate(), self.opponents.tracks())
