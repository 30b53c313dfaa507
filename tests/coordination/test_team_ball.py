"""The team ball fused from sightings."""

from __future__ import annotations

import math

import pytest

from coordination.team_ball import Sighting, TeamBallParams, fuse, sighting_sigma

P = TeamBallParams(sigma0_m=0.1, sigma_per_m=0.0, roll_mps=0.1, gate_m=0.5, max_age_s=5.0)


def s(n, x, y=0.0, age=0.0, dist=1.0):
    return Sighting(n, (x, y), age, dist)


def test_sigma_grows_with_distance_and_age():
    p = TeamBallParams(sigma0_m=0.05, sigma_per_m=0.05, roll_mps=0.3)
    assert sighting_sigma(s(2, 0.0, dist=2.0, age=1.0), p) == pytest.approx(0.05 + 0.1 + 0.3)


# sigma = 0.1 + 0.1 * age with P; weights 1 / sigma^2.
@pytest.mark.parametrize(
    ("why", "sightings", "position", "contributors"),
    [
        ("one sighting", [s(2, 1.0)], (1.0, 0.0), (2,)),
        ("equal weights: the mean", [s(2, 1.0), s(3, 1.4)], (1.2, 0.0), (2, 3)),
        # sigma 0.1 and 0.2: weights 100 and 25 -> (100 * 1 + 25 * 1.5) / 125 = 1.1.
        ("older counts less", [s(2, 1.0), s(3, 1.5, age=1.0)], (1.1, 0.0), (2, 3)),
        # 3 m from the anchor, beyond 0.5 + 2 * hypot(0.1, 0.1): left out.
        ("an outlier is gated out", [s(2, 1.0), s(3, 4.0), s(4, 1.2)], (1.1, 0.0), (2, 4)),
        ("too old to use", [s(2, 1.0), s(3, 2.0, age=6.0)], (1.0, 0.0), (2,)),
    ],
)
def test_fuse(why, sightings, position, contributors):
    b = fuse(sightings, P)
    assert b is not None
    assert b.position == pytest.approx(position), why
    assert b.contributors == contributors


def test_fused_sigma_and_age():
    b = fuse([s(2, 1.0, age=0.0), s(3, 1.0, age=0.0)], P)
    assert b is not None and b.sigma_m == pytest.approx(0.1 / math.sqrt(2)) and b.age_s == 0.0


def test_nothing_to_fuse():
    assert fuse([], P) is None
    assert fuse([s(2, 1.0, age=9.0)], P) is None
    assert fuse([s(2, math.nan)], P) is None


def test_the_anchor_is_the_most_certain_sighting():
    # The old sighting at 3 m is far from the fresh one at 1 m and is dropped, not the fresh.
    b = fuse([s(3, 3.0, age=2.0), s(2, 1.0)], P)
    assert b is not None and b.contributors == (2,)


def test_params_are_checked():
    with pytest.raises(ValueError):
        TeamBallParams(sigma0_m=0.0)
    with pytest.raises(ValueError):
        TeamBallParams(gate_m=-1.0)
