"""The wire codec of ``coordination.messages`` compiled, on the compiled brain's message rows
(``coordination.fast.brain.M_*``), so that a team's packets are decoded and encoded without
making a ``TeamMessage`` each.

Kernels (packets in as ``bytes``, out into uint8 arrays; the floats' bits worked out by hand,
exactly as ``struct``'s ``<f`` packs and unpacks them, round to nearest even):

- ``decode(buf, a, b, team, row) -> reason``: ``Decoder.decode(buf[a:b], team=team)``: the
  reason it counts (``R_*``, in ``coordination.messages._REASONS`` order) and the message
  row ``message_row`` makes of what it returns (all zero when refused), every check of
  ``_parse`` and ``TeamMessage``'s own in the reference's order of reasons.
- ``decode_all(buf, ends, team, rows, tally)``: ``decode`` of the packets laid end to end in
  ``buf`` (packet k ends at ``ends[k]``) into ``rows[k]``, each reason counted in ``tally``.
- ``encode(row, wire_roles, out) -> bool``: ``encode(said_message(row))`` into ``out[:58]``
  for a row the brain's ``message`` wrote (``M_ROLE`` a name code; ``wire_roles`` maps it to
  its ``ROLE_CODES`` code); False where the reference raises ValueError (a value a
  ``TeamMessage`` refuses, a float beyond float32): the caller asks the reference then.

``decode_packet(decoder, data, team)``: ``Decoder.decode`` through the kernel, counted in
``decoder`` as the reference counts, for any object the reference takes.
"""

from __future__ import annotations

import math

import numpy as np

from coordination.fast import jit
from coordination.fast.brain import (
    M_BAGE,
    M_BRX,
    M_BRY,
    M_CALLING,
    M_CT,
    M_DEF,
    M_DOG,
    M_FALLEN,
    M_HAS_TARGET,
    M_LINED,
    M_NUM,
    M_PT,
    M_PX,
    M_PY,
    M_ROLE,
    M_SEEN,
    M_SEQ,
    M_SLOT,
    M_SPEED,
    M_TEAM,
    M_TX,
    M_TY,
    M_VALID,
    N_ROW,
)
from coordination.messages import (
    _KNOWN_FLAGS,
    _REASONS,
    DISTANCE_LIMIT_M,
    FLAG_BALL_SEEN,
    FLAG_CALLING,
    FLAG_FALLEN,
    FLAG_LINED_UP,
    HEADING_LIMIT_RAD,
    MAGIC,
    MAX_PACKET_BYTES,
    NO_SLOT,
    PACKET_BYTES,
    POSITION_LIMIT_M,
    ROLE_CODES,
    SPEED_LIMIT_MPS,
    TIME_LIMIT_S,
    VERSION,
    Decoder,
)
from coordination.roles import DEFENDER

R_OK, R_MALFORMED, R_TRUNCATED, R_OVERSIZED, R_OTHER_TEAM, R_BAD_VERSION = range(6)
REASONS = _REASONS  # the names of the R_* codes, in order
assert REASONS == ("ok", "malformed", "truncated", "oversized", "other_team", "bad_version")
_PREFIX = tuple(MAGIC + bytes([VERSION]))  # a cut packet is a prefix of this
_DEFENDER_CODE = ROLE_CODES[DEFENDER]
_N_ROLE_CODES = max(ROLE_CODES.values()) + 1
assert sorted(ROLE_CODES.values()) == list(range(_N_ROLE_CODES))
_F32_AT = 12  # the eleven float32 fields start here (coordination.messages' layout)


@jit
def _float32(buf: np.ndarray, i: int) -> float:
    """The little-endian float32 at ``buf[i:i + 4]``."""
    bits = int(buf[i]) | (int(buf[i + 1]) << 8) | (int(buf[i + 2]) << 16) | (int(buf[i + 3]) << 24)
    e = (bits >> 23) & 0xFF
    m = bits & 0x7FFFFF
    if e == 0xFF:
        v = math.nan if m else math.inf
    elif e == 0:
        v = math.ldexp(float(m), -149)
    else:
        v = math.ldexp(float(m | 0x800000), e - 150)
    return -v if bits >> 31 else v


