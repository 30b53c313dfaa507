"""Baseline CHASER deciders behind the seed's interface."""

from __future__ import annotations

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from coordination.deciders import (
    DECIDERS,
    configured_decider,
    get_decider,
    make_forecast,
    make_keeper,
    make_stay_bonus,
    nearest_chases,
    resumes_claim,
    takeover_held,
)
from coordination.roles import DEFAULT_CHASER_THRESHOLDS, Candidate, decide_chaser


def c(number, chase_time, calling=False, ball_distance=math.inf):
    return Candidate(number, chase_time, calling, ball_distance)


def test_registry_names():
    assert set(DECIDERS) == {"seed", "nearest", "stay_bonus", "forecast", "keeper"}
    assert get_decider("seed") is decide_chaser


def test_unknown_decider_names_the_known_ones():
    with pytest.raises(KeyError, match="seed, nearest, stay_bonus, forecast, keeper"):
        get_decider("telepathy")


@pytest.mark.parametrize("name", ["seed", "nearest", "stay_bonus", "forecast", "keeper"])
def test_same_call_signature(name):
    decide = get_decider(name)
    me, mates = c(2, 1.0, ball_distance=0.5), [c(3, 4.0, ball_distance=2.0)]
    assert decide(me, mates, was_chasing=False, thresholds=DEFAULT_CHASER_THRESHOLDS) is True


@pytest.mark.parametrize(
    ("me", "mates", "was_chasing", "expected"),
    [
        (c(2, 9.0, ball_distance=1.0), [c(3, 1.0, ball_distance=1.2)], False, True),  # distance
        (c(2, 1.0, ball_distance=1.2), [c(3, 9.0, True, 1.0)], True, False),  # no hysteresis
        (c(2, 1.0, ball_distance=1.0), [c(3, 1.0, ball_distance=1.0)], False, False),  # tie: 3
        (c(3, 1.0, ball_distance=1.0), [c(2, 1.0, ball_distance=1.0)], False, True),
        (c(2, 1.0), [], True, False),  # distance unknown: nobody can tell who is nearest
    ],
)
def test_nearest(me, mates, was_chasing, expected):
    assert nearest_chases(me, mates, was_chasing=was_chasing) is expected


@pytest.mark.parametrize(
    ("me", "mates", "was_chasing", "expected"),
    [
        (c(2, 3.5), [c(3, 3.0)], True, True),  # 3.5 - 1 beats 3.0
        (c(2, 3.5), [c(3, 3.0)], False, False),
        (c(2, 4.5), [c(3, 3.0)], True, False),  # 3.5 loses to 3.0
        (c(2, 3.0), [c(3, 3.5, calling=True)], False, False),  # the mate's bonus: 2.5 < 3.0
        (c(2, 3.0), [c(3, 4.0, calling=True)], False, False),  # tie at 3.0 goes to number 3
        (c(2, 2.9), [c(3, 4.0, calling=True)], False, True),  # beats the bonused chaser
        (c(3, 3.0), [c(2, 4.0, calling=True)], False, True),  # the same tie, seen by 3
    ],
)
def test_stay_bonus(me, mates, was_chasing, expected):
    decide = get_decider("stay_bonus")
    assert decide(me, mates, was_chasing=was_chasing, thresholds=DEFAULT_CHASER_THRESHOLDS) is (
        expected
    )


def test_stay_bonus_is_a_parameter():
    no_bonus = make_stay_bonus(0.0)
    assert no_bonus(c(2, 3.5), [c(3, 3.0)], was_chasing=True) is False
    with pytest.raises(ValueError):
        make_stay_bonus(-1.0)


def f(number, chase_time, calling=False, sigma=0.0, bonus=0.0):
    return Candidate(number, chase_time, calling, chase_sigma=sigma, lined_up_bonus=bonus)


def _fresh(factory, **settings):
    """The decider made now, inside the test: mutation testing (scripts/mutation.sh) runs a
    mutant only against the tests that call the mutated function, and a decider made once
    at import would credit its factory to none of them."""
    return factory(**settings)


