"""Subcommands of the ``playbook`` command that the base layer provides. Each module has a
one-line ``SUMMARY`` and ``main(argv) -> int``; heavy imports stay inside ``main``."""

from __future__ import annotations

import argparse
import sys
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from playbook.model import Playbook


def parse_or_exit_code(
    parser: argparse.ArgumentParser, argv: list[str] | None
) -> argparse.Namespace | int:
    """The parsed arguments, or the exit status argparse chose (0 after --help, 2 for a
    usage error): a command's ``main`` returns its status instead of raising SystemExit."""
    try:
        return parser.parse_args(argv)
    except SystemExit as exc:
        return exc.code if isinstance(exc.code, int) else 2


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


def write_output(output: str | None, text: str) -> int:
    """``text`` to standard output (``output`` None) or atomically to the file ``output``
    (the file it replaces kept as OUTPUT.bak); the exit status, 1 after printing why it
    could not be written."""
    if output is None:
        sys.stdout.write(text)
        return 0
    from playbook.io import write_atomic

    try:
        write_atomic(output, text)
    except OSError as err:
        print(f"{output}: cannot write: {err.strerror or err}", file=sys.stderr)
        return 1
    return 0
