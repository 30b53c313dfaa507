"""Opponents: a probabilistic model of where the other team's robots are (the future work of
the seed's section 5.3), from robot detections.

Each track is a constant-velocity Kalman filter with a probability that it is real. Every frame
the detections are assigned to tracks by least total Mahalanobis distance (scipy's
``linear_sum_assignment``), within a gate; an assigned track gains existence, a track the
camera should have seen and did not loses it (negative information again), a detection left
over starts a new track. Tracks that become unlikely or too vague are dropped.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import linear_sum_assignment

from agent.localization.models import wrap
from agent.localization.observations import Point, PoseEstimate, View
from agent.world.kalman import ConstantVelocityKF, sighting_in_field
from agent.world.percepts import RobotObservation

_GATE = 13.8  # chi-square, 2 degrees of freedom, 99.9 %


@dataclass(frozen=True)
class OpponentConfig:
    max_tracks: int = 6
    accel_sigma: float = 1.0  # m/s^2: walking robots start, stop and turn
    damping_s: float = 2.0
    start_velocity_sigma: float = 0.3
    start_existence: float = 0.4
    hit: float = 0.3  # share of the way to 1 an assigned track's existence moves
    miss: float = 0.6  # factor on the existence of a track in view but not seen
    confirmed: float = 0.6
    drop_below: float = 0.1
    drop_sigma_m: float = 0.7
    view_range_m: float = 4.0


@dataclass(frozen=True)
class OpponentTrack:
    position: Point
    velocity: Point
    sigma_m: float
    existence: float


@dataclass
class _Track:
    kf: ConstantVelocityKF
    existence: float


class OpponentTracker:
    def __init__(self, config: OpponentConfig = OpponentConfig()) -> None:
        self.config = config
        self._tracks: list[_Track] = []

    def predict(self, dt: float) -> None:
        for t in self._tracks:
            t.kf.predict(dt)

    def update(
        self, pose: PoseEstimate, detections: tuple[RobotObservation, ...], view: View | None
    ) -> None:
        cfg = self.config
        cov = np.asarray(pose.covariance)
        seen = [
            sighting_in_field(
                pose.pose, cov, d.distance, d.bearing, d.sigma_distance, d.sigma_bearing
            )
            for d in detections
            if d.opponent
        ]
        assigned = self._assign(seen)
        for k, t in enumerate(self._tracks):
            if k in assigned:
                z, r = seen[assigned[k]]
                t.kf.update(z, r)
                t.existence += cfg.hit * (1.0 - t.existence)
            elif view is not None and self._in_view(pose, t, view):
                t.existence *= cfg.miss
        used = set(assigned.values())
        for j, (z, r) in enumerate(seen):
            if j not in used and len(self._tracks) < cfg.max_tracks:
                sigma = math.sqrt(max(r[0, 0], r[1, 1]))
                kf = ConstantVelocityKF(
                    (float(z[0]), float(z[1])),
                    sigma,
                    cfg.start_velocity_sigma,
                    cfg.accel_sigma,
                    cfg.damping_s,
                )
                self._tracks.append(_Track(kf, cfg.start_existence))
        self._tracks = [
            t
            for t in self._tracks
            if t.existence >= cfg.drop_below and _sigma(t.kf) <= cfg.drop_sigma_m
        ]

    def _assign(self, seen: list[tuple[np.ndarray, np.ndarray]]) -> dict[int, int]:
        """Track index -> detection index, least total Mahalanobis distance within the gate."""
        if not seen or not self._tracks:
            return {}
        big = 1e6
        cost = np.array([[t.kf.mahalanobis2(z, r) for z, r in seen] for t in self._tracks])
        gated = np.where(cost <= _GATE, cost, big)
        rows, cols = linear_sum_assignment(gated)
        return {int(i): int(j) for i, j in zip(rows, cols, strict=True) if gated[i, j] < big}

    def _in_view(self, pose: PoseEstimate, track: _Track, view: View) -> bool:
        x, y, th = pose.pose
        tx, ty = track.kf.position
        d = math.hypot(tx - x, ty - y)
        off = abs(wrap(math.atan2(ty - y, tx - x) - th - view.yaw))
        return view.min_range < d < self.config.view_range_m and off < 0.9 * view.half_fov

    def tracks(self, confirmed_only: bool = True) -> tuple[OpponentTrack, ...]:
        floor = self.config.confirmed if confirmed_only else 0.0
        return tuple(
            OpponentTrack(t.kf.position, t.kf.velocity, _sigma(t.kf), t.existence)
            for t in self._tracks
            if t.existence >= floor
        )


def _sigma(kf: ConstantVelocityKF) -> float:
    return math.sqrt(max(0.0, kf.p[0, 0] + kf.p[1, 1]))
