"""The robot's team brain compiled: ``coordination.brain.playbook_brain.PlaybookBrain`` (with
``coordination.brain.mates``) on arrays, for the simulator's fast path (issue #16).

One brain's state is three arrays (``new_state``): ``sf`` (float64) and ``si`` (int64), the
fields of ``PlaybookBrain`` by the ``F_*`` and ``I_*`` indices below, and the table of the last
message heard from each teammate, ``hf`` / ``hi`` (one row per player number, ``H_*`` and
``J_*`` columns: the message's fields, when it came and when its call began). Strings (roles,
sub-roles, formation names) are int codes; the names are in a Python table
(``coordination.sim.fast.brains.Names``), which fixes the codes ``N_*`` below.

The functions follow the reference's methods (``hear``, ``decide_pre`` = the first half of
``decide`` up to the playbook's question, ``debounce`` = ``_debounced``, ``decide_post`` =
``_ready`` / ``_play`` up to the ball skills / ``_stand``, ``decide_end`` = the rest of
``_play`` and the bookkeeping, ``should_send``, ``message``, ``sent``) with the same
arithmetic in the same order, so a decision is the reference's to the last bit. A teammate is
predicted once a frame for the whole team (``W_PRED``: the robots of one bank share it when
they heard the same message; the lazy ``Predicted`` computes the same numbers). The
playbook's answer reaches ``decide_post`` as arrays (``Q_*``, ``T_*``), and the ball skills'
answers (approach, ready to kick, search turn: the body's, not the brain's) reach
``decide_end`` as ``skill``, asked only when ``chases``: both are pure functions of what
``decide_pre`` leaves in the state.

Speed (issue #16): a compiled function that calls another one pays two atomic reference
counts for every array it holds (numba prunes them only in functions that call none), which
was most of a decision's time; so the levels of calls are few (one ``_predict`` for all
teammates, ``_play`` inside ``decide_post``, helpers inlined with ``jit_inline``) and rows
are indexed in place rather than taken as views.
"""

from __future__ import annotations

import math
from collections.abc import Iterable

import numpy as np

from coordination.fast import jit, jit_inline, plan
from coordination.fast.brain_rules import (
    EVEN,
    FORECAST,
    GREEDY,
    INF,
    NEAREST,
    R_BALL,
    R_CLAIM,
    R_CONFLICT,
    R_FIRST,
    R_NONE,
    R_POSE,
    R_ROLE,
    SEED,
    STAY_BONUS,
    URGENT,
    assign_min_distance,
    chase_time,
    cross_xy,
    forecast,
    fuse,
    in_rect,
    incumbent_claim,
    keep_alive_s,
    keeper,
    least,
    pmax,
    pmin,
    predicted_pose,
    tiered_claim,
    travel_s,
    zone_owner,
)
from coordination.fast.chase_time import is_lined_up
from coordination.fast.deciders import takeover_held
from coordination.fast.mathops import hypot
from coordination.fast.runtime import push_out_of_rect
from coordination.fast.send_policy import budget_pace_s
from coordination.fast.situational import outside_circle
from coordination.fast.teammates import claim_age, dead_period_s

MAX_PLAYERS = 256  # player numbers are 1..255 on the wire
NO_SLOT = 255
RESUME_AFTER_S = 1.0  # coordination.brain.playbook_brain.RESUME_AFTER_S
ON_BALL_M = 0.05  # coordination.brain.playbook_brain.ON_BALL_M
GOALIE_BOX_MARGIN_M = 0.05  # coordination.situational
FIELD_PLAYER_BOX_MARGIN_M = 0.05
GOALIE_NEAR_MARGIN_M = 0.5
GOAL_BOX_CLEARANCE = 0.05  # playbook.positions.GOAL_BOX_CLEARANCE
KEEPER_SIGMA_WEIGHT = 1.0  # coordination.deciders
FORECAST_SIGMA_WEIGHT = 1.0

# Fixed name codes (the rest of a table's names follow).
N_NONE, N_EMPTY, N_GOALIE, N_BACKUP, N_DEFENDER = 0, 1, 2, 3, 4
FIXED_NAMES = ("NONE", "", "GOALIE", "BACKUP", "DEFENDER")
# Game states (playbook.situation.GAME_STATES, in order).
S_INITIAL, S_READY, S_SET, S_PLAYING, S_FINISHED = 0, 1, 2, 3, 4
# Fail-safes (coordination.situational.FAIL_SAFES).
FS_SEED, FS_ZONES = 0, 1

# cfg: one team's settings for one robot (pack_config).
(C_NUMBER, C_TEAM, C_GOALIE, C_IS_GOALIE, C_DECIDER, C_KEEPS, C_INCUMBENT, C_POLICY,
 C_FAIL_SAFE, C_TEAM_BALL, C_PREDICT, C_MATE_TIMEOUT, C_COMM_TIMEOUT, C_OWN_TRUST,
 C_SEARCH_AFTER, C_REASSIGN, C_FORM_DEBOUNCE, C_KO_CIRCLE, C_ASSIGN_BONUS, C_ROLE_DEBOUNCE,
 C_HANDOVER_MARGIN, C_HANDOVER_RATIO, C_CLAIM_HOLD, C_CLAIM_ORDER, C_KEEPER_BONUS,
 C_KEEPER_RESUME, C_KEEPER_TAKEOVER, C_KEEPER_DEBOUNCE, C_CH_EPS, C_CH_DELTA, C_CH_LAMBDA,
 C_DF_EPS, C_DF_DELTA, C_DF_LAMBDA, C_SPEED, C_TURN, C_GET_UP, C_LINED_BONUS, C_ALIGN_TOL,
 C_FEW_PENALTY, C_MIN_FRAMES, C_SIG0, C_SIG_GROWTH, C_BALL_MOVED, C_POSE_MOVED,
 C_EVENT_FRACTION, C_KA_FRACTION, C_KA_S, C_WINDOW, C_SEND_RATE, C_FB_SIGMA0, C_FB_PER_M,
 C_FB_ROLL, C_FB_GATE, C_FB_MAX_AGE, C_HL, C_HW, C_CIRCLE_D, C_BOX_X0, C_BOX_Y0, C_BOX_X1,
 C_BOX_Y1, C_THIRD_X1, C_BACKUP) = range(64)  # fmt: skip
N_CONFIG = C_BACKUP + 2 * 8  # backup positions of players 0..7 (x, y)

# sf: the brain's floats.
(F_CLAIM_SINCE, F_TAKEOVER_SINCE, F_CLAIM_LIVE_AT, F_DECIDED_AT, F_DEBOUNCE_SINCE,
 F_CHASE_TIME, F_SLOT_SINCE, F_HOLD_START, F_HOLD_TIME, F_CANDIDATE_SINCE, F_LAST_HEARD,
 F_LAST_TX, F_LAST_TY, F_BALL_X, F_BALL_Y, F_LOST_FOR, F_S_X, F_S_Y, F_S_TH, F_S_BRX, F_S_BRY,
 F_S_BAGE, F_S_TX, F_S_TY, F_S_SPEED, F_SENT_AT) = range(26)  # fmt: skip
# si: the brain's ints (flags 0/1, name codes, slots).
(I_CLAIM, I_WAS_CLAIM, I_SLOT, I_DB_NAME, I_DB_LEN, I_DB_TO, I_LINED_UP, I_SEQUENCE, I_ROLE,
 I_CHASING, I_SK_NAME, I_SK_FIRST, I_SK_N, I_SLOT_INDEX, I_HOLD_HAS, I_HOLD_HOLDING,
 I_HOLD_ROLE, I_HOLD_RANK, I_HOLD_FORM, I_SETUP_RANK, I_WAS_PLAYING, I_FORMATION, I_CANDIDATE,
 I_LS_ASSIGN, I_LS_INDEX, I_IN_DEF, I_HAS_LAST, I_LAST_ROLE, I_LAST_SUB, I_LAST_CHASING,
 I_FRAMES, I_KNOWN, I_FIELD_PLAYERS, I_GOALIE_ACTIVE, I_HAS_SENT, I_S_ROLE, I_S_CALLING,
 I_S_SLOT, I_S_SEEN, I_S_FALLEN, I_N_SENT, I_N_MATES, I_POOL) = range(43)  # fmt: skip
# Two sets of player numbers as four 64-bit words of bits each: the share-out's pool, and
# every teammate ever heard (so that a frame reads the table's rows of those alone).
I_HEARD = I_POOL + 4
I_POOL_NOW = I_HEARD + 4  # scratch: the share-out's pool of this frame
N_SI = I_POOL_NOW + 4
# hf / hi: the last message of each teammate, row = player number.
(H_AT, H_CALLED_AT, H_PX, H_PY, H_PT, H_BRX, H_BRY, H_BAGE, H_CT, H_DOG, H_TX, H_TY, H_SPEED,
 H_BX, H_BY) = range(15)  # fmt: skip
