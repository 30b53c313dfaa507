"""Compiled copies of the pure rules the team brain calls each frame (``coordination.chase_time``,
``teammates``, ``roles``, ``deciders``, ``situational``, ``assignment``, ``team_ball``,
``send_policy`` and ``playbook.runtime``), on plain floats and arrays, for
``coordination.fast.brain``. Each names its reference; the arithmetic is the reference's, in
the reference's order (Python's ``max``/``min`` picks spelled out: ``max(a, b)`` is ``b`` only
when ``b > a``), so the answers are the same to the last bit.

The validity checks of the reference (ValueError on NaN, negative times, ...) are not copied:
the brain hands these functions only values its reference would have accepted.

``fastteam``'s compiled copies (``coordination.fast.deciders``, ``roles``, ...) take their
candidates as packed matrices; these take them as the brain's scratch rows (one array per
field, the first ``n`` entries), so that a decision builds no matrix. Where fastteam's copy
takes plain numbers the brain calls it instead (``takeover_held``, ``push_out_of_rect``,
``outside_circle``, ``budget_pace_s``, ``dead_period_s``, ``claim_age``, ``hypot``, ...).
"""

from __future__ import annotations

import math

import numpy as np

from coordination.fast import jit
from coordination.fast.deciders import _beats as beats  # fastteam's, same arguments
from coordination.fast.deciders import _newer as newer
from coordination.fast.mathops import hypot, pypow, wrap_angle
from coordination.fast.mathops import pymax as pmax
from coordination.fast.mathops import pymin as pmin

INF = math.inf
# Decider codes (``coordination.deciders.DECIDERS``).
SEED, NEAREST, STAY_BONUS, FORECAST, KEEPER = 0, 1, 2, 3, 4
DECIDER_CODES = {"seed": SEED, "nearest": NEAREST, "stay_bonus": STAY_BONUS,
                 "forecast": FORECAST, "keeper": KEEPER}  # fmt: skip
# Send policy codes (``coordination.send_policy.SEND_POLICIES``).
EVEN, GREEDY, EVENT, URGENT = 0, 1, 2, 3
POLICY_CODES = {"even": EVEN, "greedy": GREEDY, "event": EVENT, "urgent": URGENT}
# ``event_reason`` codes: 0 is "" (nothing to say).
R_NONE, R_FIRST, R_CLAIM, R_ROLE, R_CONFLICT, R_BALL, R_POSE = 0, 1, 2, 3, 4, 5, 6


@jit
def chase_time(x: float, y: float, theta: float, bx: float, by: float, gx: float, gy: float,
               fallen: bool, frames: int, speed: float, turn_speed: float, get_up: float,
               bonus: float, tolerance: float, penalty: float, min_frames: int) -> float:  # fmt: skip
    """``coordination.chase_time.chase_time`` (robot config and params flattened)."""
    distance = hypot(bx - x, by - y)
    walk = distance / speed
    bearing = math.atan2(by - y, bx - x) if distance > 0.0 else theta
    turn = abs(wrap_angle(bearing - theta)) / turn_speed
    total = walk + turn
    if fallen:
        total += get_up
    if frames < min_frames:
        total += penalty
    if distance != 0.0 and not (bx == gx and by == gy):
        to_goal = math.atan2(gy - by, gx - bx)
        if abs(wrap_angle(bearing - to_goal)) <= tolerance:
            total -= bonus
    return pmax(0.0, total)


@jit
def predicted_pose(x: float, y: float, th: float, has_target: bool, tx: float, ty: float,
                   speed: float, fallen: bool, age: float) -> tuple[float, float, float]:  # fmt: skip
    """``coordination.teammates.predicted_pose``."""
    if not has_target or fallen:
        return (x, y, th)
    gap = hypot(tx - x, ty - y)
    step = pmin(gap, speed * age)
    if step <= 0.0:
        return (x, y, th)
    return (x + (tx - x) * step / gap, y + (ty - y) * step / gap, th)


@jit
def travel_s(x: float, y: float, th: float, ax: float, ay: float, gx: float, gy: float,
             speed: float, turn_speed: float, get_up: float, tolerance: float) -> float:  # fmt: skip
    """``coordination.teammates._travel_s``: the chase time without bonus or penalty."""
    return chase_time(x, y, th, ax, ay, gx, gy, False, 0, speed, turn_speed, get_up, 0.0,
                      tolerance, 0.0, 0)  # fmt: skip


@jit
def cross_xy(x: float, y: float, th: float, bx: float, by: float) -> tuple[float, float]:
    """``coordination.teammates.reported_ball``'s arithmetic: a robot-frame point in the field."""
    c, s = math.cos(th), math.sin(th)
    return (x + c * bx - s * by, y + s * bx + c * by)


