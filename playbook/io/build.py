"""A located tree (``playbook.io.yamlsafe``) to a ``Playbook``, checking everything the format
promises (docs/playbook-format.md) and collecting every problem of the file before giving up,
each at the node it is about: the value for a bad value, the key for an unknown key, the
mapping for a missing key.

The key tables below are the one statement of which keys each mapping of the format has;
``playbook.schema`` generates the JSON Schema from them, so the two cannot drift apart.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import replace
from typing import Any, TypeVar

from playbook.conditions import (
    ALWAYS,
    CONDITION_TYPES,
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
from playbook.field import FIELDS, REGION_NAMES, FieldGeometry
from playbook.io.checker import Checker, describe, join, unknown
from playbook.io.errors import PlaybookError
from playbook.io.yamlsafe import Map, Node, Parsed, Scalar, Seq, located
from playbook.model import (
    ASSIGNMENTS,
    FORMAT_VERSION,
    Formation,
    FormationChoice,
    Playbook,
    Role,
    Slot,
    Strategy,
    SubRole,
    SubRoleChoice,
    TeamSample,
    is_name,
)
from playbook.positions import (
    FLAGS,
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
    Sample,
    Samples,
    TeamSamples,
)
from playbook.situation import GAME_STATES

# Names become Python identifiers in the exported module.

MAX_TEAM_SIZE = 11
MAX_PLAYER_NUMBER = 20  # the GameController has 20 player slots per team
DEFAULT_ASSIGN = "min_distance"
DEFAULT_PATH_SPEED = 0.2
SIDES = ("left", "right")

# Keys of each mapping: key -> required.
PLAYBOOK_KEYS: dict[str, bool] = {
    "format": True,
    "name": True,
    "description": False,
    "field": True,
    "team_size": True,
    "goalie_number": False,
    "goalie": False,
    "default_strategy": True,
    "strategy_by_players": False,
    "strategies": True,
    "formations": True,
    "roles": True,
    "sub_roles": True,
}
STRATEGY_KEYS = {"formations": True}
FORMATION_CHOICE_KEYS = {"formation": True, "when": False}
FORMATION_KEYS = {
    "assign": False,
    "hold": False,
    "roles": True,
    "roles_by_players": False,
    "goalie": False,
    "samples": False,
}
TEAM_SAMPLE_KEYS = {"ball": True, "positions": True}
SLOT_KEYS = {"role": True, "sub_role": False}
ROLE_KEYS = {"sub_roles": True}
SUB_ROLE_CHOICE_KEYS = {"sub_role": True, "when": False}
SUB_ROLE_KEYS = {"position": True, "heading": False, "flags": False}
# Besides ``type``, by position type and by heading type.
POSITION_KEYS: dict[str, dict[str, bool]] = {
    "point": {"at": True},
    "ball_offset": {"offset": True, "min": False, "max": False},
    "samples": {"samples": True, "mirror_y": False},
    "team_samples": {"formation": True},
    "path": {"waypoints": True, "speed": False, "closed": False},
    "mirror": {"of": True},
}
SAMPLE_KEYS = {"ball": True, "at": True}
HEADING_KEYS: dict[str, dict[str, bool]] = {
    "face_ball": {},
    "fixed": {"angle": True},
    "face_opponent_goal": {},
}
# The mapping forms of condition values.
BALL_IN_KEYS = {"region": True, "margin": False}
RECT_KEYS = {"min": True, "max": True}
RANGE_KEYS = {"min": False, "max": False}

# The named tables of a playbook: key -> what one entry is called in messages.
TABLES = {
    "strategies": "strategy",
    "formations": "formation",
    "roles": "role",
    "sub_roles": "sub-role",
}

T = TypeVar("T")


def build(parsed: Parsed) -> Playbook:
    """The playbook of a parsed file; PlaybookError with every problem if it has any."""
    b = _Builder(parsed.file)
    pb = b.playbook(parsed.tree)
    problems = [*parsed.problems, *b.problems]
    if problems or pb is None:
        raise PlaybookError(problems)
    return pb


def read_position(data: Any, field: FieldGeometry) -> PositionModel | None:
    """A sub-role's position from plain data (an editor's document rather than a file), read
    and checked by the same reader as a file's; None when it has any problem or is a mirror
    or a formation's team samples (which need the whole playbook)."""
    b = _Builder("<position>")
    b.field = field
    b.names["sub_roles"] = None  # no table to check a mirror's reference against
    model = b.position(located(data), "position", "")
    return None if b.problems or isinstance(model, Mirror | TeamSamples) else model


