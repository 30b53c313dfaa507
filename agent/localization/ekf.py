"""The seed's earlier localization: an extended Kalman filter over (x, y, heading), kept for
comparison behind the same interface as the particle filter.

Its weaknesses are the ones section 5.3 names. An ambiguous landmark must be committed to one
candidate (the nearest in Mahalanobis distance, if it passes the gate); a post that is not seen
tells it nothing. When sightings keep failing the gate it resets: the covariance is blown up
and the position is put where the current sighting says, keeping the heading it believes.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from agent.localization.models import LineTable, MotionNoise, wrap
from agent.localization.observations import (
    LandmarkFrame,
    LandmarkObservation,
    LineObservation,
    Odometry,
    Pose,
    PoseEstimate,
)
from playbook.field import FieldGeometry

_GATE_2DOF = 9.21  # chi-square, 2 degrees of freedom, 99 %


@dataclass(frozen=True)
class EKFConfig:
    """noise: the odometry model shared with the particle filter. start_*: the spread of a
    known start; unknown_*: of a start knowing nothing. reset_after: consecutive gated-out
    sightings that make it reset. lost_sigma_xy_m: the lost flag's threshold."""

    noise: MotionNoise = field(default_factory=MotionNoise)
    start_sigma_xy_m: float = 0.1
    start_sigma_rad: float = 0.1
    unknown_sigma_xy_m: float = 2.0
    unknown_sigma_rad: float = math.pi
    gate: float = _GATE_2DOF
    reset_after: int = 20
    lost_sigma_xy_m: float = 0.5


