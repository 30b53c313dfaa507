"""``coordination.fast.deciders`` against ``coordination.deciders``: every decider that
``configured_decider`` builds, on random candidate lists with many ties."""

# ruff: noqa: B023 - each lambda is called at once, in the iteration that made it

import math

import numpy as np
import pytest
from fast_equal import check

from coordination import deciders as ref
from coordination.fast import deciders as fast
from coordination.fast.roles import pack_thresholds
from coordination.roles import DEFAULT_CHASER_THRESHOLDS, Candidate, Thresholds

TIMES = [0.0, 0.5, 1.0, 1.5, 2.0, 9.0, 10.0, math.inf]
AGES = [0.0, 1.0, 2.0, 3.0, 10.0, 12.0, math.inf]
SETTINGS = [
    {},
    {"handover_margin_s": 0.5, "handover_ratio": 0.9, "claim_hold_s": 0.0, "claim_order_s": 0.0},
    {"handover_margin_s": 2.0, "handover_ratio": 1.0, "claim_hold_s": 1.0, "claim_order_s": 5.0},
]
THRESHOLDS = [DEFAULT_CHASER_THRESHOLDS, Thresholds(0.0, 0.5, 0.0), Thresholds(1.0, 2.0, 0.5)]


def _value(rng: np.random.Generator, grid: list[float], hi: float) -> float:
    return float(rng.choice(grid)) if rng.random() < 0.5 else float(rng.uniform(0.0, hi))


def random_candidates(rng: np.random.Generator, n: int) -> list[Candidate]:
    numbers = rng.permutation(7)[:n] + 1
    return [
        Candidate(int(k), _value(rng, TIMES, 12.0), bool(rng.random() < 0.4),
                  _value(rng, TIMES, 6.0), _value(rng, [0.0, 0.5, 1.0], 2.0),
                  float(rng.choice([0.0, 1.0])), _value(rng, AGES, 15.0))
        for k in numbers
    ]  # fmt: skip


@pytest.mark.parametrize("name", list(ref.DECIDERS))
def test_every_configured_decider_equals_the_reference(name):
    rng = np.random.default_rng(1602 + list(ref.DECIDERS).index(name))
    for i in range(2500):
        settings = SETTINGS[i % len(SETTINGS)]
        decider = ref.configured_decider(name, **settings)
        packed = fast.pack_decider(name, **settings)
        me, *mates = random_candidates(rng, int(rng.integers(1, 8)))
        was = bool(rng.random() < 0.5)
        th = THRESHOLDS[i % len(THRESHOLDS)]
        t, m, ms = pack_thresholds(th), fast.pack_candidate(me), fast.pack_candidates(mates)
        check(
            lambda: decider(me, mates, was_chasing=was, thresholds=th),
            lambda: fast.decide(packed, m, ms, was, t),
            (name, settings, me, mates, was),
        )


def test_pack_decider_checks_as_configured_decider():
    with pytest.raises(KeyError):
        fast.pack_decider("nobody")
    with pytest.raises(ValueError):
        fast.pack_decider("keeper", handover_ratio=0.0)
    assert fast.KEEPS_CLAIM_CODES == {fast.KEEPER}
    assert fast.INCUMBENT_DEFENDER_CODES == {fast.FORECAST}


def test_takeover_held_and_resumes_claim():
    rng = np.random.default_rng(1603)
    for _ in range(2000):
        since = float(rng.choice([math.inf, 0.0, 1.0, rng.uniform(0, 5)]))
        now = float(rng.choice([0.0, 1.0, 3.0, rng.uniform(0, 5)]))
        claims, called = bool(rng.random() < 0.6), bool(rng.random() < 0.5)
        hold = float(rng.choice([0.0, 2.0, rng.uniform(0, 3)]))
        check(lambda: ref.takeover_held(since, now, claims=claims, called=called, hold_s=hold),
              lambda: fast.takeover_held(since, now, claims, called, hold),
              (since, now, claims, called, hold))  # fmt: skip
        flags = [bool(v) for v in rng.random(3) < 0.6]
        live = float(rng.choice([-math.inf, 0.0, 2.0, rng.uniform(0, 5)]))
        check(
            lambda: ref.resumes_claim(
                was_claim=flags[0],
                known=flags[1],
                chase_plan=flags[2],
                now=now,
                live_at=live,
                resume_s=hold,
            ),
            lambda: fast.resumes_claim(*flags, now, live, hold),
            (flags, now, live, hold),
        )
