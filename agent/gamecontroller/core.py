"""The project's GameController, the referee's side: game states, kick-off, halves, goals,
penalties with their timers and each team's message budget, as a pure state machine over a
clock the caller advances (wall time from the terminal, simulated time inside a match).

Commands (the terminal's words): ``start`` (a half begins, INITIAL), ``ready``, ``set``,
``play``, ``penalise N [TEAM [KIND [SECONDS]]]``, ``unpenalise N [TEAM]``, ``goal [TEAM]``, ``finish``. TEAM is
a team number and defaults to the first team. What ``data()`` returns is what goes on the wire.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from agent.comm.gamecontroller import (
    MAX_PLAYERS,
    GameControlData,
    Penalty,
    RobotInfo,
    State,
    TeamInfo,
)

#: SPL: 1200 messages per team and game, counted in Ready, Set and Playing (DESIGN.md).
DEFAULT_BUDGET = 1200
COUNTED_STATES = frozenset((State.READY, State.SET, State.PLAYING))
COMMANDS = ("start", "ready", "set", "play", "penalise", "unpenalise", "goal", "finish")


class CommandError(ValueError):
    """A command the GameController does not know, or cannot carry out in this state."""


@dataclass(frozen=True)
class GCConfig:
    """teams: the two team numbers, the first kicks off the first half. half_seconds: a
    half's playing time. penalty_seconds: how long a penalised robot stays off.
    penalties_expire: False when a referee outside (a simulated match's) lets every robot
    back itself, ``unpenalise``; its own timer can run out a frame earlier, or before a
    penalty it extended."""

    teams: tuple[int, int] = (1, 2)
    players_per_team: int = 5
    half_seconds: int = 600
    penalty_seconds: int = 45
    budget: int = DEFAULT_BUDGET
    penalties_expire: bool = True

    def __post_init__(self) -> None:
        if len(self.teams) != 2 or self.teams[0] == self.teams[1]:
            raise ValueError(f"two different team numbers, got {self.teams}")
        if not 1 <= self.players_per_team <= MAX_PLAYERS:
            raise ValueError(f"players_per_team must be in 1..{MAX_PLAYERS}")


class GameControllerCore:
    def __init__(self, config: GCConfig = GCConfig()) -> None:
        self.config = config
        self.state = State.INITIAL
        self.first_half = True
        self.secs_remaining = float(config.half_seconds)
        self.kicking = 0  # index of the team that kicks off
        self.score = [0, 0]
        self.budget = [config.budget, config.budget]
        self.counted = [0, 0]  # messages heard per team, counted or not
        self.penalties: dict[tuple[int, int], tuple[Penalty, float]] = {}  # -> (kind, until)
        self.packet_number = 0
        self.now = 0.0

    # -- time -------------------------------------------------------------------------------------

    def advance(self, now: float) -> None:
        """Move the clock to ``now`` (s): the game clock runs in PLAYING; a half ends when
        it reaches zero; penalties run out."""
        dt = max(0.0, now - self.now)
        self.now = now
        if self.state is State.PLAYING:
            self.secs_remaining = max(0.0, self.secs_remaining - dt)
            if self.secs_remaining <= 0.0:
                self._finish()
        if not self.config.penalties_expire:
            return
        for key, (_, until) in list(self.penalties.items()):
            if until <= now:
                del self.penalties[key]

    def count_message(self, team_number: int) -> None:
        """A team packet heard on ``team_number``'s port."""
        i = self._team_index(team_number)
        self.counted[i] += 1
        if self.state in COUNTED_STATES:
            self.budget[i] = max(0, self.budget[i] - 1)

    # -- commands ---------------------------------------------------------------------------------

    def command(self, line: str) -> str:
        """Carry out one terminal command; returns what happened, CommandError if it cannot."""
        words = line.split()
        if not words:
            raise CommandError("empty command")
        verb, args = words[0].lower(), words[1:]
        handler = getattr(self, f"_cmd_{verb}", None)
        if verb not in COMMANDS or handler is None:
            raise CommandError(f"unknown command {verb!r}; known: {', '.join(COMMANDS)}")
        return handler(args)

    def _cmd_start(self, args: list[str]) -> str:
        if self.state is State.FINISHED:
            if not self.first_half:
                raise CommandError("the game is over")
            self.first_half = False
            self.kicking = 1  # the other team kicks off the second half
        elif self.state is not State.INITIAL:
            raise CommandError("start begins a half; finish the one being played first")
        self.state = State.INITIAL
        self.secs_remaining = float(self.config.half_seconds)
        return f"{'first' if self.first_half else 'second'} half: INITIAL"

    def _cmd_ready(self, args: list[str]) -> str:
        return self._to(State.READY, (State.INITIAL, State.SET, State.PLAYING))

    def _cmd_set(self, args: list[str]) -> str:
        return self._to(State.SET, (State.READY, State.INITIAL))

    def _cmd_play(self, args: list[str]) -> str:
        return self._to(State.PLAYING, (State.SET,))

    def _cmd_finish(self, args: list[str]) -> str:
        if self.state is State.FINISHED:
            raise CommandError("already FINISHED")
        self._finish()
        return "FINISHED"

    def _cmd_goal(self, args: list[str]) -> str:
        if self.state is not State.PLAYING:
            raise CommandError("a goal counts only in PLAYING")
        i = self._team_arg(args, 0)
        self.score[i] += 1
        self.kicking = 1 - i  # the team scored against kicks off
        self.state = State.READY
        return f"goal for team {self.config.teams[i]}: {self.score[0]}:{self.score[1]}, READY"

    def _cmd_penalise(self, args: list[str]) -> str:
        player, i = self._player_args(args)
        kind = Penalty.MANUAL
        if len(args) > 2:
            try:
                kind = Penalty[args[2].upper()]
            except KeyError:
                known = ", ".join(p.name for p in Penalty if p is not Penalty.NONE)
                raise CommandError(f"unknown penalty {args[2]!r}; known: {known}") from None
        seconds = float(self.config.penalty_seconds)
        if len(args) > 3:
            try:
                seconds = float(args[3])
            except ValueError:
                seconds = math.nan
            if not 0.0 < seconds < math.inf:
                raise CommandError(f"penalty seconds must be a number > 0, got {args[3]!r}")
        self.penalties[(i, player)] = (kind, self.now + seconds)
        return f"team {self.config.teams[i]} player {player} penalised for {seconds:g} s"

    def _cmd_unpenalise(self, args: list[str]) -> str:
        player, i = self._player_args(args)
        if self.penalties.pop((i, player), None) is None:
            raise CommandError(f"team {self.config.teams[i]} player {player} is not penalised")
        return f"team {self.config.teams[i]} player {player} back"

    def _to(self, state: State, sources: tuple[State, ...]) -> str:
        if self.state not in sources:
            names = ", ".join(s.name for s in sources)
            raise CommandError(f"{state.name} follows {names}, not {self.state.name}")
        self.state = state
        return state.name

    def _finish(self) -> None:
        self.state = State.FINISHED
        self.penalties.clear()

    def _player_args(self, args: list[str]) -> tuple[int, int]:
        if not args:
            raise CommandError("which player? e.g. 'penalise 3' or 'penalise 3 17'")
        try:
            player = int(args[0])
        except ValueError:
            raise CommandError(f"player must be a number, got {args[0]!r}") from None
        if not 1 <= player <= self.config.players_per_team:
            raise CommandError(f"player must be in 1..{self.config.players_per_team}")
        return player, self._team_arg(args[1:], 0)

    def _team_arg(self, args: list[str], default: int) -> int:
        if not args:
            return default
        try:
            return self._team_index(int(args[0]))
        except ValueError:
            raise CommandError(
                f"team must be one of {self.config.teams[0]}, {self.config.teams[1]}; got {args[0]!r}"
            ) from None

    def _team_index(self, team_number: int) -> int:
        if team_number not in self.config.teams:
            raise ValueError(f"not a team of this game: {team_number}")
        return self.config.teams.index(team_number)

    def sync(self, state: State, kicking_team: int, score: tuple[int, int], secs: float) -> None:
        """Take the game as a referee outside decided it (a simulated match's): state,
        kick-off team number, score and the time left, without the terminal's rules."""
        self.state = state
        self.kicking = self._team_index(kicking_team)
        self.score = [int(score[0]), int(score[1])]
        self.secs_remaining = max(0.0, float(secs))

    # -- the packet -------------------------------------------------------------------------------

    def data(self) -> GameControlData:
        """The next packet's content (each call numbers a new packet)."""
        self.packet_number = (self.packet_number + 1) % 256
        teams = tuple(self._team_info(i) for i in (0, 1))
        return GameControlData(
            teams=teams,  # type: ignore[arg-type]
            state=self.state,
            secs_remaining=int(math.ceil(self.secs_remaining)),
            kicking_team=self.config.teams[self.kicking],
            first_half=self.first_half,
            packet_number=self.packet_number,
            players_per_team=self.config.players_per_team,
        )

    def _team_info(self, i: int) -> TeamInfo:
        players = []
        for n in range(1, MAX_PLAYERS + 1):
            pen = self.penalties.get((i, n))
            if pen is None:
                players.append(RobotInfo())
            else:
                left = max(0, int(math.ceil(pen[1] - self.now)))
                players.append(RobotInfo(pen[0], min(left, 255)))
        return TeamInfo(
            team_number=self.config.teams[i], score=self.score[i],
            message_budget=min(self.budget[i], 0xFFFF), players=tuple(players),
        )  # fmt: skip
