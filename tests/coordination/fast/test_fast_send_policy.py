"""``coordination.fast.send_policy`` against every registered policy of
``coordination.send_policy``."""

import math

import numpy as np
import pytest

from coordination import send_policy as ref
from coordination.fast import codes
from coordination.fast import send_policy as fast

ROLES = ["NONE", "CHASER", "DEFENDER", "SUPPORTER"]
PARAMS = [ref.SendParams(), ref.SendParams(0.0, 0.0, 0.0, 0.0, 0.0, 1),
          ref.SendParams(1.0, 0.25, 1.0, 3.0, 2.0, 5)]  # fmt: skip


def role_code(name: str) -> int:
    return ROLES.index(name)


def _said(rng: np.random.Generator, base: ref.Said | None = None) -> ref.Said:
    """A Said, often one that differs from ``base`` in one thing only."""
    if base is not None and rng.random() < 0.6:
        ball = base.ball
        if ball is not None and rng.random() < 0.5:
            d = float(rng.choice([0.0, 0.25, 0.5, 1.0, rng.uniform(0, 1)]))
            ball = (ball[0] + d, ball[1])
        pose = base.pose
        if rng.random() < 0.5:
            d = float(rng.choice([0.0, 0.25, 0.5, rng.uniform(0, 1)]))
            pose = (pose[0], pose[1] + d)
        return ref.Said(base.role, base.calling if rng.random() < 0.8 else not base.calling,
                        base.slot if rng.random() < 0.8 else 255, ball, pose)  # fmt: skip
    ball = None if rng.random() < 0.3 else tuple(float(v) for v in rng.uniform(-4, 4, 2))
    return ref.Said(str(rng.choice(ROLES)), bool(rng.random() < 0.4),
                    int(rng.choice([0, 1, 2, 255])), ball,
                    tuple(float(v) for v in rng.uniform(-4, 4, 2)))  # fmt: skip


@pytest.mark.parametrize("name", list(ref.SEND_POLICIES))
def test_every_policy_equals_the_reference(name):
    policy, code = ref.get_send_policy(name), codes.POLICY_CODES[name]
    rng = np.random.default_rng(1640 + code)
    for i in range(3000):
        params = PARAMS[i % len(PARAMS)]
        now = float(rng.uniform(0, 600))
        gaps = rng.choice([0.0, 0.1, 0.5, 1.0, 2.5, 5.0], int(rng.integers(0, 6)))
        sent_at = tuple(float(now - g) for g in np.cumsum(gaps)[::-1])
        last = None if rng.random() < 0.15 else _said(rng)
        current = _said(rng, last)
        budget = float(rng.choice([math.inf, 0.0, -1.0, 1.0, 300.0, 1200.0]))
        seconds = float(rng.choice([0.0, -1.0, 600.0, rng.uniform(0, 600)]))
        senders = int(rng.integers(0, 8))
        inputs = ref.SendInputs(now, sent_at, last, current, bool(rng.random() < 0.2), budget,
                                seconds, senders, float(rng.choice([0.0, 1 / 6, 0.5])))  # fmt: skip
        verdict = policy(inputs, params)
        empty = np.zeros(fast.N_SAID)
        got = fast.send(
            code, now, np.array(sent_at, dtype=np.float64), last is not None,
            fast.pack_said(last, role_code) if last is not None else empty,
            fast.pack_said(current, role_code), inputs.conflict, budget, seconds, senders,
            inputs.min_interval_s, fast.pack_send_params(params),
        )  # fmt: skip
        assert got == (verdict.send, codes.REASON_CODES[verdict.reason]), (inputs, params)
        assert type(got[0]) is bool


def test_pace_and_keep_alive():
    rng = np.random.default_rng(1645)
    for _ in range(3000):
        budget = float(rng.choice([math.inf, 0.0, -1.0, 1.0, rng.uniform(0, 1200)]))
        seconds = float(rng.choice([0.0, -1.0, rng.uniform(0, 600)]))
        senders = int(rng.integers(-1, 8))
        pace = ref.budget_pace_s(budget, seconds, senders)
        got = fast.budget_pace_s(budget, seconds, senders)
        assert got == pace or (math.isnan(got) and math.isnan(pace))
        params = PARAMS[int(rng.integers(0, 3))]
        assert fast.keep_alive_s(pace, fast.pack_send_params(params)) == ref.keep_alive_s(
            pace, params
        )


def test_unknown_policy_raises():
    with pytest.raises(ValueError):
        fast.send(9, 0.0, np.zeros(0), False, np.zeros(8), np.zeros(8), False, 1.0, 1.0, 1,
                  0.0, fast.pack_send_params(PARAMS[0]))  # fmt: skip
