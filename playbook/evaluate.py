"""What a robot asks the playbook: for a situation, the strategy, the formation and, for each
role slot in priority order, the role, the sub-role and the target pose."""

from __future__ import annotations

import weakref
from dataclasses import asdict, dataclass, replace

from playbook import runtime
from playbook.model import Formation, Playbook, Role, Slot, Strategy, SubRole, first_holding
from playbook.positions import (
    GOAL_BOX_CLEARANCE,
    BallOffset,
    FaceBall,
    FaceOpponentGoal,
    FixedHeading,
    FixedPoint,
    PositionContext,
    Samples,
    TeamSamples,
)
from playbook.records import quick
from playbook.situation import Situation


@quick
@dataclass(frozen=True)
class Target:
    role: str
    sub_role: str
    x: float
    y: float
    heading: float


@dataclass(frozen=True)
class Plan:
    strategy: str
    formation: str
    targets: tuple[Target, ...]  # field slots in priority order, then the goalie if active

    def as_dicts(self) -> list[dict]:
        return [asdict(t) for t in self.targets]


class _Tables:
    """The plain tables ``playbook.runtime`` chooses over (see its comment on the question),
    built from one Playbook once; every chooser is called with the question ``(situation,)``."""

    def __init__(self, pb: Playbook) -> None:
        field = pb.field
        self.strategies = {
            k: _chooser(s.formations, field, "formation") for k, s in pb.strategies.items()
        }
        self.roles = {k: _chooser(r.sub_roles, field, "sub_role") for k, r in pb.roles.items()}
        self.sub_roles = {k: _sub_role_entry(pb, sub) for k, sub in pb.sub_roles.items()}
        box = field.region("own_goal_box")
        self.box = (box.x_min, box.y_min, box.x_max, box.y_max)
        self.half_length = field.half_length


def _chooser(choices, field, key):
    """chooser(situation) -> the name ``first_holding`` picks from ``choices``."""
    if key == "formation":
        return lambda situation: first_holding(choices, situation, field).formation
    return lambda situation: first_holding(choices, situation, field).sub_role


_HEADING_FUNCTIONS = {
    FaceBall: runtime.heading_face_ball,
    FixedHeading: runtime.heading_fixed,
    FaceOpponentGoal: runtime.heading_face_opponent_goal,
}


def _sub_role_entry(pb: Playbook, sub: SubRole) -> tuple:
    position = sub.position
    if type(position) in _CONTEXT_FREE:
        # These models read only the ball: no context to build (a simulated match asks for
        # targets hundreds of thousands of times).
        def where(bx, by, game_time, position=position):
            return position.position((bx, by), _NO_CONTEXT)
    else:

        def where(bx, by, game_time, position=position):
            ctx = PositionContext(pb.field, game_time, lambda n: pb.sub_roles[n].position)
            return position.position((bx, by), ctx)

    model = sub.heading
    heading = _HEADING_FUNCTIONS.get(type(model))
    if heading is None:  # a heading model the runtime has no function for

        def heading(x, y, bx, by, angle, half_length, model=model):
            return model.heading((x, y), (bx, by), pb.field)

    angle = model.angle if isinstance(model, FixedHeading) else 0.0
    return (where, heading, angle, "avoid_own_goal_box" in sub.flags)


_TABLES: dict[int, tuple[weakref.ref, _Tables]] = {}


def tables(pb: Playbook) -> _Tables:
    """The runtime's tables for ``pb``, built on first use and kept while ``pb`` lives."""
    got = _TABLES.get(id(pb))
    if got is not None and got[0]() is pb:
        return got[1]
    key = id(pb)
    t = _Tables(pb)
    _TABLES[key] = (weakref.ref(pb, _forget(key)), t)
    return t


def _forget(key: int):
    """The weakref callback dropping ``key``'s tables, unless a newer Playbook holds the key.
    The cache is bound now: at interpreter exit the module's globals may already be gone."""

    def forget(ref: weakref.ref, cache: dict = _TABLES) -> None:
        got = cache.get(key)
        if got is not None and got[0] is ref:
            del cache[key]

    return forget


def choose_strategy(pb: Playbook, situation: Situation) -> Strategy:
    name = runtime.choose_strategy(
        pb.strategy_by_players, pb.default_strategy, situation.field_players
    )
    return pb.strategies[name]


