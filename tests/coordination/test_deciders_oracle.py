"""The deciders built afresh in each test (``make_stay_bonus``, ``make_keeper``,
``make_forecast``), not the instances in the registry; the stay-bonus baseline
with times worked out by hand: "every robot currently chasing has its chase time lowered by a
bonus (1 s), then the least time chases"."""

from __future__ import annotations

import math

import pytest

from coordination.deciders import configured_decider, make_forecast, make_keeper, make_stay_bonus
from coordination.roles import Candidate, Thresholds


def c(number, chase_time, calling=False):
    return Candidate(number, chase_time, calling)


@pytest.mark.parametrize(
    ("me", "mates", "was_chasing", "expected"),
    [
        (c(2, 3.5), [c(3, 3.0)], True, True),  # my 3.5 - 1 = 2.5 beats 3.0
        (c(2, 3.5), [c(3, 3.0)], False, False),  # 3.5 loses to 3.0 without the bonus
        (c(2, 3.0), [c(3, 3.5, calling=True)], False, False),  # the mate's 2.5 beats my 3.0
        (c(2, 3.0), [c(3, 3.5)], False, True),  # no bonus for a mate not calling
        (c(2, 4.25), [c(3, 3.0)], True, False),  # 3.25 still loses: the bonus is 1 s, not more
        (c(2, 2.0), [c(3, 2.5, calling=True)], True, True),  # both bonused: 1.0 < 1.5
    ],
)
def test_stay_bonus_of_one_second(me, mates, was_chasing, expected):
    decide = make_stay_bonus()
    assert decide(me, mates, was_chasing=was_chasing) is expected
    assert make_stay_bonus(1.0)(me, mates, was_chasing=was_chasing) is expected


def test_stay_bonus_must_be_finite():
    with pytest.raises(ValueError, match=r"bonus_s must be finite and >= 0, got inf"):
        make_stay_bonus(math.inf)
    with pytest.raises(ValueError, match=r"bonus_s must be finite and >= 0, got -0\.5"):
        make_stay_bonus(-0.5)


# The keeper and forecast deciders made afresh in each test, at the edges of their rules
# (docs/keeper-decider.md, docs/forecast-decider.md), default thresholds: epsilon 0.5 s,
# lambda 1 s.


def kc(number, chase_time, calling=False, age=math.inf, sigma=0.0, bonus=0.0):
    return Candidate(number, chase_time, calling, chase_sigma=sigma, lined_up_bonus=bonus,
                     claim_age=age)  # fmt: skip


def keeper(**settings):
    base = dict(handover_margin_s=3.0, sigma_weight=1.0, handover_ratio=1.0, claim_hold_s=0.0,
                claim_order_s=2.0)  # fmt: skip
    return make_keeper(**{**base, **settings})


@pytest.mark.parametrize(
    ("why", "me", "mates", "expected"),
    [
        # Exactly lambda faster is not "faster by more than lambda": the number decides.
        ("exactly lambda faster, lower number", kc(3, 3.0, True), [kc(2, 2.0, True)], True),
        ("exactly lambda slower, higher number", kc(2, 2.0, True), [kc(3, 3.0, True)], False),
        # Claims exactly claim_order_s (2 s) apart are not clearly ordered: the number again.
        ("ages exactly 2 s apart", kc(2, 2.0, True, age=2.0), [kc(3, 2.0, True, age=4.0)], False),
        ("ages 2.5 s apart: newer keeps", kc(2, 2.0, True, 1.5), [kc(3, 2.0, True, 4.0)], True),
        # The bonus is taken back for the caller as for me: 2.0 + 1.0 against 1.5 + 0.5.
        ("both bonuses back", kc(2, 2.0, True, bonus=1.0), [kc(3, 1.5, True, bonus=0.5)], False),
        ("mine back, a tie", kc(3, 1.5, True, bonus=0.5), [kc(2, 2.0, True)], True),
    ],
)
def test_keeper_between_two_callers(why, me, mates, expected):
    assert keeper()(me, mates, was_chasing=True) is expected, why


def test_keeper_with_an_unbounded_claim_order_still_knows_an_unknown_age_is_older():
    # claim_order_s = inf: no two known ages are ever clearly ordered, but a known one is
    # still newer than an unknown one (inf).
    me, mates = kc(2, 2.0, True, age=30.0), [kc(3, 1.5, True)]
    assert keeper(claim_order_s=math.inf)(me, mates, was_chasing=True)