def FORECAST(*args, **kwargs):  # noqa: N802 - built afresh per call (see _fresh)
    return _fresh(make_forecast)(*args, **kwargs)


# Default thresholds: epsilon 0.5, delta 1.0, lambda 1.0.
@pytest.mark.parametrize(
    ("why", "me", "mates", "was_chasing", "expected"),
    [
        ("fresh data: the seed's rule 1", f(2, 2.0), [f(3, 2.3)], False, True),
        ("fresh data: rule 3 against a higher caller", f(2, 1.0), [f(3, 2.1, True)], False, True),
        # 2.1 - 1.0 (sigma) = 1.1: 1.0 no longer beats it by lambda.
        (
            "an old claim is overridden only for sure",
            f(2, 1.0),
            [f(3, 2.1, True, sigma=1.0)],
            False,
            False,
        ),
        # The seed's rule 1 would let 3 claim (within epsilon, no higher caller): forecast
        # respects the chaser whatever its number...
        ("a chaser is respected, any number", f(3, 2.0), [f(2, 2.2, True)], False, False),
        ("...until beaten by lambda", f(3, 1.0), [f(2, 2.1, True)], False, True),
        # Between two chasers the seed's call-off by number decides: 3 holds against 2.
        ("two chasers: the higher holds", f(3, 2.0, True), [f(2, 1.8, True)], True, True),
        # With its bonus 3 would lose to 2 by 0.6 (> epsilon); without it, 2 is far behind:
        # the bonus alone would start the claim, so 3 keeps not chasing...
        ("the bonus alone does not start a claim", f(3, 2.6, bonus=1.0), [f(2, 2.0)], False, False),
        # ...and the same numbers with 3 already chasing: it keeps chasing (gap 0.6 < delta).
        ("nor stop one", f(3, 2.6, bonus=1.0), [f(2, 2.0)], True, True),
        # 3 is best with its bonus (1.6 vs 2.0) and would start a claim by rule 1 if 2 were not
        # chasing already; beating it by lambda it does not: 3 does not join in.
        ("the bonus alone, lower number", f(3, 1.6, bonus=1.0), [f(2, 2.0, True)], False, False),
        ("...unless nobody calls", f(2, 1.6, bonus=1.0), [f(3, 2.0)], False, True),
        (
            "a call-off is obeyed whatever the bonus",
            f(2, 1.0, True, bonus=1.0),
            [f(3, 1.5, True)],
            True,
            False,
        ),
        # 1.0 with, 2.0 without the bonus: best against 2.5 either way, so it claims.
        ("a change both ways agree on", f(2, 1.0, bonus=1.0), [f(3, 2.5)], False, True),
        ("no change: nothing to guard", f(2, 5.0), [f(3, 2.0)], False, False),
    ],
)
def test_forecast(why, me, mates, was_chasing, expected):
    assert FORECAST(me, mates, was_chasing=was_chasing) is expected, why


def test_forecast_is_the_seed_rule_on_fresh_unbonused_data_without_lower_chasers():
    cases = [(f(2, 2.0), [f(3, 2.3)]), (f(2, 1.0), [f(3, 2.1, True)]), (f(4, 3.0), [f(3, 1.0)])]
    for me, mates in cases:
        for was in (False, True):
            assert FORECAST(me, mates, was_chasing=was) == decide_chaser(me, mates, was_chasing=was)


def KEEPER(*args, **kwargs):  # noqa: N802
    return _fresh(make_keeper, handover_margin_s=3.0, sigma_weight=1.0, handover_ratio=1.0,
                  claim_hold_s=0.0, claim_order_s=2.0)(*args, **kwargs)  # fmt: skip


