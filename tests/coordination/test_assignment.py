"""Formation assignment: least total distance (the seed) and min-max (B-Human, rUNSWift)."""

from __future__ import annotations

import itertools
import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from coordination.assignment import assign_min_distance, assign_min_max

# Each case: robots, slots, the cost matrix worked out by hand (rows: robots by player number,
# columns: slots), and the answers of both rules.
CASES = [
    pytest.param(
        {1: (8.0, 6.0), 2: (7.0, 2.0)},
        [(4.0, 6.0), (7.0, 6.0)],
        [[4.0, 1.0], [5.0, 4.0]],  # 1->0: 4; 1->1: 1; 2->0: 3-4-5; 2->1: 4
        {1: 1, 2: 0},  # totals 8 vs 6: the least total is 1 + 5
        {1: 0, 2: 1},  # sorted costs (4, 4) beat (5, 1)
        id="min-sum and min-max disagree",
    ),
    pytest.param(
        {1: (2.0, 0.0), 2: (2.0, 2.0)},
        [(2.0, 4.0), (2.0, 2.0)],
        [[4.0, 2.0], [2.0, 0.0]],
        {1: 0, 2: 1},  # totals tie at 4: player 1 takes the earliest slot
        {1: 1, 2: 0},  # (2, 2) beats (4, 0)
        id="total tie broken by player number",
    ),
    pytest.param(
        {5: (0.0, 1.0), 3: (0.0, -1.0)},
        [(2.0, 0.0), (-2.0, 0.0)],
        [[math.sqrt(5), math.sqrt(5)], [math.sqrt(5), math.sqrt(5)]],  # rows: 3, then 5
        {3: 0, 5: 1},
        {3: 0, 5: 1},
        id="mirror-image tie: the lower number gets the earlier slot",
    ),
    pytest.param(
        {1: (0.0, 0.0), 2: (10.0, 0.0)},
        [(1.0, 0.0), (2.0, 0.0), (9.0, 0.0)],
        [[1.0, 2.0], [9.0, 8.0]],  # only the first two slots count
        {1: 0, 2: 1},  # 1 + 8 = 9 beats 2 + 9; slot 2, right next to robot 2, stays empty
        {1: 0, 2: 1},
        id="fewer robots than slots: the earlier slots are filled",
    ),
    pytest.param(
        {1: (0.0, 0.0), 2: (3.0, 4.0), 3: (6.0, 0.0)},
        [(3.0, 0.0), (6.0, 4.0)],
        [[3.0, math.sqrt(52)], [4.0, 3.0], [3.0, 4.0]],
        {1: 0, 2: 1},  # 1->0 + 2->1 = 6 ties 3->0 + 2->1 = 6; player 1 goes first
        {1: 0, 2: 1},  # both (3, 3); same tie-break
        id="more robots than slots: one is left over",
    ),
    pytest.param(
        {2: (0.0, 0.0), 3: (0.0, 3.0), 4: (4.0, 0.0)},
        [(4.0, 3.0), (0.0, 0.0), (4.0, 0.0)],
        [[5.0, 0.0, 4.0], [4.0, 3.0, 5.0], [3.0, 4.0, 0.0]],
        {2: 1, 3: 0, 4: 2},  # 0 + 4 + 0 = 4, the unique least total
        {2: 1, 3: 0, 4: 2},
        id="three robots, 3-4-5 triangle",
    ),
]


@pytest.mark.parametrize(("robots", "slots", "matrix", "least_total", "min_max"), CASES)
def test_golden(robots, slots, matrix, least_total, min_max):
    # The matrix written by hand must be the one the positions give.
    for row, number in zip(matrix, sorted(robots), strict=True):
        for j, cost in enumerate(row):
            assert math.dist(robots[number], slots[j]) == pytest.approx(cost)
    assert assign_min_distance(robots, slots) == least_total
    assert assign_min_max(robots, slots) == min_max


@pytest.mark.parametrize("solver", [assign_min_distance, assign_min_max])
def test_empty(solver):
    assert solver({}, [(0.0, 0.0)]) == {}
    assert solver({1: (0.0, 0.0)}, []) == {}


@pytest.mark.parametrize("solver", [assign_min_distance, assign_min_max])
def test_non_finite_positions_raise(solver):
    with pytest.raises(ValueError):
        solver({1: (math.nan, 0.0)}, [(0.0, 0.0)])


def test_min_max_refuses_to_enumerate_too_much():
    robots = {n: (float(n), 0.0) for n in range(1, 10)}
    with pytest.raises(ValueError):
        assign_min_max(robots, [(0.0, float(j)) for j in range(9)])


def brute_force(robots, slots, key):
    """Every assignment, the best by ``key(costs)``, ties by slot of each robot in number
    order (left over counts after every slot)."""
    numbers = sorted(robots)
    k = min(len(numbers), len(slots))
    best = None
    for rows in itertools.permutations(range(len(numbers)), k):
        costs = [round(math.dist(robots[numbers[r]], slots[j]) * 1e9) for j, r in enumerate(rows)]
        slot_of = [k] * len(numbers)
        for j, r in enumerate(rows):
            slot_of[r] = j
        candidate = (key(costs), slot_of, rows)
        if best is None or candidate[:2] < best[:2]:
            best = candidate
    return {numbers[r]: j for j, r in enumerate(best[2])}


