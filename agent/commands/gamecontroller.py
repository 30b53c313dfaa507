"""``playbook gamecontroller``: the project's GameController, driven from the terminal.

Type one command per line: ``start`` (a half begins in INITIAL), ``ready``, ``set``, ``play``,
``penalise N [TEAM [KIND [SECONDS]]]``, ``unpenalise N [TEAM]``, ``goal [TEAM]``, ``finish``, ``status``,
``quit`` (end of input quits too). It sends version 15 packets at 2 Hz of wall time and
listens on both team ports, counting each team's messages against its budget (counted in
READY, SET and PLAYING) and reporting what is left in every packet.

``--driven`` is for a simulated match: the clock is the match's. Each input line is then
``time T [HEARD]`` (advance to T s of simulated time, after counting until HEARD team packets
have been heard in all; a packet is sent whenever a 0.5 s step of simulated time is due) or a
command as above, or ``sync STATE KICKING S0 S1 SECS`` (the game as the simulated referee
decided it); each gets one answer line on stdout, ``ok SENT BUDGET1 BUDGET2 ...`` or
``error MESSAGE``.
"""

from __future__ import annotations

import argparse
import queue
import sys
import threading
import time

from playbook.argtypes import host_port, real, whole

SUMMARY = "the project's GameController: v15 packets at 2 Hz, terminal commands, budgets"


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="playbook gamecontroller", description=SUMMARY,
                                epilog=__doc__.split("\n\n", 1)[1],
                                formatter_class=argparse.RawDescriptionHelpFormatter)  # fmt: skip
    p.add_argument("--teams", default="1,2", help="the two team numbers, kick-off team first (1,2)")
    p.add_argument("--players", type=whole(1, 20, what="players per team"), default=5)
    p.add_argument("--half-seconds", type=whole(1, 3600, what="seconds"), default=600)
    p.add_argument("--penalty-seconds", type=whole(0, 255, what="seconds"), default=45)
    p.add_argument("--budget", type=whole(0, 65535, what="messages"), default=1200)
    p.add_argument("--interface", default="127.0.0.1", help="address the team ports bind")
    p.add_argument("--port-offset", type=whole(0, 50000, what="offset"), default=0)
    p.add_argument("--dest", type=host_port, action="append", metavar="HOST:PORT",
                   help="send packets here (repeatable); default: broadcast on 3838+offset")  # fmt: skip
    p.add_argument("--team-port", type=whole(0, 65535, what="port"), action="append",
                   metavar="PORT", help="listen here instead of 10000+team+offset, one per "
                   "team in --teams order (0: any free port, printed at start)")  # fmt: skip
    p.add_argument("--return-port", type=whole(0, 65535, what="port"), default=None,
                   metavar="PORT", help="listen for robots' return packets here instead of "
                   "3939+offset (0: any free port)")  # fmt: skip
    p.add_argument("--driven", action="store_true", help="simulated time, from stdin")
    p.add_argument("--seconds", type=real(0.0, what="seconds", lo_open=True),
                   help="stop after this much wall time")  # fmt: skip
    p.add_argument("--wait-s", type=real(0.0, what="seconds"), default=10.0,
                   help="--driven: how long to wait for the team packets a step names")  # fmt: skip
    return p


def _teams(text: str) -> tuple[int, int]:
    try:
        a, b = (int(x) for x in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"--teams: expected two numbers like 1,2, got {text!r}"
        ) from None
    for t in (a, b):
        if not 0 <= t <= 255:
            raise argparse.ArgumentTypeError(f"--teams: a team number is 0..255, got {t}")
    return a, b


