"""The situational rules' limits and messages, and the kick-off push out of the centre circle,
worked out by hand."""

from __future__ import annotations

import math

import pytest

from coordination.situational import (
    KickoffHold,
    backup_position,
    ball_lost,
    comm_breakdown,
    fail_safe_should_chase,
    goalie_should_chase,
    outside_circle,
    zone_owner,
    zone_should_chase,
)
from playbook.field import SPL


@pytest.mark.parametrize(
    ("x", "y", "want"),
    [
        (1.0, 0.0, (1.0, 0.0)),  # outside the 0.75 m circle: stays
        (0.0, -0.75, (0.0, -0.75)),  # on it: stays
        (0.3, 0.4, (0.45, 0.6)),  # 0.5 m out along (0.6, 0.8): to 0.75 m along it
        (-0.3, -0.4, (-0.45, -0.6)),
        (0.0, 0.0, (-0.75, 0.0)),  # the centre itself: toward the own half
        (1e-9, 0.0, (0.75, 0.0)),  # 1 nm off the centre still has a direction
    ],
)
def test_outside_circle(x, y, want):
    assert outside_circle(x, y, 0.75) == pytest.approx(want)


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: goalie_should_chase((math.nan, 0.0), SPL, field_player_claims_chaser=False),
         r"ball position must be finite, got \(nan, 0.0\)"),
        (lambda: goalie_should_chase((0.0, 0.0), SPL, field_player_claims_chaser=False,
                                     near_margin=-1.0), "near_margin must be >= 0, got -1.0"),
        (lambda: backup_position(9, SPL),
         r"no backup position for player 9; known: \(1, 2, 3, 4, 5, 6, 7\)"),
        (lambda: ball_lost(-1.0, 0.0), "seconds_since_own_seen must be >= 0, got -1.0"),
        (lambda: ball_lost(0.0, -1.0), "seconds_since_reported_seen must be >= 0, got -1.0"),
        (lambda: ball_lost(0.0, 0.0, -1.0), "threshold must be >= 0, got -1.0"),
        (lambda: comm_breakdown(-1.0), "times must be >= 0, got -1.0, 5.0"),
        (lambda: comm_breakdown(1.0, -1.0), "times must be >= 0, got 1.0, -1.0"),
        (lambda: KickoffHold(0.0, math.inf), "bad kickoff hold times: 0.0, inf"),
        (lambda: KickoffHold(0.0, 1.0, True, "time"), "inconsistent kickoff hold: True, 'time'"),
    ],
)  # fmt: skip
def test_limits_say_what_is_wrong(call, message):
    with pytest.raises(ValueError, match=f"^{message}$"):
        call()


def test_zero_is_a_valid_time_and_margin():
    assert comm_breakdown(0.0, 0.0) is True  # a zero timeout: broken down at once
    assert KickoffHold(0.0, 0.0).holding and KickoffHold(0.0, 0.5).holding
    # own box x in [-4.5, -3.9]; 0.3 m in front of it: more than the 5 cm margin, so with a
    # zero "near" margin the goalie leaves it even when no field player claims CHASER
    ball = (-3.6, 0.0)
    assert (
        goalie_should_chase(ball, SPL, field_player_claims_chaser=False, near_margin=0.0) is False
    )
    assert goalie_should_chase(ball, SPL, field_player_claims_chaser=False, near_margin=0.5) is True


def test_zone_keep_margin_edges():
    # Ball 0.5 m from player 2's backup position, farther from 3's: 2 owns it; 3, chasing,
    # keeps it exactly when its distance is 2's plus the margin.
    ball = (backup_position(2, SPL)[0], 0.5)
    gap = math.dist(ball, backup_position(3, SPL)) - 0.5
    assert zone_should_chase(3, ball, [2, 3], SPL, chasing=True, keep_margin_m=gap)
    assert not zone_should_chase(3, ball, [2, 3], SPL, chasing=True, keep_margin_m=gap - 1e-9)
    assert not zone_should_chase(3, ball, [2, 3], SPL, chasing=False, keep_margin_m=gap)
    # No margin at all is allowed: only the zone's owner chases.
    assert not zone_should_chase(3, ball, [2, 3], SPL, chasing=True, keep_margin_m=0.0)
    with pytest.raises(ValueError, match=r"^keep_margin_m must be >= 0, got -0.1$"):
        zone_should_chase(3, ball, [2, 3], SPL, chasing=True, keep_margin_m=-0.1)


def test_the_zone_fail_safe_hands_on_whether_the_robot_chases():
    # Players 3 and 4 stand mirrored in y, so the centre spot is exactly as far from both: 3
    # owns it (the lower number), and 4 keeps it only when it is already chasing it.
    assert fail_safe_should_chase("zones", 4, (0.0, 0.0), [3, 4], SPL, chasing=True)
    assert not fail_safe_should_chase("zones", 4, (0.0, 0.0), [3, 4], SPL, chasing=False)
    assert fail_safe_should_chase("zones", 3, (0.0, 0.0), [3, 4], SPL, chasing=False)


def test_a_zone_needs_a_player():
    with pytest.raises(ValueError, match=r"^zone_owner needs at least one player$"):
        zone_owner((0.0, 0.0), [], SPL)
