"""Rules for the well-known situations around Normal play (seed sections 4.2.2 and 4.2.6):
Goalbox, Finder, Kickoff Play and the communication-breakdown fail-safe.

Each rule is a pure function of explicit inputs (times in s, positions in m, field frame), so
the simulator, the agent and the tests ask the same question the same way.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass, replace

from playbook.field import FieldGeometry
from playbook.records import quick

Point = tuple[float, float]

# Goalbox: "the goalie will chase the ball if the ball comes within the area of his goalbox
# extended five centimeters in all directions, while the field players will not attempt to
# chase unless the ball moves more than five centimeters into the box": a 10 cm band where
# both may go, so that someone always does.
GOALIE_BOX_MARGIN_M = 0.05
FIELD_PLAYER_BOX_MARGIN_M = 0.05
# "relatively near his goalbox": a starting value, to be tuned.
GOALIE_NEAR_MARGIN_M = 0.5
# Finder: "If no robot has seen a ball within the past five seconds".
BALL_LOST_AFTER_S = 5.0
# Fail-safe: the seed says only "a decent amount of time"; Northern Bites' later code dropped
# a silent teammate after 4-5 s.
COMM_TIMEOUT_S = 5.0


def _check_point(ball: Point) -> tuple[float, float]:
    x, y = ball
    if not (math.isfinite(x) and math.isfinite(y)):
        raise ValueError(f"ball position must be finite, got {ball}")
    return x, y


def goalie_should_chase(
    ball: Point,
    field: FieldGeometry,
    *,
    field_player_claims_chaser: bool,
    near_margin: float = GOALIE_NEAR_MARGIN_M,
) -> bool:
    """The goalie chases when the ball is in its goal box grown by 5 cm, or within
    ``near_margin`` (m) of the box while no field player claims CHASER ("effectively signaling
    that they believe the ball to be inside the goalbox")."""
    if not near_margin >= 0.0:
        raise ValueError(f"near_margin must be >= 0, got {near_margin}")
    x, y = _check_point(ball)
    box = field.region("own_goal_box")
    if box.contains(x, y, margin=GOALIE_BOX_MARGIN_M):
        return True
    return not field_player_claims_chaser and box.contains(x, y, margin=near_margin)


def field_player_may_chase(ball: Point, field: FieldGeometry) -> bool:
    """False once the ball is 5 cm or more inside the own goal box: field players stay out so
    as not to be penalised as illegal defenders."""
    x, y = _check_point(ball)
    return not field.region("own_goal_box").contains(x, y, margin=-FIELD_PLAYER_BOX_MARGIN_M)


def ball_lost(
    seconds_since_own_seen: float,
    seconds_since_reported_seen: float,
    threshold: float = BALL_LOST_AFTER_S,
) -> bool:
    """True when neither this robot nor any teammate report has had the ball for
    ``threshold`` seconds: time for the Finder formation. Each robot decides this alone, from
    whatever ball information it has processed. ``math.inf`` means never seen."""
    for name, value in (
        ("seconds_since_own_seen", seconds_since_own_seen),
        ("seconds_since_reported_seen", seconds_since_reported_seen),
        ("threshold", threshold),
    ):
        if not value >= 0.0:
            raise ValueError(f"{name} must be >= 0, got {value}")
    return min(seconds_since_own_seen, seconds_since_reported_seen) >= threshold


@quick
@dataclass(frozen=True)
class KickoffHold:
    """Kickoff Play: the roles set up before kickoff are held for ``hold_time_s`` after play
    starts at ``start_s``, or until something unexpected happens. Once dropped it stays
    dropped; the next kickoff starts a new hold. ``ended_by`` is "" while holding, then
    "time" or "event"."""

    start_s: float
    hold_time_s: float
    holding: bool = True
    ended_by: str = ""

    def __post_init__(self) -> None:
        if not (math.isfinite(self.start_s) and 0.0 <= self.hold_time_s < math.inf):
            raise ValueError(f"bad kickoff hold times: {self.start_s}, {self.hold_time_s}")
        if self.ended_by not in ("", "time", "event") or (self.ended_by == "") != self.holding:
            raise ValueError(f"inconsistent kickoff hold: {self.holding}, {self.ended_by!r}")


def update_kickoff_hold(state: KickoffHold, now_s: float, *, unexpected_event: bool) -> KickoffHold:
    """The hold after this frame. ``unexpected_event`` is the seed's "the ball goes out of
    bounds, a player is penalized, etc.", reported by whoever watches the game state."""
    if not state.holding:
        return state
    if unexpected_event:
        return replace(state, holding=False, ended_by="event")
    if now_s - state.start_s >= state.hold_time_s:
        return replace(state, holding=False, ended_by="time")
    return state


def comm_breakdown(seconds_since_any_message: float, timeout: float = COMM_TIMEOUT_S) -> bool:
    """True when nothing has been heard from any teammate for ``timeout`` seconds: the robot
    falls back to its backup position. ``math.inf`` means never heard."""
    if not (seconds_since_any_message >= 0.0 and timeout >= 0.0):
        raise ValueError(f"times must be >= 0, got {seconds_since_any_message}, {timeout}")
    return seconds_since_any_message >= timeout


# Backup positions as (fraction of the half-length measured from the own goal line, fraction
# of the half-width), so one table serves every field size. Player 1, usually the goalie, sits
# in front of the goal; the others form a central, defensive block outside the goal box and
# (on today's SPL field) outside the penalty area.
_BACKUP_FRACTIONS: dict[int, tuple[float, float]] = {
    1: (0.08, 0.0),
    2: (0.45, 0.0),
    3: (0.45, 0.45),
    4: (0.45, -0.45),
    5: (0.65, 0.22),
    6: (0.65, -0.22),
    7: (0.85, 0.0),
}
BACKUP_PLAYER_NUMBERS: tuple[int, ...] = tuple(sorted(_BACKUP_FRACTIONS))


def backup_position(player_number: int, field: FieldGeometry) -> Point:
    """The fail-safe position (x, y) of ``player_number``: defensive, in the own half and
    different for every player number, "to keep all robots from running into each other during
    a complete communications break down"."""
    try:
        along, across = _BACKUP_FRACTIONS[player_number]
    except KeyError:
        raise ValueError(
            f"no backup position for player {player_number}; known: {BACKUP_PLAYER_NUMBERS}"
        ) from None
    return (-field.half_length + along * field.half_length, across * field.half_width)


def backup_should_chase(ball: Point, field: FieldGeometry) -> bool:
    """A field player in the fail-safe still chases "balls which came into the back third of
    the field", except deep in the goal box where the Goalbox rule keeps it out."""
    x, y = _check_point(ball)
    return field.region("back_third").contains(x, y) and field_player_may_chase(ball, field)


# Beyond the seed (issue #10): in a total breakdown each field player also owns the part of
# the field nearest its backup position and chases the ball there, so that with no messages
# at all one robot still goes to the ball. A robot already chasing may keep the ball until
# another backup position is nearer to it by a margin (m). The default is none: every robot
# judges the edge on its own ball estimate, so a margin makes two robots chase whenever the
# ball is near an edge (total-breakdown, 3 min, seeds 4-5: one chaser 0.75 with 0.3 m, 0.87
# with none), while a ball dropped at an edge is taken up by the neighbour at once.
ZONE_KEEP_MARGIN_M = 0.0
# The fail-safes by name: the seed's (backup positions, clear the back third) and zones.
FAIL_SAFES = ("seed", "zones")


def zone_owner(ball: Point, players: Iterable[int], field: FieldGeometry) -> int:
    """The player whose backup position is nearest ``ball``, ties to the lower number.

    >>> from playbook.field import FIELDS
    >>> zone_owner((3.0, 0.0), [2, 3, 4], FIELDS["spl"])
    2
    """
    x, y = _check_point(ball)
    numbers = sorted(set(players))
    if not numbers:
        raise ValueError("zone_owner needs at least one player")
    return min(numbers, key=lambda n: (math.dist((x, y), backup_position(n, field)), n))


def zone_should_chase(
    number: int,
    ball: Point,
    players: Iterable[int],
    field: FieldGeometry,
    *,
    chasing: bool,
    keep_margin_m: float = ZONE_KEEP_MARGIN_M,
) -> bool:
    """The zone fail-safe: ``number`` chases when the ball lies in its zone (its backup
    position is the nearest among ``players``, the field players on the field), or when it is
    already ``chasing`` and no other backup position is nearer by ``keep_margin_m``. Never
    deep in the own goal box (the Goalbox rule)."""
    if not keep_margin_m >= 0.0:
        raise ValueError(f"keep_margin_m must be >= 0, got {keep_margin_m}")
    if not field_player_may_chase(ball, field):
        return False
    numbers = set(players) | {number}
    owner = zone_owner(ball, numbers, field)
    if owner == number:
        return True
    if not chasing:
        return False
    mine = math.dist(ball, backup_position(number, field))
    return mine <= math.dist(ball, backup_position(owner, field)) + keep_margin_m


def fail_safe_should_chase(
    kind: str,
    number: int,
    ball: Point,
    players: Iterable[int],
    field: FieldGeometry,
    *,
    chasing: bool,
    goalie: bool = False,
) -> bool:
    """Whether a field player in the fail-safe ``kind`` chases: 'seed' clears balls in the
    back third; 'zones' also owns its zone (see ``zone_should_chase``) and clears the back
    third only in its own zone, and with a goalie on the field (``goalie``) leaves it the
    ball within ``GOALIE_NEAR_MARGIN_M`` of the goal box: a goalie that hears no field
    player claim chases there (``goalie_should_chase``)."""
    if kind == "seed":
        return backup_should_chase(ball, field)
    if kind == "zones":
        x, y = _check_point(ball)
        if goalie and field.region("own_goal_box").contains(x, y, margin=GOALIE_NEAR_MARGIN_M):
            return False
        return zone_should_chase(number, ball, players, field, chasing=chasing)
    raise ValueError(f"unknown fail-safe {kind!r}; known: {', '.join(FAIL_SAFES)}")


def outside_circle(x: float, y: float, radius: float) -> Point:
    """(x, y) pushed out of the circle of ``radius`` around the centre spot, toward the own
    half when it is the centre itself."""
    d = math.hypot(x, y)
    if d >= radius:
        return (x, y)
    if d < 1e-9:
        return (-radius, 0.0)
    return (x * radius / d, y * radius / d)
