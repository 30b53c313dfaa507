"""Compiled copies of ``coordination.situational``'s rules.

A field is ``pack_field(FieldGeometry)``: float64 ``[half_length, half_width, own goal box
x_min, y_min, x_max, y_max, back third x_min, y_min, x_max, y_max, centre_circle_diameter,
backup x, y of player 0 .. 7]`` (``F_HALF_LENGTH``, ``F_HALF_WIDTH``, ``F_BOX`` (4),
``F_BACK_THIRD`` (4), ``F_CIRCLE``, ``F_BACKUP`` + 2 * number (NaN: no backup position)).
Fail-safe kinds are ``coordination.fast.codes.FAIL_SAFE_CODES``; a hold's ``ended_by`` is
``codes.HOLD_ENDED_CODES``. ``players``: an int64 array of player numbers.

Kernels (ValueError as the reference for non-finite balls, bad margins or times, unknown
player numbers or kinds):

- ``rect_contains(field, at, x, y, margin) -> bool``: ``Rect.contains`` of the rectangle at
  index ``at`` (``F_BOX``, ``F_BACK_THIRD``).
- ``goalie_should_chase(bx, by, field, field_player_claims_chaser, near_margin) -> bool``
- ``field_player_may_chase(bx, by, field) -> bool``
- ``backup_position(number, field) -> (x, y)``
- ``backup_should_chase(bx, by, field) -> bool``
- ``zone_owner(bx, by, players, field) -> int``
- ``zone_should_chase(number, bx, by, players, field, chasing, keep_margin_m) -> bool``
- ``fail_safe_should_chase(kind, number, bx, by, players, field, chasing, goalie) -> bool``
- ``outside_circle(x, y, radius) -> (x, y)``
- ``comm_breakdown(seconds_since_any_message, timeout) -> bool``
- ``update_kickoff_hold(start_s, hold_time_s, holding, ended_by, now_s, unexpected_event)
  -> (holding, ended_by)``
"""

from __future__ import annotations

import math

import numpy as np

from coordination.fast import codes, jit
from coordination.fast.mathops import dist2, hypot
from coordination.situational import (
    BACKUP_PLAYER_NUMBERS,
    FIELD_PLAYER_BOX_MARGIN_M,
    GOALIE_BOX_MARGIN_M,
    GOALIE_NEAR_MARGIN_M,
    ZONE_KEEP_MARGIN_M,
)
from coordination.situational import backup_position as _ref_backup_position
from playbook.field import FieldGeometry

F_HALF_LENGTH, F_HALF_WIDTH, F_BOX, F_BACK_THIRD, F_CIRCLE, F_BACKUP = 0, 1, 2, 6, 10, 11
N_FIELD = F_BACKUP + 16
_SEED_KIND, _ZONES_KIND = codes.FAIL_SAFE_SEED, codes.FAIL_SAFE_ZONES
_HOLD_TIME, _HOLD_EVENT = codes.HOLD_ENDED_CODES["time"], codes.HOLD_ENDED_CODES["event"]


def pack_field(field: FieldGeometry) -> np.ndarray:
    out = np.full(N_FIELD, np.nan)
    out[F_HALF_LENGTH], out[F_HALF_WIDTH] = field.half_length, field.half_width
    for at, name in ((F_BOX, "own_goal_box"), (F_BACK_THIRD, "back_third")):
        r = field.region(name)
        out[at : at + 4] = (r.x_min, r.y_min, r.x_max, r.y_max)
    out[F_CIRCLE] = field.centre_circle_diameter
    for n in BACKUP_PLAYER_NUMBERS:
        out[F_BACKUP + 2 * n : F_BACKUP + 2 * n + 2] = _ref_backup_position(n, field)
    return out


@jit
def rect_contains(field: np.ndarray, at: int, x: float, y: float, margin: float) -> bool:
    """``playbook.field.Rect.contains`` of the rectangle packed at ``field[at:at + 4]``."""
    return (
        field[at] - margin <= x <= field[at + 2] + margin
        and field[at + 1] - margin <= y <= field[at + 3] + margin
    )


@jit
def _check_point(x: float, y: float) -> None:
    if not (math.isfinite(x) and math.isfinite(y)):
        raise ValueError("ball position must be finite")


@jit
def goalie_should_chase(
    bx: float, by: float, field: np.ndarray, field_player_claims_chaser: bool,
    near_margin: float = GOALIE_NEAR_MARGIN_M,
) -> bool:  # fmt: skip
    """``coordination.situational.goalie_should_chase``."""
    if not near_margin >= 0.0:
        raise ValueError("near_margin must be >= 0")
    _check_point(bx, by)
    if rect_contains(field, F_BOX, bx, by, GOALIE_BOX_MARGIN_M):
        return True
    return not field_player_claims_chaser and rect_contains(field, F_BOX, bx, by, near_margin)


