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


def test_saves_keep_rotated_backups_and_the_original_survives_two_saves(target):
    for text in ("second\n", "third\n", "fourth\n"):
        write_atomic(target, text)
    assert target.read_text() == "fourth\n"
    assert target.with_name("win.yaml.bak").read_text() == "third\n"
    assert target.with_name("win.yaml.bak.1").read_text() == "second\n"
    assert target.with_name("win.yaml.bak.2").read_text() == "previous content\n"
    write_atomic(target, "fifth\n")  # three kept: the oldest goes
    assert listing(target) == ["win.yaml", "win.yaml.bak", "win.yaml.bak.1", "win.yaml.bak.2"]
    assert target.with_name("win.yaml.bak.2").read_text() == "second\n"


def test_the_backup_count_is_configurable_and_an_unchanged_save_rotates_nothing(target):
    write_atomic(target, "second\n", backups=1)
    write_atomic(target, "third\n", backups=1)
    assert listing(target) == ["win.yaml", "win.yaml.bak"]
    assert target.with_name("win.yaml.bak").read_text() == "second\n"
    write_atomic(target, "third\n", backups=5)
    write_atomic(target, "third\n", backups=5)
    assert target.with_name("win.yaml.bak").read_text() == "third\n"
    assert target.with_name("win.yaml.bak.1").read_text() == "second\n"
    write_atomic(target, "fourth\n", backups=0)
    assert target.with_name("win.yaml.bak").read_text() == "third\n"  # untouched


def test_stale_temporary_files_of_a_killed_save_are_removed(target):
    stale = target.with_name(".win.yaml.k1ll3d.tmp")
    fresh = target.with_name(".win.yaml.inflight.tmp")  # another save, writing right now
    other = target.with_name(".other.yaml.k1ll3d.tmp")
    for p in (stale, fresh, other):
        p.write_text("half")
    old = stale.stat().st_mtime - 3600
    os.utime(stale, (old, old))
    os.utime(other, (old, old))
    write_atomic(target, "new content\n")
    names = listing(target)
    assert stale.name not in names and fresh.name in names and other.name in names