@pytest.mark.parametrize(
    ("why", "me", "mates", "expected"),
    [
        # Takeover needs mine < t - margin - sigma, strictly: 1.0 against 4.0 - 3.0 is not.
        ("exactly on the margin", kc(2, 1.0), [kc(3, 4.0, True)], False),
        ("just inside it", kc(2, 0.75), [kc(3, 4.0, True)], True),
        # The caller's uncertainty counts against the takeover: 4.5 - 3 - 0.5 = 1.0.
        ("on the margin with sigma", kc(2, 1.0), [kc(3, 4.5, True, sigma=0.5)], False),
        # The caller's bonus is taken back: 3.0 + 1.0 - 3.0 = 1.0 > 0.75.
        ("caller's bonus back", kc(2, 0.75), [kc(3, 3.0, True, bonus=1.0)], True),
        # Within epsilon of the best robot not calling (not of the callers) only.
        ("epsilon from a robot not calling", kc(2, 0.5), [kc(3, 9.0, True), kc(4, 0.0)], False),
        ("under epsilon from it", kc(2, 0.25), [kc(3, 9.0, True), kc(4, 0.0)], True),
        ("the caller's time is not the best", kc(2, 0.75), [kc(3, 4.0, True), kc(4, 5.0)], True),
        # Taking the bonus back for the robots not calling too: 0.0 + 0.5 is the best.
        ("best with its bonus back", kc(2, 0.75), [kc(3, 9.0, True), kc(4, 0.0, bonus=0.5)], True),
        ("nobody calls: rule 1", kc(2, 2.0), [kc(3, 1.75)], True),
    ],
)
def test_keeper_taking_over(why, me, mates, expected):
    assert keeper()(me, mates, was_chasing=False) is expected, why


def test_keeper_ratio_and_hold_edges():
    me = kc(2, 1.0)
    # A takeover needs mine < ratio * t, strictly: 1.0 against 0.125 * 8.0 is not (the
    # margin, 1.0 < 8.0 - 3.0, is passed).
    assert not keeper(handover_ratio=0.125)(me, [kc(3, 8.0, True)], was_chasing=False)
    assert keeper(handover_ratio=0.25)(me, [kc(3, 8.0, True)], was_chasing=False)
    # A claim exactly as old as the hold may be taken over; a younger one not.
    assert keeper(claim_hold_s=10.0)(me, [kc(3, 8.0, True, age=10.0)], was_chasing=False)
    assert not keeper(claim_hold_s=10.0)(me, [kc(3, 8.0, True, age=9.5)], was_chasing=False)
    # Two callers: it must beat both.
    both = [kc(3, 8.0, True), kc(4, 3.5, True)]
    assert not keeper()(me, both, was_chasing=False)


def test_keeper_cannot_reach_the_ball():
    assert not keeper()(kc(2, math.inf), [], was_chasing=False)
    assert not keeper()(kc(2, math.inf, True), [], was_chasing=True)
    assert keeper()(kc(2, 9.0, True), [], was_chasing=True)


@pytest.mark.parametrize(
    ("settings", "message"),
    [
        (dict(handover_margin_s=-1.0), r"^handover_margin_s must be finite and >= 0, got -1.0$"),
        (dict(sigma_weight=math.inf), r"^sigma_weight must be finite and >= 0, got inf$"),
        (dict(claim_hold_s=-1.0), r"^claim_hold_s must be finite and >= 0, got -1.0$"),
        (dict(claim_order_s=-1.0), r"^claim_order_s must be >= 0, got -1.0$"),
        (dict(handover_ratio=1.5), r"^handover_ratio must be > 0 and <= 1, got 1.5$"),
    ],
)
def test_keeper_settings_are_named(settings, message):
    with pytest.raises(ValueError, match=message):
        make_keeper(**settings)


def test_keeper_settings_at_their_edges_are_accepted():
    make_keeper(handover_margin_s=0.0, sigma_weight=0.0, claim_hold_s=0.0, claim_order_s=0.0,
                handover_ratio=1.0)  # fmt: skip
    make_keeper(claim_order_s=0.5)


