"""Writing playbook files: atomically (a temporary file in the same folder, fsync, rename),
keeping the previous content as ``FILE.bak``, and never writing a playbook that does not
load. What is checked is the very text about to be written, so a file that was saved always
loads again."""

from __future__ import annotations

import contextlib
import os
import stat
import tempfile
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from playbook.io.build import build
from playbook.io.dump import dumps_document, dumps_playbook
from playbook.io.yamlsafe import parse
from playbook.model import Playbook

BACKUP_SUFFIX = ".bak"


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


def save_document(path: str | os.PathLike, doc: Any) -> None:
    """Write an edited round-trip document, comments and key order kept. Raises
    PlaybookError, leaving the file as it was, if the document is not a valid playbook."""
    _save_text(path, dumps_document(doc))


def _save_text(path: str | os.PathLike, text: str) -> None:
    build(parse(text, os.fspath(path)))  # raises PlaybookError
    write_atomic(path, text)


def write_atomic(path: str | os.PathLike, text: str | bytes, *, backup: bool = True) -> None:
    """Replace the file's content with ``text`` (UTF-8, or bytes as they are) so that a crash at any moment leaves
    either the old file or the new one, never a mix. With ``backup``, the old content is kept
    beside it as FILE.bak. A symbolic link is written through, not replaced."""
    target = Path(os.path.realpath(path))
    mode = 0o644
    previous = None
    try:
        mode = stat.S_IMODE(target.stat().st_mode)
        if backup:
            previous = target.read_bytes()
    except FileNotFoundError:
        pass
    if previous is not None:
        _replace(target.with_name(target.name + BACKUP_SUFFIX), previous, mode)
    _replace(target, text.encode("utf-8") if isinstance(text, str) else bytes(text), mode)


def _replace(target: Path, data: bytes, mode: int) -> None:
    fd, tmp = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.", suffix=".tmp")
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