@jit
def field_player_may_chase(bx: float, by: float, field: np.ndarray) -> bool:
    """``coordination.situational.field_player_may_chase``."""
    _check_point(bx, by)
    return not rect_contains(field, F_BOX, bx, by, -FIELD_PLAYER_BOX_MARGIN_M)


@jit
def backup_position(number: int, field: np.ndarray) -> tuple[float, float]:
    """``coordination.situational.backup_position`` (as packed by ``pack_field``)."""
    if not 0 <= number < 8 or math.isnan(field[F_BACKUP + 2 * number]):
        raise ValueError("no backup position for this player number")
    return field[F_BACKUP + 2 * number], field[F_BACKUP + 2 * number + 1]


@jit
def backup_should_chase(bx: float, by: float, field: np.ndarray) -> bool:
    """``coordination.situational.backup_should_chase``."""
    _check_point(bx, by)
    return rect_contains(field, F_BACK_THIRD, bx, by, 0.0) and field_player_may_chase(bx, by, field)


@jit
def _zone_owner(bx: float, by: float, players: np.ndarray, extra: int, field: np.ndarray) -> int:
    """``zone_owner`` among ``players`` and ``extra`` (-1: none). The least (distance,
    number) over the list is the least over its set: repeats change nothing."""
    best = -1
    best_d = math.inf
    for i in range(players.shape[0] + (1 if extra >= 0 else 0)):
        n = players[i] if i < players.shape[0] else extra
        px, py = backup_position(n, field)
        d = dist2(bx, by, px, py)
        if best < 0 or d < best_d or (d == best_d and n < best):
            best, best_d = n, d
    return best


@jit
def zone_owner(bx: float, by: float, players: np.ndarray, field: np.ndarray) -> int:
    """``coordination.situational.zone_owner``: nearest backup position, ties to the lower
    number."""
    _check_point(bx, by)
    if players.shape[0] == 0:
        raise ValueError("zone_owner needs at least one player")
    return _zone_owner(bx, by, players, -1, field)


@jit
def zone_should_chase(
    number: int, bx: float, by: float, players: np.ndarray, field: np.ndarray, chasing: bool,
    keep_margin_m: float = ZONE_KEEP_MARGIN_M,
) -> bool:  # fmt: skip
    """``coordination.situational.zone_should_chase``."""
    if not keep_margin_m >= 0.0:
        raise ValueError("keep_margin_m must be >= 0")
    if not field_player_may_chase(bx, by, field):
        return False
    owner = _zone_owner(bx, by, players, number, field)
    if owner == number:
        return True
    if not chasing:
        return False
    mx, my = backup_position(number, field)
    ox, oy = backup_position(owner, field)
    return dist2(bx, by, mx, my) <= dist2(bx, by, ox, oy) + keep_margin_m


@jit
def fail_safe_should_chase(
    kind: int, number: int, bx: float, by: float, players: np.ndarray, field: np.ndarray,
    chasing: bool, goalie: bool,
) -> bool:  # fmt: skip
    """``coordination.situational.fail_safe_should_chase`` (``kind``: a fail-safe code)."""
    if kind == _SEED_KIND:
        return backup_should_chase(bx, by, field)
    if kind == _ZONES_KIND:
        _check_point(bx, by)
        if goalie and rect_contains(field, F_BOX, bx, by, GOALIE_NEAR_MARGIN_M):
            return False
        return zone_should_chase(number, bx, by, players, field, chasing, ZONE_KEEP_MARGIN_M)
    raise ValueError("unknown fail-safe")


@jit
def outside_circle(x: float, y: float, radius: float) -> tuple[float, float]:
    """``coordination.situational.outside_circle``."""
    d = hypot(x, y)
    if d >= radius:
        return (x, y)
    if d < 1e-9:
        return (-radius, 0.0)
    return (x * radius / d, y * radius / d)


@jit
def comm_breakdown(seconds_since_any_message: float, timeout: float) -> bool:
    """``coordination.situational.comm_breakdown``."""
    if not (seconds_since_any_message >= 0.0 and timeout >= 0.0):
        raise ValueError("times must be >= 0")
    return seconds_since_any_message >= timeout


@jit
def update_kickoff_hold(
    start_s: float, hold_time_s: float, holding: bool, ended_by: int, now_s: float,
    unexpected_event: bool,
) -> tuple[bool, int]:  # fmt: skip
    """``coordination.situational.update_kickoff_hold`` on ``KickoffHold(start_s,
    hold_time_s, holding, ended_by)``: the new (holding, ended_by)."""
    if not holding:
        return holding, ended_by
    if unexpected_event:
        return False, _HOLD_EVENT
    if now_s - start_s >= hold_time_s:
        return False, _HOLD_TIME
    return holding, ended_by
