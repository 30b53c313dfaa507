"""Compiled copies of ``coordination.deciders``: every decider ``configured_decider`` can
build, ``takeover_held`` and ``resumes_claim``.

A ``Candidate`` is a float64 row of ``N_CANDIDATE`` columns (``pack_candidate``; a list of
them an (n, ``N_CANDIDATE``) array, ``pack_candidates``): ``K_NUMBER``, ``K_CHASE_TIME``,
``K_CALLING`` (1.0 / 0.0), ``K_BALL_DISTANCE``, ``K_SIGMA`` (chase_sigma),
``K_BONUS`` (lined_up_bonus), ``K_CLAIM_AGE``. Thresholds: ``fast.roles.pack_thresholds``.

A configured decider is ``pack_decider(name, handover_margin_s=..., handover_ratio=...,
claim_hold_s=..., claim_order_s=...)`` (the arguments of ``configured_decider``, checked by
it): ``[code, stay_bonus_s, forecast_sigma_weight, handover_margin_s, keeper_sigma_weight,
handover_ratio, claim_hold_s, claim_order_s]`` (``D_CODE`` ... ``D_CLAIM_ORDER``), the code
from ``coordination.fast.codes.DECIDER_CODES``. ``KEEPS_CLAIM_CODES`` /
``INCUMBENT_DEFENDER_CODES`` are the reference's name sets as codes.

Kernels:

- ``decide(decider, me, mates, was_chasing, thresholds) -> bool``:
  ``configured_decider(name, ...)(me, mates, was_chasing=..., thresholds=...)``.
- ``seed``, ``nearest_chases``, ``stay_bonus``, ``forecast``, ``keeper``: the same with the
  decider's own settings, ``(decider, me, mates, was_chasing, thresholds) -> bool``.
- ``takeover_held(since, now, claims, called, hold_s) -> (float, bool)``.
- ``resumes_claim(was_claim, known, chase_plan, now, live_at, resume_s) -> bool``.
"""

from __future__ import annotations

import inspect
import math
from collections.abc import Iterable

import numpy as np

from coordination.deciders import (
    CLAIM_HOLD_S,
    CLAIM_ORDER_S,
    HANDOVER_MARGIN_S,
    HANDOVER_RATIO,
    INCUMBENT_DEFENDER,
    KEEPER_SIGMA_WEIGHT,
    KEEPS_CLAIM,
    configured_decider,
    make_forecast,
    make_stay_bonus,
)
from coordination.fast import codes, jit
from coordination.fast.roles import T_EPSILON, T_LAMBDA, incumbent_claim, tiered_claim
from coordination.roles import Candidate

K_NUMBER, K_CHASE_TIME, K_CALLING, K_BALL_DISTANCE, K_SIGMA, K_BONUS, K_CLAIM_AGE = range(7)
N_CANDIDATE = 7
D_CODE, D_STAY_BONUS, D_FORECAST_SIGMA, D_HANDOVER_MARGIN = 0, 1, 2, 3
D_KEEPER_SIGMA, D_HANDOVER_RATIO, D_CLAIM_HOLD, D_CLAIM_ORDER = 4, 5, 6, 7

SEED, NEAREST, STAY_BONUS = codes.SEED, codes.NEAREST, codes.STAY_BONUS
FORECAST, KEEPER = codes.FORECAST, codes.KEEPER
KEEPS_CLAIM_CODES = frozenset(codes.DECIDER_CODES[n] for n in KEEPS_CLAIM)
INCUMBENT_DEFENDER_CODES = frozenset(codes.DECIDER_CODES[n] for n in INCUMBENT_DEFENDER)
# The registry builds 'stay_bonus' and 'forecast' with their factories' defaults.
_STAY_BONUS_S = inspect.signature(make_stay_bonus).parameters["bonus_s"].default
_FORECAST_SIGMA = inspect.signature(make_forecast).parameters["sigma_weight"].default


def pack_candidate(c: Candidate) -> np.ndarray:
    return np.array(
        [float(c.player_number), c.chase_time, 1.0 if c.calling else 0.0, c.ball_distance,
         c.chase_sigma, c.lined_up_bonus, c.claim_age]
    )  # fmt: skip


def pack_candidates(cs: Iterable[Candidate]) -> np.ndarray:
    rows = [pack_candidate(c) for c in cs]
    if not rows:
        return np.empty((0, N_CANDIDATE))
    return np.stack(rows)


