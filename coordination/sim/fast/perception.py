"""Compiled copies of ``coordination.sim.perception``: every robot's sighting, pose estimate
and ball filter in one call per frame, over arrays (robot i is row i). The random numbers
are drawn in Python by the reference's own generator calls, in its order, and handed in, so
the stream and every result are the reference's.

``PerceptionConfig`` and ``TrackerConfig`` travel as flat arrays (``pack_perception``,
``pack_tracker``; the ``P_*`` / ``T_*`` constants name the entries). ``FastBallTracker`` is
``BallTracker``'s state as arrays, with the reference's attributes read from them."""

from __future__ import annotations

import math

import numpy as np

from coordination.fast import jit
from coordination.fast.mathops import hypot, pymax, wrap_angle
from coordination.sim.perception import PerceptionConfig, TrackerConfig

(P_HALF_FOV, P_R2, P_MAX_RANGE, P_MISS, P_MISS_PER_M, P_RANGE_SIGMA, P_RANGE_SIGMA_PER_M,
 P_BEARING_SIGMA, P_TAU, P_SIGMA_X, P_SIGMA_Y, P_SIGMA_TH) = range(12)  # fmt: skip
(T_POSITION_GAIN, T_VELOCITY_GAIN, T_GAIN_RANGE, T_RESET_AFTER, T_DECEL, T_MAX_SPEED,
 T_FRAMES_CAP, T_HX, T_HY) = range(9)  # fmt: skip
_TWO_PI = 2.0 * math.pi


def pack_perception(c: PerceptionConfig) -> np.ndarray:
    """``c`` as the flat array of ``P_*`` entries (derived values by the reference's own
    expressions)."""
    return np.array([
        c.fov_rad / 2.0, c.occluder_radius_m**2, c.max_range_m, c.miss_probability,
        c.miss_per_m, c.range_sigma_m, c.range_sigma_per_m, c.bearing_sigma_rad,
        c.pose_error_tau_s, c.pose_sigma_xy_m, c.pose_sigma_xy_m, c.pose_sigma_theta_rad,
    ], dtype=np.float64)  # fmt: skip


def pack_tracker(c: TrackerConfig, bounds: tuple[float, float]) -> np.ndarray:
    """``c`` and the carpet's half-sizes ``bounds`` as the flat array of ``T_*`` entries."""
    return np.array([
        c.position_gain, c.velocity_gain, c.gain_range_m, c.reset_after_s, c.decel_mps2,
        c.max_speed_mps, float(c.frames_cap), bounds[0], bounds[1],
    ], dtype=np.float64)  # fmt: skip


@jit
def visible(poses, can_see, on_field, bx, by, p, ok, ranges, bearings):
    """``coordination.sim.perception.visible``, written into ``ok``, ``ranges`` and
    ``bearings``."""
    n = poses.shape[0]
    for i in range(n):
        x, y, th = poses[i, 0], poses[i, 1], poses[i, 2]
        dx, dy = bx - x, by - y
        rng = hypot(dx, dy)
        bearing = wrap_angle(math.atan2(dy, dx) - th)
        clear = can_see[i] and rng <= p[P_MAX_RANGE] and abs(bearing) <= p[P_HALF_FOV]
        if clear and rng > 0.0:
            inv = 1.0 / (rng * rng)
            for k in range(n):
                if k == i or not on_field[k]:
                    continue
                rx, ry = poses[k, 0] - x, poses[k, 1] - y
                t = (rx * dx + ry * dy) * inv
                if 0.0 < t < 1.0:
                    px, py = rx - t * dx, ry - t * dy
                    if px * px + py * py < p[P_R2]:
                        clear = False
                        break
        ok[i] = clear
        ranges[i] = rng
        bearings[i] = bearing