def main(argv: list[str] | None = None) -> int:
    p = parser()
    try:
        args = p.parse_args(argv)
        teams = _teams(args.teams)
        if args.team_port is not None and len(args.team_port) != 2:
            raise argparse.ArgumentTypeError("--team-port: give it once per team, twice")
    except SystemExit as exc:
        return exc.code if isinstance(exc.code, int) else 2
    except (argparse.ArgumentTypeError, ValueError) as exc:
        print(f"playbook gamecontroller: {exc}", file=sys.stderr)
        return 2
    from agent.gamecontroller.core import GameControllerCore, GCConfig
    from agent.gamecontroller.server import GameControllerServer

    try:
        core = GameControllerCore(GCConfig(
            teams=teams, players_per_team=args.players, half_seconds=args.half_seconds,
            penalty_seconds=args.penalty_seconds, budget=args.budget,
            penalties_expire=not args.driven,  # driven: the simulated referee lets them back
        ))  # fmt: skip
        ports = dict(zip(teams, args.team_port, strict=True)) if args.team_port else None
        server = GameControllerServer(
            core, interface=args.interface, port_offset=args.port_offset,
            destinations=args.dest, team_ports=ports, return_port=args.return_port,
        )  # fmt: skip
    except (ValueError, OSError) as exc:
        print(f"playbook gamecontroller: {exc}", file=sys.stderr)
        return 1
    with server:
        listening = " ".join(f"{t}:{port}" for t, port in server.team_ports.items())
        print(f"listening {listening}", flush=True)
        if args.driven:
            return _driven(server, args.wait_s)
        return _wall(server, args.seconds)


def _answer(server, ok: bool, text: str = "") -> None:
    if ok:
        budgets = " ".join(str(b) for b in server.core.budget)
        print(f"ok {server.sent} {budgets}", flush=True)
    else:
        print(f"error {text}", flush=True)


def _driven(server, wait_s: float) -> int:
    """One answer per input line; packets on simulated time."""
    from agent.comm.gamecontroller import State
    from agent.gamecontroller.core import CommandError

    core = server.core
    next_send = 0.0
    for line in sys.stdin:
        words = line.split()
        if not words:
            continue
        if words[0] == "quit":
            break
        if words[0] == "sync":
            try:
                state, kicking, s0, s1, secs = words[1:6]
                core.sync(State[state], int(kicking), (int(s0), int(s1)), float(secs))
            except (ValueError, KeyError) as exc:
                _answer(server, False, f"expected 'sync STATE KICKING S0 S1 SECS': {exc}")
                continue
            _answer(server, True)
            continue
        if words[0] != "time":
            try:
                core.command(line)
            except CommandError as exc:
                _answer(server, False, str(exc))
                continue
            _answer(server, True)
            continue
        try:
            now = float(words[1])
            heard = int(words[2]) if len(words) > 2 else None
        except (IndexError, ValueError):
            _answer(server, False, f"expected 'time T [HEARD]', got {line.strip()!r}")
            continue
        if heard is not None:
            server.wait_heard(heard, wait_s)
        core.advance(now)
        while next_send <= now + 1e-9:
            server.send_packet()
            next_send += 0.5
        _answer(server, True)
    return 0


def _wall(server, seconds: float | None) -> int:
    """Packets at 2 Hz of wall time; commands from a reader thread."""
    from agent.gamecontroller.core import CommandError
    from agent.gamecontroller.server import SEND_PERIOD_S

    lines: queue.Queue[str | None] = queue.Queue()

    def read() -> None:
        for line in sys.stdin:
            lines.put(line)
        lines.put(None)

    threading.Thread(target=read, daemon=True).start()
    core = server.core
    start = time.monotonic()
    next_send = start
    while seconds is None or time.monotonic() - start < seconds:
        now = time.monotonic()
        core.advance(now - start)
        if now >= next_send:
            server.send_packet()
            next_send += SEND_PERIOD_S
        server.poll(min(0.05, max(0.0, next_send - time.monotonic())))
        try:
            line = lines.get_nowait()
        except queue.Empty:
            continue
        if line is None or line.strip() == "quit":
            break
        if line.strip() == "status":
            print(_status(core, server.robots_heard), flush=True)
            continue
        if not line.strip():
            continue
        try:
            print(core.command(line), flush=True)
        except CommandError as exc:
            print(f"error: {exc}", flush=True)
    return 0


def _status(core, heard) -> str:
    t = core.config.teams
    pens = ", ".join(f"{t[i]}/{n} {left:.0f}s" for (i, n), (_, until) in sorted(core.penalties.items())
                     for left in [until - core.now])  # fmt: skip
    return (
        f"{core.state.name} {'first' if core.first_half else 'second'} half, "
        f"{core.secs_remaining:.0f} s left, score {core.score[0]}:{core.score[1]}, "
        f"kick-off {t[core.kicking]}, budget {core.budget[0]}/{core.budget[1]}, "
        f"penalised: {pens or 'none'}, robots heard: "
        f"{', '.join(f'{t}/{n}' for t, n in sorted(heard)) or 'none'}"
    )
