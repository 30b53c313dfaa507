"""The Nao V6 body through LoLA: ``LolaPlatform`` implements ``agent.platform.base.Platform``
over LoLA's Unix stream socket (default ``/tmp/robocup``).

``sense()`` waits for the robot's next sensor map (one every 12 ms), checks it, and returns a
``SensorFrame``: joints in LoLA's order, the inertial unit, each foot's FSR force in newtons
(the engine's foot contact reads them), the fall detector's verdict (``fallen``), and the
odometry of the motion engine's last step.
``act()`` answers with positions and stiffnesses: a ``JointCommand`` is sent clamped to the
joint limits; a ``MotionRequest`` goes through the ``MotionEngine`` first (LoLA has no walk
of its own).

An answer sent more than one cycle after its sensor map arrived is *late*: counted in
``stats.late`` (and so are maps that had piled up unread, ``stats.skipped``). A closed socket,
a silent robot or a map LoLA would not send is a ``LolaError`` with the reason; ``close()``
then leaves everything tidy.
"""

from __future__ import annotations

import math
import select
import socket
import time
from collections.abc import Callable
from dataclasses import dataclass

from agent.motion import joints
from agent.motion.engine import MotionEngine
from agent.platform import lola_wire as wire
from agent.platform.base import (
    HeadRequest,
    Inertial,
    JointCommand,
    Leds,
    MotionRequest,
    SensorFrame,
)
from agent.platform.lola_wire import LolaError
from agent.platform.sensing import FALLEN, FallDetector, FallStatus


@dataclass
class LolaStats:
    cycles: int = 0
    late: int = 0  # answers sent later than one cycle after their sensor map
    skipped: int = 0  # sensor maps that were already stale when read
    max_answer_s: float = 0.0
    sounds_dropped: int = 0

    def report(self) -> str:
        return (
            f"{self.cycles} cycles, {self.late} late answers, {self.skipped} stale sensor "
            f"maps skipped, slowest answer {self.max_answer_s * 1000:.2f} ms"
        )


