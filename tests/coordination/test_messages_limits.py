"""The team-message decoder checks the size before it copies anything, and counts packets
with values no robot can send as malformed (an infinite chase time still means 'cannot
reach')."""

from __future__ import annotations

import math
import struct
import tracemalloc

import pytest

from coordination.messages import (
    MAGIC,
    PACKET_BYTES,
    POSITION_LIMIT_M,
    VERSION,
    Decoder,
    TeamMessage,
    encode,
)

LAYOUT = struct.Struct("<4sBBBBBBH11fBB")  # the documented wire layout (version 2), written out


def packet(**floats: float) -> bytes:
    v = dict(px=1.0, py=-0.5, pt=0.3, bx=0.8, by=0.1, age=0.2, chase=2.0, dist=3.0, tx=1.5,
             ty=-0.5, speed=0.3)  # fmt: skip
    v.update(floats)
    return LAYOUT.pack(MAGIC, VERSION, 3, 17, 0x04, 1, 0, 9, *v.values(), 255, 0)


def test_the_limit_is_twice_the_largest_field_with_its_border():
    # The SPL field: 9 m long, 0.7 m border, so 2 x (4.5 + 0.7) m.
    assert POSITION_LIMIT_M == pytest.approx(10.4)


def test_a_huge_buffer_is_refused_without_a_copy():
    decoder = Decoder()
    for huge in (bytearray(50_000_000), memoryview(bytes(50_000_000))):
        tracemalloc.start()
        try:
            assert decoder.decode(huge, team=17) is None
            _, peak = tracemalloc.get_traced_memory()
        finally:
            tracemalloc.stop()
        assert peak < 1_000_000
    assert decoder.stats.oversized == 2


def test_a_memoryview_is_measured_in_bytes():
    wide = memoryview(packet()).cast("H")  # 29 elements, 58 bytes
    assert Decoder().decode(wide, team=17) is not None
    too_wide = memoryview(bytes(4 * 40)).cast("I")  # 40 elements, 160 bytes
    decoder = Decoder()
    assert decoder.decode(too_wide, team=17) is None and decoder.stats.oversized == 1


@pytest.mark.parametrize(
    "floats",
    [
        {"px": 3.4e38},
        {"py": -11.0},
        {"pt": 100.0},
        {"bx": 1e9},
        {"dist": 5e20},
        {"chase": 5e28},
        {"age": 1e12},
        {"px": math.inf},
        {"tx": 20.0},  # version 2: the walk target and speed are checked too
        {"speed": 50.0},
        {"speed": -0.1},
    ],
)
def test_values_beyond_physical_limits_are_malformed_and_counted(floats):
    decoder = Decoder()
    assert decoder.decode(packet(**floats), team=17) is None
    assert decoder.stats.malformed == 1 and decoder.stats.ok == 0


def test_infinite_chase_time_and_ball_age_still_decode():
    decoder = Decoder()
    msg = decoder.decode(packet(chase=math.inf, age=math.inf), team=17)
    assert msg is not None and msg.chase_time_s == math.inf and msg.ball_age_s == math.inf
    assert decoder.stats.ok == 1


def test_a_robot_on_the_carpet_decodes():
    sent = TeamMessage(
        player_number=5, team=17, pose_field=(-5.2, 3.7, -math.pi), ball_relative=(9.0, -6.0),
        ball_age_s=600.0, ball_seen=True, chase_time_s=45.0, distance_to_own_goal_m=10.0,
        role="DEFENDER", calling=False, fallen=True, sequence=1,
    )  # fmt: skip
    data = encode(sent)
    assert len(data) == PACKET_BYTES
    assert Decoder().decode(data, team=17) is not None
