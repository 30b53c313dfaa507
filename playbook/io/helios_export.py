"""A playbook's samples written as a HELIOS formation (CSV or JSON form), so a formation goes
both ways between this project and fedit2 / helios-base.

The players are the chosen sub-roles in order (player 1 first), named by their sub-role.
HELIOS formations hold 11 players (librcsc reads exactly 11), so players after ours are
spares, ``Spare<n>``, standing still on the 2D pitch's own goal line; every player is written
as a midfielder (``MF``) without a symmetry partner, as the import does not carry HELIOS's role
types over. A HELIOS sample holds every player, so the samples are the union of the chosen sub-roles' ball
positions (in order of first appearance), and each player stands where its sub-role's
position puts it for that ball: for a formation's whole-team samples that is the samples
themselves; for ``samples`` sub-roles drawn at other balls it is their blend there.

Frames are those of ``playbook.io.helios``, inverted: metres on the field to the 105 x 68 m
pitch, y negated (HELIOS y points to a player's right). Numbers are written to 0.1 mm of the
pitch, which ``playbook import-helios`` rounds back to the millimetres the editor draws in, so
importing what is exported gives back the same numbers.
"""

from __future__ import annotations

import json
from collections.abc import Sequence

from playbook.field import FieldGeometry
from playbook.io.helios import (
    DEFAULT_PLAYERS,
    PITCH_LENGTH,
    PITCH_WIDTH,
    HeliosFormation,
    HeliosSample,
    repeated,
)
from playbook.model import Playbook
from playbook.positions import Point, Samples

METHOD = "DelaunayTriangulation"
PLAYERS = DEFAULT_PLAYERS  # in every formation librcsc reads
ROLE_TYPE = "MF"
DECIMALS = 4  # of a pitch metre: 0.1 mm


def from_field(point: Point, field: FieldGeometry) -> Point:
    """A field point on the 2D pitch: scaled by 105 / length and 68 / width, y negated.

    >>> from playbook.field import SPL
    >>> from_field((4.5, 0.0), SPL), from_field((0.0, -3.0), SPL)
    ((52.5, 0.0), (0.0, 34.0))
    """
    x = point[0] * PITCH_LENGTH / field.length
    y = -point[1] * PITCH_WIDTH / field.width
    return (round(x, DECIMALS) + 0.0, round(y, DECIMALS) + 0.0)


def check_sub_roles(pb: Playbook, names: Sequence[str]) -> list[str]:
    """What stops ``names`` being exported, as messages (empty: fine)."""
    problems = []
    if not names:
        problems.append("choose at least one sub-role")
    for n in names:
        sub = pb.sub_roles.get(n)
        if sub is None:
            problems.append(f"no sub-role {n!r}")
        elif not isinstance(sub.position, Samples):
            problems.append(
                f"sub-role {n} is a {sub.position.kind}: HELIOS formations hold samples "
                "(samples or team_samples sub-roles)"
            )
    if dup := repeated(names):
        problems.append(f"sub-roles chosen twice: {', '.join(dup)}")
    if len(names) > PLAYERS:
        problems.append(f"{len(names)} sub-roles: a HELIOS formation holds {PLAYERS} players")
    return problems


def spare(player: int) -> Point:
    """Where spare player ``player`` (after ours) stands: on the own goal line, 5 m apart."""
    return (-50.0, 5.0 * (player - 6))


def team_sub_roles(pb: Playbook, formation: str) -> list[str]:
    """The sub-roles a formation's whole-team samples place, in the file's order; ValueError
    when it has none."""
    f = pb.formations.get(formation)
    if f is None:
        raise ValueError(f"no formation {formation!r}")
    if not f.samples:
        raise ValueError(f"formation {formation} has no whole-team samples")
    return list(f.samples[0].positions)


def helios_formation(pb: Playbook, names: Sequence[str]) -> HeliosFormation:
    """The chosen sub-roles as a HELIOS formation; ValueError when one cannot be exported."""
    problems = check_sub_roles(pb, names)
    if problems:
        raise ValueError("; ".join(problems))
    models = [pb.sub_roles[n].position for n in names]
    balls: dict[Point, None] = {}
    for m in models:
        for s in m.samples:  # type: ignore[attr-defined]
            balls.setdefault(s.ball)
    spares = tuple(spare(p) for p in range(len(names) + 1, PLAYERS + 1))
    samples = tuple(
        HeliosSample(
            from_field(ball, pb.field),
            tuple(from_field(m.position(ball, None), pb.field) for m in models)  # type: ignore[arg-type]
            + spares,
        )
        for ball in balls
    )
    labels = (*names, *(f"Spare{p}" for p in range(len(names) + 1, PLAYERS + 1)))
    return HeliosFormation(METHOD, "export", labels, samples, pb.name)


def _num(v: float) -> int | float:
    """Whole numbers without a fraction, as fedit2 writes them."""
    return int(v) if v.is_integer() else v


def _n(v: float) -> str:
    return repr(_num(v))


def to_csv(formation: HeliosFormation) -> str:
    """The CSV form (librcsc 2021 and later)."""
    n = formation.players
    lines = [
        f"Method,{formation.method}",
        "RoleNumber," + ",".join(str(i + 1) for i in range(n)),
        "RoleName," + ",".join(formation.role_names),
        "RoleType," + ",".join([ROLE_TYPE] * n),
        "SymmetryNumber," + ",".join(["0"] * n),  # 0: no partner
        "Marker," + ",".join(["0"] * n),
        "SetplayMarker," + ",".join(["0"] * n),
        "SampleData",
        f"Size,{len(formation.samples)}",
        "idx,ballX,ballY," + ",".join(f"{i + 1}X,{i + 1}Y" for i in range(n)),
    ]
    for i, s in enumerate(formation.samples):
        values = [*s.ball, *(c for p in s.players for c in p)]
        lines.append(f"{i}," + ",".join(_n(v) for v in values))
    lines.append("End")
    return "\n".join(lines) + "\n"


def to_json(formation: HeliosFormation) -> str:
    """The JSON form (helios-base since 2022): one sample a line."""
    roles = [
        {"number": i + 1, "name": name, "type": ROLE_TYPE, "side": "C", "pair": 0}
        for i, name in enumerate(formation.role_names)
    ]

    def xy(p: Point) -> dict[str, int | float]:
        return {"x": _num(p[0]), "y": _num(p[1])}

    rows = []
    for i, s in enumerate(formation.samples):
        row: dict[str, object] = {"index": i, "ball": xy(s.ball)}
        row.update({str(k + 1): xy(p) for k, p in enumerate(s.players)})
        rows.append("    " + json.dumps(row))
    head = json.dumps(formation.method)
    role_lines = ",\n".join("    " + json.dumps(r) for r in roles)
    return (
        f'{{\n  "method": {head},\n  "role": [\n{role_lines}\n  ],\n'
        f'  "data": [\n' + ",\n".join(rows) + "\n  ]\n}\n"
    )
