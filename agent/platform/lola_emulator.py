"""A LoLA emulator: a Unix-socket server that speaks LoLA's bytes (``lola_wire``) and is fed
by the Nao's kinematic model, so the motion loop runs (and is tested) without a robot.

Every cycle (12 ms) it sends one sensor map and reads whatever the client answered. The body
is kinematic: each stiff joint moves toward its commanded position at up to ``max_speed``;
the supporting sole (the lower one) stands flat on the ground, which gives the torso's tilt
(accelerometer, gyroscope, angles) and how the weight splits between the feet (FSRs).
``knock_over(side)`` lays the body on its front or back; it is upright again once the client
has tucked both legs under it (knees past 1.9 rad, hips past -0.8 rad).

A client that sends bytes LoLA would not understand, that answers nothing for ``stall_s``,
that stops reading, or that closes the socket ends its session with a message in
``stats.errors`` (or ``stats.closed``); the emulator then waits for the next client.
"""

from __future__ import annotations

import math
import os
import select
import socket
import stat
import threading
import time
from dataclasses import dataclass, field

import numpy as np

from agent.motion import joints, keyframes, nao
from agent.motion.cameras import torso_from_legs
from agent.motion.kinematics import forward
from agent.platform import lola_wire as wire
from agent.platform.base import JOINT_COUNT, LOLA_JOINTS

BODY_MASS_KG = 5.3


class EmulatedBody:
    """The kinematic Nao behind the emulator. Starts sitting, limp."""

    def __init__(self, max_speed: float = 7.0) -> None:
        self.max_speed = max_speed
        self.positions = np.array(joints.to_lola(keyframes.SIT))
        self.commanded = self.positions.copy()
        self.stiffness = np.zeros(JOINT_COUNT)
        self.lying: str | None = None
        self._angles = (0.0, 0.0)
        self._lows = np.array([nao.JOINT_LIMITS[n][0] for n in LOLA_JOINTS])
        self._highs = np.array([nao.JOINT_LIMITS[n][1] for n in LOLA_JOINTS])
        self.limit_violations = 0

    def knock_over(self, side: str) -> None:
        if side not in ("front", "back"):
            raise ValueError("side must be 'front' or 'back'")
        self.lying = side

    def command(self, answer: dict[str, list]) -> None:
        wanted = np.array(answer["Position"], dtype=float)
        outside = (wanted < self._lows - 1e-6) | (wanted > self._highs + 1e-6)
        self.limit_violations += int(outside.sum())
        self.commanded = np.clip(wanted, self._lows, self._highs)  # as the motors would
        self.stiffness = np.clip(np.array(answer["Stiffness"], dtype=float), 0.0, 1.0)

    def advance(self, dt: float) -> None:
        step = np.clip(self.commanded - self.positions, -self.max_speed * dt, self.max_speed * dt)
        self.positions = self.positions + np.where(self.stiffness > 0.0, step, 0.0)
        if self.lying:
            p = joints.from_lola(self.positions)
            tucked = min(p["LKneePitch"], p["RKneePitch"]) > 1.9
            if tucked and max(p["LHipPitch"], p["RHipPitch"]) < -0.8:
                self.lying = None

    def sensor_map(self, dt: float) -> dict[str, list]:
        values = wire.standing_sensor_map()
        values["Position"] = [float(v) for v in self.positions]
        values["Stiffness"] = [float(v) for v in self.stiffness]
        posture = joints.from_lola(self.positions)
        if self.lying:
            sign = 1.0 if self.lying == "front" else -1.0
            roll, pitch = 0.0, sign * math.pi / 2
            values["Accelerometer"] = [sign * wire.GRAVITY, 0.0, 0.0]
            values["FSR"] = [0.0] * 8
        else:
            left = joints.chain_angles(posture, "left_leg")
            right = joints.chain_angles(posture, "right_leg")
            torso = torso_from_legs(left, right)
            r = torso[:3, :3]
            roll, pitch = math.atan2(r[2, 1], r[2, 2]), math.asin(-max(-1.0, min(1.0, r[2, 0])))
            values["Accelerometer"] = [float(v) for v in r.T @ (0.0, 0.0, -wire.GRAVITY)]
            values["FSR"] = self._fsr(torso, left, right)
        values["Gyroscope"] = [(roll - self._angles[0]) / dt, (pitch - self._angles[1]) / dt, 0.0]
        values["Angles"] = [roll, pitch]
        self._angles = (roll, pitch)
        return values

    def _fsr(self, torso: np.ndarray, left, right) -> list[float]:
        soles = [torso @ forward("left_leg", left), torso @ forward("right_leg", right)]
        low = min(s[2, 3] for s in soles)
        down = [s[2, 3] < low + 0.005 for s in soles]
        # The weight splits by how close each standing sole is to below the torso.
        reach = [math.hypot(s[0, 3], s[1, 3]) + 1e-3 for s in soles]
        if all(down):
            share = [reach[1] / sum(reach), reach[0] / sum(reach)]
        else:
            share = [1.0 if down[0] else 0.0, 1.0 if down[1] else 0.0]
        return [BODY_MASS_KG * share[0] / 4] * 4 + [BODY_MASS_KG * share[1] / 4] * 4


