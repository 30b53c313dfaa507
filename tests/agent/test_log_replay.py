"""Per-frame logs replay to the same decisions; a changed frame is found and reported."""

import math

import msgpack
from agent_kit import GC, exported_nbites_fixture, frame  # noqa: F401 (a fixture)
from agent_kit import brain as make_brain

from agent.commands import replay as replay_cli
from agent.log import FrameLog, replay
from coordination.messages import TeamMessage, encode


def _write_log(path, exported):
    b = make_brain(exported)
    log = FrameLog(path, team=b.team_number, player=b.number, playbook=exported,
                   config=b.agent_config)  # fmt: skip
    gc = GC()
    packets = gc.to("ready", "set", "play")
    mate = TeamMessage(3, 17, (-2.0, 1.0, 0.0), (0.5, 0.0), 0.1, True, 4.0, 1.0, "DEFENDER",
                       False, False, 1)  # fmt: skip
    for k in range(80):
        ball = (0.5 * math.cos(k / 10), 0.3 * math.sin(k / 7))
        inp = frame(0.1 * k, pose=(-1.0 + 0.01 * k, 0.2, 0.1), ball=ball,
                    age=math.inf if k % 17 == 0 else 0.0, gc=packets if k == 0 else (),
                    team=[encode(mate)] if k % 3 == 0 else ())  # fmt: skip
        log.frame(inp, b.step(inp))
    log.close()


def test_a_log_replays_to_the_same_decisions(tmp_path, exported_nbites, capsys):
    path = tmp_path / "agent.log"
    _write_log(path, exported_nbites)
    assert not (tmp_path / "agent.log.part").exists()
    result = replay(path)
    assert result.frames == 80 and result.differing == ()
    assert replay_cli.main([str(path)]) == 0
    assert "80 frames, all decide as logged" in capsys.readouterr().out


def test_a_frame_that_decides_differently_is_reported(tmp_path, exported_nbites, capsys):
    path = tmp_path / "agent.log"
    _write_log(path, exported_nbites)
    items = list(msgpack.Unpacker(open(path, "rb"), raw=False))
    items[1 + 40]["out"]["decision"][1] = "ATTACKER"  # frame 40's role, as if decided so
    path.write_bytes(b"".join(msgpack.packb(i, use_bin_type=True) for i in items))
    result = replay(path)
    assert result.differing == (40,)
    assert result.first_difference == "frame 40: decision differ"
    assert replay_cli.main([str(path)]) == 3
    assert "1 of 80 frames differ: 40" in capsys.readouterr().out


def test_not_a_log_is_a_clear_error(tmp_path, capsys):
    bad = tmp_path / "x.log"
    bad.write_bytes(b"\x93\x01\x02")
    assert replay_cli.main([str(bad)]) == 1
    assert "not an agent log" in capsys.readouterr().err


def test_logs_of_an_agent_process_match_replay_exactly(tmp_path):
    from coordination.sim import scenario as scenarios
    from coordination.sim.process_match import ProcessMatch, ProcessMatchConfig

    sc = scenarios.load("scenarios/loss-30.yaml").with_minutes(0.2)
    ProcessMatch(sc, ProcessMatchConfig(log_dir=str(tmp_path))).run()
    logs = sorted(tmp_path.glob("agent-1-*.log"))
    assert len(logs) == 4
    for log in logs:
        result = replay(log)
        assert result.frames > 100 and result.differing == (), log
