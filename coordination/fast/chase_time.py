"""Compiled copies of ``coordination.chase_time``.

Packed configs (float64 arrays; the index constants name the fields):

- ``pack_robot_config(RobotConfig) -> [forward_speed_mps, turn_speed_radps, get_up_time_s]``
  (``R_FORWARD``, ``R_TURN``, ``R_GET_UP``).
- ``pack_chase_params(ChaseTimeParams) -> [lined_up_bonus_s, alignment_tolerance_rad,
  few_frames_penalty_s, min_ball_frames]`` (``P_BONUS``, ``P_TOLERANCE``, ``P_PENALTY``,
  ``P_MIN_FRAMES``).

Kernels:

- ``is_lined_up(rx, ry, bx, by, gx, gy, tolerance_rad) -> bool``
- ``chase_time(x, y, theta, bx, by, gx, gy, fallen, ball_frames_seen, robot, params)
  -> float`` (ValueError as the reference for negative frames or non-finite inputs).
"""

from __future__ import annotations

import math

import numpy as np

from coordination.chase_time import ChaseTimeParams, RobotConfig
from coordination.fast import jit
from coordination.fast.mathops import dist2, hypot, wrap_angle

R_FORWARD, R_TURN, R_GET_UP = 0, 1, 2
P_BONUS, P_TOLERANCE, P_PENALTY, P_MIN_FRAMES = 0, 1, 2, 3


def pack_robot_config(cfg: RobotConfig) -> np.ndarray:
    return np.array([cfg.forward_speed_mps, cfg.turn_speed_radps, cfg.get_up_time_s])


def pack_chase_params(p: ChaseTimeParams) -> np.ndarray:
    return np.array(
        [p.lined_up_bonus_s, p.alignment_tolerance_rad, p.few_frames_penalty_s,
         float(p.min_ball_frames)]
    )  # fmt: skip


@jit
def is_lined_up(
    rx: float, ry: float, bx: float, by: float, gx: float, gy: float, tolerance_rad: float
) -> bool:
    """``coordination.chase_time.is_lined_up((rx, ry), (bx, by), (gx, gy), tolerance_rad)``."""
    if dist2(rx, ry, bx, by) == 0.0 or dist2(bx, by, gx, gy) == 0.0:
        return False
    to_ball = math.atan2(by - ry, bx - rx)
    to_goal = math.atan2(gy - by, gx - bx)
    return abs(wrap_angle(to_ball - to_goal)) <= tolerance_rad


@jit
def chase_time(
    x: float, y: float, theta: float, bx: float, by: float, gx: float, gy: float,
    fallen: bool, ball_frames_seen: int, robot: np.ndarray, params: np.ndarray,
) -> float:  # fmt: skip
    """``coordination.chase_time.chase_time((x, y, theta), (bx, by), (gx, gy), fallen=...,
    ball_frames_seen=..., config=robot, params=params)``, configs packed."""
    if ball_frames_seen < 0:
        raise ValueError("ball_frames_seen must be >= 0")
    isfinite = math.isfinite
    if not isfinite(x + y + theta + bx + by + gx + gy) and not (
        isfinite(x) and isfinite(y) and isfinite(theta) and isfinite(bx) and isfinite(by)
        and isfinite(gx) and isfinite(gy)
    ):  # fmt: skip
        raise ValueError("chase_time needs finite pose, ball and goal coordinates")
    distance = hypot(bx - x, by - y)
    walk = distance / robot[R_FORWARD]
    bearing = math.atan2(by - y, bx - x) if distance > 0.0 else theta
    turn = abs(wrap_angle(bearing - theta)) / robot[R_TURN]
    total = walk + turn
    if fallen:
        total += robot[R_GET_UP]
    if ball_frames_seen < params[P_MIN_FRAMES]:
        total += params[P_PENALTY]
    if distance != 0.0 and not (bx == gx and by == gy):
        to_goal = math.atan2(gy - by, gx - bx)
        if abs(wrap_angle(bearing - to_goal)) <= params[P_TOLERANCE]:
            total -= params[P_BONUS]
    return total if total > 0.0 else 0.0
