"""LoLA: the joint order both ways, the wire format, and the emulator and platform end to end
(sockets in a temporary folder, bounded waits, everything stops by itself)."""

import os
import socket
import threading
import time

import msgpack
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from agent.motion import joints, keyframes, nao
from agent.motion.loop import constant, run_motion_loop
from agent.platform import lola_wire as wire
from agent.platform.base import (
    JOINT_COUNT,
    LOLA_JOINTS,
    HeadRequest,
    JointCommand,
    Leds,
    MotionKind,
    MotionRequest,
    Platform,
)
from agent.platform.lola import LolaPlatform, safe_command
from agent.platform.lola_emulator import LolaEmulator
from agent.platform.lola_wire import LolaError

STAND = MotionRequest(MotionKind.STAND)


def wait_for(condition, timeout=5.0):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if condition():
            return True
        time.sleep(0.005)
    return condition()


@pytest.fixture
def sock_path(tmp_path):
    return str(tmp_path / "robocup")


@pytest.fixture
def emulator(sock_path):
    # Patient enough that a busy test machine does not look like a stalled client.
    emu = LolaEmulator(sock_path, stall_s=3.0).start()
    yield emu
    emu.stop()


@pytest.fixture
def impatient(sock_path):
    emu = LolaEmulator(sock_path, stall_s=0.3).start()
    yield emu
    emu.stop()


# --- joint order ---------------------------------------------------------------------------


def test_lola_order_to_names_and_back():
    values = tuple(float(i) / 10 for i in range(JOINT_COUNT))
    posture = joints.from_lola(values)
    # DESIGN.md's order, spot-checked by position.
    assert posture["HeadYaw"] == 0.0 and posture["HeadPitch"] == 0.1
    assert posture["LHipYawPitch"] == 0.7 and posture["RHipRoll"] == 1.3
    assert posture["RShoulderPitch"] == 1.8 and posture["RWristYaw"] == 2.2
    assert posture["LHand"] == 2.3 and posture["RHand"] == 2.4
    assert posture["RHipYawPitch"] == posture["LHipYawPitch"]  # one motor
    assert joints.to_lola(posture) == values


def test_names_to_lola_order_and_back():
    posture = {name: 0.01 * i for i, name in enumerate(joints.NAMES) if name != "RHipYawPitch"}
    values = joints.to_lola(posture)
    assert [values[LOLA_JOINTS.index(n)] for n in posture] == list(posture.values())
    back = joints.from_lola(values)
    assert {k: back[k] for k in posture} == posture


def test_an_unknown_joint_name_is_refused():
    with pytest.raises(ValueError, match="unknown joint 'LTail'"):
        joints.to_lola({"LTail": 1.0})


# --- wire ----------------------------------------------------------------------------------


def test_a_sensor_map_fits_in_lolas_896_bytes():
    assert len(wire.encode_sensors(wire.standing_sensor_map())) <= wire.MAX_SENSOR_BYTES


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (lambda m: m.pop("Gyroscope"), "sensor map has no key 'Gyroscope'"),
        (lambda m: m.__setitem__("Position", [0.0] * 3), "'Position' holds 3 values, expected 25"),
        (lambda m: m.__setitem__("Angles", [0.0, float("nan")]), "'Angles' holds nan"),
        (lambda m: m.__setitem__("FSR", "heavy"), "'FSR' holds str values, expected 8"),
    ],
)
def test_malformed_sensor_maps_are_named(change, message):
    values = wire.standing_sensor_map()
    change(values)
    with pytest.raises(LolaError, match=message):
        wire.decode_sensors(values)
    with pytest.raises(LolaError, match="sensor map is a list, not a map"):
        wire.decode_sensors([1, 2])


def test_led_groups_left_alone_keep_their_colour():
    first = wire.led_arrays(Leds(chest=(1.0, 0.0, 0.0), left_eye=(0.0, 0.0, 1.0)), wire.dark_leds())
    again = wire.led_arrays(Leds(right_foot=(0.0, 1.0, 0.0)), first)
    assert again["Chest"] == [1.0, 0.0, 0.0] and again["LEye"] == [0.0] * 16 + [1.0] * 8
    assert again["RFoot"] == [0.0, 1.0, 0.0]


# --- emulator and platform -----------------------------------------------------------------


