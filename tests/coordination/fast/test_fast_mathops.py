"""``coordination.fast.mathops`` against CPython's own ``math.hypot`` / ``math.dist``."""

# ruff: noqa: B023 - each lambda is called at once, in the iteration that made it

import math

import numpy as np
from fast_equal import check

from coordination.fast.mathops import dist2, hypot, pymax, pymin, pypow, wrap_angle
from playbook.runtime import wrap_angle as ref_wrap

EDGES = [0.0, -0.0, 1.0, -1.0, 3.0, 4.0, 5e-324, 1e-310, 1e-300, 1e300, 1.7e308, math.inf,
         -math.inf, math.nan, math.pi, 2.0**-1022]  # fmt: skip


def test_hypot_is_cpythons_on_field_sized_and_extreme_values():
    rng = np.random.default_rng(16)
    pairs = [tuple(p) for p in rng.normal(0.0, 5.0, (20000, 2))]
    pairs += [tuple(p) for p in np.exp(rng.uniform(-690.0, 700.0, (5000, 2)))]
    pairs += [tuple(p) for p in rng.normal(0.0, 1e-310, (5000, 2))]  # subnormal
    pairs += [tuple(p) for p in rng.integers(-20, 20, (2000, 2)).astype(float) * 0.25]
    pairs += [(a, b) for a in EDGES for b in EDGES]
    for a, b in pairs:
        check(lambda: math.hypot(a, b), lambda: hypot(a, b), (a, b))
        check(lambda: math.dist((a, 1.5), (b, -2.0)), lambda: dist2(a, 1.5, b, -2.0), (a, b))


def test_hypot_is_cpythons_at_every_binary_exponent():
    # The scale is made from the larger value's exponent bits: every exponent, its
    # neighbours, with a smaller and an equal partner.
    tops = [2.0**k for k in range(-1074, 1024)]
    tops += [math.nextafter(t, math.inf) for t in tops] + [math.nextafter(t, 0.0) for t in tops]
    for t in tops:
        for b in (0.0, t, t * 0.75, math.nextafter(t, 0.0), t * 2.0**-30):
            check(lambda: math.hypot(t, b), lambda: hypot(t, b), (t, b))
            check(lambda: math.hypot(b, -t), lambda: hypot(b, -t), (b, t))


def test_wrap_angle_min_max_are_pythons():
    rng = np.random.default_rng(17)
    values = list(rng.normal(0.0, 20.0, 5000)) + EDGES + [-math.pi, 3 * math.pi, -3 * math.pi]
    for a in values:
        check(lambda: ref_wrap(a), lambda: wrap_angle(a), a)
    for a in EDGES:
        for b in EDGES:
            check(lambda: min(a, b), lambda: pymin(a, b), (a, b))
            check(lambda: max(a, b), lambda: pymax(a, b), (a, b))


def test_pow_is_cpythons():
    rng = np.random.default_rng(18)
    values = rng.uniform(0.05, 5.0, 20000).tolist() + np.exp(rng.uniform(-100, 100, 5000)).tolist()
    for a in values:
        for y in (2.0, 0.5, 3.0):
            check(lambda: a**y, lambda: pypow(a, y), (a, y))
