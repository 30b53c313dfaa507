"""Whether the agent may send its team message this frame: the network's own gate, as the
simulator's network model applies it (``coordination.sim.network``): only in READY, SET and
PLAYING (SPL counts messages only then), and at most ``rate_hz``. Whether it has something
worth sending within the team's budget is the team brain's send policy
(``coordination.send_policy``, through ``PlaybookBrain.should_send``), the same call the
simulator makes.
"""

from __future__ import annotations

import math

TALKING_STATES = frozenset(("READY", "SET", "PLAYING"))


def may_send(now: float, last_sent: float, *, state: str, rate_hz: float) -> bool:
    """Whether a message may leave at ``now`` (s), the last one having gone at ``last_sent``."""
    if state not in TALKING_STATES:
        return False
    return now - last_sent + 1e-9 >= 1.0 / rate_hz or not math.isfinite(last_sent)