(J_PRESENT, J_SEEN, J_CALLING, J_FALLEN, J_LINED, J_DEF, J_SLOT, J_SEQ, J_HAS_TARGET) = range(9)
# pm: each teammate as predicted this frame, row = player number.
P_X, P_Y, P_CT, P_SIGMA, P_BONUS, P_AGE, P_BDIST, P_DOG = range(8)
# A message as a row (heard: from the decoder; said: from ``message``).
(M_VALID, M_NUM, M_TEAM, M_PX, M_PY, M_PT, M_BRX, M_BRY, M_BAGE, M_SEEN, M_CT, M_DOG, M_DEF,
 M_CALLING, M_FALLEN, M_SEQ, M_HAS_TARGET, M_TX, M_TY, M_SPEED, M_LINED, M_SLOT,
 M_ROLE) = range(23)  # fmt: skip
N_ROW = 23
# inp: one frame's Perceived and GameInfo.
(X_X, X_Y, X_TH, X_BX, X_BY, X_BAGE, X_FRAMES, X_FALLEN, X_NOW, X_STATE, X_SINCE_KO, X_KO_OURS,
 X_UNEXPECTED, X_BUDGET, X_SECONDS_LEFT, X_N_ACTIVE) = range(16)  # fmt: skip
N_INPUT = 16
# The playbook's answer: plan_i, plan_f; targets rows (T_*), the goalie's in ``gt``.
Q_NAME, Q_CHOSEN, Q_CHASE, Q_N, Q_HAS_GOALIE, Q_F, Q_STATE, Q_FP, Q_GA = range(9)
# plan_f: the hold, then the situation's floats (for the slot targets worked out when read).
QF_HOLD, QF_BX, QF_BY, QF_SINCE, QF_LOST, QF_NOW = range(6)
T_ROLE, T_SUB, T_X, T_Y, T_H = range(5)
# The skills' answers: approach pose, ready to kick, search turn pose.
K_AX, K_AY, K_AH, K_KICK, K_SX, K_SY, K_SH = range(7)
# out: the Decision.
(O_TX, O_TY, O_TH, O_ROLE, O_SUB, O_FORM, O_CHASING, O_KICK, O_BACKUP, O_BX, O_BY, O_LOST,
 O_CT) = range(13)  # fmt: skip
N_OUT = 13
# ws rows: the scratch of one decision (candidates of the deciders, assignment rows).
W_NUM, W_CT, W_CALL, W_BONUS, W_SIGMA, W_AGE, W_DIST, W_VAL, W_X, W_Y, W_STAY = range(11)
# W_SEL: which teammates take part in the share-out (1.0 / 0.0, by their place in ``mates``).
W_SEL = 11
# The rows from W_PRED on hold the team's predictions, shared by the brains of one bank (one
# brain config): a block of N_PK numbers per player number m (row W_PRED + m // 16, columns
# from N_PK * (m % 16)), the inputs ``_predict`` read (the key: W_PK_*) and what it made of
# them (W_PV_*). The robots of a team mostly heard the same last message of a teammate, so a
# teammate is predicted once a frame for the team, not once per robot; a block whose key
# differs in any input (another message, another ball, another frame) is predicted afresh,
# so the numbers are the same.
W_PRED = 12
(W_PK_FLAGS, W_PK_NOW, W_PK_AT, W_PK_PX, W_PK_PY, W_PK_PT, W_PK_TX, W_PK_TY, W_PK_SPEED,
 W_PK_CT, W_PK_AX, W_PK_AY, W_PV_X, W_PV_Y, W_PV_CT, W_PV_DOG) = range(16)  # fmt: skip
N_PK = 16
N_WS = W_PRED + MAX_PLAYERS // 16  # (MAX_PLAYERS + 1) columns each: 16 blocks a row


