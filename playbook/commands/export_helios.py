"""`playbook export-helios PLAYBOOK.yaml`: samples sub-roles as a HELIOS formation (CSV or JSON).

Choose what to write with ``--formation F`` (the sub-roles its whole-team samples place) or
``--sub-roles A,B,...`` (``samples`` or ``team_samples`` sub-roles, player 1 first). The
numbers are scaled to the 2D simulator's 105 x 68 m pitch with y negated
(``playbook.io.helios_export``); ``playbook import-helios`` reads the file back to the same
numbers. Written to ``-o OUT`` (atomically; the form follows a ``.json`` suffix unless
``--form`` says) or standard output. Exit status: 0 done, 1 the playbook or choice cannot be
used, 2 bad options.
"""

from __future__ import annotations

import argparse
import sys

from playbook.commands import load_or_report, parse_or_exit_code, write_output

SUMMARY = "write samples sub-roles or whole-team samples as a HELIOS formation (CSV or JSON)"


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="playbook export-helios", description=SUMMARY)
    p.add_argument("file", help="playbook YAML file")
    which = p.add_mutually_exclusive_group(required=True)
    which.add_argument("--formation", help="the formation whose whole-team samples to write")
    which.add_argument(
        "--sub-roles", metavar="NAME,...", type=lambda t: [n.strip() for n in t.split(",")],
        help="samples / team_samples sub-roles to write, player 1 first",
    )  # fmt: skip
    p.add_argument(
        "--form", choices=("csv", "json"),
        help="CSV (librcsc 2021) or JSON (helios-base 2022); default: json for a .json "
        "output, else csv",
    )  # fmt: skip
    p.add_argument("-o", "--output", metavar="OUT", help="write here (default: stdout)")
    return p


def main(argv: list[str] | None = None) -> int:
    args = parse_or_exit_code(parser(), argv)
    if isinstance(args, int):
        return args
    from playbook.io.helios_export import helios_formation, team_sub_roles, to_csv, to_json

    pb = load_or_report(args.file)
    if pb is None:
        return 1
    try:
        names = args.sub_roles or team_sub_roles(pb, args.formation)
        formation = helios_formation(pb, names)
    except ValueError as err:
        print(f"{args.file}: {err}", file=sys.stderr)
        return 1
    form = args.form or ("json" if (args.output or "").endswith(".json") else "csv")
    return write_output(args.output, (to_json if form == "json" else to_csv)(formation))