@jit
def _float32_bits(x: float) -> int:
    """The bits of ``x`` as float32 (rounded to nearest even), or -1 where ``struct`` raises
    OverflowError (finite, beyond float32). NaN never gets here (``encode`` refuses it)."""
    y = float(np.float32(x))
    if math.isinf(y) and not math.isinf(x):
        return -1
    sign = 1 if math.copysign(1.0, y) < 0.0 else 0
    a = abs(y)
    if math.isinf(a):
        e, m = 0xFF, 0
    elif a == 0.0:
        e, m = 0, 0
    else:
        mant, ex = math.frexp(a)  # a = mant * 2**ex, 0.5 <= mant < 1
        if ex >= -125:
            e, m = ex + 126, int(math.ldexp(mant, 24)) - 0x800000
        else:
            e, m = 0, int(math.ldexp(a, 149))
    return (sign << 31) | (e << 23) | m


@jit
def _time_ok(t: float) -> bool:
    return t == math.inf or t <= TIME_LIMIT_S


@jit
def _refused(v: np.ndarray) -> bool:
    """Whether the eleven floats ``v`` (the packet's order) make ``_parse`` or ``TeamMessage``
    refuse the packet (malformed)."""
    px, py, pt, bx, by, age, chase, dist, tx, ty, speed = (
        v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], v[9], v[10])  # fmt: skip
    for k in range(11):
        if math.isnan(v[k]):
            return True
    if max(abs(px), abs(py)) > POSITION_LIMIT_M or abs(pt) > HEADING_LIMIT_RAD:
        return True
    if max(abs(bx), abs(by), dist) > DISTANCE_LIMIT_M:
        return True
    if not (_time_ok(age) and _time_ok(chase)):
        return True
    if max(abs(tx), abs(ty)) > POSITION_LIMIT_M or not 0.0 <= speed <= SPEED_LIMIT_MPS:
        return True
    for k in range(5):  # TeamMessage: a finite pose, ball and distance to own goal
        if not math.isfinite(v[k]):
            return True
    if not (math.isfinite(dist) and math.isfinite(tx) and math.isfinite(ty)):
        return True
    return not (age >= 0.0 and chase >= 0.0 and dist >= 0.0)


@jit
def decode(buf: np.ndarray, a: int, b: int, team: int, row: np.ndarray) -> int:
    """``coordination.messages.Decoder.decode(bytes(buf[a:b]), team=team)``: the reason it
    counts, and ``coordination.sim.fast.brains.message_row`` of its message in ``row``."""
    row[:] = 0.0
    size = b - a
    if size > MAX_PACKET_BYTES:
        return R_OVERSIZED
    if size < len(_PREFIX):
        for k in range(size):
            if buf[a + k] != _PREFIX[k]:
                return R_MALFORMED
        return R_TRUNCATED
    for k in range(4):
        if buf[a + k] != _PREFIX[k]:
            return R_MALFORMED
    if buf[a + 4] != VERSION:
        return R_BAD_VERSION
    if size < PACKET_BYTES:
        return R_TRUNCATED
    if size > PACKET_BYTES:
        return R_MALFORMED
    player, sender, flags, code = int(buf[a + 5]), int(buf[a + 6]), int(buf[a + 7]), int(buf[a + 8])
    if sender != team:
        return R_OTHER_TEAM
    if flags & ~_KNOWN_FLAGS or buf[a + 9] != 0 or code >= _N_ROLE_CODES or player == 0:
        return R_MALFORMED
    if buf[a + PACKET_BYTES - 1] != 0:
        return R_MALFORMED
    v = row[M_PX : M_PX + 11]  # scratch: the row is written in full below
    for k in range(11):
        v[k] = _float32(buf, a + _F32_AT + 4 * k)
    if _refused(v):
        row[:] = 0.0
        return R_MALFORMED
    px, py, pt, bx, by, age, chase, dist, tx, ty, speed = (
        v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], v[9], v[10])  # fmt: skip
    row[M_VALID], row[M_NUM], row[M_TEAM] = 1.0, player, sender
    row[M_PX], row[M_PY], row[M_PT], row[M_BRX], row[M_BRY] = px, py, pt, bx, by
    row[M_BAGE], row[M_SEEN], row[M_CT], row[M_DOG] = age, flags & FLAG_BALL_SEEN != 0, chase, dist
    row[M_DEF] = code == _DEFENDER_CODE
    row[M_CALLING], row[M_FALLEN] = flags & FLAG_CALLING != 0, flags & FLAG_FALLEN != 0
    row[M_SEQ] = int(buf[a + 10]) | (int(buf[a + 11]) << 8)
    row[M_HAS_TARGET], row[M_TX], row[M_TY], row[M_SPEED] = 1.0, tx, ty, speed
    row[M_LINED], row[M_SLOT] = flags & FLAG_LINED_UP != 0, int(buf[a + PACKET_BYTES - 2])
    row[M_ROLE] = 0.0
    return R_OK


