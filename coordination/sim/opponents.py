"""Opponents that need no playbook: the simulator's stand-ins for the other team."""

from __future__ import annotations

import math
from collections.abc import Iterable

from coordination.brain import GOALIE, Decision, GameInfo, Perceived, Pose
from coordination.messages import TeamMessage
from coordination.roles import CHASER
from coordination.sim.skills import approach, ready_to_kick, search_turn
from coordination.situational import field_player_may_chase, goalie_should_chase, outside_circle
from playbook.field import FieldGeometry

GOALIE_LINE_M = 0.3  # the goalie stands this far in front of its goal line
FIELD_PLAYER_READY_X = 0.45  # field players wait this share of the half length back
SEARCH_AFTER_S = 2.0  # a field player turns to look for a ball older than this
KICKOFF_HOLD_S = 10.0  # the other team's kick-off: the centre circle is theirs so long
BALL_AT_CENTRE_M = 0.2  # ... while the ball is this close to the centre spot
CIRCLE_MARGIN_M = 0.1  # ... and the robot keeps this far outside the circle


class SimpleBrain:
    """The opponent that needs no playbook and no network: every field player chases the ball
    (as the Northern Bites' own robots did at RoboCup 2008, "always in the chaser role with no
    communication"); the goalie, player 1, guards the goal line and clears balls from its box.
    """

    def __init__(self, team: int, number: int, field: FieldGeometry, team_size: int) -> None:
        self.team = team
        self.number = number
        self.field = field
        self.is_goalie = number == 1
        self._team_size = max(team_size, 1)
        self._opp_goal = (field.half_length, 0.0)
        self.last: Decision | None = None

    def hear(self, messages: Iterable[TeamMessage | None], now: float) -> None:
        """Deaf by design."""

    def decide(self, p: Perceived, g: GameInfo) -> Decision:
        f = self.field
        known = math.isfinite(p.ball_age)
        ball = p.ball
        role = GOALIE if self.is_goalie else CHASER
        chasing = False
        kick = False
        if g.state == "READY":
            target: Pose = self.ready_target()
        elif g.state != "PLAYING":
            target = p.pose
        elif self.is_goalie:
            y = min(max(ball[1], -f.goal_width / 2.0), f.goal_width / 2.0)
            target = (-f.half_length + GOALIE_LINE_M, y, 0.0)
            chasing = known and goalie_should_chase(ball, f, field_player_claims_chaser=True)
        else:
            chasing = known and field_player_may_chase(ball, f)
            target = p.pose
        if chasing:
            target = approach(p.pose, ball, self._opp_goal)
            kick = ready_to_kick(p.pose, ball, self._opp_goal)
        if g.state == "PLAYING" and not self.is_goalie and p.ball_age > SEARCH_AFTER_S:
            target, kick = search_turn(p.pose), False
        if g.state == "PLAYING" and not g.kickoff_ours and g.since_kickoff < KICKOFF_HOLD_S:
            if math.hypot(ball[0], ball[1]) < BALL_AT_CENTRE_M:
                r = f.centre_circle_diameter / 2.0 + CIRCLE_MARGIN_M
                x, y = outside_circle(target[0], target[1], r)
                target, kick = (x, y, target[2]), False
        d = Decision(target, role, "", "simple", chasing, kick, False, ball, p.ball_age)
        self.last = d
        return d

    def ready_target(self) -> Pose:
        """Where it walks in READY: spread over the own half, outside the centre circle."""
        f = self.field
        k = self.number - 1
        y = f.half_width * (0.6 - 1.2 * k / max(self._team_size - 1, 1))
        x = (
            -f.half_length + GOALIE_LINE_M
            if self.is_goalie
            else -f.half_length * FIELD_PLAYER_READY_X
        )
        return (x, 0.0 if self.is_goalie else y, 0.0)

    def should_send(self, p: Perceived, g: GameInfo) -> bool:
        """Mute by design."""
        return False

    def sent(self, msg: TeamMessage, now: float) -> None:
        """Never asked: it sends nothing."""

    def message(self, p: Perceived, now: float) -> None:
        return None
