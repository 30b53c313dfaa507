"""How a robot's team brain decides: the settings of one team's robots."""

from __future__ import annotations

from dataclasses import dataclass, field

from coordination.chase_time import ChaseTimeParams, RobotConfig
from coordination.roles import (
    DEFAULT_CHASER_THRESHOLDS,
    DEFAULT_DEFENDER_THRESHOLDS,
    Thresholds,
)
from coordination.send_policy import SendParams
from coordination.situational import COMM_TIMEOUT_S
from coordination.team_ball import TeamBallParams
from coordination.teammates import DEAD_AFTER_S, PredictionParams


@dataclass(frozen=True)
class BrainConfig:
    """How a robot decides. Times in s.

    decider: the CHASER decider by registry name ('seed', 'nearest', 'stay_bonus',
        'forecast').
    mate_timeout_s: the dead period: a teammate silent for longer no longer counts among
        those heard (one penalised by the game controller drops out at once).
    predict_mates: decide on teammates as predicted now from their last message
        (``coordination.teammates``) rather than as the message said; team_ball: play by the
        ball fused from every sighting (``coordination.team_ball``) rather than the freshest
        report, when the robot's own sighting is too old.
    assign_stay_bonus_m: the stay bonus of the least-distance share-out of the non-chasing
        slots: the slot a robot holds (as it last said) costs this much less, m.
    role_debounce_s: in a chase_time formation a robot moves from one slot off the ball to
        another only once the new answer has held this long, s.
    fail_safe: 'zones' (each field player also chases in the part of the field nearest its
        backup position) or 'seed' (the backup positions, clearing the back third only).
    send_policy: when to send (``coordination.send_policy``); send_rate_hz: the fastest.
    comm_timeout_s: nothing heard from anyone for this long starts the fail-safe.
    own_ball_trust_s: the robot's own sighting younger than this beats teammates' reports.
    search_after_s: with no ball younger than this, own or reported, the robot turns on the
        spot to look for it (the 2008 "Find Ball: the Nao would spin and look for the ball").
    reassign_period_s: how often the least-distance share-out of the non-chasing slots is
        recomputed (immediately when the formation or the robots change); between times each
        robot keeps its slot, whose target still follows the ball.
    formation_debounce_s: a new formation is taken once the playbook has chosen it this long.
    kickoff_circle_s: after the opponent's kick-off, stay out of the centre circle this long
        or until the ball has left the centre spot.
    """

    decider: str = "seed"
    chaser_thresholds: Thresholds = DEFAULT_CHASER_THRESHOLDS
    defender_thresholds: Thresholds = DEFAULT_DEFENDER_THRESHOLDS
    robot: RobotConfig = field(default_factory=RobotConfig)
    chase: ChaseTimeParams = field(default_factory=ChaseTimeParams)
    mate_timeout_s: float = DEAD_AFTER_S
    predict_mates: bool = True
    team_ball: bool = False
    assign_stay_bonus_m: float = 0.5
    role_debounce_s: float = 0.5
    fail_safe: str = "zones"
    send_policy: str = "even"
    send_rate_hz: float = 6.0
    send: SendParams = field(default_factory=SendParams)
    prediction: PredictionParams = field(default_factory=PredictionParams)
    ball_fusion: TeamBallParams = field(default_factory=TeamBallParams)
    comm_timeout_s: float = COMM_TIMEOUT_S
    own_ball_trust_s: float = 1.0
    search_after_s: float = 2.0
    reassign_period_s: float = 0.5
    formation_debounce_s: float = 0.2
    kickoff_circle_s: float = 10.0
