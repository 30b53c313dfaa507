"""Subcommands of the ``playbook`` command that the base layer provides. Each module has a
one-line ``SUMMARY`` and ``main(argv) -> int``; heavy imports stay inside ``main``."""

from __future__ import annotations

import sys
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from playbook.model import Playbook


def load_or_report(path: str) -> Playbook | None:
    """The playbook at ``path``; None after printing why not to stderr (each problem as
    ``file:line:col: path: message``, or ``FILE: cannot read: ...``)."""
    from playbook.io import PlaybookError, load

    try:
        return load(path)
    except PlaybookError as err:
        for problem in err.problems:
            print(problem, file=sys.stderr)
    except OSError as err:
        print(f"{path}: cannot read: {err.strerror or err}", file=sys.stderr)
    return None
