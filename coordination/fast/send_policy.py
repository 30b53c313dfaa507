"""Compiled copies of ``coordination.send_policy``: every registered policy's verdict,
``budget_pace_s`` and ``keep_alive_s``.

Packed: ``pack_send_params(SendParams) -> [ball_moved_m, pose_moved_m, event_fraction,
keep_alive_fraction, keep_alive_s, window]`` (``SP_*``). A ``Said`` is a float64 array of
``N_SAID``: ``SAID_ROLE`` (any int code of the role name, the same table for both Saids),
``SAID_CALLING``, ``SAID_SLOT``, ``SAID_HAS_BALL`` (ball not None), ``SAID_BALL_X``,
``SAID_BALL_Y``, ``SAID_POSE_X``, ``SAID_POSE_Y`` (``pack_said``). Policies and reasons are
``coordination.fast.codes.POLICY_CODES`` / ``REASON_CODES``.

Kernels:

- ``send(policy, now, sent_at, has_last, last, current, conflict, budget_left,
  seconds_left, senders, min_interval_s, params) -> (send, reason)``:
  ``get_send_policy(name)(SendInputs(...), params)`` as (``Verdict.send``, reason code);
  ``sent_at`` float64 array oldest first, ``has_last`` False for ``last`` None.
- ``budget_pace_s(budget_left, seconds_left, senders) -> float``
- ``keep_alive_s(pace, params) -> float``
- ``event_reason(has_last, last, current, conflict, params) -> reason code``
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from coordination.fast import codes, jit
from coordination.fast.mathops import dist2, pymax
from coordination.send_policy import URGENT_REASONS, Said, SendParams

SP_BALL_MOVED, SP_POSE_MOVED, SP_EVENT_FRACTION, SP_KEEP_ALIVE_FRACTION = 0, 1, 2, 3
SP_KEEP_ALIVE, SP_WINDOW = 4, 5
SAID_ROLE, SAID_CALLING, SAID_SLOT, SAID_HAS_BALL = 0, 1, 2, 3
SAID_BALL_X, SAID_BALL_Y, SAID_POSE_X, SAID_POSE_Y = 4, 5, 6, 7
N_SAID = 8

_R = codes.REASON_CODES
NONE, PACE, RATE, FIRST, CLAIM = _R[""], _R["pace"], _R["rate"], _R["first"], _R["claim"]
ROLE, CONFLICT, BALL, POSE, KEEP_ALIVE = (
    _R["role"], _R["conflict"], _R["ball"], _R["pose"], _R["keep_alive"],
)  # fmt: skip
_URGENT = np.array([_R[r] for r in URGENT_REASONS], dtype=np.int64)
_EVEN, _GREEDY, _EVENT, _URGENT_POLICY = codes.EVEN, codes.GREEDY, codes.EVENT, codes.URGENT


def pack_send_params(p: SendParams) -> np.ndarray:
    return np.array([p.ball_moved_m, p.pose_moved_m, p.event_fraction, p.keep_alive_fraction,
                     p.keep_alive_s, float(p.window)])  # fmt: skip


def pack_said(s: Said, role_code: Callable[[str], int]) -> np.ndarray:
    """``s`` as numbers, its role coded by ``role_code``."""
    bx, by = s.ball if s.ball is not None else (0.0, 0.0)
    return np.array([float(role_code(s.role)), float(s.calling), float(s.slot),
                     float(s.ball is not None), bx, by, *s.pose])  # fmt: skip


@jit
def budget_pace_s(budget_left: float, seconds_left: float, senders: int) -> float:
    """``coordination.send_policy.budget_pace_s``."""
    if budget_left == math.inf:
        return 0.0
    if budget_left <= 0:
        return math.inf
    if seconds_left <= 0.0:
        return 0.0
    return max(1, senders) * seconds_left / budget_left


@jit
def keep_alive_s(pace: float, params: np.ndarray) -> float:
    """``coordination.send_policy.keep_alive_s``."""
    return pymax(params[SP_KEEP_ALIVE], params[SP_KEEP_ALIVE_FRACTION] * pace)


@jit
def event_reason(
    has_last: bool, last: np.ndarray, current: np.ndarray, conflict: bool, params: np.ndarray
) -> int:
    """``coordination.send_policy.event_reason``, as a reason code."""
    if not has_last:
        return FIRST
    if (current[SAID_CALLING] != 0.0) != (last[SAID_CALLING] != 0.0):
        return CLAIM
    if current[SAID_ROLE] != last[SAID_ROLE] or current[SAID_SLOT] != last[SAID_SLOT]:
        return ROLE
    if conflict:
        return CONFLICT
    cur_ball, last_ball = current[SAID_HAS_BALL] != 0.0, last[SAID_HAS_BALL] != 0.0
    if cur_ball != last_ball:
        return BALL
    if cur_ball and last_ball:
        moved = dist2(current[SAID_BALL_X], current[SAID_BALL_Y], last[SAID_BALL_X],
                      last[SAID_BALL_Y])  # fmt: skip
        if moved > params[SP_BALL_MOVED]:
            return BALL
    walked = dist2(current[SAID_POSE_X], current[SAID_POSE_Y], last[SAID_POSE_X],
                   last[SAID_POSE_Y])  # fmt: skip
    if walked > params[SP_POSE_MOVED]:
        return POSE
    return NONE


@jit
def _event(
    now: float, sent_at: np.ndarray, has_last: bool, last: np.ndarray, current: np.ndarray,
    conflict: bool, budget_left: float, seconds_left: float, senders: int,
    min_interval_s: float, params: np.ndarray, urgent: bool,
) -> tuple[bool, int]:  # fmt: skip
    if budget_left <= 0:
        return False, NONE
    m = sent_at.shape[0]
    since = now - sent_at[m - 1] if m > 0 else math.inf
    if since < min_interval_s:
        return False, NONE
    pace = budget_pace_s(budget_left, seconds_left, senders)
    reason = event_reason(has_last, last, current, conflict, params)
    if urgent and since >= params[SP_EVENT_FRACTION] * pace:
        for r in _URGENT:
            if reason == r:
                return True, reason
    k = int(params[SP_WINDOW])
    if m >= k and now - sent_at[m - k] < k * pace:
        return False, NONE
    if reason != NONE and since >= params[SP_EVENT_FRACTION] * pace:
        return True, reason
    if since >= keep_alive_s(pace, params):
        return True, KEEP_ALIVE
    return False, NONE


@jit
def send(
    policy: int, now: float, sent_at: np.ndarray, has_last: bool, last: np.ndarray,
    current: np.ndarray, conflict: bool, budget_left: float, seconds_left: float,
    senders: int, min_interval_s: float, params: np.ndarray,
) -> tuple[bool, int]:  # fmt: skip
    """The verdict of the send policy ``policy`` (a code): (send, reason code)."""
    if policy == _EVENT or policy == _URGENT_POLICY:
        return _event(now, sent_at, has_last, last, current, conflict, budget_left,
                      seconds_left, senders, min_interval_s, params, policy == _URGENT_POLICY)  # fmt: skip
    if policy != _EVEN and policy != _GREEDY:
        raise ValueError("unknown send policy code")
    if budget_left <= 0:
        return False, NONE
    m = sent_at.shape[0]
    since = now - sent_at[m - 1] if m > 0 else math.inf
    if policy == _GREEDY:
        return (True, RATE) if since >= min_interval_s else (False, NONE)
    if since >= pymax(min_interval_s, budget_pace_s(budget_left, seconds_left, senders)):
        return True, PACE
    return False, NONE
