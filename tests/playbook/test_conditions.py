import math

import pytest

from playbook.conditions import (
    All,
    Any,
    BallIn,
    BallInRect,
    BallLostFor,
    BallSide,
    FieldPlayers,
    GameStateIs,
    GoalieActive,
    Not,
    SinceKickoffBelow,
)
from playbook.field import NAO2008
from playbook.situation import Situation

S = Situation(-2.7, 0.2, field_players=2, since_kickoff=3.0, ball_lost_for=1.0)


@pytest.mark.parametrize(
    "cond, want",
    [
        (BallIn("own_goal_box"), True),
        (BallIn("own_goal_box", -0.5), False),
        (BallIn("opponent_half"), False),
        (BallInRect(-3.0, 0.0, -2.0, 1.0), True),
        (BallSide("left"), True),
        (BallSide("right"), False),
        (BallLostFor(1.0), True),
        (BallLostFor(1.5), False),
        (SinceKickoffBelow(3.0), False),
        (SinceKickoffBelow(3.5), True),
        (GameStateIs(("READY", "PLAYING")), True),
        (FieldPlayers(1, 2), True),
        (FieldPlayers(3, 3), False),
        (GoalieActive(True), True),
        (All((BallSide("left"), FieldPlayers(2, 2))), True),
        (Any((BallSide("right"), FieldPlayers(3, 3))), False),
        (Not(BallSide("right")), True),
    ],
)
def test_condition_table(cond, want):
    assert cond.holds(S, NAO2008) is want


def test_long_ago_kickoff_is_never_below():
    assert not SinceKickoffBelow(1e9).holds(Situation(0, 0, since_kickoff=math.inf), NAO2008)