@jit
def tiered_claim(number: int, value: float, nums: np.ndarray, vals: np.ndarray,
                 claiming: np.ndarray, n: int, holding: bool, eps: float, delta: float,
                 lambda_: float) -> bool:  # fmt: skip
    """``coordination.roles._claim`` over the first ``n`` rows."""
    best = value
    for i in range(n):
        if vals[i] < best:
            best = vals[i]
    if value == INF:
        return False
    gap = value - best
    callers = False
    beats_all = True
    for i in range(n):
        if claiming[i] and nums[i] > number:
            callers = True
            if not value < vals[i] - lambda_:
                beats_all = False
    if not callers:
        return gap < eps or (holding and gap < delta)
    return beats_all


@jit
def incumbent_claim(number: int, value: float, nums: np.ndarray, vals: np.ndarray,
                    claiming: np.ndarray, n: int, holding: bool, eps: float, delta: float,
                    lambda_: float) -> bool:  # fmt: skip
    """``coordination.roles.incumbent_claim`` over the first ``n`` rows."""
    if value == INF:
        return False
    any_caller = False
    all_beaten = True
    for i in range(n):
        if claiming[i] and (nums[i] > number or not holding):
            any_caller = True
            if not value < vals[i] - lambda_:
                all_beaten = False
    if any_caller:
        return all_beaten
    low = value
    for i in range(n):
        if vals[i] < low:
            low = vals[i]
    gap = value - low
    return gap < eps or (holding and gap < delta)


@jit
def least(number: int, value: float, nums: np.ndarray, vals: np.ndarray, n: int) -> bool:
    """``coordination.deciders._least``."""
    if not value < INF:
        return False
    for i in range(n):
        v = vals[i]
        if not (value < v or (value == v and -number < -nums[i])):
            return False
    return True


@jit
def keeper(me_n: int, me_t: float, me_bonus: float, me_age: float, nums: np.ndarray,
           cts: np.ndarray, bonuses: np.ndarray, sigmas: np.ndarray, ages: np.ndarray,
           calling: np.ndarray, n: int, was: bool, eps: float, lambda_: float, margin: float,
           sigma_weight: float, ratio: float, hold_s: float, order_s: float) -> bool:  # fmt: skip
    """``coordination.deciders.make_keeper``'s decider."""
    if not me_t < INF:
        return False
    mine = me_t + me_bonus
    if was:
        for i in range(n):
            if calling[i]:
                t = cts[i] + bonuses[i]
                if beats(nums[i], t, me_n, mine, lambda_, newer(ages[i], me_age, order_s)):
                    return False
        return True
    best = INF
    first = True
    for i in range(n):
        if not calling[i]:
            v = cts[i] + bonuses[i]
            if first or v < best:
                best = v
            first = False
    if mine - pmin(best, mine) >= eps:
        return False
    for i in range(n):
        if calling[i]:
            t = cts[i] + bonuses[i]
            if not (mine < t - margin - sigma_weight * sigmas[i] and mine < ratio * t
                    and ages[i] >= hold_s):  # fmt: skip
                return False
    return True


@jit
def _forecast_rule(me_n: int, me_t: float, me_bonus: float, nums: np.ndarray, cts: np.ndarray,
                   bonuses: np.ndarray, sigmas: np.ndarray, calling: np.ndarray, n: int,
                   was: bool, eps: float, delta: float, lambda_: float, sigma_weight: float,
                   with_bonus: bool, vals: np.ndarray) -> bool:  # fmt: skip
    for i in range(n):
        v = cts[i] if with_bonus else cts[i] + bonuses[i]
        vals[i] = pmax(0.0, v - sigma_weight * sigmas[i]) if calling[i] else v
    mine = me_t if with_bonus else me_t + me_bonus
    return incumbent_claim(me_n, mine, nums, vals, calling, n, was, eps, delta, lambda_)


@jit
def forecast(me_n: int, me_t: float, me_bonus: float, nums: np.ndarray, cts: np.ndarray,
             bonuses: np.ndarray, sigmas: np.ndarray, calling: np.ndarray, n: int, was: bool,
             eps: float, delta: float, lambda_: float, sigma_weight: float,
             vals: np.ndarray) -> bool:  # fmt: skip
    """``coordination.deciders.make_forecast``'s decider (``vals``: scratch, >= n)."""
    now = _forecast_rule(me_n, me_t, me_bonus, nums, cts, bonuses, sigmas, calling, n, was,
                         eps, delta, lambda_, sigma_weight, True, vals)  # fmt: skip
    if now == was:
        return now
    any_callers = False
    for i in range(n):
        if calling[i]:
            any_callers = True
            if not now and nums[i] > me_n:
                return False
    if now and not any_callers:
        return True
    again = _forecast_rule(me_n, me_t, me_bonus, nums, cts, bonuses, sigmas, calling, n, was,
                           eps, delta, lambda_, sigma_weight, False, vals)  # fmt: skip
    if again == now:
        return now
    return was


