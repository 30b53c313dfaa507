"""The playbook's answer to one situation, as a robot needs it every frame."""

from __future__ import annotations

from playbook.evaluate import (
    Target,
    choose_formation,
    choose_strategy,
    resolve_situation,
    target_for,
)
from playbook.model import Formation, Playbook, Slot
from playbook.situation import Situation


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
        self.chosen: Formation = choose_formation(pb, strategy, s)
        self.formation: Formation = self.chosen if formation is None else pb.formations[formation]
        self.slots: tuple[Slot, ...] = self.formation.slots_for(s.field_players)
        goalie = self.formation.goalie or pb.goalie
        self.goalie_slot: Slot | None = goalie if s.goalie_active else None
        self._targets: dict[int, Target] = {}

    @property
    def name(self) -> str:
        return self.formation.name

    def target(self, i: int) -> Target:
        """Field slot ``i``'s target (the chaser's is the ball in a chase_time formation)."""
        t = self._targets.get(i)
        if t is None:
            on_ball = i == 0 and self.formation.assign == "chase_time"
            t = target_for(self._pb, self.slots[i], self.situation, on_ball=on_ball)
            self._targets[i] = t
        return t

    def goalie_target(self) -> Target | None:
        if self.goalie_slot is None:
            return None
        return target_for(self._pb, self.goalie_slot, self.situation)
