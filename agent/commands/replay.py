"""``playbook replay LOG [--playbook EXPORTED.py]``: run an agent's logged frames through a
fresh Brain offline and report every frame whose decisions differ from the log's.

Exit status: 0 when every frame decides as logged, 3 when some differ, 1 when the log (or
the playbook module) cannot be used, 2 for a usage error.
"""

from __future__ import annotations

import argparse
import sys

from playbook.commands import parse_or_exit_code

SUMMARY = "replay an agent's per-frame log offline and report frames that decide differently"


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="playbook replay", description=SUMMARY)
    p.add_argument("log", metavar="LOG", help="a log written by 'playbook agent --log'")
    p.add_argument("--playbook", metavar="EXPORTED.py",
                   help="the module the agent played (default: the path the log names)")  # fmt: skip
    return p


def main(argv: list[str] | None = None) -> int:
    args = parse_or_exit_code(parser(), argv)
    if isinstance(args, int):
        return args
    from agent.log import LogError, replay
    from agent.playbook_module import ExportError

    try:
        result = replay(args.log, args.playbook)
    except (LogError, ExportError, OSError) as exc:
        print(f"playbook replay: {exc}", file=sys.stderr)
        return 1
    if not result.differing:
        print(f"{args.log}: {result.frames} frames, all decide as logged")
        return 0
    shown = ", ".join(map(str, result.differing[:20]))
    more = "" if len(result.differing) <= 20 else f" (+{len(result.differing) - 20} more)"
    print(f"{args.log}: {len(result.differing)} of {result.frames} frames differ: {shown}{more}")
    print(f"first: {result.first_difference}")
    return 3
