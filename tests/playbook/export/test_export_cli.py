"""`playbook export FILE [-o OUT.py]`."""

from __future__ import annotations

import glob
import os
import sys
import types

import pytest
from export_fixture_playbooks import rich_playbook
from export_helpers import load_exported, yaml_loader

from playbook.commands import export as command
from playbook.export import export_source

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(__file__))))


class FakePlaybookError(Exception):
    def __init__(self, problems):
        super().__init__("invalid playbook")
        self.problems = problems


@pytest.fixture
def fake_io(monkeypatch):
    """A stand-in for playbook.io: FILE 'bad.yaml' is invalid, 'missing.yaml' unreadable,
    anything else the rich playbook."""

    def load(path):
        if path.endswith("bad.yaml"):
            raise FakePlaybookError(["bad.yaml:3:5: roles.CHASER: expected a mapping"])
        if path.endswith("missing.yaml"):
            raise FileNotFoundError(2, "No such file or directory", path)
        return rich_playbook()

    from playbook.io import write_atomic

    module = types.ModuleType("playbook.io")
    module.load = load
    module.write_atomic = write_atomic
    module.PlaybookError = FakePlaybookError
    monkeypatch.setitem(sys.modules, "playbook.io", module)
    import playbook

    monkeypatch.setattr(playbook, "io", module, raising=False)


def test_summary_and_help(capsys):
    assert command.SUMMARY
    with pytest.raises(SystemExit) as exit_:
        command.main(["--help"])
    assert exit_.value.code == 0
    assert "-o OUT.py" in capsys.readouterr().out


def test_prints_module_without_output_option(fake_io, capsys):
    assert command.main(["strategies/rich.yaml"]) == 0
    assert capsys.readouterr().out == export_source(rich_playbook(), "strategies/rich.yaml")


def test_writes_output_atomically(fake_io, tmp_path, capsys):
    out = tmp_path / "robot.py"
    out.write_text("old")
    assert command.main(["strategies/rich.yaml", "-o", str(out)]) == 0
    assert out.read_text() == export_source(rich_playbook(), "strategies/rich.yaml")
    # No temp file left; the module it replaced is kept as a backup.
    assert sorted(p.name for p in tmp_path.iterdir()) == ["robot.py", "robot.py.bak"]
    assert (tmp_path / "robot.py.bak").read_text() == "old"
    assert capsys.readouterr() == ("", "")
    assert load_exported(out.read_text()).SOURCE == "strategies/rich.yaml"


def test_invalid_playbook_prints_problems(fake_io, tmp_path, capsys):
    out = tmp_path / "robot.py"
    assert command.main(["bad.yaml", "-o", str(out)]) == 1
    assert capsys.readouterr().err == "bad.yaml:3:5: roles.CHASER: expected a mapping\n"
    assert not out.exists()


def test_unreadable_file(fake_io, capsys):
    assert command.main(["missing.yaml"]) == 1
    assert capsys.readouterr().err == "missing.yaml: cannot read: No such file or directory\n"


def test_unwritable_output_leaves_nothing(fake_io, tmp_path, capsys):
    assert command.main(["x.yaml", "-o", str(tmp_path / "no" / "dir" / "robot.py")]) == 1
    assert "cannot write" in capsys.readouterr().err


def test_refuses_to_overwrite_the_playbook_it_reads(tmp_path, capsys):
    src = tmp_path / "mine.yaml"
    src.write_bytes(open(os.path.join(REPO, "strategies", "nbites2008.yaml"), "rb").read())
    before = src.read_bytes()
    assert command.main([str(src), "-o", str(tmp_path / "." / "mine.yaml")]) == 1
    assert "is the playbook being exported" in capsys.readouterr().err
    assert src.read_bytes() == before


def test_unexportable_playbook(fake_io, monkeypatch, capsys):
    from dataclasses import replace

    import playbook.io as io

    monkeypatch.setattr(io, "load", lambda path: replace(rich_playbook(), default_strategy="x'"))
    assert command.main(["x.yaml"]) == 1
    assert capsys.readouterr().err.startswith("x.yaml: cannot export: ")


@pytest.mark.parametrize(
    "path", sorted(glob.glob(os.path.join(REPO, "strategies", "*.yaml"))), ids=os.path.basename
)
def test_exports_shipped_playbooks_with_the_real_loader(path, tmp_path):
    yaml_loader()
    out = tmp_path / "robot.py"
    assert command.main([path, "-o", str(out)]) == 0
    module = load_exported(out.read_text())
    assert module.SOURCE == path
    assert isinstance(module.plan(0.0, 0.0), list)
