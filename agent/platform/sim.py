"""The simulator as the agent's body: a ``Platform`` over the world server's control channel
(``coordination.sim.wire``). ``sense()`` waits for the world's next frame, with the
simulator's perception model as the percept; ``act()`` answers it with this frame's motion
request and what the world reports of the robot (its team decision and FSA states).

With a ``walk`` (``agent.motion.odometer.WalkOdometer``) the body walks as the agent's own
ZMP walk does: each frame the motion request drives that walk, and the world is asked to move
the robot by the walk's odometry over the frame (as a walk velocity, to which the world adds
the scenario's noise), so the simulated robot is as fast, and as slow to start, stop and turn,
as the real walk. Without one the world's walk model carries the request out itself.

With a ``camera`` (``agent.platform.sim_camera.SimCamera``: ``--perception vision``) the world
sends, ahead of each frame, a ``look``: where things truly are, which only the camera reads (to
render its image), and the walk's odometry of the frame before (the command the world's walk
carried out; the ZMP walk's own odometry with ``walk``). ``on_look(sensors)`` is called then,
so the agent sees while the world still waits for other robots. The head follows the head
requests. ``report_belief`` adds what the agent believes to the next answer, for the world
to measure."""

from __future__ import annotations

import socket

from agent.motion.odometer import WalkOdometer
from agent.platform.base import (
    HeadRequest,
    JointCommand,
    Leds,
    MotionKind,
    MotionRequest,
    SensorFrame,
)
from coordination.sim import wire


def decision_report(decision, states: tuple[str, str, str], sent: int) -> dict:
    """What a frame's answer tells the world of the robot besides its motion: the team
    decision (for the match's measures), the FSA states and the team packets sent so far."""
    return {
        "decision": {
            "role": decision.role, "sub_role": decision.sub_role,
            "formation": decision.formation, "chasing": decision.chasing,
            "backup": decision.backup, "ball": list(decision.ball),
            "ball_lost_for": decision.ball_lost_for, "chase_time": decision.chase_time,
        },
        "states": list(states), "sent": sent,
    }  # fmt: skip


def motion_to_wire(motion: MotionRequest) -> list:
    """A motion request as the world reads it: [kind, target (robot frame), velocity]."""
    target = list(motion.target) if motion.target is not None else [0.0, 0.0, 0.0]
    return [motion.kind.value, target, list(motion.velocity)]


class WorldEnded(Exception):
    """The world ended the match (or went away)."""


class SimPlatform:
    accepts_joints = False

    def __init__(
        self, host: str, port: int, *, team: int, player: int, team_port: int, gc_port: int,
        timeout_s: float = 60.0, walk: WalkOdometer | None = None,
    ) -> None:  # fmt: skip
        self.walk = walk
        self.camera = None  # a SimCamera, set by the agent for --perception vision
        self.on_look = None  # callable(SensorFrame), called as a look arrives
        self._odometry = (0.0, 0.0, 0.0)  # the ZMP walk's over the last frame
        self._looked: SensorFrame | None = None
        self._conn = socket.create_connection((host, port), timeout=timeout_s)
        self._conn.settimeout(None)
        wire.send(self._conn, {"type": "hello", "team": team, "player": player,
                               "team_port": team_port, "gc_port": gc_port})  # fmt: skip
        config = wire.receive(self._conn, timeout_s)
        if config is None or config.get("type") != "config":
            raise ConnectionError(f"the world did not configure this robot: {config!r}")
        self.config = config
        self.cycle_s = 1.0 / float(config["decision_hz"])
        self.frame = -1
        self.expected_team = 0  # team packets the world has sent to this robot so far
        self.expected_gc = 0  # GameController packets sent so far
        self._report: dict = {}

    def _receive(self) -> dict | None:
        try:
            msg = wire.receive(self._conn)
            while msg is not None and msg.get("type") == "look":
                self._look(msg)
                msg = wire.receive(self._conn)
        except wire.ChannelClosed as exc:
            raise WorldEnded(str(exc)) from None
        return msg

    def _look(self, msg: dict) -> None:
        odometry = self._odometry if self.walk is not None else msg["odometry"]
        self._looked = SensorFrame(time_s=float(msg["t"]), fallen=bool(msg["fallen"]),
                                   odometry=tuple(float(v) for v in odometry))  # fmt: skip
        if self.camera is not None:
            self.camera.see_world(msg["truth"])
        if self.on_look is not None:
            self.on_look(self._looked)

    def sense(self) -> SensorFrame:
        msg = self._receive()
        if msg is None or msg.get("type") != "frame":
            raise WorldEnded("the match is over")
        self.frame = msg["frame"]
        self.expected_team = int(msg["team"])
        self.expected_gc = int(msg["gc"])
        # Whether the world's network has a send slot for this robot now (its rate limit).
        self.may_send = bool(msg.get("may_send", True))
        percept = (tuple(msg["pose"]), tuple(msg["ball"]), float(msg["age"]),
                   int(msg["frames"]), bool(msg["fallen"]))  # fmt: skip
        looked, self._looked = self._looked, None
        odometry = looked.odometry if looked is not None else (0.0, 0.0, 0.0)
        return SensorFrame(time_s=float(msg["t"]), fallen=bool(msg["fallen"]), percept=percept,
                           odometry=odometry)  # fmt: skip

    def report(self, decision, states: tuple[str, str, str], sent: int) -> None:
        """What goes back with the next ``act()``: the team decision (for the match's
        measures), the FSA states (for the live view) and how many team packets were sent."""
        self._report = decision_report(decision, states, sent)

    def report_belief(self, belief: dict) -> None:
        """The agent's belief (``agent.world.estimated``'s ``wire()``) for the next answer."""
        self._report["belief"] = belief

    def act(
        self,
        motion: MotionRequest | JointCommand,
        head: HeadRequest | None = None,
        leds: Leds | None = None,
        sounds: tuple[str, ...] = (),
    ) -> None:
        if isinstance(motion, JointCommand):
            raise TypeError("the simulated body takes motion requests, not joint commands")
        if self.camera is not None:
            self.camera.move_head(head, self.cycle_s)
        if self.walk is not None:
            motion = self._by_walk(motion)
        reply = {"frame": self.frame, "motion": motion_to_wire(motion), **self._report}
        try:
            wire.send(self._conn, reply)
        except wire.ChannelClosed as exc:
            raise WorldEnded(str(exc)) from None

    def _by_walk(self, motion: MotionRequest) -> MotionRequest:
        """The request as the ZMP walk carries it out over one frame: its odometry as a walk
        velocity (a kick and the other keyframe motions stop the walk and are passed on)."""
        assert self.walk is not None
        dt = self.cycle_s
        dx, dy, dh = self.walk.advance(motion, dt)
        self._odometry = (dx, dy, dh)
        if motion.kind not in (MotionKind.WALK, MotionKind.WALK_TO, MotionKind.STAND):
            return motion
        return MotionRequest(MotionKind.WALK, velocity=(dx / dt, dy / dt, dh / dt))

    def close(self) -> None:
        self._conn.close()
