"""The seed's CHASER / DEFENDER rule at its exact boundaries, through ``field_role``, and the
errors it gives. Each case quotes the seed (section 4.2.5) or the module's documented reading;
the numbers are exact in binary so each boundary is hit exactly."""

from __future__ import annotations

import math

import pytest

from coordination.roles import (
    ATTACKER,
    CHASER,
    DEFAULT_CHASER_THRESHOLDS,
    DEFENDER,
    Candidate,
    Claim,
    FieldPlayerView,
    Thresholds,
    decide_chaser,
    field_role,
    incumbent_claim,
    tiered_claim,
)

T = Thresholds(epsilon=0.5, delta=1.0, lambda_=1.0)


def test_rule_2_is_strict_at_delta():
    # "chasetime(A) - min(chasetime(A, B)) < delta and it was already chasing": a chaser that
    # has fallen exactly delta behind lets go; a hair less and it holds on.
    assert decide_chaser(Candidate(2, 3.0, True), [Candidate(3, 2.0, False)], was_chasing=True,
                         thresholds=T) is False  # fmt: skip
    assert decide_chaser(Candidate(2, 2.875, True), [Candidate(3, 2.0, False)], was_chasing=True,
                         thresholds=T) is True  # fmt: skip


def test_rule_1_is_strict_at_epsilon():
    assert decide_chaser(Candidate(2, 2.5, False), [Candidate(3, 2.0, False)], was_chasing=False,
                         thresholds=T) is False  # fmt: skip
    assert decide_chaser(Candidate(2, 2.375, False), [Candidate(3, 2.0, False)], was_chasing=False,
                         thresholds=T) is True  # fmt: skip


def test_rule_3_is_strict_at_lambda():
    # "chasetime(A) < chasetime(B) - lambda": beating the higher caller by exactly lambda is
    # not enough.
    assert decide_chaser(Candidate(2, 2.0, False), [Candidate(3, 3.0, True)], was_chasing=False,
                         thresholds=T) is False  # fmt: skip
    assert decide_chaser(Candidate(2, 1.875, False), [Candidate(3, 3.0, True)], was_chasing=False,
                         thresholds=T) is True  # fmt: skip


def test_epsilon_zero_is_allowed_and_rule_1_never_fires():
    # The module's reading: "The inequalities are strict, so epsilon = 0 means rule 1 never
    # fires" -- so a zero epsilon must be accepted.
    zero = Thresholds(epsilon=0.0, delta=1.0, lambda_=0.0)
    assert decide_chaser(Candidate(2, 2.0, False), [], was_chasing=False, thresholds=zero) is False
    assert decide_chaser(Candidate(2, 2.0, False), [], was_chasing=True, thresholds=zero) is True


def view(number, chase, dist, calling=False, claims_defender=False):
    return FieldPlayerView(number, chase, calling, dist, claims_defender)


def test_field_role_keeps_chasing_by_rule_2():
    # 0.75 s behind the best (between epsilon 0.5 and delta 1.0 of the defaults): a robot that
    # was CHASER stays CHASER, one that was not does not start.
    me = view(2, 3.75, 2.0)
    mates = [view(3, 3.0, 4.0), view(4, 6.0, 5.0)]
    assert field_role(me, mates, previous_role=CHASER) == CHASER
    assert field_role(me, mates, previous_role=ATTACKER) == DEFENDER


def test_field_role_keeps_defending_by_rule_2():
    # Not chasing (robot 3 is much nearer the ball). To own goal: me 2.4 m, robot 4 2.0 m, so
    # 0.4 m behind (between epsilon 0.3 and delta 0.6 of the defaults): a DEFENDER stays one.
    me = view(2, 9.0, 2.4)
    mates = [view(3, 1.0, 4.0, calling=True), view(4, 8.0, 2.0)]
    assert field_role(me, mates, previous_role=DEFENDER) == DEFENDER
    assert field_role(me, mates, previous_role=ATTACKER) == ATTACKER


