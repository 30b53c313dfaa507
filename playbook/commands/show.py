"""`playbook show FILE --ball X,Y`: what the playbook answers for one situation."""

from __future__ import annotations

import argparse
import json
import math
import sys

from playbook.argtypes import real, whole
from playbook.commands import load_or_report
from playbook.situation import GAME_STATES

SUMMARY = "print the roles and target poses a playbook gives for a ball position"


def _pair(text: str) -> tuple[float, float]:
    parts = text.split(",")
    if len(parts) != 2:
        raise argparse.ArgumentTypeError(f"expected X,Y in metres, got {text!r}")
    try:
        x, y = float(parts[0]), float(parts[1])
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected X,Y in metres, got {text!r}") from None
    if not (math.isfinite(x) and math.isfinite(y)):
        raise argparse.ArgumentTypeError(f"expected finite X,Y, got {text!r}")
    return (x, y)


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="playbook show", description=SUMMARY)
    p.add_argument("file", help="playbook YAML file")
    p.add_argument("--ball", type=_pair, required=True, metavar="X,Y", help="ball position (m)")
    p.add_argument("--strategy", help="force this strategy")
    p.add_argument("--formation", help="force this formation")
    p.add_argument(
        "--players", type=whole(1, what="field players"), help="active field players (default: all)"
    )
    p.add_argument("--state", choices=GAME_STATES, default="PLAYING", help="game state")
    p.add_argument("--no-goalie", action="store_true", help="the goalie is not on the field")
    p.add_argument(
        "--since-kickoff",
        type=real(0.0, what="seconds", finite=False),
        default=math.inf,
        metavar="S",
    )
    p.add_argument(
        "--ball-lost-for", type=real(0.0, what="seconds", finite=False), default=0.0, metavar="S"
    )
    p.add_argument("--game-time", type=real(0.0, what="seconds"), default=0.0, metavar="S")
    p.add_argument("--json", action="store_true", help="print the targets as a JSON list")
    return p


def _join_negative_ball(argv: list[str]) -> list[str]:
    """argparse reads `--ball -2.8,0.1` as two options; a ball in the own half is common."""
    out: list[str] = []
    i = 0
    while i < len(argv):
        if argv[i] == "--ball" and i + 1 < len(argv) and argv[i + 1].startswith("-"):
            out.append(f"--ball={argv[i + 1]}")
            i += 2
            continue
        out.append(argv[i])
        i += 1
    return out


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    args = parser().parse_args(_join_negative_ball(argv))
    from playbook.evaluate import evaluate
    from playbook.situation import Situation

    pb = load_or_report(args.file)
    if pb is None:
        return 1
    for kind, name, table in (
        ("strategy", args.strategy, pb.strategies),
        ("formation", args.formation, pb.formations),
    ):
        if name is not None and name not in table:
            print(
                f"{args.file}: unknown {kind} {name!r}; known: {', '.join(table)}",
                file=sys.stderr,
            )
            return 1
    if args.players is not None and args.players > pb.max_field_players:
        print(
            f"{args.file}: --players {args.players}: the team has "
            f"{pb.max_field_players} field players",
            file=sys.stderr,
        )
        return 1
    situation = Situation(
        args.ball[0],
        args.ball[1],
        game_state=args.state,
        field_players=args.players or 0,
        goalie_active=not args.no_goalie,
        since_kickoff=args.since_kickoff,
        ball_lost_for=args.ball_lost_for,
        game_time=args.game_time,
    )
    plan = evaluate(pb, situation, strategy=args.strategy, formation=args.formation)
    if args.json:
        print(json.dumps(plan.as_dicts(), indent=2))
        return 0
    print(f"strategy {plan.strategy}, formation {plan.formation}")
    print(f"{'role':<12} {'sub-role':<22} {'x (m)':>8} {'y (m)':>8} {'heading':>8}")
    for t in plan.targets:
        print(f"{t.role:<12} {t.sub_role:<22} {t.x:8.3f} {t.y:8.3f} {t.heading:8.3f}")
    return 0
