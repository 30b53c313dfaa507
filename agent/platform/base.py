"""The one platform interface: sensors in; motion requests (or joint commands), LEDs and
sounds out.

Every body the agent runs on implements ``Platform``. The agent's frame is paced by the body:
``sense()`` blocks until the body's next cycle (12 ms on LoLA; one decision frame in the
simulator) and returns what it measured; ``act()`` hands back this cycle's commands.

Two levels of command meet here, because bodies differ in what they do themselves:

- a ``MotionRequest`` (stand, sit, walk at a velocity, walk to a pose, kick, stand up), which
  the simulator's body carries out with its walk model, and which on a real Nao the agent's own
  motion engine (``agent.motion``) turns into joint angles;
- a ``JointCommand`` (25 positions and stiffnesses in LoLA's joint order), which only a body
  with joints accepts (``Platform.accepts_joints``).

Units: metres, seconds, radians; robot frame +x forward, +y left (DESIGN.md).
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass, field
from typing import Protocol, runtime_checkable

Velocity = tuple[float, float, float]  # (vx m/s, vy m/s, omega rad/s), robot frame
Pose2D = tuple[float, float, float]  # (x m, y m, heading rad)

#: LoLA's joint order (DESIGN.md). RHipYawPitch is the same motor as LHipYawPitch.
LOLA_JOINTS: tuple[str, ...] = (
    "HeadYaw", "HeadPitch",
    "LShoulderPitch", "LShoulderRoll", "LElbowYaw", "LElbowRoll", "LWristYaw",
    "LHipYawPitch", "LHipRoll", "LHipPitch", "LKneePitch", "LAnklePitch", "LAnkleRoll",
    "RHipRoll", "RHipPitch", "RKneePitch", "RAnklePitch", "RAnkleRoll",
    "RShoulderPitch", "RShoulderRoll", "RElbowYaw", "RElbowRoll", "RWristYaw",
    "LHand", "RHand",
)  # fmt: skip
JOINT_COUNT = len(LOLA_JOINTS)


class MotionKind(enum.Enum):
    SIT = "sit"
    STAND = "stand"
    WALK = "walk"  # at ``velocity``
    WALK_TO = "walk_to"  # to ``target``, robot frame
    KICK = "kick"  # with ``foot``
    STAND_UP = "stand_up"  # from lying on front or back, whichever the body senses


@dataclass(frozen=True)
class MotionRequest:
    """What the body should do with its legs this cycle."""

    kind: MotionKind = MotionKind.STAND
    velocity: Velocity = (0.0, 0.0, 0.0)
    target: Pose2D | None = None
    foot: str = "right"  # "left" or "right", for KICK

    def __post_init__(self) -> None:
        if self.foot not in ("left", "right"):
            raise ValueError(f"foot must be 'left' or 'right', not {self.foot!r}")
        if self.kind is MotionKind.WALK_TO and self.target is None:
            raise ValueError("WALK_TO needs a target")
        if not all(math.isfinite(v) for v in self.velocity):
            raise ValueError("velocity must be finite")


@dataclass(frozen=True)
class HeadRequest:
    """Where the head should look: joint angles (rad), reached at up to ``speed`` rad/s."""

    yaw: float = 0.0
    pitch: float = 0.0
    speed: float = 2.0


@dataclass(frozen=True)
class JointCommand:
    """Positions (rad) and stiffnesses (0..1) of all 25 joints, LoLA's order."""

    positions: tuple[float, ...]
    stiffness: tuple[float, ...]

    def __post_init__(self) -> None:
        if len(self.positions) != JOINT_COUNT or len(self.stiffness) != JOINT_COUNT:
            raise ValueError(f"a JointCommand holds {JOINT_COUNT} positions and stiffnesses")


@dataclass(frozen=True)
class Leds:
    """LED colours as (r, g, b) in 0..1; ``None`` leaves a group as it is."""

    chest: tuple[float, float, float] | None = None
    left_eye: tuple[float, float, float] | None = None
    right_eye: tuple[float, float, float] | None = None
    left_foot: tuple[float, float, float] | None = None
    right_foot: tuple[float, float, float] | None = None


@dataclass(frozen=True)
class Inertial:
    """The torso's inertial unit: accelerometer (m/s^2), gyroscope (rad/s), angles (rad)."""

    accelerometer: tuple[float, float, float] = (0.0, 0.0, -9.81)
    gyroscope: tuple[float, float, float] = (0.0, 0.0, 0.0)
    angles: tuple[float, float] = (0.0, 0.0)  # torso roll, pitch


@dataclass(frozen=True)
class SensorFrame:
    """One cycle's measurements. Fields a body does not have keep their defaults.

    ``joints``: measured positions in LoLA's order (empty where the body has no joints).
    ``fsr``: total force (N) under the left and the right foot.
    ``odometry``: the body's own motion since the previous frame, robot frame.
    ``percept``: what a body that perceives for the agent saw this cycle (the simulator's
    perception model until agent vision runs); ``None`` on a real robot.
    """

    time_s: float
    joints: tuple[float, ...] = ()
    inertial: Inertial = field(default_factory=Inertial)
    fsr: tuple[float, float] = (0.0, 0.0)
    battery: float = 1.0
    odometry: Pose2D = (0.0, 0.0, 0.0)
    fallen: bool = False
    percept: object | None = None


@runtime_checkable
class Platform(Protocol):
    """A body: ``sense()`` waits for and returns the next cycle's measurements; ``act()``
    sends this cycle's commands; ``close()`` ends the connection (idempotent)."""

    cycle_s: float
    accepts_joints: bool

    def sense(self) -> SensorFrame: ...

    def act(
        self,
        motion: MotionRequest | JointCommand,
        head: HeadRequest | None = None,
        leds: Leds | None = None,
        sounds: tuple[str, ...] = (),
    ) -> None: ...

    def close(self) -> None: ...