def test_field_role_uses_the_thresholds_it_is_given():
    wide = Thresholds(epsilon=2.0, delta=3.0, lambda_=3.0)
    # chase: 1 s behind; the defaults say no, epsilon 2 says yes
    me = view(2, 4.0, 5.0)
    mates = [view(3, 3.0, 4.0)]
    assert field_role(me, mates, previous_role=ATTACKER) == ATTACKER
    assert field_role(me, mates, previous_role=ATTACKER, chaser_thresholds=wide) == CHASER
    # defend: 1 m further from own goal than robot 4; the defaults say no, epsilon 2 says yes
    me = view(2, 9.0, 3.0)
    mates = [view(3, 1.0, 4.0, calling=True), view(4, 8.0, 2.0)]
    assert field_role(me, mates, previous_role=ATTACKER) == ATTACKER
    assert field_role(me, mates, previous_role=ATTACKER, defender_thresholds=wide) == DEFENDER


def test_messages_name_the_problem():
    with pytest.raises(ValueError, match=r"metric value must be >= 0, got -1\.0"):
        decide_chaser(Candidate(2, -1.0, False), [], was_chasing=False)
    with pytest.raises(ValueError, match=r"metric value must be >= 0, got nan"):
        decide_chaser(Candidate(2, 1.0, False), [Candidate(3, math.nan, False)], was_chasing=False)
    with pytest.raises(ValueError, match=r"player numbers must be unique, got \[2, 3, 2\]"):
        decide_chaser(
            Candidate(2, 1.0, False),
            [Candidate(3, 1.0, False), Candidate(2, 1.0, False)],
            was_chasing=False,
        )
    with pytest.raises(ValueError, match=r"^the goalie takes no part in field role switching$"):
        field_role(view(1, 1.0, 1.0), [], previous_role=ATTACKER)
    with pytest.raises(ValueError, match=r"metric value must be >= 0, got -0\.5"):
        Claim(2, -0.5, False)
    with pytest.raises(ValueError, match=r"lambda_ must be finite and >= 0, got inf"):
        Thresholds(0.5, 1.0, math.inf)
    with pytest.raises(
        ValueError, match=r"the seed needs epsilon < delta, got epsilon=1\.0, delta=1\.0"
    ):
        Thresholds(1.0, 1.0, 1.0)


def test_tiered_claim_reads_the_others_calls():
    # the Claim form of rule 3: robot 3 claims; robot 2 must beat it by lambda
    me = Claim(2, 2.0, False)
    assert tiered_claim(me, [Claim(3, 3.5, True)], holding=False, thresholds=T) is True
    assert tiered_claim(me, [Claim(3, 2.5, True)], holding=False, thresholds=T) is False


# incumbent_claim (the 'forecast' decider's rule) at its edges, default CHASER thresholds:
# epsilon 0.5, delta 1.0, lambda 1.0.
@pytest.mark.parametrize(
    ("why", "number", "value", "others", "holding", "expected"),
    [
        ("exactly epsilon behind the best", 2, 2.5, [(3, 2.0, False)], False, False),
        ("under epsilon behind", 2, 2.25, [(3, 2.0, False)], False, True),
        ("holding, exactly delta behind", 2, 3.0, [(3, 2.0, False)], True, False),
        ("holding, under delta behind", 2, 2.75, [(3, 2.0, False)], True, True),
        ("beating a claimer by exactly lambda", 2, 1.0, [(3, 2.0, True)], False, False),
        ("beating it by more", 2, 0.75, [(3, 2.0, True)], False, True),
        ("not holding: a lower claimer counts too", 3, 1.0, [(2, 2.0, True)], False, False),
        ("holding: a lower claimer is no call-off", 3, 1.0, [(2, 2.0, True)], True, True),
        ("it cannot reach the ball", 2, math.inf, [], True, False),
    ],
)
def test_incumbent_claim_edges(why, number, value, others, holding, expected):
    got = incumbent_claim(number, value, others, holding=holding,
                          thresholds=DEFAULT_CHASER_THRESHOLDS)  # fmt: skip
    assert got is expected, why


@pytest.mark.parametrize("value, others", [(-0.5, []), (1.0, [(3, -0.5, False)])])
def test_incumbent_claim_refuses_negative_values(value, others):
    with pytest.raises(ValueError, match=r"^metric values must be >= 0$"):
        incumbent_claim(2, value, others, holding=False, thresholds=DEFAULT_CHASER_THRESHOLDS)
