"""A ``TeamMessage`` as numbers, for the compiled copies; later also what the wire does to
it (``coordination.messages.encode`` then ``decode``).

``pack_message(TeamMessage, role_code=...) -> float64 (N_MESSAGE,)``, fields at
``M_NUMBER``, ``M_TEAM``, ``M_X``, ``M_Y``, ``M_THETA``, ``M_BALL_X``, ``M_BALL_Y`` (robot
frame), ``M_BALL_AGE``, ``M_BALL_SEEN``, ``M_CHASE``, ``M_OWN_GOAL`` (distance to own goal),
``M_ROLE`` (an int code: by default the wire's ``ROLE_CODES``), ``M_CALLING``, ``M_FALLEN``,
``M_SEQUENCE``, ``M_HAS_TARGET`` (``target_field`` is not None), ``M_TARGET_X``,
``M_TARGET_Y``, ``M_WALK_SPEED``, ``M_LINED_UP``, ``M_SLOT``; flags as 1.0 / 0.0.

Kernel:

- ``round_trip(msg) -> (status, heard)``: what ``Decoder().decode(encode(m), team=m.team)``
  makes of a valid message ``m`` packed as ``msg`` (with the wire's role codes): status
  ``WIRE_OK`` and the decoded message packed the same way (every float rounded to float32,
  the target set: the pose's when there was none), ``WIRE_UNFIT`` where ``encode`` raises
  ValueError (a float beyond float32), ``WIRE_REFUSED`` where the decoder returns None (a
  value no robot can send: ``messages.POSITION_LIMIT_M`` and the other limits); ``heard``
  is then a copy of ``msg``.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from coordination.fast import jit
from coordination.messages import (
    DISTANCE_LIMIT_M,
    HEADING_LIMIT_RAD,
    POSITION_LIMIT_M,
    SPEED_LIMIT_MPS,
    TIME_LIMIT_S,
    TeamMessage,
    role_code,
)

(M_NUMBER, M_TEAM, M_X, M_Y, M_THETA, M_BALL_X, M_BALL_Y, M_BALL_AGE, M_BALL_SEEN, M_CHASE,
 M_OWN_GOAL, M_ROLE, M_CALLING, M_FALLEN, M_SEQUENCE, M_HAS_TARGET, M_TARGET_X, M_TARGET_Y,
 M_WALK_SPEED, M_LINED_UP, M_SLOT) = range(21)  # fmt: skip
N_MESSAGE = 21
WIRE_OK, WIRE_UNFIT, WIRE_REFUSED = 0, 1, 2
# The fields that travel as float32, in the packet's order.
_FLOATS = np.array([M_X, M_Y, M_THETA, M_BALL_X, M_BALL_Y, M_BALL_AGE, M_CHASE, M_OWN_GOAL,
                    M_TARGET_X, M_TARGET_Y, M_WALK_SPEED], dtype=np.int64)  # fmt: skip


def pack_message(msg: TeamMessage, role_code: Callable[[str], int] = role_code) -> np.ndarray:
    """``msg`` as numbers; ``role_code`` turns its role into the code kept at ``M_ROLE``."""
    out = np.zeros(N_MESSAGE)
    out[M_NUMBER], out[M_TEAM] = msg.player_number, msg.team
    out[M_X : M_THETA + 1] = msg.pose_field
    out[M_BALL_X : M_BALL_Y + 1] = msg.ball_relative
    out[M_BALL_AGE], out[M_BALL_SEEN] = msg.ball_age_s, msg.ball_seen
    out[M_CHASE], out[M_OWN_GOAL] = msg.chase_time_s, msg.distance_to_own_goal_m
    out[M_ROLE], out[M_CALLING], out[M_FALLEN] = role_code(msg.role), msg.calling, msg.fallen
    out[M_SEQUENCE] = msg.sequence
    if msg.target_field is not None:
        out[M_HAS_TARGET] = 1.0
        out[M_TARGET_X : M_TARGET_Y + 1] = msg.target_field
    out[M_WALK_SPEED], out[M_LINED_UP], out[M_SLOT] = msg.walk_speed_mps, msg.lined_up, msg.slot
    return out


@jit
def _time_ok(t: float) -> bool:
    return t == math.inf or t <= TIME_LIMIT_S


@jit
def round_trip(msg: np.ndarray) -> tuple[int, np.ndarray]:
    """``coordination.messages.encode`` then ``Decoder.decode`` (see the module docstring)."""
    out = msg.copy()
    if out[M_HAS_TARGET] == 0.0:
        out[M_HAS_TARGET] = 1.0
        out[M_TARGET_X], out[M_TARGET_Y] = out[M_X], out[M_Y]
    for i in _FLOATS:
        v = out[i]
        f = np.float64(np.float32(v))
        if math.isinf(f) and not math.isinf(v):
            return WIRE_UNFIT, msg.copy()  # struct.pack's OverflowError
        out[i] = f
    if (
        max(abs(out[M_X]), abs(out[M_Y])) > POSITION_LIMIT_M
        or abs(out[M_THETA]) > HEADING_LIMIT_RAD
        or max(abs(out[M_BALL_X]), abs(out[M_BALL_Y]), out[M_OWN_GOAL]) > DISTANCE_LIMIT_M
        or not (_time_ok(out[M_BALL_AGE]) and _time_ok(out[M_CHASE]))
        or max(abs(out[M_TARGET_X]), abs(out[M_TARGET_Y])) > POSITION_LIMIT_M
        or not 0.0 <= out[M_WALK_SPEED] <= SPEED_LIMIT_MPS
    ):
        return WIRE_REFUSED, msg.copy()
    return WIRE_OK, out
