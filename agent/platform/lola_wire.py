"""LoLA's bytes: the msgpack maps the Nao V6's hardware interface exchanges over its Unix
stream socket (DESIGN.md).

Every 12 ms the robot side sends one map of sensor values (``SENSOR_KEYS``: 25-joint arrays in
LoLA's order, the inertial unit, FSRs, battery, ...; at most ``MAX_SENSOR_BYTES``); the
client answers with one map of ``Position`` and ``Stiffness`` (25 each) and the LED arrays
(``ACTUATOR_KEYS``). Both sides check what they read against these tables, and a map that
does not fit is a ``LolaError`` that names the key and what was expected.

Units: radians, m/s^2, rad/s, amperes, degrees Celsius; LoLA's FSRs weigh in kilograms.

>>> frame = decode_sensors(msgpack.unpackb(encode_sensors(standing_sensor_map())))
>>> frame["Position"][0], len(frame["FSR"])
(0.0, 8)
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import msgpack

from agent.platform.base import JOINT_COUNT, Leds

DEFAULT_SOCKET = "/tmp/robocup"
CYCLE_S = 0.012
MAX_SENSOR_BYTES = 896
GRAVITY = 9.81

#: Key -> number of values, in the robot's sensor map.
SENSOR_KEYS: dict[str, int] = {
    "Stiffness": JOINT_COUNT,
    "Position": JOINT_COUNT,
    "Temperature": JOINT_COUNT,
    "Current": JOINT_COUNT,
    "Battery": 4,  # charge (0..1), status, current (A), temperature (C)
    "Accelerometer": 3,
    "Gyroscope": 3,
    "Angles": 2,  # torso roll, pitch
    "Sonar": 2,  # left, right (m)
    "FSR": 8,  # left foot FL, FR, RL, RR, right foot FL, FR, RL, RR (kg)
    "Touch": 14,
    "Status": JOINT_COUNT,
    "RobotConfig": 4,  # body id, body version, head id, head version (strings)
}
#: Key -> number of values, in the client's answer.
ACTUATOR_KEYS: dict[str, int] = {
    "Position": JOINT_COUNT,
    "Stiffness": JOINT_COUNT,
    "Chest": 3,
    "LEar": 10,
    "REar": 10,
    "LEye": 24,  # 8 reds, 8 greens, 8 blues
    "REye": 24,
    "LFoot": 3,
    "RFoot": 3,
    "Skull": 12,
}
_STRINGS = {"RobotConfig"}


class LolaError(RuntimeError):
    """Something on the LoLA socket was not as LoLA speaks it, or the other side went away."""


def _check_map(obj: Any, keys: Mapping[str, int], what: str) -> dict[str, list]:
    if not isinstance(obj, dict):
        raise LolaError(f"{what} is a {type(obj).__name__}, not a map")
    out: dict[str, list] = {}
    for key, count in keys.items():
        if key not in obj:
            raise LolaError(f"{what} has no key {key!r}")
        values = obj[key]
        if not isinstance(values, (list, tuple)) or len(values) != count:
            got = len(values) if isinstance(values, (list, tuple)) else type(values).__name__
            raise LolaError(f"{what} key {key!r} holds {got} values, expected {count}")
        if key in _STRINGS:
            if not all(isinstance(v, str) for v in values):
                raise LolaError(f"{what} key {key!r} must hold strings")
        else:
            for v in values:
                if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
                    raise LolaError(f"{what} key {key!r} holds {v!r}, expected finite numbers")
        out[key] = list(values)
    return out


def decode_sensors(obj: Any) -> dict[str, list]:
    """The robot's sensor map, checked (extra keys are ignored, as newer LoLAs add some)."""
    return _check_map(obj, SENSOR_KEYS, "sensor map")


def decode_actuators(obj: Any) -> dict[str, list]:
    """A client's answer, checked."""
    return _check_map(obj, ACTUATOR_KEYS, "answer")


def encode_sensors(values: Mapping[str, Sequence]) -> bytes:
    """The robot side's bytes (floats as 32-bit, as LoLA sends them)."""
    return msgpack.packb({k: list(values[k]) for k in SENSOR_KEYS}, use_single_float=True)


def _rgb(colour: tuple[float, float, float] | None, previous: Sequence[float]) -> list[float]:
    return list(previous) if colour is None else [float(min(max(c, 0.0), 1.0)) for c in colour]


def _eye(colour: tuple[float, float, float] | None, previous: Sequence[float]) -> list[float]:
    if colour is None:
        return list(previous)
    r, g, b = _rgb(colour, ())
    return [r] * 8 + [g] * 8 + [b] * 8


def led_arrays(leds: Leds | None, previous: Mapping[str, Sequence[float]]) -> dict[str, list]:
    """LoLA's LED arrays for ``leds``; groups ``leds`` leaves as ``None`` keep ``previous``."""
    leds = leds or Leds()
    return {
        "Chest": _rgb(leds.chest, previous["Chest"]),
        "LEar": list(previous["LEar"]),
        "REar": list(previous["REar"]),
        "LEye": _eye(leds.left_eye, previous["LEye"]),
        "REye": _eye(leds.right_eye, previous["REye"]),
        "LFoot": _rgb(leds.left_foot, previous["LFoot"]),
        "RFoot": _rgb(leds.right_foot, previous["RFoot"]),
        "Skull": list(previous["Skull"]),
    }


def dark_leds() -> dict[str, list]:
    return {k: [0.0] * n for k, n in ACTUATOR_KEYS.items() if k not in ("Position", "Stiffness")}


def encode_actuators(
    positions: Sequence[float], stiffness: Sequence[float], leds: Mapping[str, Sequence[float]]
) -> bytes:
    """The client's answer."""
    answer = {"Position": list(positions), "Stiffness": list(stiffness)}
    answer.update({k: list(v) for k, v in leds.items()})
    decode_actuators(answer)  # never send what LoLA could not read
    return msgpack.packb(answer, use_single_float=True)


def standing_sensor_map() -> dict[str, list]:
    """A plausible sensor map of a robot standing still with every joint at zero."""
    return {
        "Stiffness": [0.0] * JOINT_COUNT,
        "Position": [0.0] * JOINT_COUNT,
        "Temperature": [30.0] * JOINT_COUNT,
        "Current": [0.0] * JOINT_COUNT,
        "Battery": [1.0, 0.0, -0.5, 30.0],
        "Accelerometer": [0.0, 0.0, -GRAVITY],
        "Gyroscope": [0.0, 0.0, 0.0],
        "Angles": [0.0, 0.0],
        "Sonar": [2.55, 2.55],
        "FSR": [0.65] * 8,
        "Touch": [0.0] * 14,
        "Status": [0] * JOINT_COUNT,
        "RobotConfig": ["emulator", "6.0.0", "emulator", "6.0.0"],
    }


def unpacker() -> msgpack.Unpacker:
    """A stream decoder with limits that fit LoLA's small maps (a hostile peer cannot make it
    allocate much)."""
    return msgpack.Unpacker(
        raw=False, max_buffer_size=1 << 20, max_array_len=64, max_map_len=64, max_str_len=256
    )


def next_maps(decoder: msgpack.Unpacker, data: bytes, what: str) -> list[Any]:
    """Feed ``data``; every complete object now available. Bytes that are not msgpack are a
    ``LolaError``."""
    try:
        decoder.feed(data)
        return list(decoder)
    except Exception as exc:  # msgpack raises several types for bad bytes
        raise LolaError(f"malformed {what}: {type(exc).__name__}: {exc}") from None
