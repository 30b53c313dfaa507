"""The closed set of declarative predicates a playbook may test.

Strategies choose formations with them and roles choose sub-roles with them. There is no
expression language and nothing is ever evaluated from text: each predicate is a frozen
dataclass with a ``holds`` method, and the exporter turns each into a literal call of the same
``playbook.runtime`` helper.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar, Protocol

from playbook import runtime
from playbook.field import FieldGeometry, Rect
from playbook.situation import Situation


class Condition(Protocol):
    key: ClassVar[str]

    def holds(self, situation: Situation, field: FieldGeometry) -> bool: ...


@dataclass(frozen=True)
class Always:
    key: ClassVar[str] = "always"

    def holds(self, situation: Situation, field: FieldGeometry) -> bool:
        return True


@dataclass(frozen=True)
class BallIn:
    """Ball inside a named field region grown by ``margin`` metres (negative: shrunk)."""

    region: str
    margin: float = 0.0
    key: ClassVar[str] = "ball_in"

    def rect(self, field: FieldGeometry) -> Rect:
        return field.region(self.region)

    def holds(self, situation: Situation, field: FieldGeometry) -> bool:
        r = self.rect(field)
        return runtime.in_rect(
            situation.ball_x, situation.ball_y, r.x_min, r.y_min, r.x_max, r.y_max, self.margin
        )


@dataclass(frozen=True)
class BallInRect:
    x_min: float
    y_min: float
    x_max: float
    y_max: float
    key: ClassVar[str] = "ball_in_rect"

    def holds(self, situation: Situation, field: FieldGeometry) -> bool:
        return runtime.in_rect(
            situation.ball_x, situation.ball_y, self.x_min, self.y_min, self.x_max, self.y_max, 0.0
        )


@dataclass(frozen=True)
class BallSide:
    """``left`` is y >= 0 (the +y side of the field frame), ``right`` is y < 0."""

    side: str
    key: ClassVar[str] = "ball_side"

    def holds(self, situation: Situation, field: FieldGeometry) -> bool:
        return (situation.ball_y >= 0.0) == (self.side == "left")


@dataclass(frozen=True)
class BallLostFor:
    """No ball seen, own or reported, for at least ``seconds``."""

    seconds: float
    key: ClassVar[str] = "ball_lost_for"

    def holds(self, situation: Situation, field: FieldGeometry) -> bool:
        return situation.ball_lost_for >= self.seconds


@dataclass(frozen=True)
class SinceKickoffBelow:
    seconds: float
    key: ClassVar[str] = "since_kickoff_below"

    def holds(self, situation: Situation, field: FieldGeometry) -> bool:
        return situation.since_kickoff < self.seconds


@dataclass(frozen=True)
class GameStateIs:
    states: tuple[str, ...]
    key: ClassVar[str] = "game_state"

    def holds(self, situation: Situation, field: FieldGeometry) -> bool:
        return situation.game_state in self.states


@dataclass(frozen=True)
class FieldPlayers:
    """Number of active field players within [minimum, maximum]."""

    minimum: int
    maximum: int
    key: ClassVar[str] = "field_players"

    def holds(self, situation: Situation, field: FieldGeometry) -> bool:
        return self.minimum <= situation.field_players <= self.maximum


@dataclass(frozen=True)
class GoalieActive:
    active: bool
    key: ClassVar[str] = "goalie_active"

    def holds(self, situation: Situation, field: FieldGeometry) -> bool:
        return situation.goalie_active == self.active


@dataclass(frozen=True)
class All:
    items: tuple[Condition, ...]
    key: ClassVar[str] = "all"

    def holds(self, situation: Situation, field: FieldGeometry) -> bool:
        for c in self.items:  # a loop, not all(...): no generator per evaluation
            if not c.holds(situation, field):
                return False
        return True


@dataclass(frozen=True)
class Any:
    items: tuple[Condition, ...]
    key: ClassVar[str] = "any"

    def holds(self, situation: Situation, field: FieldGeometry) -> bool:
        for c in self.items:
            if c.holds(situation, field):
                return True
        return False


@dataclass(frozen=True)
class Not:
    item: Condition
    key: ClassVar[str] = "not"

    def holds(self, situation: Situation, field: FieldGeometry) -> bool:
        return not self.item.holds(situation, field)


ALWAYS = Always()

# Every predicate a playbook can name, by its YAML key. Loading rejects any other key.
CONDITION_TYPES: dict[str, type] = {
    c.key: c
    for c in (
        Always,
        BallIn,
        BallInRect,
        BallSide,
        BallLostFor,
        SinceKickoffBelow,
        GameStateIs,
        FieldPlayers,
        GoalieActive,
        All,
        Any,
        Not,
    )
}
