"""The project's GameController: states, kick-off, halves, goals, penalties, budget."""

import io
import os
import socket
import time

import pytest

from agent.comm.gamecontroller import Penalty, State, decode, decode_return
from agent.commands import gamecontroller as cli
from agent.gamecontroller.core import CommandError, GameControllerCore, GCConfig
from agent.gamecontroller.server import GameControllerServer


def core(**kw):
    return GameControllerCore(GCConfig(teams=(17, 4), **kw))


def test_states_follow_the_rules_and_the_clock_runs_only_in_playing():
    c = core(half_seconds=60)
    for cmd in ("start", "ready", "set", "play"):
        c.command(cmd)
    assert c.state is State.PLAYING
    with pytest.raises(CommandError, match="SET follows READY, INITIAL"):
        c.command("set")
    c.advance(10.0)
    assert c.data().secs_remaining == 50
    c.command("goal 17")
    assert c.state is State.READY and c.score == [1, 0] and c.data().kicking_team == 4
    c.advance(20.0)  # READY: the clock stands
    assert c.data().secs_remaining == 50
    c.command("set")
    c.command("play")
    c.advance(80.0)  # the half runs out
    assert c.state is State.FINISHED
    c.command("start")
    d = c.data()
    assert d.state is State.INITIAL and d.first_half is False and d.kicking_team == 4
    assert d.secs_remaining == 60
    c.command("finish")
    with pytest.raises(CommandError, match="game is over"):
        c.command("start")
    with pytest.raises(CommandError, match="unknown command"):
        c.command("dance")


def test_penalties_count_down_and_end():
    c = core(penalty_seconds=45)
    c.command("penalise 3 4 player_pushing")
    c.advance(10.2)
    p = c.data().team(4).player(3)
    assert p.penalty is Penalty.PLAYER_PUSHING and p.secs_till_unpenalised == 35
    c.advance(45.0)
    assert c.data().team(4).player(3).penalty is Penalty.NONE
    c.command("penalise 2")
    assert c.data().team(17).player(2).penalty is Penalty.MANUAL
    c.command("unpenalise 2")
    assert c.data().team(17).player(2).penalty is Penalty.NONE
    with pytest.raises(CommandError, match="player must be in 1..5"):
        c.command("penalise 9")


def test_driven_by_a_referee_a_penalty_lasts_until_it_lets_the_robot_back():
    # The simulated referee extends a penalty, or ends it a frame after the timer would:
    # its unpenalise must find the robot still penalised (a 2-minute match stopped on this).
    c = core(penalty_seconds=45, penalties_expire=False)
    c.command("penalise 3 4")
    c.advance(50.0)
    p = c.data().team(4).player(3)
    assert p.penalty is Penalty.MANUAL and p.secs_till_unpenalised == 0
    c.command("unpenalise 3 4")
    assert c.data().team(4).player(3).penalty is Penalty.NONE


def test_a_penalty_given_its_own_length_counts_down_from_it():
    # The simulated referee's scheduled penalties have their own lengths.
    c = core(penalty_seconds=45, penalties_expire=False)
    assert c.command("penalise 3 4 manual 12.5").endswith("penalised for 12.5 s")
    c.advance(2.0)
    assert c.data().team(4).player(3).secs_till_unpenalised == 11  # 10.5 s, rounded up
    c.command("penalise 3 4 manual 20")  # lengthened: the countdown starts again
    assert c.data().team(4).player(3).secs_till_unpenalised == 20
    for bad in ("0", "-3", "inf", "nan", "soon"):
        with pytest.raises(CommandError, match="penalty seconds must be a number > 0"):
            c.command(f"penalise 2 4 manual {bad}")


def test_budget_is_counted_in_ready_set_and_playing_only():
    c = core(budget=10)
    c.count_message(17)  # INITIAL: not counted
    c.command("ready")
    c.count_message(17)
    c.count_message(17)
    c.count_message(4)
    d = c.data()
    assert (d.team(17).message_budget, d.team(4).message_budget) == (8, 9)


def test_budget_counted_from_real_packets_on_the_team_ports():
    rx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    rx.bind(("127.0.0.1", 0))
    rx.settimeout(5.0)
    c = core(budget=1200)
    c.command("ready")
    with GameControllerServer(
        c, destinations=[rx.getsockname()], team_ports={17: 0, 4: 0}, return_port=0
    ) as server:
        tx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        for _ in range(7):
            tx.sendto(b"any team packet", ("127.0.0.1", server.team_ports[17]))
        for _ in range(3):
            tx.sendto(b"x", ("127.0.0.1", server.team_ports[4]))
        tx.close()
        assert server.wait_heard(10, timeout_s=5.0)
        server.send_packet()
        d = decode(rx.recv(2048))
    rx.close()
    assert (d.team(17).message_budget, d.team(4).message_budget) == (1193, 1197)


