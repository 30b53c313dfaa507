"""Baseline CHASER deciders behind the seed's interface."""

from __future__ import annotations

import math

import pytest

from coordination.deciders import DECIDERS, get_decider, make_stay_bonus, nearest_chases
from coordination.roles import DEFAULT_CHASER_THRESHOLDS, Candidate, decide_chaser


def c(number, chase_time, calling=False, ball_distance=math.inf):
    return Candidate(number, chase_time, calling, ball_distance)


def test_registry_names():
    assert set(DECIDERS) == {"seed", "nearest", "stay_bonus"}
    assert get_decider("seed") is decide_chaser


def test_unknown_decider_names_the_known_ones():
    with pytest.raises(KeyError, match="seed, nearest, stay_bonus"):
        get_decider("telepathy")


@pytest.mark.parametrize("name", ["seed", "nearest", "stay_bonus"])
def test_same_call_signature(name):
    decide = get_decider(name)
    me, mates = c(2, 1.0, ball_distance=0.5), [c(3, 4.0, ball_distance=2.0)]
    assert decide(me, mates, was_chasing=False, thresholds=DEFAULT_CHASER_THRESHOLDS) is True


@pytest.mark.parametrize(
    ("me", "mates", "was_chasing", "expected"),
    [
        (c(2, 9.0, ball_distance=1.0), [c(3, 1.0, ball_distance=1.2)], False, True),  # distance
        (c(2, 1.0, ball_distance=1.2), [c(3, 9.0, True, 1.0)], True, False),  # no hysteresis
        (c(2, 1.0, ball_distance=1.0), [c(3, 1.0, ball_distance=1.0)], False, False),  # tie: 3
        (c(3, 1.0, ball_distance=1.0), [c(2, 1.0, ball_distance=1.0)], False, True),
        (c(2, 1.0), [], True, False),  # distance unknown: nobody can tell who is nearest
    ],
)
def test_nearest(me, mates, was_chasing, expected):
    assert nearest_chases(me, mates, was_chasing=was_chasing) is expected


@pytest.mark.parametrize(
    ("me", "mates", "was_chasing", "expected"),
    [
        (c(2, 3.5), [c(3, 3.0)], True, True),  # 3.5 - 1 beats 3.0
        (c(2, 3.5), [c(3, 3.0)], False, False),
        (c(2, 4.5), [c(3, 3.0)], True, False),  # 3.5 loses to 3.0
        (c(2, 3.0), [c(3, 3.5, calling=True)], False, False),  # the mate's bonus: 2.5 < 3.0
        (c(2, 3.0), [c(3, 4.0, calling=True)], False, False),  # tie at 3.0 goes to number 3
        (c(2, 2.9), [c(3, 4.0, calling=True)], False, True),  # beats the bonused chaser
        (c(3, 3.0), [c(2, 4.0, calling=True)], False, True),  # the same tie, seen by 3
    ],
)
def test_stay_bonus(me, mates, was_chasing, expected):
    decide = get_decider("stay_bonus")
    assert decide(me, mates, was_chasing=was_chasing, thresholds=DEFAULT_CHASER_THRESHOLDS) is (
        expected
    )


def test_stay_bonus_is_a_parameter():
    no_bonus = make_stay_bonus(0.0)
    assert no_bonus(c(2, 3.5), [c(3, 3.0)], was_chasing=True) is False
    with pytest.raises(ValueError):
        make_stay_bonus(-1.0)
