"""``playbook bundle [--playbook FILE] --team T -o DIR``: what goes onto the robots: the
exported playbook, a config per robot and a start script (see docs/deploy.md).

Exit status: 0 when written, 1 when the playbook is not valid or DIR cannot be written, 2 for
a usage error.
"""

from __future__ import annotations

import argparse
import sys

from playbook.argtypes import whole
from playbook.commands import parse_or_exit_code

SUMMARY = "write a deploy bundle: exported playbook, per-robot configs, start script"


def _players(text: str) -> list[int]:
    try:
        out = sorted({int(x) for x in text.split(",")})
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected numbers like 1,2,3, got {text!r}") from None
    if not out or not all(1 <= n <= 20 for n in out):
        raise argparse.ArgumentTypeError(f"player numbers are 1..20, got {text!r}")
    return out


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="playbook bundle", description=SUMMARY)
    p.add_argument("--playbook", default=None, metavar="FILE",
                   help="the playbook YAML (default: the shipped nbites2008)")  # fmt: skip
    p.add_argument("--team", type=whole(0, 255, what="team number"), required=True)
    p.add_argument("-o", "--out", required=True, metavar="DIR")
    p.add_argument("--players", type=_players, help="player numbers (default: 1..team size)")
    p.add_argument("--interface", default="0.0.0.0",
                   help="address the robots' UDP sockets bind (default: any, for broadcasts)")  # fmt: skip
    p.add_argument("--port-offset", type=whole(0, 50000, what="offset"), default=0)
    p.add_argument("--navigator", choices=("omni", "spin-walk-spin"), default="omni")
    return p


def main(argv: list[str] | None = None) -> int:
    args = parse_or_exit_code(parser(), argv)
    if isinstance(args, int):
        return args
    from agent.bundle import write_bundle
    from playbook.commands import load_or_report
    from playbook.shipped import shipped_file

    path = args.playbook or str(shipped_file("strategies", "nbites2008"))
    pb = load_or_report(path)
    if pb is None:
        return 1
    players = args.players or list(range(1, pb.team_size + 1))
    try:
        files = write_bundle(args.out, pb, path, team=args.team, players=players,
                             interface=args.interface, port_offset=args.port_offset,
                             navigator=args.navigator)  # fmt: skip
    except OSError as exc:
        print(f"{args.out}: cannot write: {exc.strerror or exc}", file=sys.stderr)
        return 1
    for f in files:
        print(f)
    return 0