class ExtendedKalmanLocalizer:
    """The EKF behind the ``Localizer`` interface."""

    def __init__(
        self, field: FieldGeometry, config: EKFConfig = EKFConfig(), start: Pose | None = None
    ) -> None:
        self.field = field
        self.config = config
        self._lines = LineTable.of(field.concrete_lines)
        self.rejected = 0
        self.reset(start)

    def reset(self, pose: Pose | None = None) -> None:
        c = self.config
        if pose is None:
            self.mean = np.zeros(3)
            sxy, sr = c.unknown_sigma_xy_m, c.unknown_sigma_rad
        else:
            self.mean = np.asarray(pose, dtype=float).copy()
            sxy, sr = c.start_sigma_xy_m, c.start_sigma_rad
        self.cov = np.diag([sxy * sxy, sxy * sxy, sr * sr])
        self.rejected = 0

    def predict(self, odometry: Odometry) -> None:
        x, y, th = self.mean
        c, s = math.cos(th), math.sin(th)
        dx, dy = odometry.dx, odometry.dy
        self.mean = np.array([x + c * dx - s * dy, y + s * dx + c * dy, wrap(th + odometry.dtheta)])
        g = np.array([[1.0, 0.0, -s * dx - c * dy], [0.0, 1.0, c * dx - s * dy], [0.0, 0.0, 1.0]])
        v = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        m = np.diag(np.square(self.config.noise.sigmas(odometry)))
        self.cov = g @ self.cov @ g.T + v @ m @ v.T

    def update(self, frame: LandmarkFrame) -> None:
        for obs in frame.landmarks:
            self._landmark(obs)
        for line in frame.lines:
            self._line(line)

    def estimate(self) -> PoseEstimate:
        cov = 0.5 * (self.cov + self.cov.T)
        sigma_xy = math.sqrt(max(0.0, cov[0, 0] + cov[1, 1]))
        return PoseEstimate(
            pose=(float(self.mean[0]), float(self.mean[1]), float(self.mean[2])),
            covariance=tuple(tuple(float(v) for v in row) for row in cov),
            lost=sigma_xy > self.config.lost_sigma_xy_m or self.rejected >= self.config.reset_after,
        )

    # -- one correction ----------------------------------------------------------------------

    def _landmark(self, obs: LandmarkObservation) -> None:
        z = np.array([obs.distance, obs.bearing])
        r = np.diag([obs.sigma_distance**2, obs.sigma_bearing**2])
        best = self._nearest(
            z, r, (landmark_measurement(self.mean, lx, ly) for lx, ly in obs.candidates)
        )
        assert best is not None
        if best[0] > self.config.gate:
            self._reject(obs)
            return
        self._correct(*best[1:])

    def _line(self, obs: LineObservation) -> None:
        z = np.array([obs.distance, obs.normal])
        r = np.diag([obs.sigma_distance**2, obs.sigma_normal**2])
        lines = self._lines
        best = self._nearest(z, r, (
            line_measurement(self.mean, float(phi), float(rho))
            for phi, rho in zip(lines.phi, lines.rho, strict=True)
        ))  # fmt: skip
        # A line alone cannot tell a kidnapping from a bad sighting: it never counts toward a
        # reset, it is only gated.
        if best is not None and best[0] <= self.config.gate:
            self._correct(*best[1:])

    def _nearest(self, z: np.ndarray, r: np.ndarray, predictions) -> tuple | None:
        """(Mahalanobis distance squared, innovation, Jacobian, innovation covariance) of the
        predicted measurement (h, Jacobian) nearest to ``z``, the first on a tie; None for
        none. The second component is an angle."""
        best = None
        for h, jac in predictions:
            innovation = z - h
            innovation[1] = wrap(innovation[1])
            s = jac @ self.cov @ jac.T + r
            d2 = float(innovation @ np.linalg.solve(s, innovation))
            if best is None or d2 < best[0]:
                best = (d2, innovation, jac, s)
        return best

    def _correct(self, innovation: np.ndarray, jac: np.ndarray, s: np.ndarray) -> None:
        gain = self.cov @ jac.T @ np.linalg.inv(s)
        self.mean = self.mean + gain @ innovation
        self.mean[2] = wrap(self.mean[2])
        self.cov = (np.eye(3) - gain @ jac) @ self.cov
        self.rejected = 0

    def _reject(self, obs: LandmarkObservation) -> None:
        self.rejected += 1
        if self.rejected < self.config.reset_after:
            return
        c = self.config
        lx, ly = obs.candidates[0]
        direction = self.mean[2] + obs.bearing
        self.mean = np.array(
            [
                lx - obs.distance * math.cos(direction),
                ly - obs.distance * math.sin(direction),
                self.mean[2],
            ]
        )
        sxy, sr = c.unknown_sigma_xy_m, c.unknown_sigma_rad
        self.cov = np.diag([sxy * sxy, sxy * sxy, sr * sr])
        self.rejected = 0


def landmark_measurement(mean: np.ndarray, lx: float, ly: float) -> tuple[np.ndarray, np.ndarray]:
    """Expected (distance, bearing) of a landmark at (lx, ly) from ``mean`` and its Jacobian
    with respect to (x, y, heading)."""
    dx, dy = lx - mean[0], ly - mean[1]
    q = dx * dx + dy * dy
    d = math.sqrt(q)
    h = np.array([d, wrap(math.atan2(dy, dx) - mean[2])])
    jac = np.array([[-dx / d, -dy / d, 0.0], [dy / q, -dx / q, -1.0]])
    return h, jac


def line_measurement(mean: np.ndarray, phi: float, rho: float) -> tuple[np.ndarray, np.ndarray]:
    """Expected (distance, normal angle) of the line p . (cos phi, sin phi) = rho from
    ``mean`` and its Jacobian with respect to (x, y, heading)."""
    c, s = math.cos(phi), math.sin(phi)
    signed = rho - (mean[0] * c + mean[1] * s)
    sign = 1.0 if signed >= 0.0 else -1.0
    normal = phi + (0.0 if signed >= 0.0 else math.pi) - mean[2]
    h = np.array([abs(signed), wrap(normal)])
    jac = np.array([[-sign * c, -sign * s, 0.0], [0.0, 0.0, -1.0]])
    return h, jac
