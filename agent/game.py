"""What the GameController's packets mean for one robot: the game state, whether it is
penalised, and the team brain's ``GameInfo`` (who of the team is on the field, who kicks
off, how long play has run)."""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass

from agent.comm.gamecontroller import GameControlData, Penalty, Receiver
from coordination.brain import GameInfo


@dataclass(frozen=True)
class GameView:
    state: str  # INITIAL, READY, SET, PLAYING, FINISHED
    penalised: bool
    info: GameInfo
    message_budget: int | None  # the team's, from the last packet (None: none heard yet)
    secs_remaining: float


class GameTracker:
    """Feeds the GameController packets of each frame to a ``Receiver`` and keeps what
    needs memory: when PLAYING began (the kick-off), and how many were penalised."""

    def __init__(self, team_number: int, player: int) -> None:
        self.team_number = team_number
        self.player = player
        self.receiver = Receiver(team_number)
        self._state = "INITIAL"
        self._kickoff_at = 0.0
        self._penalised: frozenset[int] = frozenset()
        self._active: frozenset[int] = frozenset((player,))

    def update(self, packets: Iterable[bytes], now: float) -> GameView:
        for p in packets:
            self.receiver.feed(p)
        g = self.receiver.latest
        state = g.state.name if g is not None else "INITIAL"
        if state == "PLAYING" and self._state != "PLAYING":
            self._kickoff_at = now
        self._state = state
        unexpected = False
        budget = None
        kickoff_ours = True
        secs = 0.0
        if g is not None:
            team = g.team(self.team_number)
            assert team is not None  # the Receiver keeps only packets of this team's game
            budget = team.message_budget
            kickoff_ours = g.kicking_team == self.team_number
            secs = float(g.secs_remaining)
            penalised, active = _roster(g, team.players)
            unexpected = bool(penalised - self._penalised)
            self._penalised = penalised
            # The same object while nothing changes: the team brain recounts only on change.
            if active != self._active:
                self._active = active
        since = now - self._kickoff_at if state == "PLAYING" else 0.0
        info = GameInfo(
            now, state, since, kickoff_ours, self._active, unexpected,
            budget_left=math.inf if budget is None else float(budget),
            seconds_left=secs if g is not None else math.inf,
        )  # fmt: skip
        return GameView(state, self.player in self._penalised, info, budget, secs)


def _roster(g: GameControlData, players) -> tuple[frozenset[int], frozenset[int]]:
    """(penalised, on the field) player numbers of a team's RobotInfo list."""
    n = max(1, min(g.players_per_team, len(players)))
    penalised = frozenset(i for i in range(1, n + 1) if players[i - 1].penalty != Penalty.NONE)
    return penalised, frozenset(range(1, n + 1)) - penalised
