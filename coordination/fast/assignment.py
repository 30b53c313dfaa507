"""Compiled copy of ``coordination.assignment.assign_min_distance``.

Kernel:

- ``assign_min_distance(numbers, positions, slots, stay, stay_bonus_m) -> slot_of``:
  ``numbers`` int64 (n,) player numbers (distinct, any order), ``positions`` float64 (n, 2),
  ``slots`` float64 (m, 2) in priority order, ``stay`` int64 (n,) the slot each robot holds
  (any value outside ``0 <= held < min(n, m)``, e.g. -1, for none), ``stay_bonus_m`` m.
  Returns int64 (n,): the slot of ``numbers[i]``, -1 when it is left over (absent from the
  reference's dict). ValueError as the reference for a bad bonus or a non-finite distance.

The same answer as the reference by another search: a depth-first walk over the
assignments in the reference's tie order (robots by player number, each trying its free
slots from the first, "left over" after all of them), keeping an assignment only when its
whole-nanometre total is strictly less than the best so far, and pruning a branch that
cannot get below it: the first assignment reaching the least total in that order is the
reference's.
"""

from __future__ import annotations

import math

import numpy as np

from coordination.assignment import _NM_PER_M
from coordination.fast import jit
from coordination.fast.mathops import hypot


@jit
def _costs_nm(
    positions: np.ndarray, order: np.ndarray, slots: np.ndarray, stay: np.ndarray, k: int,
    bonus_nm: int,
) -> np.ndarray:  # fmt: skip
    """``assignment._cost_matrix_nm``'s first ``k`` columns, rows in ``order``."""
    n = order.shape[0]
    costs = np.zeros((n, k), dtype=np.int64)
    for r in range(n):
        i = order[r]
        rx, ry = positions[i, 0], positions[i, 1]
        for j in range(k):
            d = hypot(slots[j, 0] - rx, slots[j, 1] - ry)
            if not math.isfinite(d):
                raise ValueError("non-finite position for a robot or a slot")
            costs[r, j] = np.int64(np.rint(d * _NM_PER_M))
        held = stay[i]
        if 0 <= held < k:
            costs[r, held] -= bonus_nm
    return costs


@jit
def _by_number(numbers: np.ndarray) -> np.ndarray:
    """Indices of ``numbers`` in ascending order (an insertion sort: a team is small, and
    numba's sorts take seconds to compile)."""
    n = numbers.shape[0]
    order = np.arange(n)
    for i in range(1, n):
        j = i
        while j > 0 and numbers[order[j - 1]] > numbers[order[j]]:
            order[j - 1], order[j] = order[j], order[j - 1]
            j -= 1
    return order


@jit
def _search(costs: np.ndarray, n: int, k: int) -> np.ndarray:
    """Per row, the column of the first assignment in tie order with the least total (k:
    left over); ``costs`` (n, k), the left-over columns cost nothing."""
    # A lower bound for the robots from row r on: each at its cheapest column (left over: 0).
    rest = np.zeros(n + 1, dtype=np.int64)
    for r in range(n - 1, -1, -1):
        low = 0 if n > k else costs[r, 0]
        for j in range(k):
            if costs[r, j] < low:
                low = costs[r, j]
        rest[r] = rest[r + 1] + low
    col = np.zeros(n, dtype=np.int64) - 1  # per row: the column tried now (k: left over)
    best = np.zeros(n, dtype=np.int64) - 1
    used = np.zeros(k + 1, dtype=np.bool_)
    best_total = 0
    found = False
    spent = np.zeros(n + 1, dtype=np.int64)  # cost of rows before r
    r = 0
    leftovers = n - k  # "left over" places still free
    while r >= 0:
        if r == n:
            if not found or spent[n] < best_total:
                best_total, found = spent[n], True
                for i in range(n):
                    best[i] = col[i]
            r -= 1
            continue
        # Undo this row's previous choice, then try the next one in order.
        c = col[r]
        if c == k:
            leftovers += 1
        elif c >= 0:
            used[c] = False
        c += 1
        while c < k and used[c]:
            c += 1
        if c == k and leftovers == 0:
            c = k + 1
        if c > k:
            col[r] = -1
            r -= 1
            continue
        cost = 0 if c == k else costs[r, c]
        total = spent[r] + cost
        col[r] = c
        if c == k:
            leftovers -= 1
        else:
            used[c] = True
        if found and total + rest[r + 1] >= best_total:
            continue  # nothing below this row can beat the best: try the next column
        spent[r + 1] = total
        r += 1
    return best


@jit
def assign_min_distance(
    numbers: np.ndarray, positions: np.ndarray, slots: np.ndarray, stay: np.ndarray,
    stay_bonus_m: float,
) -> np.ndarray:  # fmt: skip
    """``coordination.assignment.assign_min_distance`` (see the module docstring)."""
    if not 0.0 <= stay_bonus_m < math.inf:
        raise ValueError("stay_bonus_m must be finite and >= 0")
    bonus_nm = np.int64(np.rint(stay_bonus_m * _NM_PER_M))
    n = numbers.shape[0]
    k = min(n, slots.shape[0])
    order = _by_number(numbers)
    costs = _costs_nm(positions, order, slots, stay, k, bonus_nm)
    best = _search(costs, n, k)
    out = np.zeros(n, dtype=np.int64) - 1
    for r in range(n):
        if best[r] < k:
            out[order[r]] = best[r]
    return out
