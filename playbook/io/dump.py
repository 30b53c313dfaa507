"""A Playbook written out as YAML in the documented layout (docs/playbook-format.md), and
round-trip documents written back as they were read.

``dumps_playbook`` is for new files (the web editor's "new", HELIOS import): it writes the
model, never a file's comments. Small values (points, slots, conditions, position and
heading models) go on one line in flow style; lists of samples and waypoints one item a line.
Loading what it writes gives back an equal Playbook.
"""

from __future__ import annotations

import io
from collections.abc import Callable
from typing import Any

from ruamel.yaml.comments import CommentedMap, CommentedSeq
from ruamel.yaml.scalarstring import LiteralScalarString

from playbook.conditions import (
    All,
    Always,
    BallIn,
    BallInRect,
    BallLostFor,
    BallSide,
    Condition,
    FieldPlayers,
    GameStateIs,
    GoalieActive,
    Not,
    SinceKickoffBelow,
)
from playbook.conditions import Any as AnyOf
from playbook.io.build import DEFAULT_ASSIGN, DEFAULT_PATH_SPEED, MAX_TEAM_SIZE
from playbook.io.yamlsafe import round_trip_yaml
from playbook.model import Choice, Formation, Playbook, Role, Slot, Strategy, SubRole
from playbook.positions import (
    BallOffset,
    FaceBall,
    FaceOpponentGoal,
    FixedHeading,
    FixedPoint,
    HeadingModel,
    Mirror,
    Path,
    Point,
    PositionModel,
    Samples,
    TeamSamples,
)

# The relative address a shipped file in strategies/ gives its schema.
SHIPPED_SCHEMA = "../playbook/playbook.schema.json"


def dumps_playbook(playbook: Playbook, *, schema: str | None = None) -> str:
    """The playbook as a fresh YAML text. ``schema``: the address of the JSON Schema to name
    in a ``yaml-language-server`` modeline, so editors validate while typing."""
    return dumps_document(document(playbook, schema=schema))


def dumps_document(doc: Any) -> str:
    """A round-trip document as text, comments and key order as they were."""
    out = io.StringIO()
    round_trip_yaml().dump(doc, out)
    return out.getvalue()


def document(playbook: Playbook, *, schema: str | None = None) -> CommentedMap:
    """The playbook as a round-trip document, ready to edit or to write."""
    pb = playbook
    doc = CommentedMap()
    if schema is not None:
        doc.yaml_set_start_comment(f"yaml-language-server: $schema={schema}")
    doc["format"] = pb.format_version
    doc["name"] = pb.name
    if pb.description:
        doc["description"] = (
            LiteralScalarString(pb.description) if "\n" in pb.description else pb.description
        )
    doc["field"] = pb.field.name
    doc["team_size"] = pb.team_size
    if pb.goalie_number != 1:
        doc["goalie_number"] = pb.goalie_number
    if pb.goalie is not None:
        doc["goalie"] = _slot(pb.goalie, flow_name=False)
    doc["default_strategy"] = pb.default_strategy
    if pb.strategy_by_players:
        doc["strategy_by_players"] = CommentedMap(sorted(pb.strategy_by_players.items()))
    for key, table, entry in (
        ("strategies", pb.strategies, _strategy),
        ("formations", pb.formations, _formation),
        ("roles", pb.roles, _role),
        ("sub_roles", pb.sub_roles, _sub_role),
    ):
        doc[key] = CommentedMap((name, entry(value)) for name, value in table.items())
        # A blank line before each table, for the eye.
        doc.yaml_set_comment_before_after_key(key, before="\n")
    return doc


def _flow(m: dict | list) -> CommentedMap | CommentedSeq:
    out = CommentedMap(m) if isinstance(m, dict) else CommentedSeq(m)
    out.fa.set_flow_style()
    return out


def _block(items: list) -> CommentedSeq:
    out = CommentedSeq(items)
    out.fa.set_block_style()
    return out


def _num(v: float) -> int | float:
    """Whole numbers as integers: [0, 0] reads better than [0.0, 0.0] and loads the same."""
    if isinstance(v, float) and v.is_integer() and abs(v) < 2**53:
        return int(v)
    return v


def _point(p: Point) -> CommentedSeq:
    return _flow([_num(p[0]), _num(p[1])])


def _slot(s: Slot, *, flow_name: bool = True) -> str | CommentedMap:
    if s.sub_role is None:
        return s.role if flow_name else _flow({"role": s.role})
    return _flow({"role": s.role, "sub_role": s.sub_role})


def _slots(slots: tuple[Slot, ...], *, flow: bool) -> CommentedSeq:
    items = [_slot(s) for s in slots]
    return _flow(items) if flow else _block(items)


def _choices(choices: tuple[Choice, ...]) -> CommentedSeq:
    """An ordered choice list: each entry's name under its key, and its condition if any."""
    items = []
    for c in choices:
        m = CommentedMap({c.KEY: c.chosen})
        if not isinstance(c.when, Always):
            m["when"] = when_data(c.when)
        items.append(m)
    return _block(items)


def _strategy(s: Strategy) -> CommentedMap:
    return CommentedMap(formations=_choices(s.formations))


