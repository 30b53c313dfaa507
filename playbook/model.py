"""The playbook as immutable data: Playbook -> Strategy -> Formation -> Role -> SubRole.

Formations, roles and sub-roles live in flat, named tables of the playbook and refer to one
another by name, as the 2008 editor grouped them: a formation lists the roles it needs, a role
lists the sub-roles it may take. ``playbook.io`` builds these from YAML and checks every
reference; code that builds a Playbook by hand should call ``Playbook.check_references``.
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import TYPE_CHECKING, ClassVar, TypeVar

from playbook import runtime
from playbook.conditions import ALWAYS, Condition
from playbook.field import FieldGeometry
from playbook.positions import BallOffset, FaceBall, HeadingModel, PositionModel

FORMAT_VERSION = 1

# A name of the playbook's tables (and of anything else named like them): a letter or _, then
# letters, digits or _, at most 64 characters. The JSON Schema, the readers, the exporter and
# the editor all use this one pattern.
NAME_PATTERN = r"[A-Za-z_][A-Za-z0-9_]{0,63}"
_NAME = re.compile(NAME_PATTERN)


def is_name(text: object) -> bool:
    """Whether ``text`` is a str that is a whole name (see ``NAME_PATTERN``)."""
    return isinstance(text, str) and _NAME.fullmatch(text) is not None


ASSIGNMENTS: dict[str, str] = {
    "chase_time": "first slot by chase time (its target is the ball), second by distance to "
    "own goal, the rest by least total distance",
    "min_distance": "least total distance from the robots to the slots' positions",
}


if TYPE_CHECKING:
    from playbook.situation import Situation


class Choice:
    """An entry of an ordered choice list (a strategy's formations, a role's sub-roles): the
    name it chooses, under ``KEY``, and the condition ``when`` it is chosen under. Every such
    list follows one rule, ``first_holding``."""

    KEY: ClassVar[str]
    when: Condition

    @property
    def chosen(self) -> str:
        return getattr(self, self.KEY)


C = TypeVar("C", bound=Choice)


def first_holding(choices: Sequence[C], situation: Situation, field: FieldGeometry) -> C:
    """The first of ``choices`` whose condition holds in ``situation``, else the last."""
    for choice in choices:
        if choice.when.holds(situation, field):
            return choice
    return choices[-1]


def _frozen(m: Mapping) -> Mapping:
    return MappingProxyType(dict(m))


@dataclass(frozen=True)
class SubRole:
    name: str
    position: PositionModel = field(
        default_factory=lambda: BallOffset((0.0, 0.0), (-1e3, -1e3), (1e3, 1e3))
    )
    heading: HeadingModel = field(default_factory=FaceBall)
    flags: frozenset[str] = frozenset()


@dataclass(frozen=True)
class SubRoleChoice(Choice):
    KEY: ClassVar[str] = "sub_role"
    sub_role: str
    when: Condition = ALWAYS


@dataclass(frozen=True)
class Role:
    """A role takes the first of its sub-roles whose condition holds; the last if none does."""

    name: str
    sub_roles: tuple[SubRoleChoice, ...]


@dataclass(frozen=True)
class Slot:
    """One place of a formation: a role, optionally pinned to one of its sub-roles (Goalbox
    pins DEFENDER twice, to LEFT_DEEP_BACK and RIGHT_DEEP_BACK)."""

    role: str
    sub_role: str | None = None


@dataclass(frozen=True)
class TeamSample:
    """One whole-team sample of a formation: the ball, and where each robot stands for it,
    by sub-role name (every sample of a formation names the same sub-roles)."""

    ball: tuple[float, float]
    positions: Mapping[str, tuple[float, float]]

    def __post_init__(self) -> None:
        object.__setattr__(self, "positions", _frozen(self.positions))


@dataclass(frozen=True)
class Formation:
    """Roles to fill in priority order. With n active field players the first n of ``roles``
    are filled, unless ``roles_by_players`` gives its own list for n (the seed's Kickoff
    formation has its own set-ups for one and two field players). ``hold`` keeps the roles for
    that many seconds once taken (Kickoff Play)."""

    name: str
    roles: tuple[Slot, ...]
    assign: str = "min_distance"
    roles_by_players: Mapping[int, tuple[Slot, ...]] = field(default_factory=dict)
    hold: float = 0.0
    goalie: Slot | None = None
    # Whole-team samples; their sub-roles' positions are ``team_samples`` of this formation.
    samples: tuple[TeamSample, ...] = ()

    def __post_init__(self) -> None:
        object.__setattr__(self, "roles_by_players", _frozen(self.roles_by_players))

    def on_ball(self, index: int) -> bool:
        """Whether slot ``index`` plays the ball (see ``runtime.on_ball``)."""
        return runtime.on_ball(index, self.assign == "chase_time")

    def slots_for(self, field_players: int) -> tuple[Slot, ...]:
        if field_players in self.roles_by_players:
            return self.roles_by_players[field_players]
        return self.roles[:field_players]


@dataclass(frozen=True)
class FormationChoice(Choice):
    KEY: ClassVar[str] = "formation"
    formation: str
    when: Condition = ALWAYS


@dataclass(frozen=True)
class Strategy:
    """Formations in order; the first whose condition holds is chosen, the last if none."""

    name: str
    formations: tuple[FormationChoice, ...]


@dataclass(frozen=True)
class Playbook:
    name: str
    field: FieldGeometry
    team_size: int  # robots on the field at full strength, goalie included
    strategies: Mapping[str, Strategy]
    formations: Mapping[str, Formation]
    roles: Mapping[str, Role]
    sub_roles: Mapping[str, SubRole]
    default_strategy: str
    strategy_by_players: Mapping[int, str] = field(default_factory=dict)
    goalie_number: int = 1
    goalie: Slot | None = None  # the goalie's role when a formation names none
    description: str = ""
    format_version: int = FORMAT_VERSION

    def __post_init__(self) -> None:
        for name in ("strategies", "formations", "roles", "sub_roles", "strategy_by_players"):
            object.__setattr__(self, name, _frozen(getattr(self, name)))

    @property
    def max_field_players(self) -> int:
        return self.team_size - (1 if self.goalie is not None else 0)

    def strategy_for(self, field_players: int) -> Strategy:
        name = self.strategy_by_players.get(field_players, self.default_strategy)
        return self.strategies[name]

    def check_references(self) -> list[str]:
        """Every dangling name, as messages; empty when the playbook is whole."""
        problems: list[str] = []

        def slot(where: str, s: Slot) -> None:
            if s.role not in self.roles:
                problems.append(f"{where}: unknown role {s.role!r}")
            elif s.sub_role is not None and s.sub_role not in self.sub_roles:
                problems.append(f"{where}: unknown sub-role {s.sub_role!r}")

        if self.default_strategy not in self.strategies:
            problems.append(f"default_strategy: unknown strategy {self.default_strategy!r}")
        for n, name in self.strategy_by_players.items():
            if name not in self.strategies:
                problems.append(f"strategy_by_players.{n}: unknown strategy {name!r}")
        for s in self.strategies.values():
            for i, fc in enumerate(s.formations):
                if fc.formation not in self.formations:
                    problems.append(
                        f"strategies.{s.name}.formations[{i}]: unknown formation {fc.formation!r}"
                    )
        for f in self.formations.values():
            for i, sl in enumerate(f.roles):
                slot(f"formations.{f.name}.roles[{i}]", sl)
            for n, slots in f.roles_by_players.items():
                for i, sl in enumerate(slots):
                    slot(f"formations.{f.name}.roles_by_players.{n}[{i}]", sl)
            if f.goalie is not None:
                slot(f"formations.{f.name}.goalie", f.goalie)
        for r in self.roles.values():
            for i, c in enumerate(r.sub_roles):
                if c.sub_role not in self.sub_roles:
                    problems.append(
                        f"roles.{r.name}.sub_roles[{i}]: unknown sub-role {c.sub_role!r}"
                    )
        if self.goalie is not None:
            slot("goalie", self.goalie)
        return problems
