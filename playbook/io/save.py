"""Writing playbook files: atomically (a temporary file in the same folder, fsync, rename),
keeping the previous contents as rotated backups (``FILE.bak`` the latest, then
``FILE.bak.1``, ... ``DEFAULT_BACKUPS`` in all unless told), and never writing a playbook that
does not load. What is checked is the very text about to be written, so a file that was
saved always loads again. A temporary file that a killed save left behind is removed by the
next save of that file."""

from __future__ import annotations

import contextlib
import os
import stat
import tempfile
import time
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from playbook.io.build import build
from playbook.io.dump import dumps_document, dumps_playbook
from playbook.io.yamlsafe import parse
from playbook.model import Playbook

BACKUP_SUFFIX = ".bak"
DEFAULT_BACKUPS = 3
# A temporary file of ours this old is left from a save that was killed: one save of a
# playbook (at most 1 MiB) takes well under a second, so no live save owns it.
STALE_TEMP_SECONDS = 60.0


def save(
    path: str | os.PathLike, playbook_or_document: Playbook | Mapping, *, schema: str | None = None
) -> None:
    """Write a Playbook as a fresh file (``schema``: see ``dumps_playbook``), or a round-trip
    document as ``save_document`` does. Raises PlaybookError, writing nothing, if the result
    would not load."""
    if isinstance(playbook_or_document, Playbook):
        _save_text(path, dumps_playbook(playbook_or_document, schema=schema))
    else:
        save_document(path, playbook_or_document)


def save_document(path: str | os.PathLike, doc: Any, *, backups: int = DEFAULT_BACKUPS) -> None:
    """Write an edited round-trip document, comments and key order kept. Raises
    PlaybookError, leaving the file as it was, if the document is not a valid playbook."""
    _save_text(path, dumps_document(doc), backups)


def _save_text(path: str | os.PathLike, text: str, backups: int = DEFAULT_BACKUPS) -> None:
    build(parse(text, os.fspath(path)))  # raises PlaybookError
    write_atomic(path, text, backups=backups)


def backup_paths(path: str | os.PathLike, count: int) -> list[Path]:
    """Where the ``count`` backups of ``path`` go, latest first.

    >>> [p.name for p in backup_paths("/x/pb.yaml", 3)]
    ['pb.yaml.bak', 'pb.yaml.bak.1', 'pb.yaml.bak.2']
    """
    target = Path(path)
    first = target.with_name(target.name + BACKUP_SUFFIX)
    return [first] + [first.with_name(f"{first.name}.{i}") for i in range(1, count)]


def write_atomic(
    path: str | os.PathLike,
    text: str | bytes,
    *,
    backup: bool = True,
    backups: int = DEFAULT_BACKUPS,
) -> None:
    """Replace the file's content with ``text`` (UTF-8, or bytes as they are) so that a crash at any moment leaves
    either the old file or the new one, never a mix. With ``backup``, the old content is kept
    beside it as FILE.bak, the backups before it moved along to FILE.bak.1 and on, ``backups``
    in all (the oldest dropped). A symbolic link is written through, not replaced."""
    target = Path(os.path.realpath(path))
    _remove_stale_temps(target)
    mode = 0o644
    previous = None
    try:
        mode = stat.S_IMODE(target.stat().st_mode)
        if backup and backups > 0:
            previous = target.read_bytes()
    except FileNotFoundError:
        pass
    if previous is not None:
        _rotate(backup_paths(target, backups), previous, mode)
    _replace(target, text.encode("utf-8") if isinstance(text, str) else bytes(text), mode)


def _rotate(paths: list[Path], previous: bytes, mode: int) -> None:
    """``previous`` becomes ``paths[0]``; each older backup moves one along (renames, each
    atomic: a crash in between loses at most the oldest one)."""
    with contextlib.suppress(OSError):
        if paths[0].read_bytes() == previous:
            return  # saved again unchanged: the backups already hold it
    for newer, older in reversed(list(zip(paths, paths[1:], strict=False))):
        with contextlib.suppress(FileNotFoundError):
            os.replace(newer, older)
    _replace(paths[0], previous, mode)


def _temp_prefix(target: Path) -> str:
    return f".{target.name}."


def _remove_stale_temps(target: Path) -> None:
    prefix, now = _temp_prefix(target), time.time()
    with contextlib.suppress(OSError):
        for entry in os.scandir(target.parent):
            if not (entry.name.startswith(prefix) and entry.name.endswith(".tmp")):
                continue
            with contextlib.suppress(OSError):
                if entry.is_file(follow_symlinks=False) and (
                    now - entry.stat(follow_symlinks=False).st_mtime > STALE_TEMP_SECONDS
                ):
                    os.unlink(entry.path)


def _replace(target: Path, data: bytes, mode: int) -> None:
    fd, tmp = tempfile.mkstemp(dir=target.parent, prefix=_temp_prefix(target), suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.chmod(tmp, mode)
        os.replace(tmp, target)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise
    _fsync_dir(target.parent)


def _fsync_dir(directory: Path) -> None:
    """Make the rename itself durable. Not every platform can open a directory."""
    try:
        fd = os.open(directory, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)
