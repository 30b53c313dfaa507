"""Keyframe motions: stand, sit, stand up from the front and from the back, kicks with either
foot; the table of which motion may start from which state; and the player that interpolates
between keyframes.

Between two keyframes every joint moves along a quintic ease from one value to the next (zero
speed and acceleration at each keyframe), so it never leaves the interval between them; every
keyframe is checked against the joint limits when the table is built, so no sample of any
motion leaves its limits either.

The kicks are built in Cartesian space through the leg inverse kinematics (torso over the
support foot, lift, draw back, swing through, return); the other postures are joint space.
The stand-up sequences follow the usual shape of Nao get-up routines (push with the arms,
tuck the legs, rise through the crouch); they are kinematically valid but have not been tuned
on a robot.

| motion          | may start from              | ends in  |
| --------------- | --------------------------- | -------- |
| stand           | unknown, sitting, standing  | standing |
| sit             | unknown, standing           | sitting  |
| kick_left       | standing                    | standing |
| kick_right      | standing                    | standing |
| stand_up_front  | lying_front                 | standing |
| stand_up_back   | lying_back                  | standing |

Walking starts only from ``standing`` (``WALK_STARTS_FROM``); the engine stops a walk (which
ends standing) before a motion that needs ``standing``.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from agent.motion import joints, nao
from agent.motion.kinematics import inverse_legs, translation

UNKNOWN, STANDING, SITTING, WALKING = "unknown", "standing", "sitting", "walking"
LYING_FRONT, LYING_BACK = "lying_front", "lying_back"
STATES = (UNKNOWN, STANDING, SITTING, WALKING, LYING_FRONT, LYING_BACK)
WALK_STARTS_FROM = frozenset({STANDING, WALKING})


@dataclass(frozen=True)
class Keyframe:
    """Reach ``posture`` (joint name -> rad; joints not named hold) ``duration`` s after the
    previous keyframe."""

    duration: float
    posture: Mapping[str, float]


@dataclass(frozen=True)
class Motion:
    name: str
    keyframes: tuple[Keyframe, ...]
    starts_from: frozenset[str]
    ends_in: str
    moves_head: bool = False  # else the head stays free for the head requests
    stiffness: float = 1.0

    def __post_init__(self) -> None:
        for i, frame in enumerate(self.keyframes):
            if not frame.duration > 0:
                raise ValueError(f"{self.name} keyframe {i}: duration must be positive")
            for name, angle in frame.posture.items():
                lo, hi = nao.JOINT_LIMITS[name]
                if not lo <= angle <= hi:
                    raise ValueError(
                        f"{self.name} keyframe {i}: {name} = {angle:.4f} rad is outside "
                        f"[{lo}, {hi}]"
                    )

    @property
    def duration(self) -> float:
        return sum(k.duration for k in self.keyframes)


def ease(s: float) -> float:
    """Quintic 0 -> 1 with zero speed and acceleration at both ends."""
    s = 0.0 if s < 0.0 else 1.0 if s > 1.0 else s
    return s * s * s * (10.0 - 15.0 * s + 6.0 * s * s)


class KeyframePlayer:
    """Plays ``motion`` from ``start`` (the posture the body is in): ``sample(dt)`` advances
    ``dt`` s and returns the posture; ``done`` once the last keyframe is reached."""

    def __init__(self, motion: Motion, start: Mapping[str, float]) -> None:
        self.motion = motion
        self.time = 0.0
        self._postures = [dict(start)]
        for frame in motion.keyframes:
            self._postures.append({**self._postures[-1], **frame.posture})
        self._ends = np.cumsum([k.duration for k in motion.keyframes])

    @property
    def done(self) -> bool:
        return self.time >= self._ends[-1]

    def sample(self, dt: float) -> dict[str, float]:
        self.time += dt
        i = int(np.searchsorted(self._ends, self.time, side="right"))
        if i >= len(self._ends):
            return dict(self._postures[-1])
        begin = self._ends[i - 1] if i else 0.0
        k = ease((self.time - begin) / self.motion.keyframes[i].duration)
        a, b = self._postures[i], self._postures[i + 1]
        return {name: a[name] + k * (b[name] - a[name]) for name in b}


# --- postures ------------------------------------------------------------------------------

ARMS_DOWN = {
    "LShoulderPitch": 1.55, "LShoulderRoll": 0.12, "LElbowYaw": -1.2, "LElbowRoll": -0.45,
    "LWristYaw": 0.0, "LHand": 0.0,
    "RShoulderPitch": 1.55, "RShoulderRoll": -0.12, "RElbowYaw": 1.2, "RElbowRoll": 0.45,
    "RWristYaw": 0.0, "RHand": 0.0,
}  # fmt: skip
HEAD_AHEAD = {"HeadYaw": 0.0, "HeadPitch": 0.0}


def legs_posture(
    left: tuple[float, float, float], right: tuple[float, float, float]
) -> dict[str, float]:
    """The legs with flat soles at ``left``/``right`` (x, y, z) in the torso frame; a
    ``ValueError`` when the IK cannot reach them inside the limits."""
    la, ra, ok = inverse_legs(translation(*left), translation(*right))
    if not ok:
        raise ValueError(f"soles at {left} and {right} are out of the legs' reach")
    return joints.with_chain(joints.with_chain({}, "left_leg", la), "right_leg", ra)


def stand_posture(height: float = nao.WALK_COM_HEIGHT) -> dict[str, float]:
    """The walk's standing posture: soles under the hips, torso ``height`` m up."""
    y = nao.HIP_OFFSET_Y
    return {**legs_posture((0, y, -height), (0, -y, -height)), **ARMS_DOWN, **HEAD_AHEAD}


