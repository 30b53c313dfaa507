"""The exported playbook module (``playbook export`` output) as the team brain's playbook.

On the robot no YAML is read: the module the exporter wrote is all the robot plays by. The
team brain (``PlaybookBrain``) asks its playbook for the field, the goalie's number and, per
situation, a plan view (formation chosen, slots, each slot's target). ``ExportedPlaybook``
answers those from the module's own functions and tables, which answer every question
exactly as the library does.
"""

from __future__ import annotations

import importlib.util
import sys
from dataclasses import dataclass
from pathlib import Path
from types import ModuleType

from playbook.evaluate import Target
from playbook.field import FIELDS, FieldGeometry
from playbook.situation import Situation

_REQUIRED = ("decide", "FIELD", "FIELD_LENGTH", "FIELD_WIDTH", "MAX_FIELD_PLAYERS",
             "GOALIE_NUMBER", "FORMATION_HOLD", "_FORMATIONS", "_STRATEGIES", "DEFAULT_STRATEGY",
             "STRATEGY_BY_PLAYERS")  # fmt: skip


class ExportError(ValueError):
    """A file that is not a module written by ``playbook export`` (or by an older one)."""


def load_module(path: str | Path) -> ModuleType:
    """Import the exported module at ``path`` under a private name."""
    path = Path(path)
    if not path.is_file():
        raise ExportError(f"{path}: no such file")
    name = f"_exported_playbook_{abs(hash(str(path.resolve())))}"
    spec = importlib.util.spec_from_file_location(name, path)
    if spec is None or spec.loader is None:
        raise ExportError(f"{path}: not a Python module")
    module = importlib.util.module_from_spec(spec)
    try:
        spec.loader.exec_module(module)
    except Exception as exc:  # a damaged file: say so, located, rather than a traceback
        raise ExportError(f"{path}: cannot be imported: {exc}") from None
    missing = [n for n in _REQUIRED if not hasattr(module, n)]
    if missing:
        raise ExportError(
            f"{path}: not a playbook export module (missing {', '.join(missing)}); "
            "write it with 'playbook export FILE -o OUT.py'"
        )
    sys.modules.setdefault(name, module)
    return module


@dataclass(frozen=True)
class _Slot:
    role: str
    sub_role: str | None


class ExportedPlaybook:
    """``coordination.brain``'s ``PlaybookSource`` (the field, the goalie's number, a plan
    per situation), answered by an exported module."""

    def __init__(self, module: ModuleType) -> None:
        self.module = module
        field = FIELDS.get(module.FIELD)
        if field is None or (field.length, field.width) != (
            module.FIELD_LENGTH,
            module.FIELD_WIDTH,
        ):
            raise ExportError(f"the module's field {module.FIELD!r} is not one this agent knows")
        self.field: FieldGeometry = field
        self.goalie_number: int | None = module.GOALIE_NUMBER
        self.max_field_players = module.MAX_FIELD_PLAYERS
        self.name = getattr(module, "PLAYBOOK_NAME", "")

    def plan(self, situation: Situation, formation: str | None = None) -> ExportedPlanView:
        return ExportedPlanView(self, situation, formation)


class ExportedPlanView:
    """``coordination.brain``'s ``PlanAnswer``, answered by the exported module's ``decide``
    and tables."""

    def __init__(
        self, pb: ExportedPlaybook, situation: Situation, formation: str | None = None
    ) -> None:
        m = pb.module
        s = situation
        players = s.field_players or m.MAX_FIELD_PLAYERS
        q = (s.ball_x, s.ball_y, s.game_state, players, s.goalie_active, s.since_kickoff,
             s.ball_lost_for)  # fmt: skip
        strategy = m.STRATEGY_BY_PLAYERS.get(players, m.DEFAULT_STRATEGY)
        self.chosen: str = m._STRATEGIES[strategy](*q)
        self.name: str = self.chosen if formation is None else formation
        slots_of, chase_time, goalie = m._FORMATIONS[self.name]
        self.strategy = strategy
        self.situation = s
        self.assign = "chase_time" if chase_time else "min_distance"
        self.hold = float(m.FORMATION_HOLD[self.name])
        self.slots = tuple(_Slot(r, sub) for r, sub in slots_of(players))
        self.roles = tuple(slot.role for slot in self.slots)
        self.goalie_slot = _Slot(*goalie) if goalie is not None and s.goalie_active else None
        _, _, targets = m.decide(
            s.ball_x, s.ball_y, formation=self.name, field_players=players, strategy=strategy,
            game_state=s.game_state, goalie_active=s.goalie_active,
            since_kickoff=s.since_kickoff, ball_lost_for=s.ball_lost_for, game_time=s.game_time,
        )  # fmt: skip
        self._targets = [Target(**t) for t in targets]

    def target(self, i: int) -> Target:
        return self._targets[i]

    def goalie_target(self) -> Target | None:
        if self.goalie_slot is None:
            return None
        return self._targets[len(self.slots)]
