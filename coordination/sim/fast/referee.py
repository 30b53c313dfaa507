"""The referee's per-frame checks, compiled: whether ``Referee.update`` would do anything at
all this frame. Most frames it does nothing (no state is due to change, the ball is in, no
penalty falls due, both goal boxes are legal), and then the fast path skips the Python
referee; any other frame goes to the reference ``Referee.update`` itself, so every action,
event and counter is the reference's by construction.

The referee's constants travel as one flat array (``pack_referee``; ``R_*`` indices); its
state names as ``STATE_CODES``."""

from __future__ import annotations

import math

import numpy as np

from coordination.fast import jit
from coordination.sim.referee import FINISHED, INITIAL, PLAYING, READY, SET, Referee

STATE_CODES = {INITIAL: 0, READY: 1, SET: 2, PLAYING: 3, FINISHED: 4}
(R_MATCH_SECONDS, R_INITIAL, R_READY, R_SET, R_PAST_END, R_PAST_SIDE, R_BOX_X_MIN, R_BOX_Y_MIN,
 R_BOX_X_MAX, R_BOX_Y_MAX, R_BOX_LIMIT) = range(11)  # fmt: skip


def pack_referee(ref: Referee) -> np.ndarray:
    """The constants ``quiet`` reads, by the reference's own expressions."""
    f, c = ref.field, ref.config
    box = f.region("own_goal_box")
    r = ref._ball_r
    return np.array([
        ref.match_seconds, c.initial_seconds, c.ready_seconds, c.set_seconds,
        f.half_length + r, f.half_width + r, box.x_min, box.y_min, box.x_max, box.y_max,
        float(c.goal_box_limit),
    ], dtype=np.float64)  # fmt: skip


def quiet_inputs(ref: Referee) -> tuple[int, float, float, float, float]:
    """The referee's changing state that ``quiet`` reads: (state code, state since, when the
    next scheduled penalty is due, the two teams' illegal-defence clocks)."""
    pending = ref._pending[0].at_s if ref._pending else math.inf
    return (STATE_CODES[ref.state], ref.state_since, pending, ref._illegal_for[0],
            ref._illegal_for[1])  # fmt: skip


@jit
def quiet(now, code, since, pending_at, illegal0, illegal1, r, ball_x, ball_y, poses, on_field,
          penalized_until, teams):  # fmt: skip
    """True when ``Referee.update`` at ``now`` would return no action and change nothing:
    no penalised robot is due back (``_penalties``), no scheduled penalty is due, the match
    is not over, no state is due to change, and in PLAYING the ball is in (``_ball_rules``)
    and no goal box holds too many robots nor has an illegal-defence clock running
    (``_illegal_defence``)."""
    for i in range(on_field.size):
        until = penalized_until[i]
        if not on_field[i] and until <= now and math.isfinite(until):
            return False
    if pending_at <= now or code == 4 or now >= r[R_MATCH_SECONDS]:
        return False
    elapsed = now - since
    if code == 0:
        return not elapsed >= r[R_INITIAL]
    if code == 1:
        return not elapsed >= r[R_READY]
    if code == 2:
        return not elapsed >= r[R_SET]
    if abs(ball_x) > r[R_PAST_END] or abs(ball_y) > r[R_PAST_SIDE]:
        return False
    if illegal0 != 0.0 or illegal1 != 0.0:
        return False
    inside0 = 0
    inside1 = 0
    for i in range(on_field.size):
        if not on_field[i]:
            continue
        sign = 1.0 if teams[i] == 0 else -1.0
        x, y = sign * poses[i, 0], sign * poses[i, 1]
        if r[R_BOX_X_MIN] <= x <= r[R_BOX_X_MAX] and r[R_BOX_Y_MIN] <= y <= r[R_BOX_Y_MAX]:
            if teams[i] == 0:
                inside0 += 1
            else:
                inside1 += 1
    return inside0 <= r[R_BOX_LIMIT] and inside1 <= r[R_BOX_LIMIT]
