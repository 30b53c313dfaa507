"""``coordination.fast.roles`` against ``coordination.roles``."""

# ruff: noqa: B023 - each lambda is called at once, in the iteration that made it

import math

import numpy as np
from fast_equal import check, same

from coordination import roles as ref
from coordination.fast import roles as fast

THRESHOLDS = [ref.DEFAULT_CHASER_THRESHOLDS, ref.DEFAULT_DEFENDER_THRESHOLDS,
              ref.Thresholds(0.0, 0.5, 0.0), ref.Thresholds(0.5, 1.0, 0.25)]  # fmt: skip
VALUES = [0.0, 0.25, 0.5, 0.75, 1.0, 1.5, math.inf]


def random_claims(rng: np.random.Generator, n: int, bad: float = 0.0):
    """n robots with unique numbers (1-7), values often tied on a grid, sometimes bad."""
    numbers = [int(v) for v in rng.permutation(7)[:n] + 1]
    out = []
    for k in numbers:
        r = rng.random()
        v = float(rng.choice(VALUES)) if r < 0.5 else float(rng.uniform(0.0, 3.0))
        if rng.random() < bad:
            v = float(rng.choice([-0.1, math.nan]))
        out.append((k, v, bool(rng.random() < 0.4)))
    if rng.random() < bad and len(out) > 1:
        out[1] = (out[0][0], out[1][1], out[1][2])  # a repeated number
    return out


def test_claims_equal_the_reference():
    rng = np.random.default_rng(1601)
    for i in range(4000):
        me, *others = random_claims(rng, int(rng.integers(1, 8)), bad=0.03)
        holding = bool(rng.random() < 0.5)
        th = THRESHOLDS[i % len(THRESHOLDS)]
        t, arr = fast.pack_thresholds(th), fast.pack_claims(others)
        check(
            lambda: ref._claim(me[0], me[1], others, holding, th),
            lambda: fast.tiered_claim(me[0], me[1], arr, holding, t),
            (me, others),
        )
        check(
            lambda: ref.incumbent_claim(me[0], me[1], others, holding=holding, thresholds=th),
            lambda: fast.incumbent_claim(me[0], me[1], arr, holding, t),
            (me, others),
        )
        mates = [ref.DefenderCandidate(*o) for o in others]
        check(
            lambda: ref.decide_defender(
                ref.DefenderCandidate(*me),
                mates,
                was_defending=holding,
                thresholds=th,
            ),
            lambda: fast.decide_defender(me[0], me[1], arr, holding, t),
            (me, others),
        )


def test_empty_and_infinite():
    t = fast.pack_thresholds(ref.DEFAULT_CHASER_THRESHOLDS)
    empty = fast.pack_claims([])
    assert same(fast.tiered_claim(2, 1.0, empty, False, t), True)
    assert same(fast.tiered_claim(2, math.inf, empty, True, t), False)
    assert same(fast.incumbent_claim(2, 0.0, empty, False, t), True)
