"""The one ``playbook`` command. Subcommands are gathered from the ``playbook.commands`` entry
point group, which every package of the distribution extends in ``pyproject.toml``; a
subcommand's module is imported only when it is run (or when ``--help`` lists summaries), so
this base layer never imports an upper one at import time."""

from __future__ import annotations

import sys
from importlib import import_module
from importlib.metadata import entry_points

GROUP = "playbook.commands"


def commands() -> dict[str, str]:
    """Subcommand name -> module path, sorted by name."""
    return {ep.name: ep.value for ep in sorted(entry_points(group=GROUP), key=lambda e: e.name)}


def _usage(cmds: dict[str, str]) -> str:
    lines = ["usage: playbook COMMAND [ARGS...]", "", "commands:"]
    width = max((len(n) for n in cmds), default=0)
    for name, target in cmds.items():
        try:
            summary = getattr(import_module(target), "SUMMARY", "")
        except Exception as exc:  # a broken plug-in must not hide the others
            summary = f"(unavailable: {exc})"
        lines.append(f"  {name.ljust(width)}  {summary}")
    lines.append("")
    lines.append("Run 'playbook COMMAND --help' for a command's options.")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    cmds = commands()
    if not argv or argv[0] in ("-h", "--help", "help"):
        print(_usage(cmds))
        return 0 if argv else 2
    name, rest = argv[0], argv[1:]
    if name not in cmds:
        import difflib

        close = difflib.get_close_matches(name, list(cmds), n=1)
        hint = f" (did you mean '{close[0]}'?)" if close else ""
        print(f"playbook: unknown command '{name}'{hint}", file=sys.stderr)
        print(f"known commands: {', '.join(cmds)}", file=sys.stderr)
        return 2
    return int(import_module(cmds[name]).main(rest) or 0)


def run() -> None:
    """Console-script entry: exit with main's status; Ctrl-C exits quietly with 130."""
    try:
        sys.exit(main())
    except KeyboardInterrupt:
        sys.exit(130)
    except BrokenPipeError:
        # `playbook ... | head` closed the pipe: not an error worth a traceback.
        import os

        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        sys.exit(1)
