"""Goalbox, Finder, Kickoff Play and the breakdown fail-safe (seed 4.2.2, 4.2.6)."""

from __future__ import annotations

import itertools
import math

import pytest

from coordination.situational import (
    BACKUP_PLAYER_NUMBERS,
    FAIL_SAFES,
    KickoffHold,
    backup_position,
    backup_should_chase,
    ball_lost,
    comm_breakdown,
    fail_safe_should_chase,
    field_player_may_chase,
    goalie_should_chase,
    update_kickoff_hold,
    zone_owner,
    zone_should_chase,
)
from playbook.field import NAO2008, SPL

# SPL own goal box: x in [-4.5, -3.9], y in [-1.1, 1.1]. Its front edge is x = -3.9.
GOALBOX = [
    # (seed sentence, ball, field player claims CHASER, goalie chases, field player may chase)
    ("deep inside the box: the goalie's ball", (-4.2, 0.0), True, True, False),
    ("4 cm outside: within the box extended five centimeters", (-3.86, 0.0), True, True, True),
    ("6 cm outside: not the goalie's while a field player chases", (-3.84, 0.0), True, False, True),
    (
        "2 cm inside: the effective ten centimeter buffer, both may go",
        (-3.92, 0.0),
        True,
        True,
        True,
    ),
    ("6 cm inside: more than five centimeters into the box", (-3.96, 0.0), True, True, False),
    ("6 cm inside across the side edge", (-4.2, 1.04), True, True, False),
    ("4 cm outside the side edge", (-4.2, 1.14), True, True, True),
    (
        "relatively near his goalbox and no other players are claiming to be chaser",
        (-3.6, 0.3),
        False,
        True,
        True,
    ),
    ("near the box, but a field player claims CHASER", (-3.6, 0.3), True, False, True),
    ("far from the box, nobody chasing: still not the goalie's", (-2.0, 0.0), False, False, True),
]


@pytest.mark.parametrize(
    ("ball", "claims", "goalie", "field_player"),
    [r[1:] for r in GOALBOX],
    ids=[r[0] for r in GOALBOX],
)
def test_goalbox(ball, claims, goalie, field_player):
    assert goalie_should_chase(ball, SPL, field_player_claims_chaser=claims) is goalie
    assert field_player_may_chase(ball, SPL) is field_player


def test_goalbox_uses_the_field_geometry():
    # The 2008 box is 0.6 deep and 3.0 wide: x in [-3.0, -2.4], |y| <= 1.5.
    assert goalie_should_chase((-2.37, 1.4), NAO2008, field_player_claims_chaser=True)
    assert not field_player_may_chase((-2.5, 1.4), NAO2008)
    assert field_player_may_chase((-2.5, 1.47), NAO2008)


def test_goalbox_bad_inputs():
    with pytest.raises(ValueError):
        goalie_should_chase((math.nan, 0.0), SPL, field_player_claims_chaser=False)
    with pytest.raises(ValueError):
        goalie_should_chase((0.0, 0.0), SPL, field_player_claims_chaser=False, near_margin=-1)


@pytest.mark.parametrize(
    ("own", "reported", "lost"),
    [
        (4.9, 100.0, False),  # "within the past five seconds": still seen
        (100.0, 4.9, False),  # "or reports of seen balls from other teammates"
        (5.0, 6.0, True),
        (math.inf, math.inf, True),  # never seen at all
        (0.0, math.inf, False),
    ],
)
def test_finder_ball_lost(own, reported, lost):
    assert ball_lost(own, reported) is lost


def test_ball_lost_threshold_and_bad_inputs():
    assert ball_lost(2.0, 3.0, threshold=2.0)
    with pytest.raises(ValueError):
        ball_lost(-1.0, 0.0)
    with pytest.raises(ValueError):
        ball_lost(math.nan, 0.0)


def test_kickoff_hold_times_out():
    # "all robots will maintain their roles for a specified amount of time"
    hold = KickoffHold(start_s=10.0, hold_time_s=5.0)
    hold = update_kickoff_hold(hold, 14.9, unexpected_event=False)
    assert hold.holding
    hold = update_kickoff_hold(hold, 15.0, unexpected_event=False)
    assert (hold.holding, hold.ended_by) == (False, "time")


def test_kickoff_hold_drops_early_on_an_unexpected_event_and_stays_dropped():
    # "or at any point, when something unexpected occurs (i.e. the ball goes out of bounds, a
    # player is penalized, etc.)"
    hold = update_kickoff_hold(KickoffHold(0.0, 5.0), 1.0, unexpected_event=True)
    assert (hold.holding, hold.ended_by) == (False, "event")
    assert update_kickoff_hold(hold, 2.0, unexpected_event=False) == hold


def test_kickoff_hold_validation():
    with pytest.raises(ValueError):
        KickoffHold(0.0, -1.0)
    with pytest.raises(ValueError):
        KickoffHold(0.0, 1.0, holding=False)


@pytest.mark.parametrize(
    ("silent", "timeout", "broken"),
    [(4.9, 5.0, False), (5.0, 5.0, True), (math.inf, 5.0, True), (0.0, 0.5, False)],
)
def test_comm_breakdown(silent, timeout, broken):
    assert comm_breakdown(silent, timeout) is broken