@jit
def in_rect(x: float, y: float, x0: float, y0: float, x1: float, y1: float,
            margin: float) -> bool:  # fmt: skip
    """``playbook.field.Rect.contains`` / ``playbook.runtime.in_rect``."""
    return x0 - margin <= x <= x1 + margin and y0 - margin <= y <= y1 + margin


@jit
def zone_owner(x: float, y: float, members: np.ndarray, backup: np.ndarray) -> int:
    """``coordination.situational.zone_owner`` over player numbers with ``members[n]`` set
    (``backup[n]``: each number's backup position)."""
    owner = -1
    best = INF
    for n in range(members.size):
        if members[n]:
            d = hypot(x - backup[n, 0], y - backup[n, 1])
            if owner < 0 or d < best:
                owner, best = n, d
    return owner


@jit
def assign_min_distance(px: np.ndarray, py: np.ndarray, stay: np.ndarray, n: int,
                        sx: np.ndarray, sy: np.ndarray, m: int, bonus_m: float,
                        out: np.ndarray) -> None:  # fmt: skip
    """``coordination.assignment.assign_min_distance`` for ``n`` robots (rows in player-number
    order) and ``m`` slots: ``out[i]`` the slot of robot ``i``, ``-1`` left over. Every
    assignment is tried in lexicographic order of its slot list, so the first with the least
    total in whole nanometres is the reference's tie-break."""
    k = min(n, m)
    costs = np.zeros((n, n), dtype=np.int64)
    bonus_nm = round(bonus_m * 1_000_000_000)
    for i in range(n):
        for j in range(k):
            costs[i, j] = round(hypot(sx[j] - px[i], sy[j] - py[i]) * 1_000_000_000)
        held = stay[i]
        if 0 <= held < k:
            costs[i, held] -= bonus_nm
    # Iterative (numba's cache cannot reload a recursive function): the permutations of
    # range(n) in lexicographic order, as itertools.permutations gives them.
    cols = np.arange(n)
    best_cols = cols.copy()
    best = 0
    found = False
    while True:
        total = 0
        for i in range(n):
            total += costs[i, cols[i]]
        if not found or total < best:
            found, best = True, total
            best_cols[:] = cols
        if not _next_permutation(cols, n):
            break
    for i in range(n):
        out[i] = best_cols[i] if best_cols[i] < k else -1


@jit
def _next_permutation(a: np.ndarray, n: int) -> bool:
    """``a`` becomes the next permutation in lexicographic order; False after the last."""
    i = n - 2
    while i >= 0 and a[i] >= a[i + 1]:
        i -= 1
    if i < 0:
        return False
    j = n - 1
    while a[j] <= a[i]:
        j -= 1
    a[i], a[j] = a[j], a[i]
    lo, hi = i + 1, n - 1
    while lo < hi:
        a[lo], a[hi] = a[hi], a[lo]
        lo += 1
        hi -= 1
    return True


@jit
def fuse(nums: np.ndarray, bx: np.ndarray, by: np.ndarray, ages: np.ndarray,
         dists: np.ndarray, n: int, sigma0: float, per_m: float, roll: float, gate: float,
         max_age: float) -> tuple[bool, float, float]:  # fmt: skip
    """``coordination.team_ball.fuse``'s position: (found, x, y)."""
    sig = np.empty(n)
    use = np.zeros(n, dtype=np.bool_)
    anchor = -1
    for i in range(n):
        use[i] = 0.0 <= ages[i] <= max_age and math.isfinite(bx[i]) and math.isfinite(by[i])
        if not use[i]:
            continue
        sig[i] = sigma0 + per_m * dists[i] + roll * ages[i]
        if anchor < 0:
            anchor = i
            continue
        a = anchor
        if sig[i] < sig[a] or (sig[i] == sig[a] and (
            ages[i] < ages[a] or (ages[i] == ages[a] and nums[i] < nums[a])
        )):  # fmt: skip
            anchor = i
    if anchor < 0:
        return False, 0.0, 0.0
    total = 0.0
    sx = 0.0
    sy = 0.0
    a = anchor
    for i in range(n):
        if use[i] and hypot(bx[i] - bx[a], by[i] - by[a]) <= gate + 2.0 * hypot(sig[i], sig[a]):
            w = 1.0 / pypow(sig[i], 2.0)
            total += w
            sx += w * bx[i]
            sy += w * by[i]
    return True, sx / total, sy / total


@jit
def keep_alive_s(pace: float, ka_s: float, ka_fraction: float) -> float:
    """``coordination.send_policy.keep_alive_s``."""
    return pmax(ka_s, ka_fraction * pace)
