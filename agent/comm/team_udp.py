"""Team communication over UDP, in the ``coordination`` message format.

SPL: UDP port 10000 + team number, at most 128 bytes per message. The socket binds the
interface it is given (loopback in tests and simulation, the field network on a robot); an
offset moves every port, so two matches on one machine never collide. Packets are sent to a
destination: the field's broadcast address on a robot, the match's relay in simulation.

Receiving is a trust boundary: every datagram goes through a ``coordination.messages.Decoder``,
which counts and drops what is malformed; nothing raises into the caller.
"""

from __future__ import annotations

import select
import socket
import time
from dataclasses import dataclass

from coordination.messages import MAX_PACKET_BYTES, Decoder, TeamMessage

TEAM_PORT_BASE = 10000
_RECV_BYTES = 2048  # larger than any valid packet, so an oversized one is seen and counted


def team_port(team: int, offset: int = 0) -> int:
    """SPL's team port, moved by ``offset``."""
    return TEAM_PORT_BASE + team + offset


@dataclass(frozen=True)
class TeamUdpConfig:
    """team: the team number (and the wire's team byte). interface: the address to bind.
    port: where to listen (None: the team port; 0: any free port). destination: where sends
    go ((address, port); None: the broadcast address of the team port)."""

    team: int
    interface: str = "127.0.0.1"
    port_offset: int = 0
    port: int | None = None
    destination: tuple[str, int] | None = None


class Inbox:
    """A bound UDP socket read without blocking: what has arrived, or what arrives within a
    deadline."""

    def __init__(self, interface: str, port: int, *, broadcast: bool = False) -> None:
        self._sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        try:
            self._sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
            if broadcast:
                self._sock.setsockopt(socket.SOL_SOCKET, socket.SO_BROADCAST, 1)
            self._sock.bind((interface, port))
            self._sock.setblocking(False)
        except OSError:
            self._sock.close()
            raise
        self.port = self._sock.getsockname()[1]
        self.received = 0
        self.last_sender: str | None = None  # the address the newest datagram came from

    def receive_packets(self, limit: int = 256) -> list[bytes]:
        """Every datagram waiting now (up to ``limit``), without blocking."""
        out = []
        for _ in range(limit):
            try:
                data, (host, _) = self._sock.recvfrom(_RECV_BYTES)
            except (BlockingIOError, InterruptedError):
                break
            except OSError:  # e.g. ICMP port unreachable from an earlier send on loopback
                continue
            out.append(data)
            self.last_sender = host
        self.received += len(out)
        return out

    def wait_packets(self, count: int, timeout_s: float) -> list[bytes]:
        """At least ``count`` datagrams if they come within ``timeout_s``, else what came."""
        out = self.receive_packets()
        deadline = time.monotonic() + timeout_s
        while len(out) < count:
            left = deadline - time.monotonic()
            if left <= 0:
                break
            ready, _, _ = select.select([self._sock], [], [], left)
            if ready:
                out.extend(self.receive_packets())
        return out

    def fileno(self) -> int:
        return self._sock.fileno()

    def close(self) -> None:
        self._sock.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


class TeamUdp(Inbox):
    """One robot's team socket."""

    def __init__(self, config: TeamUdpConfig) -> None:
        self.config = config
        self.decoder = Decoder()
        self.sent = 0
        port = team_port(config.team, config.port_offset) if config.port is None else config.port
        super().__init__(config.interface, port, broadcast=config.destination is None)
        self.destination = config.destination or (
            "<broadcast>",
            team_port(config.team, config.port_offset),
        )

    def send(self, payload: bytes) -> None:
        """Send one packet; ValueError for more than 128 bytes (the SPL limit)."""
        if len(payload) > MAX_PACKET_BYTES:
            raise ValueError(
                f"a team packet is at most {MAX_PACKET_BYTES} bytes, not {len(payload)}"
            )
        self._sock.sendto(payload, self.destination)
        self.sent += 1

    def decode(self, packets: list[bytes]) -> list[TeamMessage]:
        """The well-formed messages of this team among ``packets``; the rest is counted in
        ``decoder.stats`` and dropped."""
        out = []
        for p in packets:
            msg = self.decoder.decode(p, team=self.config.team)
            if msg is not None:
                out.append(msg)
        return out
