"""GameController packets both ways, each golden packet written byte by byte at the offsets
DESIGN.md gives (not with the module's own struct layouts)."""

import math
import struct

import pytest

from agent.comm import gamecontroller as gc


def golden_game_packet() -> bytes:
    b = bytearray(118)
    b[0:4] = b"RGme"
    b[4] = 15  # version
    b[5] = 42  # packetNumber
    b[6] = 5  # playersPerTeam
    b[7] = 1  # competitionPhase PLAYOFF
    b[8] = 0  # competitionType NORMAL
    b[9] = 2  # gamePhase OVERTIME
    b[10] = 3  # state PLAYING
    b[11] = 4  # setPlay KICK_IN
    b[12] = 0  # firstHalf: second half
    b[13] = 17  # kickingTeam: team number 17
    b[14:16] = (-5).to_bytes(2, "little", signed=True)  # secsRemaining
    b[16:18] = (300).to_bytes(2, "little", signed=True)  # secondaryTime
    team0, team1 = 18, 18 + 50
    b[team0 + 0] = 17  # teamNumber
    b[team0 + 3] = 1  # goalkeeper
    b[team0 + 4] = 2  # score
    b[team0 + 8 : team0 + 10] = (1199).to_bytes(2, "little")  # messageBudget
    b[team0 + 10 + 2 * 2] = 5  # player 3: ILLEGAL_POSITION
    b[team0 + 10 + 2 * 2 + 1] = 27  # ... for 27 s more
    b[team1 + 0] = 4
    b[team1 + 4] = 7
    b[team1 + 6 : team1 + 8] = (0b101).to_bytes(2, "little")  # singleShots
    b[team1 + 8 : team1 + 10] = (65535).to_bytes(2, "little")
    b[team1 + 10 + 2 * 19] = 15  # player 20: MANUAL
    return bytes(b)


def test_decode_golden_packet_field_by_field():
    g = gc.decode(golden_game_packet())
    assert g.state is gc.State.PLAYING
    assert g.secs_remaining == -5 and g.secondary_time == 300
    assert g.kicking_team == 17 and g.first_half is False
    assert g.set_play is gc.SetPlay.KICK_IN and g.game_phase is gc.GamePhase.OVERTIME
    assert g.competition_phase is gc.CompetitionPhase.PLAYOFF
    assert (g.packet_number, g.players_per_team) == (42, 5)
    ours, theirs = g.teams
    assert (ours.team_number, ours.score, ours.message_budget) == (17, 2, 1199)
    assert ours.player(3) == gc.RobotInfo(gc.Penalty.ILLEGAL_POSITION, 27)
    assert ours.player(1) == gc.RobotInfo(gc.Penalty.NONE, 0)
    assert (theirs.team_number, theirs.score, theirs.message_budget) == (4, 7, 65535)
    assert theirs.single_shots == 5 and theirs.player(20).penalty is gc.Penalty.MANUAL
    assert g.team(4) is theirs and g.team(99) is None


def test_encode_gives_the_golden_bytes_back():
    packet = golden_game_packet()
    assert gc.encode(gc.decode(packet)) == packet


def test_encode_return_golden_bytes():
    b = bytearray(32)
    b[0:4] = b"RGrt"
    b[4] = 4
    b[5] = 3  # playerNum
    b[6] = 17  # teamNum
    b[7] = 1  # fallen
    for off, v in ((8, 1500.0), (12, -250.0), (16, 0.5), (20, -1.0), (24, 0.0), (28, 0.0)):
        b[off : off + 4] = struct.pack("<f", v)
    got = gc.encode_return(
        3, 17, fallen=True, pose=(1.5, -0.25, 0.5), ball_age=None, ball=(0.0, 0.0)
    )
    assert got == bytes(b)
    seen = gc.encode_return(3, 17, fallen=False, pose=(0, 0, 0), ball_age=2.0, ball=(0.5, -0.1))
    assert struct.unpack_from("<f", seen, 20)[0] == 2.0
    assert struct.unpack_from("<f", seen, 24)[0] == 500.0
    assert gc.encode_return(1, 1, fallen=False, pose=(0, 0, 0), ball_age=math.inf,
                            ball=(0, 0))[20:24] == struct.pack("<f", -1.0)  # fmt: skip
    r = gc.decode_return(got)
    assert r.ball_age is None and r.pose == pytest.approx((1.5, -0.25, 0.5))


@pytest.mark.parametrize(
    ("data", "message"),
    [
        (b"RGTD" + golden_game_packet()[4:], "monitor packet"),
        (b"XXXX" + golden_game_packet()[4:], "wrong header"),
        (golden_game_packet()[:4] + b"\x0e" + golden_game_packet()[5:], "wrong version 14"),
        (golden_game_packet()[:117], "wrong size 117"),
        (golden_game_packet() + b"\0", "wrong size 119"),
        (golden_game_packet()[:10] + b"\x09" + golden_game_packet()[11:], "unknown state"),
        (b"RG", "wrong header"),
        (b"RGme", "wrong version none"),
    ],
)
def test_refused_packets_raise_packet_error(data, message):
    with pytest.raises(gc.PacketError, match=message):
        gc.decode(data)
    assert issubclass(gc.PacketError, ValueError)


def test_receiver_counts_and_keeps_the_newest_of_its_own_game():
    r = gc.Receiver(team_number=17)
    assert r.feed(b"RGTD" + bytes(114)) is None
    assert r.feed(golden_game_packet()) is not None
    other = bytearray(golden_game_packet())
    other[18] = other[68] = 9
    assert r.feed(bytes(other)) is None
    assert r.accepted == 1 and r.latest.teams[0].team_number == 17
    assert sum(r.refused.values()) == 2 and r.refused["other game"] == 1
