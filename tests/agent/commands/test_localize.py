import json

from agent.commands.localize import main


def test_localize_writes_the_report(tmp_path, capsys):
    out = tmp_path / "loc.json"
    assert main(["--seed", "3", "--seconds", "10", "--json", str(out)]) == 0
    report = json.loads(out.read_text())
    assert set(report) >= {"mcl", "ekf", "opponents"}
    assert report["run"]["observations"] == "model"
    assert "kidnap_recovery_s" in capsys.readouterr().out


def test_localize_refuses_an_unwritable_output(tmp_path, capsys):
    assert main(["--seconds", "10", "--json", str(tmp_path / "no" / "x.json")]) == 1
    assert "cannot write" in capsys.readouterr().err
