"""What must agree between a match of agent processes and the in-process match: with the
same agent behaviour (``agent.sim_host``: the agent Brains in this process, fed as the
processes are), the processes, loopback UDP, the relay and the GameController process change
nothing: the same report, under a message budget and with a penalty. And the simulator's
referee's penalty reaches the agent through the GameController: the penalised robot's player
FSA stands in gamePenalized while it is off and plays again once it is back."""

import dataclasses

import pytest

from agent.log import read_log
from agent.sim_host import AgentsInProcess
from coordination.sim import scenario as scenarios
from coordination.sim.match import team_brain_config
from coordination.sim.process_match import ProcessMatch, ProcessMatchConfig

VARYING = ("wall_seconds", "realtime_factor")
PENALTY_AT_S, PENALTY_S = 16.0, 6.0  # PLAYING begins at 13 s of the match clock


def _scenario():
    sc = scenarios.load("scenarios/spl-message-budget.yaml").with_minutes(0.5).with_seed(3)
    pen = scenarios.PenaltySpec(team=0, player=3, at_s=PENALTY_AT_S, seconds=PENALTY_S)
    return dataclasses.replace(sc, penalties=(pen,))


@pytest.fixture(scope="module")
def matches(tmp_path_factory):
    logs = tmp_path_factory.mktemp("logs")
    sc = _scenario()
    procs = ProcessMatch(sc, ProcessMatchConfig(agent_wait_s=30.0, log_dir=str(logs))).run()
    hosted = AgentsInProcess(sc).run()
    return procs, hosted, logs


def test_agent_processes_report_what_the_same_agents_in_process_report(matches):
    procs, hosted, _ = matches
    assert procs["penalties"] == hosted["penalties"] == 1
    assert procs["messages"]["home"]["sent"] > 20  # the budget (60 here) is being spent
    stable = {k: v for k, v in procs.items() if k not in VARYING}
    assert stable == {k: v for k, v in hosted.items() if k not in VARYING}


def test_the_agents_play_by_their_networks_send_policy(matches):
    header, _ = read_log(next(matches[2].glob("agent-1-3.log")))
    team = _scenario().home
    assert team.network.budget is not None
    assert header["config"]["brain"]["send_policy"] == team_brain_config(team).send_policy
    assert header["config"]["brain"]["send_policy"] == "urgent"  # the budget's default


def test_a_penalised_agent_stands_penalised_and_plays_again_when_back(matches):
    _, frames = read_log(next(matches[2].glob("agent-1-3.log")))
    by_time = [(f["in"]["t"], f["out"]["states"][0]) for f in frames]
    back = PENALTY_AT_S + PENALTY_S
    # GameController packets come at 2 Hz: allow one period either side of each change.
    before = [s for t, s in by_time if 13.6 < t < PENALTY_AT_S - 0.1]
    during = [s for t, s in by_time if PENALTY_AT_S + 0.6 < t < back - 0.1]
    after = [s for t, s in by_time if back + 0.6 < t]
    assert before and during and after
    assert "gamePenalized" not in before
    assert set(during) == {"gamePenalized"}
    assert "gamePenalized" not in after
    assert all(s not in ("gameInitial", "gameReady", "gameSet") for s in after)


def test_a_team_without_a_playbook_cannot_be_agents():
    sc = scenarios.load("scenarios/perfect-comm.yaml")  # the away team plays the simple policy
    with pytest.raises(ValueError, match="simple policy"):
        AgentsInProcess(sc, teams=(1,))