# Default thresholds: epsilon 0.5, lambda 1.0; a takeover needs 3 s plus one sigma.
@pytest.mark.parametrize(
    ("why", "me", "mates", "was_chasing", "expected"),
    [
        ("nobody calls: the seed's rule 1", f(2, 2.0), [f(3, 2.3)], False, True),
        ("nobody calls, not near the best", f(2, 3.0), [f(3, 2.3)], False, False),
        # 2.0 vs 4.9: the seed's rule 3 (lambda 1) would take it; the keeper needs 3 s.
        ("a caller is kept under the margin", f(2, 2.0), [f(3, 4.9, True)], False, False),
        ("...and taken over past it", f(2, 1.0), [f(3, 4.1, True)], False, True),
        # 1.0 < 5.1 - 3 - 1.5 = 0.6 fails: an old claim needs a larger lead.
        ("an old claim needs more", f(2, 1.0), [f(3, 5.1, True, sigma=1.5)], False, False),
        ("...and gets it", f(2, 0.5), [f(3, 5.1, True, sigma=1.5)], False, True),
        # Both 2 and 4 beat the caller; only the one near the best of them claims.
        ("two could take over: the better", f(2, 1.0), [f(3, 9.0, True), f(4, 2.0)], False, True),
        ("...not the worse", f(4, 2.0), [f(3, 9.0, True), f(2, 1.0)], False, False),
        # A chaser never lets go on its own, however far behind a robot not calling.
        ("a chaser keeps it", f(2, 9.0, True), [f(3, 1.0)], True, True),
        # Two callers: faster by more than lambda wins, within lambda the higher number.
        ("two callers: much faster keeps", f(2, 1.0, True), [f(3, 2.5, True)], True, True),
        ("two callers: much slower lets go", f(3, 2.5, True), [f(2, 1.0, True)], True, False),
        ("two callers, a tie: higher keeps", f(3, 2.0, True), [f(2, 1.5, True)], True, True),
        ("two callers, a tie: lower lets go", f(2, 1.5, True), [f(3, 2.0, True)], True, False),
        # The lined-up bonus is taken back: 1.5 + 1.0 against 2.0 is a tie, so 3 keeps.
        ("the bonus decides nothing", f(2, 1.5, True, bonus=1.0), [f(3, 2.0, True)], True, False),
        ("...nor starts a takeover", f(2, 0.5, bonus=1.0), [f(3, 4.0, True)], False, False),
        ("it cannot reach the ball", f(2, math.inf, True), [f(3, 9.0)], True, False),
    ],
)
def test_keeper(why, me, mates, was_chasing, expected):
    assert KEEPER(me, mates, was_chasing=was_chasing) is expected, why


def k(number, chase_time, calling=False, age=math.inf):
    return Candidate(number, chase_time, calling, claim_age=age)


# The claim's age: within lambda (1 s) of each other, the newer claim (by more than 2 s)
# keeps it; a claim younger than the hold (10 s) is never taken over; a takeover needs at
# most a quarter of the caller's time.
def STRICT(*args, **kwargs):  # noqa: N802
    return _fresh(make_keeper, handover_margin_s=3.0, handover_ratio=0.25, claim_hold_s=10.0,
                  claim_order_s=2.0)(*args, **kwargs)  # fmt: skip


@pytest.mark.parametrize(
    ("why", "me", "mates", "was_chasing", "expected"),
    [
        ("a tie, my claim newer", k(2, 2.0, True, 1.0), [k(3, 1.5, True, 30.0)], True, True),
        ("a tie, its claim newer", k(3, 1.5, True, 30.0), [k(2, 2.0, True, 1.0)], True, False),
        ("a tie, as old: the number", k(2, 2.0, True, 5.0), [k(3, 1.5, True, 6.0)], True, False),
        ("newer but slower by lambda", k(2, 3.0, True, 1.0), [k(3, 1.5, True, 30.0)], True, False),
        ("a known age is newer than none", k(2, 2.0, True, 30.0), [k(3, 1.5, True)], True, True),
        ("past margin and ratio, old claim", k(2, 2.0), [k(3, 9.0, True, 11.0)], False, True),
        ("a claim in its hold", k(2, 2.0), [k(3, 9.0, True, 9.0)], False, False),
        ("past the margin, not the ratio", k(2, 2.0), [k(3, 6.0, True, 60.0)], False, False),
    ],
)
def test_keeper_claim_age_and_ratio(why, me, mates, was_chasing, expected):
    assert STRICT(me, mates, was_chasing=was_chasing) is expected, why


