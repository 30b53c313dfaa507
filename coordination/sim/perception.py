"""What each robot perceives, and the world model it keeps from that: its own pose estimate
and its own ball estimate. Nothing here is shared between robots; entry i of every list is
robot i's private view, so teammates' world models drift apart as on a real field.

A robot sees the ball when it is within its field of view and range, no robot stands in the
line of sight, the robot is upright, and a random miss does not strike (more likely far
away). A sighting is the ball's range and bearing with noise growing with range, turned into
field coordinates with the robot's own (erroneous) pose estimate. The pose error is a slowly
wandering random process, like a localisation filter that is never quite right.

Poses are (x, y, heading) tuples in the world frame. With ten or so robots, plain loops are
several times faster than numpy's per-call overhead; the random numbers are drawn in one
block per frame, always the same count, so the stream does not depend on what is seen.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from coordination.params import config_class
from playbook.runtime import wrap_angle

Pose = tuple[float, float, float]
Point = tuple[float, float]
_TWO_PI = 2.0 * math.pi


PerceptionConfig = config_class(
    "PerceptionConfig",
    "perception",
    __name__,
    """Sensor and localisation model, made from the parameter table's perception section.
    Lengths in m, angles in rad, times in s.

    The chance to miss a visible ball in one frame is miss_probability + miss_per_m * range;
    the standard deviation of the measured range is range_sigma_m + range_sigma_per_m *
    range. The field of view is the camera's (about 61 degrees on a Nao) widened by the head
    pan (about +-60 more), so a robot tracking the ball covers 180; the occluder radius is
    less than a robot's footprint, as the camera looks down past the legs.""",
)


@dataclass(frozen=True)
class Observations:
    """One frame of sightings, one entry per robot. ball_relative: the measured ball in the
    robot's own frame, (0, 0) where not seen; pose_estimate: where it believes it is."""

    ball_seen: list[bool]
    ball_relative: list[Point]
    pose_estimate: list[Pose]


def visible(
    poses: Sequence[Pose], can_see: Sequence[bool], on_field: Sequence[bool], ball: Point,
    config: PerceptionConfig,
) -> list[tuple[bool, float, float]]:  # fmt: skip
    """For each robot, (has a clear view of the ball, range m, bearing rad). ``can_see``:
    upright robots on the field; ``on_field``: robots that may block the view. Robot j
    blocks robot i when j's centre lies within the occluder radius of the line of sight,
    strictly between i and the ball."""
    bx, by = ball
    half_fov = config.fov_rad / 2.0
    r2 = config.occluder_radius_m**2
    blockers = [(k, p[0], p[1]) for k, p in enumerate(poses) if on_field[k]]
    max_range = config.max_range_m
    out = []
    for i, (x, y, th) in enumerate(poses):
        dx, dy = bx - x, by - y
        rng = math.hypot(dx, dy)
        bearing = wrap_angle(math.atan2(dy, dx) - th)
        ok = can_see[i] and rng <= max_range and abs(bearing) <= half_fov
        if ok and rng > 0.0:
            inv = 1.0 / (rng * rng)
            for k, ox, oy in blockers:
                if k == i:
                    continue
                rx, ry = ox - x, oy - y
                t = (rx * dx + ry * dy) * inv
                if 0.0 < t < 1.0:
                    px, py = rx - t * dx, ry - t * dy
                    if px * px + py * py < r2:
                        ok = False
                        break
        out.append((ok, rng, bearing))
    return out


class Perception:
    """Sightings and pose estimates for all robots, with the pose error as state."""

    def __init__(self, n: int, config: PerceptionConfig, rng: np.random.Generator) -> None:
        self.config = config
        self._rng = rng
        self._sigma = np.array(
            [config.pose_sigma_xy_m, config.pose_sigma_xy_m, config.pose_sigma_theta_rad]
        )
        self.pose_error = rng.normal(0.0, 1.0, (n, 3)) * self._sigma
        self._n = n

    def observe(
        self, poses: Sequence[Pose], can_see: Sequence[bool], on_field: Sequence[bool],
        ball: Point, dt: float,
    ) -> Observations:  # fmt: skip
        c = self.config
        n = self._n
        # Discrete Ornstein-Uhlenbeck step: the error keeps its spread and forgets itself
        # over tau seconds.
        keep = math.exp(-dt / c.pose_error_tau_s)
        self.pose_error = self.pose_error * keep + self._rng.normal(0.0, 1.0, (n, 3)) * (
            self._sigma * math.sqrt(1.0 - keep * keep)
        )
        errors = self.pose_error.tolist()
        draws = self._rng.random((n, 3)).tolist()
        estimates: list[Pose] = []
        seen: list[bool] = []
        rel: list[Point] = []
        for (x, y, th), (ex, ey, et), view, (u_miss, u1, u2) in zip(
            poses, errors, visible(poses, can_see, on_field, ball, c), draws, strict=True
        ):
            estimates.append((x + ex, y + ey, wrap_angle(th + et)))
            ok, rng, bearing = view
            if ok and u_miss >= c.miss_probability + c.miss_per_m * rng:
                # Box-Muller: the two uniforms become the range and bearing noise.
                radius = math.sqrt(-2.0 * math.log(max(1.0 - u1, 1e-300)))
                z_r, z_b = radius * math.cos(_TWO_PI * u2), radius * math.sin(_TWO_PI * u2)
                r = max(rng + z_r * (c.range_sigma_m + c.range_sigma_per_m * rng), 0.0)
                b = bearing + z_b * c.bearing_sigma_rad
                seen.append(True)
                rel.append((r * math.cos(b), r * math.sin(b)))
            else:
                seen.append(False)
                rel.append((0.0, 0.0))
        return Observations(seen, rel, estimates)


