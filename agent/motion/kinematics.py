"""Nao kinematics: modified Denavit-Hartenberg chains for the head, both arms and both legs.

Frames (all right-handed, metres, radians):

- **torso frame**: origin at the torso's reference point (Aldebaran's "Torso" frame, between
  the hips' axes raised by HipOffsetZ), +x forward, +y left, +z up.
- **end frames**: ``forward`` returns the pose of a chain's end in the torso frame as a 4x4
  homogeneous matrix. At the zero pose every end frame is parallel to the torso frame.
  - ``head``: the neck joint (HeadYaw/HeadPitch axes), head-fixed.
  - ``left_arm``/``right_arm``: the hand, HandOffsetX ahead of and HandOffsetZ below the
    wrist.
  - ``left_leg``/``right_leg``: the sole, FootHeight below the ankle joints; its z axis is the
    sole's normal.

Each chain is ``base`` (a fixed transform from the torso), one mDH row per joint
(``T = Rx(alpha) Tx(a) Rz(theta + offset) Tz(d)``, Craig's convention as in the Springer
Handbook of Robotics, ch. 1) and a fixed ``end`` transform. The rows are Kofinas's for the Nao.

>>> import numpy as np
>>> (np.round(forward("left_leg", [0.0] * 6)[:3, 3], 5) + 0.0).tolist()
[0.0, 0.05, -0.33309]
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from agent.motion import nao
from playbook.runtime import wrap_angle

_PI = math.pi


def rot_x(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1.0]])


def rot_y(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s, 0], [0, 1, 0, 0], [-s, 0, c, 0], [0, 0, 0, 1.0]])


def rot_z(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])


def translation(x: float, y: float, z: float) -> np.ndarray:
    t = np.eye(4)
    t[:3, 3] = (x, y, z)
    return t


def mdh(alpha: float, a: float, theta: float, d: float) -> np.ndarray:
    """One modified-DH link: ``Rx(alpha) Tx(a) Rz(theta) Tz(d)``."""
    ca, sa = math.cos(alpha), math.sin(alpha)
    ct, st = math.cos(theta), math.sin(theta)
    return np.array(
        [
            [ct, -st, 0.0, a],
            [st * ca, ct * ca, -sa, -sa * d],
            [st * sa, ct * sa, ca, ca * d],
            [0.0, 0.0, 0.0, 1.0],
        ]
    )


@dataclass(frozen=True)
class Row:
    """One joint's mDH parameters; ``offset`` is added to the joint angle."""

    alpha: float
    a: float
    d: float
    offset: float = 0.0


@dataclass(frozen=True, eq=False)
class Chain:
    name: str
    base: np.ndarray
    rows: tuple[Row, ...]
    end: np.ndarray

    @property
    def joints(self) -> tuple[str, ...]:
        return nao.chain_joints(self.name)


def _aligned(name: str, base: np.ndarray, rows: tuple[Row, ...], tip: np.ndarray) -> Chain:
    """The chain whose end frame is its last mDH frame turned to be parallel to the torso at
    the zero pose (Kofinas's fixed end rotations, derived rather than typed), then ``tip``."""
    t = base.copy()
    for r in rows:
        t = t @ mdh(r.alpha, r.a, r.offset, r.d)
    turn = np.eye(4)
    turn[:3, :3] = np.round(t[:3, :3].T, 12)
    return Chain(name, base, rows, turn @ tip)


def _arm(side: float) -> Chain:
    rows = (
        Row(-_PI / 2, 0.0, 0.0),
        Row(_PI / 2, 0.0, 0.0, _PI / 2),
        Row(_PI / 2, side * nao.ELBOW_OFFSET_Y, nao.UPPER_ARM_LENGTH),
        Row(-_PI / 2, 0.0, 0.0),
        Row(_PI / 2, 0.0, nao.LOWER_ARM_LENGTH),
    )
    base = translation(0.0, side * nao.SHOULDER_OFFSET_Y, nao.SHOULDER_OFFSET_Z)
    tip = translation(nao.HAND_OFFSET_X, 0.0, -nao.HAND_OFFSET_Z)
    return _aligned("left_arm" if side > 0 else "right_arm", base, rows, tip)


