"""``playbook motion-loop``: run the motion engine against LoLA (a Nao, or ``playbook
lola-emulator``) for a while and report cycles, late answers and odometry."""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
from dataclasses import asdict
from pathlib import Path

from playbook.argtypes import real, reals
from playbook.commands import parse_or_exit_code

SUMMARY = "run the motion engine over LoLA's socket (a Nao or the emulator) and report"


def parser() -> argparse.ArgumentParser:
    from agent.platform.lola_wire import DEFAULT_SOCKET

    p = argparse.ArgumentParser(prog="playbook motion-loop", description=SUMMARY)
    p.add_argument("--socket", default=DEFAULT_SOCKET, metavar="PATH",
                   help=f"LoLA's Unix socket (default {DEFAULT_SOCKET})")  # fmt: skip
    p.add_argument("--emulate", action="store_true",
                   help="start a LoLA emulator in this process on a private socket")  # fmt: skip
    p.add_argument("--seconds", type=real(0.0, what="--seconds", lo_open=True), default=10.0)
    what = p.add_mutually_exclusive_group()
    what.add_argument("--walk", type=reals(3, what="--walk"), metavar="VX,VY,W",
                      help="walk at VX, VY m/s and W rad/s (robot frame)")  # fmt: skip
    what.add_argument("--walk-to", type=reals(3, what="--walk-to"), metavar="X,Y,H",
                      help="walk to X, Y m and heading H rad from where it starts")  # fmt: skip
    what.add_argument("--sit", action="store_true")
    what.add_argument("--kick", choices=("left", "right"))
    p.add_argument("--head", type=reals(2, what="--head"), metavar="YAW,PITCH",
                   help="hold the head at these angles (rad)")  # fmt: skip
    p.add_argument("--json", action="store_true", help="print the report as JSON")
    return p


def _request(args):
    from agent.platform.base import MotionKind, MotionRequest

    if args.walk:
        return MotionRequest(MotionKind.WALK, velocity=args.walk)
    if args.sit:
        return MotionRequest(MotionKind.SIT)
    if args.kick:
        return MotionRequest(MotionKind.KICK, foot=args.kick)
    return MotionRequest(MotionKind.STAND)


def main(argv: list[str] | None = None) -> int:
    args = parse_or_exit_code(parser(), argv)
    if isinstance(args, int):
        return args
    from agent.motion.footsteps import relative
    from agent.motion.loop import run_motion_loop
    from agent.platform.base import HeadRequest, MotionKind, MotionRequest
    from agent.platform.lola import LolaPlatform
    from agent.platform.lola_emulator import LolaEmulator
    from agent.platform.lola_wire import LolaError

    head = HeadRequest(*args.head) if args.head else None
    request = _request(args)
    with tempfile.TemporaryDirectory() as private:
        path = str(Path(private) / "robocup") if args.emulate else args.socket
        emulator = LolaEmulator(path).start() if args.emulate else None
        try:
            body = LolaPlatform(path)
        except LolaError as exc:
            print(f"playbook motion-loop: {exc}", file=sys.stderr)
            return 1
        with body:
            if args.walk_to:
                goal = args.walk_to  # in the frame the robot starts in

                def decide(frame):
                    there = relative(body.engine.odometry, goal)
                    return MotionRequest(MotionKind.WALK_TO, target=there), head
            else:

                def decide(frame):
                    return request, head

            report = run_motion_loop(body, decide, seconds=args.seconds)
        if emulator is not None:
            emulator.stop()
    if args.json:
        print(json.dumps(asdict(report), indent=2))
    else:
        print(report.summary())
    return 1 if report.error else 0
