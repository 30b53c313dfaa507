"""`playbook edit [FILE]`: the playbook editor and live simulator in the browser.

Serves the page on 127.0.0.1 (other machines cannot reach it unless ``--host`` says so) and
prints its URL; runs until Ctrl-C. Without FILE it opens ``my-playbook.yaml`` in the current
directory, made first as a copy of the shipped playbook if there is none, so the shipped
data is never written to. Exit status:
0 stopped by Ctrl-C, 1 the file cannot be opened (problems as ``file:line:col: path:
message``), 2 bad options.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from playbook.argtypes import whole

SUMMARY = "edit a playbook in the browser: field, tree, preview and live simulator"


DEFAULT = "nbites2008"
OWN = "my-playbook.yaml"  # the user's own copy, git-ignored
MODELINE = "# yaml-language-server: $schema="


def default_playbook() -> Path:
    """The shipped playbook the README starts from."""
    from coordination.sim.scenario import shipped_strategy

    path = shipped_strategy(DEFAULT)
    if path is None:
        raise OSError(f"the shipped playbook {DEFAULT}.yaml is not installed")
    return path


def own_playbook(folder: Path) -> tuple[Path, bool]:
    """``folder/my-playbook.yaml`` and whether it was made now, from the shipped playbook.
    The copy's schema modeline names the installed schema by its full path, since the
    shipped one is relative to the strategies folder."""
    path = folder / OWN
    if path.exists():
        return path, False
    from playbook.io.save import write_atomic

    shipped = default_playbook()
    lines = shipped.read_text(encoding="utf-8").splitlines(keepends=True)
    if lines and lines[0].startswith(MODELINE):
        schema = (shipped.parent / lines[0][len(MODELINE) :].strip()).resolve()
        lines[0] = f"{MODELINE}{schema}\n" if schema.is_file() else "#\n"
    write_atomic(path, "".join(lines), backup=False)
    return path, True


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="playbook edit", description=SUMMARY)
    p.add_argument("file", nargs="?",
                   help=f"playbook YAML file (default: ./{OWN}, copied from the shipped "
                   f"{DEFAULT}.yaml when it is not there yet)")  # fmt: skip
    p.add_argument(
        "--host", default="127.0.0.1",
        help="address to serve on (default 127.0.0.1: this machine only; 0.0.0.0: every interface)",
    )  # fmt: skip
    p.add_argument(
        "--port",
        type=whole(0, 65535, what="a port"),
        default=8080,
        help="port (default 8080; 0: any free one)",
    )
    p.add_argument("--no-live", action="store_true", help="leave out the live simulator view")
    p.add_argument("--backups", type=whole(0, 100, what="a number of backups"), default=None,
                   metavar="N", help="earlier versions Save keeps, FILE.bak and on (default 3)")  # fmt: skip
    return p


def address_problem(host: str) -> str | None:
    """Why the server could not listen on ``host``, or None. Asked before viser starts: given
    an address it cannot bind, viser's start-up waits forever instead of failing."""
    import socket

    try:
        infos = socket.getaddrinfo(host, None, type=socket.SOCK_STREAM)
    except (socket.gaierror, UnicodeError) as err:
        return f"cannot resolve {host!r}: {err}"
    family, _, _, _, sockaddr = infos[0]
    with socket.socket(family, socket.SOCK_STREAM) as s:
        try:
            # Port 0: only the address is in question; a busy port viser handles itself.
            s.bind((sockaddr[0], 0, *sockaddr[2:]))
        except OSError as err:
            return f"cannot serve on {host}: {err.strerror or err}"
    return None


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    from playbook.io import PlaybookError
    from web.app import EditorApp

    problem = address_problem(args.host)
    if problem is not None:
        print(f"playbook edit: {problem}", file=sys.stderr)
        return 1

    try:
        if args.file is not None:
            path = args.file
        else:
            own, made = own_playbook(Path.cwd())
            path = str(own)
            how = f"made from the shipped {DEFAULT}.yaml" if made else "your own copy"
            print(f"playbook edit: {own.resolve()} ({how}; Save writes there)")
        app = EditorApp(
            path, host=args.host, port=args.port, live=not args.no_live, backups=args.backups
        )
    except PlaybookError as err:
        for problem in err.problems:
            print(problem, file=sys.stderr)
        return 1
    except OSError as err:
        print(f"{args.file or OWN}: cannot open: {err.strerror or err}", file=sys.stderr)
        return 1
    if args.file is not None:
        print(f"playbook edit: {path}")
    return serve_until_interrupted(app)


def serve_until_interrupted(app) -> int:
    """Print the page's URL and serve until Ctrl-C (exit status 0), then stop the app."""
    print(f"open {app.url} in a browser; Ctrl-C stops", flush=True)
    try:
        while True:
            time.sleep(3600)
    except KeyboardInterrupt:
        return 0
    finally:
        app.stop()
