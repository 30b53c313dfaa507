"""What the raw sensors say about the body: fallen or not (accelerometer and gyroscope), and
which foot is on the ground (force-sensitive resistors).

The accelerometer reads the torso's specific force in the torso frame: upright and still it
is (0, 0, -g) (``agent.platform.base.Inertial``'s default); leaning forward makes x positive,
lying face down it is (+g, 0, 0), face up (-g, 0, 0).

>>> detector = FallDetector()
>>> detector.update(Inertial(accelerometer=(9.81, 0.0, 0.0)), 0.012).state
'falling'
>>> for _ in range(20):
...     status = detector.update(Inertial(accelerometer=(9.81, 0.0, 0.0)), 0.012)
>>> status.state, status.lying
('fallen', 'front')
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from agent.platform.base import Inertial

UPRIGHT, FALLING, FALLEN = "upright", "falling", "fallen"


@dataclass(frozen=True)
class FallParams:
    """Tilts (rad, from upright) and times (s). Falling: tilted past ``falling_tilt``, or past
    ``moving_tilt`` while the gyroscope turns faster than ``falling_rate`` rad/s. Fallen:
    tilted past ``fallen_tilt`` for ``hold_s``. Upright again under ``upright_tilt`` for
    ``hold_s``."""

    falling_tilt: float = 0.7
    moving_tilt: float = 0.4
    falling_rate: float = 1.5
    fallen_tilt: float = 1.0
    upright_tilt: float = 0.35
    hold_s: float = 0.15
    smoothing: float = 0.3  # low-pass weight of each new accelerometer reading


@dataclass(frozen=True)
class FallStatus:
    state: str  # UPRIGHT, FALLING or FALLEN
    tilt: float  # rad from upright
    lying: str | None  # "front" or "back" once fallen


def tilt_of(accelerometer: tuple[float, float, float]) -> float:
    """Angle (rad) between the measured gravity and the torso's -z axis; pi/2 in free fall
    (nothing to tell down from)."""
    ax, ay, az = accelerometer
    norm = math.sqrt(ax * ax + ay * ay + az * az)
    if norm < 1e-3:
        return math.pi / 2
    return math.acos(max(-1.0, min(1.0, -az / norm)))


class FallDetector:
    """Debounced fall detection on a low-passed accelerometer and the gyroscope."""

    def __init__(self, params: FallParams | None = None) -> None:
        self.params = params or FallParams()
        self.state = UPRIGHT
        self._acc: tuple[float, float, float] | None = None
        self._held = 0.0
        self._lying: str | None = None

    def update(self, inertial: Inertial, dt: float) -> FallStatus:
        p = self.params
        raw = inertial.accelerometer
        if self._acc is None:
            self._acc = tuple(raw)
        else:
            w = p.smoothing
            self._acc = tuple(a + w * (r - a) for a, r in zip(self._acc, raw, strict=True))
        tilt = tilt_of(self._acc)
        rate = math.hypot(inertial.gyroscope[0], inertial.gyroscope[1])
        tipping = tilt > p.falling_tilt or (tilt > p.moving_tilt and rate > p.falling_rate)
        if self.state == FALLEN:
            self._held = self._held + dt if tilt < p.upright_tilt else 0.0
            if self._held >= p.hold_s:
                self.state, self._held, self._lying = UPRIGHT, 0.0, None
        else:
            self._held = self._held + dt if tilt > p.fallen_tilt else 0.0
            if self._held >= p.hold_s:
                self.state, self._held = FALLEN, 0.0
                self._lying = "front" if self._acc[0] > 0 else "back"
            else:
                self.state = FALLING if tipping else UPRIGHT
        return FallStatus(self.state, tilt, self._lying)


@dataclass(frozen=True)
class ContactParams:
    """Force (N) under a foot above which it touches (``on_n``), below which it no longer
    does (``off_n``): the gap keeps the reading from flickering."""

    on_n: float = 8.0
    off_n: float = 4.0


class FootContact:
    """Which feet are on the ground, from each foot's total FSR force (N)."""

    def __init__(self, params: ContactParams | None = None) -> None:
        self.params = params or ContactParams()
        self.left = self.right = False

    def update(self, fsr: tuple[float, float]) -> tuple[bool, bool]:
        p = self.params
        self.left = fsr[0] > (p.off_n if self.left else p.on_n)
        self.right = fsr[1] > (p.off_n if self.right else p.on_n)
        return self.left, self.right

    @property
    def on_ground(self) -> bool:
        return self.left or self.right
