"""``playbook validate FILE...``: every problem of every file, one a line on stderr as
``file:line:col: path: message``; ``FILE: ok`` on stdout for each good file.

Exit status: 0 when every file is a valid playbook, 1 when any is not (or cannot be read),
2 for a usage error."""

from __future__ import annotations

import argparse
import sys

from playbook.commands import parse_or_exit_code

SUMMARY = "check playbook files, reporting every problem at its line and column"


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="playbook validate", description=SUMMARY)
    p.add_argument("files", nargs="+", metavar="FILE", help="playbook YAML files")
    p.add_argument("-q", "--quiet", action="store_true", help="print nothing for valid files")
    return p


def main(argv: list[str] | None = None) -> int:
    args = parse_or_exit_code(parser(), argv)
    if isinstance(args, int):
        return args
    from playbook.io import PlaybookError, load

    status = 0
    for file in args.files:
        try:
            load(file)
        except PlaybookError as exc:
            for problem in exc.problems:
                print(problem, file=sys.stderr)
            status = 1
        except OSError as exc:
            print(f"{file}: cannot read: {exc.strerror or exc}", file=sys.stderr)
            status = 1
        else:
            if not args.quiet:
                print(f"{file}: ok")
    return status
