"""The ball: a Kalman filter of its position and velocity in the field frame.

Sightings are turned into field points with the robot's pose estimate, its covariance
included, so a robot unsure of itself trusts its own ball less. A sighting far outside the
prediction is not fused; several in a row mean the ball really moved (a kick the filter did
not see coming, a referee placing it) and the filter starts again from the sighting. Its
estimate is what the robot's team message carries and what the team ball fuses.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from agent.localization.observations import Point, PoseEstimate
from agent.world.kalman import ConstantVelocityKF, sighting_in_field
from agent.world.percepts import BallObservation

_GATE = 13.8  # chi-square, 2 degrees of freedom, 99.9 %


@dataclass(frozen=True)
class BallConfig:
    accel_sigma: float = 2.0  # m/s^2: kicks and bounces the model does not predict
    damping_s: float = 1.5  # carpet friction as an exponential decay of the velocity
    start_velocity_sigma: float = 1.0
    restart_after: int = 3  # consecutive gated-out sightings


@dataclass(frozen=True)
class BallEstimate:
    """position and velocity in the field frame; covariance: of the position (2x2); age: seconds
    since last seen (inf: never); frames: consecutive frames it was seen."""

    position: Point
    velocity: Point
    covariance: tuple[tuple[float, float], tuple[float, float]]
    age: float
    frames: int

    def relative(self, pose: tuple[float, float, float]) -> Point:
        """The ball in the robot frame of ``pose`` (what a team message carries)."""
        dx, dy = self.position[0] - pose[0], self.position[1] - pose[1]
        c, s = math.cos(pose[2]), math.sin(pose[2])
        return (c * dx + s * dy, -s * dx + c * dy)


class BallFilter:
    def __init__(self, config: BallConfig = BallConfig()) -> None:
        self.config = config
        self._kf: ConstantVelocityKF | None = None
        self._age = math.inf
        self._frames = 0
        self._outliers = 0

    def predict(self, dt: float) -> None:
        self._age += dt
        if self._kf is not None:
            self._kf.predict(dt)

    def update(self, pose: PoseEstimate, sighting: BallObservation | None) -> None:
        if sighting is None:
            self._frames = 0
            return
        z, r = sighting_in_field(
            pose.pose,
            np.asarray(pose.covariance),
            sighting.distance,
            sighting.bearing,
            sighting.sigma_distance,
            sighting.sigma_bearing,
        )
        kf = self._kf
        if kf is not None and kf.mahalanobis2(z, r) > _GATE:
            self._outliers += 1
            if self._outliers < self.config.restart_after:
                return
            kf = None
        if kf is None:
            sigma = math.sqrt(max(r[0, 0], r[1, 1]))
            kf = ConstantVelocityKF(
                (float(z[0]), float(z[1])),
                sigma,
                self.config.start_velocity_sigma,
                self.config.accel_sigma,
                self.config.damping_s,
            )
            self._kf = kf
        else:
            kf.update(z, r)
        self._outliers = 0
        self._age = 0.0
        self._frames += 1

    def estimate(self) -> BallEstimate | None:
        """None until the ball has been seen once."""
        kf = self._kf
        if kf is None:
            return None
        p = kf.p
        return BallEstimate(
            kf.position,
            kf.velocity,
            ((float(p[0, 0]), float(p[0, 1])), (float(p[1, 0]), float(p[1, 1]))),
            self._age,
            self._frames,
        )
