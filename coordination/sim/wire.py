"""The world server's control channel: msgpack maps over a loopback TCP stream, each
preceded by its length (uint32, little-endian). Used by the simulator (the world) and by the
agent's simulated body, which imports it from here."""

from __future__ import annotations

import select
import socket
import struct
import time
from dataclasses import asdict, fields, is_dataclass

import msgpack

from coordination.brain import BrainConfig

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


def brain_to_wire(b: BrainConfig) -> dict:
    """A team's ``BrainConfig`` as plain values: each field as it is, a field that is itself
    a dataclass (thresholds, the chase-time model, ...) as a map of its fields."""
    out = {}
    for f in fields(b):
        v = getattr(b, f.name)
        out[f.name] = asdict(v) if is_dataclass(v) else v
    return out


def brain_from_wire(d: dict) -> BrainConfig:
    """The ``BrainConfig`` of ``brain_to_wire``'s output; ValueError for what it cannot be."""
    default = BrainConfig()
    names = {f.name for f in fields(BrainConfig)}
    unknown = set(d) - names
    if unknown:
        raise ValueError(f"unknown brain settings: {', '.join(sorted(unknown))}")
    kw = {}
    for name, v in d.items():
        proto = getattr(default, name)
        if is_dataclass(proto):
            # Sequences come back from msgpack as lists: give the field's tuples back.
            v = type(proto)(**{k: tuple(x) if isinstance(x, list) else x for k, x in v.items()})
        kw[name] = v
    return BrainConfig(**kw)
