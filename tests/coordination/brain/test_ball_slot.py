"""Which slot plays the ball: in a chase_time formation only slot 0, even where another slot's
target lands on the ball; in other formations a slot whose target is the ball."""

from dataclasses import dataclass

import pytest

from coordination.brain import BrainConfig, GameInfo, Perceived, PlaybookBrain
from coordination.messages import TeamMessage
from coordination.sim.skills import SIM_SKILLS
from playbook.evaluate import Target
from playbook.field import FIELDS

BALL = (2.0, 0.0)


@dataclass(frozen=True)
class Answer:
    """Two slots, both of whose targets are the ball (a clamped ball_offset, say)."""

    assign: str
    name: str = "Two"
    chosen: str = "Two"
    hold: float = 0.0
    roles: tuple[str, ...] = ("CHASER", "SUPPORTER")

    def target(self, i: int) -> Target:
        return Target(self.roles[i], "", *BALL, 0.0)

    def goalie_target(self) -> None:
        return None


@dataclass
class Source:
    assign: str
    field = FIELDS["spl"]
    goalie_number = None

    def plan(self, situation, formation=None) -> Answer:
        return Answer(self.assign)


def _caller(now: float) -> TeamMessage:
    """Player 2 beside the ball, calling it, much faster than player 3 could be."""
    return TeamMessage(2, 0, (1.8, 0.0, 0.0), (0.2, 0.0), 0.0, True, 0.2, 6.3, "CHASER", True,
                       False, sequence=1, slot=0)  # fmt: skip


@pytest.mark.parametrize("decider", ["seed", "keeper"])
@pytest.mark.parametrize(
    ("assign", "chases"),
    [("chase_time", False), ("min_distance", True)],
)
def test_a_second_slot_on_the_ball_chases_only_outside_chase_time(decider, assign, chases):
    brain = PlaybookBrain(0, 3, Source(assign), BrainConfig(decider=decider), skills=SIM_SKILLS)
    game = GameInfo(1.0, "PLAYING", 1.0, True, frozenset({2, 3}))
    brain.hear([_caller(1.0)], 1.0)
    d = brain.decide(Perceived((-2.0, 0.0, 0.0), BALL, 0.0, 5, False), game)
    if assign == "chase_time":
        assert d.role == "SUPPORTER"  # the caller keeps the ball slot
    assert d.chasing is chases
