"""A ``TeamMessage`` as numbers, for the compiled copies; later also what the wire does to
it (``coordination.messages.encode`` then ``decode``).

``pack_message(TeamMessage, role_code=...) -> float64 (N_MESSAGE,)``, fields at
``M_NUMBER``, ``M_TEAM``, ``M_X``, ``M_Y``, ``M_THETA``, ``M_BALL_X``, ``M_BALL_Y`` (robot
frame), ``M_BALL_AGE``, ``M_BALL_SEEN``, ``M_CHASE``, ``M_OWN_GOAL`` (distance to own goal),
``M_ROLE`` (an int code: by default the wire's ``ROLE_CODES``), ``M_CALLING``, ``M_FALLEN``,
``M_SEQUENCE``, ``M_HAS_TARGET`` (``target_field`` is not None), ``M_TARGET_X``,
``M_TARGET_Y``, ``M_WALK_SPEED``, ``M_LINED_UP``, ``M_SLOT``; flags as 1.0 / 0.0.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from coordination.messages import TeamMessage, role_code

(M_NUMBER, M_TEAM, M_X, M_Y, M_THETA, M_BALL_X, M_BALL_Y, M_BALL_AGE, M_BALL_SEEN, M_CHASE,
 M_OWN_GOAL, M_ROLE, M_CALLING, M_FALLEN, M_SEQUENCE, M_HAS_TARGET, M_TARGET_X, M_TARGET_Y,
 M_WALK_SPEED, M_LINED_UP, M_SLOT) = range(21)  # fmt: skip
N_MESSAGE = 21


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
