"""Files named inside another file: a scenario's ``playbook:``, a sweep's ``scenarios:``.

Such a path is written by whoever wrote the naming file, not by the user running the
command, and may point anywhere (``playbook: /etc/passwd``). A named file that is not a YAML
mapping is refused at the loader's first error with one problem that says so and quotes
nothing of the file: the checker's usual "got the text '...'" would print its first line.
"""

from __future__ import annotations

import os

from playbook.io.build import build
from playbook.io.errors import PlaybookError, Problem
from playbook.io.yamlsafe import Map, Parsed, parse, read_limited
from playbook.model import Playbook


def refusal(what: str) -> str:
    return f"not a YAML {what} file (a mapping was expected; its content is not shown)"


def parse_named(path: str | os.PathLike, what: str) -> Parsed:
    """The parsed file at ``path``, which must be a YAML mapping; PlaybookError (one problem,
    no content quoted) otherwise. OSError when it cannot be read."""
    name = os.fspath(path)
    data = read_limited(name)  # too large: its own error, which quotes nothing
    try:
        parsed = parse(data, name)
    except PlaybookError as exc:
        first = exc.problems[0]
        raise PlaybookError([Problem(name, first.line, first.column, "", refusal(what))]) from None
    if not isinstance(parsed.tree, Map):
        where = (parsed.tree.line, parsed.tree.column) if parsed.tree is not None else (1, 1)
        raise PlaybookError([Problem(name, *where, "", refusal(what))])
    return parsed


def load_named_playbook(path: str | os.PathLike) -> Playbook:
    """``playbook.io.load`` for a playbook named in another file."""
    return build(parse_named(path, "playbook"))


__all__ = ["load_named_playbook", "parse_named", "refusal"]
