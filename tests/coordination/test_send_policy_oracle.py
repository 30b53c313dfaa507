"""The send policies at the edges of their rules, with paces worked out by hand from the
module's definition: pace = senders * seconds_left / budget_left (B-Human's even spending of
the team budget), and every comparison with a time "at least", so a value exactly on it
passes."""

from __future__ import annotations

import math

import pytest

from coordination.send_policy import (
    NOT_NOW,
    Said,
    SendInputs,
    SendParams,
    Verdict,
    budget_pace_s,
    even,
    event,
    event_reason,
    greedy,
    urgent,
)

QUIET = Said("SUPPORTER", False, 1, (1.0, 1.0), (0.0, 0.0))
CLAIM = Said("SUPPORTER", True, 1, (1.0, 1.0), (0.0, 0.0))
P = SendParams(event_fraction=0.25, keep_alive_fraction=1.5, keep_alive_s=1.0, window=3)


def inputs(now=0.0, sent_at=(), last=QUIET, current=QUIET, *, budget=math.inf, seconds=600.0,
           senders=1, min_interval=0.25, conflict=False):  # fmt: skip
    return SendInputs(now, tuple(sent_at), last, current, conflict, budget, seconds, senders,
                      min_interval)  # fmt: skip


@pytest.mark.parametrize(
    ("budget", "seconds", "senders", "pace"),
    [
        (1200, 600.0, 5, 2.5),  # today's SPL: 1200 a game, five robots, 10 minutes
        (1, 600.0, 1, 600.0),  # the last message of the game
        (10, 100.0, 1, 10.0),
        (10, 100.0, 0, 10.0),  # nobody counted: at least one sender
        (10, 0.5, 1, 0.05),
        (10, 0.0, 1, 0.0),  # overtime: spend what is left
        (0, 100.0, 1, math.inf),  # spent
        (math.inf, 100.0, 1, 0.0),  # no budget
    ],
)
def test_budget_pace(budget, seconds, senders, pace):
    assert budget_pace_s(budget, seconds, senders) == pytest.approx(pace)


@pytest.mark.parametrize(
    ("policy", "reason"), [(even, "pace"), (greedy, "rate"), (event, "first"), (urgent, "first")]
)
def test_the_last_message_of_the_budget_goes_out_and_then_none(policy, reason):
    assert policy(inputs(last=None, budget=1), P) == Verdict(True, reason)
    assert policy(inputs(last=None, budget=0), P) == NOT_NOW


def test_greedy_sends_exactly_at_its_rate():
    assert greedy(inputs(now=1.0, sent_at=[0.75]), P) == Verdict(True, "rate")
    assert greedy(inputs(now=1.0, sent_at=[0.875]), P) == NOT_NOW


def test_even_sends_exactly_at_the_pace():
    # 100 messages for 100 s, one robot: one a second.
    assert even(inputs(now=2.0, sent_at=[1.0], budget=100, seconds=100.0), P) == Verdict(
        True, "pace"
    )
    assert even(inputs(now=1.5, sent_at=[1.0], budget=100, seconds=100.0), P) == NOT_NOW


def test_news_goes_out_exactly_at_the_rate_limit():
    # No budget: the pace is 0, so only the rate (0.25 s) holds news back.
    assert event(inputs(now=1.0, sent_at=[0.75], current=CLAIM), P) == Verdict(True, "claim")
    assert event(inputs(now=1.0, sent_at=[0.875], current=CLAIM), P) == NOT_NOW


# A budget of 100 for 100 s and one robot: pace 1 s, news after 0.25 s, window 3 paces.
BUDGET = dict(budget=100, seconds=100.0)


def test_news_goes_out_exactly_at_its_fraction_of_the_pace():
    assert event(inputs(now=0.75, sent_at=[0.5], current=CLAIM, **BUDGET), P) == Verdict(
        True, "claim"
    )
    assert event(inputs(now=0.625, sent_at=[0.375], current=CLAIM, **BUDGET), P) == Verdict(
        True, "claim"
    )
    assert event(inputs(now=0.75, sent_at=[0.625], current=CLAIM, **BUDGET), P) == NOT_NOW


def test_the_window_lets_a_message_out_exactly_when_it_spans_its_paces():
    # The last 3 messages at 0, 1 and 2 s: at 3 s they span exactly 3 paces.
    assert event(inputs(now=3.0, sent_at=[0.0, 1.0, 2.0], current=CLAIM, **BUDGET), P) == (
        Verdict(True, "claim")
    )
    assert event(inputs(now=2.75, sent_at=[0.0, 1.0, 2.0], current=CLAIM, **BUDGET), P) == NOT_NOW


def test_urgent_news_passes_a_full_window_exactly_at_its_fraction():
    full = [0.0, 0.25, 0.5]  # three messages in 0.5 s: far faster than the budget affords
    assert urgent(inputs(now=0.75, sent_at=full, current=CLAIM, **BUDGET), P) == Verdict(
        True, "claim"
    )
    assert event(inputs(now=0.75, sent_at=full, current=CLAIM, **BUDGET), P) == NOT_NOW
    assert urgent(inputs(now=0.625, sent_at=full, current=CLAIM, **BUDGET), P) == NOT_NOW


def moved(ball=(1.0, 1.0), pose=(0.0, 0.0)):
    return Said("SUPPORTER", False, 1, ball, pose)


@pytest.mark.parametrize(
    ("last", "current", "reason"),
    [
        (moved(), moved(ball=(1.0, 1.5)), ""),  # exactly ball_moved_m (0.5 m): not yet news
        (moved(), moved(ball=(1.0, 1.625)), "ball"),
        (moved(), moved(pose=(0.0, 0.5)), ""),  # exactly pose_moved_m
        (moved(), moved(pose=(0.5, 0.125)), "pose"),
        (moved(ball=None), moved(ball=None, pose=(0.0, 0.25)), ""),  # no ball either time
        (moved(ball=None), moved(), "ball"),
    ],
)
def test_what_counts_as_news(last, current, reason):
    assert event_reason(inputs(last=last, current=current), SendParams()) == reason


@pytest.mark.parametrize(
    "name",
    ["ball_moved_m", "pose_moved_m", "event_fraction", "keep_alive_fraction", "keep_alive_s"],
)
def test_send_parameters_are_named(name):
    with pytest.raises(ValueError, match=rf"^{name} must be finite and >= 0, got -1.0$"):
        SendParams(**{name: -1.0})


def test_the_window_needs_one_message():
    assert SendParams(window=1).window == 1
    with pytest.raises(ValueError, match=r"^window must be >= 1, got 0$"):
        SendParams(window=0)
