"""Send policies: when a robot spends one of the team's messages."""

from __future__ import annotations

import math
from dataclasses import replace

import pytest

from coordination.send_policy import (
    DEFAULT_BUDGET_POLICY,
    SEND_POLICIES,
    Said,
    SendInputs,
    SendParams,
    Verdict,
    default_policy,
    event,
    get_send_policy,
    pace_s,
    urgent,
)

PARAMS = SendParams(ball_moved_m=0.5, pose_moved_m=0.5, event_fraction=0.3,
                    keep_alive_fraction=1.5, keep_alive_s=1.0)  # fmt: skip
SAID = Said(role="DEFENDER", calling=False, slot=1, ball=(1.0, 0.0), pose=(-2.0, 0.0))


def inputs(since=1.0, last=SAID, current=SAID, conflict=False, budget=1200.0, left=600.0,
           senders=5):  # fmt: skip
    # 5 robots sharing 1200 messages over 600 s: a pace of 2.5 s per robot.
    sent = () if since == math.inf else (100.0 - since,)
    return SendInputs(now=100.0, sent_at=sent, last=last, current=current,
                      conflict=conflict, budget_left=budget, seconds_left=left,
                      senders=senders, min_interval_s=1 / 6)  # fmt: skip


@pytest.mark.parametrize(
    ("budget", "left", "senders", "pace"),
    [
        (1200.0, 600.0, 5, 2.5),
        (1200.0, 600.0, 7, 3.5),
        (100.0, 100.0, 5, 5.0),  # spent fast early: the pace stretches
        (math.inf, 600.0, 5, 0.0),  # no budget
        (0.0, 600.0, 5, math.inf),  # spent
        (10.0, 0.0, 5, 0.0),  # overtime: spend what is left
    ],
)
def test_pace(budget, left, senders, pace):
    assert pace_s(inputs(budget=budget, left=left, senders=senders)) == pytest.approx(pace)


# (why, inputs, send?, reason) for the event policy: events after 0.3 * 2.5 = 0.75 s, keep
# alive after max(1.0, 1.5 * 2.5) = 3.75 s.
@pytest.mark.parametrize(
    ("why", "inp", "send", "reason"),
    [
        ("never sent", inputs(since=math.inf, last=None), True, "first"),
        ("nothing new", inputs(since=3.0), False, ""),
        ("keep-alive due", inputs(since=3.75), True, "keep_alive"),
        ("claim changed", inputs(since=0.8, current=replace(SAID, calling=True)), True, "claim"),
        (
            "claim changed, too soon",
            inputs(since=0.5, current=replace(SAID, calling=True)),
            False,
            "",
        ),
        ("role changed", inputs(since=0.8, current=replace(SAID, role="ATTACKER")), True, "role"),
        ("slot changed", inputs(since=0.8, current=replace(SAID, slot=2)), True, "role"),
        ("conflict", inputs(since=0.8, conflict=True), True, "conflict"),
        (
            "ball moved 0.6 m",
            inputs(since=0.8, current=replace(SAID, ball=(1.6, 0.0))),
            True,
            "ball",
        ),
        ("ball moved 0.4 m", inputs(since=0.8, current=replace(SAID, ball=(1.4, 0.0))), False, ""),
        ("ball lost", inputs(since=0.8, current=replace(SAID, ball=None)), True, "ball"),
        (
            "pose off its prediction",
            inputs(since=0.8, current=replace(SAID, pose=(-2.0, 0.6))),
            True,
            "pose",
        ),
        ("budget spent", inputs(since=100.0, budget=0.0), False, ""),
        ("faster than the rate", inputs(since=0.1, last=None), False, ""),
        # No budget: events at the rate, keep-alive every keep_alive_s.
        ("no budget, event", inputs(since=0.2, budget=math.inf, conflict=True), True, "conflict"),
        ("no budget, keep-alive", inputs(since=1.0, budget=math.inf), True, "keep_alive"),
    ],
)
def test_event_policy(why, inp, send, reason):
    v = event(inp, PARAMS)
    assert (v.send, v.reason) == (send, reason), why


@pytest.mark.parametrize(
    ("name", "since", "budget", "send"),
    [
        ("even", 2.4, 1200.0, False),
        ("even", 2.5, 1200.0, True),
        ("even", 0.2, math.inf, True),  # no budget: the rate
        ("even", 99.0, 0.0, False),
        ("greedy", 0.2, 1200.0, True),
        ("greedy", 0.1, 1200.0, False),
        ("greedy", 1.0, 0.0, False),
    ],
)
def test_paced_policies(name, since, budget, send):
    assert get_send_policy(name)(inputs(since=since, budget=budget), PARAMS).send is send


def test_event_policy_spends_the_budget_over_the_game():
    """A robot with news every frame, one of 5 sharing 1200 messages in 600 s: pacing on
    what is left, its share (240) lasts the game and most of it gets spent."""
    budget, sent_at = 1200.0, ()
    dt = 1 / 30
    for frame in range(int(600 / dt)):
        now = frame * dt
        # The four teammates spend at this robot's rate too.
        inp = SendInputs(now, sent_at, SAID, replace(SAID, ball=(9.0, 0.0)), False,
                         budget - 5 * len(sent_at), 600.0 - now, 5, 1 / 6)  # fmt: skip
        if event(inp, PARAMS).send:
            sent_at = (*sent_at, now)
    assert 200 <= len(sent_at) <= 240
    # Never ahead of the even share by more than the window, at any time.
    for i, t in enumerate(sent_at):
        assert i + 1 <= t / 2.5 + PARAMS.window + 1


def test_the_window_holds_back_a_burst():
    burst = replace(inputs(conflict=True), sent_at=(97.0, 98.0, 99.0))
    assert not event(burst, PARAMS).send  # 3 messages in 3 s, the budget affords 7.5 s
    assert event(replace(burst, sent_at=(92.0, 98.0, 99.0)), PARAMS).send


def test_urgent_sends_a_claim_past_the_window():
    """'urgent' is 'event' except that a changed or conflicting claim jumps the window, still
    no sooner than event_fraction (0.75 s) of the pace after the last message."""
    burst = replace(inputs(conflict=True), sent_at=(97.0, 98.0, 99.0))
    assert urgent(burst, PARAMS) == Verdict(True, "conflict")
    claim = replace(burst, conflict=False, current=replace(SAID, calling=True))
    assert urgent(claim, PARAMS) == Verdict(True, "claim")
    assert not urgent(replace(claim, sent_at=(97.0, 98.0, 99.5)), PARAMS).send  # 0.5 s ago
    # Other news waits for the window, as with 'event'.
    ball = replace(burst, conflict=False, current=replace(SAID, ball=(9.0, 0.0)))
    assert not urgent(ball, PARAMS).send
    assert not urgent(replace(claim, budget_left=0.0), PARAMS).send


def test_registry_and_defaults():
    assert set(SEND_POLICIES) == {"even", "greedy", "event", "urgent"}
    assert default_policy(None) == "even"
    assert default_policy(1200) == DEFAULT_BUDGET_POLICY == "urgent"
    with pytest.raises(KeyError, match="even, greedy, event, urgent"):
        get_send_policy("carrier-pigeon")
    with pytest.raises(ValueError):
        SendParams(event_fraction=-0.1)
