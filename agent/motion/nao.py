"""The Nao's body as numbers: link lengths (metres), joint limits (radians) and the chains'
joints in Aldebaran's order (DESIGN.md, H25 V5/V6 as published by the maker).

``RHipYawPitch`` is the same motor as ``LHipYawPitch``: it appears in the right leg's chain
(and in ``JOINT_LIMITS``) but not in LoLA's 25 joints.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

_MM = 0.001

NECK_OFFSET_Z = 126.5 * _MM
SHOULDER_OFFSET_Y = 98.0 * _MM
SHOULDER_OFFSET_Z = 100.0 * _MM
ELBOW_OFFSET_Y = 15.0 * _MM
UPPER_ARM_LENGTH = 105.0 * _MM
LOWER_ARM_LENGTH = 55.95 * _MM
HAND_OFFSET_X = 57.75 * _MM
HAND_OFFSET_Z = 12.31 * _MM
HIP_OFFSET_Y = 50.0 * _MM
HIP_OFFSET_Z = 85.0 * _MM
THIGH_LENGTH = 100.0 * _MM
TIBIA_LENGTH = 102.9 * _MM
FOOT_HEIGHT = 45.19 * _MM

#: Height of the torso origin above the soles with every leg joint at zero (legs straight).
STRAIGHT_LEG_TORSO_HEIGHT = HIP_OFFSET_Z + THIGH_LENGTH + TIBIA_LENGTH + FOOT_HEIGHT

#: The preview-control walk's CoM height (DESIGN.md, as Northern Bites configured it). The walk
#: takes the CoM at the torso origin, so this is also the torso's height above the ground.
WALK_COM_HEIGHT = 0.31

#: Joints of each chain, in Aldebaran's order (the order ``forward``/``inverse`` use).
CHAINS: dict[str, tuple[str, ...]] = {
    "head": ("HeadYaw", "HeadPitch"),
    "left_arm": ("LShoulderPitch", "LShoulderRoll", "LElbowYaw", "LElbowRoll", "LWristYaw"),
    "right_arm": ("RShoulderPitch", "RShoulderRoll", "RElbowYaw", "RElbowRoll", "RWristYaw"),
    "left_leg": (
        "LHipYawPitch", "LHipRoll", "LHipPitch", "LKneePitch", "LAnklePitch", "LAnkleRoll",
    ),
    "right_leg": (
        "RHipYawPitch", "RHipRoll", "RHipPitch", "RKneePitch", "RAnklePitch", "RAnkleRoll",
    ),
}  # fmt: skip

_BIG = 2.0857
#: (lower, upper) in radians; the hands open from 0 (closed) to 1 (open).
JOINT_LIMITS: dict[str, tuple[float, float]] = {
    "HeadYaw": (-_BIG, _BIG),
    "HeadPitch": (-0.6720, 0.5149),
    "LShoulderPitch": (-_BIG, _BIG),
    "LShoulderRoll": (-0.3142, 1.3265),
    "LElbowYaw": (-_BIG, _BIG),
    "LElbowRoll": (-1.5446, -0.0349),
    "LWristYaw": (-1.8238, 1.8238),
    "RShoulderPitch": (-_BIG, _BIG),
    "RShoulderRoll": (-1.3265, 0.3142),
    "RElbowYaw": (-_BIG, _BIG),
    "RElbowRoll": (0.0349, 1.5446),
    "RWristYaw": (-1.8238, 1.8238),
    "LHipYawPitch": (-1.1453, 0.7408),
    "LHipRoll": (-0.3795, 0.7905),
    "LHipPitch": (-1.5359, 0.4841),
    "LKneePitch": (-0.0923, 2.1125),
    "LAnklePitch": (-1.1895, 0.9227),
    "LAnkleRoll": (-0.3979, 0.7690),
    "RHipYawPitch": (-1.1453, 0.7408),
    "RHipRoll": (-0.7905, 0.3795),
    "RHipPitch": (-1.5359, 0.4841),
    "RKneePitch": (-0.1031, 2.1202),
    "RAnklePitch": (-1.1864, 0.9321),
    "RAnkleRoll": (-0.7690, 0.3979),
    "LHand": (0.0, 1.0),
    "RHand": (0.0, 1.0),
}


def chain_limits(chain: str) -> tuple[tuple[float, float], ...]:
    """The (lower, upper) limits of ``chain``'s joints, in the chain's order."""
    return tuple(JOINT_LIMITS[name] for name in chain_joints(chain))


def chain_joints(chain: str) -> tuple[str, ...]:
    """The joint names of ``chain``; an unknown chain is a ``ValueError`` naming the known."""
    try:
        return CHAINS[chain]
    except KeyError:
        raise ValueError(f"unknown chain {chain!r}; known: {', '.join(CHAINS)}") from None


def clamp_joint(name: str, angle: float) -> float:
    """``angle`` inside ``name``'s limits (a NaN becomes the middle of the range)."""
    lo, hi = JOINT_LIMITS[name]
    if math.isnan(angle):
        return 0.5 * (lo + hi)
    return lo if angle < lo else hi if angle > hi else angle


def within_limits(angles: Mapping[str, float], tolerance: float = 1e-9) -> bool:
    """True when every named angle lies inside its limits (plus ``tolerance``)."""
    for name, angle in angles.items():
        lo, hi = JOINT_LIMITS[name]
        if not lo - tolerance <= angle <= hi + tolerance:
            return False
    return True
