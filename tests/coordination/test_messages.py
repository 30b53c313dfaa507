"""The binary team message and its decoder."""

from __future__ import annotations

import math
import struct

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from coordination.messages import (
    MAX_PACKET_BYTES,
    PACKET_BYTES,
    ROLE_CODES,
    Decoder,
    DecoderStats,
    TeamMessage,
    encode,
)


def message(**overrides) -> TeamMessage:
    fields = dict(
        player_number=3,
        team=17,
        pose_field=(-1.5, 0.25, 0.5),
        ball_relative=(0.75, -0.125),
        ball_age_s=0.5,
        ball_seen=True,
        chase_time_s=2.5,
        distance_to_own_goal_m=3.0,
        role="CHASER",
        calling=True,
        fallen=False,
        sequence=513,
        target_field=(-1.0, 0.5),
        walk_speed_mps=0.25,
        lined_up=True,
        slot=2,
    )
    fields.update(overrides)
    return TeamMessage(**fields)


def golden_packet() -> bytes:
    """The packet for ``message()``, built field by field from the documented layout."""
    return b"".join(
        [
            b"NBtm",
            struct.pack("<B", 2),  # version
            struct.pack("<B", 3),  # player
            struct.pack("<B", 17),  # team
            struct.pack("<B", 0b1101),  # calling | ball seen | lined up
            struct.pack("<B", 1),  # CHASER
            b"\x00",  # spare
            struct.pack("<H", 513),
            struct.pack("<f", -1.5),
            struct.pack("<f", 0.25),
            struct.pack("<f", 0.5),
            struct.pack("<f", 0.75),
            struct.pack("<f", -0.125),
            struct.pack("<f", 0.5),
            struct.pack("<f", 2.5),
            struct.pack("<f", 3.0),
            struct.pack("<f", -1.0),  # walk target x
            struct.pack("<f", 0.5),  # walk target y
            struct.pack("<f", 0.25),  # walk speed
            struct.pack("<B", 2),  # slot
            b"\x00",  # spare
        ]
    )


def test_golden_packet():
    packet = encode(message())
    assert packet == golden_packet()
    assert len(packet) == PACKET_BYTES == 58 <= MAX_PACKET_BYTES == 128


def test_a_message_without_a_target_travels_with_its_pose_as_target():
    decoded = Decoder().decode(encode(message(target_field=None)), team=17)
    assert decoded is not None and decoded.target_field == (-1.5, 0.25)


def test_version_1_packets_are_refused_as_bad_version():
    v1 = golden_packet()[:4] + b"\x01" + golden_packet()[5:44]
    decoder = Decoder()
    assert decoder.decode(v1, team=17) is None
    assert decoder.stats == DecoderStats(bad_version=1)


@pytest.mark.parametrize(
    "field, value",
    [("target_field", (math.inf, 0.0)), ("walk_speed_mps", -0.1), ("slot", 256)],
)
def test_version_2_fields_are_checked(field, value):
    with pytest.raises(ValueError):
        message(**{field: value})


def test_round_trip():
    decoder = Decoder()
    assert decoder.decode(encode(message()), team=17) == message()  # values exact in float32
    assert decoder.stats == DecoderStats(ok=1)


def test_roles_unknown_to_the_wire_travel_as_other():
    decoded = Decoder().decode(encode(message(role="SWEEPER")), team=17)
    assert decoded is not None and decoded.role == "OTHER"
    assert set(ROLE_CODES) == {
        "NONE", "CHASER", "ATTACKER", "DEFENDER", "SEARCHER", "GOALIE", "OTHER"
    }  # fmt: skip


def test_infinite_ages_and_chase_times_survive():
    decoded = Decoder().decode(
        encode(message(ball_age_s=math.inf, chase_time_s=math.inf, ball_seen=False)), team=17
    )
    assert decoded is not None and decoded.ball_age_s == decoded.chase_time_s == math.inf


@pytest.mark.parametrize(
    "overrides",
    [
        {"player_number": 0},
        {"team": 256},
        {"sequence": 70000},
        {"pose_field": (math.nan, 0.0, 0.0)},
        {"chase_time_s": -1.0},
        {"ball_age_s": math.nan},
        {"ball_relative": (math.inf, 0.0)},
    ],
)
def test_invalid_messages_cannot_be_built(overrides):
    with pytest.raises(ValueError):
        message(**overrides)


