"""Chase time (seed 4.2.5): "the estimated time it will take a robot to get to the soccer ball"."""

from __future__ import annotations

import math

import pytest
from hypothesis import given
from hypothesis import strategies as st

from coordination.chase_time import ChaseTimeParams, RobotConfig, chase_time, is_lined_up

CONFIG = RobotConfig(forward_speed_mps=0.3, turn_speed_radps=1.0, get_up_time_s=3.0)
PARAMS = ChaseTimeParams(
    lined_up_bonus_s=1.0,
    alignment_tolerance_rad=math.radians(20.0),
    few_frames_penalty_s=2.0,
    min_ball_frames=3,
)
GOAL = (4.5, 0.0)


def t(pose, ball, *, fallen=False, frames=10, goal=GOAL, params=PARAMS):
    return chase_time(
        pose, ball, goal, fallen=fallen, ball_frames_seen=frames, config=CONFIG, params=params
    )


# (why, pose, ball, keyword overrides, expected seconds) — hand-computed at 0.3 m/s, 1 rad/s.
TABLE = [
    (
        "walk only: 1.5 m straight ahead, off the goal line",
        (0, 1, -math.pi / 2),
        (0, -0.5),
        {},
        5.0,
    ),
    ("turn first: ball 0.6 m behind, facing the goal", (0, 2, 0), (-0.6, 2), {}, 2.0 + math.pi),
    ("fallen: add the get-up time", (0, 1, -math.pi / 2), (0, -0.5), {"fallen": True}, 8.0),
    ("ball seen in too few recent frames", (0, 1, -math.pi / 2), (0, -0.5), {"frames": 2}, 7.0),
    ("enough frames: no penalty", (0, 1, -math.pi / 2), (0, -0.5), {"frames": 3}, 5.0),
    ("lined up behind the ball toward the goal: bonus", (0, 0, 0), (0.6, 0), {}, 1.0),
    (
        "lined up but facing away: turn plus walk minus bonus",
        (0, 0, math.pi),
        (0.6, 0),
        {},
        2.0 + math.pi - 1.0,
    ),
    ("never negative: bonus larger than the time", (0, 0, 0), (0.15, 0), {}, 0.0),
]


@pytest.mark.parametrize(
    ("pose", "ball", "kw", "expected"), [r[1:] for r in TABLE], ids=[r[0] for r in TABLE]
)
def test_chase_time_table(pose, ball, kw, expected):
    assert t(pose, ball, **kw) == pytest.approx(expected, abs=1e-9)


@pytest.mark.parametrize(
    ("robot", "ball", "expected"),
    [
        ((0.0, 0.0), (1.0, 0.0), True),  # straight behind
        ((0.0, 0.0), (1.0, 0.2), True),  # 11.3 deg up to the ball, then 3.3 down to goal: 14.6
        ((0.0, 0.0), (1.0, 0.3), False),  # 16.7 + 4.9 = 21.6 deg, just outside 20
        ((2.0, 0.0), (1.0, 0.0), False),  # in front of the ball
        ((1.0, 0.0), (1.0, 0.0), False),  # on the ball: direction undefined, no bonus
    ],
)
def test_lined_up(robot, ball, expected):
    assert is_lined_up(robot, ball, GOAL, math.radians(20.0)) is expected


def test_angle_wraps_the_short_way():
    # Heading 350 deg toward a ball at 10 deg: a 20 deg turn, not 340.
    expected = 1.0 / 0.3 + math.radians(20.0)
    ball = (math.cos(math.radians(10)), 3 + math.sin(math.radians(10)))
    assert t((0, 3, math.radians(350)), ball) == pytest.approx(expected)


@pytest.mark.parametrize(
    "kwargs",
    [
        {"forward_speed_mps": 0.0},
        {"turn_speed_radps": -1.0},
        {"get_up_time_s": math.nan},
        {"forward_speed_mps": math.inf},
    ],
)
def test_bad_config_raises(kwargs):
    with pytest.raises(ValueError):
        RobotConfig(**kwargs)


@pytest.mark.parametrize(
    "kwargs",
    [{"lined_up_bonus_s": -1.0}, {"alignment_tolerance_rad": 4.0}, {"min_ball_frames": -1}],
)
def test_bad_params_raise(kwargs):
    with pytest.raises(ValueError):
        ChaseTimeParams(**kwargs)


def test_bad_inputs_raise():
    with pytest.raises(ValueError):
        t((math.nan, 0, 0), (1, 1))
    with pytest.raises(ValueError):
        t((0, 0, 0), (1, 1), frames=-1)


coord = st.floats(min_value=-6.0, max_value=6.0)


@given(
    x=coord,
    y=coord,
    theta=st.floats(-10, 10),
    bx=coord,
    by=coord,
    fallen=st.booleans(),
    frames=st.integers(0, 10),
)
def test_never_negative_and_penalties_only_add(x, y, theta, bx, by, fallen, frames):
    value = t((x, y, theta), (bx, by), fallen=fallen, frames=frames)
    assert 0.0 <= value < math.inf
    if fallen:
        assert value >= t((x, y, theta), (bx, by), fallen=False, frames=frames)
    assert t((x, y, theta), (bx, by), fallen=fallen, frames=0) >= value
