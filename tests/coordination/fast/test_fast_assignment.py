"""``coordination.fast.assignment`` against ``coordination.assignment.assign_min_distance``,
with ties made on purpose: mirror-image robots, robots on one spot, slots on one spot, a
stay bonus equal to a difference."""

# ruff: noqa: B023 - each lambda is called at once, in the iteration that made it

import numpy as np
import pytest
from fast_equal import check

from coordination.assignment import assign_min_distance
from coordination.fast import assignment as fast


def _case(rng: np.random.Generator, n: int, m: int):
    grid = rng.random() < 0.5  # on a coarse grid: many exact ties

    def point():
        if grid:
            return tuple(float(v) for v in rng.integers(-2, 3, 2) * 0.5)
        return tuple(float(v) for v in rng.uniform(-4.5, 4.5, 2))

    numbers = [int(v) for v in rng.permutation(9)[:n] + 1]
    robots = {num: point() for num in numbers}
    if n >= 2 and rng.random() < 0.3:  # two mirror-image robots
        a, b = numbers[0], numbers[1]
        x, y = robots[a]
        robots[b] = (x, -y)
    slots = [point() for _ in range(m)]
    if m >= 2 and rng.random() < 0.3:
        x, y = slots[0]
        slots[1] = (x, -y)
    stay = {num: int(rng.integers(-1, m + 1)) for num in numbers if rng.random() < 0.7}
    bonus = float(rng.choice([0.0, 0.5, 1.0, rng.uniform(0.0, 2.0)]))
    return robots, slots, stay, bonus


def _fast(robots, slots, stay, bonus):
    numbers = np.array(list(robots), dtype=np.int64)
    positions = np.array([robots[n] for n in numbers], dtype=np.float64).reshape(-1, 2)
    s = np.array(slots, dtype=np.float64).reshape(-1, 2)
    held = np.array([stay.get(int(n), -1) for n in numbers], dtype=np.int64)
    out = fast.assign_min_distance(numbers, positions, s, held, bonus)
    return {int(n): int(c) for n, c in zip(numbers, out, strict=True) if c >= 0}


@pytest.mark.parametrize("n", range(0, 8))
def test_equals_the_reference(n):
    rng = np.random.default_rng(1610 + n)
    for _ in range(400 if n < 6 else 150):
        m = int(rng.integers(0, 9))
        robots, slots, stay, bonus = _case(rng, n, m)
        check(lambda: assign_min_distance(robots, slots, stay=stay, stay_bonus_m=bonus),
              lambda: _fast(robots, slots, stay, bonus), (robots, slots, stay, bonus))  # fmt: skip


def test_all_on_one_spot_goes_by_number():
    robots = {5: (0.0, 0.0), 2: (0.0, 0.0), 3: (0.0, 0.0)}
    slots = [(1.0, 0.0), (1.0, 0.0)]
    assert _fast(robots, slots, {}, 0.0) == assign_min_distance(robots, slots) == {2: 0, 3: 1}


def test_bad_bonus_and_positions_raise():
    robots = {2: (0.0, 0.0), 3: (float("inf"), 0.0)}
    for bonus in (-1.0, float("inf")):
        check(lambda: assign_min_distance(robots, [(0.0, 0.0)], stay_bonus_m=bonus),
              lambda: _fast(robots, [(0.0, 0.0)], {}, bonus), bonus)  # fmt: skip
    check(lambda: assign_min_distance(robots, [(0.0, 0.0)]),
          lambda: _fast(robots, [(0.0, 0.0)], {}, 0.0), robots)  # fmt: skip
