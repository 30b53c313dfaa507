"""When a robot sends its team message: the one call the agent makes, so that the team-play
policy (``coordination``) can replace it without touching the agent.

Today's rule is the network config's pacing (``coordination.sim.network``): at most
``rate_hz``; with a budget, "even" pacing spreads what is left over the time left among the
team's senders (B-Human style). Messages count only in READY, SET and PLAYING.
"""

from __future__ import annotations

import math

TALKING_STATES = frozenset(("READY", "SET", "PLAYING"))


def should_send(
    now: float,
    last_sent: float,
    *,
    state: str,
    rate_hz: float,
    budget_left: int | None,
    secs_left: float,
    senders: int,
) -> bool:
    """Whether to send at ``now`` (s), the last message having gone at ``last_sent``."""
    if state not in TALKING_STATES:
        return False
    interval = 1.0 / rate_hz
    if budget_left is not None:
        if budget_left <= 0:
            return False
        if secs_left > 0:
            interval = max(interval, max(1, senders) * secs_left / budget_left)
    return now - last_sent + 1e-9 >= interval or not math.isfinite(last_sent)