def new_state(window: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """A fresh brain: ``PlaybookBrain.__init__``'s fields (sf, si) and an empty table of
    teammates (hf, hi); ``window``: the send policy's window (``SendParams.window``)."""
    sf = np.zeros(F_SENT_AT + max(1, window))
    sf[F_CLAIM_SINCE] = sf[F_TAKEOVER_SINCE] = sf[F_DECIDED_AT] = INF
    sf[F_CHASE_TIME] = INF
    sf[F_CLAIM_LIVE_AT] = sf[F_SLOT_SINCE] = -INF
    si = np.zeros(N_SI, dtype=np.int64)
    si[I_SLOT] = si[I_DB_TO] = NO_SLOT
    si[I_DB_NAME] = si[I_SK_NAME] = si[I_HOLD_FORM] = N_EMPTY
    si[I_FORMATION] = si[I_CANDIDATE] = si[I_HOLD_ROLE] = N_EMPTY
    si[I_ROLE] = N_NONE
    si[I_SLOT_INDEX] = si[I_LS_INDEX] = -1
    hf = np.zeros((MAX_PLAYERS, 15))
    hi = np.zeros((MAX_PLAYERS, 9), dtype=np.int64)
    return sf, si, hf, hi


# -- messages ------------------------------------------------------------------------------


@jit
def hear(cfg: np.ndarray, sf: np.ndarray, si: np.ndarray, hf: np.ndarray, hi: np.ndarray,
         rows: np.ndarray, n: int, now: float) -> None:  # fmt: skip
    """``Teammates.hear`` over the first ``n`` message rows (``M_VALID`` 0: refused)."""
    number = int(cfg[C_NUMBER])
    for k in range(n):
        r = rows[k]
        if r[M_VALID] == 0.0 or int(r[M_NUM]) == number:
            continue
        m = int(r[M_NUM])
        seq = int(r[M_SEQ])
        if hi[m, J_PRESENT] == 0 or (seq - hi[m, J_SEQ]) % 0x10000 < 0x8000:
            calling = r[M_CALLING] != 0.0
            old_calls = hi[m, J_PRESENT] != 0 and hi[m, J_CALLING] != 0
            called_at = hf[m, H_CALLED_AT] if old_calls else now
            _store(hf[m], hi[m], r, now, called_at if calling else INF)
            si[I_HEARD + (m >> 6)] |= np.int64(1) << (m & 63)
        sf[F_LAST_HEARD] = now


@jit
def _store(h: np.ndarray, j: np.ndarray, r: np.ndarray, now: float, called_at: float) -> None:
    """``Heard.__init__``: the message, when it came, and its ball in the field frame."""
    h[H_AT] = now
    h[H_CALLED_AT] = called_at
    h[H_PX], h[H_PY], h[H_PT] = r[M_PX], r[M_PY], r[M_PT]
    h[H_BRX], h[H_BRY] = r[M_BRX], r[M_BRY]
    h[H_BAGE], h[H_CT], h[H_DOG] = r[M_BAGE], r[M_CT], r[M_DOG]
    h[H_TX], h[H_TY], h[H_SPEED] = r[M_TX], r[M_TY], r[M_SPEED]
    h[H_BX], h[H_BY] = cross_xy(r[M_PX], r[M_PY], r[M_PT], r[M_BRX], r[M_BRY])
    j[J_PRESENT] = 1
    j[J_SEEN] = r[M_SEEN] != 0.0
    j[J_CALLING] = r[M_CALLING] != 0.0
    j[J_FALLEN] = r[M_FALLEN] != 0.0
    j[J_LINED] = r[M_LINED] != 0.0
    j[J_DEF] = r[M_DEF] != 0.0
    j[J_SLOT] = int(r[M_SLOT])
    j[J_SEQ] = int(r[M_SEQ])
    j[J_HAS_TARGET] = r[M_HAS_TARGET] != 0.0


@jit
def _calls(cfg: np.ndarray, si: np.ndarray) -> bool:
    """``PlaybookBrain._calls(self.last)``."""
    if si[I_HAS_LAST] == 0:
        return False
    return si[I_LAST_CHASING] != 0 or (cfg[C_KEEPS] != 0.0 and si[I_CLAIM] != 0)


@jit
def message(cfg: np.ndarray, sf: np.ndarray, si: np.ndarray, inp: np.ndarray,
            row: np.ndarray) -> None:  # fmt: skip
    """``PlaybookBrain.message`` into ``row`` (``M_*``; ``M_ROLE`` the brain's role code)."""
    x, y, th = inp[X_X], inp[X_Y], inp[X_TH]
    seen = math.isfinite(inp[X_BAGE])
    if seen:
        dx, dy = inp[X_BX] - x, inp[X_BY] - y
        c, s = math.cos(th), math.sin(th)
        row[M_BRX], row[M_BRY] = c * dx + s * dy, -s * dx + c * dy
    else:
        row[M_BRX], row[M_BRY] = 0.0, 0.0
    si[I_SEQUENCE] = (si[I_SEQUENCE] + 1) % 0x10000
    has = si[I_HAS_LAST] != 0
    row[M_VALID] = 1.0
    row[M_NUM], row[M_TEAM] = cfg[C_NUMBER], cfg[C_TEAM]
    row[M_PX], row[M_PY], row[M_PT] = x, y, th
    row[M_BAGE], row[M_SEEN] = inp[X_BAGE], seen
    row[M_CT] = sf[F_CHASE_TIME]
    row[M_DOG] = hypot(x - -cfg[C_HL], y - 0.0)
    row[M_ROLE] = si[I_LAST_ROLE] if has else N_NONE
    row[M_DEF] = has and si[I_LAST_ROLE] == N_DEFENDER
    row[M_CALLING] = _calls(cfg, si)
    row[M_FALLEN] = inp[X_FALLEN]
    row[M_SEQ] = si[I_SEQUENCE]
    row[M_HAS_TARGET] = has
    row[M_TX], row[M_TY] = (sf[F_LAST_TX], sf[F_LAST_TY]) if has else (0.0, 0.0)
    row[M_SPEED] = cfg[C_SPEED] if has else 0.0
    row[M_LINED] = si[I_LINED_UP]
    row[M_SLOT] = si[I_SLOT]


@jit
def sent(cfg: np.ndarray, sf: np.ndarray, si: np.ndarray, row: np.ndarray, now: float) -> None:
    """``PlaybookBrain.sent``: the message in ``row`` left at ``now``."""
    si[I_HAS_SENT] = 1
    sf[F_S_X], sf[F_S_Y], sf[F_S_TH] = row[M_PX], row[M_PY], row[M_PT]
    sf[F_S_BRX], sf[F_S_BRY], sf[F_S_BAGE] = row[M_BRX], row[M_BRY], row[M_BAGE]
    sf[F_S_TX], sf[F_S_TY], sf[F_S_SPEED] = row[M_TX], row[M_TY], row[M_SPEED]
    si[I_S_ROLE], si[I_S_CALLING] = int(row[M_ROLE]), row[M_CALLING] != 0.0
    si[I_S_SLOT], si[I_S_SEEN] = int(row[M_SLOT]), row[M_SEEN] != 0.0
    si[I_S_FALLEN] = row[M_FALLEN] != 0.0
    w = sf.size - F_SENT_AT
    k = si[I_N_SENT]
    if k < w:
        sf[F_SENT_AT + k] = now
        si[I_N_SENT] = k + 1
    else:
        for i in range(w - 1):
            sf[F_SENT_AT + i] = sf[F_SENT_AT + i + 1]
        sf[F_SENT_AT + w - 1] = now


@jit
def _dead_period(cfg: np.ndarray, inp: np.ndarray) -> float:
    """``PlaybookBrain._dead_period``."""
    pace = budget_pace_s(inp[X_BUDGET], inp[X_SECONDS_LEFT], int(inp[X_N_ACTIVE]))
    ka = keep_alive_s(pace, cfg[C_KA_S], cfg[C_KA_FRACTION])
    return dead_period_s(cfg[C_MATE_TIMEOUT], ka)


@jit
def recent(si: np.ndarray, hf: np.ndarray, now: float, active: np.ndarray, timeout: float,
           mates: np.ndarray) -> int:  # fmt: skip
    """``Teammates.recent``: the player numbers that still count, ascending, into ``mates``;
    returns how many."""
    n = 0
    for w in range(4):
        word = si[I_HEARD + w]
        b = 0
        while word != 0:
            if word & 1:
                m = 64 * w + b
                if active[m] and now - hf[m, H_AT] <= timeout:
                    mates[n] = m
                    n += 1
            word = (word >> 1) & np.int64(0x7FFFFFFFFFFFFFFF)
            b += 1
    return n


@jit
def _event_reason(cfg: np.ndarray, sf: np.ndarray, si: np.ndarray, inp: np.ndarray,
                  calls: bool, conflict: bool) -> int:  # fmt: skip
    """``coordination.send_policy.event_reason`` of what the brain would say now against what
    it said last (predicted as teammates predict it)."""
    if si[I_HAS_SENT] == 0:
        return R_FIRST
    if calls != (si[I_S_CALLING] != 0):
        return R_CLAIM
    if si[I_LAST_ROLE] != si[I_S_ROLE] or si[I_SLOT] != si[I_S_SLOT]:
        return R_ROLE
    if conflict:
        return R_CONFLICT
    cur_ball = math.isfinite(inp[X_BAGE])
    last_ball = si[I_S_SEEN] != 0
    if cur_ball != last_ball:
        return R_BALL
    if cur_ball and last_ball:
        lbx, lby = cross_xy(sf[F_S_X], sf[F_S_Y], sf[F_S_TH], sf[F_S_BRX], sf[F_S_BRY])
        if hypot(inp[X_BX] - lbx, inp[X_BY] - lby) > cfg[C_BALL_MOVED]:
            return R_BALL
    since = inp[X_NOW] - sf[F_SENT_AT + si[I_N_SENT] - 1]
    px, py, _ = predicted_pose(sf[F_S_X], sf[F_S_Y], sf[F_S_TH], True, sf[F_S_TX], sf[F_S_TY],
                               sf[F_S_SPEED], si[I_S_FALLEN] != 0, since)  # fmt: skip
    if hypot(inp[X_X] - px, inp[X_Y] - py) > cfg[C_POSE_MOVED]:
        return R_POSE
    return R_NONE


@jit
def should_send(cfg: np.ndarray, sf: np.ndarray, si: np.ndarray, hf: np.ndarray,
                hi: np.ndarray, inp: np.ndarray, active: np.ndarray,
                mates: np.ndarray) -> bool:  # fmt: skip
    """``PlaybookBrain.should_send`` with the policy ``cfg[C_POLICY]``."""
    if si[I_HAS_LAST] == 0:
        return False
    now = inp[X_NOW]
    calls = _calls(cfg, si)
    k = si[I_N_SENT]
    since_sent = sf[F_SENT_AT + k - 1] if k > 0 else -INF
    conflict = False
    if calls:
        n = recent(si, hf, now, active, _dead_period(cfg, inp), mates)
        for i in range(n):
            m = mates[i]
            if hi[m, J_CALLING] != 0 and hf[m, H_AT] > since_sent:
                conflict = True
                break
    budget = inp[X_BUDGET]
    if budget <= 0:
        return False
    since = now - sf[F_SENT_AT + k - 1] if k > 0 else INF
    min_interval = 1.0 / cfg[C_SEND_RATE]
    policy = int(cfg[C_POLICY])
    senders = max(1, int(inp[X_N_ACTIVE]))
    pace = budget_pace_s(budget, inp[X_SECONDS_LEFT], senders)
    if policy == EVEN:
        return since >= pmax(min_interval, pace)
    if policy == GREEDY:
        return since >= min_interval
    if since < min_interval:
        return False
    reason = _event_reason(cfg, sf, si, inp, calls, conflict)
    fraction = cfg[C_EVENT_FRACTION]
    urgent = reason in (R_CLAIM, R_ROLE, R_CONFLICT)
    if policy == URGENT and urgent and since >= fraction * pace:
        return True
    w = int(cfg[C_WINDOW])
    if k >= w and now - sf[F_SENT_AT + k - w] < w * pace:
        return False
    if reason != R_NONE and since >= fraction * pace:
        return True
    return since >= keep_alive_s(pace, cfg[C_KA_S], cfg[C_KA_FRACTION])


# -- deciding, up to the playbook's question -------------------------------------------------


@jit
def decide_pre(cfg: np.ndarray, sf: np.ndarray, si: np.ndarray, hf: np.ndarray,
               hi: np.ndarray, pm: np.ndarray, mates: np.ndarray, inp: np.ndarray,
               active: np.ndarray, ws: np.ndarray) -> None:  # fmt: skip
    """``PlaybookBrain.decide`` up to the ``Situation``: the claim's bookkeeping, the teammates
    that count (``mates``, ``si[I_N_MATES]``), the ball believed (``F_BALL_X``, ``F_BALL_Y``,
    ``F_LOST_FOR``, ``I_FRAMES``, ``I_KNOWN``), each teammate predicted (``pm``; ``ws``: the
    scratch, with the team's predictions ``W_PK_*``), the own chase time and lined-up flag,
    and the situation's team counts."""
    now = inp[X_NOW]
    was = _calls(cfg, si)
    si[I_CLAIM] = 0
    if now - sf[F_DECIDED_AT] > RESUME_AFTER_S:
        sf[F_LAST_HEARD] = pmax(sf[F_LAST_HEARD], now)
        was = False
        si[I_CHASING] = 0
    si[I_WAS_CLAIM] = was
    sf[F_DECIDED_AT] = now
    if not was:
        sf[F_CLAIM_SINCE] = INF
    elif math.isinf(sf[F_CLAIM_SINCE]):
        sf[F_CLAIM_SINCE] = now
    n = recent(si, hf, now, active, _dead_period(cfg, inp), mates)
    si[I_N_MATES] = n
    _belief(cfg, sf, si, hf, hi, mates, n, inp)
    known = si[I_KNOWN] != 0
    bx, by = sf[F_BALL_X], sf[F_BALL_Y]
    _predict(cfg, hf, hi, pm, mates, n, now, known, bx, by, ws)
    x, y, th = inp[X_X], inp[X_Y], inp[X_TH]
    gx = cfg[C_HL]
    si[I_LINED_UP] = known and is_lined_up(x, y, bx, by, gx, 0.0, cfg[C_ALIGN_TOL])
    if math.isfinite(sf[F_LOST_FOR]):
        sf[F_CHASE_TIME] = chase_time(
            x, y, th, bx, by, gx, 0.0, inp[X_FALLEN] != 0.0, si[I_FRAMES], cfg[C_SPEED],
            cfg[C_TURN], cfg[C_GET_UP], cfg[C_LINED_BONUS], cfg[C_ALIGN_TOL],
            cfg[C_FEW_PENALTY], int(cfg[C_MIN_FRAMES]),
        )  # fmt: skip
    else:
        sf[F_CHASE_TIME] = INF
    goalie = int(cfg[C_GOALIE])
    players = _count_active(active) - active[0]  # the player numbers 1.. on the field
    if 0 < goalie < MAX_PLAYERS and active[goalie]:
        players -= 1
    si[I_FIELD_PLAYERS] = max(players, 1)
    si[I_GOALIE_ACTIVE] = goalie >= 0 and active[goalie]


@jit
def _count_active(active: np.ndarray) -> int:
    """How many of ``active`` (MAX_PLAYERS bools, one byte each) are set: its bytes summed
    eight at a time (each 0 or 1, so no sum leaves its byte, then its half-word)."""
    total = 0
    for w in active.view(np.int64):
        w = (w & 0x00FF00FF00FF00FF) + ((w >> 8) & 0x00FF00FF00FF00FF)
        w = (w & 0x0000FFFF0000FFFF) + ((w >> 16) & 0x0000FFFF0000FFFF)
        total += (w & 0xFFFFFFFF) + (w >> 32)
    return total


@jit
def _belief(cfg: np.ndarray, sf: np.ndarray, si: np.ndarray, hf: np.ndarray, hi: np.ndarray,
            mates: np.ndarray, n: int, inp: np.ndarray) -> None:  # fmt: skip
    """``PlaybookBrain._belief``."""
    now = inp[X_NOW]
    reported_age = INF
    has = False
    rx = ry = 0.0
    for i in range(n):
        m = mates[i]
        if hi[m, J_SEEN] == 0:
            continue
        age = (now - hf[m, H_AT]) + hf[m, H_BAGE]
        if age < reported_age:
            reported_age, rx, ry, has = age, hf[m, H_BX], hf[m, H_BY], True
    own_age = inp[X_BAGE]
    lost = pmin(own_age, reported_age)
    sf[F_LOST_FOR] = lost
    si[I_KNOWN] = math.isfinite(lost)
    if has and own_age > cfg[C_OWN_TRUST] and reported_age < own_age:
        si[I_FRAMES] = 0
        sf[F_BALL_X], sf[F_BALL_Y] = rx, ry
        if cfg[C_TEAM_BALL] != 0.0:
            nums, xs, ys = np.empty(n), np.empty(n), np.empty(n)
            ages, dists = np.empty(n), np.empty(n)
            k = 0
            for i in range(n):
                m = mates[i]
                if hi[m, J_SEEN] != 0:
                    nums[k], xs[k], ys[k] = m, hf[m, H_BX], hf[m, H_BY]
                    ages[k] = (now - hf[m, H_AT]) + hf[m, H_BAGE]
                    dists[k] = hypot(hf[m, H_BRX], hf[m, H_BRY])
                    k += 1
            found, fx, fy = fuse(nums, xs, ys, ages, dists, k, cfg[C_FB_SIGMA0],
                                 cfg[C_FB_PER_M], cfg[C_FB_ROLL], cfg[C_FB_GATE],
                                 cfg[C_FB_MAX_AGE])  # fmt: skip
            if found:
                sf[F_BALL_X], sf[F_BALL_Y] = fx, fy
        return
    sf[F_BALL_X], sf[F_BALL_Y] = inp[X_BX], inp[X_BY]
    si[I_FRAMES] = int(inp[X_FRAMES])


@jit
def _predict(cfg: np.ndarray, hf: np.ndarray, hi: np.ndarray, pm: np.ndarray,
             mates: np.ndarray, n: int, now: float, known: bool, bx: float, by: float,
             ws: np.ndarray) -> None:  # fmt: skip
    """Teammates ``mates[:n]`` as this robot reads them (``pm``): ``Heard``'s fields as the
    message said them, or (``predict_mates``) ``Predicted``'s at ``now`` against the ball
    (``known``: there is one), the pose and chase time from the team's block in ``ws`` when
    its key is these inputs. One call for all (no row views): a numba function pays two
    reference counts per array it is passed."""
    if cfg[C_PREDICT] == 0.0:
        for i in range(n):
            m = mates[i]
            pm[m, P_X], pm[m, P_Y] = hf[m, H_PX], hf[m, H_PY]
            pm[m, P_CT] = hf[m, H_CT]
            pm[m, P_BDIST] = hypot(hf[m, H_BRX], hf[m, H_BRY]) if hi[m, J_SEEN] != 0 else INF
            pm[m, P_SIGMA] = 0.0
            pm[m, P_BONUS] = 0.0
            pm[m, P_AGE] = claim_age(hf[m, H_AT], hf[m, H_CALLED_AT])
            pm[m, P_DOG] = hf[m, H_DOG]
        return
    hl = cfg[C_HL]
    sp, tu, gu, tol = cfg[C_SPEED], cfg[C_TURN], cfg[C_GET_UP], cfg[C_ALIGN_TOL]
    nearest = int(cfg[C_DECIDER]) == NEAREST
    for i in range(n):
        m = mates[i]
        age = pmax(0.0, now - hf[m, H_AT])
        fallen = hi[m, J_FALLEN] != 0
        has_target = hi[m, J_HAS_TARGET] != 0
        walks = known and math.isfinite(hf[m, H_CT])
        ax, ay = 0.0, 0.0
        if walks:
            ax, ay = (hf[m, H_BX], hf[m, H_BY]) if hi[m, J_SEEN] != 0 else (bx, by)
        flags = 8 + fallen + 2 * has_target + 4 * walks  # 8: never a zeroed block
        r, c = W_PRED + (m >> 4), N_PK * (m & 15)  # player m's block
        if not (
            ws[r, c + W_PK_FLAGS] == flags and ws[r, c + W_PK_NOW] == now
            and ws[r, c + W_PK_AT] == hf[m, H_AT] and ws[r, c + W_PK_PX] == hf[m, H_PX]
            and ws[r, c + W_PK_PY] == hf[m, H_PY] and ws[r, c + W_PK_PT] == hf[m, H_PT]
            and ws[r, c + W_PK_TX] == hf[m, H_TX] and ws[r, c + W_PK_TY] == hf[m, H_TY]
            and ws[r, c + W_PK_SPEED] == hf[m, H_SPEED] and ws[r, c + W_PK_CT] == hf[m, H_CT]
            and ws[r, c + W_PK_AX] == ax and ws[r, c + W_PK_AY] == ay
        ):  # fmt: skip
            x, y, ct, dog = _predict_pose(
                hf[m, H_PX], hf[m, H_PY], hf[m, H_PT], has_target, hf[m, H_TX], hf[m, H_TY],
                hf[m, H_SPEED], fallen, walks, age, ax, ay, hf[m, H_CT], hl, sp, tu, gu, tol,
            )  # fmt: skip
            ws[r, c + W_PV_X], ws[r, c + W_PV_Y] = x, y
            ws[r, c + W_PV_CT], ws[r, c + W_PV_DOG] = ct, dog
            ws[r, c + W_PK_FLAGS], ws[r, c + W_PK_NOW] = flags, now
            ws[r, c + W_PK_AT], ws[r, c + W_PK_PX] = hf[m, H_AT], hf[m, H_PX]
            ws[r, c + W_PK_PY], ws[r, c + W_PK_PT] = hf[m, H_PY], hf[m, H_PT]
            ws[r, c + W_PK_TX], ws[r, c + W_PK_TY] = hf[m, H_TX], hf[m, H_TY]
            ws[r, c + W_PK_SPEED], ws[r, c + W_PK_CT] = hf[m, H_SPEED], hf[m, H_CT]
            ws[r, c + W_PK_AX], ws[r, c + W_PK_AY] = ax, ay
        x, y = ws[r, c + W_PV_X], ws[r, c + W_PV_Y]
        pm[m, P_X], pm[m, P_Y] = x, y
        pm[m, P_CT] = ws[r, c + W_PV_CT]
        if nearest:  # the only decider that reads it
            pm[m, P_BDIST] = hypot(bx - x, by - y) if known else INF
        pm[m, P_SIGMA] = cfg[C_SIG0] + cfg[C_SIG_GROWTH] * age
        pm[m, P_BONUS] = cfg[C_LINED_BONUS] if hi[m, J_LINED] != 0 else 0.0
        pm[m, P_AGE] = claim_age(now, hf[m, H_CALLED_AT])
        pm[m, P_DOG] = ws[r, c + W_PV_DOG]


@jit_inline  # its one caller then calls no other function
def _predict_pose(px: float, py: float, pt: float, has_target: bool, tx: float, ty: float,
                  speed: float, fallen: bool, walks: bool, age: float, ax: float, ay: float,
                  hct: float, hl: float, sp: float, tu: float, gu: float,
                  tol: float) -> tuple[float, float, float, float]:  # fmt: skip
    """``Predicted``'s pose, chase time (``walks``: toward the ball ``ax, ay``; ``hct`` the
    message's) and distance to the own goal (field half length ``hl``)."""
    x, y, th = predicted_pose(px, py, pt, has_target, tx, ty, speed, fallen, age)
    ct = INF
    if walks:
        walked = travel_s(x, y, th, ax, ay, hl, 0.0, sp, tu, gu, tol) - travel_s(
            px, py, pt, ax, ay, hl, 0.0, sp, tu, gu, tol
        )
        ct = hct + walked
        if fallen:
            ct -= pmin(age, gu)
        ct = pmax(0.0, ct)
    return (x, y, ct, hypot(x - -hl, y - 0.0))


@jit
def debounce(cfg: np.ndarray, sf: np.ndarray, si: np.ndarray, chosen: int,
             now: float) -> int:  # fmt: skip
    """``PlaybookBrain._debounced`` (asked in PLAYING only): the formation to ask the playbook
    for instead of ``chosen``, or -1 to keep its answer."""
    if si[I_WAS_PLAYING] == 0 or si[I_FORMATION] == N_EMPTY:
        si[I_FORMATION] = si[I_CANDIDATE] = chosen
        return -1
    if chosen != si[I_CANDIDATE]:
        si[I_CANDIDATE] = chosen
        sf[F_CANDIDATE_SINCE] = now
    if chosen != si[I_FORMATION] and now - sf[F_CANDIDATE_SINCE] >= cfg[C_FORM_DEBOUNCE]:
        si[I_FORMATION] = chosen
    if si[I_FORMATION] == chosen:
        return -1
    return si[I_FORMATION]


# -- deciding, with the playbook's answer ----------------------------------------------------


@jit
def decide_post(cfg: np.ndarray, sf: np.ndarray, si: np.ndarray, hf: np.ndarray,
                hi: np.ndarray, pm: np.ndarray, mates: np.ndarray, inp: np.ndarray,
                active: np.ndarray, ti: np.ndarray, tf: np.ndarray, codes: np.ndarray,
                plan_i: np.ndarray, plan_f: np.ndarray, roles: np.ndarray,
                targets: np.ndarray, gt: np.ndarray, ws: np.ndarray,
                out: np.ndarray) -> None:  # fmt: skip
    """The rest of ``PlaybookBrain.decide`` into ``out`` (``O_*``): ``_ready``, ``_play`` up
    to the ball skills, or ``_stand``; ``decide_end`` finishes it (``chases``: whether it
    needs the skills' answers first)."""
    state = int(inp[X_STATE])
    out[O_FORM] = plan_i[Q_NAME]
    out[O_BX], out[O_BY] = sf[F_BALL_X], sf[F_BALL_Y]
    out[O_LOST], out[O_CT] = sf[F_LOST_FOR], sf[F_CHASE_TIME]
    out[O_CHASING] = out[O_KICK] = out[O_BACKUP] = 0.0
    if state == S_READY:
        _ready(cfg, sf, si, hi, pm, mates, inp, ti, tf, codes, plan_i, plan_f, roles, targets,
               gt, ws, out)  # fmt: skip
        return
    if state != S_PLAYING:  # _stand
        out[O_TX], out[O_TY], out[O_TH] = inp[X_X], inp[X_Y], inp[X_TH]
        out[O_ROLE] = si[I_ROLE]
        out[O_SUB] = si[I_LAST_SUB] if si[I_HAS_LAST] != 0 else N_EMPTY
        return
    # ``_play`` (in this function: every level of calls costs two reference counts per array
    # passed), up to the ball skills (``decide_end`` does the rest).
    now = inp[X_NOW]
    if si[I_WAS_PLAYING] == 0:
        hold = plan_f[QF_HOLD]
        si[I_HOLD_HAS] = hold > 0
        si[I_HOLD_HOLDING] = 1
        sf[F_HOLD_START], sf[F_HOLD_TIME] = now, hold
        si[I_HOLD_ROLE] = si[I_ROLE]
        si[I_HOLD_RANK] = si[I_SETUP_RANK]
        si[I_HOLD_FORM] = plan_i[Q_NAME]
    if si[I_HOLD_HAS] != 0 and si[I_HOLD_HOLDING] != 0:
        if inp[X_UNEXPECTED] != 0.0 or now - sf[F_HOLD_START] >= sf[F_HOLD_TIME]:
            si[I_HOLD_HOLDING] = 0
    bx, by = sf[F_BALL_X], sf[F_BALL_Y]
    number = int(cfg[C_NUMBER])
    alone = True
    for m in range(1, MAX_PLAYERS):
        if active[m] and m != number:
            alone = False
            break
    silent = pmax(0.0, now - sf[F_LAST_HEARD]) >= cfg[C_COMM_TIMEOUT]
    if cfg[C_IS_GOALIE] != 0.0:
        _as_goalie(cfg, si, hi, mates, plan_i, gt, bx, by, out)
    elif silent and not alone:
        out[O_BACKUP] = 1.0
        _as_backup(cfg, sf, si, active, bx, by, out)
    else:
        lazy = (ti, tf, codes, plan_f)
        _in_slot(cfg, sf, si, hf, hi, pm, mates, inp, plan_i, roles, targets, ws, out, lazy)
        if out[O_CHASING] != 0.0 and _goalie_calls(cfg, si, hi, mates, bx, by):
            out[O_CHASING] = 0.0
            out[O_TX], out[O_TY] = _outside_box(cfg, inp[X_X], inp[X_Y])
            out[O_TH] = inp[X_TH]


@jit
def chases(inp: np.ndarray, out: np.ndarray) -> bool:
    """Whether the decision ``decide_post`` left in ``out`` plays the ball, so that
    ``decide_end`` reads the ball skills' answers (``skill``: ``K_*``)."""
    return int(inp[X_STATE]) == S_PLAYING and out[O_CHASING] != 0.0


@jit
def decide_end(cfg: np.ndarray, sf: np.ndarray, si: np.ndarray, inp: np.ndarray,
               skill: np.ndarray, out: np.ndarray) -> None:  # fmt: skip
    """The end of ``PlaybookBrain.decide`` after ``decide_post``: ``_play``'s ball skills
    (``skill``, read when ``chases``) and kick-off circle, then the bookkeeping."""
    playing = int(inp[X_STATE]) == S_PLAYING
    if playing:  # the rest of _play: the chaser's ball skills, the kick-off circle
        bx, by = sf[F_BALL_X], sf[F_BALL_Y]
        if out[O_CHASING] != 0.0:
            out[O_TX], out[O_TY], out[O_TH] = skill[K_AX], skill[K_AY], skill[K_AH]
            out[O_KICK] = skill[K_KICK]
            if cfg[C_IS_GOALIE] == 0.0:
                out[O_TX], out[O_TY] = _outside_box(cfg, out[O_TX], out[O_TY])
            if sf[F_LOST_FOR] > cfg[C_SEARCH_AFTER]:
                out[O_TX], out[O_TY], out[O_TH] = skill[K_SX], skill[K_SY], skill[K_SH]
        if inp[X_KO_OURS] == 0.0 and inp[X_SINCE_KO] < cfg[C_KO_CIRCLE] and hypot(bx, by) < 0.2:
            out[O_TX], out[O_TY] = outside_circle(out[O_TX], out[O_TY], cfg[C_CIRCLE_D] / 2.0 + 0.1)
            out[O_KICK] = 0.0
    si[I_WAS_PLAYING] = playing
    si[I_ROLE] = int(out[O_ROLE])
    si[I_CHASING] = out[O_CHASING] != 0.0
    si[I_HAS_LAST] = 1
    si[I_LAST_ROLE], si[I_LAST_SUB] = int(out[O_ROLE]), int(out[O_SUB])
    si[I_LAST_CHASING] = out[O_CHASING] != 0.0
    sf[F_LAST_TX], sf[F_LAST_TY] = out[O_TX], out[O_TY]


@jit_inline
def _target(ti: np.ndarray, tf: np.ndarray, codes: np.ndarray, plan_i: np.ndarray,
            plan_f: np.ndarray, targets: np.ndarray, i: int) -> np.ndarray:  # fmt: skip
    """Field slot ``i``'s target row, worked out when first read (``LazyPlan.target``: a
    robot needs its own slot's every frame, the others' only to share the slots out; a row
    not worked out yet has role -1)."""
    t = targets[i]
    if t[T_ROLE] < 0:
        role, sub, x, y, h = plan.slot_target(
            ti, tf, plan_i[Q_F], i, plan_f[QF_BX], plan_f[QF_BY], plan_i[Q_STATE],
            plan_i[Q_FP], plan_i[Q_GA] != 0, plan_f[QF_SINCE], plan_f[QF_LOST], plan_f[QF_NOW],
        )  # fmt: skip
        t[T_ROLE], t[T_SUB] = codes[codes[1] + role], codes[codes[2] + sub]
        t[T_X], t[T_Y], t[T_H] = x, y, h
    return t


@jit
def _ready(cfg: np.ndarray, sf: np.ndarray, si: np.ndarray, hi: np.ndarray, pm: np.ndarray,
           mates: np.ndarray, inp: np.ndarray, ti: np.ndarray, tf: np.ndarray,
           codes: np.ndarray, plan_i: np.ndarray, plan_f: np.ndarray, roles: np.ndarray,
           targets: np.ndarray, gt: np.ndarray, ws: np.ndarray, out: np.ndarray) -> None:  # fmt: skip
    """``PlaybookBrain._ready``."""
    if cfg[C_IS_GOALIE] != 0.0 and plan_i[Q_HAS_GOALIE] != 0:
        t = gt
    else:
        n = si[I_N_MATES]
        sel = ws[W_SEL]
        sel[:n] = 1.0
        lazy = (ti, tf, codes, plan_f)
        index = _share_out(cfg, sf, si, hi, pm, mates, sel, n, 0, plan_i, targets, inp, ws, lazy)
        t = _target(ti, tf, codes, plan_i, plan_f, targets, index)
        rank = 0
        for i in range(index):
            if roles[i] == roles[index]:
                rank += 1
        si[I_SETUP_RANK] = rank
        si[I_SLOT] = index
    x, y = pmin(t[T_X], -0.3), t[T_Y]
    if inp[X_KO_OURS] == 0.0:
        x, y = outside_circle(x, y, cfg[C_CIRCLE_D] / 2.0 + 0.2)
    out[O_TX], out[O_TY], out[O_TH] = x, y, t[T_H]
    out[O_ROLE], out[O_SUB] = t[T_ROLE], t[T_SUB]


@jit
def _outside_box(cfg: np.ndarray, x: float, y: float) -> tuple[float, float]:
    """``PlaybookBrain._outside_box``'s position."""
    return push_out_of_rect(x, y, cfg[C_BOX_X0], cfg[C_BOX_Y0], cfg[C_BOX_X1], cfg[C_BOX_Y1],
                            GOAL_BOX_CLEARANCE)  # fmt: skip


@jit
def _in_box(cfg: np.ndarray, x: float, y: float, margin: float) -> bool:
    """``field.region("own_goal_box").contains``."""
    return in_rect(x, y, cfg[C_BOX_X0], cfg[C_BOX_Y0], cfg[C_BOX_X1], cfg[C_BOX_Y1], margin)


@jit
def _may_chase(cfg: np.ndarray, x: float, y: float) -> bool:
    """``coordination.situational.field_player_may_chase``."""
    return not _in_box(cfg, x, y, -FIELD_PLAYER_BOX_MARGIN_M)


@jit
def _as_goalie(cfg: np.ndarray, si: np.ndarray, hi: np.ndarray, mates: np.ndarray,
               plan_i: np.ndarray, gt: np.ndarray, bx: float, by: float,
               out: np.ndarray) -> None:  # fmt: skip
    """``PlaybookBrain._as_goalie``."""
    others_call = False
    for i in range(si[I_N_MATES]):
        if hi[mates[i], J_CALLING] != 0:
            others_call = True
    should = _in_box(cfg, bx, by, GOALIE_BOX_MARGIN_M) or (
        not others_call and _in_box(cfg, bx, by, GOALIE_NEAR_MARGIN_M)
    )
    out[O_CHASING] = si[I_KNOWN] != 0 and (
        should or (si[I_CHASING] != 0 and _in_box(cfg, bx, by, GOALIE_NEAR_MARGIN_M))
    )
    out[O_ROLE] = N_GOALIE
    if plan_i[Q_HAS_GOALIE] == 0:
        out[O_TX], out[O_TY], out[O_TH] = -cfg[C_HL] + 0.3, 0.0, 0.0
        out[O_SUB] = N_EMPTY
        return
    out[O_TX], out[O_TY], out[O_TH] = gt[T_X], gt[T_Y], gt[T_H]
    out[O_SUB] = gt[T_SUB]


@jit
def _as_backup(cfg: np.ndarray, sf: np.ndarray, si: np.ndarray, active: np.ndarray,
               bx: float, by: float, out: np.ndarray) -> None:  # fmt: skip
    """``PlaybookBrain._as_backup`` with ``fail_safe_should_chase``."""
    si[I_LS_ASSIGN], si[I_LS_INDEX] = 0, -1
    si[I_SLOT] = NO_SLOT
    number = int(cfg[C_NUMBER])
    backup = cfg[C_BACKUP:].reshape((8, 2))
    px, py = backup[number, 0], backup[number, 1]
    kind = int(cfg[C_FAIL_SAFE])
    chasing = False
    if si[I_KNOWN] != 0:
        if kind == FS_SEED:
            chasing = in_rect(bx, by, -cfg[C_HL], -cfg[C_HW], cfg[C_THIRD_X1], cfg[C_HW], 0.0)
            chasing = chasing and _may_chase(cfg, bx, by)
        elif not (si[I_GOALIE_ACTIVE] != 0 and _in_box(cfg, bx, by, GOALIE_NEAR_MARGIN_M)):
            chasing = _zone_chase(cfg, si, active, number, bx, by, backup)
    out[O_CHASING] = chasing
    out[O_TX], out[O_TY] = px, py
    out[O_TH] = math.atan2(by - py, bx - px)
    out[O_ROLE], out[O_SUB] = N_BACKUP, N_EMPTY


@jit
def _zone_chase(cfg: np.ndarray, si: np.ndarray, active: np.ndarray, number: int, bx: float,
                by: float, backup: np.ndarray) -> bool:  # fmt: skip
    """``coordination.situational.zone_should_chase`` among the field players on the field."""
    if not _may_chase(cfg, bx, by):
        return False
    members = np.zeros(8, dtype=np.bool_)
    goalie = int(cfg[C_GOALIE])
    for m in range(1, 8):
        members[m] = active[m] and m != goalie
    members[number] = True
    owner = zone_owner(bx, by, members, backup)
    if owner == number:
        return True
    if si[I_CHASING] == 0:
        return False
    mine = hypot(bx - backup[number, 0], by - backup[number, 1])
    return mine <= hypot(bx - backup[owner, 0], by - backup[owner, 1]) + 0.0


@jit
def _goalie_calls(cfg: np.ndarray, si: np.ndarray, hi: np.ndarray, mates: np.ndarray,
                  bx: float, by: float) -> bool:  # fmt: skip
    """``PlaybookBrain._goalie_calls``."""
    goalie = int(cfg[C_GOALIE])
    if goalie < 0:
        return False
    for i in range(si[I_N_MATES]):
        if mates[i] == goalie:
            if hi[goalie, J_CALLING] == 0:
                return False
            return _in_box(cfg, bx, by, GOALIE_NEAR_MARGIN_M)
    return False


@jit_inline
def _in_slot(cfg: np.ndarray, sf: np.ndarray, si: np.ndarray, hf: np.ndarray, hi: np.ndarray,
             pm: np.ndarray, mates: np.ndarray, inp: np.ndarray, plan_i: np.ndarray,
             roles: np.ndarray, targets: np.ndarray, ws: np.ndarray, out: np.ndarray,
             lazy: tuple) -> None:  # fmt: skip
    """``PlaybookBrain._in_slot`` (``lazy``: ti, tf, codes, plan_f for ``_target``)."""
    field = _field_slot(cfg, sf, si, hf, hi, pm, mates, inp, plan_i, roles, targets, ws, lazy)
    index = _debounced_slot(cfg, sf, si, plan_i, field, inp[X_NOW])
    chase_plan = plan_i[Q_CHASE] != 0
    si[I_LS_ASSIGN], si[I_LS_INDEX] = 1 if chase_plan else 2, index
    si[I_SLOT] = index
    t = _target(lazy[0], lazy[1], lazy[2], plan_i, lazy[3], targets, index)
    bx, by = sf[F_BALL_X], sf[F_BALL_Y]
    known = si[I_KNOWN] != 0
    # In a chase_time formation only slot 0 plays the ball (#10, 4168b32).
    on_ball = (index == 0 or not chase_plan) and hypot(t[T_X] - bx, t[T_Y] - by) < ON_BALL_M
    chasing = known and on_ball and _may_chase(cfg, bx, by)
    claim = known and index == 0 and chase_plan
    if claim:
        sf[F_CLAIM_LIVE_AT] = inp[X_NOW]
    out[O_ROLE], out[O_SUB] = t[T_ROLE], t[T_SUB]
    out[O_TH] = t[T_H]
    if claim and not chasing:
        si[I_CLAIM] = 1
        out[O_TX], out[O_TY] = _outside_box(cfg, t[T_X], t[T_Y])
        out[O_CHASING] = 0.0
        return
    dormant = cfg[C_KEEPS] != 0.0 and (
        si[I_WAS_CLAIM] != 0 and known and not chase_plan
        and inp[X_NOW] - sf[F_CLAIM_LIVE_AT] <= cfg[C_KEEPER_RESUME]
    )  # fmt: skip
    si[I_CLAIM] = claim or dormant
    out[O_TX], out[O_TY] = t[T_X], t[T_Y]
    out[O_CHASING] = chasing


@jit
def _debounced_slot(cfg: np.ndarray, sf: np.ndarray, si: np.ndarray, plan_i: np.ndarray,
                    index: int, now: float) -> int:  # fmt: skip
    """``PlaybookBrain._debounced_slot``."""
    held = si[I_SLOT]
    n_slots = plan_i[Q_N]
    same_plan = plan_i[Q_NAME] == si[I_DB_NAME] and n_slots == si[I_DB_LEN]
    si[I_DB_NAME], si[I_DB_LEN] = plan_i[Q_NAME], n_slots
    if (
        plan_i[Q_CHASE] == 0 or not same_plan or index == 0 or held == 0 or held == NO_SLOT
        or held >= n_slots or index == held
    ):  # fmt: skip
        si[I_DB_TO] = index
        return index
    if index != si[I_DB_TO]:
        si[I_DB_TO] = index
        sf[F_DEBOUNCE_SINCE] = now
    hold = cfg[C_KEEPER_DEBOUNCE] if cfg[C_KEEPS] != 0.0 else cfg[C_ROLE_DEBOUNCE]
    if now - sf[F_DEBOUNCE_SINCE] >= hold:
        return index
    return held


@jit
def _held_slot(si: np.ndarray, plan_i: np.ndarray, roles: np.ndarray) -> int:
    """``PlaybookBrain._held_slot``; -1 for None."""
    if si[I_HOLD_HAS] == 0 or si[I_HOLD_HOLDING] == 0 or plan_i[Q_NAME] != si[I_HOLD_FORM]:
        return -1
    first = -1
    k = 0
    for i in range(plan_i[Q_N]):
        if roles[i] == si[I_HOLD_ROLE]:
            if first < 0:
                first = i
            if k == si[I_HOLD_RANK]:
                return i
            k += 1
    return first


@jit_inline
def _chaser(cfg: np.ndarray, sf: np.ndarray, si: np.ndarray, hi: np.ndarray, pm: np.ndarray,
            mates: np.ndarray, inp: np.ndarray, ws: np.ndarray) -> bool:  # fmt: skip
    """``PlaybookBrain._field_slot``'s CHASER question: the decider, its persistence, or (a
    keeper team while the goalie calls) the claim standing still."""
    goalie = int(cfg[C_GOALIE])
    keeps = cfg[C_KEEPS] != 0.0
    now = inp[X_NOW]
    n = 0
    called = False
    for i in range(si[I_N_MATES]):
        m = mates[i]
        if m == goalie:
            continue
        ws[W_NUM, n], ws[W_CT, n], ws[W_CALL, n] = m, pm[m, P_CT], hi[m, J_CALLING]
        ws[W_BONUS, n], ws[W_SIGMA, n], ws[W_AGE, n] = pm[m, P_BONUS], pm[m, P_SIGMA], pm[m, P_AGE]
        ws[W_DIST, n] = pm[m, P_BDIST]
        called = called or hi[m, J_CALLING] != 0
        n += 1
    ct = sf[F_CHASE_TIME]
    bonus = cfg[C_LINED_BONUS] if si[I_LINED_UP] != 0 else 0.0
    was = (si[I_WAS_CLAIM] if keeps else si[I_CHASING]) != 0
    age = now - sf[F_CLAIM_SINCE] if was else INF
    bx, by = sf[F_BALL_X], sf[F_BALL_Y]
    if keeps and _goalie_calls(cfg, si, hi, mates, bx, by):
        sf[F_TAKEOVER_SINCE] = INF
        return was and math.isfinite(ct)
    number = int(cfg[C_NUMBER])
    dec = int(cfg[C_DECIDER])
    eps, delta, lam = cfg[C_CH_EPS], cfg[C_CH_DELTA], cfg[C_CH_LAMBDA]
    if dec == SEED:
        chasing = tiered_claim(number, ct, ws[W_NUM], ws[W_CT], ws[W_CALL], n, was, eps, delta,
                               lam)  # fmt: skip
    elif dec == NEAREST:
        me_dist = hypot(bx - inp[X_X], by - inp[X_Y]) if si[I_KNOWN] != 0 else INF
        chasing = least(number, me_dist, ws[W_NUM], ws[W_DIST], n)
    elif dec == STAY_BONUS:
        for i in range(n):
            ws[W_VAL, i] = ws[W_CT, i] - 1.0 if ws[W_CALL, i] != 0.0 else ws[W_CT, i]
        chasing = least(number, ct - 1.0 if was else ct, ws[W_NUM], ws[W_VAL], n)
    elif dec == FORECAST:
        chasing = forecast(number, ct, bonus, ws[W_NUM], ws[W_CT], ws[W_BONUS], ws[W_SIGMA],
                           ws[W_CALL], n, was, eps, delta, lam, FORECAST_SIGMA_WEIGHT,
                           ws[W_VAL])  # fmt: skip
    else:
        chasing = keeper(number, ct, bonus, age, ws[W_NUM], ws[W_CT], ws[W_BONUS], ws[W_SIGMA],
                         ws[W_AGE], ws[W_CALL], n, was, eps, lam, cfg[C_HANDOVER_MARGIN],
                         KEEPER_SIGMA_WEIGHT, cfg[C_HANDOVER_RATIO], cfg[C_CLAIM_HOLD],
                         cfg[C_CLAIM_ORDER])  # fmt: skip
    claims = chasing and not was
    if keeps:
        since, claims = takeover_held(sf[F_TAKEOVER_SINCE], now, claims, called,
                                      cfg[C_KEEPER_TAKEOVER])  # fmt: skip
        sf[F_TAKEOVER_SINCE] = since
    return claims or (chasing and was)


@jit
def _field_slot(cfg: np.ndarray, sf: np.ndarray, si: np.ndarray, hf: np.ndarray,
                hi: np.ndarray, pm: np.ndarray, mates: np.ndarray, inp: np.ndarray,
                plan_i: np.ndarray, roles: np.ndarray, targets: np.ndarray, ws: np.ndarray,
                lazy: tuple) -> int:  # fmt: skip
    """``PlaybookBrain._field_slot``."""
    held = _held_slot(si, plan_i, roles)
    if held >= 0:
        return held
    n_slots = plan_i[Q_N]
    nm = si[I_N_MATES]
    sel = ws[W_SEL]
    sel[:nm] = 1.0
    if plan_i[Q_CHASE] == 0:
        return _share_out(cfg, sf, si, hi, pm, mates, sel, nm, 0, plan_i, targets, inp, ws, lazy)
    goalie = int(cfg[C_GOALIE])
    for i in range(nm):
        sel[i] = mates[i] != goalie
    keeps = cfg[C_KEEPS] != 0.0
    chasing = _chaser(cfg, sf, si, hi, pm, mates, inp, ws)
    bx, by = sf[F_BALL_X], sf[F_BALL_Y]
    if chasing and si[I_KNOWN] != 0 and (keeps or _may_chase(cfg, bx, by)):
        return 0
    if n_slots < 2:
        return 0
    if keeps:
        keeper_at = -1
        for i in range(nm):
            m = mates[i]
            if sel[i] and hi[m, J_CALLING] != 0:
                if keeper_at < 0 or pm[m, P_AGE] < pm[mates[keeper_at], P_AGE]:
                    keeper_at = i
        if keeper_at >= 0:
            sel[keeper_at] = False
        return _share_out(cfg, sf, si, hi, pm, mates, sel, nm, 1, plan_i, targets, inp, ws, lazy)
    si[I_IN_DEF] = si[I_LS_ASSIGN] == 1 and si[I_LS_INDEX] == 1
    number = int(cfg[C_NUMBER])
    mine = hypot(-cfg[C_HL] - inp[X_X], 0.0 - inp[X_Y])
    n = 0
    for i in range(nm):
        m = mates[i]
        if sel[i] and hi[m, J_CALLING] == 0:
            ws[W_NUM, n], ws[W_DIST, n], ws[W_CALL, n] = m, pm[m, P_DOG], hi[m, J_DEF]
            n += 1
        else:
            sel[i] = False
    holding = si[I_IN_DEF] != 0
    eps, delta, lam = cfg[C_DF_EPS], cfg[C_DF_DELTA], cfg[C_DF_LAMBDA]
    if cfg[C_INCUMBENT] != 0.0:
        defending = incumbent_claim(number, mine, ws[W_NUM], ws[W_DIST], ws[W_CALL], n, holding,
                                    eps, delta, lam)  # fmt: skip
    else:
        defending = tiered_claim(number, mine, ws[W_NUM], ws[W_DIST], ws[W_CALL], n, holding,
                                 eps, delta, lam)  # fmt: skip
    if defending or n_slots < 3:
        return 1
    out_at = -1
    for i in range(nm):
        m = mates[i]
        if sel[i] and hi[m, J_DEF] != 0:
            if out_at < 0 or pm[m, P_DOG] < pm[mates[out_at], P_DOG]:
                out_at = i
    if out_at >= 0:
        sel[out_at] = False
    return _share_out(cfg, sf, si, hi, pm, mates, sel, nm, 2, plan_i, targets, inp, ws, lazy)


@jit
def _share_out(cfg: np.ndarray, sf: np.ndarray, si: np.ndarray, hi: np.ndarray,
               pm: np.ndarray, mates: np.ndarray, sel: np.ndarray, nm: int, first: int,
               plan_i: np.ndarray, targets: np.ndarray, inp: np.ndarray, ws: np.ndarray,
               lazy: tuple) -> int:  # fmt: skip
    """``PlaybookBrain._share_out`` among this robot and the teammates ``mates[i]`` with
    ``sel[i]``."""
    n_slots = plan_i[Q_N]
    number = int(cfg[C_NUMBER])
    goalie = int(cfg[C_GOALIE])
    now = inp[X_NOW]
    words = si[I_POOL_NOW : I_POOL_NOW + 4]
    words[:] = 0
    words[number >> 6] |= np.int64(1) << (number & 63)
    count = 1
    for i in range(nm):
        m = mates[i]
        if sel[i] and m != goalie:
            words[m >> 6] |= np.int64(1) << (m & 63)
            count += 1
    same = plan_i[Q_NAME] == si[I_SK_NAME] and first == si[I_SK_FIRST] and n_slots == si[I_SK_N]
    for w in range(4):
        same = same and words[w] == si[I_POOL + w]
    due = now - sf[F_SLOT_SINCE] >= cfg[C_REASSIGN]
    if same and not due:
        return si[I_SLOT_INDEX]
    if n_slots <= first:
        index = n_slots - 1
    elif count == 1:
        index = first
    else:
        index = _least_distance(cfg, si, hi, pm, mates, sel, nm, first, n_slots, targets,
                                inp, ws, plan_i, lazy)  # fmt: skip
    si[I_SK_NAME], si[I_SK_FIRST], si[I_SK_N] = plan_i[Q_NAME], first, n_slots
    for w in range(4):
        si[I_POOL + w] = words[w]
    si[I_SLOT_INDEX] = index
    sf[F_SLOT_SINCE] = now
    return index


@jit
def _least_distance(cfg: np.ndarray, si: np.ndarray, hi: np.ndarray, pm: np.ndarray,
                    mates: np.ndarray, sel: np.ndarray, nm: int, first: int, n_slots: int,
                    targets: np.ndarray, inp: np.ndarray, ws: np.ndarray, plan_i: np.ndarray,
                    lazy: tuple) -> int:  # fmt: skip
    """The share-out itself (``assign_min_distance`` with the stay bonus): the rows in
    player-number order, this robot among them."""
    number = int(cfg[C_NUMBER])
    goalie = int(cfg[C_GOALIE])
    n = 0
    me = -1
    for i in range(nm + 1):
        m = mates[i] if i < nm else MAX_PLAYERS
        if me < 0 and number < m:
            me = n
            ws[W_X, n], ws[W_Y, n] = inp[X_X], inp[X_Y]
            ws[W_STAY, n] = si[I_SLOT] - first
            n += 1
        if i < nm and sel[i] and m != goalie:
            ws[W_X, n], ws[W_Y, n] = pm[m, P_X], pm[m, P_Y]
            ws[W_STAY, n] = hi[m, J_SLOT] - first
            n += 1
    m_slots = n_slots - first
    sx = np.empty(m_slots)
    sy = np.empty(m_slots)
    for j in range(m_slots):
        t = _target(lazy[0], lazy[1], lazy[2], plan_i, lazy[3], targets, first + j)
        sx[j], sy[j] = t[T_X], t[T_Y]
    stay = np.empty(n, dtype=np.int64)
    for i in range(n):
        stay[i] = int(ws[W_STAY, i])
    got = np.empty(n, dtype=np.int64)
    bonus = cfg[C_KEEPER_BONUS] if cfg[C_KEEPS] != 0.0 else cfg[C_ASSIGN_BONUS]
    assign_min_distance(ws[W_X], ws[W_Y], stay, n, sx, sy, m_slots, bonus, got)
    mine = got[me]
    return first + mine if mine >= 0 else n_slots - 1


# -- set-up (Python) -------------------------------------------------------------------------


class Names:
    """The name table behind the int codes of roles, sub-roles and formations (one per
    process: codes never change once given). The first codes are ``FIXED_NAMES``."""

    def __init__(self) -> None:
        self.names: list[str] = list(FIXED_NAMES)
        self.codes: dict[str, int] = {n: i for i, n in enumerate(FIXED_NAMES)}

    def code(self, name: str) -> int:
        c = self.codes.get(name)
        if c is None:
            c = self.codes[name] = len(self.names)
            self.names.append(name)
        return c


NAMES = Names()
STATE_CODES = {"INITIAL": S_INITIAL, "READY": S_READY, "SET": S_SET, "PLAYING": S_PLAYING,
               "FINISHED": S_FINISHED}  # fmt: skip
FAIL_SAFE_CODES = {"seed": FS_SEED, "zones": FS_ZONES}


def unsupported(config: object, numbers: Iterable[int]) -> str:
    """Why a team with brain ``config`` and these player numbers has no compiled brain ("":
    it has one): a decider, send policy or fail-safe it does not know, or a player number
    without a backup position."""
    from coordination.brain.config import BrainConfig
    from coordination.fast.brain_rules import DECIDER_CODES, POLICY_CODES
    from coordination.situational import BACKUP_PLAYER_NUMBERS

    assert isinstance(config, BrainConfig)
    if config.decider not in DECIDER_CODES:
        return f"decider {config.decider!r}"
    if config.send_policy not in POLICY_CODES:
        return f"send policy {config.send_policy!r}"
    if config.fail_safe not in FAIL_SAFE_CODES:
        return f"fail-safe {config.fail_safe!r}"
    bad = [n for n in numbers if n not in BACKUP_PLAYER_NUMBERS]
    return f"player numbers {bad}" if bad else ""


def pack_config(config: object, field: object, team: int, number: int,
                goalie: int | None) -> np.ndarray:  # fmt: skip
    """``cfg`` for robot ``number`` of ``team`` (``goalie``: the playbook's goalie number, None
    when it plans none) with ``BrainConfig`` ``config`` on ``FieldGeometry`` ``field``."""
    from coordination.brain.config import BrainConfig
    from coordination.deciders import INCUMBENT_DEFENDER, KEEPS_CLAIM
    from coordination.fast.brain_rules import DECIDER_CODES, POLICY_CODES
    from coordination.situational import BACKUP_PLAYER_NUMBERS, backup_position
    from playbook.field import FieldGeometry

    assert isinstance(config, BrainConfig) and isinstance(field, FieldGeometry)
    c = config
    v = np.zeros(N_CONFIG)
    box, third = field.region("own_goal_box"), field.region("back_third")
    v[C_NUMBER], v[C_TEAM] = number, team
    v[C_GOALIE] = goalie if goalie is not None else -1
    v[C_IS_GOALIE] = number == goalie
    v[C_DECIDER], v[C_POLICY] = DECIDER_CODES[c.decider], POLICY_CODES[c.send_policy]
    v[C_KEEPS], v[C_INCUMBENT] = c.decider in KEEPS_CLAIM, c.decider in INCUMBENT_DEFENDER
    v[C_FAIL_SAFE], v[C_TEAM_BALL] = FAIL_SAFE_CODES[c.fail_safe], c.team_ball
    v[C_PREDICT] = c.predict_mates
    v[C_MATE_TIMEOUT:C_KEEPER_DEBOUNCE + 1] = (
        c.mate_timeout_s, c.comm_timeout_s, c.own_ball_trust_s, c.search_after_s,
        c.reassign_period_s, c.formation_debounce_s, c.kickoff_circle_s, c.assign_stay_bonus_m,
        c.role_debounce_s, c.handover_margin_s, c.handover_ratio, c.claim_hold_s,
        c.claim_order_s, c.keeper_stay_bonus_m, c.keeper_resume_s, c.keeper_takeover_hold_s,
        c.keeper_debounce_s,
    )  # fmt: skip
    ch, df, r, ct, s = c.chaser_thresholds, c.defender_thresholds, c.robot, c.chase, c.send
    v[C_CH_EPS:C_DF_LAMBDA + 1] = (ch.epsilon, ch.delta, ch.lambda_, df.epsilon, df.delta,
                                  df.lambda_)  # fmt: skip
    v[C_SPEED : C_GET_UP + 1] = (r.forward_speed_mps, r.turn_speed_radps, r.get_up_time_s)
    v[C_LINED_BONUS:C_MIN_FRAMES + 1] = (ct.lined_up_bonus_s, ct.alignment_tolerance_rad,
                                        ct.few_frames_penalty_s, ct.min_ball_frames)  # fmt: skip
    p, b = c.prediction, c.ball_fusion
    v[C_SIG0], v[C_SIG_GROWTH] = p.chase_sigma0_s, p.chase_sigma_growth
    v[C_BALL_MOVED:C_SEND_RATE + 1] = (s.ball_moved_m, s.pose_moved_m, s.event_fraction,
                                      s.keep_alive_fraction, s.keep_alive_s, s.window,
                                      c.send_rate_hz)  # fmt: skip
    v[C_FB_SIGMA0:C_FB_MAX_AGE + 1] = (b.sigma0_m, b.sigma_per_m, b.roll_mps, b.gate_m,
                                      b.max_age_s)  # fmt: skip
    v[C_HL], v[C_HW] = field.half_length, field.half_width
    v[C_CIRCLE_D] = field.centre_circle_diameter
    v[C_BOX_X0 : C_BOX_Y1 + 1] = (box.x_min, box.y_min, box.x_max, box.y_max)
    v[C_THIRD_X1] = third.x_max
    for n in BACKUP_PLAYER_NUMBERS:
        v[C_BACKUP + 2 * n : C_BACKUP + 2 * n + 2] = backup_position(n, field)
    return v
