"""The binary team message: what every robot broadcasts to its teammates.

At most 128 bytes (today's SPL limit); this version (2) uses 58. Layout, little-endian with no
padding between fields beyond the spare bytes shown:

    offset  type      field
     0      char[4]   magic b"NBtm"
     4      uint8     version (1)
     5      uint8     player number (1..255)
     6      uint8     team number
     7      uint8     flags: bit 0 calling, bit 1 fallen, bit 2 ball seen, bit 3 lined up
                      (its chase time includes the lined-up bonus); others zero
     8      uint8     role code (ROLE_CODES)
     9      uint8     spare, zero
    10      uint16    sequence number
    12      float32   pose x (m), field frame
    16      float32   pose y (m)
    20      float32   pose theta (rad)
    24      float32   ball x (m), robot frame
    28      float32   ball y (m), robot frame
    32      float32   ball age (s)
    36      float32   chase time (s)
    40      float32   distance to own goal (m), the DEFENDER metric
    44      float32   walk target x (m), field frame: where the robot is heading (intention)
    48      float32   walk target y (m)
    52      float32   walk speed (m/s) it covers ground at; with the target it lets
                      teammates predict the robot between its messages
    56      uint8     formation slot index it holds (NO_SLOT: none)
    57      uint8     spare, zero

Version 2 added everything from offset 44 and the lined-up flag; version 1 packets (44
bytes) are refused as ``bad_version``.

Decoding is a trust boundary: a ``Decoder`` rejects and counts malformed, truncated, oversized,
other-team and wrong-version packets and never raises into its caller. The size is checked
before anything is copied, and values no robot can have (a pose far off every field, a
finite chase time or ball age longer than a game) make a packet malformed; an infinite chase
time or ball age still means "cannot reach" / "never seen".
"""

from __future__ import annotations

import math
import struct
from dataclasses import dataclass
from types import MappingProxyType

from playbook.field import FIELDS
from playbook.records import quick

MAGIC = b"NBtm"
VERSION = 2
MAX_PACKET_BYTES = 128
NO_SLOT = 255

_LAYOUT = struct.Struct("<4sBBBBBBH11fBB")
PACKET_BYTES = _LAYOUT.size
_HEADER = struct.Struct("<4sB")  # enough to know whose format this is

# Physical limits of a decoded packet: twice the largest field's half extent with its border
# for a pose, twice that for a distance (ball, own goal), a day for a finite time.
POSITION_LIMIT_M = 2 * max(f.half_length + f.border_strip for f in FIELDS.values())
DISTANCE_LIMIT_M = 2 * POSITION_LIMIT_M
HEADING_LIMIT_RAD = 2 * math.pi
TIME_LIMIT_S = 86_400.0  # a day: longer than any match
SPEED_LIMIT_MPS = 10.0  # far beyond any walk: a robot reporting more is not a robot

FLAG_CALLING = 0x01
FLAG_FALLEN = 0x02
FLAG_BALL_SEEN = 0x04
FLAG_LINED_UP = 0x08
_KNOWN_FLAGS = FLAG_CALLING | FLAG_FALLEN | FLAG_BALL_SEEN | FLAG_LINED_UP

# Role names are data in the playbook; the wire knows the seed's five, plus NONE (no role yet)
# and OTHER (any name a playbook adds), so the format need not change with every playbook.
ROLE_CODES: MappingProxyType[str, int] = MappingProxyType(
    {"NONE": 0, "CHASER": 1, "ATTACKER": 2, "DEFENDER": 3, "SEARCHER": 4, "GOALIE": 5, "OTHER": 6}
)
_ROLE_NAMES = {code: name for name, code in ROLE_CODES.items()}


def role_code(role: str) -> int:
    """Wire code of a role name; names the wire does not know travel as OTHER."""
    return ROLE_CODES.get(role, ROLE_CODES["OTHER"])