def test_a_float_too_big_for_float32_is_refused_by_encode():
    with pytest.raises(ValueError):
        encode(message(distance_to_own_goal_m=1e39))


def patched(offset: int, fmt: str, value) -> bytes:
    packet = bytearray(golden_packet())
    struct.pack_into(fmt, packet, offset, value)
    return bytes(packet)


# (why, packet, the counter it must land in)
REJECTS = [
    ("oversized: more than 128 bytes", golden_packet() + bytes(85), "oversized"),
    ("truncated: one byte short", golden_packet()[:-1], "truncated"),
    ("truncated: cut inside the magic", b"NB", "truncated"),
    ("truncated: an empty datagram", b"", "truncated"),
    ("malformed: trailing bytes", golden_packet() + b"\x00", "malformed"),
    ("malformed: wrong magic", b"XXtm" + golden_packet()[4:], "malformed"),
    ("malformed: random short noise", b"\x13\x37", "malformed"),
    ("bad version", patched(4, "<B", 3), "bad_version"),
    ("other team", patched(6, "<B", 18), "other_team"),
    ("malformed: NaN pose", patched(12, "<f", math.nan), "malformed"),
    ("malformed: NaN chase time", patched(36, "<f", math.nan), "malformed"),
    ("malformed: infinite pose", patched(16, "<f", math.inf), "malformed"),
    ("malformed: negative chase time", patched(36, "<f", -1.0), "malformed"),
    ("malformed: unknown flag bits", patched(7, "<B", 0x80), "malformed"),
    ("malformed: unknown role code", patched(8, "<B", 99), "malformed"),
    ("malformed: player 0", patched(5, "<B", 0), "malformed"),
    ("malformed: spare byte set", patched(9, "<B", 1), "malformed"),
    ("malformed: NaN walk target", patched(44, "<f", math.nan), "malformed"),
    ("malformed: negative walk speed", patched(52, "<f", -0.5), "malformed"),
    ("malformed: second spare byte set", patched(57, "<B", 1), "malformed"),
]


@pytest.mark.parametrize(
    ("packet", "reason"), [r[1:] for r in REJECTS], ids=[r[0] for r in REJECTS]
)
def test_rejects_are_counted(packet, reason):
    decoder = Decoder()
    assert decoder.decode(packet, team=17) is None
    assert decoder.stats == DecoderStats(**{reason: 1})
    assert decoder.stats.rejected == 1


@pytest.mark.parametrize("garbage", [None, "NBtm", 12345, [1, 2, 3], object()])
def test_non_bytes_never_raise(garbage):
    decoder = Decoder()
    assert decoder.decode(garbage, team=17) is None
    assert decoder.stats.malformed == 1


def test_bytearray_and_memoryview_are_accepted():
    decoder = Decoder()
    assert decoder.decode(bytearray(golden_packet()), team=17) == message()
    assert decoder.decode(memoryview(golden_packet()), team=17) == message()


def test_stats_are_a_snapshot():
    decoder = Decoder()
    before = decoder.stats
    decoder.decode(b"junk", team=1)
    assert before == DecoderStats() and decoder.stats.malformed == 1


@settings(max_examples=500, deadline=None)
@given(data=st.binary(max_size=200))
def test_fuzz_random_bytes_never_raise(data):
    decoder = Decoder()
    decoder.decode(data, team=17)
    stats = decoder.stats
    assert stats.ok + stats.rejected == 1


@settings(max_examples=500, deadline=None)
@given(
    edits=st.lists(st.tuples(st.integers(0, PACKET_BYTES - 1), st.integers(0, 255)), max_size=4),
    cut=st.integers(0, PACKET_BYTES),
)
def test_fuzz_damaged_packets_never_raise(edits, cut):
    packet = bytearray(golden_packet())
    for offset, value in edits:
        packet[offset] = value
    decoder = Decoder()
    decoded = decoder.decode(bytes(packet[:cut]), team=17)
    assert decoder.stats.ok + decoder.stats.rejected == 1
    if decoded is not None:
        assert encode(decoded) == bytes(packet[:cut])  # anything accepted is a clean packet
