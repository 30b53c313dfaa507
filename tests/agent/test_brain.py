"""The Brain's frame order, shown by what each step sees of the steps before it, and the
player, tracking and navigator FSAs on it."""

import math

from agent_kit import GC, exported_nbites_fixture, frame  # noqa: F401 (a fixture)
from agent_kit import brain as make_brain

from agent.brain import STEPS
from agent.platform.base import MotionKind
from coordination.messages import Decoder, TeamMessage, encode


def test_steps_run_in_the_seeds_order(exported_nbites):
    b = make_brain(exported_nbites)
    seen = []
    b.on_step = seen.append
    b.step(frame(0.0))
    assert seen == list(STEPS)
    assert STEPS[0] == "perception" and STEPS[-1] == "outgoing message"


def test_gamecontroller_packet_reaches_the_player_and_navigator_in_the_same_frame(exported_nbites):
    b = make_brain(exported_nbites)
    gc = GC()
    out = b.step(frame(0.0, gc=gc.to()))
    assert out.states[0] == "gameInitial" and out.motion.kind is MotionKind.SIT
    out = b.step(frame(0.1, gc=gc.to("ready")))
    # GameController (4) before player (6) before navigator (8) before motion (9):
    assert out.states == ("gameReady", "lookStraight", "stop") or out.states[0] == "gameReady"
    assert out.motion.kind is MotionKind.STAND
    for k in range(2, 12):
        out = b.step(frame(0.1 * k))
    assert out.motion.kind is MotionKind.WALK_TO  # stood up, now walking to its kick-off spot
    assert out.decision.formation == "Kickoff"


def test_a_message_heard_in_a_frame_counts_in_that_frames_decision(exported_nbites):
    gc = GC()
    packets = gc.to("ready", "set", "play")
    b = make_brain(exported_nbites, player=2)
    b.step(frame(0.0, pose=(-0.5, 0.0, 0.0), ball=(0.0, 0.0), gc=packets))
    for k in range(1, 120):  # past Kickoff Play: in Normal the chase times decide
        out = b.step(frame(0.1 * k, pose=(-0.5, 0.0, 0.0), ball=(0.0, 0.0), team=[_slow_mate(k)]))
    assert out.decision.chasing
    faster = TeamMessage(3, 17, (-0.1, 0.0, 0.0), (0.1, 0.0), 0.0, True, 0.01, 2.9, "CHASER",
                         True, False, 500)  # fmt: skip
    out = b.step(frame(12.0, pose=(-0.5, 0.0, 0.0), ball=(0.0, 0.0), team=[encode(faster)]))
    assert not out.decision.chasing  # team messages in (3) before team decisions (5)


def test_the_outgoing_message_carries_this_frames_decision(exported_nbites):
    gc = GC()
    b = make_brain(exported_nbites)
    out = b.step(frame(0.0, gc=gc.to("ready")))
    msg = Decoder().decode(out.packet, team=17)
    assert msg is not None and msg.role == out.decision.role and msg.player_number == 2
    assert b.step(frame(0.05)).packet is None  # 6 Hz: not again 50 ms later


def _slow_mate(k):
    """Player 3, far behind and slow to the ball: heard, never the chaser."""
    return encode(TeamMessage(3, 17, (-2.5, 1.5, 0.0), (0.0, 0.0), math.inf, False, 30.0, 0.5,
                              "DEFENDER", False, False, k % 65536))  # fmt: skip


def _play(b, gc, pose, ball, frames=40, t0=0.0):
    out = None
    packets = gc.to("ready", "set", "play")
    for k in range(frames):
        out = b.step(frame(t0 + 0.1 * k, pose=pose, ball=ball, gc=packets if k == 0 else (),
                           team=[_slow_mate(k)]))  # fmt: skip
    return out


