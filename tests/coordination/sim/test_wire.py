"""The world server's control channel: length-prefixed msgpack maps over a stream."""

import math
import socket
import struct

import pytest

from coordination.brain import BrainConfig
from coordination.roles import Thresholds
from coordination.sim import wire


def test_messages_round_trip_exactly_and_time_out():
    a, b = socket.socketpair()
    with a, b:
        msg = {"type": "frame", "t": 0.1, "age": math.inf, "pose": [1e-17, -2.5, 3.0]}
        wire.send(a, msg)
        assert wire.receive(b, 1.0) == msg
        assert wire.receive(b, 0.01) is None


@pytest.mark.parametrize(
    "data", [struct.pack("<I", 5) + b"\x01", struct.pack("<I", 1) + b"\x01", b"\xff" * 4]
)
def test_broken_streams_end_the_channel(data):
    a, b = socket.socketpair()
    with b:
        a.sendall(data)
        a.close()
        with pytest.raises(wire.ChannelClosed):
            wire.receive(b, 1.0)


def test_brain_config_travels_field_by_field():
    b = BrainConfig(decider="nearest", chaser_thresholds=Thresholds(0.3, 0.9, 1.2))
    import msgpack

    back = wire.brain_from_wire(msgpack.unpackb(msgpack.packb(wire.brain_to_wire(b))))
    assert back == b
    with pytest.raises(ValueError, match="unknown brain settings: colour"):
        wire.brain_from_wire({"colour": "red"})
