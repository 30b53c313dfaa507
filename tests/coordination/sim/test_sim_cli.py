"""``playbook simulate`` end to end."""

import json
import subprocess
import sys
from pathlib import Path

from coordination.commands import simulate

ROOT = Path(__file__).resolve().parents[3]
KEYS = {"sim_seconds", "wall_seconds", "realtime_factor", "chasers", "role_switches_per_minute",
        "goals", "illegal_defender_seconds", "messages", "backup_position_seconds"}  # fmt: skip


def test_simulate_writes_the_json_report_and_prints_a_summary(tmp_path):
    out = tmp_path / "out.json"
    replay = tmp_path / "replay.jsonl"
    # The installed console script, as a user runs it.
    playbook = Path(sys.executable).with_name("playbook")
    proc = subprocess.run(
        [str(playbook), "simulate", str(ROOT / "scenarios" / "perfect-comm.yaml"),
         "--minutes", "0.5", "--json", str(out), "--replay", str(replay)],
        capture_output=True, text=True, timeout=300, cwd=tmp_path,
    )  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    report = json.loads(out.read_text())
    assert KEYS <= set(report)
    assert report["sim_seconds"] == 30.0
    for team in ("home", "away"):
        assert set(report["chasers"][team]) >= {"0", "1", "2+"}
    assert {"sent", "delivered", "dropped"} <= set(report["messages"])
    assert "role switches per minute" in proc.stdout
    assert "x real time" in proc.stdout
    lines = replay.read_text().splitlines()
    assert json.loads(lines[0])["replay"] == 1 and len(lines) == 1 + 900


def test_seed_overrides_and_json_to_stdout(capsys):
    path = str(ROOT / "scenarios" / "loss-30.yaml")
    assert simulate.main([path, "--minutes", "0.25", "--seed", "99", "--json", "-", "-q"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["seed"] == 99 and report["sim_seconds"] == 15.0


def test_a_bad_scenario_is_reported_at_its_place(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text(
        "format: 1\nname: x\nteams:\n  home: {playbok: nbites2008}\n  away: {policy: simple}\n"
    )
    assert simulate.main([str(bad)]) == 1
    err = capsys.readouterr().err
    assert f"{bad}:4:10: teams.home.playbok: unknown key 'playbok'" in err


def test_usage_errors_exit_2(capsys):
    assert simulate.main([]) == 2
    assert simulate.main(["x.yaml", "--minutes", "-3"]) == 2
