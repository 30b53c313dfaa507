"""Compiled copies of ``coordination.roles``' decisions.

Packed: ``pack_thresholds(Thresholds) -> [epsilon, delta, lambda_]`` (``T_EPSILON``,
``T_DELTA``, ``T_LAMBDA``). A list of claims (``(player number, value, claiming)`` per
teammate, or the ``DefenderCandidate`` list) is one float64 array of shape (n, 3): columns
``C_NUMBER``, ``C_VALUE``, ``C_CLAIMING`` (1.0 / 0.0); ``pack_claims`` makes it.

Kernels (ValueError as the reference for negative or NaN values, repeated numbers):

- ``tiered_claim(number, value, others, holding, thresholds) -> bool``: ``roles._claim``
  (``tiered_claim``, ``decide_chaser``, ``decide_defender`` on plain values).
- ``decide_defender(number, distance_to_own_goal, mates, was_defending, thresholds)
  -> bool``: ``roles.decide_defender`` (``me.claims_defender`` is not read by it).
- ``incumbent_claim(number, value, others, holding, thresholds) -> bool``.
"""

from __future__ import annotations

import math
from collections.abc import Iterable

import numpy as np

from coordination.fast import jit
from coordination.roles import Thresholds

T_EPSILON, T_DELTA, T_LAMBDA = 0, 1, 2
C_NUMBER, C_VALUE, C_CLAIMING = 0, 1, 2


def pack_thresholds(t: Thresholds) -> np.ndarray:
    return np.array([t.epsilon, t.delta, t.lambda_])


def pack_claims(claims: Iterable[tuple[int, float, bool]]) -> np.ndarray:
    """(player number, value, claiming) per robot as an (n, 3) array."""
    rows = [(float(n), float(v), 1.0 if c else 0.0) for n, v, c in claims]
    return np.array(rows, dtype=np.float64).reshape(len(rows), 3)


@jit
def tiered_claim(
    number: int, value: float, others: np.ndarray, holding: bool, thresholds: np.ndarray
) -> bool:
    """``coordination.roles._claim(number, value, others, holding, thresholds)``."""
    if not value >= 0.0:
        raise ValueError("metric value must be >= 0")
    best = value
    n = others.shape[0]
    for i in range(n):
        v = others[i, C_VALUE]
        if not v >= 0.0:
            raise ValueError("metric value must be >= 0")
        if v < best:
            best = v
    for i in range(n):
        if others[i, C_NUMBER] == number:
            raise ValueError("player numbers must be unique")
        for j in range(i + 1, n):
            if others[i, C_NUMBER] == others[j, C_NUMBER]:
                raise ValueError("player numbers must be unique")
    if value == math.inf:
        return False
    gap = value - best
    callers = False
    beats_all = True
    lambda_ = thresholds[T_LAMBDA]
    for i in range(n):
        if others[i, C_CLAIMING] != 0.0 and others[i, C_NUMBER] > number:
            callers = True
            if not value < others[i, C_VALUE] - lambda_:
                beats_all = False
    if not callers:
        return gap < thresholds[T_EPSILON] or (holding and gap < thresholds[T_DELTA])
    return beats_all


@jit
def decide_defender(
    number: int, distance_to_own_goal: float, mates: np.ndarray, was_defending: bool,
    thresholds: np.ndarray,
) -> bool:  # fmt: skip
    """``coordination.roles.decide_defender(DefenderCandidate(number, distance, _), mates,
    was_defending=..., thresholds=...)``, ``mates`` as (number, distance, claims) rows."""
    return tiered_claim(number, distance_to_own_goal, mates, was_defending, thresholds)


@jit
def incumbent_claim(
    number: int, value: float, others: np.ndarray, holding: bool, thresholds: np.ndarray
) -> bool:
    """``coordination.roles.incumbent_claim(number, value, others, holding=...,
    thresholds=...)``."""
    n = others.shape[0]
    ok = value >= 0.0
    if ok:
        for i in range(n):
            if not others[i, C_VALUE] >= 0.0:
                ok = False
                break
    if not ok:
        raise ValueError("metric values must be >= 0")
    if value == math.inf:
        return False
    callers = False
    beats_all = True
    lambda_ = thresholds[T_LAMBDA]
    for i in range(n):
        if others[i, C_CLAIMING] != 0.0 and (others[i, C_NUMBER] > number or not holding):
            callers = True
            if not value < others[i, C_VALUE] - lambda_:
                beats_all = False
    if callers:
        return beats_all
    best = value
    for i in range(n):
        if others[i, C_VALUE] < best:
            best = others[i, C_VALUE]
    gap = value - best
    return gap < thresholds[T_EPSILON] or (holding and gap < thresholds[T_DELTA])
