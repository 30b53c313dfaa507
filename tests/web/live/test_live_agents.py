"""The live view plays a match of agent processes and shows each robot's FSA states."""

import psutil

from coordination.sim import scenario as scenarios
from web.live.runner import LiveRunner
from web.live.view import roles_markdown


def test_live_runner_with_agent_processes_shows_fsa_states():
    sc = scenarios.load("scenarios/perfect-comm.yaml").with_minutes(0.2)
    runner = LiveRunner(sc, lambda frame: None)
    try:
        runner.set_agents(True)
        pids = list(runner.match.pids)
        assert len(pids) == 5
        for _ in range(60):  # INITIAL into READY: every agent has run its FSAs
            runner.step()
        snap = runner.match.snapshot()
        home = [r for r in snap.robots if r.team == 0]
        assert all(r.fsa_state.startswith("game") for r in home), [r.fsa_state for r in home]
        table = roles_markdown(snap)
        assert "FSA states" in table and home[0].fsa_state in table
        runner.set_agents(False)  # back in process: the agents are ended
        assert all(not psutil.pid_exists(p) or psutil.Process(p).status() == "zombie"
                   for p in pids)  # fmt: skip
        assert "FSA states" not in roles_markdown(runner.match.snapshot())
    finally:
        runner.stop()