def relative_to_field(pose: Pose, rel: Point) -> Point:
    """A robot-frame point placed in the field by the robot's pose."""
    c, s = math.cos(pose[2]), math.sin(pose[2])
    return (pose[0] + c * rel[0] - s * rel[1], pose[1] + s * rel[0] + c * rel[1])


@dataclass(frozen=True)
class TrackerConfig:
    """The robots' own ball filter (an alpha-beta tracker). position_gain and velocity_gain
    weigh a new sighting against the prediction, less the farther the ball (gains divided by
    1 + range / gain_range_m: a sighting 3 m away is some 20 cm off, one at the feet a few
    mm). The velocity gain is small: a twitchy velocity sends the prediction across the field
    once the ball is out of sight. A ball unseen for reset_after_s is taken afresh from the
    next sighting; decel_mps2 is the rolling friction assumed in prediction. Estimates stay on
    the carpet, where the ball must be."""

    position_gain: float = 0.5
    velocity_gain: float = 0.03
    gain_range_m: float = 1.0
    reset_after_s: float = 1.0
    decel_mps2: float = 0.5
    max_speed_mps: float = 3.0
    frames_cap: int = 30


class BallTracker:
    """Every robot's own ball estimate (world frame), its velocity, when it was last seen,
    and how many of the recent frames had the ball (up one per sighting, down one per miss).
    """

    def __init__(
        self, n: int, bounds: tuple[float, float] = (math.inf, math.inf),
        config: TrackerConfig = TrackerConfig(),
    ) -> None:  # fmt: skip
        """``bounds``: the carpet's half-length and half-width (m)."""
        self.config = config
        self._bounds = bounds
        self.ball: list[Point] = [(0.0, 0.0)] * n
        self.velocity: list[Point] = [(0.0, 0.0)] * n
        self.last_seen: list[float] = [-math.inf] * n
        self.frames_seen: list[int] = [0] * n

    def update(self, now: float, dt: float, obs: Observations) -> None:
        c = self.config
        hx, hy = self._bounds
        cap = c.frames_cap
        slow = c.decel_mps2 * dt
        vgain = c.velocity_gain / dt
        for i, seen in enumerate(obs.ball_seen):
            bx, by = self.ball[i]
            vx, vy = self.velocity[i]
            speed = math.hypot(vx, vy)
            if speed > 0.0:
                k = max(speed - slow, 0.0) / speed
                vx, vy = vx * k, vy * k
            bx, by = bx + vx * dt, by + vy * dt
            if seen:
                rel = obs.ball_relative[i]
                # relative_to_field, written out
                ex, ey, eth = obs.pose_estimate[i]
                cth, sth = math.cos(eth), math.sin(eth)
                zx, zy = ex + cth * rel[0] - sth * rel[1], ey + sth * rel[0] + cth * rel[1]
                if now - self.last_seen[i] > c.reset_after_s:
                    bx, by, vx, vy = zx, zy, 0.0, 0.0
                else:
                    trust = 1.0 / (1.0 + math.hypot(rel[0], rel[1]) / c.gain_range_m)
                    ix, iy = zx - bx, zy - by
                    bx += c.position_gain * trust * ix
                    by += c.position_gain * trust * iy
                    vx += vgain * trust * ix
                    vy += vgain * trust * iy
                    speed = math.hypot(vx, vy)
                    if speed > c.max_speed_mps:
                        vx, vy = vx * c.max_speed_mps / speed, vy * c.max_speed_mps / speed
                self.last_seen[i] = now
                self.frames_seen[i] = min(self.frames_seen[i] + 1, cap)
            else:
                self.frames_seen[i] = max(self.frames_seen[i] - 1, 0)
            # min(max(v, -h), h) written as comparisons (the same value, -0.0 included).
            bx = -hx if -hx > bx else bx
            by = -hy if -hy > by else by
            self.ball[i] = (hx if hx < bx else bx, hy if hy < by else by)
            self.velocity[i] = (vx, vy)

    def age(self, now: float) -> list[float]:
        """Seconds since each robot last saw the ball (inf: never)."""
        return [now - t for t in self.last_seen]

    def forget(self, i: int) -> None:
        """Robot ``i`` was carried off the field: its ball track means nothing any more."""
        self.last_seen[i] = -math.inf
        self.velocity[i] = (0.0, 0.0)
        self.frames_seen[i] = 0