# Integer grid points: many exact ties, which is where tie-breaking earns its keep.
point = st.tuples(st.integers(-4, 4), st.integers(-3, 3)).map(lambda p: (float(p[0]), float(p[1])))


@settings(max_examples=150, deadline=None)
@given(
    robots=st.dictionaries(st.integers(1, 7), point, min_size=0, max_size=6),
    slots=st.lists(point, min_size=0, max_size=6),
)
def test_against_brute_force(robots, slots):
    assert assign_min_distance(robots, slots) == brute_force(robots, slots, sum)
    assert assign_min_max(robots, slots) == brute_force(
        robots, slots, lambda c: sorted(c, reverse=True)
    )


@given(
    st.integers(min_value=1, max_value=5).flatmap(
        lambda n: st.tuples(
            st.lists(st.tuples(st.integers(-3, 3), st.integers(-2, 2)), min_size=n, max_size=n),
            st.lists(st.tuples(st.integers(-3, 3), st.integers(-2, 2)), min_size=1, max_size=6),
        )
    )
)
@settings(max_examples=200, deadline=None)
def test_enumeration_and_solver_paths_agree(data):
    # Integer grids make ties common: the tie-break by player number must match too.
    robots, slots = data
    positions = {i + 2: (float(x), float(y)) for i, (x, y) in enumerate(robots)}
    slot_positions = [(float(x), float(y)) for x, y in slots]
    import coordination.assignment as a

    by_enumeration = a._min_distance_by_enumeration(positions, slot_positions)
    saved = a.ENUMERATE_UP_TO
    try:
        a.ENUMERATE_UP_TO = 0
        by_solver = a.assign_min_distance(positions, slot_positions)
    finally:
        a.ENUMERATE_UP_TO = saved
    assert by_enumeration == by_solver


# Stay bonus (issue #10). Robots 2 at (0, 0) and 3 at (2, 0); slots A (0.2, 0) and B (2.0, 0)
# swapped relative to the robots would cost 1.8 + 2.0 = 3.8 against 0.2 + 0.0 = 0.2.
STAY_CASES = [
    # (why, robots, slots, stay, bonus, expected)
    (
        "no stay: least total",
        {2: (0.0, 0.0), 3: (1.0, 0.0)},
        [(0.6, 0.0), (1.0, 0.0)],
        None,
        0.0,
        {2: 0, 3: 1},
    ),
    # Holding the swapped slots: least total 0.6 + 0.0 = 0.6; swapped 1.0 + 0.4 = 1.4, less
    # the bonus for both (2 x 0.5) = 0.4 < 0.6: the current assignment stays.
    (
        "the current assignment stays within the bonus",
        {2: (0.0, 0.0), 3: (1.0, 0.0)},
        [(0.6, 0.0), (1.0, 0.0)],
        {2: 1, 3: 0},
        0.5,
        {2: 1, 3: 0},
    ),
    # A bonus of 0.3 each: 1.4 - 0.6 = 0.8 > 0.6: the better assignment wins by more.
    (
        "a better assignment by more than the bonus wins",
        {2: (0.0, 0.0), 3: (1.0, 0.0)},
        [(0.6, 0.0), (1.0, 0.0)],
        {2: 1, 3: 0},
        0.3,
        {2: 0, 3: 1},
    ),
    # Only robot 2 holds a slot (its own best one anyway): nothing changes.
    (
        "a stay on the best slot changes nothing",
        {2: (0.0, 0.0), 3: (1.0, 0.0)},
        [(0.6, 0.0), (1.0, 0.0)],
        {2: 0},
        5.0,
        {2: 0, 3: 1},
    ),
    # A held slot beyond the slots filled (fewer robots than slots) is ignored.
    (
        "a stale slot index is ignored",
        {2: (0.0, 0.0)},
        [(0.6, 0.0), (1.0, 0.0)],
        {2: 7},
        5.0,
        {2: 0},
    ),
]


@pytest.mark.parametrize(("why", "robots", "slots", "stay", "bonus", "expected"), STAY_CASES)
def test_stay_bonus(why, robots, slots, stay, bonus, expected):
    assert assign_min_distance(robots, slots, stay=stay, stay_bonus_m=bonus) == expected, why


@settings(max_examples=60, deadline=None)
@given(
    data=st.lists(st.tuples(st.integers(-4, 4), st.integers(-3, 3)), min_size=6, max_size=6),
    bonus=st.sampled_from([0.0, 0.5, 2.0]),
)
def test_stay_bonus_same_on_enumeration_and_solver_paths(data, bonus):
    import coordination.assignment as a

    robots = {n: (float(x), float(y)) for n, (x, y) in zip(range(2, 5), data[:3], strict=True)}
    slots = [(float(x), float(y)) for x, y in data[3:]]
    stay = {2: 2, 3: 0}
    by_enumeration = a._min_distance_by_enumeration(robots, slots, stay, bonus)
    old = a.ENUMERATE_UP_TO
    try:
        a.ENUMERATE_UP_TO = 0
        by_solver = a.assign_min_distance(robots, slots, stay=stay, stay_bonus_m=bonus)
    finally:
        a.ENUMERATE_UP_TO = old
    assert by_enumeration == by_solver


def test_stay_bonus_is_checked():
    with pytest.raises(ValueError):
        assign_min_distance({2: (0.0, 0.0)}, [(1.0, 0.0)], stay={2: 0}, stay_bonus_m=-1.0)
