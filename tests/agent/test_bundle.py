"""playbook bundle: the exported module, a config per robot, a start script."""

import json
import os

from agent.bundle import read_config
from agent.commands import agent as agent_cli
from agent.commands import bundle as bundle_cli
from agent.playbook_module import ExportedPlaybook, load_module


def test_bundle_writes_module_configs_and_start_script(tmp_path, capsys):
    out = tmp_path / "bundle"
    assert bundle_cli.main(["--team", "17", "-o", str(out), "--port-offset", "5"]) == 0
    assert ExportedPlaybook(load_module(out / "playbook.py")).goalie_number == 1
    configs = sorted((out / "robots").glob("player-*.json"))
    assert [c.name for c in configs] == [f"player-{n}.json" for n in (1, 2, 3, 4)]
    cfg = json.loads(configs[1].read_text())
    assert cfg["team"] == 17 and cfg["player"] == 2
    assert cfg["ports"] == {"team": 10022, "gamecontroller": 3843, "return": 3944}
    assert read_config(configs[1])["playbook"] == str((out / "playbook.py").resolve())
    start = out / "start.sh"
    assert os.access(start, os.X_OK) and "robots/player-$player.json" in start.read_text()


def test_agent_reads_a_bundle_config(tmp_path, capsys):
    out = tmp_path / "b"
    bundle_cli.main(["--team", "9", "-o", str(out), "--players", "3"])
    capsys.readouterr()
    # A valid config: the agent gets as far as connecting to its body (LoLA; none here).
    assert agent_cli.main(["--config", str(out / "robots" / "player-3.json"),
                           "--socket", str(tmp_path / "no-lola")]) == 1  # fmt: skip
    assert "cannot connect to LoLA" in capsys.readouterr().err
    bad = out / "robots" / "player-3.json"
    bad.write_text(json.dumps({**json.loads(bad.read_text()), "player": 99}))
    assert agent_cli.main(["--config", str(bad)]) == 1
    assert "player must be a whole number in 1..20" in capsys.readouterr().err


def test_bundle_refuses_a_bad_playbook(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text("format_version: 1\nname: [\n")
    assert bundle_cli.main(["--playbook", str(bad), "--team", "1", "-o", str(tmp_path / "o")]) == 1
    assert "bad.yaml:" in capsys.readouterr().err
