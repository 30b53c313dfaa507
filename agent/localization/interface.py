"""The interface every localization filter offers, so the world model, the benchmark and the
agent can take the Monte Carlo filter or the seed's EKF interchangeably."""

from __future__ import annotations

from typing import Protocol

from agent.localization.observations import LandmarkFrame, Odometry, Pose, PoseEstimate


class Localizer(Protocol):
    """predict with the walk's odometry, then update with the frame's observations."""

    def reset(self, pose: Pose | None = None) -> None:
        """Start again at ``pose`` (with a small spread), or knowing nothing when None."""

    def predict(self, odometry: Odometry) -> None: ...

    def update(self, frame: LandmarkFrame) -> None: ...

    def estimate(self) -> PoseEstimate: ...


def step(localizer: Localizer, odometry: Odometry, frame: LandmarkFrame) -> PoseEstimate:
    """One frame: predict, update, estimate."""
    localizer.predict(odometry)
    localizer.update(frame)
    return localizer.estimate()
