"""What a robot knows when it asks the playbook: the game situation."""

from __future__ import annotations

import math
from dataclasses import dataclass

GAME_STATES: tuple[str, ...] = ("INITIAL", "READY", "SET", "PLAYING", "FINISHED")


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
        for name in ("ball_x", "ball_y", "game_time"):
            if not math.isfinite(getattr(self, name)):
                raise ValueError(f"{name} must be a finite number of metres or seconds")
        if self.game_state not in GAME_STATES:
            raise ValueError(f"game_state must be one of {', '.join(GAME_STATES)}")
        if self.field_players < 0:
            raise ValueError("field_players must be >= 0")
        if math.isnan(self.since_kickoff) or self.since_kickoff < 0:
            raise ValueError("since_kickoff must be >= 0 seconds")
        if math.isnan(self.ball_lost_for) or self.ball_lost_for < 0:
            raise ValueError("ball_lost_for must be >= 0 seconds")

    @property
    def ball(self) -> tuple[float, float]:
        return (self.ball_x, self.ball_y)