def _leg(side: float) -> Chain:
    # The hip yaw-pitch axes lie at 45 degrees in the y-z plane, mirrored left to right.
    rows = (
        Row(-_PI / 2 - side * _PI / 4, 0.0, 0.0, -_PI / 2),
        Row(-_PI / 2, 0.0, 0.0, side * _PI / 4),
        Row(_PI / 2, 0.0, 0.0),
        Row(0.0, -nao.THIGH_LENGTH, 0.0),
        Row(0.0, -nao.TIBIA_LENGTH, 0.0),
        Row(-_PI / 2, 0.0, 0.0),
    )
    base = translation(0.0, side * nao.HIP_OFFSET_Y, -nao.HIP_OFFSET_Z)
    tip = translation(0.0, 0.0, -nao.FOOT_HEIGHT)
    return _aligned("left_leg" if side > 0 else "right_leg", base, rows, tip)


def _head() -> Chain:
    rows = (Row(0.0, 0.0, 0.0), Row(-_PI / 2, 0.0, 0.0, -_PI / 2))
    return _aligned("head", translation(0.0, 0.0, nao.NECK_OFFSET_Z), rows, np.eye(4))


CHAINS: dict[str, Chain] = {
    c.name: c for c in (_head(), _arm(1.0), _arm(-1.0), _leg(1.0), _leg(-1.0))
}


def chain(name: str) -> Chain:
    nao.chain_joints(name)  # the located error for an unknown name
    return CHAINS[name]


def _check_angles(c: Chain, angles: Sequence[float]) -> None:
    if len(angles) != len(c.rows):
        raise ValueError(
            f"chain {c.name!r} takes {len(c.rows)} angles ({', '.join(c.joints)}), "
            f"got {len(angles)}"
        )


def frames(name: str, angles: Sequence[float]) -> list[np.ndarray]:
    """The torso-frame pose of every joint frame of the chain (joint i rotates about the z
    axis of frame i), followed by the end frame."""
    c = chain(name)
    _check_angles(c, angles)
    t = c.base
    out = []
    for r, q in zip(c.rows, angles, strict=True):
        t = t @ mdh(r.alpha, r.a, q + r.offset, r.d)
        out.append(t)
    out.append(t @ c.end)
    return out


def forward(name: str, angles: Sequence[float]) -> np.ndarray:
    """The 4x4 pose of chain ``name``'s end frame in the torso frame (metres), for ``angles``
    in Aldebaran's joint order for that chain (``agent.motion.nao.CHAINS``).

    >>> import numpy as np
    >>> np.round(forward("left_arm", [0.0] * 5)[:3, 3] * 1000, 2).tolist()
    [218.7, 113.0, 87.69]
    """
    return frames(name, angles)[-1]


def jacobian(name: str, angles: Sequence[float]) -> tuple[np.ndarray, np.ndarray]:
    """(end pose, 6xN geometric Jacobian in the torso frame: linear rows, then angular)."""
    fs = frames(name, angles)
    end = fs[-1]
    p = end[:3, 3]
    jac = np.empty((6, len(fs) - 1))
    for i, f in enumerate(fs[:-1]):
        z = f[:3, 2]
        r = p - f[:3, 3]
        # z x r written out: np.cross costs more than the rest of the Jacobian.
        jac[0, i] = z[1] * r[2] - z[2] * r[1]
        jac[1, i] = z[2] * r[0] - z[0] * r[2]
        jac[2, i] = z[0] * r[1] - z[1] * r[0]
        jac[3:, i] = z
    return end, jac