@quick
@dataclass(frozen=True)
class TeamMessage:
    """One robot's report. ``pose_field`` is (x m, y m, theta rad) in the field frame;
    ``ball_relative`` is (x m, y m) in the robot frame and means nothing unless ``ball_seen``.
    ``ball_age_s`` and ``chase_time_s`` may be ``math.inf`` (never seen / cannot reach).
    ``target_field`` (m, field frame) and ``walk_speed_mps`` are where the robot walks and how
    fast (its pose when it stands); ``lined_up``: its chase time includes the lined-up bonus;
    ``slot``: the formation slot index it holds, ``NO_SLOT`` for none."""

    player_number: int
    team: int
    pose_field: tuple[float, float, float]
    ball_relative: tuple[float, float]
    ball_age_s: float
    ball_seen: bool
    chase_time_s: float
    distance_to_own_goal_m: float
    role: str
    calling: bool
    fallen: bool
    sequence: int = 0
    target_field: tuple[float, float] | None = None
    walk_speed_mps: float = 0.0
    lined_up: bool = False
    slot: int = NO_SLOT

    def __post_init__(self) -> None:
        problem = _problem(self)
        if problem:
            raise ValueError(problem)


def _problem(msg: TeamMessage) -> str:
    """Why ``msg`` cannot be a valid message, or "" when it can."""
    if not 1 <= msg.player_number <= 255:
        return f"player_number must be in 1..255, got {msg.player_number}"
    if not 0 <= msg.team <= 255:
        return f"team must be in 0..255, got {msg.team}"
    if not 0 <= msg.sequence <= 0xFFFF:
        return f"sequence must be in 0..65535, got {msg.sequence}"
    if len(msg.pose_field) != 3 or len(msg.ball_relative) != 2:
        return "pose_field needs 3 values and ball_relative 2"
    finite = (*msg.pose_field, *msg.ball_relative, msg.distance_to_own_goal_m)
    if not all(math.isfinite(v) for v in finite):
        return "pose, ball and distance to own goal must be finite"
    if not (
        msg.ball_age_s >= 0.0 and msg.chase_time_s >= 0.0 and msg.distance_to_own_goal_m >= 0.0
    ):
        return "ball age, chase time and distance to own goal must be >= 0"
    if msg.target_field is not None and not (
        len(msg.target_field) == 2 and all(math.isfinite(v) for v in msg.target_field)
    ):
        return "target_field needs 2 finite values"
    if not 0.0 <= msg.walk_speed_mps < math.inf:
        return f"walk_speed_mps must be finite and >= 0, got {msg.walk_speed_mps}"
    if not 0 <= msg.slot <= NO_SLOT:
        return f"slot must be in 0..{NO_SLOT}, got {msg.slot}"
    return ""


def encode(msg: TeamMessage) -> bytes:
    """The packet for ``msg``. Floats travel as float32; ValueError if one does not fit."""
    flags = (
        (FLAG_CALLING if msg.calling else 0)
        | (FLAG_FALLEN if msg.fallen else 0)
        | (FLAG_BALL_SEEN if msg.ball_seen else 0)
        | (FLAG_LINED_UP if msg.lined_up else 0)
    )
    target = msg.target_field if msg.target_field is not None else msg.pose_field[:2]
    try:
        return _LAYOUT.pack(
            MAGIC,
            VERSION,
            msg.player_number,
            msg.team,
            flags,
            role_code(msg.role),
            0,
            msg.sequence,
            *msg.pose_field,
            *msg.ball_relative,
            msg.ball_age_s,
            msg.chase_time_s,
            msg.distance_to_own_goal_m,
            *target,
            msg.walk_speed_mps,
            msg.slot,
            0,
        )
    except (OverflowError, struct.error) as exc:
        raise ValueError(f"message does not fit the wire format: {exc}") from exc


@dataclass(frozen=True)
class DecoderStats:
    """How many packets a ``Decoder`` accepted and rejected, by reason."""

    ok: int = 0
    malformed: int = 0
    truncated: int = 0
    oversized: int = 0
    other_team: int = 0
    bad_version: int = 0

    @property
    def rejected(self) -> int:
        return self.malformed + self.truncated + self.oversized + self.other_team + self.bad_version


