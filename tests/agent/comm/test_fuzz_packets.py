"""100,000 random and mutated packets: GameController (50,000) and team (50,000). The
GameController decoder may only refuse with PacketError, its Receiver and the team Decoder
never raise at all."""

import random

from agent.comm import gamecontroller as gc
from coordination.messages import Decoder, TeamMessage, encode

N = 50_000


def _mutate(rng: random.Random, packet: bytes) -> bytes:
    b = bytearray(packet)
    kind = rng.randrange(5)
    if kind == 0:  # flip a few bytes
        for _ in range(rng.randint(1, 4)):
            b[rng.randrange(len(b))] = rng.randrange(256)
    elif kind == 1:  # truncate
        b = b[: rng.randrange(len(b))]
    elif kind == 2:  # extend
        b += bytes(rng.randrange(256) for _ in range(rng.randint(1, 40)))
    elif kind == 3:  # random bytes of any length
        b = bytearray(rng.randbytes(rng.randrange(200)))
    else:  # one byte of the enum / flag region only: often still valid
        b[rng.randrange(5, min(len(b), 20))] = rng.randrange(256)
    return bytes(b)


def test_gamecontroller_decoder_only_refuses_with_packet_error():
    rng = random.Random(1)
    base = gc.encode(
        gc.GameControlData(teams=(gc.TeamInfo(17, message_budget=1200), gc.TeamInfo(4)))
    )
    receiver = gc.Receiver(17)
    decoded = refused = 0
    for _ in range(N):
        data = _mutate(rng, base)
        try:
            gc.decode(data)
            decoded += 1
        except gc.PacketError:
            refused += 1
        receiver.feed(data)
    assert decoded + refused == N
    assert decoded > 1000 and refused > 1000  # both paths were exercised
    assert receiver.accepted + sum(receiver.refused.values()) == N


def test_team_decoder_never_raises():
    rng = random.Random(2)
    msg = TeamMessage(3, 17, (1.0, -0.5, 0.3), (0.4, 0.1), 0.2, True, 1.5, 2.0, "CHASER",
                      True, False, 7)  # fmt: skip
    base = encode(msg)
    decoder = Decoder()
    ok = 0
    for _ in range(N):
        if decoder.decode(_mutate(rng, base), team=17) is not None:
            ok += 1
    assert 0 < ok < N
