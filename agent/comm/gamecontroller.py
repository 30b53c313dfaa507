"""The SPL GameController's wire formats: ``RoboCupGameControlData`` version 15 (what the
GameController broadcasts on UDP 3838 at 2 Hz) and the version 4 return packet ``RGrt`` (what
a robot answers on UDP 3939).

Layouts (DESIGN.md), little-endian, natural C alignment, no padding:

    RoboCupGameControlData (118 bytes)          TeamInfo (50 bytes)
     0 char[4] header "RGme"                      0 uint8  teamNumber
     4 uint8   version (15)                       1 uint8  fieldPlayerColour
     5 uint8   packetNumber                       2 uint8  goalkeeperColour
     6 uint8   playersPerTeam                     3 uint8  goalkeeper (player number)
     7 uint8   competitionPhase                   4 uint8  score
     8 uint8   competitionType                    5 uint8  penaltyShot
     9 uint8   gamePhase                          6 uint16 singleShots (bit per shot)
    10 uint8   state                              8 uint16 messageBudget
    11 uint8   setPlay                           10 RobotInfo players[20]
    12 uint8   firstHalf                             (uint8 penalty, uint8 secsTillUnpenalised)
    13 uint8   kickingTeam (a team number)
    14 int16   secsRemaining
    16 int16   secondaryTime
    18 TeamInfo teams[2]

    RoboCupGameControlReturnData (32 bytes)
     0 char[4] header "RGrt"; 4 uint8 version (4); 5 uint8 playerNum; 6 uint8 teamNum;
     7 uint8 fallen; 8 float pose[3] (mm, mm, rad); 20 float ballAge (s, -1: never seen);
    24 float ball[2] (mm, robot frame)

``decode`` raises ``PacketError`` (a ``ValueError``) for anything else, the monitors' "RGTD"
packets among them; ``Receiver`` is the robot's side of that: it counts and drops what
``decode`` refuses and never raises.
"""

from __future__ import annotations

import enum
import math
import struct
from dataclasses import dataclass, field

HEADER = b"RGme"
MONITOR_HEADER = b"RGTD"  # the same port carries these for monitors, never for robots
VERSION = 15
RETURN_HEADER = b"RGrt"
RETURN_VERSION = 4
GAMECONTROLLER_PORT = 3838
RETURN_PORT = 3939
MAX_PLAYERS = 20

_GAME = struct.Struct("<4sBBBBBBBBBBhh")
_TEAM = struct.Struct("<BBBBBBHH")
_ROBOT = struct.Struct("<BB")
_RETURN = struct.Struct("<4sBBBB3ff2f")
TEAM_BYTES = _TEAM.size + MAX_PLAYERS * _ROBOT.size
PACKET_BYTES = _GAME.size + 2 * TEAM_BYTES
RETURN_BYTES = _RETURN.size
assert (PACKET_BYTES, TEAM_BYTES, RETURN_BYTES) == (118, 50, 32)


class PacketError(ValueError):
    """A packet that is not a version 15 RoboCupGameControlData (or version 4 return)."""


class State(enum.IntEnum):
    INITIAL = 0
    READY = 1
    SET = 2
    PLAYING = 3
    FINISHED = 4


class SetPlay(enum.IntEnum):
    NONE = 0
    GOAL_KICK = 1
    PUSHING_FREE_KICK = 2
    CORNER_KICK = 3
    KICK_IN = 4
    PENALTY_KICK = 5


class Penalty(enum.IntEnum):
    NONE = 0
    ILLEGAL_BALL_CONTACT = 1
    PLAYER_PUSHING = 2
    ILLEGAL_MOTION_IN_SET = 3
    INACTIVE_PLAYER = 4
    ILLEGAL_POSITION = 5
    LEAVING_THE_FIELD = 6
    REQUEST_FOR_PICKUP = 7
    LOCAL_GAME_STUCK = 8
    ILLEGAL_POSITION_IN_SET = 9
    PLAYER_STANCE = 10
    SUBSTITUTE = 14
    MANUAL = 15


class GamePhase(enum.IntEnum):
    NORMAL = 0
    PENALTYSHOOT = 1
    OVERTIME = 2
    TIMEOUT = 3


class CompetitionPhase(enum.IntEnum):
    ROUNDROBIN = 0
    PLAYOFF = 1