def rotation_error(current: np.ndarray, target: np.ndarray) -> np.ndarray:
    """The rotation vector (axis * angle, torso frame) that turns ``current`` into ``target``."""
    r = target[:3, :3] @ current[:3, :3].T
    cos = max(-1.0, min(1.0, (np.trace(r) - 1.0) / 2.0))
    angle = math.acos(cos)
    axis = np.array([r[2, 1] - r[1, 2], r[0, 2] - r[2, 0], r[1, 0] - r[0, 1]])
    norm = np.linalg.norm(axis)
    if norm < 1e-12:
        if angle < 1e-6:
            return np.zeros(3)
        # A half turn: the axis is the eigenvector of r for eigenvalue 1.
        w, v = np.linalg.eigh(r + r.T)
        return v[:, int(np.argmax(w))] * angle
    return axis / norm * angle


# --- inverse kinematics -------------------------------------------------------------------

#: What counts as reaching a target: 1 mm and about 0.6 degrees.
POSITION_TOLERANCE = 1e-3
ORIENTATION_TOLERANCE = 0.01


def inverse(
    name: str,
    target: np.ndarray,
    *,
    keep_sole_flat: bool = False,
    initial: Sequence[float] | None = None,
    position_only: bool = False,
) -> tuple[tuple[float, ...], bool]:
    """Joint angles that put chain ``name``'s end frame at ``target`` (4x4, torso frame,
    metres), and whether they reach it within ``POSITION_TOLERANCE`` and
    ``ORIENTATION_TOLERANCE`` with every joint inside its limits.

    The legs are solved in closed form; ``keep_sole_flat`` replaces the target's tilt by a
    sole parallel to the torso's x-y plane (the ground under an upright torso), keeping its
    yaw. The head and arms use damped least squares from ``initial`` (default: the zero pose
    and three more starts), clamped to the limits at every iteration; ``position_only`` ignores
    the target's orientation (an arm has five joints for six constraints). The angles
    returned are always inside the limits: when the target cannot be reached the answer is
    the nearest clamped solution with ``ok=False``.

    >>> angles, ok = inverse("left_leg", forward("left_leg", [0.0, 0.1, -0.4, 0.8, -0.4, -0.1]))
    >>> ok, [round(a, 6) for a in angles]
    (True, [0.0, 0.1, -0.4, 0.8, -0.4, -0.1])
    """
    target = np.asarray(target, dtype=float)
    if target.shape != (4, 4) or not np.all(np.isfinite(target)):
        raise ValueError("target must be a finite 4x4 homogeneous transform")
    c = chain(name)
    if name.endswith("_leg"):
        if keep_sole_flat:
            target = _flattened(target)
        return _leg_inverse(c, target)
    return _dls(c, target, initial, position_only)


def _flattened(target: np.ndarray) -> np.ndarray:
    yaw = math.atan2(target[1, 0], target[0, 0])
    flat = rot_z(yaw)
    flat[:3, 3] = target[:3, 3]
    return flat


def _side(c: Chain) -> float:
    return 1.0 if c.name.startswith("left") else -1.0


def _yaw_pitch_frame(side: float) -> float:
    """The angle beta with ``Rx(beta) z`` = the hip yaw-pitch axis (the first mDH alpha)."""
    return -_PI / 2 - side * _PI / 4


def _clamped(c: Chain, angles: Sequence[float]) -> tuple[tuple[float, ...], bool]:
    """Angles inside the limits, and whether they already were (to 1e-9 rad)."""
    out, inside = [], True
    for joint, q in zip(c.joints, angles, strict=True):
        lo, hi = nao.JOINT_LIMITS[joint]
        if not lo - 1e-9 <= q <= hi + 1e-9:
            inside = False
        out.append(nao.clamp_joint(joint, q))
    return tuple(out), inside


def _ankle_in_hip(c: Chain, sole: np.ndarray) -> np.ndarray:
    """The ankle's pose in the hip frame (the torso frame moved to the hip joints)."""
    ankle = sole @ translation(0.0, 0.0, nao.FOOT_HEIGHT)
    ankle[:3, 3] -= c.base[:3, 3]
    return ankle


def _knee(distance: float) -> tuple[float, bool]:
    """The knee angle for a hip-ankle ``distance``, and whether that distance is reachable."""
    l1, l2 = nao.THIGH_LENGTH, nao.TIBIA_LENGTH
    cos = (distance * distance - l1 * l1 - l2 * l2) / (2 * l1 * l2)
    return math.acos(max(-1.0, min(1.0, cos))), -1.0 <= cos <= 1.0


