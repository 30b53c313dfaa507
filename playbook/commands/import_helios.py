"""`playbook import-helios FILE.conf`: HELIOS / fedit2 formation players as `samples` sub-roles.

The formation file is read by ``playbook.io.helios`` (which documents the formats and frames); the
chosen players become one sub-role each, scaled from the 105 x 68 m 2D pitch to the chosen SPL
field. The output is YAML in the playbook format:

- by default a fragment, a ``sub_roles:`` mapping to paste into a playbook;
- with ``--into PLAYBOOK.yaml`` that playbook with the sub-roles added to its ``sub_roles``
  (comments and layout of the rest kept; a name it already has is an error);
- with ``--full`` a small playbook of its own (one formation whose slots are the imported
  sub-roles, no goalie) that ``playbook show`` can answer at once.

With ``--team`` the players are kept together as HELIOS keeps them: whole-team samples of one
formation (``--formation-name``, default Helios), each sub-role ``{type: team_samples}``; the
fragment then holds that formation and one role per sub-role too, and ``--into`` adds all three.

It is written to ``-o OUT.yaml`` or standard output. Exit status: 0 done, 1 the input cannot be
used (the problems are printed as ``file:line:col: message``), 2 bad options.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from playbook.commands import parse_or_exit_code, write_output
from playbook.model import is_name

SUMMARY = (
    "turn a HELIOS/fedit2 formation (CSV, JSON, v2/v3 or Static) into samples sub-roles "
    "or whole-team samples"
)


def _players(text: str) -> list[int]:
    try:
        out = [int(p) for p in text.split(",")]
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"expected player numbers like 2,3,4, got {text!r}"
        ) from None
    return out


def _names(text: str) -> list[str]:
    return [n.strip() for n in text.split(",")]


def parser() -> argparse.ArgumentParser:
    from playbook.field import FIELDS

    p = argparse.ArgumentParser(
        prog="playbook import-helios",
        description=SUMMARY + ". HELIOS y points down (to a player's right); it is negated "
        "into the field frame (+y left), then scaled by length/105 and width/68 and clipped.",
    )
    p.add_argument("file", help="HELIOS formation file (CSV, JSON, v2/v3 blocks or Static)")
    p.add_argument("--field", choices=sorted(FIELDS), default="spl", help="field to scale to")
    p.add_argument(
        "--players", type=_players, required=True, metavar="N,N,...",
        help="player numbers of the formation to import (1 is HELIOS's goalie)",
    )  # fmt: skip
    names = p.add_mutually_exclusive_group()
    names.add_argument(
        "--names", type=_names, metavar="NAME,...",
        help="sub-role names, one per player (default HELIOS_P<n>)",
    )  # fmt: skip
    names.add_argument(
        "--role-names", action="store_true",
        help="name the sub-roles by the file's role names (what export-helios writes)",
    )  # fmt: skip
    p.add_argument(
        "--team", action="store_true",
        help="keep the players together as one formation's whole-team samples",
    )  # fmt: skip
    p.add_argument(
        "--formation-name", default="Helios", metavar="NAME",
        help="the formation of --team (and of --full); default Helios",
    )  # fmt: skip
    where = p.add_mutually_exclusive_group()
    where.add_argument("--into", metavar="PLAYBOOK.yaml", help="add the sub-roles to this playbook")
    where.add_argument("--full", action="store_true", help="write a whole playbook")
    p.add_argument("-o", "--output", metavar="OUT.yaml", help="write here (default: stdout)")
    return p


def full_playbook(subs: dict, field, source: str, samples=(), formation: str = "Helios"):
    """A small playbook of the imported sub-roles: one formation whose slots are those
    sub-roles in the order chosen (filled by least distance), each its own role, no goalie;
    ``samples``: the formation's whole-team samples (``--team``)."""
    from playbook.model import (
        Formation,
        FormationChoice,
        Playbook,
        Role,
        Slot,
        Strategy,
        SubRoleChoice,
    )

    names = list(subs)
    return Playbook(
        name=f"HELIOS formation {Path(source).name}",
        field=field,
        team_size=len(names),
        strategies={"sHelios": Strategy("sHelios", (FormationChoice(formation),))},
        formations={
            formation: Formation(
                formation, tuple(Slot(n) for n in names), "min_distance", samples=samples
            )
        },
        roles={n: Role(n, (SubRoleChoice(n),)) for n in names},
        sub_roles=subs,
        default_strategy="sHelios",
        description=f"Imported by playbook import-helios from {source}.",
    )


