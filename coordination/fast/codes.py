"""The int codes that stand for the team play's strings in the compiled copies (one table,
Python side): deciders, send policies, fail-safes, kick-off hold endings, send reasons and
roles. ``*_CODES`` map a name to its code; ``*_NAMES`` are the names in code order."""

from __future__ import annotations

from coordination.deciders import DECIDERS
from coordination.send_policy import SEND_POLICIES
from coordination.situational import FAIL_SAFES


def _codes(names: tuple[str, ...]) -> dict[str, int]:
    return {name: i for i, name in enumerate(names)}


# Deciders (``coordination.deciders.DECIDERS``), in the registry's order.
DECIDER_NAMES: tuple[str, ...] = tuple(DECIDERS)
DECIDER_CODES = _codes(DECIDER_NAMES)
SEED = DECIDER_CODES["seed"]
NEAREST = DECIDER_CODES["nearest"]
STAY_BONUS = DECIDER_CODES["stay_bonus"]
FORECAST = DECIDER_CODES["forecast"]
KEEPER = DECIDER_CODES["keeper"]

# Send policies (``coordination.send_policy.SEND_POLICIES``), in the registry's order.
POLICY_NAMES: tuple[str, ...] = tuple(SEND_POLICIES)
POLICY_CODES = _codes(POLICY_NAMES)
EVEN = POLICY_CODES["even"]
GREEDY = POLICY_CODES["greedy"]
EVENT = POLICY_CODES["event"]
URGENT = POLICY_CODES["urgent"]

# Why a send policy sends (``Verdict.reason``); 0 is "" (it does not).
REASON_NAMES: tuple[str, ...] = (
    "", "pace", "rate", "first", "claim", "role", "conflict", "ball", "pose", "keep_alive",
)  # fmt: skip
REASON_CODES = _codes(REASON_NAMES)

# Fail-safes (``coordination.situational.FAIL_SAFES``).
FAIL_SAFE_NAMES: tuple[str, ...] = FAIL_SAFES
FAIL_SAFE_CODES = _codes(FAIL_SAFE_NAMES)
FAIL_SAFE_SEED = FAIL_SAFE_CODES["seed"]
FAIL_SAFE_ZONES = FAIL_SAFE_CODES["zones"]

# How a kick-off hold ended (``KickoffHold.ended_by``): 0 still holding.
HOLD_ENDED_NAMES: tuple[str, ...] = ("", "time", "event")
HOLD_ENDED_CODES = _codes(HOLD_ENDED_NAMES)