STAND = stand_posture()


def _legs(hip_pitch: float, knee: float, ankle: float, roll: float = 0.0) -> dict[str, float]:
    """Both legs mirrored: hip pitch, knee, ankle pitch, and hip roll outward (ankle roll
    levels it)."""
    return {
        "LHipYawPitch": 0.0, "LHipRoll": roll, "LHipPitch": hip_pitch, "LKneePitch": knee,
        "LAnklePitch": ankle, "LAnkleRoll": -roll,
        "RHipYawPitch": 0.0, "RHipRoll": -roll, "RHipPitch": hip_pitch, "RKneePitch": knee,
        "RAnklePitch": ankle, "RAnkleRoll": roll,
    }  # fmt: skip


def _arms(pitch: float, roll: float, elbow_yaw: float, elbow_roll: float) -> dict[str, float]:
    """Both arms mirrored (left values given)."""
    return {
        "LShoulderPitch": pitch, "LShoulderRoll": roll, "LElbowYaw": elbow_yaw,
        "LElbowRoll": elbow_roll,
        "RShoulderPitch": pitch, "RShoulderRoll": -roll, "RElbowYaw": -elbow_yaw,
        "RElbowRoll": -elbow_roll,
    }  # fmt: skip


SIT = {**_legs(-0.90, 2.11, -1.18), **_arms(0.9, 0.1, -1.0, -0.9), **HEAD_AHEAD}
CROUCH = {**_legs(-0.85, 2.0, -1.15), **ARMS_DOWN, **HEAD_AHEAD}


def _kick(side: str) -> tuple[Keyframe, ...]:
    """Kick with ``side``'s foot: shift over the other foot, lift, draw back, swing through,
    return. Soles in the torso frame."""
    s = 1.0 if side == "left" else -1.0
    y, h = nao.HIP_OFFSET_Y, nao.WALK_COM_HEIGHT - 0.01

    def pose(kick_x: float, lift: float) -> dict[str, float]:
        # The torso sits over the support foot: both soles move to the kicking side.
        kicking = (kick_x, s * 2 * y, -h + lift)
        support = (0.0, 0.0, -h)
        left, right = (kicking, support) if side == "left" else (support, kicking)
        arm = "RShoulderRoll" if side == "left" else "LShoulderRoll"
        return {**legs_posture(left, right), arm: -s * 0.5}  # the other arm out, to balance

    return (
        Keyframe(0.6, pose(0.0, 0.0)),
        Keyframe(0.4, pose(0.0, 0.04)),
        Keyframe(0.4, pose(-0.05, 0.04)),
        Keyframe(0.25, pose(0.09, 0.035)),
        Keyframe(0.4, pose(0.0, 0.04)),
        Keyframe(0.4, pose(0.0, 0.0)),
        Keyframe(0.6, STAND),
    )