@jit
def decode_all(buf: np.ndarray, ends: np.ndarray, team: int, rows: np.ndarray,
               tally: np.ndarray) -> None:  # fmt: skip
    """``decode`` of each packet of ``buf`` (packet k: ``buf[ends[k - 1]:ends[k]]``) into
    ``rows[k]``, its reason counted in ``tally``."""
    a = 0
    for k in range(ends.size):
        b = ends[k]
        tally[decode(buf, a, b, team, rows[k])] += 1
        a = b


@jit
def _put(out: np.ndarray, at: int, x: float) -> bool:
    bits = _float32_bits(x)
    if bits < 0:
        return False
    out[at], out[at + 1] = bits & 0xFF, (bits >> 8) & 0xFF
    out[at + 2], out[at + 3] = (bits >> 16) & 0xFF, (bits >> 24) & 0xFF
    return True


@jit
def encode(row: np.ndarray, wire_roles: np.ndarray, out: np.ndarray) -> bool:
    """``coordination.messages.encode(said_message(row))`` into ``out`` (module docstring)."""
    p, t, s, slot = int(row[M_NUM]), int(row[M_TEAM]), int(row[M_SEQ]), int(row[M_SLOT])
    if not (1 <= p <= 255 and 0 <= t <= 255 and 0 <= s <= 0xFFFF and 0 <= slot <= NO_SLOT):
        return False
    px, py, pt, bx, by = row[M_PX], row[M_PY], row[M_PT], row[M_BRX], row[M_BRY]
    age, chase, dist, speed = row[M_BAGE], row[M_CT], row[M_DOG], row[M_SPEED]
    for x in (px, py, pt, bx, by, dist):
        if not math.isfinite(x):
            return False
    if not (age >= 0.0 and chase >= 0.0 and dist >= 0.0):
        return False
    has = row[M_HAS_TARGET] != 0.0
    tx, ty = (row[M_TX], row[M_TY]) if has else (px, py)
    if not (math.isfinite(tx) and math.isfinite(ty)) or not 0.0 <= speed < math.inf:
        return False
    role = int(row[M_ROLE])
    if not 0 <= role < wire_roles.size:
        return False
    for k in range(4):
        out[k] = _PREFIX[k]
    out[4], out[5], out[6] = VERSION, p, t
    out[7] = (
        (FLAG_CALLING if row[M_CALLING] != 0.0 else 0)
        | (FLAG_FALLEN if row[M_FALLEN] != 0.0 else 0)
        | (FLAG_BALL_SEEN if row[M_SEEN] != 0.0 else 0)
        | (FLAG_LINED_UP if row[M_LINED] != 0.0 else 0)
    )
    out[8], out[9], out[10], out[11] = wire_roles[role], 0, s & 0xFF, s >> 8
    at = _F32_AT
    for x in (px, py, pt, bx, by, age, chase, dist, tx, ty, speed):
        if not _put(out, at, x):
            return False
        at += 4
    out[PACKET_BYTES - 2], out[PACKET_BYTES - 1] = slot, 0
    return True


def decode_packet(decoder: Decoder, data: object, team: int) -> tuple[float, ...]:
    """``message_row(decoder.decode(data, team=team))`` with the checks compiled: counted in
    ``decoder`` as it counts (the reference itself for what is not bytes-like)."""
    if not isinstance(data, bytes | bytearray | memoryview):
        decoder.decode(data, team=team)  # type: ignore[arg-type]
        return (0.0,) * N_ROW
    size = data.nbytes if isinstance(data, memoryview) else len(data)
    buf = bytes(data) if size <= MAX_PACKET_BYTES else b""  # as the reference: no copy
    row = np.zeros(N_ROW)
    reason = decode(buf, 0, size, team, row)
    decoder._counts[REASONS[reason]] += 1
    return tuple(row.tolist())