def pack_decider(
    name: str, *, handover_margin_s: float = HANDOVER_MARGIN_S,
    handover_ratio: float = HANDOVER_RATIO, claim_hold_s: float = CLAIM_HOLD_S,
    claim_order_s: float = CLAIM_ORDER_S,
) -> np.ndarray:  # fmt: skip
    """The decider ``configured_decider`` would build, as numbers (its checks run first)."""
    configured_decider(name, handover_margin_s=handover_margin_s, handover_ratio=handover_ratio,
                       claim_hold_s=claim_hold_s, claim_order_s=claim_order_s)  # fmt: skip
    return np.array(
        [float(codes.DECIDER_CODES[name]), _STAY_BONUS_S, _FORECAST_SIGMA, handover_margin_s,
         KEEPER_SIGMA_WEIGHT, handover_ratio, claim_hold_s, claim_order_s]
    )  # fmt: skip


@jit
def _claims(mates: np.ndarray, column: int) -> np.ndarray:
    """(number, ``column``, calling) rows for ``fast.roles``."""
    n = mates.shape[0]
    out = np.empty((n, 3))
    for i in range(n):
        out[i, 0] = mates[i, K_NUMBER]
        out[i, 1] = mates[i, column]
        out[i, 2] = mates[i, K_CALLING]
    return out


@jit
def seed(
    decider: np.ndarray, me: np.ndarray, mates: np.ndarray, was_chasing: bool,
    thresholds: np.ndarray,
) -> bool:  # fmt: skip
    """``coordination.roles.decide_chaser`` (the 'seed' decider)."""
    return tiered_claim(me[K_NUMBER], me[K_CHASE_TIME], _claims(mates, K_CHASE_TIME),
                        was_chasing, thresholds)  # fmt: skip


@jit
def _least(number: float, value: float, mates: np.ndarray, column: int, bonus: float) -> bool:
    """``deciders._least((number, value), others)``, tuple order, the others' values from
    ``mates[:, column]``, ``bonus`` off for those calling."""
    if not value < math.inf:
        return False
    for i in range(mates.shape[0]):
        v = mates[i, column]
        if mates[i, K_CALLING] != 0.0:
            v = v - bonus
        if value != v:
            if not value < v:
                return False
        elif not -number < -mates[i, K_NUMBER]:
            return False
    return True


@jit
def nearest_chases(
    decider: np.ndarray, me: np.ndarray, mates: np.ndarray, was_chasing: bool,
    thresholds: np.ndarray,
) -> bool:  # fmt: skip
    """``coordination.deciders.nearest_chases``."""
    return _least(me[K_NUMBER], me[K_BALL_DISTANCE], mates, K_BALL_DISTANCE, 0.0)


@jit
def stay_bonus(
    decider: np.ndarray, me: np.ndarray, mates: np.ndarray, was_chasing: bool,
    thresholds: np.ndarray,
) -> bool:  # fmt: skip
    """The registry's 'stay_bonus' decider (``make_stay_bonus``)."""
    bonus = decider[D_STAY_BONUS]
    mine = me[K_CHASE_TIME] - bonus if was_chasing else me[K_CHASE_TIME]
    return _least(me[K_NUMBER], mine, mates, K_CHASE_TIME, bonus)


@jit
def _forecast_rule(
    sigma_weight: float, me: np.ndarray, mates: np.ndarray, was: bool, th: np.ndarray,
    bonus: bool,
) -> bool:  # fmt: skip
    n = mates.shape[0]
    others = np.empty((n, 3))
    for i in range(n):
        v = mates[i, K_CHASE_TIME] if bonus else mates[i, K_CHASE_TIME] + mates[i, K_BONUS]
        if mates[i, K_CALLING] != 0.0:
            v2 = v - sigma_weight * mates[i, K_SIGMA]
            v = v2 if v2 > 0.0 else 0.0
        others[i, 0] = mates[i, K_NUMBER]
        others[i, 1] = v
        others[i, 2] = mates[i, K_CALLING]
    mine = me[K_CHASE_TIME] if bonus else me[K_CHASE_TIME] + me[K_BONUS]
    return incumbent_claim(me[K_NUMBER], mine, others, was, th)