_STAND_UP_BACK = (
    # Lying face up: arms alongside, then behind the torso to push it up.
    Keyframe(0.5, {**_arms(2.08, 0.3, 0.0, -0.05), **_legs(0.0, 0.0, 0.0), "HeadPitch": -0.5}),
    Keyframe(0.6, {**_arms(2.08, 0.05, -1.5, -1.0), **_legs(-1.0, 1.2, 0.2), "HeadPitch": 0.5}),
    Keyframe(0.7, {**_arms(2.08, -0.3, -1.5, -0.05), **_legs(-1.53, 0.8, 0.9)}),
    # Sitting with the hands behind: fold one leg under, then both into the crouch.
    Keyframe(0.8, {**_arms(1.8, -0.3, -1.0, -0.05), **_legs(-1.2, 2.1, -1.1, 0.35)}),
    Keyframe(0.8, {**_arms(0.8, 0.3, -1.0, -0.5), **_legs(-1.2, 2.11, -1.18, 0.1)}),
    Keyframe(0.8, CROUCH),
    Keyframe(0.8, STAND),
)

_STAND_UP_FRONT = (
    # Lying face down: arms forward under the shoulders, head up.
    Keyframe(0.5, {**_arms(-1.5, 0.2, 0.0, -0.05), **_legs(0.0, 0.0, 0.0), "HeadPitch": -0.6}),
    Keyframe(0.6, {**_arms(-0.5, 0.2, 0.0, -1.2), **_legs(-0.6, 1.2, 0.5), "HeadPitch": -0.3}),
    # Push up onto the hands and pull the knees under the hips.
    Keyframe(0.8, {**_arms(0.0, 0.2, 0.0, -0.05), **_legs(-1.53, 2.1, 0.9)}),
    Keyframe(0.8, {**_arms(0.6, 0.2, 0.0, -0.05), **_legs(-1.53, 2.1, -0.3)}),
    # Shift back onto the feet into the crouch, then rise.
    Keyframe(0.8, {**_arms(1.2, 0.2, -1.0, -0.3), **_legs(-1.2, 2.11, -1.18)}),
    Keyframe(0.8, CROUCH),
    Keyframe(0.8, STAND),
)

MOTIONS: dict[str, Motion] = {
    m.name: m
    for m in (
        Motion("stand", (Keyframe(1.5, STAND),), frozenset({UNKNOWN, SITTING, STANDING}),
               STANDING),
        Motion("sit", (Keyframe(1.5, CROUCH), Keyframe(0.8, SIT)),
               frozenset({UNKNOWN, STANDING}), SITTING),
        Motion("kick_left", _kick("left"), frozenset({STANDING}), STANDING),
        Motion("kick_right", _kick("right"), frozenset({STANDING}), STANDING),
        Motion("stand_up_front", _STAND_UP_FRONT, frozenset({LYING_FRONT}), STANDING, True),
        Motion("stand_up_back", _STAND_UP_BACK, frozenset({LYING_BACK}), STANDING, True),
    )
}  # fmt: skip


STAND_UP_MOTIONS = frozenset({"stand_up_front", "stand_up_back"})


def may_start(motion: str, state: str) -> bool:
    """Whether ``motion`` may start in ``state`` (the table above)."""
    try:
        return state in MOTIONS[motion].starts_from
    except KeyError:
        raise ValueError(f"unknown motion {motion!r}; known: {', '.join(MOTIONS)}") from None