def _err(msg: str) -> int:
    print(msg, file=sys.stderr)
    return 1


def _problems(err) -> int:
    for problem in err.problems:
        print(problem, file=sys.stderr)
    return 1


def _into(args, subs: dict, tables) -> str | int:
    """The --into playbook with the imported tables added; an exit status when it cannot be."""
    from playbook.io import PlaybookError, dumps_document, load_document

    try:
        doc, pb = load_document(args.into)
    except PlaybookError as err:
        return _problems(err)
    except OSError as err:
        return _err(f"{args.into}: cannot read: {err.strerror or err}")
    if pb.field.name != args.field:
        return _err(
            f"{args.into}: the playbook is for field {pb.field.name!r}, not --field {args.field}"
        )
    for key, entries in tables.items():
        clash = [n for n in entries if n in doc[key]]
        if clash:
            return _err(f"{args.into}: {key} already has {', '.join(clash)}; choose other names")
    for key, entries in tables.items():
        for n, data in entries.items():
            doc[key][n] = data
    return dumps_document(doc)


def _imported(args, formation, field) -> tuple[dict, object, dict]:
    """(sub-roles, the --full playbook, the tables to add or print: key -> name -> data)."""
    from playbook.io.dump import document
    from playbook.io.helios import to_sub_roles, to_team

    samples = ()
    if args.team:
        subs, samples = to_team(formation, field, args.players, args.names, args.formation_name)
    else:
        subs = to_sub_roles(formation, field, args.players, args.names)
    full = full_playbook(subs, field, args.file, samples, args.formation_name)
    keys = ("formations", "roles", "sub_roles") if args.team else ("sub_roles",)
    doc = document(full)
    return subs, full, {k: doc[k] for k in keys}


def main(argv: list[str] | None = None) -> int:
    args = parse_or_exit_code(parser(), argv)
    if isinstance(args, int):
        return args
    from ruamel.yaml.comments import CommentedMap

    from playbook.field import FIELDS
    from playbook.io import PlaybookError, dumps_document, dumps_playbook, loads
    from playbook.io.helios import check_selection, parse

    try:
        formation = parse(Path(args.file))
    except PlaybookError as err:
        return _problems(err)
    except OSError as err:
        return _err(f"{args.file}: cannot read: {err.strerror or err}")
    if args.role_names:
        if not formation.role_names:
            return _err(f"{args.file}: the formation names no roles; give --names")
        known = range(1, len(formation.role_names) + 1)
        args.names = [formation.role_names[p - 1] if p in known else f"#{p}" for p in args.players]
    problems = check_selection(formation, args.players, args.names)
    if args.team and not is_name(args.formation_name):
        problems.append(f"--formation-name {args.formation_name!r} is not a name")
    if problems:
        for p in problems:
            print(f"{args.file}: {p}", file=sys.stderr)
        return 1
    field = FIELDS[args.field]
    subs, full, tables = _imported(args, formation, field)
    distinct = len(next(iter(subs.values())).position.samples)
    header = (
        f"# Imported by `playbook import-helios` from {args.file}: players "
        f"{','.join(map(str, args.players))} of a {formation.method} formation, "
        f"{len(formation.samples)} samples ({distinct} distinct after scaling),\n"
        f"# scaled from the 105 x 68 m 2D pitch to the {args.field} field "
        f"(HELIOS y points down, so y is negated).\n"
    )
    if args.into:
        out = _into(args, subs, tables)
        if isinstance(out, int):
            return out
    elif args.full:
        out = header + dumps_playbook(full)
    else:
        out = header + dumps_document(CommentedMap(tables))
    if args.into or args.full:
        # What is written must load; a failure here is a bug, reported rather than written.
        try:
            loads(out, args.output or "<output>")
        except PlaybookError as err:
            return _problems(err)
    return write_output(args.output, out)  # an overwritten file is kept as OUT.bak