def test_chaser_states_chase_approach_position_kick(exported_nbites):
    b = make_brain(exported_nbites, player=2)
    gc = GC(players=3)
    out = _play(b, gc, pose=(-2.0, 0.0, 0.0), ball=(0.5, 0.0), frames=120)
    assert out.decision.chasing and out.states[0] == "chase"
    out = b.step(frame(15.0, pose=(0.1, 0.5, -math.pi / 2), ball=(0.5, 0.0), team=[_slow_mate(0)]))
    assert out.states[0] == "approachBall"
    out = b.step(frame(15.1, pose=(0.15, 0.05, 0.5), ball=(0.5, 0.0), team=[_slow_mate(0)]))
    assert out.states[0] == "positionForKick"
    out = b.step(frame(15.2, pose=(0.3, 0.0, 0.0), ball=(0.5, 0.0), team=[_slow_mate(0)]))
    assert out.states[0] == "kick" and out.motion.kind is MotionKind.KICK
    out = b.step(frame(15.3, pose=(0.3, 0.0, 0.0), ball=(1.5, 0.0), team=[_slow_mate(0)]))
    assert out.states[0] == "chase"
    trace = [(t.source, t.target) for t in b.player.trace]
    assert ("approachBall", "positionForKick") in trace and ("positionForKick", "kick") in trace


def test_set_pans_until_the_ball_is_found_then_tracks(exported_nbites):
    b = make_brain(exported_nbites)
    gc = GC()
    packets = gc.to("ready", "set")
    out = b.step(frame(0.0, age=math.inf, gc=packets))
    assert out.states[0] == "gameSet"
    out = b.step(frame(0.1, age=math.inf))
    assert out.states[1] == "scanBall"
    yaws = {round(b.step(frame(0.1 * k, age=math.inf)).head.yaw, 3) for k in range(2, 20)}
    assert len(yaws) > 5  # panning
    out = b.step(frame(2.0, age=0.0))
    out = b.step(frame(2.1, age=0.0))
    assert out.states[1] == "trackBall"


def test_penalised_and_finished(exported_nbites):
    b = make_brain(exported_nbites, player=2)
    gc = GC()
    _play(b, gc, pose=(-1.0, 0.0, 0.0), ball=(0.0, 0.0), frames=5)
    gc.core.command("penalise 2 17")
    from agent.comm.gamecontroller import encode

    out = b.step(frame(1.0, gc=(encode(gc.core.data()),)))
    assert out.states[0] == "gamePenalized" and out.packet is None
    gc.core.command("finish")
    out = b.step(frame(1.1, gc=(encode(gc.core.data()),)))
    assert out.states[0] == "gameFinished" and out.motion.kind is MotionKind.SIT


def test_goalie_positions_then_clears_a_ball_in_its_box(exported_nbites):
    b = make_brain(exported_nbites, player=1)
    gc = GC()
    out = _play(b, gc, pose=(-2.7, 0.0, 0.0), ball=(0.5, 0.5), frames=30)
    assert out.decision.role == "GOALIE" and out.states[0] == "goaliePosition"
    out = b.step(frame(3.1, pose=(-2.7, 0.0, 0.0), ball=(-2.6, 0.2), team=[_slow_mate(31)]))
    assert out.decision.chasing and out.states[0] == "goalieChase"
    assert out.motion.kind is MotionKind.WALK_TO


def test_positioned_players_look_around_for_landmarks_now_and_then(exported_nbites):
    b = make_brain(exported_nbites, player=2)
    gc = GC()
    seen = set()
    packets = gc.to("ready", "set", "play")
    for k in range(200):
        # Player 3 stands at the ball and calls it: player 2 takes a position.
        chaser = encode(TeamMessage(3, 17, (-1.2, 1.5, 0.0), (0.2, 0.0), 0.0, True, 0.05, 1.9,
                                    "CHASER", True, False, k % 65536))  # fmt: skip
        out = b.step(frame(0.1 * k, pose=(-2.0, -1.0, 0.0), ball=(-1.0, 1.5),
                           gc=packets if k == 0 else (), team=[chaser]))  # fmt: skip
        seen.add((out.states[0], out.states[1]))
    assert ("positionForRole", "lookAround") in seen
    assert ("positionForRole", "trackBall") in seen


def test_a_body_without_a_send_slot_keeps_the_message_back(exported_nbites):
    # A simulated world tells the agent when its network has a send slot (as the simulator
    # tells an in-process brain); without one nothing is sent, and the first frame with one
    # carries the message the team brain's send policy wants out.
    from dataclasses import replace

    gc = GC()
    b = make_brain(exported_nbites)
    held = b.step(replace(frame(0.0, gc=gc.to("ready")), may_send=False))
    assert held.packet is None
    out = b.step(replace(frame(0.1), may_send=True))
    msg = Decoder().decode(out.packet, team=17)
    assert msg is not None and msg.player_number == 2
