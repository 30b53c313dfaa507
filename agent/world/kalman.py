"""A constant-velocity Kalman filter of a point in the field frame, shared by the ball and the
opponent tracks: state (x, y, vx, vy), position measurements with their own covariance."""

from __future__ import annotations

import math

import numpy as np


class ConstantVelocityKF:
    """State (x, y, vx, vy) in m and m/s. ``accel_sigma``: the white-noise acceleration
    (m/s^2) the motion model allows; ``damping_s``: velocity decays as exp(-dt / damping_s)
    (rolling friction of a ball, a robot that stops)."""

    def __init__(
        self,
        position: tuple[float, float],
        position_sigma: float,
        velocity_sigma: float,
        accel_sigma: float,
        damping_s: float,
    ) -> None:
        self.x = np.array([position[0], position[1], 0.0, 0.0])
        self.p = np.diag([position_sigma**2] * 2 + [velocity_sigma**2] * 2)
        self.accel_sigma = accel_sigma
        self.damping_s = damping_s

    def predict(self, dt: float) -> None:
        k = math.exp(-dt / self.damping_s)
        f = np.array(
            [[1.0, 0.0, dt, 0.0], [0.0, 1.0, 0.0, dt], [0.0, 0.0, k, 0.0], [0.0, 0.0, 0.0, k]]
        )
        q1 = self.accel_sigma**2 * np.array([[dt**4 / 4.0, dt**3 / 2.0], [dt**3 / 2.0, dt * dt]])
        q = np.zeros((4, 4))
        q[np.ix_([0, 2], [0, 2])] = q1
        q[np.ix_([1, 3], [1, 3])] = q1
        self.x = f @ self.x
        self.p = f @ self.p @ f.T + q

    def mahalanobis2(self, z: np.ndarray, r: np.ndarray) -> float:
        """Squared Mahalanobis distance of a position measurement from the prediction."""
        s = self.p[0:2, 0:2] + r
        v = z - self.x[0:2]
        return float(v @ np.linalg.solve(s, v))

    def update(self, z: np.ndarray, r: np.ndarray) -> None:
        s = self.p[0:2, 0:2] + r
        gain = self.p[:, 0:2] @ np.linalg.inv(s)
        self.x = self.x + gain @ (z - self.x[0:2])
        self.p = self.p - gain @ self.p[0:2, :]
        self.p = 0.5 * (self.p + self.p.T)

    @property
    def position(self) -> tuple[float, float]:
        return (float(self.x[0]), float(self.x[1]))

    @property
    def velocity(self) -> tuple[float, float]:
        return (float(self.x[2]), float(self.x[3]))


def sighting_in_field(
    pose: tuple[float, float, float],
    pose_cov: np.ndarray,
    distance: float,
    bearing: float,
    sigma_distance: float,
    sigma_bearing: float,
) -> tuple[np.ndarray, np.ndarray]:
    """A robot-frame (distance, bearing) sighting as a field-frame point and its covariance,
    the robot's own pose uncertainty included (first order).

    >>> z, r = sighting_in_field((1.0, 0.0, math.pi / 2), np.zeros((3, 3)), 2.0, 0.0, 0.1, 0.05)
    >>> np.round(z, 6).tolist(), np.round(np.diag(r), 6).tolist()
    ([1.0, 2.0], [0.01, 0.01])
    """
    a = pose[2] + bearing
    c, s = math.cos(a), math.sin(a)
    z = np.array([pose[0] + distance * c, pose[1] + distance * s])
    # d z / d (x, y, heading, distance, bearing)
    jac = np.array(
        [[1.0, 0.0, -distance * s, c, -distance * s], [0.0, 1.0, distance * c, s, distance * c]]
    )
    cov = np.zeros((5, 5))
    cov[0:3, 0:3] = pose_cov
    cov[3, 3], cov[4, 4] = sigma_distance**2, sigma_bearing**2
    return z, jac @ cov @ jac.T
