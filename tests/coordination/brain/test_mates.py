"""The brain's teammate model against hand-computed values: the reported ball rotated into
the field frame, the candidates a message makes as it arrives and as predicted later, and
which message of a teammate is kept (sequence numbers wrap at 2**16).

Chase times by hand use the model's definition (DESIGN.md): travel = distance / forward speed
+ |turn| / turn speed, with RobotConfig() = 0.3 m/s and 1 rad/s."""

from __future__ import annotations

import math

import pytest

from coordination.brain.mates import Heard, Teammates, predicted_by_reference
from coordination.chase_time import RobotConfig
from coordination.messages import TeamMessage
from coordination.roles import Candidate, DefenderCandidate
from coordination.teammates import PredictionParams

OWN_GOAL, OPPONENT_GOAL = (-4.5, 0.0), (4.5, 0.0)


def message(number=3, *, sequence=0, pose=(1.0, 2.0, math.pi / 2), ball=(0.6, 0.8),
            seen=True, chase=9.5, to_goal=4.0, role="SUPPORTER", calling=False,
            target=None, speed=0.0, lined_up=False):  # fmt: skip
    return TeamMessage(number, 0, pose, ball, 0.2, seen, chase, to_goal, role, calling, False,
                       sequence=sequence, target_field=target, walk_speed_mps=speed,
                       lined_up=lined_up)  # fmt: skip


def test_a_message_as_it_arrives():
    # Facing +y (theta = pi/2): the robot frame's +x is the field's +y, its +y the field's -x.
    h = Heard(message(calling=True, role="DEFENDER", to_goal=5.25), at=7.0)
    assert h.at == 7.0
    assert h.ball == pytest.approx((1.0 - 0.8, 2.0 + 0.6), abs=1e-12)
    assert h.position == (1.0, 2.0)
    assert h.chaser == Candidate(3, 9.5, True, 1.0)  # |(0.6, 0.8)|
    assert h.defender == DefenderCandidate(3, 5.25, True)
    quiet = Heard(message(seen=False, role="SUPPORTER"), at=7.0)
    assert quiet.chaser == Candidate(3, 9.5, False, math.inf)
    assert quiet.defender == DefenderCandidate(3, 4.0, False)


def _walker(**kw):
    # At (0, 0) facing +x, walking to (1.5, 0) at 0.3 m/s; the ball it reports is at (3, 0).
    return message(pose=(0.0, 0.0, 0.0), ball=(3.0, 0.0), target=(1.5, 0.0), speed=0.3, **kw)


PREDICT = dict(opponent_goal=OPPONENT_GOAL, own_goal=OWN_GOAL, robot=RobotConfig(),
               params=PredictionParams(), lined_up_bonus_s=1.0)  # fmt: skip


@pytest.mark.parametrize("predict", [Heard.predicted, predicted_by_reference],
                         ids=["lazy", "reference"])  # fmt: skip
def test_a_walking_teammate_two_seconds_on(predict):
    heard = Heard(_walker(role="DEFENDER", lined_up=True), at=10.0)
    p = predict(heard, 12.0, (0.6, 2.0), **PREDICT)
    # 2 s at 0.3 m/s: 0.6 m along +x, short of the target.
    assert p.position == pytest.approx((0.6, 0.0), abs=1e-12)
    assert p.defender == DefenderCandidate(3, 5.1, True)
    # Travel to its reported ball (3, 0): 3 m / 0.3 = 10 s from the pose sent, 2.4 / 0.3 =
    # 8 s from the pose predicted, no turn either way: the reported 9.5 s minus 2 s.
    c = p.chaser
    assert c.player_number == 3 and c.calling is False
    assert c.chase_time == pytest.approx(7.5, abs=1e-9)
    assert c.ball_distance == pytest.approx(2.0, abs=1e-12)  # to the predicting robot's ball
    assert c.chase_sigma == pytest.approx(0.1 + 0.5 * 2.0, abs=1e-12)  # sigma0 + growth * age
    assert c.lined_up_bonus == 1.0
    assert (p.msg, p.at, p.ball) == (heard.msg, 10.0, heard.ball)


