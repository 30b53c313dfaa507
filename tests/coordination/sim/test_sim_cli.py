"""``playbook simulate`` end to end."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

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


def test_a_seed_out_of_range_names_the_range(capsys):
    assert simulate.main(["x.yaml", "--seed", "99999999999999999999999"]) == 2
    err = capsys.readouterr().err
    assert f"seed must be from 0 to {2**63 - 1}" in err and ">= 0" not in err
    assert simulate.main(["x.yaml", "--seed", "-1"]) == 2
    assert f"seed must be from 0 to {2**63 - 1}, got -1" in capsys.readouterr().err


@pytest.fixture
def no_match(monkeypatch):
    """Fails the test if a match is played: bad output paths must be refused before."""
    import coordination.sim.match as match

    def refuse(*args, **kwargs):
        raise AssertionError("the match was played before the output path was checked")

    monkeypatch.setattr(match, "Match", refuse)


@pytest.mark.parametrize("option", ["--json", "--replay"])
@pytest.mark.parametrize(
    ("where", "why"),
    [("nodir/r.json", "no such directory"), (".", "is a directory"),
     ("afile/r.json", "not a directory")],
)  # fmt: skip
def test_an_unwritable_output_is_refused_before_the_match(
    tmp_path, capsys, no_match, option, where, why
):
    (tmp_path / "afile").write_text("x")
    out = str(tmp_path / where)
    assert simulate.main([str(ROOT / "scenarios" / "loss-30.yaml"), option, out, "-q"]) == 1
    err = capsys.readouterr().err
    assert err.startswith(f"{out}: cannot write: {why}") and "Traceback" not in err


@pytest.mark.skipif(not Path("/dev/full").exists(), reason="needs /dev/full")
@pytest.mark.parametrize("option", ["--json", "--replay"])
def test_a_full_disk_is_reported_not_a_traceback(capsys, option):
    path = str(ROOT / "scenarios" / "loss-30.yaml")
    assert simulate.main([path, "--minutes", "0.1", option, "/dev/full", "-q"]) == 1
    err = capsys.readouterr().err
    assert err.startswith("/dev/full: cannot write: ") and "space" in err
    assert Path("/dev/full").is_char_device()  # written in place, never replaced by a rename


def test_the_json_report_replaces_an_old_one_atomically(tmp_path, capsys):
    out = tmp_path / "r.json"
    out.write_text("old")
    path = str(ROOT / "scenarios" / "loss-30.yaml")
    assert simulate.main([path, "--minutes", "0.1", "--json", str(out), "-q"]) == 0
    assert json.loads(out.read_text())["sim_seconds"] == 6.0
    assert sorted(p.name for p in tmp_path.iterdir()) == ["r.json"]  # no temp file, no .bak


def test_json_to_stdout_keeps_stdout_valid_json_with_the_table_on_stderr(capsys):
    path = str(ROOT / "scenarios" / "loss-30.yaml")
    assert simulate.main([path, "--minutes", "0.1", "--json", "-"]) == 0
    captured = capsys.readouterr()
    assert json.loads(captured.out)["sim_seconds"] == 6.0
    assert "role switches per minute" in captured.err and "x real time" in captured.err
