"""Compiled copies of ``coordination.teammates`` and of what ``coordination.brain.mates``
reads from a heard teammate (``Heard``, ``Heard.predicted``).

Messages are ``coordination.fast.messages.pack_message`` arrays (``M_*``). Packed:
``pack_prediction_params(PredictionParams) -> [chase_sigma0_s, chase_sigma_growth,
position_sigma0_m, position_sigma_growth_mps]`` (``Q_*``); robots:
``fast.chase_time.pack_robot_config``. A ball that may be unknown is ``(known, bx, by)``.

Kernels (ValueError as the reference):

- ``reported_ball(msg) -> (seen, x, y)``: (False, 0.0, 0.0) for the reference's None.
- ``predicted_pose(msg, age_s) -> (x, y, theta)``
- ``predicted_chase_time(msg, age_s, px, py, pth, known, bx, by, gx, gy, robot) -> float``
- ``chase_sigma(params, age_s) -> float``
- ``predict(msg, heard_at, now, known, bx, by, gx, gy, robot, params) -> (age_s, x, y,
  theta, chase_time_s, chase_sigma_s, position_sigma_m)``: ``Prediction``'s numbers.
- ``dead_period_s(base_s, keep_alive_s) -> float``
- ``is_alive(number, heard_at, now, active, dead_after_s) -> bool`` (``active``: int64 array)
- ``claim_age(now, called_at) -> float``: ``brain.mates._claim_age``.
- ``heard(msg, at, called_at) -> (ball_x, ball_y, chase_time, ball_distance, claim_age,
  distance_to_own_goal, x, y)``: what ``Heard(msg, at, called_at)`` works out (its
  ``chaser`` Candidate has sigma 0, bonus 0; its ``called_at`` is inf unless ``calling``).
- ``heard_predicted(msg, at, called_at, now, known, bx, by, opp_x, opp_y,
  own_x, own_y, robot, params, lined_up_bonus_s) -> (x, y, chase_time, ball_distance,
  chase_sigma, lined_up_bonus, claim_age, distance_to_own_goal)``: the position, chaser
  Candidate and DefenderCandidate of ``heard.predicted(now, ball, ...)``; ``called_at`` is
  the Heard's (already inf when it does not call).
"""

from __future__ import annotations

import math

import numpy as np

from coordination.fast import jit
from coordination.fast.chase_time import R_GET_UP, chase_time, pack_chase_params
from coordination.fast.mathops import dist2, hypot
from coordination.fast.messages import (
    M_BALL_SEEN,
    M_BALL_X,
    M_BALL_Y,
    M_CALLING,
    M_CHASE,
    M_FALLEN,
    M_HAS_TARGET,
    M_LINED_UP,
    M_OWN_GOAL,
    M_TARGET_X,
    M_TARGET_Y,
    M_THETA,
    M_WALK_SPEED,
    M_X,
    M_Y,
)
from coordination.teammates import _TRAVEL_ONLY, PredictionParams

Q_CHASE_SIGMA0, Q_CHASE_GROWTH, Q_POSITION_SIGMA0, Q_POSITION_GROWTH = 0, 1, 2, 3
_TRAVEL = pack_chase_params(_TRAVEL_ONLY)


def pack_prediction_params(p: PredictionParams) -> np.ndarray:
    return np.array([p.chase_sigma0_s, p.chase_sigma_growth, p.position_sigma0_m,
                     p.position_sigma_growth_mps])  # fmt: skip


@jit
def reported_ball(msg: np.ndarray) -> tuple[bool, float, float]:
    """``coordination.teammates.reported_ball``."""
    if msg[M_BALL_SEEN] == 0.0:
        return False, 0.0, 0.0
    x, y, th = msg[M_X], msg[M_Y], msg[M_THETA]
    bx, by = msg[M_BALL_X], msg[M_BALL_Y]
    c, s = math.cos(th), math.sin(th)
    return True, x + c * bx - s * by, y + s * bx + c * by


@jit
def predicted_pose(msg: np.ndarray, age_s: float) -> tuple[float, float, float]:
    """``coordination.teammates.predicted_pose``."""
    if not age_s >= 0.0:
        raise ValueError("age_s must be >= 0")
    x, y, th = msg[M_X], msg[M_Y], msg[M_THETA]
    if msg[M_HAS_TARGET] == 0.0 or msg[M_FALLEN] != 0.0:
        return (x, y, th)
    tx, ty = msg[M_TARGET_X], msg[M_TARGET_Y]
    gap = hypot(tx - x, ty - y)
    walk = msg[M_WALK_SPEED] * age_s
    step = walk if walk < gap else gap
    if step <= 0.0:
        return (x, y, th)
    return (x + (tx - x) * step / gap, y + (ty - y) * step / gap, th)