@pytest.mark.parametrize("predict", [Heard.predicted, predicted_by_reference],
                         ids=["lazy", "reference"])  # fmt: skip
def test_a_teammate_predicted_before_it_was_heard_has_age_zero(predict):
    # A clock a little behind the arrival time: the age is 0, not negative.
    p = predict(Heard(_walker(), at=10.0), 9.0, (0.0, 1.0), **PREDICT)
    assert p.position == (0.0, 0.0)
    assert p.chaser == Candidate(3, 9.5, False, 1.0, 0.1, 0.0)
    assert p.defender == DefenderCandidate(3, 4.5, False)


@pytest.mark.parametrize("predict", [Heard.predicted, predicted_by_reference],
                         ids=["lazy", "reference"])  # fmt: skip
def test_without_a_ball_the_chase_time_is_unknown(predict):
    p = predict(Heard(_walker(), at=10.0), 11.0, None, **PREDICT)
    assert p.chaser.chase_time == math.inf
    assert p.chaser.ball_distance == math.inf
    assert p.position == pytest.approx((0.3, 0.0), abs=1e-12)


def test_the_lazy_parts_are_read_in_any_order():
    heard = Heard(_walker(), at=10.0)
    a = heard.predicted(12.0, (0.6, 2.0), **PREDICT)
    chaser_first = (a.chaser, a.defender, a.position)
    b = heard.predicted(12.0, (0.6, 2.0), **PREDICT)
    position, defender = b.position, b.defender
    assert chaser_first == (b.chaser, defender, position)
    assert a.chaser is a.chaser and a.defender is a.defender  # worked out once


def test_only_the_newest_message_of_each_teammate_is_kept():
    mates = Teammates(2)
    mates.hear([message(3, sequence=65530, chase=1.0)], now=1.0)
    # 3 is 9 ahead of 65530 once the counter wraps: newer.
    mates.hear([message(3, sequence=3, chase=2.0)], now=2.0)
    assert mates.heard[3].msg.chase_time_s == 2.0 and mates.heard[3].at == 2.0
    # 1 is 2 behind 3: older, dropped, yet something was heard.
    mates.hear([message(3, sequence=1, chase=3.0)], now=3.0)
    assert mates.heard[3].msg.chase_time_s == 2.0 and mates.last_heard == 3.0
    # The same number again counts as new (a repeat re-sent after a restart).
    mates.hear([message(3, sequence=3, chase=4.0)], now=4.0)
    assert mates.heard[3].msg.chase_time_s == 4.0
    # Exactly half the range ahead is "behind"; one less is ahead.
    mates.hear([message(3, sequence=3 + 0x8000, chase=5.0)], now=5.0)
    assert mates.heard[3].msg.chase_time_s == 4.0
    mates.hear([message(3, sequence=3 + 0x7FFF, chase=6.0)], now=6.0)
    assert mates.heard[3].msg.chase_time_s == 6.0


def test_own_messages_and_refused_packets_are_not_teammates():
    mates = Teammates(2)
    assert (mates.number, mates.heard, mates.last_heard) == (2, {}, 0.0)
    mates.hear([None, message(2, sequence=1)], now=5.0)
    assert mates.heard == {} and mates.last_heard == 0.0
    mates.hear([message(4), None, message(3)], now=6.0)
    assert sorted(mates.heard) == [3, 4] and mates.last_heard == 6.0


def test_recent_keeps_the_active_within_the_dead_period_in_number_order():
    mates = Teammates(1)
    mates.hear([message(5)], now=0.0)
    mates.hear([message(3)], now=1.0)
    mates.hear([message(4)], now=2.0)
    # At 5.5 with a 4.5 s dead period: 5 (heard at 0) is gone, 3 (at 1) is exactly on the edge.
    got = mates.recent(5.5, frozenset({3, 4, 5}), 4.5)
    assert list(got) == [3, 4]
    assert got[3] is mates.heard[3]
    assert list(mates.recent(5.5, frozenset({4, 5}), 4.5)) == [4]  # 3 penalised


