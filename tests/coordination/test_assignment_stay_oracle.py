"""Hand-computed cases for the stay bonus's edges (the mutation pass of
coordination/assignment.py found them unchecked) and for the tie-break by player number when
several robots are left over."""

from __future__ import annotations

import math

import pytest

from coordination.assignment import assign_min_distance


def test_stay_without_a_bonus_is_the_seeds_rule():
    # Robots 1 at (0, 0) and 2 at (1, 0), slots (0, 1) and (1, 1): straight up costs 1 + 1 = 2,
    # crossed 2 * sqrt(2) = 2.83. Holding the crossed slots with no bonus given changes nothing
    # (the default bonus is 0); a bonus of 1 m each would make the crossed total 0.83 < 2.
    robots = {1: (0.0, 0.0), 2: (1.0, 0.0)}
    slots = [(0.0, 1.0), (1.0, 1.0)]
    assert assign_min_distance(robots, slots, stay={1: 1, 2: 0}) == {1: 0, 2: 1}
    assert assign_min_distance(robots, slots, stay={1: 1, 2: 0}, stay_bonus_m=1.0) == {1: 1, 2: 0}


def test_a_held_index_equal_to_the_slot_count_is_ignored():
    # Robot 1 at (10, 0), robot 2 at (0, 0), one slot at (1, 0): robot 2 takes it (1 m against
    # 9 m). Index 1 is the first "left over" position, not a slot: a bonus there would make
    # robot 2 being left over worth -100 m and hand the slot to robot 1.
    robots = {1: (10.0, 0.0), 2: (0.0, 0.0)}
    assert assign_min_distance(robots, [(1.0, 0.0)], stay={2: 1}, stay_bonus_m=100.0) == {2: 0}


def test_a_held_index_equal_to_the_slot_count_with_no_robot_over_is_ignored():
    # As many robots as slots: index 2 names no column at all.
    robots = {1: (0.0, 0.0), 2: (1.0, 0.0)}
    slots = [(0.0, 1.0), (1.0, 1.0)]
    assert assign_min_distance(robots, slots, stay={1: 2}, stay_bonus_m=3.0) == {1: 0, 2: 1}


@pytest.mark.parametrize("bonus", [math.inf, -math.inf, math.nan, -0.5])
def test_a_bonus_that_is_not_a_finite_non_negative_distance_is_refused(bonus):
    with pytest.raises(ValueError, match=r"stay_bonus_m must be finite and >= 0, got "):
        assign_min_distance({2: (0.0, 0.0)}, [(1.0, 0.0)], stay={2: 0}, stay_bonus_m=bonus)


def test_tie_between_two_robots_with_two_left_over_goes_by_player_number():
    # Robots 1 at (-3, 0) and 2 at (-3, 1) are far from both slots; robots 3 and 4 stand on the
    # same spot (0, 0), 1 m from slot 0 at (1, 0) and from slot 1 at (0, 1). Least total: robots
    # 3 and 4 take the slots (2 m) and 1 and 2 are left over, either way round. The tie goes
    # by player number: robot 3, the lower, takes the earlier slot.
    robots = {1: (-3.0, 0.0), 2: (-3.0, 1.0), 3: (0.0, 0.0), 4: (0.0, 0.0)}
    assert assign_min_distance(robots, [(1.0, 0.0), (0.0, 1.0)]) == {3: 0, 4: 1}
