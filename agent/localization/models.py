"""The motion and observation models, vectorised over particles.

Particles are an (n, 3) float array of field-frame poses (x, y, heading). Every likelihood is
unnormalised, in (0, 1]: a Gaussian in distance and in bearing with the sigmas the observation
claims, mixed with a small floor so one bad sighting (a false post, a misidentified corner)
cannot wipe out every particle. For an ambiguous landmark the best-matching candidate counts,
per particle: that is what lets a particle filter keep both hypotheses of a post alive while
an EKF must commit to one.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from agent.localization.observations import LandmarkObservation, LineObservation, Odometry, View
from playbook.field import ConcreteLine
from playbook.runtime import wrap_angle

# The project's one angle wrap; its arithmetic works elementwise on numpy arrays as well.
wrap = wrap_angle


@dataclass(frozen=True)
class MotionNoise:
    """How far odometry can be trusted: standard deviations grow with the distance walked and
    the angle turned, plus a floor per frame (a standing robot still sways)."""

    trans_per_m: float = 0.10
    trans_per_rad: float = 0.02
    rot_per_rad: float = 0.10
    rot_per_m: float = 0.10
    trans_floor_m: float = 0.003
    rot_floor_rad: float = 0.003

    def sigmas(self, odo: Odometry) -> tuple[float, float, float]:
        """(sigma dx, sigma dy, sigma dtheta) for one odometry delta."""
        dist, turn = math.hypot(odo.dx, odo.dy), abs(odo.dtheta)
        s_t = self.trans_floor_m + self.trans_per_m * dist + self.trans_per_rad * turn
        s_r = self.rot_floor_rad + self.rot_per_rad * turn + self.rot_per_m * dist
        return (s_t, s_t, s_r)


def apply_odometry(poses: np.ndarray, dx: np.ndarray, dy: np.ndarray, dth: np.ndarray) -> None:
    """Move every pose in place by a robot-frame delta (each an array or a scalar)."""
    c, s = np.cos(poses[:, 2]), np.sin(poses[:, 2])
    poses[:, 0] += c * dx - s * dy
    poses[:, 1] += s * dx + c * dy
    poses[:, 2] = wrap(poses[:, 2] + dth)


def sample_motion(
    particles: np.ndarray, odo: Odometry, noise: MotionNoise, rng: np.random.Generator
) -> None:
    """The odometry motion model: each particle moves by the delta plus its own noise."""
    n = len(particles)
    sx, sy, sr = noise.sigmas(odo)
    eps = rng.standard_normal((n, 3))
    apply_odometry(
        particles, odo.dx + sx * eps[:, 0], odo.dy + sy * eps[:, 1], odo.dtheta + sr * eps[:, 2]
    )


def landmark_likelihood(
    particles: np.ndarray, obs: LandmarkObservation, floor: float = 0.02
) -> np.ndarray:
    """p(observation | particle), best candidate per particle, shape (n,)."""
    cand = np.asarray(obs.candidates, dtype=float)  # (k, 2)
    dx = cand[None, :, 0] - particles[:, 0:1]
    dy = cand[None, :, 1] - particles[:, 1:2]
    zd = (np.hypot(dx, dy) - obs.distance) / obs.sigma_distance
    zb = wrap(np.arctan2(dy, dx) - particles[:, 2:3] - obs.bearing) / obs.sigma_bearing
    best = np.exp(-0.5 * (zd * zd + zb * zb)).max(axis=1)
    return floor + (1.0 - floor) * best


@dataclass(frozen=True)
class LineTable:
    """The field's straight lines in normal form, once per field: unit normal angle ``phi``
    and offset ``rho`` (points p on the line satisfy p . (cos phi, sin phi) = rho), the unit
    direction and the extent along it (t0 <= t <= t1, t measured from the foot of the normal
    at the origin)."""

    phi: np.ndarray
    rho: np.ndarray
    ux: np.ndarray
    uy: np.ndarray
    t0: np.ndarray
    t1: np.ndarray

    @classmethod
    def of(cls, lines: tuple[ConcreteLine, ...]) -> LineTable:
        a = np.array([(ln.x1, ln.y1) for ln in lines], dtype=float)
        b = np.array([(ln.x2, ln.y2) for ln in lines], dtype=float)
        d = b - a
        u = d / np.linalg.norm(d, axis=1, keepdims=True)
        phi = np.arctan2(u[:, 0], -u[:, 1])  # the normal: u turned by +90 degrees
        n = np.stack([np.cos(phi), np.sin(phi)], axis=1)
        rho = (a * n).sum(axis=1)
        ta, tb = (a * u).sum(axis=1), (b * u).sum(axis=1)
        return cls(phi, rho, u[:, 0], u[:, 1], np.minimum(ta, tb), np.maximum(ta, tb))


def line_likelihood(
    particles: np.ndarray,
    obs: LineObservation,
    table: LineTable,
    margin: float = 0.3,
    floor: float = 0.02,
) -> np.ndarray:
    """p(line observation | particle), best field line per particle, shape (n,). A field line
    only explains the sighting where the seen segment's midpoint, placed with the particle's
    pose, falls within that line's extent (plus ``margin``)."""
    x, y, th = particles[:, 0:1], particles[:, 1:2], particles[:, 2:3]
    signed = table.rho[None, :] - (x * np.cos(table.phi) + y * np.sin(table.phi))
    normal = table.phi[None, :] + np.where(signed < 0.0, math.pi, 0.0) - th
    zd = (np.abs(signed) - obs.distance) / obs.sigma_distance
    zn = wrap(normal - obs.normal) / obs.sigma_normal
    c, s = np.cos(th), np.sin(th)
    mx = x + c * obs.midpoint[0] - s * obs.midpoint[1]
    my = y + s * obs.midpoint[0] + c * obs.midpoint[1]
    t = mx * table.ux + my * table.uy
    inside = (t >= table.t0 - margin) & (t <= table.t1 + margin)
    g = np.where(inside, np.exp(-0.5 * (zd * zd + zn * zn)), 0.0)
    return floor + (1.0 - floor) * g.max(axis=1)


def posts_in_view(particles: np.ndarray, posts: np.ndarray, view: View) -> np.ndarray:
    """How many of ``posts`` ((k, 2) field positions) each particle expects inside ``view``,
    shape (n,). A margin of a tenth of the field of view keeps posts at the very edge, which
    vision often cuts off, from counting."""
    dx = posts[None, :, 0] - particles[:, 0:1]
    dy = posts[None, :, 1] - particles[:, 1:2]
    d = np.hypot(dx, dy)
    off = np.abs(wrap(np.arctan2(dy, dx) - particles[:, 2:3] - view.yaw))
    inside = (off < 0.9 * view.half_fov) & (d < view.max_range) & (d > view.min_range)
    return inside.sum(axis=1)


def negative_likelihood(
    particles: np.ndarray, posts: np.ndarray, seen: int, view: View, miss: float = 0.3
) -> np.ndarray:
    """Negative information for one goal: a particle that expects more of its posts in view
    than vision reported is weighed down by ``miss`` (the chance vision misses a post that is
    there) per post too many, shape (n,)."""
    missing = np.maximum(posts_in_view(particles, posts, view) - seen, 0)
    return np.power(miss, missing)
