"""``coordination.fast.chase_time`` against ``coordination.chase_time``."""

# ruff: noqa: B023 - each lambda is called at once, in the iteration that made it

import math

import numpy as np
from fast_equal import check

from coordination import chase_time as ref
from coordination.fast import chase_time as fast

CONFIGS = [ref.RobotConfig(), ref.RobotConfig(0.25, 0.7, 4.0)]
PARAMS = [ref.ChaseTimeParams(), ref.ChaseTimeParams(0.0, 0.0, 0.0, 0),
          ref.ChaseTimeParams(lined_up_bonus_s=5.0, alignment_tolerance_rad=math.pi)]  # fmt: skip


def _point(rng: np.random.Generator) -> tuple[float, float]:
    if rng.random() < 0.2:  # on a grid: coincident points, exact alignments
        return tuple(float(v) for v in rng.integers(-3, 4, 2) * 0.5)
    return tuple(float(v) for v in rng.uniform(-5.0, 5.0, 2))


def test_chase_time_and_lined_up_equal_the_reference():
    rng = np.random.default_rng(1600)
    for i in range(3000):
        x, y = _point(rng)
        th = float(rng.choice([0.0, math.pi, -math.pi, rng.uniform(-7.0, 7.0)]))
        b, g = _point(rng), _point(rng)
        if i % 7 == 0:
            b = (x, y)
        if i % 11 == 0:
            g = b
        fallen, frames = bool(rng.random() < 0.3), int(rng.integers(-1, 6))
        cfg, par = CONFIGS[i % 2], PARAMS[i % 3]
        rc, pp = fast.pack_robot_config(cfg), fast.pack_chase_params(par)
        tol = float(rng.choice([0.0, par.alignment_tolerance_rad, rng.uniform(0, math.pi)]))
        check(
            lambda: ref.chase_time((x, y, th), b, g, fallen=fallen, ball_frames_seen=frames,
                                   config=cfg, params=par),
            lambda: fast.chase_time(x, y, th, *b, *g, fallen, frames, rc, pp),
            (x, y, th, b, g, fallen, frames),
        )  # fmt: skip
        check(
            lambda: ref.is_lined_up((x, y), b, g, tol),
            lambda: fast.is_lined_up(x, y, *b, *g, tol),
            (x, y, b, g, tol),
        )


def test_non_finite_inputs_raise_alike():
    rc, pp = fast.pack_robot_config(CONFIGS[0]), fast.pack_chase_params(PARAMS[0])
    for bad in (math.inf, -math.inf, math.nan, 1e308):
        check(lambda: ref.chase_time((bad, 1e308, 0.0), (0.0, 0.0), (4.5, 0.0), fallen=False,
                                     ball_frames_seen=3, config=CONFIGS[0], params=PARAMS[0]),
              lambda: fast.chase_time(bad, 1e308, 0.0, 0.0, 0.0, 4.5, 0.0, False, 3, rc, pp),
              bad)  # fmt: skip