@jit
def observe(pose_error, normal, uniform, poses, can_see, on_field, bx, by, p, dt, estimate,
            seen, rel):  # fmt: skip
    """``Perception.observe``: steps ``pose_error`` in place by the drawn ``normal`` (the
    reference's ``normal(0, 1, (n, 3))``, or ``standard_normal`` of the same shape: numpy's
    ``normal`` is ``loc + scale * z`` over the same draws ``z``, so ``0.0 + z`` here is its
    value to the bit, the sign of a zero included), with ``uniform`` its ``random((n, 3))``;
    writes ``estimate`` (pose_estimate), ``seen`` (ball_seen) and ``rel`` (ball_relative)."""
    n = poses.shape[0]
    keep = math.exp(-dt / p[P_TAU])
    root = math.sqrt(1.0 - keep * keep)
    for j in range(3):
        spread = p[P_SIGMA_X + j] * root
        for i in range(n):
            pose_error[i, j] = pose_error[i, j] * keep + (0.0 + normal[i, j]) * spread
    ok = np.empty(n, dtype=np.bool_)
    ranges = np.empty(n)
    bearings = np.empty(n)
    visible(poses, can_see, on_field, bx, by, p, ok, ranges, bearings)
    for i in range(n):
        estimate[i, 0] = poses[i, 0] + pose_error[i, 0]
        estimate[i, 1] = poses[i, 1] + pose_error[i, 1]
        estimate[i, 2] = wrap_angle(poses[i, 2] + pose_error[i, 2])
        rng = ranges[i]
        if ok[i] and uniform[i, 0] >= p[P_MISS] + p[P_MISS_PER_M] * rng:
            radius = math.sqrt(-2.0 * math.log(pymax(1.0 - uniform[i, 1], 1e-300)))
            z_r = radius * math.cos(_TWO_PI * uniform[i, 2])
            z_b = radius * math.sin(_TWO_PI * uniform[i, 2])
            r = pymax(rng + z_r * (p[P_RANGE_SIGMA] + p[P_RANGE_SIGMA_PER_M] * rng), 0.0)
            b = bearings[i] + z_b * p[P_BEARING_SIGMA]
            seen[i] = True
            rel[i, 0] = r * math.cos(b)
            rel[i, 1] = r * math.sin(b)
        else:
            seen[i] = False
            rel[i, 0] = 0.0
            rel[i, 1] = 0.0


@jit
def update(now, dt, seen, rel, estimate, ball, velocity, last_seen, frames_seen, t):
    """``BallTracker.update`` over its state as arrays (``FastBallTracker``), in place."""
    hx, hy = t[T_HX], t[T_HY]
    cap = int(t[T_FRAMES_CAP])
    slow = t[T_DECEL] * dt
    vgain = t[T_VELOCITY_GAIN] / dt
    for i in range(seen.size):
        bx, by = ball[i, 0], ball[i, 1]
        vx, vy = velocity[i, 0], velocity[i, 1]
        speed = hypot(vx, vy)
        if speed > 0.0:
            k = pymax(speed - slow, 0.0) / speed
            vx, vy = vx * k, vy * k
        bx, by = bx + vx * dt, by + vy * dt
        if seen[i]:
            r0, r1 = rel[i, 0], rel[i, 1]
            ex, ey, eth = estimate[i, 0], estimate[i, 1], estimate[i, 2]
            cth, sth = math.cos(eth), math.sin(eth)
            zx, zy = ex + cth * r0 - sth * r1, ey + sth * r0 + cth * r1
            if now - last_seen[i] > t[T_RESET_AFTER]:
                bx, by, vx, vy = zx, zy, 0.0, 0.0
            else:
                trust = 1.0 / (1.0 + hypot(r0, r1) / t[T_GAIN_RANGE])
                ix, iy = zx - bx, zy - by
                bx += t[T_POSITION_GAIN] * trust * ix
                by += t[T_POSITION_GAIN] * trust * iy
                vx += vgain * trust * ix
                vy += vgain * trust * iy
                speed = hypot(vx, vy)
                if speed > t[T_MAX_SPEED]:
                    vx, vy = vx * t[T_MAX_SPEED] / speed, vy * t[T_MAX_SPEED] / speed
            last_seen[i] = now
            frames_seen[i] = min(frames_seen[i] + 1, cap)
        else:
            frames_seen[i] = max(frames_seen[i] - 1, 0)
        bx = -hx if -hx > bx else bx
        by = -hy if -hy > by else by
        ball[i, 0] = hx if hx < bx else bx
        ball[i, 1] = hy if hy < by else by
        velocity[i, 0] = vx
        velocity[i, 1] = vy


