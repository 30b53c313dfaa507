"""The robot's answer to the GameController: a version 4 return packet (``RGrt``) about once
a second, to the address the GameController's packets come from, on port 3939 (+ offset)."""

from __future__ import annotations

import math
import socket

from agent.behavior.geometry import to_robot
from agent.comm.gamecontroller import RETURN_PORT, encode_return
from agent.comm.team_udp import Inbox

RETURN_PERIOD_S = 1.0


class ReturnSender:
    def __init__(self, team: int, player: int, gc: Inbox, port_offset: int = 0) -> None:
        self.team = team
        self.player = player
        self.gc = gc
        self.port = RETURN_PORT + port_offset
        self.sent = 0
        self._last = -math.inf
        self._sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)

    def maybe_send(self, now: float, perceived) -> bool:
        """Send when a GameController has been heard and a period has passed."""
        host = self.gc.last_sender
        if host is None or now - self._last < RETURN_PERIOD_S:
            return False
        p = perceived
        seen = math.isfinite(p.ball_age)
        ball = to_robot(p.pose, *p.ball) if seen else (0.0, 0.0)
        packet = encode_return(self.player, self.team, fallen=p.fallen, pose=p.pose,
                               ball_age=p.ball_age if seen else None, ball=ball)  # fmt: skip
        try:
            self._sock.sendto(packet, (host, self.port))
        except OSError:
            return False
        self._last = now
        self.sent += 1
        return True

    def close(self) -> None:
        self._sock.close()
