"""Poses of the Nao's two head cameras (head 4.0, DESIGN.md), from the head chain.

Frames:

- **camera frame**: origin at the camera's optical centre, +x along the optical axis (out of
  the lens), +y to the image's left, +z to the image's top; at HeadYaw = HeadPitch = 0 it is
  the torso frame pitched down by the camera's tilt. ``TO_OPTICAL`` turns it into the
  computer-vision convention (+x right, +y down, +z along the axis).
- **torso frame**: see ``agent.motion.kinematics``.
- **ground frame** (the robot frame on the field): origin on the ground directly below the
  torso origin, +z up, +x the torso's forward direction projected onto the ground, +y left.

``camera_pose(camera, yaw, pitch)`` is the camera in the torso frame;
``camera_pose_ground(camera, yaw, pitch, torso=...)`` is the camera in the ground frame given
the torso's pose there, for which ``torso_upright(height)`` or ``torso_from_legs(...)`` (the
stance: the supporting sole flat on the ground) provide it.

>>> import numpy as np
>>> (np.round(camera_pose("top", 0.0, 0.0)[:3, 3] * 1000, 2) + 0.0).tolist()
[58.71, 0.0, 190.14]
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from agent.motion import kinematics as kin
from agent.motion import nao
from agent.motion.nao import NECK_OFFSET_Z, WALK_COM_HEIGHT


@dataclass(frozen=True)
class Camera:
    """A camera's place in the head frame: offset (m) and downward tilt (rad)."""

    name: str
    offset: tuple[float, float, float]
    tilt: float

    @property
    def in_head(self) -> np.ndarray:
        return kin.translation(*self.offset) @ kin.rot_y(self.tilt)


CAMERAS: dict[str, Camera] = {
    "top": Camera("top", (0.05871, 0.0, 0.06364), math.radians(1.2)),
    "bottom": Camera("bottom", (0.05071, 0.0, 0.01774), math.radians(39.7)),
}

#: Camera frame -> optical frame (x right, y down, z forward), for pinhole maths.
TO_OPTICAL = np.array(
    [[0.0, 0.0, 1.0, 0.0], [-1.0, 0.0, 0.0, 0.0], [0.0, -1.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0]]
)


def camera(name: str) -> Camera:
    """The camera called ``name``; an unknown name is a ``ValueError`` naming the known."""
    try:
        return CAMERAS[name]
    except KeyError:
        raise ValueError(f"unknown camera {name!r}; known: {', '.join(CAMERAS)}") from None


def camera_pose(name: str, head_yaw: float, head_pitch: float) -> np.ndarray:
    """The 4x4 pose of camera ``name`` ("top" or "bottom") in the torso frame, metres."""
    return kin.forward("head", (head_yaw, head_pitch)) @ camera(name).in_head


def torso_upright(height: float, roll: float = 0.0, pitch: float = 0.0) -> np.ndarray:
    """The torso in the ground frame: ``height`` m above the ground, tilted by the inertial
    unit's ``roll`` and ``pitch`` (rad)."""
    t = kin.rot_x(roll) @ kin.rot_y(pitch)
    t[2, 3] = height
    return t


def torso_from_legs(
    left_leg: Sequence[float], right_leg: Sequence[float], support: str | None = None
) -> np.ndarray:
    """The torso in the ground frame when the ``support`` sole ("left", "right"; default: the
    lower one) lies flat on the ground: height and tilt from the leg kinematics."""
    soles = {
        "left": kin.forward("left_leg", left_leg),
        "right": kin.forward("right_leg", right_leg),
    }
    if support is None:
        support = "left" if soles["left"][2, 3] <= soles["right"][2, 3] else "right"
    if support not in soles:
        raise ValueError(f"support must be 'left' or 'right', not {support!r}")
    sole = soles[support]
    # Torso seen from the sole, with the sole's yaw removed: the sole only fixes "down".
    world = np.linalg.inv(sole)
    yaw = math.atan2(world[1, 0], world[0, 0])
    ground = kin.rot_z(yaw)
    ground[:2, 3] = world[:2, 3]
    return np.linalg.inv(ground) @ world


#: The torso height of the walk's stance (its cart-table CoM height; see ``agent.motion.walk``).
STAND_TORSO_HEIGHT = WALK_COM_HEIGHT


def camera_pose_ground(
    name: str,
    head_yaw: float,
    head_pitch: float,
    *,
    torso: np.ndarray | None = None,
    torso_height: float = STAND_TORSO_HEIGHT,
) -> np.ndarray:
    """Camera ``name`` in the ground frame. ``torso`` is the torso's pose there (from
    ``torso_upright`` or ``torso_from_legs``); by default an upright torso ``torso_height`` m
    up.

    >>> import numpy as np
    >>> pose = camera_pose_ground("bottom", 0.0, 0.0, torso_height=0.3)
    >>> round(float(pose[2, 3]), 5)
    0.44424
    """
    if torso is None:
        torso = torso_upright(torso_height)
    return np.asarray(torso, dtype=float) @ camera_pose(name, head_yaw, head_pitch)


def look_at(
    point: tuple[float, float, float],
    *,
    camera_name: str = "top",
    torso_height: float = STAND_TORSO_HEIGHT,
) -> tuple[float, float]:
    """(HeadYaw, HeadPitch) that put ``point`` (ground frame, m; z = 0 for a ball on the
    ground, near enough) on camera ``camera_name``'s optical axis, for an upright torso
    ``torso_height`` up; clamped to the head's limits when the point is out of their reach.

    The cameras sit in the head's x-z plane, so the yaw is the point's bearing; the pitch is
    found by Newton's method on the angle between the optical axis and the point.

    >>> yaw, pitch = look_at((1.0, 0.0, 0.0))
    >>> round(yaw, 6), round(pitch, 3)
    (0.0, 0.45)
    """
    cam = camera(name=camera_name)
    x, y, z = point
    yaw = math.atan2(y, x)
    reach = math.hypot(x, y)
    height = z - (torso_height + NECK_OFFSET_Z)  # the point below the neck: negative
    ox, _, oz = cam.offset

    def miss(pitch: float) -> float:
        """How far (rad) the optical axis points above the point."""
        c, s = math.cos(pitch), math.sin(pitch)
        cx, cz = c * ox + s * oz, -s * ox + c * oz  # the camera, pitched with the head
        return math.atan2(-(height - cz), reach - cx) - (pitch + cam.tilt)

    pitch = math.atan2(-height, max(reach, 1e-3)) - cam.tilt
    for _ in range(8):
        h = 1e-6
        slope = (miss(pitch + h) - miss(pitch - h)) / (2 * h)
        pitch -= miss(pitch) / slope if abs(slope) > 1e-9 else 0.0
    return nao.clamp_joint("HeadYaw", yaw), nao.clamp_joint("HeadPitch", pitch)


__all__ = [
    "CAMERAS",
    "STAND_TORSO_HEIGHT",
    "TO_OPTICAL",
    "camera_pose",
    "camera_pose_ground",
    "look_at",
    "torso_from_legs",
    "torso_upright",
]
