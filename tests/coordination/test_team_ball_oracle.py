"""The team ball's gate and weights at exact binary values (sigmas 0.375 m and 0.5 m, whose
combined uncertainty is 0.625 m: a 3-4-5 triangle), so a sighting can sit on the gate's edge,
and the limits of its parameters."""

from __future__ import annotations

import pytest

from coordination.team_ball import Sighting, TeamBallParams, fuse

# sigma = 0.375 + 0.125 * distance: the anchor (seen from 0 m) 0.375, the others (1 m) 0.5.
# Gate: 0.25 + 2 * hypot(0.375, 0.5) = 1.5 m from the anchor.
P = TeamBallParams(sigma0_m=0.375, sigma_per_m=0.125, roll_mps=0.0, gate_m=0.25, max_age_s=5.0)
ANCHOR = Sighting(2, (1.0, 1.0), 0.0, 0.0)


def test_a_sighting_on_the_gate_is_kept_and_weighted():
    b = fuse([ANCHOR, Sighting(3, (1.0, 2.5), 0.0, 1.0)], P)
    # Weights 1 / sigma^2: 64/9 and 36/9 -> y = (64 * 1 + 36 * 2.5) / 100.
    assert b.position == pytest.approx((1.0, 1.54), abs=1e-12)
    assert b.sigma_m == pytest.approx(0.3, abs=1e-12)  # 1 / sqrt(100/9)
    assert b.contributors == (2, 3)


@pytest.mark.parametrize("x", [2.5 + 1e-9, 3.0, 3.1])
def test_a_sighting_beyond_the_gate_is_left_out(x):
    # 1.5 m and a little beyond; 2.0 and 2.1 m lie within a gate of 3 sigmas (2.125 m).
    b = fuse([ANCHOR, Sighting(3, (x, 1.0), 0.0, 1.0)], P)
    assert b.contributors == (2,)
    assert b.position == (1.0, 1.0)


def test_a_sighting_exactly_as_old_as_allowed_counts():
    b = fuse([Sighting(4, (0.5, -0.5), 5.0, 0.0)], P)
    assert b is not None and b.age_s == 5.0 and b.contributors == (4,)
    assert fuse([Sighting(4, (0.5, -0.5), 5.0 + 1e-9, 0.0)], P) is None


@pytest.mark.parametrize("name", ["sigma0_m", "sigma_per_m", "roll_mps", "gate_m", "max_age_s"])
def test_every_parameter_is_checked(name):
    with pytest.raises(ValueError, match=rf"^{name} must be finite and >= 0, got -1.0$"):
        TeamBallParams(**{name: -1.0})


def test_a_certain_sighting_is_refused():
    # Weights are 1 / sigma^2: a zero sigma would divide by zero.
    with pytest.raises(ValueError, match=r"^sigma0_m must be positive$"):
        TeamBallParams(sigma0_m=0.0)
