"""The stay-bonus baseline built afresh (``make_stay_bonus``), not the instance in the registry,
with times worked out by hand: "every robot currently chasing has its chase time lowered by a
bonus (1 s), then the least time chases"."""

from __future__ import annotations

import math

import pytest

from coordination.deciders import make_stay_bonus
from coordination.roles import Candidate


def c(number, chase_time, calling=False):
    return Candidate(number, chase_time, calling)


@pytest.mark.parametrize(
    ("me", "mates", "was_chasing", "expected"),
    [
        (c(2, 3.5), [c(3, 3.0)], True, True),  # my 3.5 - 1 = 2.5 beats 3.0
        (c(2, 3.5), [c(3, 3.0)], False, False),  # 3.5 loses to 3.0 without the bonus
        (c(2, 3.0), [c(3, 3.5, calling=True)], False, False),  # the mate's 2.5 beats my 3.0
        (c(2, 3.0), [c(3, 3.5)], False, True),  # no bonus for a mate not calling
        (c(2, 4.25), [c(3, 3.0)], True, False),  # 3.25 still loses: the bonus is 1 s, not more
        (c(2, 2.0), [c(3, 2.5, calling=True)], True, True),  # both bonused: 1.0 < 1.5
    ],
)
def test_stay_bonus_of_one_second(me, mates, was_chasing, expected):
    decide = make_stay_bonus()
    assert decide(me, mates, was_chasing=was_chasing) is expected
    assert make_stay_bonus(1.0)(me, mates, was_chasing=was_chasing) is expected


def test_stay_bonus_must_be_finite():
    with pytest.raises(ValueError, match=r"bonus_s must be finite and >= 0, got inf"):
        make_stay_bonus(math.inf)
    with pytest.raises(ValueError, match=r"bonus_s must be finite and >= 0, got -0\.5"):
        make_stay_bonus(-0.5)