@jit
def predicted_chase_time(
    msg: np.ndarray, age_s: float, px: float, py: float, pth: float, known: bool, bx: float,
    by: float, gx: float, gy: float, robot: np.ndarray,
) -> float:  # fmt: skip
    """``coordination.teammates.predicted_chase_time`` (``known`` False: ``ball`` None)."""
    if not known or not math.isfinite(msg[M_CHASE]):
        return math.inf
    seen, ax, ay = reported_ball(msg)
    if not seen:
        ax, ay = bx, by
    now_s = chase_time(px, py, pth, ax, ay, gx, gy, False, 0, robot, _TRAVEL)
    then_s = chase_time(msg[M_X], msg[M_Y], msg[M_THETA], ax, ay, gx, gy, False, 0, robot,
                        _TRAVEL)  # fmt: skip
    ct = msg[M_CHASE] + (now_s - then_s)
    if msg[M_FALLEN] != 0.0:
        up = robot[R_GET_UP]
        ct -= up if up < age_s else age_s
    return ct if ct > 0.0 else 0.0


@jit
def chase_sigma(params: np.ndarray, age_s: float) -> float:
    """``coordination.teammates.chase_sigma``."""
    return params[Q_CHASE_SIGMA0] + params[Q_CHASE_GROWTH] * age_s


@jit
def predict(
    msg: np.ndarray, heard_at: float, now: float, known: bool, bx: float, by: float,
    gx: float, gy: float, robot: np.ndarray, params: np.ndarray,
) -> tuple[float, float, float, float, float, float, float]:  # fmt: skip
    """``coordination.teammates.predict``: (age_s, x, y, theta, chase_time_s,
    chase_sigma_s, position_sigma_m)."""
    d = now - heard_at
    age = d if d > 0.0 else 0.0
    x, y, th = predicted_pose(msg, age)
    ct = predicted_chase_time(msg, age, x, y, th, known, bx, by, gx, gy, robot)
    pos_sigma = params[Q_POSITION_SIGMA0] + params[Q_POSITION_GROWTH] * age
    return age, x, y, th, ct, chase_sigma(params, age), pos_sigma


@jit
def dead_period_s(base_s: float, keep_alive_s: float) -> float:
    """``coordination.teammates.dead_period_s``."""
    if not keep_alive_s < math.inf:
        return base_s
    twice = 2.0 * keep_alive_s
    return twice if twice > base_s else base_s


@jit
def is_alive(
    number: int, heard_at: float, now: float, active: np.ndarray, dead_after_s: float
) -> bool:
    """``coordination.teammates.is_alive`` (``active``: the listed player numbers)."""
    if not dead_after_s >= 0.0:
        raise ValueError("dead_after_s must be >= 0")
    listed = False
    for i in range(active.shape[0]):
        if active[i] == number:
            listed = True
    return listed and now - heard_at <= dead_after_s


@jit
def claim_age(now: float, called_at: float) -> float:
    """``coordination.brain.mates._claim_age``."""
    if not math.isfinite(called_at):
        return math.inf
    d = now - called_at
    return d if d > 0.0 else 0.0


@jit
def heard(
    msg: np.ndarray, at: float, called_at: float
) -> tuple[float, float, float, float, float, float, float, float]:
    """``coordination.brain.mates.Heard(msg, at, called_at)``: (ball_x, ball_y, chase_time,
    ball_distance, claim_age, distance_to_own_goal, x, y)."""
    called = called_at if msg[M_CALLING] != 0.0 else math.inf
    x, y, th = msg[M_X], msg[M_Y], msg[M_THETA]
    bx, by = msg[M_BALL_X], msg[M_BALL_Y]
    c, s = math.cos(th), math.sin(th)
    distance = hypot(bx, by) if msg[M_BALL_SEEN] != 0.0 else math.inf
    return (x + c * bx - s * by, y + s * bx + c * by, msg[M_CHASE], distance,
            claim_age(at, called), msg[M_OWN_GOAL], x, y)  # fmt: skip


@jit
def heard_predicted(
    msg: np.ndarray, at: float, called_at: float, now: float, known: bool, bx: float,
    by: float, opp_x: float, opp_y: float, own_x: float, own_y: float, robot: np.ndarray,
    params: np.ndarray, lined_up_bonus_s: float,
) -> tuple[float, float, float, float, float, float, float, float]:  # fmt: skip
    """``coordination.brain.mates.Heard.predicted`` (the lazy ``Predicted``): (x, y,
    chase_time, ball_distance, chase_sigma, lined_up_bonus, claim_age,
    distance_to_own_goal); the DefenderCandidate's claim is the Heard's."""
    d = now - at
    age = d if d > 0.0 else 0.0
    x, y, th = predicted_pose(msg, age)
    ct = predicted_chase_time(msg, age, x, y, th, known, bx, by, opp_x, opp_y, robot)
    distance = hypot(bx - x, by - y) if known else math.inf
    bonus = lined_up_bonus_s if msg[M_LINED_UP] != 0.0 else 0.0
    return (x, y, ct, distance, chase_sigma(params, age), bonus, claim_age(now, called_at),
            dist2(x, y, own_x, own_y))  # fmt: skip
