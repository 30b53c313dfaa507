"""The simulated body with the agent's own ZMP walk (``playbook agent --walk zmp``): the world
is asked to move the robot by the walk's odometry, so it starts slowly, reaches the requested
speed, and stops moving when the agent kicks or stands still."""

import socket
import threading

import pytest

from agent.motion.odometer import WalkOdometer
from agent.platform.base import MotionKind, MotionRequest
from agent.platform.sim import SimPlatform
from coordination.sim import wire

HZ = 10


def _world(listener: socket.socket, requests: int, replies: list) -> None:
    """A world of one robot: configures it, then sends frames and keeps its answers."""
    conn, _ = listener.accept()
    with conn:
        assert wire.receive(conn, 5.0)["type"] == "hello"
        wire.send(conn, {"type": "config", "decision_hz": HZ})
        for frame in range(requests):
            wire.send(conn, {"type": "frame", "frame": frame, "t": frame / HZ, "team": 0,
                             "gc": 0, "pose": [0.0, 0.0, 0.0], "ball": [1.0, 0.0],
                             "age": 0.0, "frames": 1, "fallen": False})  # fmt: skip
            reply = wire.receive(conn, 5.0)
            assert reply is not None
            replies.append(reply["motion"])


def _drive(requests: list[MotionRequest]) -> list:
    listener = socket.create_server(("127.0.0.1", 0))
    replies: list = []
    world = threading.Thread(target=_world, args=(listener, len(requests), replies))
    world.start()
    body = SimPlatform("127.0.0.1", listener.getsockname()[1], team=1, player=2,
                       team_port=0, gc_port=0, timeout_s=5.0, walk=WalkOdometer())  # fmt: skip
    try:
        for request in requests:
            body.sense()
            body.act(request)
    finally:
        body.close()
        world.join(timeout=10.0)
        listener.close()
    assert not world.is_alive()
    return replies


def test_the_world_moves_the_robot_by_the_walks_odometry():
    walk = MotionRequest(MotionKind.WALK, velocity=(0.2, 0.0, 0.0))
    replies = _drive([walk] * 40)
    reference = WalkOdometer()
    for kind, _, velocity in replies:
        assert kind == "walk"
        dx, dy, dh = reference.advance(walk, 1.0 / HZ)
        assert velocity == pytest.approx([dx * HZ, dy * HZ, dh * HZ], rel=1e-12, abs=1e-15)
    speeds = [v[0] for _, _, v in replies]
    # The walk accelerates within its limits: the first frame is slower than asked, and
    # after four seconds it walks at the requested 0.2 m/s on average over a step cycle.
    assert speeds[0] < 0.15
    settled = speeds[-6:]
    assert abs(sum(settled) / len(settled) - 0.2) < 0.03


def test_a_kick_is_passed_on_and_stops_the_walk():
    walk = MotionRequest(MotionKind.WALK, velocity=(0.2, 0.0, 0.0))
    kick = MotionRequest(MotionKind.KICK, foot="left")
    replies = _drive([walk] * 10 + [kick])
    assert replies[-1][0] == "kick"
    assert replies[-2][0] == "walk" and replies[-2][2][0] > 0.0
