"""Which robot takes which formation position (seed section 4.2.5, outside Normal).

The seed: "the roles would be determined based on finding the least distance to be moved by all
three field players to move into the three desired positions". Beside that least-total rule
sits the min-max rule B-Human and rUNSWift use: the assignment whose cost vector, sorted from
largest to smallest, is lexicographically smallest (the slowest robot arrives as early as
possible, then the second slowest, ...).

Shared conventions:

- Slots are listed in priority order. With fewer robots than slots, only the first
  ``len(robots)`` slots are filled; with more robots than slots, every slot is filled and the
  robots left over are absent from the result.
- Distances are compared in whole nanometres, so that ties are exact instead of depending on
  float rounding (two mirror-image robots must tie).
- Ties go by player number: the lowest-numbered robot gets the earliest slot it can without
  making the assignment worse, then the next robot, and so on; being left over counts as a
  slot after all real ones.
- Hysteresis (issue #10): ``stay`` names the slot each robot holds now; that robot's cost for
  that slot is lowered by ``stay_bonus_m``, so a new assignment replaces the current one only
  when it is better by more than the bonus. With no ``stay`` (or a zero bonus) the rules are
  exactly the seed's.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Mapping, Sequence

import numpy as np

Point = tuple[float, float]

_NM_PER_M = 1_000_000_000
# 8! orderings are enumerated in well under a second; a team has at most 7 players.
MAX_MIN_MAX_ORDERINGS = math.factorial(8)


def _cost_matrix_nm(
    robot_positions: Mapping[int, Point],
    slot_positions: Sequence[Point],
    stay: Mapping[int, int] | None = None,
    stay_bonus_m: float = 0.0,
) -> tuple[list[int], list[list[int]], int]:
    """Player numbers in ascending order, a square cost matrix in nanometres (rows: robots,
    columns: the slots to fill then zero-cost "left over" columns), and the number of slots.
    Plain lists: the enumerations index it far faster than an array."""
    if not 0.0 <= stay_bonus_m < math.inf:
        raise ValueError(f"stay_bonus_m must be finite and >= 0, got {stay_bonus_m}")
    bonus_nm = round(stay_bonus_m * _NM_PER_M)
    numbers = sorted(robot_positions)
    n = len(numbers)
    k = min(n, len(slot_positions))
    costs: list[list[int]] = []
    for number in numbers:
        rx, ry = robot_positions[number]
        row = [0] * n
        for j in range(k):
            sx, sy = slot_positions[j]
            d = math.hypot(sx - rx, sy - ry)
            if not math.isfinite(d):
                raise ValueError(f"non-finite position for robot {number} or slot {j}")
            row[j] = round(d * _NM_PER_M)
        held = stay.get(number) if stay else None
        if held is not None and 0 <= held < k:
            row[held] -= bonus_nm
        costs.append(row)
    return numbers, costs, k


def _least_total(costs: np.ndarray) -> int:
    if costs.size == 0:
        return 0
    # Imported here: scipy.optimize takes about 0.4 s to import, which every process that
    # imports the brain paid (each sweep worker) though the compiled brain never calls it.
    from scipy.optimize import linear_sum_assignment

    rows, cols = linear_sum_assignment(costs.astype(np.float64))
    # Integers below 2**53 survive float arithmetic exactly, so the solver's optimum is exact;
    # the total is summed in Python ints all the same.
    return int(sum(int(costs[r, c]) for r, c in zip(rows, cols, strict=True)))


def assign_min_distance(
    robot_positions: Mapping[int, Point],
    slot_positions: Sequence[Point],
    *,
    stay: Mapping[int, int] | None = None,
    stay_bonus_m: float = 0.0,
) -> dict[int, int]:
    """Player number -> slot index with the least total distance (m, field frame), ties by
    player number, less ``stay_bonus_m`` for each robot on the slot ``stay`` says it holds,
    as the module docstring says.

    >>> assign_min_distance({2: (0.0, 0.0), 3: (2.0, 0.0)}, [(2.0, 1.0), (0.0, 1.0)])
    {2: 1, 3: 0}
    """
    if len(robot_positions) <= ENUMERATE_UP_TO:
        return _min_distance_by_enumeration(robot_positions, slot_positions, stay, stay_bonus_m)
    numbers, rows_nm, k = _cost_matrix_nm(robot_positions, slot_positions, stay, stay_bonus_m)
    n = len(numbers)
    costs = np.array(rows_nm, dtype=np.int64).reshape(n, n)
    best = _least_total(costs)
    # Fix robots one at a time, in player-number order, to the earliest column that still
    # allows the optimum: exact lexicographic tie-breaking with n**2 small solves.
    free = list(range(n))
    spent = 0
    result: dict[int, int] = {}
    for i in range(n):
        rest_rows = list(range(i + 1, n))
        tried_left_over = False
        for c in list(free):
            if c >= k:
                if tried_left_over:
                    continue  # all "left over" columns are alike
                tried_left_over = True
            rest_cols = [f for f in free if f != c]
            rest = _least_total(costs[np.ix_(rest_rows, rest_cols)])
            if spent + int(costs[i, c]) + rest == best:
                spent += int(costs[i, c])
                free.remove(c)
                if c < k:
                    result[numbers[i]] = c
                break
        else:  # the optimum always extends the robots already fixed
            raise AssertionError("no column keeps the least total; this is a bug")
    return result


# Up to this many robots ``assign_min_distance`` enumerates the assignments (5! = 120) instead
# of solving n**2 small linear assignment problems: the same answer, several times faster.
ENUMERATE_UP_TO = 5


def _min_distance_by_enumeration(
    robot_positions: Mapping[int, Point],
    slot_positions: Sequence[Point],
    stay: Mapping[int, int] | None = None,
    stay_bonus_m: float = 0.0,
) -> dict[int, int]:
    """``assign_min_distance`` by trying every assignment: the least total in whole
    nanometres, then, among the assignments that reach it, the lexicographically smallest
    slot list in player-number order (a robot left over counts as slot ``k``), which is
    exactly what the solver-based tie-break picks."""
    numbers, costs, k = _cost_matrix_nm(robot_positions, slot_positions, stay, stay_bonus_m)
    n = len(numbers)
    best_total: int | None = None  # costs may be negative with a stay bonus
    best_cols: tuple[int, ...] = ()
    for cols in itertools.permutations(range(n)):
        total = 0
        for i, c in enumerate(cols):
            total += costs[i][c]
        if best_total is None or total < best_total:
            best_total, best_cols = total, tuple(c if c < k else k for c in cols)
        elif total == best_total:
            key = tuple(c if c < k else k for c in cols)
            if key < best_cols:
                best_cols = key
    return {numbers[i]: c for i, c in enumerate(best_cols) if c < k}


def assign_min_max(
    robot_positions: Mapping[int, Point], slot_positions: Sequence[Point]
) -> dict[int, int]:
    """Player number -> slot index whose distances, sorted largest first, are lexicographically
    smallest; ties by player number. Exact, by enumeration; raises ValueError when there are
    more than ``MAX_MIN_MAX_ORDERINGS`` candidate assignments.

    >>> assign_min_max({1: (0.0, 0.0), 2: (4.0, 0.0)}, [(1.0, 0.0), (2.0, 0.0)])
    {1: 0, 2: 1}
    """
    numbers, costs, k = _cost_matrix_nm(robot_positions, slot_positions)
    n = len(numbers)
    if math.perm(n, k) > MAX_MIN_MAX_ORDERINGS:
        raise ValueError(f"{math.perm(n, k)} assignments are too many to enumerate")
    best_key: tuple[tuple[int, ...], tuple[int, ...]] | None = None
    best_rows: tuple[int, ...] = ()
    # rows[j] is the robot (row) standing on slot j.
    for rows in itertools.permutations(range(n), k):
        spread = tuple(sorted((costs[r][j] for j, r in enumerate(rows)), reverse=True))
        slot_of = [k] * n
        for j, r in enumerate(rows):
            slot_of[r] = j
        key = (spread, tuple(slot_of))
        if best_key is None or key < best_key:
            best_key, best_rows = key, rows
    return {numbers[r]: j for j, r in enumerate(best_rows)}
