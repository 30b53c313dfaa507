"""`playbook export FILE [-o OUT.py]`: the playbook as one standalone Python module.

The module imports only the standard library (see ``playbook.export``). Without ``-o`` it is
printed; with ``-o`` it replaces OUT.py atomically, so a robot never imports a half-written
file. Exit status: 0 done, 1 the playbook cannot be read or exported (problems on stderr as
``file:line:col: path: message``), 2 bad options.
"""

from __future__ import annotations

import argparse
import os
import sys

from playbook.commands import load_or_report

SUMMARY = "write a playbook as one standalone Python module (standard library only) for robots"


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="playbook export", description=SUMMARY)
    p.add_argument("file", help="playbook YAML file")
    p.add_argument("-o", "--output", metavar="OUT.py", help="write here (default: stdout)")
    return p


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    from playbook.export import export_source
    from playbook.io import write_atomic

    if args.output is not None and _same_file(args.output, args.file):
        print(
            f"{args.output}: is the playbook being exported; choose another output", file=sys.stderr
        )
        return 1

    pb = load_or_report(args.file)
    if pb is None:
        return 1
    try:
        text = export_source(pb, args.file)
    except ValueError as err:
        print(f"{args.file}: cannot export: {err}", file=sys.stderr)
        return 1
    if args.output is None:
        sys.stdout.write(text)
        return 0
    try:
        # The previous module is kept as OUT.py.bak: a robot's last good code is not lost.
        write_atomic(args.output, text)
    except OSError as err:
        print(f"{args.output}: cannot write: {err.strerror or err}", file=sys.stderr)
        return 1
    return 0


def _same_file(a: str, b: str) -> bool:
    try:
        return os.path.samefile(a, b)
    except OSError:
        return False
