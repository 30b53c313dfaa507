"""The GameController on the network: sends version 15 packets to the robots and, like the
real one, listens on both team ports and counts each team's messages against its budget."""

from __future__ import annotations

import select
import socket
import time

from agent.comm.gamecontroller import (
    GAMECONTROLLER_PORT,
    RETURN_PORT,
    PacketError,
    ReturnData,
    decode_return,
    encode,
)
from agent.comm.team_udp import team_port
from agent.gamecontroller.core import GameControllerCore

Address = tuple[str, int]
SEND_PERIOD_S = 0.5  # 2 Hz


class GameControllerServer:
    """``destinations``: where packets go (None: the broadcast address of port 3838 moved by
    ``port_offset``). ``team_ports``: the port to listen on per team number (None: SPL's
    10000 + team, moved by ``port_offset``; 0: any free port, read back in ``team_ports``)."""

    def __init__(
        self,
        core: GameControllerCore,
        *,
        interface: str = "127.0.0.1",
        port_offset: int = 0,
        destinations: list[Address] | None = None,
        team_ports: dict[int, int] | None = None,
        return_port: int | None = None,
    ) -> None:
        """``return_port``: where robots' return packets arrive (None: 3939 moved by
        ``port_offset``; 0: any free port)."""
        self.core = core
        self.sent = 0
        self.robots_heard: dict[tuple[int, int], ReturnData] = {}  # (team, player) -> newest
        self._returns: socket.socket | None = None
        self._out = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self._listen: dict[int, socket.socket] = {}
        try:
            if destinations is None:
                self._out.setsockopt(socket.SOL_SOCKET, socket.SO_BROADCAST, 1)
                destinations = [("<broadcast>", GAMECONTROLLER_PORT + port_offset)]
            self.destinations = list(destinations)
            for team in core.config.teams:
                port = team_port(team, port_offset) if team_ports is None else team_ports[team]
                s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
                self._listen[team] = s
                s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
                s.bind((interface, port))
                s.setblocking(False)
            r = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
            self._returns = r
            r.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
            r.bind((interface, RETURN_PORT + port_offset if return_port is None else return_port))
            r.setblocking(False)
        except OSError:
            self.close()
            raise
        self.team_ports = {t: s.getsockname()[1] for t, s in self._listen.items()}
        self.return_port = r.getsockname()[1]

    def send_packet(self) -> bytes:
        """Send the current game data to every destination; returns the packet."""
        packet = encode(self.core.data())
        for d in self.destinations:
            try:
                self._out.sendto(packet, d)
            except OSError:  # a destination that went away must not stop the game
                pass
        self.sent += 1
        return packet

    def poll(self, timeout_s: float = 0.0) -> int:
        """Count the team packets waiting (waiting up to ``timeout_s`` for the first);
        returns how many were counted."""
        assert self._returns is not None
        socks = [*self._listen.values(), self._returns]
        ready, _, _ = select.select(socks, [], [], max(0.0, timeout_s))
        if self._returns in ready:
            self._read_returns()
        n = 0
        for team, s in self._listen.items():
            if s not in ready:
                continue
            while True:
                try:
                    s.recvfrom(2048)
                except (BlockingIOError, InterruptedError):
                    break
                except OSError:
                    continue
                self.core.count_message(team)
                n += 1
        return n

    def _read_returns(self) -> None:
        assert self._returns is not None
        while True:
            try:
                data, _ = self._returns.recvfrom(2048)
            except (BlockingIOError, InterruptedError):
                return
            except OSError:
                continue
            try:
                r = decode_return(data)
            except PacketError:
                continue  # counted nowhere: a robot's bad answer must not stop the game
            self.robots_heard[(r.team, r.player)] = r

    def heard(self) -> int:
        return sum(self.core.counted)

    def wait_heard(self, total: int, timeout_s: float) -> bool:
        """Count until ``total`` team packets have been heard in all, or the time is up."""
        deadline = time.monotonic() + timeout_s
        self.poll()
        while self.heard() < total:
            left = deadline - time.monotonic()
            if left <= 0:
                return False
            self.poll(left)
        return True

    def close(self) -> None:
        self._out.close()
        for s in self._listen.values():
            s.close()
        if self._returns is not None:
            self._returns.close()

    def __enter__(self) -> GameControllerServer:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