def _leg_inverse(c: Chain, sole: np.ndarray) -> tuple[tuple[float, ...], bool]:
    """Closed form: the hip's three axes meet in one point, so the hip's position seen from the
    ankle fixes knee, ankle pitch and ankle roll; the hip's rotation then gives the rest. Of the
    (up to four) solutions the first inside the limits is taken."""
    m = _ankle_in_hip(c, sole)
    r, p = m[:3, :3], m[:3, 3]
    q = -r.T @ p  # the hip seen from the ankle frame
    knee, reachable = _knee(float(np.linalg.norm(q)))
    l1, l2 = nao.THIGH_LENGTH, nao.TIBIA_LENGTH
    shank = math.atan2(-l1 * math.sin(knee), l2 + l1 * math.cos(knee))
    best: tuple[tuple[float, ...], bool] | None = None
    for up in (1.0, -1.0):  # the hip above or (folded legs) below the ankle's x-y plane
        roll = math.atan2(up * q[1], up * q[2])
        pitch = wrap_angle(shank - math.atan2(q[0], up * math.hypot(q[1], q[2])))
        hip = r @ rot_x(-roll)[:3, :3] @ rot_y(-(knee + pitch))[:3, :3]
        for angles in _hip_angles(c, hip):
            clamped, inside = _clamped(c, (*angles, knee, pitch, roll))
            if inside:
                return clamped, reachable
            if best is None:
                best = (clamped, False)
    assert best is not None
    return best


def _hip_angles(c: Chain, hip: np.ndarray) -> list[tuple[float, float, float]]:
    """(yaw-pitch, roll, pitch) with ``R_axis(yp) Rx(roll) Ry(pitch) = hip``: both branches of
    the Z-X-Y decomposition of ``Rx(-beta) hip`` = ``Rz(yp) Rx(roll - beta) Ry(pitch)``."""
    beta = _yaw_pitch_frame(_side(c))
    g = rot_x(-beta)[:3, :3] @ hip
    b1 = math.asin(max(-1.0, min(1.0, g[2, 1])))
    out = []
    for b in (_PI - b1, b1):  # the first is the usual one: roll - beta lies beyond pi/2
        cb = math.cos(b)
        cb = cb if abs(cb) > 1e-9 else 1e-9
        a = math.atan2(-g[0, 1] / cb, g[1, 1] / cb)
        cc = math.atan2(-g[2, 0] / cb, g[2, 2] / cb)
        out.append((wrap_angle(a), wrap_angle(b + beta), wrap_angle(cc)))
    return out


def leg_inverse_with_yaw_pitch(
    name: str, sole: np.ndarray, yaw_pitch: float
) -> tuple[tuple[float, ...], bool]:
    """The leg's angles with HipYawPitch fixed (it is one motor for both legs): the sole's
    position is met exactly and its normal as well as the ankle allows; its yaw is what the
    fixed joint gives. ``ok`` as for ``inverse``."""
    c = chain(name)
    if not name.endswith("_leg"):
        raise ValueError(f"{name!r} is not a leg")
    m = _ankle_in_hip(c, np.asarray(sole, dtype=float))
    beta = _yaw_pitch_frame(_side(c))
    yaw = rot_x(beta)[:3, :3] @ rot_z(yaw_pitch)[:3, :3] @ rot_x(-beta)[:3, :3]
    p = yaw.T @ m[:3, 3]
    knee, reachable = _knee(float(np.linalg.norm(p)))
    roll = math.atan2(p[1], -p[2])
    down = math.hypot(p[1], p[2])
    l1, l2 = nao.THIGH_LENGTH, nao.TIBIA_LENGTH
    pitch = wrap_angle(
        math.atan2(p[0], -down) - math.atan2(-l2 * math.sin(knee), -l1 - l2 * math.cos(knee))
    )
    upper = yaw @ rot_x(roll)[:3, :3] @ rot_y(pitch + knee)[:3, :3]
    n = upper.T @ m[:3, 2]  # the wanted sole normal seen from below the knee
    ankle_roll = -math.asin(max(-1.0, min(1.0, n[1])))
    ankle_pitch = math.atan2(n[0], n[2])
    angles = (yaw_pitch, roll, pitch, knee, ankle_pitch, ankle_roll)
    clamped, inside = _clamped(c, angles)
    return clamped, inside and reachable


