"""Keyframe motions, the table of which may start when, and the engine's joint commands."""

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from agent.motion import joints, keyframes, nao
from agent.motion.engine import MotionEngine
from agent.motion.keyframes import (
    MOTIONS,
    STAND,
    STATES,
    Keyframe,
    KeyframePlayer,
    Motion,
    ease,
    may_start,
)
from agent.platform.base import (
    LOLA_JOINTS,
    HeadRequest,
    Inertial,
    MotionKind,
    MotionRequest,
    SensorFrame,
)

UPRIGHT = SensorFrame(time_s=0.0)
ON_BACK = SensorFrame(time_s=0.0, fallen=True, inertial=Inertial(accelerometer=(-9.81, 0, 0)))
ON_FRONT = SensorFrame(time_s=0.0, fallen=True, inertial=Inertial(accelerometer=(9.81, 0, 0)))


def within_limits(command):
    posture = dict(zip(LOLA_JOINTS, command.positions, strict=True))
    return nao.within_limits(posture) and all(0.0 <= s <= 1.0 for s in command.stiffness)


@pytest.mark.parametrize(
    ("motion", "allowed"),
    [
        ("stand", {"unknown", "sitting", "standing"}),
        ("sit", {"unknown", "standing"}),
        ("kick_left", {"standing"}),
        ("kick_right", {"standing"}),
        ("stand_up_front", {"lying_front"}),
        ("stand_up_back", {"lying_back"}),
    ],
)
def test_the_table_of_start_states(motion, allowed):
    assert {s for s in STATES if may_start(motion, s)} == allowed


def test_an_unknown_motion_is_named():
    with pytest.raises(ValueError, match="unknown motion 'dance'"):
        may_start("dance", "standing")


def test_a_keyframe_outside_the_limits_is_refused_when_the_table_is_built():
    with pytest.raises(ValueError, match="LKneePitch = 2.5000 rad is outside"):
        Motion("bad", (Keyframe(1.0, {"LKneePitch": 2.5}),), frozenset({"standing"}), "standing")


@pytest.mark.parametrize("name", sorted(MOTIONS))
def test_every_motion_interpolates_smoothly_inside_the_limits_and_ends_on_its_last_keyframe(name):
    motion = MOTIONS[name]
    start = joints.clamp({n: 0.0 for n in joints.NAMES})
    player = KeyframePlayer(motion, start)
    previous, steps = start, []
    while not player.done:
        posture = player.sample(0.012)
        assert nao.within_limits(posture)
        steps.append(max(abs(posture[k] - previous[k]) for k in posture))
        previous = posture
    final = {**start}
    for frame in motion.keyframes:
        final.update(frame.posture)
    assert previous == pytest.approx(final)
    # Smooth: no joint faster than about 8 rad/s (0.1 rad per 12 ms cycle).
    assert max(steps) < 0.1


def test_ease_has_zero_speed_at_the_keyframes():
    assert ease(0.0) == 0.0 and ease(1.0) == 1.0 and ease(0.5) == pytest.approx(0.5)
    h = 1e-6
    assert (ease(h) - ease(0.0)) / h < 1e-9 and (ease(1.0) - ease(1.0 - h)) / h < 1e-9


def test_kicks_move_the_kicking_foot_forward_and_back():
    from agent.motion.kinematics import forward

    for name, chain in (("kick_left", "left_leg"), ("kick_right", "right_leg")):
        xs = [
            forward(chain, joints.chain_angles({**STAND, **k.posture}, chain))[0, 3]
            for k in MOTIONS[name].keyframes
        ]
        assert min(xs) < -0.04 and max(xs) > 0.08


def engine_run(engine, request, cycles, sensors=UPRIGHT, head=None):
    return [engine.step(sensors, request, head) for _ in range(cycles)]


def test_engine_stands_from_boot_then_walks_and_reports_odometry():
    engine = MotionEngine()
    walk = MotionRequest(MotionKind.WALK, velocity=(0.2, 0.0, 0.0))
    engine_run(engine, walk, 10)
    assert engine.motion == "stand"  # boot posture unknown: stand first
    engine_run(engine, walk, round(6.0 / 0.012))
    assert engine.state == "walking"
    assert 0.4 < engine.odometry[0] < 1.0
    dx = engine.last_odometry[0]
    assert 0.0 < dx < 0.3 * 0.012 * 1.5


def test_engine_stops_the_walk_before_a_kick_and_kicks():
    engine = MotionEngine()
    engine_run(engine, MotionRequest(MotionKind.WALK, velocity=(0.2, 0.0, 0.0)), 400)
    assert engine.state == "walking"
    kick = MotionRequest(MotionKind.KICK, foot="right")
    states = []
    for _ in range(600):
        engine.step(UPRIGHT, kick)
        states.append(engine.state)
    # walking (stopping) -> standing -> kick_right -> standing, in that order
    order = [s for i, s in enumerate(states) if i == 0 or states[i - 1] != s]
    assert order[:4] == ["walking", "standing", "kick_right", "standing"]