class CompetitionType(enum.IntEnum):
    NORMAL = 0
    CHALLENGE = 1  # renamed over the years within v15


@dataclass(frozen=True)
class RobotInfo:
    penalty: Penalty = Penalty.NONE
    secs_till_unpenalised: int = 0


def _players() -> tuple[RobotInfo, ...]:
    return (RobotInfo(),) * MAX_PLAYERS


@dataclass(frozen=True)
class TeamInfo:
    team_number: int
    score: int = 0
    message_budget: int = 0
    players: tuple[RobotInfo, ...] = field(default_factory=_players)
    field_player_colour: int = 0
    goalkeeper_colour: int = 0
    goalkeeper: int = 1
    penalty_shot: int = 0
    single_shots: int = 0

    def player(self, number: int) -> RobotInfo:
        """The robot with player ``number`` (1-based)."""
        return self.players[number - 1]


@dataclass(frozen=True)
class GameControlData:
    teams: tuple[TeamInfo, TeamInfo]
    state: State = State.INITIAL
    secs_remaining: int = 600
    kicking_team: int = 0
    first_half: bool = True
    set_play: SetPlay = SetPlay.NONE
    game_phase: GamePhase = GamePhase.NORMAL
    packet_number: int = 0
    players_per_team: int = 5
    competition_phase: CompetitionPhase = CompetitionPhase.ROUNDROBIN
    competition_type: CompetitionType = CompetitionType.NORMAL
    secondary_time: int = 0

    def team(self, team_number: int) -> TeamInfo | None:
        """The TeamInfo of ``team_number``, or None when this game is not that team's."""
        for t in self.teams:
            if t.team_number == team_number:
                return t
        return None


def _enum(kind: type[enum.IntEnum], value: int, what: str) -> enum.IntEnum:
    try:
        return kind(value)
    except ValueError:
        raise PacketError(f"unknown {what} code {value}") from None


def decode(data: bytes) -> GameControlData:
    """The GameControlData in ``data``; PacketError for a wrong header, version or size, or
    a code no enum knows."""
    if not isinstance(data, bytes | bytearray | memoryview):
        raise PacketError(f"expected bytes, got {type(data).__name__}")
    data = bytes(data)
    head = data[:4]
    if head == MONITOR_HEADER:
        raise PacketError("a monitor packet (header 'RGTD'), not for robots")
    if head != HEADER:
        raise PacketError(f"wrong header {head!r}; expected {HEADER!r}")
    if len(data) < 5 or data[4] != VERSION:
        got = data[4] if len(data) >= 5 else "none"
        raise PacketError(f"wrong version {got}; expected {VERSION}")
    if len(data) != PACKET_BYTES:
        raise PacketError(f"wrong size {len(data)} bytes; expected {PACKET_BYTES}")
    (_, _, number, per_team, comp_phase, comp_type, phase, state, set_play, first_half,
     kicking, secs, secondary) = _GAME.unpack_from(data, 0)  # fmt: skip
    if first_half not in (0, 1):
        raise PacketError(f"firstHalf must be 0 or 1, got {first_half}")
    teams = tuple(_team(data, _GAME.size + i * TEAM_BYTES) for i in (0, 1))
    return GameControlData(
        teams=teams,  # type: ignore[arg-type]
        state=_enum(State, state, "state"),
        secs_remaining=secs,
        kicking_team=kicking,
        first_half=bool(first_half),
        set_play=_enum(SetPlay, set_play, "set play"),
        game_phase=_enum(GamePhase, phase, "game phase"),
        packet_number=number,
        players_per_team=per_team,
        competition_phase=_enum(CompetitionPhase, comp_phase, "competition phase"),
        competition_type=_enum(CompetitionType, comp_type, "competition type"),
        secondary_time=secondary,
    )


def _team(data: bytes, at: int) -> TeamInfo:
    number, fp_colour, gk_colour, goalkeeper, score, shot, shots, budget = _TEAM.unpack_from(
        data, at
    )
    players = []
    for i in range(MAX_PLAYERS):
        penalty, secs = _ROBOT.unpack_from(data, at + _TEAM.size + i * _ROBOT.size)
        players.append(RobotInfo(_enum(Penalty, penalty, "penalty"), secs))
    return TeamInfo(
        team_number=number, score=score, message_budget=budget, players=tuple(players),
        field_player_colour=fp_colour, goalkeeper_colour=gk_colour, goalkeeper=goalkeeper,
        penalty_shot=shot, single_shots=shots,
    )  # fmt: skip