def test_round_trip_the_body_stands_as_commanded(emulator, sock_path):
    with LolaPlatform(sock_path) as body:
        assert isinstance(body, Platform)
        report = run_motion_loop(body, constant(STAND, HeadRequest(0.4, 0.1)), cycles=250)
        frame = body.sense()
        assert report.error is None and report.cycles == 250
        assert report.state == "standing"
        # The emulator's joints reached the stand posture the engine commanded.
        stand = joints.to_lola({**keyframes.STAND, "HeadYaw": 0.4, "HeadPitch": 0.1})
        assert frame.joints == pytest.approx(stand, abs=2e-3)
        assert not frame.fallen and body.engine.contact.left and body.engine.contact.right
        assert frame.fsr[0] == pytest.approx(frame.fsr[1], rel=0.05)
        assert frame.inertial.accelerometer == pytest.approx((0, 0, -9.81), abs=0.01)
    assert wait_for(lambda: emulator.stats.closed)
    assert emulator.stats.errors == [] and emulator.stats.answers >= 240
    assert emulator.body.limit_violations == 0


def test_a_joint_command_is_sent_as_it_is(emulator, sock_path):
    positions = joints.to_lola(keyframes.SIT)
    with LolaPlatform(sock_path) as body:
        for _ in range(5):
            body.sense()
            body.act(JointCommand(positions, (0.5,) * JOINT_COUNT))
        assert wait_for(lambda: emulator.stats.answers >= 5)
    assert tuple(emulator.body.commanded) == pytest.approx(positions, abs=1e-6)  # float32
    assert tuple(emulator.body.stiffness) == pytest.approx((0.5,) * JOINT_COUNT)


def test_walking_on_the_emulator_moves_the_odometry(emulator, sock_path):
    with LolaPlatform(sock_path) as body:
        walk = MotionRequest(MotionKind.WALK, velocity=(0.2, 0.0, 0.0))
        report = run_motion_loop(body, constant(walk), seconds=4.0)
        frame = body.sense()
    assert report.error is None and report.state == "walking"
    assert 0.1 < report.odometry[0] < 0.8
    assert frame.odometry[0] > 0.0  # the last step's motion, robot frame


def test_a_fall_is_detected_and_the_robot_gets_up(emulator, sock_path):
    with LolaPlatform(sock_path) as body:
        run_motion_loop(body, constant(STAND), cycles=200)
        emulator.body.knock_over("back")
        states = []
        up_again = threading.Event()

        def decide(frame):
            states.append((frame.fallen, body.engine.state))
            if (True, "lying_back") in states and states[-1] == (False, "standing"):
                up_again.set()
            return MotionRequest(MotionKind.STAND_UP), None

        run_motion_loop(body, decide, seconds=10.0, stop=up_again)
    assert (True, "lying_back") in states
    assert ("stand_up_back" in {s for _, s in states}) and states[-1] == (False, "standing")


def test_a_late_answer_is_counted(emulator, sock_path):
    with LolaPlatform(sock_path) as body:
        for _ in range(3):
            body.sense()
            time.sleep(body.cycle_s * 2)  # a slow decision
            body.act(STAND)
        assert body.stats.late == 3
        assert "3 late answers" in body.stats.report()


def test_a_client_that_reads_but_never_answers_is_dropped_with_a_reason(impatient, sock_path):
    emulator = impatient
    with socket.socket(socket.AF_UNIX, socket.SOCK_STREAM) as raw:
        raw.connect(sock_path)
        raw.settimeout(5.0)
        while raw.recv(65536):  # read everything, answer nothing, until the emulator hangs up
            pass
    assert emulator.stats.errors == ["client sent no answer for 0.3 s"]
    assert emulator.stats.missed >= 0.3 / 0.012 - 1
    # ... and serves the next client.
    with LolaPlatform(sock_path) as body:
        assert body.sense().joints


def test_a_client_that_stops_reading_is_dropped_with_a_reason(impatient, sock_path):
    emulator = impatient
    with socket.socket(socket.AF_UNIX, socket.SOCK_STREAM) as raw:
        raw.connect(sock_path)
        assert wait_for(lambda: emulator.stats.errors)
        assert emulator.stats.errors[0] in (
            "client stopped reading for 0.3 s",  # its socket buffer filled first
            "client sent no answer for 0.3 s",
        )
    # ... and serves the next client.
    with LolaPlatform(sock_path) as body:
        assert body.sense().joints


@pytest.mark.parametrize(
    ("payload", "message"),
    [
        (b"\xc1\xc1\xc1", "malformed answer: "),
        (msgpack.packb({"Position": [0.0] * 25}), "answer has no key 'Stiffness'"),
        (msgpack.packb([1, 2, 3]), "answer is a list, not a map"),
    ],
)
def test_a_malformed_answer_ends_the_session_with_a_reason(emulator, sock_path, payload, message):
    with socket.socket(socket.AF_UNIX, socket.SOCK_STREAM) as raw:
        raw.connect(sock_path)
        raw.settimeout(5.0)
        raw.recv(4096)
        raw.sendall(payload)
        assert wait_for(lambda: emulator.stats.errors)
        assert emulator.stats.errors[0].startswith(message)


