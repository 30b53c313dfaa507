"""The player FSA (seed 4.1.1): the highest behaviour, arranged by the GameController's
states and, in PLAYING, by the role the team brain decided. It drives the navigator and the
tracking FSAs with ``switchTo`` and their small helpers, never the motion directly."""

from __future__ import annotations

from collections.abc import Callable

from agent.behavior import player_states
from agent.behavior.fsa import FSA
from agent.behavior.navigator import Navigator
from agent.behavior.tracking import Tracking


class Player(FSA):
    """``brain`` gives this frame's ``decision`` (the team brain's), ``game`` (what the
    GameController says: ``state`` and ``penalised``), ``perceived`` (own world model) and
    the exported playbook module (``avoids_own_box(sub_role)``)."""

    def __init__(self, clock: Callable[[], float], brain, nav: Navigator, head: Tracking):
        super().__init__("player", clock)
        self.brain = brain
        self.nav = nav
        self.head = head
        self.addStates(player_states)
        self.start("gameInitial")

    # -- what the states read -------------------------------------------------------------------

    @property
    def decision(self):
        return self.brain.decision

    @property
    def pose(self):
        return self.brain.perceived.pose

    def gameState(self) -> str:
        """The player state the GameController asks for now."""
        g = self.brain.game
        if g.penalised:
            return "gamePenalized"
        return player_states.GAME_STATES[g.state]

    def roleState(self) -> str:
        """The PLAYING state for this frame's decision."""
        d = self.decision
        if d.ball_lost_for > self.brain.config.search_after_s and (d.chasing or d.role == "CHASER"):
            return "findBall"
        if d.role == "GOALIE":
            return "goalieChase" if d.chasing else "goaliePosition"
        if d.chasing:
            return "chase"
        return "positionForRole"

    def followGame(self):
        """goNow the state the game asks for when the current one is of another game state."""
        wanted = self.gameState()
        if player_states.game_of(self.currentState) != player_states.game_of(wanted):
            return self.goNow(wanted)
        return None

    def followRole(self):
        """goNow the role's entry state when the current one belongs to another role."""
        t = self.followGame()
        if t is not None:
            return t
        wanted = self.roleState()
        if player_states.role_of(self.currentState) != player_states.role_of(wanted):
            return self.goNow(wanted)
        return None

    def avoidsOwnBox(self) -> bool:
        """Field players keep out of their goal box (illegal defender); the goalie only when
        its sub-role says so."""
        d = self.decision
        return d.role != "GOALIE" or self.brain.avoids_own_box(d.sub_role)
