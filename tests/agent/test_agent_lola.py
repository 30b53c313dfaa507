"""The Brain on a Nao's body: playbook agent --platform lola against the LoLA emulator."""

import os

from agent_kit import exported_nbites_fixture  # noqa: F401 (a fixture)

from agent.commands import agent as agent_cli
from agent.platform.lola_emulator import LolaEmulator


def test_agent_runs_its_brain_over_lola(tmp_path, exported_nbites, capsys):
    path = str(tmp_path / "robocup")
    offset = 20000 + os.getpid() % 10000  # the team and GameController ports of this test
    with LolaEmulator(path) as emulator:
        code = agent_cli.main([
            "--team", "17", "--player", "2", "--playbook", str(exported_nbites),
            "--platform", "lola", "--socket", path, "--seconds", "1.0",
            "--port-offset", str(offset),
        ])  # fmt: skip
    assert code == 0
    err = capsys.readouterr().err
    assert " frames; LoLA: " in err
    assert emulator.stats.answers > 40  # about 83 cycles a second
    assert emulator.stats.errors == []


def test_no_lola_socket_is_a_clear_error(tmp_path, exported_nbites, capsys):
    code = agent_cli.main(["--team", "17", "--player", "2", "--playbook", str(exported_nbites),
                           "--socket", str(tmp_path / "none")])  # fmt: skip
    assert code == 1
    assert "LoLA" in capsys.readouterr().err
