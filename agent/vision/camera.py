"""The camera model: intrinsics and a pose, pixels to rays, rays to the ground and back.

Frames (DESIGN.md plus the camera's own):

- *ground frame* of the robot: origin on the ground under the robot, +x forward, +y left,
  +z up. Distances and bearings of objects are given in it.
- *camera frame*: origin at the optical centre, +x along the optical axis, +y left, +z up
  (the Nao's convention, as the kinematics give it).
- *pixels*: column u to the right, row v down, pixel (u, v) covering [u, u+1) x [v, v+1).

``Camera.pose`` is the 4x4 homogeneous transform from the camera frame to the ground frame
(``p_ground = pose @ p_camera``), as the head kinematics compute it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property, lru_cache

import numpy as np

#: The Nao's field of view (DESIGN.md), radians.
NAO_HFOV = math.radians(61.0)
NAO_VFOV = math.radians(47.6)


@dataclass(frozen=True)
class Intrinsics:
    """A pinhole camera: image size (pixels) and field of view (rad)."""

    width: int = 640
    height: int = 480
    hfov: float = NAO_HFOV
    vfov: float = NAO_VFOV

    # Asked for per pixel query all through a frame, so worked out once per instance
    # (``cached_property`` writes the instance dict; equality and hashing see the fields).
    @cached_property
    def fx(self) -> float:
        return (self.width / 2.0) / math.tan(self.hfov / 2.0)

    @cached_property
    def fy(self) -> float:
        return (self.height / 2.0) / math.tan(self.vfov / 2.0)

    @cached_property
    def cx(self) -> float:
        return self.width / 2.0

    @cached_property
    def cy(self) -> float:
        return self.height / 2.0


@dataclass(frozen=True, eq=False)
class Camera:
    """Intrinsics plus the pose (camera frame -> robot ground frame, 4x4)."""

    intrinsics: Intrinsics
    pose: np.ndarray

    def __post_init__(self) -> None:
        pose = np.asarray(self.pose, dtype=np.float64)
        if pose.shape != (4, 4) or not np.all(np.isfinite(pose)):
            raise ValueError("a camera pose is a finite 4x4 matrix")
        object.__setattr__(self, "pose", pose)

    @property
    def rotation(self) -> np.ndarray:
        return self.pose[:3, :3]

    @property
    def position(self) -> np.ndarray:
        return self.pose[:3, 3]

    def pixel_rays(self) -> np.ndarray:
        """``rays`` through every pixel's centre, row by row (H * W, 3): the directions in the
        camera frame depend only on the intrinsics, so they are made once per image size."""
        return _camera_directions(self.intrinsics) @ np.ascontiguousarray(self.rotation.T)

    def rays(self, u: np.ndarray, v: np.ndarray) -> np.ndarray:
        """Directions (N, 3) in the ground frame of rays through pixel coordinates (u, v)
        (not normalised; u = column + 0.5 is a pixel's centre)."""
        k = self.intrinsics
        d = np.stack(
            [np.ones_like(u, dtype=np.float64), (k.cx - u) / k.fx, (k.cy - v) / k.fy], axis=-1
        )
        return d @ self.rotation.T

    def ground_point(self, u, v, height: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
        """Where rays through (u, v) meet the plane z = ``height``: (x, y) arrays in the ground
        frame, NaN where the ray does not come down to it."""
        u = np.asarray(u, dtype=np.float64)
        v = np.asarray(v, dtype=np.float64)
        d = self.rays(u, v)
        o = self.position
        dz, rise = d[..., 2], height - o[2]
        # t = rise / dz where that is positive (the ray comes to the plane), NaN elsewhere.
        t = np.divide(rise, dz, out=np.full(dz.shape, np.nan), where=dz * rise > 0)
        return o[0] + t * d[..., 0], o[1] + t * d[..., 1]

    def project(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Ground-frame points (N, 3) to pixel coordinates (u, v) and a mask of points in front
        of the camera."""
        p = np.atleast_2d(np.asarray(points, dtype=np.float64))
        c = (p - self.position) @ self.rotation  # into the camera frame
        k = self.intrinsics
        front = c[:, 0] > 1e-6
        with np.errstate(divide="ignore", invalid="ignore"):
            u = k.cx - k.fx * c[:, 1] / c[:, 0]
            v = k.cy - k.fy * c[:, 2] / c[:, 0]
        return u, v, front

    def horizon_rows(self, u: np.ndarray) -> np.ndarray:
        """Row of the horizon (the ground plane's vanishing line) at each column u: rows below
        it (larger v) look down at the ground. +inf when the camera looks so high that no row of
        that column sees the ground, -inf when every row does."""
        k = self.intrinsics
        r = self.rotation
        a = r[2, 0] + r[2, 1] * (k.cx - np.asarray(u, dtype=np.float64)) / k.fx
        b = r[2, 2] / k.fy
        # ray z = a + b * (cy - v) = 0  ->  v = cy + a / b
        if abs(b) < 1e-12:
            return np.where(a < 0, -np.inf, np.inf) * np.ones_like(a)
        return k.cy + a / b

    def bearing(self, x, y) -> np.ndarray:
        return np.arctan2(y, x)


def look_pose(
    height: float, pitch: float, yaw: float = 0.0, roll: float = 0.0, x: float = 0.0, y: float = 0.0
) -> np.ndarray:
    """A camera pose (camera -> ground, 4x4) at ``height`` above (x, y), turned by ``yaw``
    (left positive), then pitched down by ``pitch``, then rolled. For tests, data sets and the
    benchmark; on a robot the kinematics give the pose.

    >>> p = look_pose(0.5, 0.0)
    >>> p[:3, 3].tolist(), p[:3, 0].tolist()
    ([0.0, 0.0, 0.5], [1.0, 0.0, 0.0])
    """  # fmt: skip
    cy, sy = math.cos(yaw), math.sin(yaw)
    cp, sp = math.cos(pitch), math.sin(pitch)
    cr, sr = math.cos(roll), math.sin(roll)
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1.0]])
    ry = np.array([[cp, 0, sp], [0, 1.0, 0], [-sp, 0, cp]])
    rx = np.array([[1.0, 0, 0], [0, cr, -sr], [0, sr, cr]])
    pose = np.eye(4)
    pose[:3, :3] = rz @ ry @ rx
    pose[:3, 3] = (x, y, height)
    return pose


def planar_pose(x: float, y: float, heading: float) -> np.ndarray:
    """The 4x4 transform from a robot's ground frame at (x, y, heading) to the field frame."""
    c, s = math.cos(heading), math.sin(heading)
    m = np.eye(4)
    m[:2, :2] = [[c, -s], [s, c]]
    m[:2, 3] = (x, y)
    return m


@lru_cache(maxsize=8)
def _camera_directions(k: Intrinsics) -> np.ndarray:
    """Camera-frame directions through every pixel centre, row by row (read-only)."""
    vv, uu = np.mgrid[0 : k.height, 0 : k.width]
    u, v = uu.ravel() + 0.5, vv.ravel() + 0.5
    d = np.stack([np.ones_like(u, dtype=np.float64), (k.cx - u) / k.fx, (k.cy - v) / k.fy], axis=-1)
    d.flags.writeable = False
    return d
