"""The player's states: game states first, then the roles of PLAYING (chaser: chase,
approachBall, positionForKick, kick, findBall; the goalie's own; every other role goes to its
sub-role's position). Each state reads top to bottom: transitions first, then actions."""

from __future__ import annotations

import math

from agent.behavior.geometry import angle_behind, behind, wrap
from agent.behavior.skills import KICK_SPOT_M, ready_to_kick

GAME_STATES = {
    "INITIAL": "gameInitial",
    "READY": "gameReady",
    "SET": "gameSet",
    "PLAYING": "gamePlaying",
    "FINISHED": "gameFinished",
}
_GROUPS = {
    "gameInitial": "initial", "gameReady": "ready", "gameSet": "set",
    "gameFinished": "finished", "gamePenalized": "penalized", "gamePlaying": "playing",
    "chase": "chaser", "approachBall": "chaser", "positionForKick": "chaser", "kick": "chaser",
    "findBall": "search", "goaliePosition": "goalie", "goalieChase": "goalieChase",
    "positionForRole": "position",
}  # fmt: skip
_PLAYING_GROUPS = frozenset(("playing", "chaser", "search", "goalie", "goalieChase", "position"))

STAND_UP_S = 0.5  # gameReady: stand this long before walking
APPROACH_M = 0.7  # chase -> approachBall
ORBIT_M = 0.4  # approachBall circles the ball at this radius
BEHIND_RAD = 0.45  # approachBall -> positionForKick once this close to behind the ball
LOOK_AROUND_EVERY_S = 8.0


def game_of(state: str) -> str:
    """The game state a player state belongs to ('playing' for every role's states)."""
    g = _GROUPS.get(state, "")
    return "playing" if g in _PLAYING_GROUPS else g


def role_of(state: str) -> str:
    """Which role's states (in PLAYING) a player state is among."""
    return _GROUPS.get(state, "")


# -- game states ---------------------------------------------------------------------------------


def _still(player, legs: str):
    """Legs in ``legs`` (a navigator state), head straight: until the game moves on."""
    if (t := player.followGame()) is not None:
        return t
    player.nav.switchTo(legs)
    player.head.switchTo("lookStraight")
    return player.stay()


def gameInitial(player):
    return _still(player, "sit")


def gameReady(player):
    if (t := player.followGame()) is not None:
        return t
    if player.stateTime < STAND_UP_S:
        player.nav.switchTo("stop")
    else:
        player.nav.goTo(player.decision.target, avoid_own_box=player.avoidsOwnBox())
    player.head.switchTo("trackBall" if not player.head.ballLost() else "scanBall")
    return player.stay()


def gameSet(player):
    if (t := player.followGame()) is not None:
        return t
    player.nav.switchTo("stop")
    if player.firstFrame():
        player.head.switchTo("scanBall")  # pans until the ball is found, then tracks it
    return player.stay()


def gamePenalized(player):
    return _still(player, "stop")


def gameFinished(player):
    """The seed's: stop moving and sit into a safe position."""
    return _still(player, "sit")


def gamePlaying(player):
    if (t := player.followGame()) is not None:
        return t
    return player.goNow(player.roleState())


# -- the chaser ------------------------------------------------------------------------------------


def _ball_goal(player):
    return player.decision.ball, (player.brain.field.half_length, 0.0)


def _track(player):
    player.head.switchTo("trackBall" if not player.head.ballLost() else "scanBall")


def chase(player):
    if (t := player.followRole()) is not None:
        return t
    ball, _ = _ball_goal(player)
    x, y, _ = player.pose
    if math.hypot(ball[0] - x, ball[1] - y) < APPROACH_M:
        return player.goNow("approachBall")
    player.nav.goTo((ball[0], ball[1], math.atan2(ball[1] - y, ball[0] - x)),
                    avoid_own_box=player.avoidsOwnBox())  # fmt: skip
    _track(player)
    return player.stay()


def approachBall(player):
    if (t := player.followRole()) is not None:
        return t
    ball, goal = _ball_goal(player)
    pose = player.pose
    if math.hypot(ball[0] - pose[0], ball[1] - pose[1]) > APPROACH_M * 1.4:
        return player.goLater("chase")
    off = angle_behind(pose, ball, goal)
    if off < BEHIND_RAD:
        return player.goNow("positionForKick")
    # Round the ball, half the remaining angle at a time, so as not to push it backwards.
    want = math.atan2(goal[1] - ball[1], goal[0] - ball[0]) + math.pi
    at = math.atan2(pose[1] - ball[1], pose[0] - ball[0])
    step = wrap(want - at)
    a = at + step * 0.5
    spot = (ball[0] + ORBIT_M * math.cos(a), ball[1] + ORBIT_M * math.sin(a))
    player.nav.goTo((spot[0], spot[1], math.atan2(ball[1] - spot[1], ball[0] - spot[0])),
                    avoid_own_box=player.avoidsOwnBox())  # fmt: skip
    _track(player)
    return player.stay()


def positionForKick(player):
    if (t := player.followRole()) is not None:
        return t
    ball, goal = _ball_goal(player)
    pose = player.pose
    if ready_to_kick(pose, ball, goal):
        return player.goNow("kick")
    if angle_behind(pose, ball, goal) > 2 * BEHIND_RAD:
        return player.goLater("approachBall")
    player.nav.goTo(behind(ball, goal, KICK_SPOT_M), avoid_own_box=player.avoidsOwnBox())
    _track(player)
    return player.stay()


def kick(player):
    if not player.firstFrame():
        return player.goNow("chase")
    if (t := player.followRole()) is not None:
        return t
    player.nav.switchTo("kick")
    return player.stay()


def findBall(player):
    """The 2008 robots' Find Ball: spin and look until the ball (own or reported) is back."""
    if (t := player.followRole()) is not None:
        return t
    player.nav.spinForever(0.8)
    player.head.switchTo("scanBall")
    return player.stay()


# -- the goalie and the positioned roles -------------------------------------------------------


def goaliePosition(player):
    if (t := player.followRole()) is not None:
        return t
    player.nav.goTo(player.decision.target, avoid_own_box=player.avoidsOwnBox())
    _track(player)
    return player.stay()


def goalieChase(player):
    """Clear the ball: straight to the spot behind it, kick when there."""
    if (t := player.followRole()) is not None:
        return t
    ball, goal = _ball_goal(player)
    if ready_to_kick(player.pose, ball, goal):
        player.nav.switchTo("kick")
    else:
        player.nav.goTo(behind(ball, goal, KICK_SPOT_M))
    _track(player)
    return player.stay()


def positionForRole(player):
    """Defender, attacker, supporter, searcher, backup: the sub-role's position."""
    if (t := player.followRole()) is not None:
        return t
    player.nav.goTo(player.decision.target, avoid_own_box=player.avoidsOwnBox())
    if player.head.currentState == "trackBall" and player.head.stateTime > LOOK_AROUND_EVERY_S:
        player.head.switchTo("lookAround")
    elif player.head.currentState != "lookAround":
        _track(player)
    return player.stay()