def test_keeper_rejects_bad_settings():
    with pytest.raises(ValueError):
        make_keeper(handover_margin_s=-1.0)
    with pytest.raises(ValueError):
        make_keeper(sigma_weight=math.inf)
    with pytest.raises(ValueError):
        make_keeper(handover_ratio=0.0)
    with pytest.raises(ValueError):
        make_keeper(claim_order_s=-1.0)


def test_configured_decider_applies_the_margin():
    me, mates = f(2, 1.0), [f(3, 2.5, True)]
    loose = configured_decider("keeper", handover_margin_s=1.0, handover_ratio=1.0,
                               claim_hold_s=0.0)  # fmt: skip
    assert loose(me, mates, was_chasing=False)
    assert not configured_decider("keeper")(me, mates, was_chasing=False)
    assert configured_decider("seed") is decide_chaser


def test_forecast_rejects_bad_weight():
    with pytest.raises(ValueError):
        make_forecast(-1.0)


@pytest.mark.parametrize("name", ["seed", "forecast", "keeper"])
@settings(max_examples=200, deadline=None)
@given(
    times=st.lists(st.floats(0.0, 20.0), min_size=1, max_size=6),
    bonus=st.lists(st.sampled_from([0.0, 1.0]), min_size=6, max_size=6),
)
def test_perfect_comm_settles_on_one_chaser_within_two_rounds(name, times, bonus):
    """Perfect comm, steady chase times (some with a lined-up bonus): every robot decides
    each round from the others' claims of the round before, nobody claiming at first. After
    two rounds exactly one robot claims, and the claim holds in the rounds after."""
    decide = get_decider(name)
    numbers = range(2, 2 + len(times))
    calling = dict.fromkeys(numbers, False)
    lined = dict(zip(numbers, bonus, strict=False))

    def f(n, t, claiming):
        return Candidate(n, t, claiming, lined_up_bonus=lined[n])

    for rounds in range(5):
        calling = {
            n: decide(
                f(n, t, calling[n]),
                [f(m, u, calling[m]) for m, u in zip(numbers, times, strict=True) if m != n],
                was_chasing=calling[n],
            )
            for n, t in zip(numbers, times, strict=True)
        }
        if rounds >= 1:
            assert sum(calling.values()) == 1, (rounds, calling)


# takeover_held: (since, now, claims, called, hold_s) -> (since, chases). By hand: with a
# caller, the answer must have held hold_s on end, counted from the first "take it over".
@pytest.mark.parametrize(
    ("name", "since", "now", "claims", "called", "expected"),
    [
        ("no claim resets", 3.0, 9.0, False, True, (math.inf, False)),
        ("nobody calls: at once", math.inf, 9.0, True, False, (math.inf, True)),
        ("first answer starts the clock", math.inf, 9.0, True, True, (9.0, False)),
        ("1.5 s on end is not enough", 9.0, 10.5, True, True, (9.0, False)),
        ("2 s on end takes it over", 9.0, 11.0, True, True, (9.0, True)),
    ],
)
def test_takeover_held(name, since, now, claims, called, expected):
    got = takeover_held(since, now, claims=claims, called=called, hold_s=2.0)
    assert got == expected, name


# resumes_claim: a chaser keeps calling through a formation without a ball slot for at most
# resume_s (15 s here) after it last held the ball slot (live_at = 100 s).
@pytest.mark.parametrize(
    ("name", "was_claim", "known", "chase_plan", "now", "expected"),
    [
        ("goalie clears, 5 s on", True, True, False, 105.0, True),
        ("15 s on, the edge", True, True, False, 115.0, True),
        ("15.5 s on: given up", True, True, False, 115.5, False),
        ("it did not call", False, True, False, 105.0, False),
        ("ball unknown", True, False, False, 105.0, False),
        ("back in a chase_time plan: the decider's", True, True, True, 105.0, False),
    ],
)
def test_resumes_claim(name, was_claim, known, chase_plan, now, expected):
    got = resumes_claim(was_claim=was_claim, known=known, chase_plan=chase_plan, now=now,
                        live_at=100.0, resume_s=15.0)  # fmt: skip
    assert got is expected, name
