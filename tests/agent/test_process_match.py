"""Matches of agent processes: a one-minute match twice (same report), no process left
behind, one agent killed mid-match while the match goes on. What must agree with the
in-process match is in test_sim_host.py."""

import psutil
import pytest

from coordination.sim import scenario as scenarios
from coordination.sim.match import Match
from coordination.sim.process_match import ProcessMatch, ProcessMatchConfig

VARYING = ("wall_seconds", "realtime_factor")


def _scenario(minutes):
    return scenarios.load("scenarios/loss-30.yaml").with_minutes(minutes)


def _stable(report):
    return {k: v for k, v in report.items() if k not in VARYING}


def _keys(d, prefix=""):
    out = set()
    for k, v in d.items():
        out.add(prefix + k)
        if isinstance(v, dict) and k not in ("formation_seconds",):
            out |= _keys(v, prefix + k + ".")
    return out


def _gone(pids):
    alive = []
    for pid in pids:
        try:
            if psutil.Process(pid).status() != psutil.STATUS_ZOMBIE:
                alive.append(pid)
        except psutil.NoSuchProcess:
            pass
    return alive


@pytest.fixture(scope="module")
def one_minute():
    before = {p.pid for p in psutil.Process().children(recursive=True)}
    runs = []
    for _ in range(2):
        pm = ProcessMatch(_scenario(1.0), ProcessMatchConfig(agent_wait_s=30.0))
        runs.append((pm, pm.run()))
    after = {p.pid for p in psutil.Process().children(recursive=True)}
    return runs, before, after


def test_one_minute_match_of_agent_processes_gives_the_same_report_twice(one_minute):
    (pm1, r1), (pm2, r2) = one_minute[0]
    assert r1["sim_seconds"] >= 60.0
    assert pm1.crashed == [] and pm2.crashed == []
    assert _stable(r1) == _stable(r2)
    assert r1["messages"]["home"]["sent"] > 100  # the team talked over real UDP


def test_no_process_is_left_behind(one_minute):
    runs, before, after = one_minute
    for pm, _ in runs:
        assert len(pm.pids) == 5  # four agents and the GameController
        assert _gone(pm.pids) == []
    assert after - before == set()


def test_report_has_the_keys_of_an_in_process_match(one_minute):
    (_, report), _ = one_minute[0]
    match = Match(_scenario(1.0))
    match.reset()
    inproc = match.run()
    assert _keys(report) == _keys(inproc)
    one_agents, one_inproc = report["chasers"]["home"]["1"], inproc["chasers"]["home"]["1"]
    assert abs(one_agents - one_inproc) <= 0.05, (one_agents, one_inproc)


def test_a_killed_agent_is_reported_and_the_match_goes_on():
    pm = ProcessMatch(_scenario(0.5), ProcessMatchConfig(kill_after_s=(((0, 3), 15.0),)))
    report = pm.run()
    assert report["sim_seconds"] >= 30.0
    [(team, number, why)] = pm.crashed
    assert (team, number) == (0, 3)
    assert "exit status -9" in why
    assert [s.removed for s in pm.seats if (s.team, s.number) == (0, 3)] == [True]
    assert _gone(pm.pids) == []


def test_slow_agents_are_waited_for_then_counted_late():
    # Every agent holds its answer back 50 ms and the world waits 5 ms: each is late in
    # every frame it plays, however quiet the machine.
    pm = ProcessMatch(_scenario(0.1), ProcessMatchConfig(
        agent_wait_s=0.005, agent_args=("--frame-delay-s", "0.05"),
    ))  # fmt: skip
    report = pm.run()
    assert report["sim_seconds"] >= 6.0  # the match did not stop for them
    assert pm.crashed == []
    assert sum(pm.late.values()) > 0
    assert _gone(pm.pids) == []


def test_simulate_command_with_agent_processes(tmp_path, capsys):
    import json

    from coordination.commands import simulate

    out = tmp_path / "report.json"
    code = simulate.main(["scenarios/loss-30.yaml", "--minutes", "0.3", "--agents", "processes",
                          "-q", "--json", str(out)])  # fmt: skip
    assert code == 0
    assert json.loads(out.read_text())["sim_seconds"] >= 18.0
    code = simulate.main(["scenarios/perfect-comm.yaml", "--minutes", "0.1", "--agents",
                          "processes", "--agents-team", "both", "-q"])  # fmt: skip
    assert code == 1
    assert "plays the simple policy" in capsys.readouterr().err


def test_the_referee_s_penalties_reach_the_gamecontroller_with_their_own_length():
    from coordination.sim.process_match import referee_commands

    match = Match(_scenario(1))
    match.reset()
    until = match.referee.penalized_until
    spec = match.robots[2]
    until[2] = 7.25  # a scheduled penalty of its own length, not the match's default
    lines, held = referee_commands(match, 5.0, {})
    words = lines[1].split()
    team = words[2]
    assert words[:2] == ["penalise", str(spec.number)] and words[3:] == ["manual", "2.250"]
    assert referee_commands(match, 6.0, held)[0][1:] == []  # nothing new: nothing said
    until[2] = 30.0  # lengthened
    lines, held = referee_commands(match, 6.0, held)
    assert lines[1:] == [f"penalise {spec.number} {team} manual 24.000"]
    lines, held = referee_commands(match, 30.0, held)
    assert lines[1:] == [f"unpenalise {spec.number} {team}"] and held == {}
