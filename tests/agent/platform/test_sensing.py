"""Fall detection from the accelerometer and gyroscope; foot contact from the FSRs."""

import math

import pytest

from agent.platform.base import Inertial
from agent.platform.sensing import FallDetector, FallParams, FootContact, tilt_of

G = 9.81


def lean(angle, rate=0.0):
    """The reading of a torso pitched forward by ``angle`` rad."""
    return Inertial(accelerometer=(G * math.sin(angle), 0.0, -G * math.cos(angle)),
                    gyroscope=(0.0, rate, 0.0))  # fmt: skip


def feed(detector, inertial, seconds, dt=0.012):
    status = None
    for _ in range(round(seconds / dt)):
        status = detector.update(inertial, dt)
    return status


@pytest.mark.parametrize("angle", [0.0, 0.3, 1.0, math.pi / 2, math.pi])
def test_tilt_is_the_angle_from_upright(angle):
    assert tilt_of(lean(angle).accelerometer) == pytest.approx(angle)


def test_upright_and_walking_wobble_is_not_a_fall():
    detector = FallDetector()
    assert feed(detector, lean(0.0), 1.0).state == "upright"
    assert feed(detector, lean(0.2, rate=1.0), 1.0).state == "upright"


def test_tipping_fast_is_falling_before_it_is_fallen():
    detector = FallDetector()
    feed(detector, lean(0.0), 0.5)
    assert feed(detector, lean(0.5, rate=3.0), 0.1).state == "falling"
    status = feed(detector, lean(1.4), 0.5)
    assert status.state == "fallen" and status.lying == "front"


def test_fallen_on_the_back_and_up_again():
    detector = FallDetector(FallParams(hold_s=0.1))
    status = feed(detector, lean(-math.pi / 2), 0.5)
    assert status.state == "fallen" and status.lying == "back"
    assert feed(detector, lean(0.1), 0.05).state == "fallen"  # not yet held long enough
    status = feed(detector, lean(0.1), 0.5)
    assert status.state == "upright" and status.lying is None


def test_a_single_spike_is_smoothed_away():
    detector = FallDetector()
    feed(detector, lean(0.0), 0.5)
    detector.update(lean(math.pi / 2), 0.012)
    assert feed(detector, lean(0.0), 0.5).state == "upright"


def test_foot_contact_has_hysteresis():
    contact = FootContact()
    assert contact.update((30.0, 2.0)) == (True, False)
    assert contact.update((5.0, 6.0)) == (True, False)  # 5 N keeps a touching foot down
    assert contact.update((3.0, 9.0)) == (False, True)
    assert contact.on_ground
    assert contact.update((0.0, 0.0)) == (False, False) and not contact.on_ground
