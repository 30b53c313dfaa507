"""``coordination.fast.teammates`` against ``coordination.teammates`` and the brain's
``Heard`` / ``Predicted`` (``coordination.brain.mates``)."""

# ruff: noqa: B023 - each lambda is called at once, in the iteration that made it

import math

import numpy as np
from fast_equal import check, same

from coordination.brain.mates import Heard, predicted_by_reference
from coordination.chase_time import RobotConfig
from coordination.fast import teammates as fast
from coordination.fast.chase_time import pack_robot_config
from coordination.fast.messages import pack_message
from coordination.messages import ROLE_CODES, TeamMessage
from coordination.teammates import (
    PredictionParams,
    chase_sigma,
    dead_period_s,
    is_alive,
    predict,
    predicted_chase_time,
    predicted_pose,
    reported_ball,
)

ROBOTS = [RobotConfig(), RobotConfig(0.2, 0.5, 5.0)]
PARAMS = [PredictionParams(), PredictionParams(0.0, 1.0, 0.1, 0.3)]
OPP, OWN = (4.5, 0.0), (-4.5, 0.0)


def random_message(rng: np.random.Generator) -> TeamMessage:
    grid = rng.random() < 0.3

    def pt(scale: float) -> tuple[float, float]:
        if grid:
            return tuple(float(v) for v in rng.integers(-2, 3, 2) * 0.5)
        return tuple(float(v) for v in rng.uniform(-scale, scale, 2))

    x, y = pt(4.5)
    target = None if rng.random() < 0.15 else (pt(4.5) if rng.random() < 0.8 else (x, y))
    return TeamMessage(
        player_number=int(rng.integers(1, 8)), team=1,
        pose_field=(x, y, float(rng.uniform(-4.0, 4.0))), ball_relative=pt(3.0),
        ball_age_s=float(rng.choice([0.0, math.inf, rng.uniform(0, 6)])),
        ball_seen=bool(rng.random() < 0.7),
        chase_time_s=float(rng.choice([0.0, math.inf, rng.uniform(0, 30)])),
        distance_to_own_goal_m=float(rng.uniform(0, 9)),
        role=str(rng.choice(list(ROLE_CODES))), calling=bool(rng.random() < 0.4),
        fallen=bool(rng.random() < 0.2), sequence=int(rng.integers(0, 0x10000)),
        target_field=target, walk_speed_mps=float(rng.choice([0.0, 0.3, rng.uniform(0, 1)])),
        lined_up=bool(rng.random() < 0.3), slot=int(rng.choice([0, 1, 2, 255])),
    )  # fmt: skip


def _setup(rng: np.random.Generator, i: int):
    """A random message, packed, the i-th settings packed, and when it arrived."""
    msg = random_message(rng)
    robot, params = ROBOTS[i % 2], PARAMS[i % 2]
    return (msg, pack_message(msg), robot, params, pack_robot_config(robot),
            fast.pack_prediction_params(params), float(rng.uniform(0, 100)))  # fmt: skip


def _random_ball(rng: np.random.Generator):
    """A ball (None sometimes) and its (known, x, y)."""
    ball = None if rng.random() < 0.2 else tuple(float(v) for v in rng.uniform(-4, 4, 2))
    return ball, (ball is not None, *(ball or (0.0, 0.0)))


def test_prediction_equals_the_reference():
    rng = np.random.default_rng(1620)
    for i in range(3000):
        msg, m, robot, params, r, q, at = _setup(rng, i)
        now = at + float(rng.choice([0.0, -0.5, rng.uniform(0, 8)]))
        ball, (known, bx, by) = _random_ball(rng)
        age = max(0.0, now - at)
        rb = reported_ball(msg)
        assert same(fast.reported_ball(m), (False, 0.0, 0.0) if rb is None else (True, *rb))
        check(lambda: predicted_pose(msg, age), lambda: fast.predicted_pose(m, age), msg)
        check(lambda: predicted_pose(msg, -1.0), lambda: fast.predicted_pose(m, -1.0), msg)
        pose = predicted_pose(msg, age)
        check(lambda: predicted_chase_time(msg, age, pose, ball=ball, opponent_goal=OPP,
                                           robot=robot),
              lambda: fast.predicted_chase_time(m, age, *pose, known, bx, by, *OPP, r),
              (msg, age, ball))  # fmt: skip
        p = predict(msg, at, now, ball=ball, opponent_goal=OPP, robot=robot, params=params)
        expect = (p.age_s, *p.pose, p.chase_time_s, p.chase_sigma_s, p.position_sigma_m)
        assert same(fast.predict(m, at, now, known, bx, by, *OPP, r, q), expect), msg
        assert fast.chase_sigma(q, age) == chase_sigma(params, age)


def test_heard_and_predicted_equal_the_brains():
    rng = np.random.default_rng(1621)
    for i in range(3000):
        msg, m, robot, params, r, q, at = _setup(rng, i)
        called_at = float(rng.choice([math.inf, at, at - rng.uniform(0, 20)]))
        h = Heard(msg, at, called_at)
        got = fast.heard(m, at, called_at)
        assert same(got, (*h.ball, h.chaser.chase_time, h.chaser.ball_distance,
                          h.chaser.claim_age, h.defender.distance_to_own_goal,
                          *h.position)), msg  # fmt: skip
        assert h.chaser.chase_sigma == 0.0 and h.chaser.lined_up_bonus == 0.0
        now = at + float(rng.choice([0.0, -0.5, rng.uniform(0, 8)]))
        ball, (known, bx, by) = _random_ball(rng)
        bonus = float(rng.choice([0.0, 1.0]))
        kw = dict(opponent_goal=OPP, own_goal=OWN, robot=robot, params=params,
                  lined_up_bonus_s=bonus)  # fmt: skip
        got = fast.heard_predicted(m, at, h.called_at, now, known, bx, by, *OPP, *OWN, r, q,
                                   bonus)  # fmt: skip
        for p in (h.predicted(now, ball, **kw), predicted_by_reference(h, now, ball, **kw)):
            c = p.chaser
            assert same(got, (*p.position, c.chase_time, c.ball_distance, c.chase_sigma,
                              c.lined_up_bonus, c.claim_age,
                              p.defender.distance_to_own_goal)), (msg, now, ball)  # fmt: skip


def test_dead_period_and_alive():
    rng = np.random.default_rng(1622)
    for _ in range(2000):
        base = float(rng.choice([0.0, 4.5, rng.uniform(0, 10)]))
        keep = float(rng.choice([math.inf, 2.25, 0.0, rng.uniform(0, 20)]))
        check(lambda: dead_period_s(base, keep), lambda: fast.dead_period_s(base, keep),
              (base, keep))  # fmt: skip
        active = [int(v) for v in rng.integers(1, 8, int(rng.integers(0, 5)))]
        n, at = int(rng.integers(1, 8)), float(rng.uniform(0, 10))
        now = at + float(rng.choice([0.0, base, rng.uniform(0, 10)]))
        timeout = float(rng.choice([base, -1.0]))
        arr = np.array(active, dtype=np.int64)
        check(lambda: is_alive(n, at, now, set(active), timeout),
              lambda: fast.is_alive(n, at, now, arr, timeout), (n, at, now, active, timeout))  # fmt: skip