def test_driven_command_line_answers_each_line(monkeypatch, capsys):
    rx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    rx.bind(("127.0.0.1", 0))
    rx.settimeout(5.0)
    host, port = rx.getsockname()
    monkeypatch.setattr("sys.stdin", io.StringIO("ready\ntime 0.0\ntime 1.2\nfly\nquit\n"))
    code = cli.main(["--driven", "--teams", "17,4", "--team-port", "0", "--team-port", "0",
                     "--return-port", "0",
                     "--dest", f"{host}:{port}"])  # fmt: skip
    out = capsys.readouterr().out.splitlines()
    assert code == 0
    assert out[0].startswith("listening 17:")
    assert out[1:] == ["ok 0 1200 1200", "ok 1 1200 1200", "ok 3 1200 1200",
                       "error unknown command 'fly'; known: start, ready, set, play, "
                       "penalise, unpenalise, goal, finish"]  # fmt: skip
    packets = [decode(rx.recv(2048)) for _ in range(3)]
    rx.close()
    assert [p.packet_number for p in packets] == [1, 2, 3]
    assert packets[-1].state is State.READY


def test_usage_errors_exit_2(capsys):
    assert cli.main(["--teams", "1"]) == 2
    assert "--teams" in capsys.readouterr().err


def test_wall_time_gamecontroller_sends_2_hz_and_takes_terminal_commands():
    import subprocess
    import sys
    import time

    rx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    rx.bind(("127.0.0.1", 0))
    rx.settimeout(5.0)
    host, port = rx.getsockname()
    proc = subprocess.Popen(
        [sys.executable, "-c", "from playbook.cli import run; run()", "gamecontroller",
         "--teams", "17,4", "--team-port", "0", "--team-port", "0", "--return-port", "0",
         "--dest", f"{host}:{port}",
         "--seconds", "30"],
        stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
    )  # fmt: skip
    try:
        first = decode(rx.recv(2048))
        t0 = time.monotonic()
        proc.stdin.write("ready\n")
        proc.stdin.flush()
        states, n = [], 0
        while time.monotonic() - t0 < 1.6:
            states.append(decode(rx.recv(2048)).state)
            n += 1
        proc.stdin.write("quit\n")
        proc.stdin.flush()
        assert proc.wait(10) == 0
    finally:
        if proc.poll() is None:
            proc.kill()
        rx.close()
    assert first.state is State.INITIAL
    assert 2 <= n <= 5  # 2 Hz
    assert states[-1] is State.READY


def test_return_packets_are_heard_and_robots_answer_the_gamecontroller():
    from agent.comm.gamecontroller import encode_return
    from agent.comm.return_packets import ReturnSender
    from agent.comm.team_udp import Inbox
    from coordination.brain import Perceived

    c = core()
    with GameControllerServer(c, destinations=[], team_ports={17: 0, 4: 0}, return_port=0) as s:
        tx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        tx.sendto(b"RGrt junk", ("127.0.0.1", s.return_port))
        tx.sendto(encode_return(3, 17, fallen=False, pose=(1.0, 0.5, 0.0), ball_age=None,
                                ball=(0.0, 0.0)), ("127.0.0.1", s.return_port))  # fmt: skip
        tx.close()
        deadline = time.monotonic() + 5.0
        while (17, 3) not in s.robots_heard and time.monotonic() < deadline:
            s.poll(0.1)
        assert s.robots_heard[(17, 3)].pose[:2] == pytest.approx((1.0, 0.5))
    # The robot's side: it answers where the GameController's packets come from.
    offset = 20000 + os.getpid() % 10000
    gc_sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    gc_sock.bind(("127.0.0.1", 3939 + offset))
    gc_sock.settimeout(5.0)
    with Inbox("127.0.0.1", 0) as inbox:
        sender = ReturnSender(17, 2, inbox, port_offset=offset)
        p = Perceived((0.5, 0.0, 0.0), (1.5, 0.0), 0.2, 3, False)
        assert not sender.maybe_send(0.0, p)  # no GameController heard yet
        gc_sock.sendto(b"a GameController packet", ("127.0.0.1", inbox.port))
        inbox.wait_packets(1, 5.0)
        assert sender.maybe_send(1.0, p)
        assert not sender.maybe_send(1.5, p)  # once a second
        r = decode_return(gc_sock.recv(64))
        sender.close()
    gc_sock.close()
    assert (r.player, r.team, r.ball_age) == (2, 17, pytest.approx(0.2))
    assert r.ball == pytest.approx((1.0, 0.0))
