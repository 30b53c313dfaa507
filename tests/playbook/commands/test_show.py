"""`playbook show`: the JSON it prints is what the library answers, and bad input is refused
with a message and exit status, never a traceback."""

import json
from pathlib import Path

import pytest

from playbook.commands.show import main
from playbook.evaluate import evaluate
from playbook.io import load
from playbook.situation import Situation

ROOT = Path(__file__).resolve().parents[3]
NBITES = str(ROOT / "strategies" / "nbites2008.yaml")


def test_json_matches_library(capsys):
    assert main([NBITES, "--ball", "0.8,-0.4", "--players", "3", "--json"]) == 0
    printed = json.loads(capsys.readouterr().out)
    want = evaluate(load(NBITES), Situation(0.8, -0.4, field_players=3)).as_dicts()
    assert printed == want
    assert [set(d) for d in printed] == [{"role", "sub_role", "x", "y", "heading"}] * len(want)


def test_forced_formation_and_situation_flags(capsys):
    args = [NBITES, "--ball", "-2.8,0.1", "--formation", "Goalbox", "--no-goalie", "--json"]
    assert main(args) == 0
    roles = [d["role"] for d in json.loads(capsys.readouterr().out)]
    assert roles == ["DEFENDER", "DEFENDER", "ATTACKER"]


def test_table_output_names_strategy_and_formation(capsys):
    assert main([NBITES, "--ball", "0,0", "--state", "READY"]) == 0
    assert "formation Kickoff" in capsys.readouterr().out


@pytest.mark.parametrize(
    "args, message",
    [
        (["--ball", "1"], "expected X,Y"),
        (["--ball", "a,b"], "expected X,Y"),
        (["--ball", "nan,0"], "finite"),
        (["--ball", "0,0", "--players", "0"], "at least 1"),
        (["--ball", "0,0", "--since-kickoff", "-1"], "at least 0"),
        (["--ball", "0,0", "--game-time", "inf"], "finite"),
        (["--ball", "0,0", "--state", "PLAY"], "invalid choice"),
    ],
)
def test_bad_options_are_usage_errors(capsys, args, message):
    with pytest.raises(SystemExit) as exit_:
        main([NBITES, *args])
    assert exit_.value.code == 2
    assert message in capsys.readouterr().err


@pytest.mark.parametrize(
    "args, message",
    [
        (["--formation", "Goalbx"], "unknown formation 'Goalbx'"),
        (["--strategy", "sLose"], "unknown strategy 'sLose'"),
        (["--players", "9"], "the team has 3 field players"),
    ],
)
def test_unknown_names_and_too_many_players(capsys, args, message):
    assert main([NBITES, "--ball", "0,0", *args]) == 1
    assert message in capsys.readouterr().err


def test_missing_and_invalid_files(tmp_path, capsys):
    assert main([str(tmp_path / "nope.yaml"), "--ball", "0,0"]) == 1
    assert "cannot read" in capsys.readouterr().err
    bad = tmp_path / "bad.yaml"
    bad.write_text("format: 1\nname: x\n", encoding="utf-8")
    assert main([str(bad), "--ball", "0,0"]) == 1
    assert f"{bad}:" in capsys.readouterr().err


TEAM = str(ROOT / "tests" / "playbook" / "io" / "good" / "team_samples.yaml")


def test_team_samples_show_matches_library_and_hand_blend(capsys):
    assert main([TEAM, "--ball", "1,0.5", "--json"]) == 0
    printed = json.loads(capsys.readouterr().out)
    assert printed == evaluate(load(TEAM), Situation(1.0, 0.5)).as_dicts()
    # By hand: (1, 0.5) = 1/6 (0, 0) + 1/2 (2, 0) + 1/3 (0, 1.5), the samples' balls, so
    # STRIKER stands at 1/6 (0.5, 0) + 1/2 (2, 0.5) + 1/3 (0.3, 1.2) = (1.18333, 0.65).
    striker = next(d for d in printed if d["sub_role"] == "STRIKER")
    assert striker["x"] == pytest.approx(0.5 / 6 + 1 + 0.1, abs=1e-12)
    assert striker["y"] == pytest.approx(0.25 + 0.4, abs=1e-12)
