"""`playbook calibrate`: colour calibration of the vision's table in the browser (section 2.2
of the seed): a rendered or saved frame, segmented by adjacent-pixel variation, clicked to
label regions, saved, loaded, undone, and viewed classified or with the vision's overlay.

Serves on 127.0.0.1 and prints the URL; runs until Ctrl-C. Exit status: 0 stopped by Ctrl-C,
1 a file cannot be read, 2 bad options.
"""

from __future__ import annotations

import argparse
import sys

from playbook.argtypes import whole

SUMMARY = "calibrate the vision's colour table in the browser"


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="playbook calibrate", description=SUMMARY)
    p.add_argument("--table", help="colour table to start from (.npz; default: the shipped one)")
    p.add_argument("--frame", help="a saved frame to show first (.npz from the vision data sets)")
    p.add_argument("--seed", type=whole(0, 2**31 - 1, what="a seed"), default=1,
                   help="seed of the rendered frame shown first (default 1)")  # fmt: skip
    p.add_argument("--host", default="127.0.0.1", help="address to serve on (default 127.0.0.1)")
    p.add_argument(
        "--port",
        type=whole(0, 65535, what="a port"),
        default=8090,
        help="port (default 8090; 0: any free one)",
    )
    return p


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    from agent.vision.table import ColorTable
    from web.calibrate.app import CalibrateApp
    from web.calibrate.session import CalibrationSession
    from web.commands.edit import address_problem, serve_until_interrupted

    problem = address_problem(args.host)
    if problem is not None:
        print(f"playbook calibrate: {problem}", file=sys.stderr)
        return 1
    try:
        table = ColorTable.load(args.table) if args.table else None
        session = CalibrationSession(table)
        if args.frame:
            session.load_frame(args.frame)
        else:
            session.render_frame(args.seed)
    except ValueError as err:
        print(f"playbook calibrate: {err}", file=sys.stderr)
        return 1
    return serve_until_interrupted(CalibrateApp(session, host=args.host, port=args.port))
