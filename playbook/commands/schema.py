"""``playbook schema [-o FILE]``: the JSON Schema of the playbook format, for editors (name it
in a ``# yaml-language-server: $schema=...`` line at the top of a playbook)."""

from __future__ import annotations

import argparse
import sys

from playbook.commands import parse_or_exit_code

SUMMARY = "print the JSON Schema of the playbook format (for editor completion and checks)"


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="playbook schema", description=SUMMARY)
    p.add_argument("-o", "--output", metavar="FILE", help="write the schema to FILE")
    return p


def main(argv: list[str] | None = None) -> int:
    args = parse_or_exit_code(parser(), argv)
    if isinstance(args, int):
        return args
    from playbook.io import write_atomic
    from playbook.schema import schema_text

    text = schema_text()
    if args.output is None:
        sys.stdout.write(text)
        return 0
    try:
        write_atomic(args.output, text, backup=False)
    except OSError as exc:
        print(f"{args.output}: cannot write: {exc.strerror or exc}", file=sys.stderr)
        return 1
    return 0
