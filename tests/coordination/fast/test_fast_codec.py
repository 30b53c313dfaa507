"""``coordination.fast.codec`` against ``coordination.messages``: the same rows as
``message_row(Decoder.decode(...))``, the same counts, the same bytes as ``encode``."""

import math
import struct

import numpy as np
import pytest
from fast_equal import same
from test_fast_messages import random_message

from coordination.fast import brain as fb
from coordination.fast import codec
from coordination.messages import _LAYOUT, MAGIC, VERSION, Decoder, TeamMessage, encode
from coordination.sim.fast.brains import NAMES, message_row, said_message


def _both(data, team):
    """What the reference and the codec make of ``data``, each with a fresh decoder."""
    ref, fast = Decoder(), Decoder()
    want = message_row(ref.decode(data, team=team))
    got = codec.decode_packet(fast, data, team)
    return want, got, ref.stats, fast.stats


def _check(data, team, reason=None):
    want, got, ref, fast = _both(data, team)
    assert same(got, want), (data, got, want)
    assert fast == ref, (data, fast, ref)
    if reason is not None:
        assert getattr(ref, reason) == 1, (data, ref)


def test_random_messages_decode_as_the_reference():
    rng = np.random.default_rng(1616)
    ok = 0
    for _ in range(8000):
        msg = random_message(rng)
        try:
            data = encode(msg)
        except ValueError:
            continue
        team = msg.team if rng.random() < 0.8 else int(rng.integers(0, 256))
        want, got, ref, fast = _both(data, team)
        assert same(got, want), (msg, got, want)
        assert fast == ref
        ok += ref.ok
    assert ok > 1000 and ok < 7000  # accepted and refused ones


def _fields(**change):
    """The fields of a valid packet (team 1), some changed, packed without ``encode``'s
    checks."""
    names = ("magic", "version", "player", "team", "flags", "role", "spare", "sequence",
             "px", "py", "pt", "bx", "by", "age", "chase", "dist", "tx", "ty", "speed", "slot",
             "spare2")  # fmt: skip
    values = dict(zip(names, (MAGIC, VERSION, 3, 1, 0x05, 3, 0, 7, 1.0, -2.0, 0.5, 0.25, 0.0,
                              0.5, 2.0, 3.0, 1.5, -1.0, 0.3, 2, 0), strict=True))  # fmt: skip
    values.update(change)
    return _LAYOUT.pack(*(values[n] for n in names))


def test_a_valid_packet_decodes_to_its_row():
    want, got, ref, _ = _both(_fields(), 1)
    assert ref.ok == 1
    assert got[fb.M_VALID] == 1.0 and got[fb.M_NUM] == 3.0 and got[fb.M_DEF] == 1.0
    assert got[fb.M_SEEN] == 1.0 and got[fb.M_CALLING] == 1.0 and got[fb.M_FALLEN] == 0.0
    assert (got[fb.M_TX], got[fb.M_TY], got[fb.M_SLOT], got[fb.M_SEQ]) == (1.5, -1.0, 2.0, 7.0)
    assert got[fb.M_SPEED] == float(np.float32(0.3))
    assert same(got, want)


FLOATS = ("px", "py", "pt", "bx", "by", "age", "chase", "dist", "tx", "ty", "speed")


@pytest.mark.parametrize(
    ("change", "reason"),
    [
        ({"team": 2}, "other_team"),
        ({"version": 1}, "bad_version"),
        ({"version": 3}, "bad_version"),
        ({"magic": b"NBtn"}, "malformed"),
        ({"flags": 0x10}, "malformed"),
        ({"flags": 0x0F}, "ok"),
        ({"spare": 1}, "malformed"),
        ({"spare2": 1}, "malformed"),
        ({"role": 6}, "ok"),
        ({"role": 7}, "malformed"),
        ({"player": 0}, "malformed"),
        ({"player": 255, "slot": 255, "sequence": 0xFFFF}, "ok"),
        ({"px": 1e6}, "malformed"),
        ({"pt": 7.0}, "malformed"),
        ({"dist": -1.0}, "malformed"),
        ({"age": -0.5}, "malformed"),
        ({"age": -0.0}, "ok"),
        ({"chase": 1e5}, "malformed"),
        ({"speed": 10.5}, "malformed"),
        ({"speed": -0.1}, "malformed"),
    ],
)
def test_every_malformed_kind_as_the_reference(change, reason):
    _check(_fields(**change), 1, reason)


@pytest.mark.parametrize("field", FLOATS)
@pytest.mark.parametrize("value", [math.nan, -math.nan, math.inf, -math.inf, 1e-45, -3.4e38])
def test_nan_inf_and_extremes_in_every_float(field, value):
    _check(_fields(**{field: value}), 1)


def test_sizes_and_buffers_as_the_reference():
    good = _fields()
    for k in range(len(good) + 3):  # every cut of a packet, and longer ones
        _check(good[:k] if k <= len(good) else good + b"\0" * (k - len(good)), 1)
    _check(b"NBtm\x01", 1, "bad_version")
    _check(b"NB", 1, "truncated")
    _check(b"XB", 1, "malformed")
    _check(b"", 1, "truncated")
    _check(good + b"\0" * 100, 1, "oversized")
    _check(b"\0" * 10**6, 1, "oversized")
    _check(bytearray(good), 1, "ok")
    _check(memoryview(good), 1, "ok")
    _check(memoryview(good + b"\0\0").cast("i"), 1, "malformed")  # 60 bytes: too long
    _check(memoryview(b"\0" * 200).cast("i"), 1, "oversized")  # 50 items, 200 bytes
    _check("NBtm", 1, "malformed")
    _check(None, 1, "malformed")


