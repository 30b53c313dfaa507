"""``coordination.fast.team_ball.fuse`` against ``coordination.team_ball.fuse``."""

import math

import numpy as np
from fast_equal import same

from coordination.fast import team_ball as fast
from coordination.team_ball import Sighting, TeamBallParams, fuse

PARAMS = [TeamBallParams(), TeamBallParams(0.1, 0.0, 0.0, 0.0, 2.0),
          TeamBallParams(0.02, 0.2, 1.0, 3.0, 10.0)]  # fmt: skip


def _sighting(rng: np.random.Generator, number: int) -> Sighting:
    if rng.random() < 0.4:  # on a grid: tied sigmas, ages and gate distances
        pos = tuple(float(v) for v in rng.integers(-4, 5, 2) * 0.25)
        age = float(rng.choice([0.0, 1.0, 2.0, 5.0]))
        dist = float(rng.choice([0.0, 1.0, 2.0]))
    else:
        pos = tuple(float(v) for v in rng.uniform(-4.5, 4.5, 2))
        age = float(rng.uniform(0.0, 6.0))
        dist = float(rng.uniform(0.0, 6.0))
    if rng.random() < 0.05:
        pos = (math.inf, pos[1])
    if rng.random() < 0.05:
        age = float(rng.choice([-0.1, math.inf]))
    return Sighting(number, pos, age, dist)


def test_fuse_equals_the_reference():
    rng = np.random.default_rng(1630)
    for i in range(4000):
        numbers = [int(v) for v in rng.permutation(7)[: int(rng.integers(0, 7))] + 1]
        sightings = [_sighting(rng, n) for n in numbers]
        params = PARAMS[i % len(PARAMS)]
        ref = fuse(sightings, params)
        found, x, y, age, sigma, kept = fast.fuse(
            fast.pack_sightings(sightings), fast.pack_team_ball_params(params)
        )
        if ref is None:
            assert not found, sightings
            continue
        assert found and same((x, y, age, sigma), (*ref.position, ref.age_s, ref.sigma_m)), (
            sightings, params)  # fmt: skip
        assert tuple(sorted(n for n, k in zip(numbers, kept, strict=True) if k)) == (
            ref.contributors)  # fmt: skip