def test_engine_goes_limp_when_fallen_and_gets_up_on_request():
    engine = MotionEngine()
    engine_run(engine, MotionRequest(MotionKind.STAND), 200)
    command = engine_run(engine, MotionRequest(MotionKind.STAND), 3, sensors=ON_FRONT)[-1]
    assert engine.state == "lying_front" and max(command.stiffness) == 0.0
    engine.step(ON_FRONT, MotionRequest(MotionKind.STAND_UP))
    assert engine.motion == "stand_up_front"
    # Still lying while the routine runs: the fall detector does not interrupt it.
    engine_run(engine, MotionRequest(MotionKind.STAND_UP), 200, sensors=ON_FRONT)
    assert engine.motion == "stand_up_front"
    engine_run(engine, MotionRequest(MotionKind.STAND), 400)
    assert engine.state == "standing"
    engine_run(engine, MotionRequest(MotionKind.STAND), 2, sensors=ON_BACK)
    engine.step(ON_BACK, MotionRequest(MotionKind.STAND_UP))
    assert engine.motion == "stand_up_back"


def test_head_follows_the_request_at_its_speed_within_its_limits():
    engine = MotionEngine()
    engine_run(engine, MotionRequest(MotionKind.STAND), 200)
    head = HeadRequest(yaw=5.0, pitch=-5.0, speed=1.0)
    command = engine.step(UPRIGHT, MotionRequest(MotionKind.STAND), head)
    assert command.positions[0] == pytest.approx(0.012, abs=1e-9)
    command = engine_run(engine, MotionRequest(MotionKind.STAND), 300, head=head)[-1]
    assert command.positions[:2] == pytest.approx(nao.JOINT_LIMITS["HeadYaw"][1:] + (-0.672,))


kinds = st.sampled_from(list(MotionKind))
speeds = st.floats(-3.0, 3.0, allow_nan=False)
anything = st.floats(allow_nan=True, allow_infinity=True)


@st.composite
def requests(draw):
    kind = draw(kinds)
    target = (draw(speeds), draw(speeds), draw(speeds)) if kind is MotionKind.WALK_TO else None
    return (
        MotionRequest(
            kind,
            velocity=(draw(speeds), draw(speeds), draw(speeds)),
            target=target,
            foot=draw(st.sampled_from(["left", "right"])),
        ),
        HeadRequest(draw(anything), draw(anything), draw(anything)),
        draw(st.sampled_from([UPRIGHT, UPRIGHT, UPRIGHT, ON_BACK, ON_FRONT])),
        draw(st.integers(1, 120)),
    )


@settings(max_examples=40, deadline=None)
@given(st.lists(requests(), min_size=1, max_size=8))
def test_no_joint_command_ever_leaves_its_limits(plan):
    engine = MotionEngine()
    for request, head, sensors, cycles in plan:
        for _ in range(cycles):
            command = engine.step(sensors, request, head)
            assert within_limits(command)
            assert all(math.isfinite(v) for v in command.positions)


def test_engine_keeps_real_time_when_cycles_are_missed():
    walk = MotionRequest(MotionKind.WALK, velocity=(0.2, 0.0, 0.0))
    every, every_other = MotionEngine(), MotionEngine()
    for i in range(1000):
        every.step(SensorFrame(time_s=i * 0.012), walk)
    for i in range(500):
        every_other.step(SensorFrame(time_s=i * 0.024), walk)
    assert every_other.odometry[0] == pytest.approx(every.odometry[0], abs=0.02)
    assert every.odometry[0] > 0.5


def test_sitting_holds_until_asked_to_stand():
    engine = MotionEngine()
    commands = engine_run(engine, MotionRequest(MotionKind.SIT), 600)
    assert engine.state == "sitting"
    assert commands[-1] == commands[-2] and max(commands[-1].stiffness) > 0
    assert commands[-1].positions == pytest.approx(joints.to_lola(keyframes.SIT), abs=1e-9)
    engine_run(engine, MotionRequest(MotionKind.WALK, velocity=(0.1, 0, 0)), 10)
    assert engine.motion == "stand"


def test_odometry_carries_on_smoothly_across_a_kick():
    engine = MotionEngine()
    walk = MotionRequest(MotionKind.WALK, velocity=(0.2, 0.0, 0.3))
    deltas = []
    for request, cycles in ((walk, 600), (MotionRequest(MotionKind.KICK), 500), (walk, 600)):
        for _ in range(cycles):
            engine.step(UPRIGHT, request)
            deltas.append(math.hypot(*engine.last_odometry[:2]))
    assert max(deltas) < 0.3 * 0.012 * 2  # never a jump, only walking
    assert math.hypot(*engine.odometry[:2]) > 0.6


def test_a_robot_picked_up_stops_walking_and_walks_on_when_put_down():
    engine = MotionEngine()
    walk = MotionRequest(MotionKind.WALK, velocity=(0.2, 0.0, 0.0))
    on_ground = SensorFrame(time_s=0.0, fsr=(25.0, 25.0))
    in_the_air = SensorFrame(time_s=0.0, fsr=(0.5, 0.3))
    engine_run(engine, walk, 500, sensors=on_ground)
    assert engine.state == "walking" and not engine.lifted
    engine_run(engine, walk, 200, sensors=in_the_air)
    assert engine.lifted and engine.state == "standing"
    engine_run(engine, walk, 10, sensors=on_ground)
    assert engine.state == "walking"
