"""Team UDP on loopback: ports, the 128-byte limit, malformed packets counted and dropped."""

import socket

import pytest

from agent.comm.team_udp import TeamUdp, TeamUdpConfig, team_port
from coordination.messages import Decoder, TeamMessage, encode


def _msg(player=2, team=5):
    return TeamMessage(player, team, (0.5, 0.25, 0.0), (1.0, 0.0), 0.5, True, 2.0, 3.0,
                       "DEFENDER", False, False, 9)  # fmt: skip


def test_team_port_is_10000_plus_team_number_and_offsettable():
    assert team_port(5) == 10005
    assert team_port(5, offset=300) == 10305


def test_messages_travel_and_garbage_is_counted_not_raised():
    with TeamUdp(TeamUdpConfig(team=5, port=0)) as rx:
        tx = TeamUdp(TeamUdpConfig(team=5, port=0, destination=("127.0.0.1", rx.port)))
        with tx:
            tx.send(encode(_msg()))
            raw = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
            raw.sendto(b"garbage", ("127.0.0.1", rx.port))
            raw.sendto(b"x" * 300, ("127.0.0.1", rx.port))
            raw.sendto(encode(_msg(team=6)), ("127.0.0.1", rx.port))
            raw.close()
            packets = rx.wait_packets(4, timeout_s=5.0)
            assert len(packets) == 4
            # What a decoder makes of the message's packet (the wire's own precision).
            assert rx.decode(packets) == [Decoder().decode(encode(_msg()), team=5)]
            st = rx.decoder.stats
            assert (st.ok, st.malformed, st.oversized, st.other_team) == (1, 1, 1, 1)
            with pytest.raises(ValueError, match="at most 128 bytes"):
                tx.send(b"y" * 129)
            assert tx.sent == 1


def test_binds_the_given_interface_only():
    with TeamUdp(TeamUdpConfig(team=5, port=0, interface="127.0.0.1")) as s:
        assert s._sock.getsockname()[0] == "127.0.0.1"


def test_wait_gives_up_at_its_deadline():
    with TeamUdp(TeamUdpConfig(team=5, port=0)) as rx:
        assert rx.wait_packets(1, timeout_s=0.05) == []
