"""``playbook validate``: located problems on stderr, ``FILE: ok`` on stdout, exit 0 / 1 / 2."""

import shutil
from pathlib import Path

from playbook import cli
from playbook.commands import validate

GOOD = Path(__file__).parent / "good"
BAD = Path(__file__).parent / "malformed" / "unknown_role.yaml"


def test_good_files_are_ok(capsys):
    files = [str(p) for p in sorted(GOOD.glob("*.yaml"))]
    assert validate.main(files) == 0
    out, err = capsys.readouterr()
    assert out.splitlines() == [f"{f}: ok" for f in files]
    assert err == ""


def test_one_bad_file_fails_the_run_and_the_good_ones_still_report(capsys):
    good = str(GOOD / "minimal.yaml")
    assert validate.main([good, str(BAD)]) == 1
    out, err = capsys.readouterr()
    assert out == f"{good}: ok\n"
    assert err == (
        f"{BAD}:17:9: formations.Normal.roles[1]: unknown role 'DEFENDR' (did you mean 'DEFENDER'?)\n"
    )


def test_the_path_is_printed_as_given(tmp_path, monkeypatch, capsys):
    shutil.copy(BAD, tmp_path / "win.yaml")
    monkeypatch.chdir(tmp_path)
    assert validate.main(["./win.yaml"]) == 1
    assert capsys.readouterr().err.startswith("./win.yaml:17:9: ")


def test_a_missing_file_cannot_be_read(tmp_path, capsys):
    missing = str(tmp_path / "nope.yaml")
    assert validate.main([missing]) == 1
    assert capsys.readouterr().err == f"{missing}: cannot read: No such file or directory\n"


def test_a_directory_cannot_be_read(tmp_path, capsys):
    assert validate.main([str(tmp_path)]) == 1
    err = capsys.readouterr().err
    assert err.startswith(f"{tmp_path}: cannot read: ") and "Traceback" not in err


def test_usage_errors_exit_2(capsys):
    assert validate.main([]) == 2
    assert "usage: playbook validate" in capsys.readouterr().err
    assert validate.main(["--frobnicate", "x"]) == 2


def test_help_exits_0(capsys):
    assert validate.main(["--help"]) == 0
    assert validate.SUMMARY in capsys.readouterr().out


def test_quiet_prints_nothing_for_good_files(capsys):
    assert validate.main(["-q", str(GOOD / "minimal.yaml")]) == 0
    assert capsys.readouterr() == ("", "")


def test_the_playbook_command_dispatches_to_validate(capsys):
    assert cli.main(["validate", str(GOOD / "minimal.yaml")]) == 0
    assert capsys.readouterr().out.endswith(": ok\n")
