"""What a robot knows when it asks the playbook: the game situation."""

from __future__ import annotations

import math
from dataclasses import dataclass

from playbook import runtime
from playbook.records import quick

GAME_STATES: tuple[str, ...] = ("INITIAL", "READY", "SET", "PLAYING", "FINISHED")


@quick
@dataclass(frozen=True)
class Situation:
    """One question to the playbook.

    ball_x, ball_y: ball position, field frame (m).
    game_state: one of GAME_STATES.
    field_players: active field players (the goalie not counted); 0 means "as many as the
        playbook's team has" (``Playbook.max_field_players``).
    goalie_active: whether the goalie is on the field.
    since_kickoff: seconds since the last kick-off (inf: long ago).
    ball_lost_for: seconds since the ball was last seen, own or reported.
    game_time: seconds of play so far; drives roaming paths.
    """

    ball_x: float
    ball_y: float
    game_state: str = "PLAYING"
    field_players: int = 0
    goalie_active: bool = True
    since_kickoff: float = math.inf
    ball_lost_for: float = 0.0
    game_time: float = 0.0

    def __post_init__(self) -> None:
        runtime.check_situation(
            self.ball_x,
            self.ball_y,
            self.game_state,
            self.field_players,
            self.since_kickoff,
            self.ball_lost_for,
            self.game_time,
            GAME_STATES,
        )

    @property
    def ball(self) -> tuple[float, float]:
        return (self.ball_x, self.ball_y)