def choose_formation(pb: Playbook, strategy: Strategy, situation: Situation) -> Formation:
    name = runtime.choose_formation(tables(pb).strategies, strategy.name, (situation,))
    return pb.formations[name]


def choose_sub_role(pb: Playbook, role: Role, situation: Situation) -> SubRole:
    return pb.sub_roles[runtime.slot_sub_role(tables(pb).roles, role.name, None, (situation,))]


def resolve_situation(pb: Playbook, situation: Situation) -> Situation:
    """``field_players == 0`` asks for the full team."""
    if situation.field_players == 0:
        return replace(situation, field_players=pb.max_field_players)
    return situation


# Position models whose answer depends on the ball alone, never on the context.
_CONTEXT_FREE = frozenset((FixedPoint, BallOffset, Samples, TeamSamples))
_NO_CONTEXT: PositionContext = None  # type: ignore[assignment]


def target_for(pb: Playbook, slot: Slot, situation: Situation, *, on_ball: bool = False) -> Target:
    """The target of one slot. ``on_ball``: the slot chases, so its target is the ball."""
    return _target(tables(pb), slot, situation, on_ball)


def _target(t: _Tables, slot: Slot, situation: Situation, on_ball: bool) -> Target:
    q = (situation,)
    sub_role = runtime.slot_sub_role(t.roles, slot.role, slot.sub_role, q)
    return Target(
        *runtime.slot_target(
            t.sub_roles,
            slot.role,
            sub_role,
            situation.ball_x,
            situation.ball_y,
            situation.game_time,
            on_ball,
            t.box,
            GOAL_BOX_CLEARANCE,
            t.half_length,
        )
    )


class LazyPlan:
    """The playbook's answer to one situation, each slot's target worked out only when asked
    (a robot needs its own slot's, not all of them, every frame). ``strategy`` / ``formation``
    force a choice by name (KeyError for an unknown one); otherwise the playbook's conditions
    choose. ``chosen`` is the formation the conditions chose, forced or not."""

    def __init__(
        self,
        pb: Playbook,
        situation: Situation,
        *,
        strategy: str | None = None,
        formation: str | None = None,
    ) -> None:
        s = resolve_situation(pb, situation)
        self._pb = pb
        self._tables = tables(pb)
        self.situation = s
        strat = pb.strategies[strategy] if strategy is not None else choose_strategy(pb, s)
        self.strategy = strat.name
        chosen = choose_formation(pb, strat, s) if formation is None else None
        self.formation: Formation = chosen if chosen is not None else pb.formations[formation]
        self._chosen = chosen
        self._strategy = strat
        self.name = self.formation.name
        self.assign = self.formation.assign
        self.hold = self.formation.hold
        self.slots: tuple[Slot, ...] = self.formation.slots_for(s.field_players)
        self.roles = tuple(slot.role for slot in self.slots)
        goalie = self.formation.goalie or pb.goalie
        self.goalie_slot: Slot | None = goalie if s.goalie_active else None
        self._targets: dict[int, Target] = {}

    @property
    def chosen(self) -> str:
        if self._chosen is None:
            self._chosen = choose_formation(self._pb, self._strategy, self.situation)
        return self._chosen.name

    def target(self, i: int) -> Target:
        """Field slot ``i``'s target (the chaser's is the ball in a chase_time formation)."""
        t = self._targets.get(i)
        if t is None:
            on_ball = self.formation.on_ball(i)
            t = _target(self._tables, self.slots[i], self.situation, on_ball)
            self._targets[i] = t
        return t

    def goalie_target(self) -> Target | None:
        if self.goalie_slot is None:
            return None
        return _target(self._tables, self.goalie_slot, self.situation, False)

    def answer(self) -> Plan:
        """Every target: the field slots in priority order, then the goalie if active."""
        targets = [self.target(i) for i in range(len(self.slots))]
        goalie = self.goalie_target()
        if goalie is not None:
            targets.append(goalie)
        return Plan(self.strategy, self.name, tuple(targets))


def evaluate(
    pb: Playbook,
    situation: Situation,
    *,
    strategy: str | None = None,
    formation: str | None = None,
) -> Plan:
    """Answer one situation. ``strategy`` / ``formation`` force a choice by name (KeyError for
    an unknown one); otherwise the playbook's conditions choose."""
    return LazyPlan(pb, situation, strategy=strategy, formation=formation).answer()
