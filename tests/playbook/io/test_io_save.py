"""Atomic save: a crash at any point leaves the previous file whole, and no stray files."""

import os
from pathlib import Path

import pytest

from playbook.io import load, save, write_atomic

GOOD = Path(__file__).parent / "good"


@pytest.fixture
def target(tmp_path):
    path = tmp_path / "win.yaml"
    path.write_text("previous content\n")
    return path


def listing(path: Path) -> list[str]:
    return sorted(p.name for p in path.parent.iterdir())


def test_write_replaces_and_keeps_a_backup(target):
    write_atomic(target, "new content\n")
    assert target.read_text() == "new content\n"
    assert target.with_name("win.yaml.bak").read_text() == "previous content\n"
    assert listing(target) == ["win.yaml", "win.yaml.bak"]


def test_a_crash_at_the_rename_leaves_the_previous_file(target, monkeypatch):
    real = os.replace

    def crash(src, dst):
        if Path(dst) == target:
            raise OSError("simulated crash")
        real(src, dst)

    monkeypatch.setattr(os, "replace", crash)
    with pytest.raises(OSError, match="simulated crash"):
        write_atomic(target, "new content\n")
    assert target.read_text() == "previous content\n"
    assert listing(target) == ["win.yaml", "win.yaml.bak"]


def test_a_crash_while_writing_leaves_the_previous_file(target, monkeypatch):
    def crash(fd):
        raise OSError("disk full")

    monkeypatch.setattr(os, "fsync", crash)
    with pytest.raises(OSError, match="disk full"):
        write_atomic(target, "new content\n")
    assert target.read_text() == "previous content\n"
    assert listing(target) == ["win.yaml"]


def test_a_new_file_gets_no_backup(tmp_path):
    path = tmp_path / "new.yaml"
    save(path, load(GOOD / "minimal.yaml"))
    assert listing(path) == ["new.yaml"]
    assert load(path).name == "Minimal"


def test_the_file_mode_is_kept(target):
    target.chmod(0o640)
    write_atomic(target, "x\n")
    assert target.stat().st_mode & 0o777 == 0o640


def test_a_symbolic_link_is_written_through(tmp_path, target):
    link = tmp_path / "link.yaml"
    link.symlink_to(target)
    write_atomic(link, "through\n")
    assert link.is_symlink()
    assert target.read_text() == "through\n"


def test_an_invalid_playbook_is_never_written(target):
    pb = load(GOOD / "minimal.yaml")
    import dataclasses

    broken = dataclasses.replace(pb, default_strategy="sNone")
    with pytest.raises(Exception, match="unknown strategy 'sNone'"):
        save(target, broken)
    assert target.read_text() == "previous content\n"
