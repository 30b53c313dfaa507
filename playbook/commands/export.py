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
import tempfile

SUMMARY = "write a playbook as one standalone Python module (standard library only) for robots"


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="playbook export", description=SUMMARY)
    p.add_argument("file", help="playbook YAML file")
    p.add_argument("-o", "--output", metavar="OUT.py", help="write here (default: stdout)")
    return p


def write_atomically(path: str, text: str) -> None:
    """Write ``text`` to a temporary file beside ``path``, then rename it over ``path``."""
    directory = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(dir=directory, prefix=".playbook-export-", suffix=".tmp")
    try:
        with os.fdopen(fd, "w", encoding="utf-8", newline="\n") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        # mkstemp makes the file private; an exported module is meant to be read and copied.
        mode = os.stat(path).st_mode & 0o7777 if os.path.exists(path) else 0o644
        os.chmod(tmp, mode)
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        raise


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    from playbook.export import export_source
    from playbook.io import PlaybookError, load

    try:
        pb = load(args.file)
    except PlaybookError as err:
        for problem in err.problems:
            print(problem, file=sys.stderr)
        return 1
    except OSError as err:
        print(f"{args.file}: cannot read: {err.strerror or err}", file=sys.stderr)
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
        write_atomically(args.output, text)
    except OSError as err:
        print(f"{args.output}: cannot write: {err.strerror or err}", file=sys.stderr)
        return 1
    return 0
