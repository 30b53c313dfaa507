"""The playbook's answer to one situation, as a robot needs it every frame, and the seam
through which the brain asks for it.

The brain needs of its playbook only ``PlaybookSource``: the field, the goalie's number, and
for a situation (optionally with the formation forced by name) a ``PlanAnswer``: the formation
chosen and in force, how its slots are assigned, its kick-off hold, the roles of its field
slots, and each slot's ``Target`` when asked. ``LibraryPlaybook`` answers with the library
(``playbook.evaluate``); an adapter over the exported standalone module (its ``plan``) can
answer the same on a robot without the library.
"""

from __future__ import annotations

from typing import Protocol

from playbook.evaluate import (
    Target,
    choose_formation,
    choose_strategy,
    resolve_situation,
    target_for,
)
from playbook.field import FieldGeometry
from playbook.model import Formation, Playbook, Slot
from playbook.situation import Situation


class SlotTarget(Protocol):
    """One slot's answer (``playbook.evaluate.Target`` is one): its role and sub-role names
    and the target pose, team frame."""

    role: str
    sub_role: str
    x: float
    y: float
    heading: float


class PlanAnswer(Protocol):
    """``name``: the formation in force; ``chosen``: the one the playbook's conditions chose
    (differs when forced); ``assign``: 'chase_time' or another assignment; ``hold``: its
    kick-off hold, s; ``roles``: the role of each field slot, in priority order."""

    name: str
    chosen: str
    assign: str
    hold: float
    roles: tuple[str, ...]

    def target(self, i: int) -> SlotTarget: ...

    def goalie_target(self) -> SlotTarget | None: ...


class PlaybookSource(Protocol):
    """All the brain asks of its playbook."""

    field: FieldGeometry
    goalie_number: int | None  # None: the playbook plans no goalie

    def plan(self, situation: Situation, formation: str | None = None) -> PlanAnswer: ...


class PlanView:
    """The playbook's answer to one situation, by the functions of ``playbook.evaluate``
    (what ``evaluate`` returns, target for target), but each slot's target worked out only
    when asked: a robot needs its own slot's, not all of them, every frame."""

    def __init__(self, pb: Playbook, situation: Situation, formation: str | None = None) -> None:
        """``formation`` forces the formation by name, as ``evaluate``'s argument does."""
        s = resolve_situation(pb, situation)
        self._pb = pb
        self.situation = s
        strategy = choose_strategy(pb, s)
        self.strategy = strategy.name
        chosen = choose_formation(pb, strategy, s)
        self.chosen = chosen.name
        self.formation: Formation = chosen if formation is None else pb.formations[formation]
        self.name = self.formation.name
        self.assign = self.formation.assign
        self.hold = self.formation.hold
        self.slots: tuple[Slot, ...] = self.formation.slots_for(s.field_players)
        self.roles = tuple(slot.role for slot in self.slots)
        goalie = self.formation.goalie or pb.goalie
        self.goalie_slot: Slot | None = goalie if s.goalie_active else None
        self._targets: dict[int, Target] = {}

    def target(self, i: int) -> Target:
        """Field slot ``i``'s target (the chaser's is the ball in a chase_time formation)."""
        t = self._targets.get(i)
        if t is None:
            t = target_for(
                self._pb, self.slots[i], self.situation, on_ball=self.formation.on_ball(i)
            )
            self._targets[i] = t
        return t

    def goalie_target(self) -> Target | None:
        if self.goalie_slot is None:
            return None
        return target_for(self._pb, self.goalie_slot, self.situation)


class LibraryPlaybook:
    """A ``PlaybookSource`` answering with the library's ``Playbook``."""

    def __init__(self, pb: Playbook) -> None:
        self.playbook = pb
        self.field = pb.field
        self.goalie_number = pb.goalie_number if pb.goalie is not None else None

    def plan(self, situation: Situation, formation: str | None = None) -> PlanView:
        return PlanView(self.playbook, situation, formation)
