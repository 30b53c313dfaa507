"""Assignment on the solver path and at the enumeration limit, worked out by hand."""

from __future__ import annotations

import math

import pytest

from coordination.assignment import MAX_MIN_MAX_ORDERINGS, assign_min_distance, assign_min_max


def test_min_max_enumerates_exactly_up_to_the_limit():
    # 8 robots standing on 8 slots, in shuffled order: 8! = 40320 orderings, the limit itself,
    # is still enumerated; each robot keeps the slot it stands on (all distances 0).
    assert MAX_MIN_MAX_ORDERINGS == math.factorial(8)
    slots = [(float(j), 0.0) for j in range(8)]
    order = [3, 0, 7, 5, 1, 6, 2, 4]
    robots = {n + 1: slots[order[n]] for n in range(8)}
    assert assign_min_max(robots, slots) == {n + 1: order[n] for n in range(8)}


def test_min_max_counts_only_the_slots_that_are_filled():
    # 9 robots, 3 slots: 9 * 8 * 7 = 504 assignments, not 9! = 362880. Robots 7, 8, 9 stand
    # on the slots; the others far away.
    slots = [(0.0, 0.0), (1.0, 0.0), (2.0, 0.0)]
    robots = {n: (float(n), 10.0) for n in range(1, 7)} | {7: (2.0, 0.0), 8: (0.0, 0.0),
                                                           9: (1.0, 0.0)}  # fmt: skip
    assert assign_min_max(robots, slots) == {8: 0, 9: 1, 7: 2}


def test_min_max_refusal_names_the_count():
    # 9 robots, 6 slots: 9! / 3! = 60480 assignments, over the limit
    robots = {n: (float(n), 0.0) for n in range(1, 10)}
    with pytest.raises(ValueError, match="^60480 assignments are too many to enumerate$"):
        assign_min_max(robots, [(0.0, float(j)) for j in range(6)])


def test_solver_path_least_total_and_tie_break():
    # 7 robots (past the enumeration limit of 5): robots 1..6 on a line at x = 0..5, slots at
    # x = 5..0 shuffled: each robot takes the slot it stands on (total 0), robot 7 far away
    # is left over.
    slots = [(float(x), 0.0) for x in (2, 5, 0, 3, 1, 4)]
    robots = {n: (float(n - 1), 0.0) for n in range(1, 7)} | {7: (0.0, 9.0)}
    assert assign_min_distance(robots, slots) == {1: 2, 2: 4, 3: 0, 4: 3, 5: 5, 6: 1}
    # Six robots on a circle of radius 1 around six slots on one point: every assignment
    # costs 6 m, so the tie goes by player number: the lowest number takes slot 0, and so on.
    circle = {n: (math.cos(n), math.sin(n)) for n in (11, 4, 9, 2, 7, 5)}
    assert assign_min_distance(circle, [(0.0, 0.0)] * 6) == {2: 0, 4: 1, 5: 2, 7: 3, 9: 4, 11: 5}


def test_solver_path_fewer_robots_than_slots():
    # 6 robots, 8 slots: only the first 6 slots count. Robots 1..4 stand on slots 0..3.
    # Robot 5 at x = 6 is 2 m from slot 4 and 1 m from slot 5; robot 6 at x = 7 is 3 m and
    # 2 m: 2 + 2 = 1 + 3, a tie, so the lower number (5) takes the earlier slot (4).
    slots = [(float(x), 0.0) for x in range(8)]
    robots = {n: (float(n - 1), 0.0) for n in range(1, 5)} | {5: (6.0, 0.0), 6: (7.0, 0.0)}
    assert assign_min_distance(robots, slots) == {1: 0, 2: 1, 3: 2, 4: 3, 5: 4, 6: 5}


@pytest.mark.parametrize("solver", [assign_min_distance, assign_min_max])
def test_non_finite_positions_are_named(solver):
    # robots in number order, each against the slots in order: robot 2 meets slot 1 first
    with pytest.raises(ValueError, match="^non-finite position for robot 2 or slot 1$"):
        solver({3: (0.0, 0.0), 2: (0.0, 1.0)}, [(1.0, 0.0), (math.inf, 0.0)])