def _count(n: int, noun: str) -> str:
    return f"{n} {noun}" if n == 1 else f"{n} {noun}s"


class _Builder(Checker):
    """One file's worth of checking. Methods return None for what they could not build, after
    recording why; nothing is built from a file with problems, so None never escapes."""

    def __init__(self, file: str) -> None:
        super().__init__(file)
        self.field: FieldGeometry | None = None
        self.max_field_players: int | None = None
        self.has_goalie = False
        # Names defined in each table; None when the table itself is unreadable, so that
        # references to it are not reported a second time.
        self.names: dict[str, dict[str, Scalar] | None] = {}
        self.role_sub_roles: dict[str, tuple[str, ...]] = {}
        self.mirrors: dict[str, tuple[str | None, Node, str]] = {}
        # Sub-roles whose position is team_samples: sub-role -> (formation, its node, path).
        self.team_refs: dict[str, tuple[str | None, Node, str]] = {}
        # Formations whose samples have problems (their sub-roles are not told again), and
        # sub-roles already told they are not team_samples.
        self.bad_team_samples: set[str] = set()
        self.told_not_team: set[str] = set()

    # -- the playbook -------------------------------------------------------------------

    def playbook(self, root: Node | None) -> Playbook | None:
        if root is None:
            self.bad((1, 1), "", "the file is empty; a playbook is a mapping of format, name, ...")
            return None
        top = self.mapping(root, "", PLAYBOOK_KEYS)
        if top is None:
            return None
        if "format" in top:
            fmt = self.integer(top["format"], "format", 1, None)
            if fmt is not None and fmt != FORMAT_VERSION:
                self.bad(
                    top["format"], "format",
                    f"unsupported format {fmt}; this version reads format {FORMAT_VERSION}",
                )  # fmt: skip
        name = self.text(top["name"], "name", non_empty=True) if "name" in top else None
        description = self.text(top["description"], "description") if "description" in top else ""
        if "field" in top:
            field_name = self.choice(top["field"], "field", FIELDS, "field")
            self.field = FIELDS.get(field_name) if field_name else None
        team_size = (
            self.integer(top["team_size"], "team_size", 1, MAX_TEAM_SIZE)
            if "team_size" in top
            else None
        )
        goalie_number = (
            self.integer(top["goalie_number"], "goalie_number", 1, MAX_PLAYER_NUMBER)
            if "goalie_number" in top
            else 1
        )
        self.has_goalie = "goalie" in top
        if team_size is not None:
            self.max_field_players = team_size - (1 if self.has_goalie else 0)

        for key in TABLES:
            self.names[key] = self.collect_names(top.get(key), key)
        sub_roles = self.table(top.get("sub_roles"), "sub_roles", self.sub_role)
        self.check_mirror_cycles()
        roles = self.table(top.get("roles"), "roles", self.role)
        formations = self.table(top.get("formations"), "formations", self.formation)
        self.fill_team_samples(sub_roles, formations)
        strategies = self.table(top.get("strategies"), "strategies", self.strategy)
        goalie = self.slot(top["goalie"], "goalie") if self.has_goalie else None
        default = (
            self.ref(top["default_strategy"], "default_strategy", "strategies")
            if "default_strategy" in top
            else None
        )
        by_players: dict[int, str | None] = {}
        if "strategy_by_players" in top:
            by_players = self.by_players(
                top["strategy_by_players"], "strategy_by_players",
                lambda node, path, n: self.ref(node, path, "strategies"),
            )  # fmt: skip

        if self.problems:
            return None
        assert self.field is not None and name is not None and team_size is not None
        pb = Playbook(
            name=name,
            field=self.field,
            team_size=team_size,
            strategies=strategies,
            formations=formations,
            roles=roles,
            sub_roles=sub_roles,
            default_strategy=default or "",
            strategy_by_players=by_players,
            goalie_number=goalie_number or 1,
            goalie=goalie,
            description=description or "",
        )
        # The checks above cover every reference; this is a net for a gap between the two.
        for message in pb.check_references():
            self.bad(root, "", message)
        return None if self.problems else pb

    def collect_names(self, node: Node | None, key: str) -> dict[str, Scalar] | None:
        if not isinstance(node, Map):
            return None
        names: dict[str, Scalar] = {}
        for k, _ in node.entries:
            if is_name(k.value):
                names[k.value] = k
        return names

    def table(
        self, node: Node | None, path: str, entry: Callable[[str, Node, str], T | None]
    ) -> dict[str, T | None]:
        """A named table; its presence is checked with the playbook's keys."""
        out: dict[str, T | None] = {}
        if node is None:
            return out
        if not isinstance(node, Map):
            self.bad(
                node, path, f"expected a mapping of names to definitions, got {describe(node)}"
            )
            return out
        if not node.entries:
            self.bad(node, path, f"define at least one {TABLES[path]}")
        for key, value in node.entries:
            name = self.name(key, join(path, key.value))
            if name is not None:
                out[name] = entry(name, value, join(path, name))
        return out

    def by_players(
        self, node: Node, path: str, entry: Callable[[Node, str, int], T | None]
    ) -> dict[int, T | None]:
        """A mapping from a number of active field players to something."""
        out: dict[int, T | None] = {}
        if not isinstance(node, Map):
            self.bad(
                node, path, f"expected a mapping of field player numbers, got {describe(node)}"
            )
            return out
        top = self.max_field_players
        for key, value in node.entries:
            n = key.value
            kpath = join(path, n)
            if not isinstance(n, int) or isinstance(n, bool):
                self.bad(key, kpath, f"expected a number of field players, got {describe(key)}")
            elif top is not None and not 1 <= n <= top:
                self.bad(key, kpath, f"{n} field players: this team fields 1 to {top}")
            else:
                out[n] = entry(value, kpath, n)
        return out

    # -- strategies and formations --------------------------------------------------------

    def strategy(self, name: str, node: Node, path: str) -> Strategy | None:
        m = self.mapping(node, path, STRATEGY_KEYS)
        if m is None or "formations" not in m:
            return None
        items = self.seq(m["formations"], join(path, "formations"))
        choices = [
            self.formation_choice(item, f"{path}.formations[{i}]") for i, item in enumerate(items)
        ]
        return Strategy(name, tuple(choices))  # type: ignore[arg-type]

    def formation_choice(self, node: Node, path: str) -> FormationChoice | None:
        m = self.mapping(node, path, FORMATION_CHOICE_KEYS)
        if m is None:
            return None
        formation = (
            self.ref(m["formation"], join(path, "formation"), "formations")
            if "formation" in m
            else None
        )
        when = self.condition(m["when"], join(path, "when")) if "when" in m else ALWAYS
        return FormationChoice(formation or "", when or ALWAYS)

    def formation(self, name: str, node: Node, path: str) -> Formation | None:
        m = self.mapping(node, path, FORMATION_KEYS)
        if m is None:
            return None
        assign = (
            self.choice(m["assign"], join(path, "assign"), ASSIGNMENTS, "assignment")
            if "assign" in m
            else DEFAULT_ASSIGN
        )
        hold = self.number(m["hold"], join(path, "hold"), 0.0) if "hold" in m else 0.0
        roles: list[Slot | None] = []
        if "roles" in m:
            items = self.seq(m["roles"], join(path, "roles"))
            roles = [self.slot(item, f"{path}.roles[{i}]") for i, item in enumerate(items)]
        by_players: dict[int, tuple[Slot | None, ...] | None] = {}
        if "roles_by_players" in m:
            by_players = self.by_players(
                m["roles_by_players"], join(path, "roles_by_players"), self.slots_for
            )
        goalie = None
        if "goalie" in m:
            goalie = self.slot(m["goalie"], join(path, "goalie"))
            if not self.has_goalie:
                self.bad(
                    m["goalie"], join(path, "goalie"),
                    "the playbook has no goalie; give one at the top level (goalie:) first",
                )  # fmt: skip
        samples: tuple[TeamSample, ...] = ()
        if "samples" in m:
            samples = self.team_samples(m["samples"], join(path, "samples"), name)
        top = self.max_field_players
        if "roles" in m and roles and top is not None:
            missing = [n for n in range(1, top + 1) if n not in by_players and len(roles) < n]
            if missing:
                self.bad(
                    m["roles"], join(path, "roles"),
                    f"{_count(len(roles), 'slot')}, but the team fields up to {top} field players: add "
                    f"slots, or roles_by_players for {', '.join(map(str, missing))}",
                )  # fmt: skip
        return Formation(
            name,
            tuple(roles),  # type: ignore[arg-type]
            assign=assign or DEFAULT_ASSIGN,
            roles_by_players=by_players,  # type: ignore[arg-type]
            hold=hold or 0.0,
            goalie=goalie,
            samples=samples,
        )

    def team_samples(self, node: Node, path: str, formation: str) -> tuple[TeamSample, ...]:
        """A formation's whole-team samples: each the ball and a point for every robot, by
        sub-role; every sample places the same sub-roles, each one whose position is
        ``{type: team_samples, formation: <this formation>}``."""
        out: list[TeamSample] = []
        seen: dict[Point, int] = {}
        first: tuple[str, ...] | None = None
        before = len(self.problems)
        items = self.seq(node, path)
        for i, item in enumerate(items):
            ipath = f"{path}[{i}]"
            s = self.mapping(item, ipath, TEAM_SAMPLE_KEYS)
            if s is None or len(s) < 2:
                continue
            ball = self.sample_ball(s["ball"], join(ipath, "ball"), seen, i)
            placed = self.team_positions(s["positions"], join(ipath, "positions"), formation)
            if placed is None:
                continue
            if first is None:
                first = tuple(placed)
            elif set(placed) != set(first):
                self.same_robots(s["positions"], join(ipath, "positions"), placed, first)
                continue
            if ball is not None:
                out.append(TeamSample(ball, placed))
        if len(self.problems) > before or not items:
            self.bad_team_samples.add(formation)
        return tuple(out)

    def team_positions(self, node: Node, path: str, formation: str) -> dict[str, Point] | None:
        if not isinstance(node, Map) or not node.entries:
            self.bad(
                node, path,
                f"expected a mapping of sub-roles to points {{SUB_ROLE: [x, y], ...}}, "
                f"got {describe(node)}",
            )  # fmt: skip
            return None
        out: dict[str, Point] = {}
        ok = True
        for key, value in node.entries:
            kpath = join(path, key.value)
            sub = self.ref(key, kpath, "sub_roles")
            at = self.point(value, kpath)
            ref = self.team_refs.get(sub or "", ("",))[0]
            if sub is not None and ref is not None and ref != formation:
                ok = False
                if sub in self.told_not_team:
                    continue
                self.told_not_team.add(sub)
                self.bad(
                    key, kpath,
                    f"sub-role {sub}'s position must be {{type: team_samples, formation: "
                    f"{formation}}} for this formation's samples to place it",
                )  # fmt: skip
            if sub is None or at is None:
                ok = False
            else:
                out[sub] = at
        return out if ok else None

    def same_robots(
        self, node: Node, path: str, placed: dict[str, Point], first: tuple[str, ...]
    ) -> None:
        """Every sample places every robot: name what this one lacks or adds."""
        assert isinstance(node, Map)
        for key, _ in node.entries:
            if key.value not in first:
                self.bad(
                    key, join(path, key.value),
                    f"samples[0] does not place {key.value}; every sample places the same "
                    f"robots: {', '.join(first)}",
                )  # fmt: skip
        missing = [n for n in first if n not in placed]
        if missing:
            self.bad(
                node, path,
                f"no point for {', '.join(missing)}: every sample places every robot of "
                f"samples[0] ({', '.join(first)})",
            )  # fmt: skip

    def fill_team_samples(self, sub_roles: dict, formations: dict) -> None:
        """Each team_samples sub-role's column of its formation's samples, now that the
        formations are read."""
        for owner, (name, node, path) in self.team_refs.items():
            f = formations.get(name) if name is not None else None
            sub = sub_roles.get(owner)
            if f is None or sub is None or name in self.bad_team_samples:
                continue  # its problem is reported already
            if not f.samples or owner not in f.samples[0].positions:
                self.bad(
                    node, path,
                    f"formation {name}'s samples do not place {owner}: give each of its "
                    f"samples a point for it, {{ball: [x, y], positions: {{{owner}: [x, y], "
                    f"...}}}}",
                )  # fmt: skip
                continue
            column = tuple(Sample(s.ball, s.positions[owner]) for s in f.samples)
            model = TeamSamples(column, formation=name)
            model.triangulation  # noqa: B018 - Delaunay at load time, once per formation
            sub_roles[owner] = replace(sub, position=model)

    def slots_for(self, node: Node, path: str, n: int) -> tuple[Slot | None, ...] | None:
        items = self.seq(node, path)
        if items and len(items) != n:
            self.bad(
                node, path, f"{_count(len(items), 'slot')} for {n} field players; give exactly {n}"
            )
        return tuple(self.slot(item, f"{path}[{i}]") for i, item in enumerate(items))

    def slot(self, node: Node, path: str) -> Slot | None:
        if isinstance(node, Scalar):
            role = self.ref(node, path, "roles")
            return Slot(role) if role else None
        if not isinstance(node, Map):
            self.bad(
                node,
                path,
                f"expected a role name or {{role: ..., sub_role: ...}}, got {describe(node)}",
            )
            return None
        m = self.mapping(node, path, SLOT_KEYS)
        if m is None or "role" not in m:
            return None
        role = self.ref(m["role"], join(path, "role"), "roles")
        sub = None
        if "sub_role" in m:
            spath = join(path, "sub_role")
            sub = self.ref(m["sub_role"], spath, "sub_roles")
            allowed = self.role_sub_roles.get(role or "")
            if sub is not None and allowed is not None and sub not in allowed:
                self.bad(
                    m["sub_role"], spath,
                    f"sub-role {sub!r} is not one of role {role}'s sub-roles: {', '.join(allowed)}",
                )  # fmt: skip
        return Slot(role, sub) if role else None

    # -- roles and sub-roles ----------------------------------------------------------------

    def role(self, name: str, node: Node, path: str) -> Role | None:
        m = self.mapping(node, path, ROLE_KEYS)
        if m is None or "sub_roles" not in m:
            return None
        items = self.seq(m["sub_roles"], join(path, "sub_roles"))
        choices = [
            self.sub_role_choice(item, f"{path}.sub_roles[{i}]") for i, item in enumerate(items)
        ]
        self.role_sub_roles[name] = tuple(
            c.sub_role for c in choices if c is not None and c.sub_role
        )
        return Role(name, tuple(choices))  # type: ignore[arg-type]

    def sub_role_choice(self, node: Node, path: str) -> SubRoleChoice | None:
        m = self.mapping(node, path, SUB_ROLE_CHOICE_KEYS)
        if m is None:
            return None
        sub = (
            self.ref(m["sub_role"], join(path, "sub_role"), "sub_roles")
            if "sub_role" in m
            else None
        )
        when = self.condition(m["when"], join(path, "when")) if "when" in m else ALWAYS
        return SubRoleChoice(sub or "", when or ALWAYS)

    def sub_role(self, name: str, node: Node, path: str) -> SubRole | None:
        m = self.mapping(node, path, SUB_ROLE_KEYS)
        if m is None:
            return None
        position = (
            self.position(m["position"], join(path, "position"), name) if "position" in m else None
        )
        heading = (
            self.heading(m["heading"], join(path, "heading")) if "heading" in m else FaceBall()
        )
        flags: set[str] = set()
        if "flags" in m:
            fpath = join(path, "flags")
            for i, item in enumerate(self.seq(m["flags"], fpath)):
                flag = self.choice(item, f"{fpath}[{i}]", FLAGS, "flag")
                if flag in flags:
                    self.bad(item, f"{fpath}[{i}]", f"flag {flag!r} is listed twice")
                elif flag is not None:
                    flags.add(flag)
        if position is None or heading is None:
            return None
        return SubRole(name, position, heading, frozenset(flags))

    def typed(
        self, node: Node, path: str, keys: Mapping[str, Mapping[str, bool]], kind: str
    ) -> tuple[str, dict[str, Node]] | None:
        """A mapping whose ``type`` says which other keys it has."""
        if not isinstance(node, Map):
            self.bad(node, path, f"expected a {kind} mapping with a type, got {describe(node)}")
            return None
        type_node = next((v for k, v in node.entries if k.value == "type"), None)
        if type_node is None:
            self.bad(node, path, f"missing key 'type' ({kind} type: one of {', '.join(keys)})")
            return None
        t = self.choice(type_node, join(path, "type"), keys, f"{kind} type")
        if t is None:
            return None
        m = self.mapping(node, path, {"type": True, **keys[t]})
        return None if m is None else (t, m)

    def position(self, node: Node, path: str, owner: str) -> PositionModel | None:
        typed = self.typed(node, path, POSITION_KEYS, "position")
        if typed is None:
            return None
        kind, m = typed
        return POSITION_BUILDERS[kind](self, m, path, owner)

    def p_point(self, m: dict[str, Node], path: str, owner: str) -> PositionModel | None:
        at = self.point(m["at"], join(path, "at")) if "at" in m else None
        return None if at is None else FixedPoint(at)

    def p_ball_offset(self, m: dict[str, Node], path: str, owner: str) -> PositionModel | None:
        offset = None
        if "offset" in m:
            offset = self.point(m["offset"], join(path, "offset"), on_field=False)
        if self.field is None:  # already a problem; the default corners are unknown
            return None
        lo, hi = BallOffset.default_limits(self.field)
        lo = self.point(m["min"], join(path, "min")) if "min" in m else lo
        hi = self.point(m["max"], join(path, "max")) if "max" in m else hi
        if lo is None or hi is None:
            return None
        given = m.get("max") or m.get("min")
        if given is not None and not self.check_min_max(lo, hi, given, path):
            return None
        return None if offset is None else BallOffset(offset, lo, hi)

    def p_path(self, m: dict[str, Node], path: str, owner: str) -> PositionModel | None:
        wpath = join(path, "waypoints")
        waypoints = [
            self.point(item, f"{wpath}[{i}]")
            for i, item in enumerate(self.seq(m["waypoints"], wpath) if "waypoints" in m else ())
        ]
        speed = DEFAULT_PATH_SPEED
        if "speed" in m:
            speed = self.number(m["speed"], join(path, "speed"), 0.0)
        closed = self.boolean(m["closed"], join(path, "closed")) if "closed" in m else True
        if not waypoints or None in waypoints or speed is None or closed is None:
            return None
        return Path(tuple(waypoints), speed, closed)  # type: ignore[arg-type]

    def p_mirror(self, m: dict[str, Node], path: str, owner: str) -> PositionModel | None:
        if "of" not in m:
            return None
        opath = join(path, "of")
        of = self.ref(m["of"], opath, "sub_roles")
        self.mirrors[owner] = (of, m["of"], opath)  # for check_mirror_cycles
        return None if of is None else Mirror(of)

    def p_samples(self, m: dict[str, Node], path: str, owner: str) -> PositionModel | None:
        out: list[Sample] = []
        seen: dict[Point, int] = {}
        ok = "samples" in m
        spath = join(path, "samples")
        for i, item in enumerate(self.seq(m["samples"], spath) if ok else ()):
            ipath = f"{spath}[{i}]"
            s = self.mapping(item, ipath, SAMPLE_KEYS)
            if s is None or len(s) < 2:
                ok = False
                continue
            ball = self.sample_ball(s["ball"], join(ipath, "ball"), seen, i)
            at = self.point(s["at"], join(ipath, "at"))
            if ball is None or at is None:
                ok = False
            else:
                out.append(Sample(ball, at))
        mirror_y = self.boolean(m["mirror_y"], join(path, "mirror_y")) if "mirror_y" in m else False
        if not ok or not out or mirror_y is None:
            return None
        return Samples(tuple(out), mirror_y)

    def p_team_samples(self, m: dict[str, Node], path: str, owner: str) -> PositionModel | None:
        if "formation" not in m:
            return None
        fpath = join(path, "formation")
        formation = self.ref(m["formation"], fpath, "formations")
        self.team_refs[owner] = (formation, m["formation"], fpath)  # for fill_team_samples
        # The samples themselves are the formation's, read later.
        return None if formation is None else TeamSamples((), formation=formation)

    def sample_ball(self, node: Node, path: str, seen: dict[Point, int], i: int) -> Point | None:
        """Sample ``i``'s ball: a point on the field that no earlier sample has (``seen``:
        ball -> sample, updated)."""
        ball = self.point(node, path)
        if ball is not None and ball in seen:
            self.bad(
                node,
                path,
                f"ball position ({ball[0]:g}, {ball[1]:g}) repeats samples[{seen[ball]}]",
            )
            return None
        if ball is not None:
            seen[ball] = i
        return ball

    def check_mirror_cycles(self) -> None:
        order = {name: i for i, name in enumerate(self.mirrors)}
        for start, (_, node, path) in self.mirrors.items():
            chain = [start]
            nxt = self.mirrors[start][0]
            while nxt is not None and nxt in self.mirrors and nxt not in chain:
                chain.append(nxt)
                nxt = self.mirrors[nxt][0]
            # Report each cycle once, at the member that comes first in the file.
            if nxt == start and min(chain, key=order.__getitem__) == start:
                self.bad(node, path, f"mirror cycle: {' -> '.join([*chain, start])}")

    def heading(self, node: Node, path: str) -> HeadingModel | None:
        typed = self.typed(node, path, HEADING_KEYS, "heading")
        if typed is None:
            return None
        kind, m = typed
        if kind == "fixed":
            if "angle" not in m:
                return None
            angle = self.number(m["angle"], join(path, "angle"))
            return None if angle is None else FixedHeading(angle)
        return FaceBall() if kind == "face_ball" else FaceOpponentGoal()

    # -- conditions -------------------------------------------------------------------------

    def condition(self, node: Node, path: str) -> Condition | None:
        if not isinstance(node, Map):
            self.bad(
                node,
                path,
                f"expected a condition such as {{ball_side: left}}, got {describe(node)}",
            )
            return None
        if not node.entries:
            self.bad(node, path, f"empty condition; give one of: {', '.join(CONDITION_TYPES)}")
            return None
        items: list[Condition | None] = []
        for key, value in node.entries:
            k = key.value
            if not isinstance(k, str) or k not in CONDITION_TYPES:
                self.bad(key, join(path, k), unknown("condition", k, CONDITION_TYPES))
                items.append(None)
            else:
                items.append(CONDITION_BUILDERS[k](self, value, join(path, k)))
        if None in items:
            return None
        return items[0] if len(items) == 1 else All(tuple(items))  # type: ignore[arg-type]

    def conditions(self, node: Node, path: str) -> tuple[Condition, ...] | None:
        items = [
            self.condition(item, f"{path}[{i}]") for i, item in enumerate(self.seq(node, path))
        ]
        return None if not items or None in items else tuple(items)  # type: ignore[arg-type]

    def c_always(self, node: Node, path: str) -> Condition | None:
        v = self.boolean(node, path)
        if v is False:
            self.bad(node, path, "always takes true; to never hold, use {not: {always: true}}")
        return ALWAYS if v else None

    def c_ball_in(self, node: Node, path: str) -> Condition | None:
        if isinstance(node, Scalar):
            region = self.choice(node, path, REGION_NAMES, "region")
            return BallIn(region) if region else None
        m = self.mapping(node, path, BALL_IN_KEYS)
        if m is None or "region" not in m:
            return None
        region = self.choice(m["region"], join(path, "region"), REGION_NAMES, "region")
        margin = self.number(m["margin"], join(path, "margin")) if "margin" in m else 0.0
        return BallIn(region, margin) if region and margin is not None else None

    def c_ball_in_rect(self, node: Node, path: str) -> Condition | None:
        m = self.mapping(node, path, RECT_KEYS)
        if m is None or len(m) < 2:
            return None
        lo = self.point(m["min"], join(path, "min"))
        hi = self.point(m["max"], join(path, "max"))
        if lo is None or hi is None or not self.check_min_max(lo, hi, m["max"], path):
            return None
        return BallInRect(lo[0], lo[1], hi[0], hi[1])

    def c_ball_side(self, node: Node, path: str) -> Condition | None:
        side = self.choice(node, path, SIDES, "side")
        return BallSide(side) if side else None

    def c_ball_lost_for(self, node: Node, path: str) -> Condition | None:
        s = self.number(node, path, 0.0)
        return None if s is None else BallLostFor(s)

    def c_since_kickoff_below(self, node: Node, path: str) -> Condition | None:
        s = self.number(node, path, 0.0)
        return None if s is None else SinceKickoffBelow(s)

    def c_game_state(self, node: Node, path: str) -> Condition | None:
        if isinstance(node, Seq):
            states = [
                self.choice(item, f"{path}[{i}]", GAME_STATES, "game state")
                for i, item in enumerate(self.seq(node, path))
            ]
        else:
            states = [self.choice(node, path, GAME_STATES, "game state")]
        return None if not states or None in states else GameStateIs(tuple(states))  # type: ignore[arg-type]

    def c_field_players(self, node: Node, path: str) -> Condition | None:
        if isinstance(node, Scalar):
            n = self.integer(node, path, 0, MAX_TEAM_SIZE)
            return None if n is None else FieldPlayers(n, n)
        m = self.mapping(node, path, RANGE_KEYS)
        if m is None:
            return None
        if not m:
            self.bad(node, path, "give min, max or both")
            return None
        lo = self.integer(m["min"], join(path, "min"), 0, MAX_TEAM_SIZE) if "min" in m else 0
        hi = (
            self.integer(m["max"], join(path, "max"), 0, MAX_TEAM_SIZE)
            if "max" in m
            else MAX_TEAM_SIZE
        )
        if lo is None or hi is None:
            return None
        if lo > hi:
            self.bad(m.get("max") or m["min"], path, f"min ({lo}) is greater than max ({hi})")
            return None
        return FieldPlayers(lo, hi)

    def c_goalie_active(self, node: Node, path: str) -> Condition | None:
        v = self.boolean(node, path)
        return None if v is None else GoalieActive(v)

    def c_all(self, node: Node, path: str) -> Condition | None:
        items = self.conditions(node, path)
        return None if items is None else All(items)

    def c_any(self, node: Node, path: str) -> Condition | None:
        items = self.conditions(node, path)
        return None if items is None else AnyOf(items)

    def c_not(self, node: Node, path: str) -> Condition | None:
        item = self.condition(node, path)
        return None if item is None else Not(item)

    # -- values -----------------------------------------------------------------------------

    def span(self, lo: float, hi: float, lo_open: bool) -> str:
        # A playbook's ranges are worded: 'at least 0', 'from 1 to 11'.
        return f"from {lo:g} to {hi:g}" if math.isfinite(hi) else f"at least {lo:g}"

    def seq(self, node: Node, path: str, *, non_empty: bool = True) -> tuple[Node, ...]:
        """The items of a non-empty list (none after a problem)."""
        return super().seq(node, path, non_empty=non_empty) or ()

    def name(self, node: Node, path: str) -> str | None:
        if not isinstance(node, Scalar) or not isinstance(node.value, str):
            self.bad(node, path, f"expected a name, got {describe(node)}")
            return None
        if not is_name(node.value):
            self.bad(
                node, path,
                f"{node.value!r} is not a name: a letter or _, then letters, digits or _, "
                "at most 64 characters",
            )  # fmt: skip
            return None
        return node.value

    def ref(self, node: Node, path: str, table: str) -> str | None:
        """A name that must be defined in one of the playbook's tables."""
        name = self.name(node, path)
        names = self.names.get(table)
        if name is not None and names is not None and name not in names:
            self.bad(node, path, unknown(TABLES[table], name, names))
            return None
        return name

    def point(self, node: Node, path: str, *, on_field: bool = True) -> Point | None:
        """[x, y]; a point (not an offset) must lie on the field, inside its outer lines."""
        if not isinstance(node, Seq) or len(node.items) != 2:
            got = f"{len(node.items)} values" if isinstance(node, Seq) else describe(node)
            self.bad(node, path, f"expected a point [x, y], got {got}")
            return None
        xy = [self.number(c, f"{path}[{i}]") for i, c in enumerate(node.items)]
        if xy[0] is None or xy[1] is None:
            return None
        if on_field and self.field is not None:
            b = self.field.bounds
            spans = ((b.x_min, b.x_max), (b.y_min, b.y_max))
            for i, axis in enumerate("xy"):
                lo, hi = spans[i]
                if not lo <= xy[i] <= hi:
                    self.bad(
                        node.items[i], f"{path}[{i}]",
                        f"{axis} = {xy[i]:g} is off the {self.field.name} field "
                        f"({axis} from {lo:g} to {hi:g})",
                    )  # fmt: skip
                    return None
        return (xy[0], xy[1])

    def check_min_max(self, lo: Point, hi: Point, where: Node, path: str) -> bool:
        ok = True
        for i, axis in enumerate("xy"):
            if lo[i] > hi[i]:
                self.bad(
                    where, path, f"min {axis} ({lo[i]:g}) is greater than max {axis} ({hi[i]:g})"
                )
                ok = False
        return ok


