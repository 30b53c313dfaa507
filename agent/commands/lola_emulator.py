"""``playbook lola-emulator [--socket PATH]``: a LoLA emulator (the Nao V6's hardware socket,
fed by the kinematic model) for running the motion loop without a robot."""

from __future__ import annotations

import argparse
import sys

from playbook.argtypes import real
from playbook.commands import parse_or_exit_code

SUMMARY = "serve a LoLA emulator on a Unix socket (run the motion loop without a Nao)"


def parser() -> argparse.ArgumentParser:
    from agent.platform.lola_wire import DEFAULT_SOCKET

    p = argparse.ArgumentParser(prog="playbook lola-emulator", description=SUMMARY)
    p.add_argument("--socket", default=DEFAULT_SOCKET, metavar="PATH",
                   help=f"Unix socket path (default {DEFAULT_SOCKET})")  # fmt: skip
    p.add_argument("--seconds", type=real(0.0, what="--seconds", lo_open=True),
                   help="stop after this many seconds (default: until Ctrl-C)")  # fmt: skip
    p.add_argument("--once", action="store_true", help="stop when the first client leaves")
    p.add_argument("--stall", type=real(0.0, what="--stall", lo_open=True), default=1.0,
                   metavar="S", help="drop a client silent for S seconds (default 1)")  # fmt: skip
    return p


def main(argv: list[str] | None = None) -> int:
    args = parse_or_exit_code(parser(), argv)
    if isinstance(args, int):
        return args
    from agent.platform.lola_emulator import LolaEmulator
    from agent.platform.lola_wire import LolaError

    emulator = LolaEmulator(args.socket, stall_s=args.stall)
    print(f"LoLA emulator on {args.socket} (Ctrl-C stops)", file=sys.stderr, flush=True)
    try:
        stats = emulator.serve(seconds=args.seconds, once=args.once)
    except LolaError as exc:
        print(f"playbook lola-emulator: {exc}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        stats = emulator.stats
    print(
        f"{stats.clients} clients, {stats.cycles} sensor maps sent, {stats.answers} answers, "
        f"{stats.missed} cycles without an answer"
    )
    for line in stats.errors:
        print(f"client dropped: {line}")
    return 0
