"""The teammate model against hand-computed values away from the origin and the axes (where
a swapped sign or operator shows), the fields a prediction carries over from its message,
and the messages of its limits."""

from __future__ import annotations

import math

import pytest

from coordination.chase_time import RobotConfig
from coordination.messages import TeamMessage
from coordination.teammates import (
    PredictionParams,
    is_alive,
    predict,
    predicted_pose,
    reported_ball,
)


def msg(pose=(1.0, 2.0, 0.3), target=(4.0, 6.0), speed=0.5, ball=(2.0, 1.0)):
    return TeamMessage(7, 0, pose, ball, 0.0, True, 4.0, 4.5, "SUPPORTER", True, False,
                       sequence=9, target_field=target, walk_speed_mps=speed, lined_up=True,
                       slot=2)  # fmt: skip


def test_walking_toward_the_target_away_from_the_origin():
    # From (1, 2) to (4, 6): 5 m along (0.6, 0.8); 4 s at 0.5 m/s is 2 m of it.
    assert predicted_pose(msg(), 4.0) == pytest.approx((1.0 + 1.2, 2.0 + 1.6, 0.3), abs=1e-12)
    # Past the target it stands there.
    assert predicted_pose(msg(), 30.0) == pytest.approx((4.0, 6.0, 0.3), abs=1e-12)


def test_the_reported_ball_turned_by_the_heading():
    # Heading 30 degrees: robot-frame (2, 1) is (2 cos - 1 sin, 2 sin + 1 cos) in the field.
    c, s = math.sqrt(3.0) / 2.0, 0.5
    got = reported_ball(msg(pose=(1.0, 2.0, math.pi / 6)))
    assert got == pytest.approx((1.0 + 2.0 * c - s, 2.0 + 2.0 * s + c), abs=1e-12)


def test_a_prediction_carries_what_the_message_said():
    p = predict(msg(), heard_at=10.0, now=14.0, ball=(0.0, 0.0), opponent_goal=(4.5, 0.0),
                robot=RobotConfig())  # fmt: skip
    assert (p.player_number, p.calling, p.role, p.lined_up, p.slot) == (7, True, "SUPPORTER",
                                                                        True, 2)  # fmt: skip
    assert p.age_s == 4.0
    # sigma0 + growth * age with the defaults: 0.1 + 0.5 * 4 s and 0.05 + 0.15 * 4 s.
    assert p.chase_sigma_s == pytest.approx(2.1) and p.position_sigma_m == pytest.approx(0.65)


def test_the_dead_period_may_be_zero_but_not_negative():
    assert is_alive(3, heard_at=10.0, now=10.0, active={3}, dead_after_s=0.0)
    assert not is_alive(3, heard_at=10.0, now=10.25, active={3}, dead_after_s=0.0)
    assert is_alive(3, heard_at=10.0, now=10.25, active={3}, dead_after_s=0.5)
    with pytest.raises(ValueError, match=r"^dead_after_s must be >= 0, got -1.0$"):
        is_alive(3, 10.0, 10.0, {3}, -1.0)


def test_a_negative_age_is_refused():
    with pytest.raises(ValueError, match=r"^age_s must be >= 0, got -1.0$"):
        predicted_pose(msg(), -1.0)


@pytest.mark.parametrize(
    "name",
    ["chase_sigma0_s", "chase_sigma_growth", "position_sigma0_m", "position_sigma_growth_mps"],
)
def test_every_prediction_parameter_is_checked(name):
    with pytest.raises(ValueError, match=rf"^{name} must be finite and >= 0, got -0.5$"):
        PredictionParams(**{name: -0.5})