# Position type -> how the rest of its mapping is read.
POSITION_BUILDERS: dict[
    str, Callable[[_Builder, dict[str, Node], str, str], PositionModel | None]
] = {
    FixedPoint.kind: _Builder.p_point,
    BallOffset.kind: _Builder.p_ball_offset,
    Samples.kind: _Builder.p_samples,
    TeamSamples.kind: _Builder.p_team_samples,
    Path.kind: _Builder.p_path,
    Mirror.kind: _Builder.p_mirror,
}

# Condition key -> how its value is read. Exactly the keys of CONDITION_TYPES (a test holds
# the two together).
CONDITION_BUILDERS: dict[str, Callable[[_Builder, Node, str], Condition | None]] = {
    Always.key: _Builder.c_always,
    BallIn.key: _Builder.c_ball_in,
    BallInRect.key: _Builder.c_ball_in_rect,
    BallSide.key: _Builder.c_ball_side,
    BallLostFor.key: _Builder.c_ball_lost_for,
    SinceKickoffBelow.key: _Builder.c_since_kickoff_below,
    GameStateIs.key: _Builder.c_game_state,
    FieldPlayers.key: _Builder.c_field_players,
    GoalieActive.key: _Builder.c_goalie_active,
    All.key: _Builder.c_all,
    AnyOf.key: _Builder.c_any,
    Not.key: _Builder.c_not,
}