@jit
def perceive_into(now, dt, world_time, poses, fallen_until, on_field, bx, by, pose_error,
                  normal, uniform, p, ball, velocity, last_seen, frames_seen, t, teams,
                  estimate, views, fallen):  # fmt: skip
    """``Match._perceive`` and the team-frame views ``Match._decide`` hands its robots: who
    has fallen (``World.fallen``), ``observe``, ``update``. Writes ``estimate`` (the pose
    estimates, world frame), ``views`` (rows of x, y, heading, ball x, ball y in each robot's
    team frame, then the ball's age) and ``fallen``."""
    n = poses.shape[0]
    can_see = np.empty(n, dtype=np.bool_)
    for i in range(n):
        fallen[i] = fallen_until[i] > world_time
        can_see[i] = on_field[i] != 0 and not fallen[i]
    seen = np.empty(n, dtype=np.bool_)
    rel = np.empty((n, 2))
    observe(pose_error, normal, uniform, poses, can_see, on_field, bx, by, p, dt, estimate,
            seen, rel)  # fmt: skip
    update(now, dt, seen, rel, estimate, ball, velocity, last_seen, frames_seen, t)
    for i in range(n):
        x, y, h = estimate[i, 0], estimate[i, 1], estimate[i, 2]
        ex, ey = ball[i, 0], ball[i, 1]
        if teams[i] == 1:
            x, y, h, ex, ey = -x, -y, wrap_angle(h + math.pi), -ex, -ey
        views[i, 0], views[i, 1], views[i, 2], views[i, 3], views[i, 4] = x, y, h, ex, ey
        views[i, 5] = now - last_seen[i]


class FastBallTracker:
    """``BallTracker``'s state as arrays for ``update``; its attributes (``ball``,
    ``velocity``, ``last_seen``, ``frames_seen``) read as the reference's lists."""

    def __init__(self, n: int, bounds: tuple[float, float], config: TrackerConfig) -> None:
        self.config = config
        self.packed = pack_tracker(config, bounds)
        self.ball_xy = np.zeros((n, 2))
        self.velocity_xy = np.zeros((n, 2))
        self.seen_at = np.full(n, -math.inf)
        self.frames = np.zeros(n, dtype=np.int64)

    def use(self, ball_xy, velocity_xy, seen_at, frames) -> None:  # type: ignore[no-untyped-def]
        """Keep the state in the given arrays from now on (values carried over)."""
        for name, a in (("ball_xy", ball_xy), ("velocity_xy", velocity_xy),
                        ("seen_at", seen_at), ("frames", frames)):  # fmt: skip
            a[...] = getattr(self, name)
            setattr(self, name, a)

    @property
    def ball(self) -> list[tuple[float, float]]:
        return [(x, y) for x, y in self.ball_xy.tolist()]

    @property
    def velocity(self) -> list[tuple[float, float]]:
        return [(x, y) for x, y in self.velocity_xy.tolist()]

    @property
    def last_seen(self) -> list[float]:
        return self.seen_at.tolist()

    @property
    def frames_seen(self) -> list[int]:
        return self.frames.tolist()

    def age(self, now: float) -> list[float]:
        """Seconds since each robot last saw the ball (inf: never)."""
        return [now - t for t in self.seen_at.tolist()]

    def forget(self, i: int) -> None:
        """``BallTracker.forget``."""
        self.seen_at[i] = -math.inf
        self.velocity_xy[i] = 0.0
        self.frames[i] = 0