def test_forecast_weight_edges():
    make_forecast(0.0)
    make_forecast(0.5)
    with pytest.raises(ValueError, match=r"^sigma_weight must be finite and >= 0, got inf$"):
        make_forecast(math.inf)


@pytest.mark.parametrize(
    ("why", "me", "mates", "was_chasing", "expected"),
    [
        # The caller's time counts one sigma lower by default: 2.5 - 0.5 = 2.0, and 1.0 beats
        # it by exactly lambda, not more: no takeover. With a weight of 0 it would.
        ("one sigma by default", kc(2, 1.0), [kc(3, 2.5, True, sigma=0.5)], False, False),
        # Never below 0: 0.5 - 2.0 counts as 0.0, which 0.0 cannot beat.
        ("not below zero", kc(2, 0.0), [kc(3, 0.5, True, sigma=2.0)], False, False),
        # A robot not calling is compared without its sigma: 2.0 + 0.4 is within epsilon.
        ("no sigma for a robot not calling", kc(2, 2.4), [kc(3, 2.0, sigma=5.0)], False, True),
        # Called off by a higher number: obeyed at once.
        ("called off", kc(2, 1.0, True), [kc(3, 1.5, True)], True, False),
        # Called off by a lower number only: it keeps it (the seed's call-off goes upward).
        ("a lower caller is no call-off", kc(3, 1.5, True), [kc(2, 1.0, True)], True, True),
        # Letting go without a call-off passes the bonus guard: 5 s behind is past delta both
        # ways.
        ("letting go far behind", kc(2, 6.0, True), [kc(3, 1.0)], True, False),
    ],
)
def test_forecast_edges(why, me, mates, was_chasing, expected):
    assert make_forecast()(me, mates, was_chasing=was_chasing) is expected, why


def test_forecast_letting_go_on_the_bonus_alone_is_held_back():
    # With the bonuses 2 (3.2 s) is 1.2 s behind 3 (2.0 s): past delta, it would let go;
    # with the bonus taken back (3.0 s) it is 0.2 s behind and keeps it. Nobody calls, so
    # the guard holds: it keeps chasing.
    me, mates = kc(2, 3.2, True), [kc(3, 2.0, bonus=1.0)]
    assert make_forecast()(me, mates, was_chasing=True)


def test_forecast_floor_and_default_weight():
    # 3.0 - 2.8 (one sigma) = 0.2 s: 0.25 does not beat it by lambda 0.5; a floor above 0.2
    # (say 1.0) would let it.
    fine = Thresholds(epsilon=0.25, delta=1.0, lambda_=0.5)
    me, mates = kc(2, 0.25), [kc(3, 3.0, True, sigma=2.8)]
    assert not make_forecast()(me, mates, was_chasing=False, thresholds=fine)
    # The default weight is one sigma: 3.0 - 0.5 = 2.5, beaten by 1.5 > lambda (two sigmas
    # would leave 2.0, beaten by only lambda).
    assert make_forecast()(kc(2, 1.0), [kc(3, 3.0, True, sigma=0.5)], was_chasing=False)


def test_configured_keeper_takes_the_hold_and_the_order():
    young = [kc(3, 9.0, True, age=1.0)]  # a claim heard for 1 s, inside the default 10 s hold
    loose = dict(handover_margin_s=1.0, handover_ratio=1.0)
    assert configured_decider("keeper", claim_hold_s=0.0, **loose)(kc(2, 1.0), young,
                                                                   was_chasing=False)  # fmt: skip
    assert not configured_decider("keeper", **loose)(kc(2, 1.0), young, was_chasing=False)
    # Two callers in a tie, claims 1 s apart: clearly ordered only with an order under 1 s.
    me, mates = kc(2, 2.0, True, age=1.0), [kc(3, 2.0, True, age=2.0)]
    assert configured_decider("keeper", claim_order_s=0.5)(me, mates, was_chasing=True)
    assert not configured_decider("keeper")(me, mates, was_chasing=True)


def test_forecast_weight_is_used():
    me, mates = kc(2, 1.0), [kc(3, 2.5, True, sigma=0.5)]
    assert make_forecast(0.0)(me, mates, was_chasing=False)  # 1.0 beats 2.5 by 1.5 > lambda
    assert not make_forecast(1.0)(me, mates, was_chasing=False)