def encode(g: GameControlData) -> bytes:
    """The 118-byte packet of ``g`` (what the project's GameController sends); ValueError
    when a field does not fit its type."""
    if len(g.teams) != 2:
        raise ValueError("a game has exactly two teams")
    try:
        out = [
            _GAME.pack(
                HEADER, VERSION, g.packet_number, g.players_per_team, g.competition_phase,
                g.competition_type, g.game_phase, g.state, g.set_play, int(g.first_half),
                g.kicking_team, g.secs_remaining, g.secondary_time,
            )
        ]  # fmt: skip
        for t in g.teams:
            if len(t.players) != MAX_PLAYERS:
                raise ValueError(f"a team carries {MAX_PLAYERS} RobotInfo, got {len(t.players)}")
            out.append(
                _TEAM.pack(
                    t.team_number, t.field_player_colour, t.goalkeeper_colour, t.goalkeeper,
                    t.score, t.penalty_shot, t.single_shots, t.message_budget,
                )
            )  # fmt: skip
            out.extend(_ROBOT.pack(p.penalty, p.secs_till_unpenalised) for p in t.players)
    except struct.error as exc:
        raise ValueError(f"a field does not fit its wire type: {exc}") from None
    return b"".join(out)


# -- the return packet ---------------------------------------------------------------------------


@dataclass(frozen=True)
class ReturnData:
    """A robot's answer, in SI units: pose (m, m, rad, field frame), ball_age (s, None when
    never seen), ball (m, robot frame)."""

    player: int
    team: int
    fallen: bool
    pose: tuple[float, float, float]
    ball_age: float | None
    ball: tuple[float, float]


def encode_return(
    player: int,
    team: int,
    *,
    fallen: bool,
    pose: tuple[float, float, float],
    ball_age: float | None,
    ball: tuple[float, float],
) -> bytes:
    """The 32-byte RGrt packet. Metres become millimetres on the wire; a ball never seen
    (``ball_age`` None or infinite) travels as ballAge -1."""
    age = -1.0 if ball_age is None or not math.isfinite(ball_age) else float(ball_age)
    x, y, h = pose
    try:
        return _RETURN.pack(
            RETURN_HEADER, RETURN_VERSION, player, team, int(bool(fallen)),
            x * 1000.0, y * 1000.0, h, age, ball[0] * 1000.0, ball[1] * 1000.0,
        )  # fmt: skip
    except struct.error as exc:
        raise ValueError(f"a field does not fit its wire type: {exc}") from None


def decode_return(data: bytes) -> ReturnData:
    """The ReturnData in ``data``; PacketError when it is not a version 4 RGrt packet."""
    data = bytes(data)
    if data[:4] != RETURN_HEADER:
        raise PacketError(f"wrong header {data[:4]!r}; expected {RETURN_HEADER!r}")
    if len(data) < 5 or data[4] != RETURN_VERSION:
        raise PacketError(f"wrong return version; expected {RETURN_VERSION}")
    if len(data) != RETURN_BYTES:
        raise PacketError(f"wrong size {len(data)} bytes; expected {RETURN_BYTES}")
    _, _, player, team, fallen, x, y, h, age, bx, by = _RETURN.unpack(data)
    return ReturnData(
        player, team, bool(fallen), (x / 1000.0, y / 1000.0, h),
        None if age < 0 else age, (bx / 1000.0, by / 1000.0),
    )  # fmt: skip


class Receiver:
    """The robot's side of port 3838: ``feed`` each datagram; the newest valid packet of the
    robot's own game is ``latest``; refused packets are counted by reason, never raised."""

    def __init__(self, team_number: int) -> None:
        self.team_number = team_number
        self.latest: GameControlData | None = None
        self.accepted = 0
        self.refused: dict[str, int] = {}

    def feed(self, data: bytes) -> GameControlData | None:
        try:
            g = decode(data)
        except PacketError as exc:
            reason = str(exc).split(" ", 2)[:2]
            key = " ".join(reason)
            self.refused[key] = self.refused.get(key, 0) + 1
            return None
        if g.team(self.team_number) is None:
            self.refused["other game"] = self.refused.get("other game", 0) + 1
            return None
        self.latest = g
        self.accepted += 1
        return g