@pytest.mark.parametrize("field", [SPL, NAO2008], ids=lambda f: f.name)
def test_backup_positions_are_unique_defensive_and_apart(field):
    # "the player number would be used to dictate a unique central position for the backup
    # role", "The robot would play a defensive position"
    assert BACKUP_PLAYER_NUMBERS == tuple(range(1, 8))
    positions = {n: backup_position(n, field) for n in BACKUP_PLAYER_NUMBERS}
    for a, b in itertools.combinations(positions.values(), 2):
        assert math.dist(a, b) >= 0.5
    box = field.region("own_goal_box")
    for number, (x, y) in positions.items():
        assert field.region("own_half").contains(x, y, margin=-0.1)
        if number != 1:  # field players keep out of the goal box (illegal defender)
            assert not box.contains(x, y, margin=0.05)
    if field is SPL:
        area = field.region("own_penalty_area")
        assert not any(area.contains(x, y) for n, (x, y) in positions.items() if n != 1)


def test_backup_position_unknown_number():
    with pytest.raises(ValueError):
        backup_position(8, SPL)


@pytest.mark.parametrize(
    ("ball", "chase"),
    [
        # "still chase and attempt to clear balls which came into the back third of the
        # field": on the SPL field the back third is x <= -1.5.
        ((-2.0, 2.0), True),
        ((-1.6, 0.0), True),
        ((-1.4, 0.0), False),
        ((3.0, 0.0), False),
        ((-4.2, 0.0), False),  # deep in the goal box: the goalbox rule still keeps it out
    ],
)
def test_backup_should_chase(ball, chase):
    assert backup_should_chase(ball, SPL) is chase


# Zone fail-safe (issue #10). SPL backup positions: 2 (-2.475, 0), 3 (-2.475, 1.35),
# 4 (-2.475, -1.35), 5 (-1.575, 0.66), 6 (-1.575, -0.66), 7 (-0.675, 0).
@pytest.mark.parametrize(
    ("ball", "players", "owner"),
    [
        ((-2.5, 0.1), [2, 3, 4], 2),
        ((-2.5, 1.0), [2, 3, 4], 3),
        ((3.0, -2.0), [2, 3, 4], 4),  # the far end belongs to someone too
        ((3.0, 0.0), [2, 3, 4, 5, 6, 7], 7),
        ((-2.475, 0.675), [2, 3], 2),  # equidistant: the lower number
    ],
)
def test_zone_owner(ball, players, owner):
    assert zone_owner(ball, players, SPL) == owner


@pytest.mark.parametrize(
    ("why", "number", "ball", "chasing", "chases"),
    [
        ("its zone", 3, (-2.5, 1.0), False, True),
        ("not its zone", 2, (-2.5, 1.0), False, False),
        # 2: |(-2.5, 0.8) - (-2.475, 0)| = 0.80; 3: 0.55. Within a 0.3 m keep margin.
        ("keeps a ball just over its edge", 2, (-2.5, 0.8), True, True),
        ("lets go further over", 2, (-2.5, 1.0), True, False),
        ("never deep in its goal box", 2, (-4.3, 0.0), False, False),
    ],
)
def test_zone_should_chase(why, number, ball, chasing, chases):
    got = zone_should_chase(number, ball, [2, 3, 4], SPL, chasing=chasing, keep_margin_m=0.3)
    assert got is chases, why


def test_zones_keep_no_margin_by_default():
    """By default a chasing robot lets go at its zone's edge (ZONE_KEEP_MARGIN_M = 0)."""
    assert not zone_should_chase(2, (-2.5, 0.8), [2, 3, 4], SPL, chasing=True)
    assert zone_should_chase(3, (-2.5, 0.8), [2, 3, 4], SPL, chasing=False)


def test_with_zones_exactly_one_field_player_owns_every_ball():
    for x in [-4.0 + 0.5 * i for i in range(17)]:
        for y in [-2.5 + 0.5 * j for j in range(11)]:
            owners = [
                n
                for n in (2, 3, 4, 5)
                if zone_should_chase(n, (x, y), [2, 3, 4, 5], SPL, chasing=False)  # fmt: skip
            ]
            assert len(owners) == (1 if field_player_may_chase((x, y), SPL) else 0)


def test_fail_safe_by_name():
    back_third_ball = (-3.0, 1.0)
    assert fail_safe_should_chase("seed", 2, back_third_ball, [2, 3], SPL, chasing=False)
    assert not fail_safe_should_chase("zones", 2, back_third_ball, [2, 3], SPL, chasing=False)
    assert not fail_safe_should_chase("seed", 2, (3.0, 0.0), [2, 3], SPL, chasing=False)
    assert fail_safe_should_chase("zones", 2, (3.0, 0.0), [2, 3], SPL, chasing=False)
    # With a goalie on the field a zone leaves it the ball near the goal box (within 0.5 m
    # of the box, x from -4.5 to -3.9 on the SPL field; -3.3 is outside that).
    near_box = (-3.6, 0.0)
    assert fail_safe_should_chase("zones", 2, near_box, [2, 3], SPL, chasing=True)
    assert not fail_safe_should_chase("zones", 2, near_box, [2, 3], SPL, chasing=True, goalie=True)
    assert fail_safe_should_chase("zones", 2, (-3.3, 0.0), [2, 3], SPL, chasing=True, goalie=True)
    assert fail_safe_should_chase("seed", 2, near_box, [2, 3], SPL, chasing=False, goalie=True)
    assert set(FAIL_SAFES) == {"seed", "zones"}
    with pytest.raises(ValueError, match="seed, zones"):
        fail_safe_should_chase("hope", 2, (0.0, 0.0), [2], SPL, chasing=False)