def fake_lola(path, payloads):
    """A server that sends ``payloads`` to its first client, then hangs up."""
    server = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    server.bind(path)
    server.listen(1)
    server.settimeout(5.0)

    def serve():
        with server:
            conn, _ = server.accept()
            with conn:
                for payload in payloads:
                    conn.sendall(payload)
                conn.recv(1)

    thread = threading.Thread(target=serve, daemon=True)
    thread.start()
    return thread


@pytest.mark.parametrize(
    ("payload", "message"),
    [
        (b"\xc1", "malformed sensor map"),
        (msgpack.packb({"Position": [0.0] * 25}), "sensor map has no key 'Stiffness'"),
    ],
)
def test_a_malformed_sensor_map_is_a_clear_error(sock_path, payload, message):
    thread = fake_lola(sock_path, [payload])
    body = LolaPlatform(sock_path, timeout_s=2.0)
    with pytest.raises(LolaError, match=message):
        body.sense()
    body.close()
    body.close()  # idempotent
    thread.join(5.0)
    assert not thread.is_alive()


def test_a_closed_socket_is_a_clear_error_on_the_client(sock_path):
    emu = LolaEmulator(sock_path).start()
    body = LolaPlatform(sock_path)
    body.sense()
    emu.stop()
    with pytest.raises(LolaError, match="closed the connection"):
        for _ in range(200):  # maps already queued are read first
            body.sense()
            body.act(STAND)
    body.close()


def test_a_client_that_closes_ends_its_session_cleanly(emulator, sock_path):
    body = LolaPlatform(sock_path)
    body.sense()
    body.close()
    assert wait_for(lambda: emulator.stats.closed == ["client closed the connection"])
    assert emulator.stats.errors == []
    with pytest.raises(LolaError, match="connection is closed"):
        body.sense()
    started = time.monotonic()
    emulator.stop()
    assert time.monotonic() - started < 1.0  # a clean, prompt stop ...
    assert emulator._thread is None and not os.path.exists(sock_path)  # ... that tidies up


def test_silence_and_absence_are_clear_errors(sock_path):
    with pytest.raises(LolaError, match="cannot connect to LoLA at .*robocup"):
        LolaPlatform(sock_path, connect_timeout_s=0.1)
    thread = fake_lola(sock_path, [])
    body = LolaPlatform(sock_path, timeout_s=0.2)
    with pytest.raises(LolaError, match="no sensor map from LoLA at .* within 0.2 s"):
        body.sense()
    body.close()
    thread.join(5.0)


def test_the_emulator_refuses_a_path_that_is_not_a_socket(tmp_path):
    path = tmp_path / "robocup"
    path.write_text("not a socket")
    with pytest.raises(LolaError, match="exists and is not a socket"):
        LolaEmulator(str(path)).start()
    assert path.read_text() == "not a socket"


@settings(max_examples=200, deadline=None)
@given(
    st.lists(st.floats(allow_nan=True, allow_infinity=True), min_size=25, max_size=25),
    st.lists(st.floats(allow_nan=True, allow_infinity=True), min_size=25, max_size=25),
)
def test_a_raw_joint_command_is_clamped_before_it_reaches_the_motors(positions, stiffness):
    safe = safe_command(JointCommand(tuple(positions), tuple(stiffness)))
    posture = dict(zip(LOLA_JOINTS, safe.positions, strict=True))
    assert nao.within_limits(posture)
    assert all(0.0 <= s <= 1.0 for s in safe.stiffness)
    for name, given_, sent in zip(LOLA_JOINTS, positions, safe.positions, strict=True):
        lo, hi = nao.JOINT_LIMITS[name]
        if lo <= given_ <= hi:
            assert sent == given_  # inside the limits: untouched


def test_a_backlog_of_sensor_maps_is_read_not_mistaken_for_garbage():
    one = wire.encode_sensors(wire.standing_sensor_map())
    decoder = wire.unpacker()
    backlog = one * 200  # 2.4 s of maps unread, more than one recv() returns
    maps = []
    for start in range(0, len(backlog), 65536):
        maps += wire.next_maps(decoder, backlog[start : start + 65536], "sensor map")
    assert len(maps) == 200
