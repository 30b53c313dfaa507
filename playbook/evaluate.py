"""What a robot asks the playbook: for a situation, the strategy, the formation and, for each
role slot in priority order, the role, the sub-role and the target pose."""

from __future__ import annotations

from dataclasses import asdict, dataclass, replace

from playbook import runtime
from playbook.model import Formation, Playbook, Role, Slot, Strategy, SubRole, first_holding
from playbook.positions import (
    GOAL_BOX_CLEARANCE,
    BallOffset,
    FixedPoint,
    PositionContext,
    Samples,
)
from playbook.situation import Situation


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


def choose_strategy(pb: Playbook, situation: Situation) -> Strategy:
    return pb.strategy_for(situation.field_players)


def choose_formation(pb: Playbook, strategy: Strategy, situation: Situation) -> Formation:
    return pb.formations[first_holding(strategy.formations, situation, pb.field).formation]


def choose_sub_role(pb: Playbook, role: Role, situation: Situation) -> SubRole:
    return pb.sub_roles[first_holding(role.sub_roles, situation, pb.field).sub_role]


def resolve_situation(pb: Playbook, situation: Situation) -> Situation:
    """``field_players == 0`` asks for the full team."""
    if situation.field_players == 0:
        return replace(situation, field_players=pb.max_field_players)
    return situation


# Position models whose answer depends on the ball alone, never on the context.
_CONTEXT_FREE = frozenset((FixedPoint, BallOffset, Samples))
_NO_CONTEXT: PositionContext = None  # type: ignore[assignment]


def target_for(pb: Playbook, slot: Slot, situation: Situation, *, on_ball: bool = False) -> Target:
    """The target of one slot. ``on_ball``: the slot chases, so its target is the ball."""
    sub = (
        pb.sub_roles[slot.sub_role]
        if slot.sub_role is not None
        else choose_sub_role(pb, pb.roles[slot.role], situation)
    )
    ball = (situation.ball_x, situation.ball_y)
    position = sub.position
    if on_ball:
        x, y = ball
    elif type(position) in _CONTEXT_FREE:
        # These models read only the ball: no context to build (a simulated match asks for
        # targets hundreds of thousands of times).
        x, y = position.position(ball, _NO_CONTEXT)
    else:
        ctx = PositionContext(pb.field, situation.game_time, lambda n: pb.sub_roles[n].position)
        x, y = position.position(ball, ctx)
    if "avoid_own_goal_box" in sub.flags:
        box = pb.field.region("own_goal_box")
        x, y = runtime.push_out_of_rect(
            x, y, box.x_min, box.y_min, box.x_max, box.y_max, GOAL_BOX_CLEARANCE
        )
    heading = sub.heading.heading((x, y), ball, pb.field)
    return Target(slot.role, sub.name, float(x), float(y), float(heading))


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
            t = target_for(self._pb, self.slots[i], self.situation, on_ball=on_ball)
            self._targets[i] = t
        return t

    def goalie_target(self) -> Target | None:
        if self.goalie_slot is None:
            return None
        return target_for(self._pb, self.goalie_slot, self.situation)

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