def test_the_counts_add_up_in_one_decoder():
    rng = np.random.default_rng(7)
    ref, fast = Decoder(), Decoder()
    packets = [_fields(), _fields(team=0), _fields(version=1), _fields()[:30], b"\0" * 200,
               _fields(flags=0x80)]  # fmt: skip
    for _ in range(200):
        p = packets[int(rng.integers(len(packets)))]
        ref.decode(p, team=1)
        codec.decode_packet(fast, p, 1)
    assert fast.stats == ref.stats
    assert min(ref._counts.values()) > 0  # every reason counted


def test_decode_all_reads_packets_end_to_end():
    packets = [_fields(), _fields(team=0), _fields(player=4)[:20], _fields(player=5)]
    buf = b"".join(packets)
    ends = np.cumsum([len(p) for p in packets]).astype(np.int64)
    rows = np.zeros((len(packets), fb.N_ROW))
    tally = np.zeros(len(codec.REASONS), dtype=np.int64)
    codec.decode_all(buf, ends, 1, rows, tally)
    ref = Decoder()
    for row, p in zip(rows, packets, strict=True):
        assert same(tuple(row.tolist()), message_row(ref.decode(p, team=1)))
    assert tuple(tally.tolist()) == tuple(ref._counts[r] for r in codec.REASONS)


def _said_row(msg: TeamMessage) -> np.ndarray:
    """The row the brain's ``message`` would write for ``msg`` (role as a ``NAMES`` code)."""
    r = np.zeros(fb.N_ROW)
    r[fb.M_VALID], r[fb.M_NUM], r[fb.M_TEAM] = 1.0, msg.player_number, msg.team
    r[fb.M_PX : fb.M_PT + 1] = msg.pose_field
    r[fb.M_BRX], r[fb.M_BRY] = msg.ball_relative
    r[fb.M_BAGE], r[fb.M_SEEN], r[fb.M_CT] = msg.ball_age_s, msg.ball_seen, msg.chase_time_s
    r[fb.M_DOG], r[fb.M_ROLE] = msg.distance_to_own_goal_m, NAMES.code(msg.role)
    r[fb.M_CALLING], r[fb.M_FALLEN], r[fb.M_SEQ] = msg.calling, msg.fallen, msg.sequence
    if msg.target_field is not None:
        r[fb.M_HAS_TARGET] = 1.0
        r[fb.M_TX], r[fb.M_TY] = msg.target_field
    r[fb.M_SPEED], r[fb.M_LINED], r[fb.M_SLOT] = msg.walk_speed_mps, msg.lined_up, msg.slot
    return r


def _wire_roles() -> np.ndarray:
    from coordination.messages import role_code

    return np.array([role_code(n) for n in NAMES.names], dtype=np.int64)


def _encode_both(row: np.ndarray) -> tuple[bytes | None, bytes | None]:
    out = np.zeros(64, dtype=np.uint8)
    ok = codec.encode(row, _wire_roles(), out)
    got = bytes(out[: len(_fields())]) if ok else None
    try:
        want = encode(said_message(row.tolist()))
    except ValueError:
        want = None
    return got, want


def test_random_rows_encode_as_the_reference():
    rng = np.random.default_rng(1617)
    fits = 0
    for _ in range(3000):
        row = _said_row(random_message(rng))
        got, want = _encode_both(row)
        assert got == want, row
        fits += want is not None
    assert 1000 < fits < 3000  # both outcomes tried


@pytest.mark.parametrize(
    ("field", "value"),
    [(fb.M_BAGE, -1.0), (fb.M_CT, math.nan), (fb.M_PX, math.inf), (fb.M_DOG, -math.inf),
     (fb.M_SPEED, math.inf), (fb.M_SPEED, -0.5), (fb.M_TX, math.nan), (fb.M_NUM, 0.0),
     (fb.M_NUM, 256.0), (fb.M_SEQ, 65536.0), (fb.M_SLOT, 256.0), (fb.M_TEAM, -1.0),
     (fb.M_PY, 3.5e38), (fb.M_BAGE, math.inf), (fb.M_CT, 1e-46), (fb.M_PT, -0.0)],
)  # fmt: skip
def test_rows_the_reference_refuses_or_rounds(field, value):
    row = _said_row(TeamMessage(3, 1, (1.0, -2.0, 0.5), (0.25, 0.0), 0.5, True, 2.0, 3.0,
                                "DEFENDER", True, False, sequence=7))  # fmt: skip
    row[field] = value
    got, want = _encode_both(row)
    assert got == want


def test_float32_bits_as_struct():
    rng = np.random.default_rng(32)
    bits = rng.integers(0, 2**32, 4000, dtype=np.uint64)
    edge = [0, 1, 0x7F7FFFFF, 0x00800000, 0x007FFFFF, 0x80000000, 0x7F800000, 0xFF800000]
    for b in [*bits.tolist(), *edge]:
        data = struct.pack("<I", b)
        (want,) = struct.unpack("<f", data)
        got = codec._float32(data, 0)
        assert same(got, want), hex(b)
        if not math.isnan(want):
            assert codec._float32_bits(want) == b
    doubles = [*rng.normal(0, 10, 2000).tolist(), *(rng.random(2000) * 1e-40).tolist(),
               3.4028235677973366e38, 3.4028235e38 * (1 + 2**-25), 1.401298464324817e-45 / 2,
               1.401298464324817e-45 * 0.5000001, 2.0**-126 * (1 - 2**-25)]  # fmt: skip
    for x in doubles:
        try:
            (want,) = struct.unpack("<I", struct.pack("<f", x))
        except OverflowError:
            want = -1
        assert codec._float32_bits(x) == want, x