def test_the_reported_ball_off_the_axes():
    # Heading 30 degrees: robot-frame (0.6, 0.8) is (0.6 c - 0.8 s, 0.6 s + 0.8 c) on.
    c, s = math.sqrt(3.0) / 2.0, 0.5
    h = Heard(message(pose=(1.0, 2.0, math.pi / 6)), at=0.0)
    assert h.ball == pytest.approx((1.0 + 0.6 * c - 0.8 * s, 2.0 + 0.6 * s + 0.8 * c), abs=1e-12)


@pytest.mark.parametrize("predict", [Heard.predicted, predicted_by_reference],
                         ids=["lazy", "reference"])  # fmt: skip
def test_a_prediction_off_the_axes_with_its_own_parameters(predict):
    # From (0, 1) toward (1.5, 1) at 0.3 m/s: at (0.6, 1) after 2 s; the ball (1.0, 1.3) is
    # then 0.5 m away (a 3-4-5 triangle). Uncertainty 0.2 + 0.25 * 2 s.
    walker = message(pose=(0.0, 1.0, 0.0), ball=(3.0, 0.0), target=(1.5, 1.0), speed=0.3)
    params = PredictionParams(chase_sigma0_s=0.2, chase_sigma_growth=0.25)
    p = predict(Heard(walker, at=10.0), 12.0, (1.0, 1.3), **{**PREDICT, "params": params})
    assert p.chaser.ball_distance == pytest.approx(0.5, abs=1e-12)
    assert p.chaser.chase_sigma == pytest.approx(0.7, abs=1e-12)


def test_a_call_is_timed_from_the_message_that_started_it():
    mates = Teammates(2)
    mates.hear([message(3, sequence=1, calling=False)], now=0.5)
    assert mates.heard[3].called_at == math.inf
    assert mates.heard[3].chaser.claim_age == math.inf
    mates.hear([message(3, sequence=2, calling=True)], now=1.0)  # the call starts
    mates.hear([message(3, sequence=3, calling=True)], now=3.0)
    h = mates.heard[3]
    assert (h.at, h.called_at, h.chaser.claim_age) == (3.0, 1.0, 2.0)
    for predict in (Heard.predicted, predicted_by_reference):
        assert predict(h, 5.0, (0.0, 0.0), **PREDICT).chaser.claim_age == 4.0
        # Asked before the call began (a clock behind): age 0, never negative.
        assert predict(Heard(h.msg, 3.0, 6.0), 5.0, (0.0, 0.0), **PREDICT).chaser.claim_age == 0.0
    mates.hear([message(3, sequence=4, calling=False)], now=4.0)  # the call ends
    assert mates.heard[3].called_at == math.inf
    mates.hear([message(3, sequence=5, calling=True)], now=6.0)  # a new one starts
    assert mates.heard[3].called_at == 6.0 and mates.heard[3].chaser.claim_age == 0.0
    # A robot not calling has no call, whatever the caller passes.
    assert Heard(message(calling=False), 3.0, 1.0).called_at == math.inf


def test_the_newest_is_ahead_by_less_than_half_of_2_to_the_16():
    mates = Teammates(2)
    mates.hear([message(3, sequence=32769, chase=1.0)], now=1.0)
    # 0 is 32767 ahead of 32769 once the counter wraps at 65536: newer.
    mates.hear([message(3, sequence=0, chase=2.0)], now=2.0)
    assert mates.heard[3].msg.chase_time_s == 2.0


def test_recent_uses_the_dead_period_it_is_given():
    mates = Teammates(1)
    mates.hear([message(3)], now=0.0)
    assert list(mates.recent(2.0, frozenset({3}), 2.0)) == [3]
    assert list(mates.recent(2.5, frozenset({3}), 2.0)) == []
