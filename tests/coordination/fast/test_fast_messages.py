"""``coordination.fast.messages``: packing, and ``round_trip`` against the real
``encode`` / ``Decoder.decode``."""

import math

import numpy as np
from fast_equal import same

from coordination.fast import messages as fast
from coordination.messages import (
    DISTANCE_LIMIT_M,
    POSITION_LIMIT_M,
    ROLE_CODES,
    SPEED_LIMIT_MPS,
    TIME_LIMIT_S,
    Decoder,
    TeamMessage,
    encode,
)

F32_MAX = float(np.finfo(np.float32).max)


def _float(rng: np.random.Generator, limit: float, scale: float, signed: bool = True) -> float:
    """Around the field mostly; at and beyond the decoder's limit and float32's sometimes."""
    r = rng.random()
    if r < 0.7:
        v = float(rng.uniform(-scale if signed else 0.0, scale))
    else:
        v = float(rng.choice([limit, np.nextafter(limit, math.inf), limit * 1.0000001,
                              F32_MAX, F32_MAX * (1 + 2.0**-25), F32_MAX * 1.01, 1e-46, 0.0,
                              -0.0 if signed else 0.0]))  # fmt: skip
        if signed and rng.random() < 0.5:
            v = -v
    return v


def random_message(rng: np.random.Generator) -> TeamMessage:
    pose = (_float(rng, POSITION_LIMIT_M, 5.0), _float(rng, POSITION_LIMIT_M, 3.5),
            _float(rng, 2 * math.pi, 7.0))  # fmt: skip
    target = None if rng.random() < 0.3 else (_float(rng, POSITION_LIMIT_M, 5.0),
                                               _float(rng, POSITION_LIMIT_M, 3.5))  # fmt: skip
    role = str(rng.choice([*ROLE_CODES, "SUPPORTER", "KEEPER"]))
    return TeamMessage(
        player_number=int(rng.integers(1, 256)), team=int(rng.integers(0, 256)),
        pose_field=pose,
        ball_relative=(_float(rng, DISTANCE_LIMIT_M, 4.0), _float(rng, DISTANCE_LIMIT_M, 4.0)),
        ball_age_s=float(rng.choice([math.inf, _float(rng, TIME_LIMIT_S, 10.0, False)])),
        ball_seen=bool(rng.random() < 0.6),
        chase_time_s=float(rng.choice([math.inf, _float(rng, TIME_LIMIT_S, 30.0, False)])),
        distance_to_own_goal_m=_float(rng, DISTANCE_LIMIT_M, 9.0, False), role=role,
        calling=bool(rng.random() < 0.5), fallen=bool(rng.random() < 0.2),
        sequence=int(rng.integers(0, 0x10000)), target_field=target,
        walk_speed_mps=_float(rng, SPEED_LIMIT_MPS, 0.5, False),
        lined_up=bool(rng.random() < 0.3), slot=int(rng.integers(0, 256)),
    )  # fmt: skip


def test_round_trip_is_the_wires():
    rng = np.random.default_rng(1650)
    seen = {fast.WIRE_OK: 0, fast.WIRE_UNFIT: 0, fast.WIRE_REFUSED: 0}
    for _ in range(5000):
        msg = random_message(rng)
        packed = fast.pack_message(msg)
        status, heard = fast.round_trip(packed)
        seen[status] += 1
        try:
            data = encode(msg)
        except ValueError:
            assert status == fast.WIRE_UNFIT, msg
            continue
        decoded = Decoder().decode(data, team=msg.team)
        if decoded is None:
            assert status == fast.WIRE_REFUSED, msg
            continue
        assert status == fast.WIRE_OK, msg
        assert same(tuple(heard), tuple(fast.pack_message(decoded))), (msg, decoded)
    assert min(seen.values()) > 100  # every outcome was tried


def test_pack_message_fields():
    msg = TeamMessage(3, 1, (1.0, -2.0, 0.5), (0.25, 0.0), 0.5, True, 2.0, 3.0, "DEFENDER",
                      True, False, sequence=7, target_field=None, walk_speed_mps=0.3,
                      lined_up=True, slot=2)  # fmt: skip
    m = fast.pack_message(msg)
    assert (m[fast.M_NUMBER], m[fast.M_Y], m[fast.M_ROLE], m[fast.M_HAS_TARGET]) == (
        3.0, -2.0, float(ROLE_CODES["DEFENDER"]), 0.0)  # fmt: skip
    assert (m[fast.M_CALLING], m[fast.M_LINED_UP], m[fast.M_SLOT]) == (1.0, 1.0, 2.0)