@jit
def forecast(
    decider: np.ndarray, me: np.ndarray, mates: np.ndarray, was_chasing: bool,
    thresholds: np.ndarray,
) -> bool:  # fmt: skip
    """The registry's 'forecast' decider (``make_forecast``)."""
    sw = decider[D_FORECAST_SIGMA]
    now = _forecast_rule(sw, me, mates, was_chasing, thresholds, True)
    if now == was_chasing:
        return now
    any_callers = False
    higher_caller = False
    for i in range(mates.shape[0]):
        if mates[i, K_CALLING] != 0.0:
            any_callers = True
            if mates[i, K_NUMBER] > me[K_NUMBER]:
                higher_caller = True
    if not now and higher_caller:
        return False
    if now and not any_callers:
        return True
    if _forecast_rule(sw, me, mates, was_chasing, thresholds, False) == now:
        return now
    return was_chasing


@jit
def _newer(b: float, a: float, order_s: float) -> int:
    """``deciders._newer``: 1 True, 0 False, -1 None."""
    if a == b:
        return -1
    if math.isinf(a) or math.isinf(b) or abs(a - b) > order_s:
        return 1 if b < a else 0
    return -1


@jit
def _beats(nb: float, tb: float, na: float, ta: float, lambda_: float, newer: int) -> bool:
    """``deciders._beats((nb, tb), (na, ta), lambda_, newer)`` (``newer`` as ``_newer``)."""
    if tb < ta - lambda_:
        return True
    if abs(ta - tb) > lambda_:
        return False
    return newer == 1 if newer >= 0 else nb > na


@jit
def keeper(
    decider: np.ndarray, me: np.ndarray, mates: np.ndarray, was_chasing: bool,
    thresholds: np.ndarray,
) -> bool:  # fmt: skip
    """The decider ``configured_decider('keeper', ...)`` builds (``make_keeper``)."""
    if not me[K_CHASE_TIME] < math.inf:
        return False
    number = me[K_NUMBER]
    mine = me[K_CHASE_TIME] + me[K_BONUS]
    n = mates.shape[0]
    if was_chasing:
        for i in range(n):
            if mates[i, K_CALLING] != 0.0:
                t = mates[i, K_CHASE_TIME] + mates[i, K_BONUS]
                newer = _newer(mates[i, K_CLAIM_AGE], me[K_CLAIM_AGE], decider[D_CLAIM_ORDER])
                if _beats(mates[i, K_NUMBER], t, number, mine, thresholds[T_LAMBDA], newer):
                    return False
        return True
    best = math.inf
    found = False
    for i in range(n):
        if mates[i, K_CALLING] == 0.0:
            t = mates[i, K_CHASE_TIME] + mates[i, K_BONUS]
            if not found:
                best, found = t, True
            elif t < best:
                best = t
    least = mine if mine < best else best
    if mine - least >= thresholds[T_EPSILON]:
        return False
    margin, sw = decider[D_HANDOVER_MARGIN], decider[D_KEEPER_SIGMA]
    ratio, hold = decider[D_HANDOVER_RATIO], decider[D_CLAIM_HOLD]
    for i in range(n):
        if mates[i, K_CALLING] != 0.0:
            t = mates[i, K_CHASE_TIME] + mates[i, K_BONUS]
            s = mates[i, K_SIGMA]
            if not (mine < t - margin - sw * s and mine < ratio * t
                    and mates[i, K_CLAIM_AGE] >= hold):  # fmt: skip
                return False
    return True


@jit
def decide(
    decider: np.ndarray, me: np.ndarray, mates: np.ndarray, was_chasing: bool,
    thresholds: np.ndarray,
) -> bool:  # fmt: skip
    """The configured decider ``decider`` (``pack_decider``) on ``me`` and ``mates``."""
    code = int(decider[D_CODE])
    if code == SEED:
        return seed(decider, me, mates, was_chasing, thresholds)
    if code == NEAREST:
        return nearest_chases(decider, me, mates, was_chasing, thresholds)
    if code == STAY_BONUS:
        return stay_bonus(decider, me, mates, was_chasing, thresholds)
    if code == FORECAST:
        return forecast(decider, me, mates, was_chasing, thresholds)
    if code == KEEPER:
        return keeper(decider, me, mates, was_chasing, thresholds)
    raise ValueError("unknown decider code")


@jit
def takeover_held(
    since: float, now: float, claims: bool, called: bool, hold_s: float
) -> tuple[float, bool]:
    """``coordination.deciders.takeover_held``."""
    if not claims:
        return math.inf, False
    if not called:
        return math.inf, True
    since = now if now < since else since
    return since, now - since >= hold_s


@jit
def resumes_claim(
    was_claim: bool, known: bool, chase_plan: bool, now: float, live_at: float, resume_s: float
) -> bool:
    """``coordination.deciders.resumes_claim``."""
    return was_claim and known and not chase_plan and now - live_at <= resume_s
