"""The playbook's answer to one situation, as a robot needs it every frame, and the seam
through which the brain asks for it.

The brain needs of its playbook only ``PlaybookSource``: the field, the goalie's number, and
for a situation (optionally with the formation forced by name) a ``PlanAnswer``: the formation
chosen and in force, how its slots are assigned, its kick-off hold, the roles of its field
slots, and each slot's ``Target`` when asked. ``LibraryPlaybook`` answers with the library
(``playbook.evaluate.LazyPlan``, the very object ``evaluate`` answers with); an adapter over the exported standalone module (its ``plan``) can
answer the same on a robot without the library.
"""

from __future__ import annotations

from typing import Protocol

from playbook.evaluate import LazyPlan
from playbook.field import FieldGeometry
from playbook.model import Playbook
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


class LibraryPlaybook:
    """A ``PlaybookSource`` answering with the library's ``Playbook``."""

    def __init__(self, pb: Playbook) -> None:
        self.playbook = pb
        self.field = pb.field
        self.goalie_number = pb.goalie_number if pb.goalie is not None else None

    def plan(self, situation: Situation, formation: str | None = None) -> LazyPlan:
        return LazyPlan(self.playbook, situation, formation=formation)
