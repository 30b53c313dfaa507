"""How a robot's team brain decides: the settings of one team's robots."""

from __future__ import annotations

from dataclasses import dataclass, field

from coordination.chase_time import ChaseTimeParams, RobotConfig
from coordination.roles import (
    DEFAULT_CHASER_THRESHOLDS,
    DEFAULT_DEFENDER_THRESHOLDS,
    Thresholds,
)
from coordination.situational import COMM_TIMEOUT_S


@dataclass(frozen=True)
class BrainConfig:
    """How a robot decides. Times in s.

    decider: the CHASER decider by registry name ('seed', 'nearest', 'stay_bonus').
    mate_timeout_s: a teammate silent for longer no longer counts among those heard.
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
    mate_timeout_s: float = 2.0
    comm_timeout_s: float = COMM_TIMEOUT_S
    own_ball_trust_s: float = 1.0
    search_after_s: float = 2.0
    reassign_period_s: float = 0.5
    formation_debounce_s: float = 0.2
    kickoff_circle_s: float = 10.0