class LolaPlatform:
    """The body on the other end of LoLA's socket."""

    cycle_s = wire.CYCLE_S
    accepts_joints = True

    def __init__(
        self,
        path: str = wire.DEFAULT_SOCKET,
        *,
        engine: MotionEngine | None = None,
        timeout_s: float = 1.0,
        connect_timeout_s: float = 2.0,
        sound_player: Callable[[str], None] | None = None,
    ) -> None:
        self.path = str(path)
        self.timeout_s = timeout_s
        self.engine = engine or MotionEngine(cycle_s=self.cycle_s)
        self.stats = LolaStats()
        self.fall = FallDetector()
        self.fall_status = FallStatus("upright", 0.0, None)
        self.sound_player = sound_player
        self._decoder = wire.unpacker()
        self._pending: list = []
        self._leds = wire.dark_leds()
        self._received_at: float | None = None
        self._frame: SensorFrame | None = None
        self._sock: socket.socket | None = _connect(self.path, connect_timeout_s)

    def __enter__(self) -> LolaPlatform:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    # --- Platform ----------------------------------------------------------------------------

    def sense(self) -> SensorFrame:
        raw = self._next_map()
        self._received_at = time.monotonic()
        values = wire.decode_sensors(raw)
        self.stats.cycles += 1
        inertial = Inertial(
            accelerometer=tuple(values["Accelerometer"]),
            gyroscope=tuple(values["Gyroscope"]),
            angles=tuple(values["Angles"]),
        )
        self.fall_status = self.fall.update(inertial, self.cycle_s)
        fsr = values["FSR"]
        force = (sum(fsr[:4]) * wire.GRAVITY, sum(fsr[4:]) * wire.GRAVITY)
        self._frame = SensorFrame(
            time_s=(self.stats.cycles + self.stats.skipped) * self.cycle_s,
            joints=tuple(values["Position"]),
            inertial=inertial,
            fsr=force,
            battery=float(values["Battery"][0]),
            odometry=self.engine.last_odometry,
            fallen=self.fall_status.state == FALLEN,
        )
        return self._frame

    def act(
        self,
        motion: MotionRequest | JointCommand,
        head: HeadRequest | None = None,
        leds: Leds | None = None,
        sounds: tuple[str, ...] = (),
    ) -> None:
        if self._frame is None:
            raise LolaError("act() before sense(): LoLA answers a sensor map")
        if isinstance(motion, MotionRequest):
            command = self.engine.step(self._frame, motion, head)
        elif isinstance(motion, JointCommand):
            command = safe_command(motion)
        else:
            raise TypeError(f"act() takes a MotionRequest or a JointCommand, not {motion!r}")
        self._leds = wire.led_arrays(leds, self._leds)
        self._send(wire.encode_actuators(command.positions, command.stiffness, self._leds))
        for sound in sounds:  # LoLA has no speaker of its own
            if self.sound_player is None:
                self.stats.sounds_dropped += 1
            else:
                self.sound_player(sound)
        if self._received_at is not None:
            took = time.monotonic() - self._received_at
            self.stats.max_answer_s = max(self.stats.max_answer_s, took)
            if took > self.cycle_s:
                self.stats.late += 1
            self._received_at = None

    def close(self) -> None:
        if self._sock is not None:
            self._sock.close()
            self._sock = None

    # --- the socket --------------------------------------------------------------------------

    def _next_map(self):
        sock = self._require_socket()
        deadline = time.monotonic() + self.timeout_s
        while not self._pending:
            wait = deadline - time.monotonic()
            ready = select.select([sock], [], [], max(0.0, wait))[0] if wait > 0 else []
            if not ready:
                raise LolaError(f"no sensor map from LoLA at {self.path} within {self.timeout_s} s")
            self._read(sock)
        # Maps that piled up while we were busy are stale: take the newest.
        while select.select([sock], [], [], 0)[0]:
            if not self._read(sock, closed_ok=True):
                break
        self.stats.skipped += len(self._pending) - 1
        newest = self._pending[-1]
        self._pending = []
        return newest

    def _read(self, sock: socket.socket, closed_ok: bool = False) -> bool:
        try:
            chunk = sock.recv(65536)
        except OSError as exc:
            raise LolaError(f"LoLA socket {self.path} failed: {exc.strerror}") from None
        if not chunk:
            if closed_ok and self._pending:
                return False
            raise LolaError(f"LoLA closed the connection at {self.path}")
        self._pending.extend(wire.next_maps(self._decoder, chunk, "sensor map"))
        return True

    def _send(self, data: bytes) -> None:
        sock = self._require_socket()
        try:
            sock.sendall(data)
        except OSError as exc:
            raise LolaError(f"LoLA closed the connection at {self.path}: {exc.strerror}") from None

    def _require_socket(self) -> socket.socket:
        if self._sock is None:
            raise LolaError("the LoLA connection is closed")
        return self._sock


def safe_command(command: JointCommand) -> JointCommand:
    """``command`` with every position inside its joint's limits (NaN: the range's middle)
    and every stiffness in 0..1 (NaN: 0): what reaches the motors never leaves its limits,
    whoever computed it."""
    positions = joints.to_lola(joints.clamp(joints.from_lola(command.positions)))
    stiffness = tuple(0.0 if math.isnan(s) else min(max(s, 0.0), 1.0) for s in command.stiffness)
    return JointCommand(positions, stiffness)


def _connect(path: str, timeout_s: float) -> socket.socket:
    """Connect, retrying until ``timeout_s`` (LoLA may be starting)."""
    deadline = time.monotonic() + timeout_s
    while True:
        sock = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        try:
            sock.connect(path)
            sock.settimeout(timeout_s)
            return sock
        except OSError as exc:
            sock.close()
            if time.monotonic() >= deadline:
                raise LolaError(f"cannot connect to LoLA at {path}: {exc.strerror}") from None
            time.sleep(0.02)