@dataclass
class EmulatorStats:
    cycles: int = 0
    answers: int = 0
    missed: int = 0  # cycles that ended without an answer
    clients: int = 0
    errors: list[str] = field(default_factory=list)
    closed: list[str] = field(default_factory=list)


class LolaEmulator:
    """The server. ``start()`` serves in a thread until ``stop()``; or call ``serve()``."""

    def __init__(
        self,
        path: str = wire.DEFAULT_SOCKET,
        *,
        cycle_s: float = wire.CYCLE_S,
        stall_s: float = 1.0,
        body: EmulatedBody | None = None,
    ) -> None:
        self.path = str(path)
        self.cycle_s = cycle_s
        self.stall_s = stall_s
        self.body = body or EmulatedBody()
        self.stats = EmulatorStats()
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self._listener: socket.socket | None = None
        self.ready = threading.Event()

    def __enter__(self) -> LolaEmulator:
        return self.start()

    def __exit__(self, *exc) -> None:
        self.stop()

    def start(self) -> LolaEmulator:
        self._bind()
        self._thread = threading.Thread(target=self._serve_bound, name="lola-emulator", daemon=True)
        self._thread.start()
        return self

    def stop(self, timeout: float = 5.0) -> None:
        self._stop.set()
        if self._thread is not None:
            self._thread.join(timeout)
            self._thread = None
        self._close_listener()

    def serve(self, *, seconds: float | None = None, once: bool = False) -> EmulatorStats:
        """Serve in this thread until ``stop()``, ``seconds`` have passed, or (``once``) the
        first client's session has ended."""
        self._bind()
        try:
            self._serve_bound(seconds=seconds, once=once)
        finally:
            self._close_listener()
        return self.stats

    # --- the socket --------------------------------------------------------------------------

    def _bind(self) -> None:
        if self._listener is not None:
            return
        _remove_stale_socket(self.path)
        listener = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        try:
            listener.bind(self.path)
        except OSError as exc:
            listener.close()
            raise wire.LolaError(f"cannot listen on {self.path}: {exc.strerror}") from None
        listener.listen(1)
        listener.settimeout(0.05)
        self._listener = listener
        self.ready.set()

    def _close_listener(self) -> None:
        if self._listener is not None:
            self._listener.close()
            self._listener = None
            try:
                os.unlink(self.path)
            except FileNotFoundError:
                pass

    def _serve_bound(self, seconds: float | None = None, once: bool = False) -> None:
        end = None if seconds is None else time.monotonic() + seconds
        assert self._listener is not None
        while not self._stop.is_set() and (end is None or time.monotonic() < end):
            try:
                conn, _ = self._listener.accept()
            except TimeoutError:
                continue
            except OSError:
                break  # the listener was closed under us: stopping
            self.stats.clients += 1
            with conn:
                self._session(conn, end)
            if once:
                break

    def _session(self, conn: socket.socket, end: float | None) -> None:
        decoder = wire.unpacker()
        conn.settimeout(self.stall_s)
        silent = 0
        deadline = time.monotonic()
        while not self._stop.is_set() and (end is None or time.monotonic() < end):
            self.body.advance(self.cycle_s)
            data = wire.encode_sensors(self.body.sensor_map(self.cycle_s))
            try:
                conn.sendall(data)
            except TimeoutError:
                self.stats.errors.append(f"client stopped reading for {self.stall_s} s")
                return
            except OSError:
                self.stats.closed.append("client closed the connection")
                return
            self.stats.cycles += 1
            deadline += self.cycle_s
            outcome = self._collect(conn, decoder, deadline)
            if outcome is None:
                return
            silent = 0 if outcome else silent + 1
            if not outcome:
                self.stats.missed += 1
            if silent * self.cycle_s >= self.stall_s:
                self.stats.errors.append(f"client sent no answer for {self.stall_s} s")
                return
            now = time.monotonic()
            if deadline < now - self.stall_s:  # we fell far behind (a stopped process)
                deadline = now

    def _collect(self, conn: socket.socket, decoder, deadline: float) -> bool | None:
        """Read answers until ``deadline``: True if one came, False if none, None if the
        session is over."""
        answered = False
        while True:
            wait = deadline - time.monotonic()
            if wait <= 0:
                return answered
            ready, _, _ = select.select([conn], [], [], wait)
            if not ready:
                return answered
            try:
                chunk = conn.recv(4096)
            except OSError:
                chunk = b""
            if not chunk:
                self.stats.closed.append("client closed the connection")
                return None
            try:
                for obj in wire.next_maps(decoder, chunk, "answer"):
                    self.body.command(wire.decode_actuators(obj))
                    self.stats.answers += 1
                    answered = True
            except wire.LolaError as exc:
                self.stats.errors.append(str(exc))
                return None


def _remove_stale_socket(path: str) -> None:
    """A socket file left by a dead emulator is removed; a live one, or any other file, is
    an error rather than something to delete."""
    try:
        mode = os.stat(path).st_mode
    except FileNotFoundError:
        return
    if not stat.S_ISSOCK(mode):
        raise wire.LolaError(f"{path} exists and is not a socket")
    probe = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    try:
        probe.connect(path)
    except OSError:
        os.unlink(path)
        return
    finally:
        probe.close()
    raise wire.LolaError(f"{path} is in use by another LoLA server")
