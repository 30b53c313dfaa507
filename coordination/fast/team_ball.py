"""Compiled copy of ``coordination.team_ball.fuse``.

Sightings are a float64 (n, 5) array, one row per ``Sighting``: ``S_NUMBER``, ``S_X``,
``S_Y``, ``S_AGE``, ``S_DISTANCE`` (``pack_sightings``). ``pack_team_ball_params(
TeamBallParams) -> [sigma0_m, sigma_per_m, roll_mps, gate_m, max_age_s]`` (``B_*``).

Kernels:

- ``sighting_sigma(distance_m, age_s, params) -> float``
- ``fuse(sightings, params) -> (found, x, y, age_s, sigma_m, kept)``: ``found`` False for the
  reference's None (the rest then zero / empty); ``kept`` a bool (n,) array, True for the
  rows whose player numbers are ``TeamBall.contributors``.
"""

from __future__ import annotations

import math
from collections.abc import Iterable

import numpy as np

from coordination.fast import jit
from coordination.fast.mathops import dist2, hypot, pypow
from coordination.team_ball import Sighting, TeamBallParams

S_NUMBER, S_X, S_Y, S_AGE, S_DISTANCE = 0, 1, 2, 3, 4
B_SIGMA0, B_SIGMA_PER_M, B_ROLL, B_GATE, B_MAX_AGE = 0, 1, 2, 3, 4


def pack_team_ball_params(p: TeamBallParams) -> np.ndarray:
    return np.array([p.sigma0_m, p.sigma_per_m, p.roll_mps, p.gate_m, p.max_age_s])


def pack_sightings(sightings: Iterable[Sighting]) -> np.ndarray:
    rows = [(float(s.player_number), *s.position, s.age_s, s.distance_m) for s in sightings]
    return np.array(rows, dtype=np.float64).reshape(len(rows), 5)


@jit
def sighting_sigma(distance_m: float, age_s: float, params: np.ndarray) -> float:
    """``coordination.team_ball.sighting_sigma``."""
    return params[B_SIGMA0] + params[B_SIGMA_PER_M] * distance_m + params[B_ROLL] * age_s


@jit
def fuse(
    sightings: np.ndarray, params: np.ndarray
) -> tuple[bool, float, float, float, float, np.ndarray]:
    """``coordination.team_ball.fuse`` (see the module docstring)."""
    n = sightings.shape[0]
    kept = np.zeros(n, dtype=np.bool_)
    usable = np.zeros(n, dtype=np.bool_)
    sigma = np.zeros(n)
    anchor = -1
    for i in range(n):
        age = sightings[i, S_AGE]
        if not (0.0 <= age <= params[B_MAX_AGE]):
            continue
        if not (math.isfinite(sightings[i, S_X]) and math.isfinite(sightings[i, S_Y])):
            continue
        usable[i] = True
        sigma[i] = sighting_sigma(sightings[i, S_DISTANCE], age, params)
        if anchor < 0 or _before(sigma[i], age, sightings[i, S_NUMBER], sigma[anchor],
                                 sightings[anchor, S_AGE], sightings[anchor, S_NUMBER]):  # fmt: skip
            anchor = i
    if anchor < 0:
        return False, 0.0, 0.0, 0.0, 0.0, kept
    ax, ay, sa = sightings[anchor, S_X], sightings[anchor, S_Y], sigma[anchor]
    for i in range(n):
        if usable[i]:
            gate = params[B_GATE] + 2.0 * hypot(sigma[i], sa)
            kept[i] = dist2(sightings[i, S_X], sightings[i, S_Y], ax, ay) <= gate
    # sum() in CPython 3.11: 0 + the first, then one float addition after another.
    total = 0.0
    sx = 0.0
    sy = 0.0
    age_min = math.inf
    first = True
    for i in range(n):
        if kept[i]:
            w = 1.0 / pypow(sigma[i], 2.0)
            total += w
            sx += w * sightings[i, S_X]
            sy += w * sightings[i, S_Y]
            if first or sightings[i, S_AGE] < age_min:
                age_min = sightings[i, S_AGE]
                first = False
    return True, sx / total, sy / total, age_min, 1.0 / math.sqrt(total), kept


@jit
def _before(s1: float, a1: float, n1: float, s2: float, a2: float, n2: float) -> bool:
    """(s1, a1, n1) < (s2, a2, n2) as Python orders tuples."""
    if s1 != s2:
        return s1 < s2
    if a1 != a2:
        return a1 < a2
    return n1 < n2
