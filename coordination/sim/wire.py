"""The world server's control channel: msgpack maps over a loopback TCP stream, each
preceded by its length (uint32, little-endian). Used by the simulator (the world) and by the
agent's simulated body, which imports it from here."""

from __future__ import annotations

import select
import socket
import struct
import time
from dataclasses import fields

import msgpack

from coordination.brain import BrainConfig
from coordination.roles import Thresholds

_LENGTH = struct.Struct("<I")
MAX_MESSAGE_BYTES = 1 << 20


class ChannelClosed(ConnectionError):
    """The other end went away (or sent something that is not a message)."""


def send(sock: socket.socket, message: dict) -> None:
    data = msgpack.packb(message, use_bin_type=True)
    try:
        sock.sendall(_LENGTH.pack(len(data)) + data)
    except OSError as exc:
        raise ChannelClosed(str(exc)) from None


def receive(sock: socket.socket, timeout_s: float | None = None) -> dict | None:
    """The next message; None when ``timeout_s`` passes first; ChannelClosed at the end."""
    deadline = None if timeout_s is None else time.monotonic() + timeout_s
    head = _exactly(sock, _LENGTH.size, deadline)
    if head is None:
        return None
    (n,) = _LENGTH.unpack(head)
    if n > MAX_MESSAGE_BYTES:
        raise ChannelClosed(f"message of {n} bytes")
    body = _exactly(sock, n, None if deadline is None else max(deadline, time.monotonic() + 5.0))
    if body is None:
        raise ChannelClosed("message cut short")
    try:
        message = msgpack.unpackb(body, raw=False)
    except Exception as exc:  # the other end is not speaking this protocol
        raise ChannelClosed(f"not a message: {exc}") from None
    if not isinstance(message, dict):
        raise ChannelClosed("not a map")
    return message


def _exactly(sock: socket.socket, n: int, deadline: float | None) -> bytes | None:
    buf = bytearray()
    while len(buf) < n:
        if deadline is not None:
            left = deadline - time.monotonic()
            if left <= 0:
                if buf:
                    raise ChannelClosed("message cut short")
                return None
            ready, _, _ = select.select([sock], [], [], left)
            if not ready:
                continue
        try:
            chunk = sock.recv(n - len(buf))
        except OSError as exc:
            raise ChannelClosed(str(exc)) from None
        if not chunk:
            raise ChannelClosed("connection closed")
        buf += chunk
    return bytes(buf)


_STRUCTURED = ("chaser_thresholds", "defender_thresholds", "robot", "chase")


def brain_to_wire(b: BrainConfig) -> dict:
    """A team's ``BrainConfig`` as plain values: the parameter table's fields as they are,
    the two threshold triples as lists. (The chase-time model's settings are not parameters
    of a scenario and keep their defaults.)"""
    out = {f.name: getattr(b, f.name) for f in fields(b) if f.name not in _STRUCTURED}
    for name in ("chaser_thresholds", "defender_thresholds"):
        t = getattr(b, name)
        out[name] = [t.epsilon, t.delta, t.lambda_]
    return out


def brain_from_wire(d: dict) -> BrainConfig:
    """The ``BrainConfig`` of ``brain_to_wire``'s output; ValueError for what it cannot be."""
    known = {f.name for f in fields(BrainConfig)} - set(_STRUCTURED)
    unknown = set(d) - known - {"chaser_thresholds", "defender_thresholds"}
    if unknown:
        raise ValueError(f"unknown brain settings: {', '.join(sorted(unknown))}")
    kw = {k: v for k, v in d.items() if k in known}
    for name in ("chaser_thresholds", "defender_thresholds"):
        if name in d:
            kw[name] = Thresholds(*d[name])
    return BrainConfig(**kw)
