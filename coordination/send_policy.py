"""When a robot sends its team message: send policies behind one registry (issue #10).

A policy is a pure function ``policy(SendInputs, SendParams) -> Verdict``. The robot asks it
every decision frame; the network (the GameController on a real field) still refuses what goes
over the team's budget. The budget is the team's: ``senders`` robots share what is left of it
over what is left of the game, counted in Ready, Set and Playing as the GameController counts
it, so the per-robot interval the budget affords is ``pace = senders * seconds_left /
budget_left`` (B-Human paces its budget the same way).

- ``even``: send every ``max(min_interval, pace)`` seconds, whatever happened.
- ``greedy``: send at the full rate until the budget is gone.
- ``event``: send when something teammates need changed, at most every ``event_fraction *
  pace`` seconds: the claim (calling) or role or slot changed; the ball or the pose moved more
  than a threshold from what teammates predict from the last message; a teammate's claim
  conflicts with its own. Otherwise a keep-alive every ``keep_alive_fraction * pace`` seconds
  (at least ``keep_alive_s``). A sliding window keeps the average to the pace whatever
  happens: the last ``window`` messages must span ``window`` paces before another goes out,
  so news comes early but never spends a teammate's share. What is not spent shortens the
  pace later, so the budget lasts the game and is used.
- ``urgent``: ``event``, but a changed claim or slot or a claim conflict goes out past the window
  (the 'keeper' decider hands the ball over by a claim that must be heard at once).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from types import MappingProxyType

from coordination.checks import check_nonnegative
from playbook.records import quick

Point = tuple[float, float]
Pose = tuple[float, float, float]


@quick
@dataclass(frozen=True)
class Said:
    """What a message said that teammates act on (or what the robot would say now).
    ball: field frame, None when it sees none; pose: its position as teammates would predict
    it from the message (for the one sent) or as it is (for now)."""

    role: str
    calling: bool
    slot: int
    ball: Point | None
    pose: Point


@quick
@dataclass(frozen=True)
class SendInputs:
    """Everything a send decision reads. now: game time, s; sent_at: when this robot's
    latest messages left, oldest first (only the last ``SendParams.window`` matter; empty:
    never); last: what it said last (None: never); current:
    what it would say now; conflict: a teammate heard since the last send calls the ball
    while this robot does too; budget_left: messages the team may still send
    (``math.inf``: no budget); seconds_left: game time left in which messages count;
    senders: robots of the team that share the budget; min_interval_s: the fastest the robot
    may send (1 / its send rate)."""

    now: float
    sent_at: tuple[float, ...]
    last: Said | None
    current: Said
    conflict: bool
    budget_left: float
    seconds_left: float
    senders: int
    min_interval_s: float


@dataclass(frozen=True)
class SendParams:
    """ball_moved_m / pose_moved_m: how far the ball or the robot may drift from what
    teammates believe before that alone is worth a message, m; event_fraction: an event may
    go out after this fraction of the budget's pace; keep_alive_fraction and keep_alive_s:
    with nothing to say, a message after this fraction of the pace, and never more often than
    every keep_alive_s (s); window: how many messages the average over which must keep to
    the pace."""

    ball_moved_m: float = 0.5
    pose_moved_m: float = 0.5
    event_fraction: float = 0.3
    keep_alive_fraction: float = 1.5
    keep_alive_s: float = 1.0
    window: int = 3

    def __post_init__(self) -> None:
        check_nonnegative(self, "ball_moved_m", "pose_moved_m", "event_fraction",
                          "keep_alive_fraction", "keep_alive_s")  # fmt: skip
        if self.window < 1:
            raise ValueError(f"window must be >= 1, got {self.window}")


@quick
@dataclass(frozen=True)
class Verdict:
    """Whether to send now, and why (the reason is "" when not)."""

    send: bool
    reason: str = ""


NOT_NOW = Verdict(False)


def pace_s(inputs: SendInputs) -> float:
    """Seconds between two messages of one robot that spend the team's budget evenly over
    the rest of the game; 0 without a budget, ``math.inf`` once it is spent.

    >>> pace_s(SendInputs(0.0, (), None, Said("NONE", False, 255, None, (0.0, 0.0)),
    ...                   False, budget_left=1200, seconds_left=600.0, senders=5,
    ...                   min_interval_s=1 / 6))
    2.5
    """
    return budget_pace_s(inputs.budget_left, inputs.seconds_left, inputs.senders)


def budget_pace_s(budget_left: float, seconds_left: float, senders: int) -> float:
    """``pace_s`` from the game controller's figures alone: the remaining team budget, the
    game time left and the robots sharing it."""
    if budget_left == math.inf:
        return 0.0
    if budget_left <= 0:
        return math.inf
    if seconds_left <= 0.0:
        return 0.0  # overtime: spend what is left
    return max(1, senders) * seconds_left / budget_left


def keep_alive_s(pace: float, params: SendParams) -> float:
    """The longest an ``event`` robot stays silent at a budget pace of ``pace`` s."""
    return max(params.keep_alive_s, params.keep_alive_fraction * pace)


def _since(inputs: SendInputs) -> float:
    return inputs.now - inputs.sent_at[-1] if inputs.sent_at else math.inf


def even(inputs: SendInputs, params: SendParams) -> Verdict:
    """A message every pace (at least every ``min_interval_s``)."""
    del params
    if inputs.budget_left <= 0:
        return NOT_NOW
    if _since(inputs) >= max(inputs.min_interval_s, pace_s(inputs)):
        return Verdict(True, "pace")
    return NOT_NOW


def greedy(inputs: SendInputs, params: SendParams) -> Verdict:
    """At the full rate while the budget lasts."""
    del params
    if inputs.budget_left <= 0:
        return NOT_NOW
    return Verdict(True, "rate") if _since(inputs) >= inputs.min_interval_s else NOT_NOW


def event_reason(inputs: SendInputs, params: SendParams) -> str:
    """Why the robot has something new to say, or "" when it has not."""
    last, cur = inputs.last, inputs.current
    if last is None:
        return "first"
    if cur.calling != last.calling:
        return "claim"
    if cur.role != last.role or cur.slot != last.slot:
        return "role"
    if inputs.conflict:
        return "conflict"
    if (cur.ball is None) != (last.ball is None):
        return "ball"
    if cur.ball is not None and last.ball is not None:
        if math.dist(cur.ball, last.ball) > params.ball_moved_m:
            return "ball"
    if math.dist(cur.pose, last.pose) > params.pose_moved_m:
        return "pose"
    return ""


def event(inputs: SendInputs, params: SendParams) -> Verdict:
    """Send on news (at most every ``event_fraction`` of the pace), else keep alive."""
    return _event(inputs, params, urgent=())


# What the ``urgent`` policy sends past the window: a claim or slot that changed, and a claim
# that conflicts with a teammate's. All are rare once the claim is kept ('keeper' decider),
# and each leaves teammates deciding on a role that is no longer held until it is heard.
URGENT_REASONS = ("claim", "role", "conflict")


def urgent(inputs: SendInputs, params: SendParams) -> Verdict:
    """``event``, except that a changed claim or slot, or a conflicting claim, goes out past
    the window (still no sooner than ``event_fraction`` of the pace after the last one)."""
    return _event(inputs, params, urgent=URGENT_REASONS)


def _event(inputs: SendInputs, params: SendParams, urgent: tuple[str, ...]) -> Verdict:
    if inputs.budget_left <= 0:
        return NOT_NOW
    since = _since(inputs)
    if since < inputs.min_interval_s:
        return NOT_NOW
    pace = pace_s(inputs)
    reason = event_reason(inputs, params)
    if reason in urgent and since >= params.event_fraction * pace:
        return Verdict(True, reason)
    k = params.window
    if len(inputs.sent_at) >= k and inputs.now - inputs.sent_at[-k] < k * pace:
        return NOT_NOW  # the last k messages came faster than the budget affords
    if reason and since >= params.event_fraction * pace:
        return Verdict(True, reason)
    if since >= keep_alive_s(pace, params):
        return Verdict(True, "keep_alive")
    return NOT_NOW


SendPolicy = Callable[[SendInputs, SendParams], Verdict]

SEND_POLICIES: Mapping[str, SendPolicy] = MappingProxyType(
    {"even": even, "greedy": greedy, "event": event, "urgent": urgent}
)
# When a budget is set and the network config names no policy: the best one measured.
DEFAULT_BUDGET_POLICY = "urgent"
# Without a budget: the seed era's fixed rate.
DEFAULT_POLICY = "even"


def get_send_policy(name: str) -> SendPolicy:
    """The policy registered as ``name``; KeyError naming the known ones otherwise."""
    try:
        return SEND_POLICIES[name]
    except KeyError:
        raise KeyError(f"unknown send policy {name!r}; known: {', '.join(SEND_POLICIES)}") from None


def default_policy(budget: int | None) -> str:
    """The policy a network config without one gets."""
    return DEFAULT_POLICY if budget is None else DEFAULT_BUDGET_POLICY