def _formation(f: Formation) -> CommentedMap:
    m = CommentedMap()
    if f.assign != DEFAULT_ASSIGN:
        m["assign"] = f.assign
    if f.hold:
        m["hold"] = _num(f.hold)
    m["roles"] = _slots(f.roles, flow=False)
    if f.roles_by_players:
        m["roles_by_players"] = CommentedMap(
            (n, _slots(slots, flow=True)) for n, slots in sorted(f.roles_by_players.items())
        )
    if f.goalie is not None:
        m["goalie"] = _slot(f.goalie, flow_name=False)
    if f.samples:
        m["samples"] = team_samples_data(f)
    return m


def team_samples_data(f: Formation) -> CommentedSeq:
    """A formation's whole-team samples, one a line: the ball, then every robot's point."""
    return _block(
        [
            _flow(
                {
                    "ball": _point(s.ball),
                    "positions": _flow({n: _point(p) for n, p in s.positions.items()}),
                }
            )
            for s in f.samples
        ]
    )


def _role(r: Role) -> CommentedMap:
    return CommentedMap(sub_roles=_choices(r.sub_roles))


def _sub_role(s: SubRole) -> CommentedMap:
    m = CommentedMap(position=position_data(s.position))
    if not isinstance(s.heading, FaceBall):
        m["heading"] = _flow(heading_data(s.heading))
    if s.flags:
        m["flags"] = _flow(sorted(s.flags))
    return m


def position_data(p: PositionModel) -> CommentedMap:
    if isinstance(p, FixedPoint):
        return _flow({"type": p.kind, "at": _point(p.at)})
    if isinstance(p, BallOffset):
        return _flow(
            {
                "type": p.kind,
                "offset": _point(p.offset),
                "min": _point(p.minimum),
                "max": _point(p.maximum),
            }
        )
    if isinstance(p, TeamSamples):  # a Samples too: its numbers are the formation's
        return _flow({"type": p.kind, "formation": p.formation})
    if isinstance(p, Samples):
        m = CommentedMap(type=p.kind)
        if p.mirror_y:
            m["mirror_y"] = True
        m["samples"] = _block(
            [_flow({"ball": _point(s.ball), "at": _point(s.target)}) for s in p.samples]
        )
        return m
    if isinstance(p, Path):
        m = CommentedMap(type=p.kind)
        if p.speed != DEFAULT_PATH_SPEED:
            m["speed"] = _num(p.speed)
        if not p.closed:
            m["closed"] = False
        m["waypoints"] = _block([_point(w) for w in p.waypoints])
        return m
    if isinstance(p, Mirror):
        return _flow({"type": p.kind, "of": p.of})
    raise TypeError(f"no YAML form for position model {type(p).__name__}")


def heading_data(h: HeadingModel) -> dict:
    if isinstance(h, FixedHeading):
        return {"type": h.kind, "angle": _num(h.angle)}
    if isinstance(h, FaceBall | FaceOpponentGoal):
        return {"type": h.kind}
    raise TypeError(f"no YAML form for heading model {type(h).__name__}")


def when_data(c: Condition) -> CommentedMap:
    """A ``when:`` value: on one line, unless it combines conditions with all / any, whose
    parts then go one a line. An ``all`` of conditions of distinct keys is written as one
    mapping of those keys, which means the same."""
    if isinstance(c, All) and len(c.items) > 1 and len({i.key for i in c.items}) == len(c.items):
        merged: dict = {}
        for item in c.items:
            merged.update(condition_data(item))
        return _flow(merged)
    if isinstance(c, All | AnyOf):
        return CommentedMap({c.key: _block([_flow(condition_data(i)) for i in c.items])})
    return _flow(condition_data(c))


def condition_data(c: Condition) -> dict:
    """A condition as the mapping that loads back to it."""
    try:
        write = _CONDITION_WRITERS[type(c)]
    except KeyError:
        raise TypeError(f"no YAML form for condition {type(c).__name__}") from None
    return {c.key: write(c)}


def _field_players(c: FieldPlayers) -> int | CommentedMap:
    if c.minimum == c.maximum:
        return c.minimum
    m = {}
    if c.minimum != 0:
        m["min"] = c.minimum
    if c.maximum != MAX_TEAM_SIZE or not m:
        m["max"] = c.maximum
    return _flow(m)


def _list_of(items: tuple[Condition, ...]) -> CommentedSeq:
    return _flow([_flow(condition_data(i)) for i in items])


_CONDITION_WRITERS: dict[type, Callable[[Any], Any]] = {
    Always: lambda c: True,
    BallIn: lambda c: (
        c.region if c.margin == 0 else _flow({"region": c.region, "margin": _num(c.margin)})
    ),
    BallInRect: lambda c: _flow(
        {"min": _point((c.x_min, c.y_min)), "max": _point((c.x_max, c.y_max))}
    ),
    BallSide: lambda c: c.side,
    BallLostFor: lambda c: _num(c.seconds),
    SinceKickoffBelow: lambda c: _num(c.seconds),
    GameStateIs: lambda c: c.states[0] if len(c.states) == 1 else _flow(list(c.states)),
    FieldPlayers: _field_players,
    GoalieActive: lambda c: c.active,
    All: lambda c: _list_of(c.items),
    AnyOf: lambda c: _list_of(c.items),
    Not: lambda c: _flow(condition_data(c.item)),
}
