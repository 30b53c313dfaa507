"""The brain's model of its teammates: what each last told it, and when. A robot never reads
another robot's state; teammates exist for it only as the messages it received."""

from __future__ import annotations

import math
from collections.abc import Iterable

from coordination.messages import TeamMessage
from coordination.roles import DEFENDER, Candidate, DefenderCandidate


class Heard:
    """A teammate's last message, when it came, and what this robot reads from it, worked out
    once when it arrives rather than every frame: the reported ball in the field frame, and
    the teammate as a candidate for the CHASER and DEFENDER decisions."""

    __slots__ = ("msg", "at", "ball", "chaser", "defender")

    def __init__(self, msg: TeamMessage, at: float) -> None:
        self.msg = msg
        self.at = at
        x, y, th = msg.pose_field
        bx, by = msg.ball_relative
        c, s = math.cos(th), math.sin(th)
        self.ball = (x + c * bx - s * by, y + s * bx + c * by)
        self.chaser = Candidate(msg.player_number, msg.chase_time_s, msg.calling,
                                math.hypot(bx, by) if msg.ball_seen else math.inf)  # fmt: skip
        self.defender = DefenderCandidate(
            msg.player_number, msg.distance_to_own_goal_m, msg.role == DEFENDER
        )


class Teammates:
    """The newest message of every teammate heard by robot ``number``, and when anything was
    last heard (the start counts as heard: no fail-safe before the kick-off)."""

    def __init__(self, number: int) -> None:
        self.number = number
        self.heard: dict[int, Heard] = {}
        self.last_heard = 0.0

    def hear(self, messages: Iterable[TeamMessage | None], now: float) -> None:
        """Take the messages delivered this frame, already decoded (None: a packet the decoder
        refused). Only the newest message of each teammate is kept."""
        for msg in messages:
            if msg is None or msg.player_number == self.number:
                continue
            old = self.heard.get(msg.player_number)
            # Sequence numbers wrap at 2**16: newer is "ahead by less than half the range".
            if old is None or (msg.sequence - old.msg.sequence) % 0x10000 < 0x8000:
                self.heard[msg.player_number] = Heard(msg, now)
            self.last_heard = now

    def recent(self, now: float, active: frozenset[int], timeout_s: float) -> dict[int, Heard]:
        """Teammates heard from within ``timeout_s`` that the game controller lists as on the
        field (``active``), by player number."""
        oldest = now - timeout_s
        return {n: h for n, h in sorted(self.heard.items()) if n in active and h.at >= oldest}
