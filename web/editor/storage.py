"""The editor's only contact with ``playbook.io`` and ``playbook.export``.

An edited document is checked by writing it out and reading it back with the same loader
``playbook validate`` uses: the problems then carry the lines and columns the saved file will
have, and nothing the loader would refuse can reach the preview or the disk.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from playbook.io import PlaybookError, dumps_document, loads
from playbook.io import load_document as _load_document
from playbook.io import loads_document as _loads_document
from playbook.io import save_document as _save_document
from playbook.io.save import DEFAULT_BACKUPS
from playbook.io.yamlsafe import parse as parse_yaml
from playbook.io.yamlsafe import round_trip_document
from playbook.model import Playbook

__all__ = [
    "DEFAULT_BACKUPS",
    "PlaybookError",
    "check",
    "dump",
    "export",
    "load_document",
    "loads_document",
    "parse",
    "reread",
    "save_document",
]


def load_document(path: Path) -> tuple[Any, Playbook]:
    loaded = _load_document(path)
    return loaded.document, loaded.playbook


def loads_document(text: str | bytes, filename: str) -> tuple[Any, Playbook]:
    """A round-trip document and its playbook from text (an upload), checked as
    ``load_document`` checks a file."""
    loaded = _loads_document(text, filename)
    return loaded.document, loaded.playbook


def dump(doc: Any) -> str:
    return dumps_document(doc)


def reread(text: str, filename: str) -> Any:
    """A new round-trip document of ``dump``'s ``text``: a copy to change on another thread
    (``copy.deepcopy`` of a ruamel document can lose where its comments go)."""
    return round_trip_document(parse_yaml(text, filename))


def parse(doc: Any, filename: str) -> Playbook:
    """The playbook of an edited document; raises PlaybookError with located problems."""
    return check(dumps_document(doc), filename)


def check(text: str, filename: str) -> Playbook:
    """The playbook of ``dump``'s text of a document, as ``parse`` gives it."""
    return loads(text, filename)


def save_document(path: Path, doc: Any, backups: int) -> None:
    _save_document(path, doc, backups=backups)


def export(pb: Playbook, source_name: str) -> str:
    from playbook.export import export_source

    return export_source(pb, source_name)
