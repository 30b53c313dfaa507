"""The teammate model hears how long each teammate has called the ball (the 'keeper'
decider's claim age): from the first message of a call still going on."""

from __future__ import annotations

import math
from dataclasses import replace

from coordination.brain.mates import Teammates
from coordination.chase_time import RobotConfig
from coordination.messages import TeamMessage
from coordination.teammates import PredictionParams

MSG = TeamMessage(3, 0, (0.0, 0.0, 0.0), (1.0, 0.0), 0.0, True, 2.0, 4.5, "CHASER", True, False)
KW = dict(opponent_goal=(4.5, 0.0), own_goal=(-4.5, 0.0), robot=RobotConfig(),
          params=PredictionParams(), lined_up_bonus_s=1.0)  # fmt: skip


def test_a_call_is_aged_from_its_first_message():
    mates = Teammates(2)
    mates.hear([replace(MSG, sequence=1)], 1.0)
    mates.hear([replace(MSG, sequence=2)], 2.0)
    h = mates.heard[3]
    assert h.called_at == 1.0
    assert h.predicted(5.0, (1.0, 0.0), **KW).chaser.claim_age == 4.0


def test_a_call_let_go_starts_afresh():
    mates = Teammates(2)
    mates.hear([replace(MSG, sequence=1)], 1.0)
    mates.hear([replace(MSG, sequence=2, calling=False, role="DEFENDER")], 2.0)
    assert mates.heard[3].called_at == math.inf
    assert mates.heard[3].predicted(3.0, (1.0, 0.0), **KW).chaser.claim_age == math.inf
    mates.hear([replace(MSG, sequence=3)], 4.0)
    assert mates.heard[3].predicted(4.5, (1.0, 0.0), **KW).chaser.claim_age == 0.5


def test_an_older_message_changes_nothing():
    mates = Teammates(2)
    mates.hear([replace(MSG, sequence=5)], 1.0)
    mates.hear([replace(MSG, sequence=4, calling=False)], 2.0)  # late, out of order
    assert mates.heard[3].called_at == 1.0
