"""The teammate model between messages: prediction, uncertainty, drop-out."""

from __future__ import annotations

import math

import pytest

from coordination.chase_time import RobotConfig
from coordination.messages import TeamMessage
from coordination.teammates import (
    DEAD_AFTER_S,
    PredictionParams,
    dead_period_s,
    is_alive,
    predict,
    predicted_pose,
    reported_ball,
)

GOAL = (4.5, 0.0)
ROBOT = RobotConfig(forward_speed_mps=0.25, turn_speed_radps=1.0, get_up_time_s=3.0)


def msg(pose=(0.0, 0.0, 0.0), target=(0.0, 0.0), speed=0.25, ball=(1.0, 0.0), seen=True,
        chase=4.0, calling=False, fallen=False, lined_up=False):  # fmt: skip
    return TeamMessage(
        player_number=3, team=0, pose_field=pose, ball_relative=ball, ball_age_s=0.0,
        ball_seen=seen, chase_time_s=chase, distance_to_own_goal_m=4.5, role="DEFENDER",
        calling=calling, fallen=fallen, target_field=target, walk_speed_mps=speed,
        lined_up=lined_up,
    )  # fmt: skip


# (why, message, age s, expected pose) - walked distance = speed * age, capped at the target.
@pytest.mark.parametrize(
    ("why", "m", "age", "pose"),
    [
        ("fresh", msg(target=(2.0, 0.0)), 0.0, (0.0, 0.0, 0.0)),
        ("half way", msg(target=(1.0, 0.0)), 2.0, (0.5, 0.0, 0.0)),
        ("stops at its target", msg(target=(1.0, 0.0)), 10.0, (1.0, 0.0, 0.0)),
        (
            "keeps its reported heading",
            msg(pose=(0.0, 0.0, 3.0), target=(0.0, -1.0)),
            2.0,
            (0.0, -0.5, 3.0),
        ),
        (
            "standing: keeps its heading",
            msg(pose=(1.0, 1.0, 0.7), target=(1.0, 1.0)),
            5.0,
            (1.0, 1.0, 0.7),
        ),
        ("fallen: goes nowhere", msg(target=(3.0, 0.0), fallen=True), 2.0, (0.0, 0.0, 0.0)),
    ],
)
def test_predicted_pose(why, m, age, pose):
    assert predicted_pose(m, age) == pytest.approx(pose), why


def test_reported_ball_turns_the_robot_frame_into_the_field_frame():
    m = msg(pose=(1.0, 2.0, math.pi / 2), ball=(1.0, 0.5))
    assert reported_ball(m) == pytest.approx((0.5, 3.0))
    assert reported_ball(msg(seen=False)) is None


# A robot at the origin facing the ball 1 m ahead: travel 1 / 0.25 = 4 s, no turn.
@pytest.mark.parametrize(
    ("why", "m", "age", "ball", "chase"),
    [
        ("fresh, same ball: the reported time", msg(), 0.0, (1.0, 0.0), 4.0),
        # Walking straight at the ball for 2 s: 0.5 m left -> 2 s.
        ("a chaser closes in", msg(target=(1.0, 0.0), calling=True), 2.0, (1.0, 0.0), 2.0),
        # The predictor sees the ball 2 m away; the sender reported it 1 m away and has not
        # moved: every teammate keeps the sender's own number, whatever its own estimate.
        ("not re-aimed at the predictor's ball", msg(), 1.0, (2.0, 0.0), 4.0),
        # Reported 3 s (a 1 s lined-up bonus in it); 2 s of walking take 2 s off.
        (
            "a bonus carries over",
            msg(chase=3.0, lined_up=True, target=(1.0, 0.0)),
            2.0,
            (1.0, 0.0),
            1.0,
        ),
        # Fallen: 4 s travel + 3 s getting up, 2 s of which have passed -> 5 s.
        ("getting up uses up the penalty", msg(chase=7.0, fallen=True), 2.0, (1.0, 0.0), 5.0),
        # It reported no ball: its walk is measured against the predictor's (2 m -> 1.5 m).
        (
            "no ball reported: the predictor's",
            msg(seen=False, target=(1.0, 0.0)),
            2.0,
            (2.0, 0.0),
            2.0,
        ),
        ("never below zero", msg(chase=0.0, target=(1.0, 0.0)), 10.0, (1.0, 0.0), 0.0),
        ("ball unknown to the predictor", msg(), 0.0, None, math.inf),
        ("cannot reach", msg(chase=math.inf), 0.0, (1.0, 0.0), math.inf),
    ],
)
def test_predicted_chase_time(why, m, age, ball, chase):
    p = predict(m, heard_at=10.0, now=10.0 + age, ball=ball, opponent_goal=GOAL, robot=ROBOT)
    assert p.chase_time_s == pytest.approx(chase), why
    assert p.age_s == pytest.approx(age)


def test_uncertainty_grows_linearly_with_age():
    params = PredictionParams(chase_sigma0_s=0.1, chase_sigma_growth=0.5,
                              position_sigma0_m=0.05, position_sigma_growth_mps=0.2)  # fmt: skip
    sig = [
        predict(msg(), 0.0, age, ball=(1.0, 0.0), opponent_goal=GOAL, robot=ROBOT,
                params=params)
        for age in (0.0, 1.0, 3.0)
    ]  # fmt: skip
    assert [s.chase_sigma_s for s in sig] == pytest.approx([0.1, 0.6, 1.6])
    assert [s.position_sigma_m for s in sig] == pytest.approx([0.05, 0.25, 0.65])


@pytest.mark.parametrize(
    ("heard_at", "now", "active", "alive"),
    [
        (10.0, 12.5, {3}, True),  # 2.5 s: the old 2 s timeout would have dropped it
        (10.0, 10.0 + DEAD_AFTER_S, {3}, True),
        (10.0, 10.0 + DEAD_AFTER_S + 0.01, {3}, False),  # the dead period is over
        (10.0, 10.1, {2, 4}, False),  # penalised by the GameController: at once
    ],
)
def test_drop_out(heard_at, now, active, alive):
    assert is_alive(3, heard_at, now, active) is alive


def test_dead_period_is_4_to_5_s_and_checked():
    assert 4.0 <= DEAD_AFTER_S <= 5.0
    with pytest.raises(ValueError):
        is_alive(3, 0.0, 1.0, {3}, dead_after_s=-1.0)
    with pytest.raises(ValueError):
        PredictionParams(chase_sigma_growth=math.nan)


@pytest.mark.parametrize(
    ("why", "keep_alive", "dead"),
    [
        ("no budget: keep-alive every 1 s, the 4.5 s stand", 1.0, 4.5),
        ("1200 a game, 5 robots: keep-alive 3.75 s", 3.75, 7.5),
        ("300 a game, 5 robots: keep-alive 15 s", 15.0, 30.0),
        ("budget spent: nobody is heard again", math.inf, 4.5),
    ],
)
def test_dead_period_follows_the_budget(why, keep_alive, dead):
    assert dead_period_s(DEAD_AFTER_S, keep_alive) == pytest.approx(dead), why
