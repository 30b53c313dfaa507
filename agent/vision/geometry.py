"""Small geometric helpers shared by the detectors: circle fitting and distances from the
camera pose (section 2.7.3) and from apparent size."""

from __future__ import annotations

import math

import numpy as np

from agent.vision.camera import Camera


def fit_circle(x: np.ndarray, y: np.ndarray) -> tuple[float, float, float] | None:
    """Least-squares circle (cx, cy, r) through points (Kasa's algebraic fit), or None when
    the points are too few or on a line.

    >>> t = np.linspace(0, 2, 12)
    >>> [round(v, 6) for v in fit_circle(3 + 2 * np.cos(t), -1 + 2 * np.sin(t))]
    [3.0, -1.0, 2.0]
    """
    if len(x) < 4:
        return None
    a = np.stack([x, y, np.ones_like(x)], axis=1).astype(np.float64)
    b = (x * x + y * y).astype(np.float64)
    sol, _, rank, _ = np.linalg.lstsq(a, b, rcond=None)
    if rank < 3:
        return None
    cx, cy = sol[0] / 2.0, sol[1] / 2.0
    r2 = sol[2] + cx * cx + cy * cy
    if r2 <= 0:
        return None
    return float(cx), float(cy), float(math.sqrt(r2))


def sphere_from_size(camera: Camera, u: float, v: float, radius_px: float, radius_m: float):
    """Ground-frame (x, y) of a sphere of ``radius_m`` whose image is a circle of ``radius_px``
    centred on (u, v): the range follows from the angle the circle subtends, measured across
    the tangential direction (off the optical axis a sphere's image stretches radially)."""
    k = camera.intrinsics
    ru, rv = u - k.cx, v - k.cy
    norm = math.hypot(ru, rv)
    tu, tv = (-rv / norm, ru / norm) if norm > 1e-6 else (1.0, 0.0)
    rays = camera.rays(np.array([u, u + radius_px * tu]), np.array([v, v + radius_px * tv]))
    d, e = rays[0] / np.linalg.norm(rays[0]), rays[1] / np.linalg.norm(rays[1])
    alpha = math.acos(float(np.clip(d @ e, -1.0, 1.0)))
    rng = radius_m / math.sin(max(alpha, 1e-9))
    p = camera.position + rng * d
    return float(p[0]), float(p[1])


def point_on_plane(camera: Camera, u: float, v: float, height: float):
    """Ground-frame (x, y) where the ray through pixel (u, v) meets z = ``height``, or None."""
    x, y = camera.ground_point(np.array([u]), np.array([v]), height)
    if not np.isfinite(x[0]):
        return None
    return float(x[0]), float(y[0])


def expected_radius_px(camera: Camera, x: float, y: float, z: float, radius_m: float) -> float:
    """Image radius of a sphere of ``radius_m`` at ground-frame (x, y, z)."""
    rng = float(np.linalg.norm(np.array([x, y, z]) - camera.position))
    f = 0.5 * (camera.intrinsics.fx + camera.intrinsics.fy)
    return f * math.tan(math.asin(min(1.0, radius_m / max(rng, 1e-9))))
