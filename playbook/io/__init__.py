"""Playbook files in and out.

``load`` / ``loads`` read a playbook, checking everything and raising ``PlaybookError`` with
every problem of the file, each at its line and column. ``load_document`` also gives the
round-trip document (comments and key order kept) for editing; ``save_document`` writes it
back, atomically and only if it is still a valid playbook. ``dumps_playbook`` writes a model
as a fresh file.
"""

from __future__ import annotations

import os
from typing import Any, NamedTuple

from playbook.io.build import build
from playbook.io.dump import dumps_document, dumps_playbook
from playbook.io.errors import PlaybookError, Problem
from playbook.io.save import save, save_document, write_atomic
from playbook.io.yamlsafe import parse, read_limited, round_trip_document
from playbook.model import Playbook

__all__ = [
    "LoadedDocument",
    "PlaybookError",
    "Problem",
    "dumps_document",
    "dumps_playbook",
    "load",
    "load_document",
    "loads",
    "loads_document",
    "save",
    "save_document",
    "write_atomic",
]


class LoadedDocument(NamedTuple):
    document: Any  # ruamel CommentedMap
    playbook: Playbook


def loads(data: str | bytes, filename: str = "<string>") -> Playbook:
    """The playbook in ``data``; ``filename`` is what problems name as their file."""
    return build(parse(data, filename))


def load(path: str | os.PathLike) -> Playbook:
    """The playbook in a file. Problems name the file as ``path`` was given. OSError when the
    file cannot be read."""
    name = os.fspath(path)
    return loads(read_limited(name), name)


def load_document(path: str | os.PathLike) -> LoadedDocument:
    """The round-trip document of a file and the playbook it holds."""
    name = os.fspath(path)
    return loads_document(read_limited(name), name)


def loads_document(data: str | bytes, filename: str = "<string>") -> LoadedDocument:
    """As ``load_document``, from text (an upload, an editor buffer)."""
    parsed = parse(data, filename)
    playbook = build(parsed)  # checked before any Python object is built for the document
    return LoadedDocument(round_trip_document(parsed), playbook)
