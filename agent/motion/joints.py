"""Joint angles by name, and the mapping to and from LoLA's 25-joint order.

Inside the motion code a posture is a ``dict`` of joint name -> angle (rad) over Aldebaran's
names (``agent.motion.nao``). LoLA's arrays (``agent.platform.base.LOLA_JOINTS``) have no
``RHipYawPitch``: it is the same motor as ``LHipYawPitch``, so going to LoLA it is dropped (the
left value is the motor's) and coming back it is copied from the left.

>>> values = to_lola({"HeadYaw": 0.5, "LHipYawPitch": -0.2})
>>> values[0], values[7], len(values)
(0.5, -0.2, 25)
>>> from_lola(values)["RHipYawPitch"]
-0.2
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from agent.motion import nao
from agent.platform.base import JOINT_COUNT, LOLA_JOINTS

LOLA_INDEX: dict[str, int] = {name: i for i, name in enumerate(LOLA_JOINTS)}
#: Every joint name the motion code uses: LoLA's 25 and the twin hip motor.
NAMES: tuple[str, ...] = (*LOLA_JOINTS, "RHipYawPitch")
_TWIN = {"RHipYawPitch": "LHipYawPitch"}

Posture = dict[str, float]


def to_lola(angles: Mapping[str, float], default: float = 0.0) -> tuple[float, ...]:
    """The 25 values of ``angles`` in LoLA's order; joints not named get ``default``. An
    unknown name is a ``ValueError``."""
    out = [default] * JOINT_COUNT
    for name, value in angles.items():
        if name in _TWIN:
            continue
        index = LOLA_INDEX.get(name)
        if index is None:
            raise ValueError(f"unknown joint {name!r}")
        out[index] = float(value)
    return tuple(out)


def from_lola(values: Sequence[float]) -> Posture:
    """LoLA's 25 values as a posture by name (with ``RHipYawPitch`` = ``LHipYawPitch``)."""
    if len(values) != JOINT_COUNT:
        raise ValueError(f"LoLA joint arrays hold {JOINT_COUNT} values, got {len(values)}")
    posture = {name: float(v) for name, v in zip(LOLA_JOINTS, values, strict=True)}
    for twin, motor in _TWIN.items():
        posture[twin] = posture[motor]
    return posture


def clamp(posture: Mapping[str, float]) -> Posture:
    """Every angle inside its joint's limits."""
    return {name: nao.clamp_joint(name, angle) for name, angle in posture.items()}


def with_chain(posture: Mapping[str, float], chain: str, angles: Sequence[float]) -> Posture:
    """``posture`` with ``chain``'s joints set to ``angles`` (the chain's order)."""
    out = dict(posture)
    out.update(zip(nao.chain_joints(chain), (float(a) for a in angles), strict=True))
    return out


def chain_angles(posture: Mapping[str, float], chain: str) -> tuple[float, ...]:
    """``chain``'s angles out of ``posture`` (the chain's order)."""
    return tuple(posture[name] for name in nao.chain_joints(chain))
