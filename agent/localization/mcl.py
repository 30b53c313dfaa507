"""Monte Carlo localization (section 5.3 of the seed: the team moved from its EKF to a particle
filter for negative information and ambiguous landmarks).

One frame: every particle moves by the walk's odometry plus its own noise; it is weighed by
every post, corner and line seen (ambiguous ones by their best candidate) and by the posts it
expects to see that vision did not report; the set is resampled with low variance when its
effective size falls under half. Sensor resetting after Augmented MCL: a fast and a slow
average of how well the particles explain what is seen; when the fast one drops below the slow
one by a margin (the robot was carried away), a share of the particles is replaced by poses drawn from the
current sightings. The estimate is the weighted mean of the heaviest cluster, with that
cluster's covariance; ``lost`` when the cluster is light or wide, or the sightings fit badly.

All randomness comes from the one ``numpy.random.Generator`` handed in, so a seed fixes a run.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from agent.localization.landmarks import goal_post_array
from agent.localization.models import (
    LineTable,
    MotionNoise,
    landmark_likelihood,
    line_likelihood,
    negative_likelihood,
    sample_motion,
    wrap,
)
from agent.localization.observations import LandmarkFrame, Odometry, Pose, PoseEstimate
from agent.localization.resample import effective_size, low_variance_indices
from playbook.field import FieldGeometry


@dataclass(frozen=True)
class MCLConfig:
    """Tunables of the particle filter. Rates are per frame (a 30 Hz camera).

    landmark_floor / line_floor: the likelihood left to a particle that a sighting does not
        fit at all (robustness against false sightings).
    negative_miss: the chance vision misses a post that is in view (negative information).
    resample_below: resample when the effective size drops below this share of the set.
    alpha_slow / alpha_fast: smoothing of the long- and short-term fit averages.
    expected_fit: where both averages start (the per-sighting fit of a well-placed filter), so
        a filter started at the wrong pose notices it too.
    reset_ratio: sensor resetting starts when the fast average falls below this share of the
        slow one (ordinary frame-to-frame scatter must not trigger it).
    max_inject: at most this share of the particles is replaced by sensor resetting per frame.
    cluster_xy_m / cluster_rad: how close to a seed a particle must be to share its cluster.
    lost_*: the thresholds of the lost flag.
    """

    particles: int = 200
    noise: MotionNoise = field(default_factory=MotionNoise)
    start_sigma_xy_m: float = 0.1
    start_sigma_rad: float = 0.1
    landmark_floor: float = 0.02
    line_floor: float = 0.05
    negative_miss: float = 0.3
    resample_below: float = 0.5
    alpha_slow: float = 0.01
    alpha_fast: float = 0.1
    reset_ratio: float = 0.5
    expected_fit: float = 0.3
    max_inject: float = 0.25
    cluster_xy_m: float = 0.5
    cluster_rad: float = 0.5
    lost_sigma_xy_m: float = 0.5
    lost_cluster_mass: float = 0.6
    lost_fit_ratio: float = 0.5


class MonteCarloLocalizer:
    """The particle filter behind the ``Localizer`` interface."""

    def __init__(
        self,
        field: FieldGeometry,
        rng: np.random.Generator,
        config: MCLConfig = MCLConfig(),
        start: Pose | None = None,
    ) -> None:
        self.field = field
        self.config = config
        self._rng = rng
        self._lines = LineTable.of(field.concrete_lines)
        self._posts = {g: goal_post_array(field, g) for g in (-1, 1)}
        carpet = field.carpet
        self._lo = np.array([carpet.x_min, carpet.y_min])
        self._hi = np.array([carpet.x_max, carpet.y_max])
        self.reset(start)

    # -- the Localizer interface -------------------------------------------------------------

    def reset(self, pose: Pose | None = None) -> None:
        n, c = self.config.particles, self.config
        if pose is None:
            self.particles = self._uniform(n)
        else:
            spread = np.array([c.start_sigma_xy_m, c.start_sigma_xy_m, c.start_sigma_rad])
            self.particles = np.asarray(pose, dtype=float) + spread * self._rng.standard_normal(
                (n, 3)
            )
            self.particles[:, 2] = wrap(self.particles[:, 2])
        self.weights = np.full(n, 1.0 / n)
        self._w_slow: float | None = None
        self._w_fast: float | None = None
        self._estimate = self._make_estimate()

    def predict(self, odometry: Odometry) -> None:
        sample_motion(self.particles, odometry, self.config.noise, self._rng)
        np.clip(self.particles[:, 0:2], self._lo, self._hi, out=self.particles[:, 0:2])

    def update(self, frame: LandmarkFrame) -> None:
        fit, count = self._fit(self.particles, frame)
        inject = self._track_fit(fit, count)
        weights = self.weights * fit * self._negative(self.particles, frame)
        n = len(weights)
        total = weights.sum()
        self.weights = weights / total if total > 0.0 else np.full(n, 1.0 / n)
        if inject > 0 or effective_size(self.weights) < self.config.resample_below * n:
            self._resample()
        if inject > 0:
            self._sensor_reset(frame, inject)
        self._estimate = self._make_estimate()

    def estimate(self) -> PoseEstimate:
        return self._estimate

    # -- weighing ----------------------------------------------------------------------------

    def _fit(self, particles: np.ndarray, frame: LandmarkFrame) -> tuple[np.ndarray, int]:
        """The product of the positive sightings' likelihoods, and how many there were."""
        c = self.config
        fit = np.ones(len(particles))
        for obs in frame.landmarks:
            fit *= landmark_likelihood(particles, obs, c.landmark_floor)
        for line in frame.lines:
            fit *= line_likelihood(particles, line, self._lines, floor=c.line_floor)
        return fit, len(frame.landmarks) + len(frame.lines)

    def _negative(self, particles: np.ndarray, frame: LandmarkFrame) -> np.ndarray:
        if frame.view is None:
            return np.ones(len(particles))
        out = np.ones(len(particles))
        for goal, posts in self._posts.items():
            seen = frame.posts_seen(goal)
            out *= negative_likelihood(
                particles, posts, seen, frame.view, self.config.negative_miss
            )
        return out

    def _track_fit(self, fit: np.ndarray, count: int) -> int:
        """Update the fit averages (over the belief the frame started from); how many particles
        sensor resetting replaces now. The fit is the per-sighting geometric mean, so frames
        with many sightings compare with frames with few."""
        if count == 0:
            return 0
        c = self.config
        w_avg = float(np.dot(self.weights, fit ** (1.0 / count)))
        if self._w_slow is None or self._w_fast is None:
            self._w_slow = self._w_fast = c.expected_fit
        self._w_slow += c.alpha_slow * (w_avg - self._w_slow)
        self._w_fast += c.alpha_fast * (w_avg - self._w_fast)
        share = min(c.max_inject, max(0.0, 1.0 - self._w_fast / (c.reset_ratio * self._w_slow)))
        return int(share * len(fit))

    # -- resampling and resetting ------------------------------------------------------------

    def _resample(self) -> None:
        n = len(self.weights)
        keep = low_variance_indices(self.weights, self._rng.uniform(0.0, 1.0 / n))
        self.particles = self.particles[keep]
        self.weights = np.full(n, 1.0 / n)

    def _uniform(self, m: int) -> np.ndarray:
        u = self._rng.uniform(size=(m, 3))
        out = np.empty((m, 3))
        out[:, 0:2] = self._lo + u[:, 0:2] * (self._hi - self._lo)
        out[:, 2] = (u[:, 2] * 2.0 - 1.0) * math.pi
        return out

    def _proposals(self, frame: LandmarkFrame, m: int) -> np.ndarray:
        """Poses that would explain one sighting: on the circle around one of a landmark's
        candidates at the seen distance, facing so the bearing matches; uniform over the
        carpet when no landmark was seen."""
        if not frame.landmarks:
            return self._uniform(m)
        rng = self._rng
        which = rng.integers(len(frame.landmarks), size=m)
        out = np.empty((m, 3))
        for k, obs in enumerate(frame.landmarks):
            rows = np.flatnonzero(which == k)
            if len(rows) == 0:
                continue
            cand = np.asarray(obs.candidates, dtype=float)[
                rng.integers(len(obs.candidates), size=len(rows))
            ]
            d = np.abs(obs.distance + obs.sigma_distance * rng.standard_normal(len(rows)))
            b = obs.bearing + obs.sigma_bearing * rng.standard_normal(len(rows))
            phi = rng.uniform(-math.pi, math.pi, size=len(rows))
            out[rows, 0] = cand[:, 0] - d * np.cos(phi)
            out[rows, 1] = cand[:, 1] - d * np.sin(phi)
            out[rows, 2] = wrap(phi - b)
        return out

    def _sensor_reset(self, frame: LandmarkFrame, m: int) -> None:
        """Replace ``m`` particles by poses drawn from the sightings, four proposals per slot
        weighed by everything seen this frame (negative information too)."""
        proposals = self._proposals(frame, 4 * m)
        lo, hi = self._lo, self._hi
        on_carpet = np.all((proposals[:, 0:2] >= lo) & (proposals[:, 0:2] <= hi), axis=1)
        fit, _ = self._fit(proposals, frame)
        w = fit * self._negative(proposals, frame) * on_carpet
        if w.sum() <= 0.0:
            return
        chosen = proposals[low_variance_indices(w / w.sum(), self._rng.uniform(0.0, 1.0 / len(w)))]
        slots = self._rng.choice(len(self.particles), size=m, replace=False)
        self.particles[slots] = chosen[self._rng.choice(len(chosen), size=m, replace=False)]

    # -- the estimate ------------------------------------------------------------------------

    def _make_estimate(self) -> PoseEstimate:
        c, p, w = self.config, self.particles, self.weights
        seeds = p[:: max(1, len(p) // 32)]
        d2 = (seeds[:, None, 0] - p[None, :, 0]) ** 2 + (seeds[:, None, 1] - p[None, :, 1]) ** 2
        dth = np.abs(wrap(seeds[:, None, 2] - p[None, :, 2]))
        near = (d2 < c.cluster_xy_m**2) & (dth < c.cluster_rad)
        mass = near @ w
        best = int(np.argmax(mass))
        sel = near[best]
        ws = w[sel] / w[sel].sum()
        ps = p[sel]
        theta = math.atan2(float(ws @ np.sin(ps[:, 2])), float(ws @ np.cos(ps[:, 2])))
        mean = np.array([ws @ ps[:, 0], ws @ ps[:, 1], theta])
        dev = ps - mean
        dev[:, 2] = wrap(dev[:, 2])
        cov = (dev * ws[:, None]).T @ dev
        fit_ratio = 1.0 if not self._w_slow else (self._w_fast or 0.0) / self._w_slow
        sigma_xy = math.sqrt(cov[0, 0] + cov[1, 1])
        lost = (
            mass[best] < c.lost_cluster_mass
            or sigma_xy > c.lost_sigma_xy_m
            or fit_ratio < c.lost_fit_ratio
        )
        return PoseEstimate(
            pose=(float(mean[0]), float(mean[1]), theta),
            covariance=tuple(tuple(float(v) for v in row) for row in cov),
            lost=bool(lost),
        )