_REASONS = ("ok", "malformed", "truncated", "oversized", "other_team", "bad_version")


class Decoder:
    """Turns packets into ``TeamMessage``s, counting every rejection."""

    def __init__(self) -> None:
        self._counts = dict.fromkeys(_REASONS, 0)

    @property
    def stats(self) -> DecoderStats:
        return DecoderStats(**self._counts)

    def decode(self, data: bytes, *, team: int) -> TeamMessage | None:
        """The message in ``data`` if it is a well-formed packet of ``team``, else None."""
        try:
            reason, msg = _parse(data, team)
        except Exception:  # a trust boundary: whatever slipped past the checks is garbage
            reason, msg = "malformed", None
        self._counts[reason] += 1
        return msg


def _physical(*v: float) -> bool:
    """Whether the packet's numbers are ones a robot on a field can send."""
    px, py, pt, bx, by, age, chase, dist = v
    if max(abs(px), abs(py)) > POSITION_LIMIT_M or abs(pt) > HEADING_LIMIT_RAD:
        return False
    if max(abs(bx), abs(by), dist) > DISTANCE_LIMIT_M:
        return False
    return all(t == math.inf or t <= TIME_LIMIT_S for t in (age, chase))


def _parse(data: bytes, team: int) -> tuple[str, TeamMessage | None]:
    if not isinstance(data, bytes | bytearray | memoryview):
        return "malformed", None
    size = data.nbytes if isinstance(data, memoryview) else len(data)
    if size > MAX_PACKET_BYTES:  # before any copy: a huge buffer costs nothing
        return "oversized", None
    data = bytes(data)
    if len(data) < _HEADER.size:
        # A short prefix of our own header is a cut packet; anything else is noise.
        return ("truncated" if (MAGIC + bytes([VERSION])).startswith(data) else "malformed"), None
    magic, version = _HEADER.unpack_from(data)
    if magic != MAGIC:
        return "malformed", None
    if version != VERSION:
        return "bad_version", None
    if len(data) < PACKET_BYTES:
        return "truncated", None
    if len(data) > PACKET_BYTES:
        return "malformed", None
    fields = _LAYOUT.unpack(data)
    player, sender_team, flags, code, spare, sequence = fields[2:8]
    px, py, pt, bx, by, age, chase, dist = fields[8:16]
    tx, ty, speed, slot, spare2 = fields[16:]
    if sender_team != team:
        return "other_team", None
    if flags & ~_KNOWN_FLAGS or spare != 0 or code not in _ROLE_NAMES or player == 0:
        return "malformed", None
    if spare2 != 0 or any(math.isnan(v) for v in (tx, ty, speed)):
        return "malformed", None
    if any(math.isnan(v) for v in (px, py, pt, bx, by, age, chase, dist)):
        return "malformed", None
    if not _physical(px, py, pt, bx, by, age, chase, dist):
        return "malformed", None
    if max(abs(tx), abs(ty)) > POSITION_LIMIT_M or not 0.0 <= speed <= SPEED_LIMIT_MPS:
        return "malformed", None
    try:
        msg = TeamMessage(
            player_number=player,
            team=sender_team,
            pose_field=(px, py, pt),
            ball_relative=(bx, by),
            ball_age_s=age,
            ball_seen=bool(flags & FLAG_BALL_SEEN),
            chase_time_s=chase,
            distance_to_own_goal_m=dist,
            role=_ROLE_NAMES[code],
            calling=bool(flags & FLAG_CALLING),
            fallen=bool(flags & FLAG_FALLEN),
            sequence=sequence,
            target_field=(tx, ty),
            walk_speed_mps=speed,
            lined_up=bool(flags & FLAG_LINED_UP),
            slot=slot,
        )
    except ValueError:  # in range for the wire, out of range for a message (inf pose, ...)
        return "malformed", None
    return "ok", msg