def inverse_legs(
    left_sole: np.ndarray, right_sole: np.ndarray, *, keep_sole_flat: bool = True
) -> tuple[tuple[float, ...], tuple[float, ...], bool]:
    """Both legs at once, sharing the HipYawPitch motor: each leg is solved alone, the two
    yaw-pitch angles are averaged, and each leg is solved again with that value. Exact when
    the feet's yaws are mirrored about the torso's x axis (the walk keeps them so)."""
    if keep_sole_flat:
        left_sole, right_sole = _flattened(left_sole), _flattened(right_sole)
    left, _ = _leg_inverse(chain("left_leg"), left_sole)
    right, _ = _leg_inverse(chain("right_leg"), right_sole)
    shared = 0.5 * (left[0] + right[0])
    left, ok_left = leg_inverse_with_yaw_pitch("left_leg", left_sole, shared)
    right, ok_right = leg_inverse_with_yaw_pitch("right_leg", right_sole, shared)
    return left, right, ok_left and ok_right


#: Damped least squares: damping (in the units of the error), metres per radian of
#: orientation error, iteration cap.
_DAMPING = 0.02
_ORIENTATION_WEIGHT = 0.1
_MAX_ITERATIONS = 150


def _dls(
    c: Chain, target: np.ndarray, initial: Sequence[float] | None, position_only: bool
) -> tuple[tuple[float, ...], bool]:
    lows = np.array([nao.JOINT_LIMITS[j][0] for j in c.joints])
    highs = np.array([nao.JOINT_LIMITS[j][1] for j in c.joints])
    starts = [np.asarray(initial, dtype=float)] if initial is not None else []
    starts += [np.clip(np.zeros(len(c.rows)), lows, highs), 0.5 * (lows + highs)]
    starts += [lows + 0.25 * (highs - lows), lows + 0.75 * (highs - lows)]
    best, best_error = None, math.inf
    for start in starts:
        _check_angles(c, start)
        q, error, ok = _dls_from(c, target, np.clip(start, lows, highs), lows, highs, position_only)
        if ok:
            return tuple(float(v) for v in q), True
        if error < best_error:
            best, best_error = q, error
    assert best is not None
    return tuple(float(v) for v in best), False


def _dls_from(c, target, q, lows, highs, position_only):
    w = 0.0 if position_only else _ORIENTATION_WEIGHT
    eye = np.eye(6) * _DAMPING**2
    best, since_best = math.inf, 0
    for _ in range(_MAX_ITERATIONS):
        end, jac = jacobian(c.name, q)
        e_pos = target[:3, 3] - end[:3, 3]
        e_rot = np.zeros(3) if position_only else rotation_error(end, target)
        pos_err, rot_err = float(np.linalg.norm(e_pos)), float(np.linalg.norm(e_rot))
        error = pos_err + w * rot_err
        if pos_err <= POSITION_TOLERANCE * 0.1 and rot_err <= ORIENTATION_TOLERANCE * 0.1:
            break
        # Stalled (a joint limit or a singularity in the way): stop rather than creep.
        best, since_best = (error, 0) if error < 0.99 * best else (best, since_best + 1)
        if since_best > 10:
            break
        e = np.concatenate([e_pos, w * e_rot])
        jac[3:] *= w
        q = np.clip(q + jac.T @ np.linalg.solve(jac @ jac.T + eye, e), lows, highs)
    ok = pos_err <= POSITION_TOLERANCE and (position_only or rot_err <= ORIENTATION_TOLERANCE)
    return q, error, ok
