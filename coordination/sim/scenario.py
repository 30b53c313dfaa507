"""Scenario files: one simulated experiment as data (teams, playbooks, match length, the
network and its timeline, penalties, seed), validated with located errors like playbooks.

```yaml
format: 1
name: total-breakdown
description: free text
seed: 7
match: {minutes: 3, physics_hz: 60, decision_hz: 30}
teams:
  home:
    playbook: nbites2008          # a shipped strategy by name, or a path relative to this file
    players: [1, 2, 3, 4]         # player numbers, or a count (1..N)
    decider: seed                 # seed | nearest | stay_bonus
    thresholds: {chaser: {epsilon: 0.5, delta: 1.5, lambda: 1.0}}
    network:
      send_rate_hz: 6
      loss: 0.0
      timeline:
        - {from: 60, to: 120, breakdown: true}
        - {from: 30, deaf: 3}
  away: {policy: simple, players: 4}
penalties: [{team: home, player: 3, at: 40, seconds: 30}]
ball: [{at: 20, place: [2.5, 1.7]}]   # the referee puts the ball there (lost-ball drills)
```

Every time is seconds of the match clock (from the start of the match, whatever the game
state); the match length counts on the same clock, so Ready and Set after a goal are part of
it. The tunable keys (``teams.T.decider``, ``teams.T.brain``, ``teams.T.thresholds.chaser``, the
numbers of ``teams.T.network``, ``perception``) are the rows of the parameter table,
``coordination.params`` (see docs/parameters.md); a retired name is refused with its new one.
The other keys each section takes are the ``_Checker`` methods' tables below; values outside
their ranges, unknown keys and player numbers not in the team are reported at their line and
column.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field, fields, replace
from pathlib import Path
from typing import Any

from coordination.brain import BrainConfig
from coordination.params import BY_NAME, RETIRED, Param, section
from coordination.roles import Thresholds
from coordination.sim.network import (
    PACING_POLICIES,
    GilbertElliott,
    NetworkConfig,
    RobotWindow,
    Window,
)
from coordination.situational import BACKUP_PLAYER_NUMBERS
from playbook.field import FIELDS, FieldGeometry
from playbook.io.checker import Checker
from playbook.io.errors import PlaybookError, Problem
from playbook.io.yamlsafe import Node, Scalar, parse, read_limited
from playbook.model import Playbook
from playbook.shipped import file_or_shipped, shipped_file

SCENARIO_FORMAT = 1
POLICIES = ("playbook", "simple")
TEAM_NAMES = ("home", "away")
MAX_PLAYERS = 11


@dataclass(frozen=True)
class MatchSpec:
    """Match clock settings, seconds and Hz. Physics runs a whole number of steps per
    decision frame."""

    minutes: float = 10.0
    physics_hz: int = 60
    decision_hz: int = 30
    initial_seconds: float = 1.0
    ready_seconds: float = 10.0
    set_seconds: float = 2.0
    penalty_seconds: float = 45.0
    penalize_illegal_defender: bool = True
    goal_box_limit: int = 1

    @property
    def seconds(self) -> float:
        return self.minutes * 60.0


@dataclass(frozen=True)
class LossChange:
    """The Bernoulli loss is ``loss`` during [start_s, end_s)."""

    start_s: float
    end_s: float
    loss: float


@dataclass(frozen=True)
class TeamSpec:
    policy: str
    players: tuple[int, ...]
    playbook: Playbook | None = None
    playbook_source: str = ""
    brain: BrainConfig = field(default_factory=BrainConfig)
    network: NetworkConfig = field(default_factory=NetworkConfig)
    loss_changes: tuple[LossChange, ...] = ()


@dataclass(frozen=True)
class PenaltySpec:
    team: int  # 0 home, 1 away
    player: int
    at_s: float
    seconds: float


@dataclass(frozen=True)
class BallPlacement:
    at_s: float
    x: float
    y: float


@dataclass(frozen=True)
class Scenario:
    name: str
    field: FieldGeometry
    home: TeamSpec
    away: TeamSpec
    match: MatchSpec = field(default_factory=MatchSpec)
    seed: int = 0
    description: str = ""
    penalties: tuple[PenaltySpec, ...] = ()
    ball_placements: tuple[BallPlacement, ...] = ()
    perception: tuple[tuple[str, float], ...] = ()  # PerceptionConfig overrides
    source: str = ""

    @property
    def teams(self) -> tuple[TeamSpec, TeamSpec]:
        return (self.home, self.away)

    def with_minutes(self, minutes: float) -> Scenario:
        return replace(self, match=replace(self.match, minutes=minutes))

    def with_seed(self, seed: int) -> Scenario:
        return replace(self, seed=seed)


# -- loading -------------------------------------------------------------------------------------


def load(path: str | Path) -> Scenario:
    """Read and validate a scenario file; PlaybookError lists every problem, located."""
    path = Path(path)
    try:
        data = read_limited(str(path))
    except OSError as exc:
        raise PlaybookError(
            [Problem(str(path), 1, 1, "", f"cannot read: {exc.strerror}")]
        ) from None
    return loads(data, str(path), base=path.parent)


def loads(
    data: bytes | str,
    file: str = "<scenario>",
    *,
    base: Path | None = None,
    load_playbook: Callable[[Path], Playbook] | None = None,
) -> Scenario:
    """Validate scenario text. Playbook paths are relative to ``base`` (default: the current
    directory); ``load_playbook`` reads one (default: ``playbook.io.load``). An injected
    ``load_playbook`` is handed the path as written, whether or not a file is there (the
    editor's playbook, unsaved, is no file)."""
    parsed = parse(data, file)
    c = _Checker(file, base or Path("."), load_playbook or _default_playbook_loader)
    c.injected = load_playbook is not None
    c.problems.extend(parsed.problems)
    scenario = c.scenario(parsed.tree)
    if c.problems or scenario is None:
        raise PlaybookError(c.problems or [Problem(file, 1, 1, "", "not a scenario")])
    return scenario


def _default_playbook_loader(path: Path) -> Playbook:
    from playbook.io.named import load_named_playbook

    return load_named_playbook(path)


def shipped_strategy(name: str) -> Path | None:
    """The shipped playbook ``strategies/NAME.yaml``, if there is one."""
    return shipped_file("strategies", name)


# -- the located checker -------------------------------------------------------------------------


class _Checker(Checker):
    """Walks the located tree, collecting problems; each method returns the value or None
    (after recording why)."""

    MISSING_KEY = "missing required key {!r}"

    def __init__(self, file: str, base: Path, load_playbook: Callable[[Path], Playbook]) -> None:
        super().__init__(file)
        self.base = base
        self.load_playbook = load_playbook
        self.injected = False  # the loader resolves names itself: no file check here

    # - the document -

    def scenario(self, tree: Node | None) -> Scenario | None:
        top = self.mapping(
            tree, "",
            {"format": True, "name": True, "description": False, "seed": False, "field": False,
             "match": False, "teams": True, "penalties": False, "ball": False,
             "perception": False},
        )  # fmt: skip
        if top is None:
            return None
        if "format" in top:
            v = top["format"]
            n = self.number(v, "format", integer=True)
            if n is not None and n != SCENARIO_FORMAT:
                self.bad(
                    v,
                    "format",
                    f"unsupported scenario format {n}; this version reads {SCENARIO_FORMAT}",
                )
        name = self.text(top["name"], "name") if "name" in top else None
        description = self.text(top["description"], "description") if "description" in top else ""
        seed = 0
        if "seed" in top:
            s = self.number(top["seed"], "seed", 0, 2**63 - 1, integer=True)
            seed = int(s) if s is not None else 0
        match = self.match(top["match"]) if "match" in top else MatchSpec()
        teams = self.teams(top["teams"]) if "teams" in top else None
        pf = self.field(top.get("field"), teams)
        penalties = self.penalties(top["penalties"], teams) if "penalties" in top else ()
        placements = self.ball(top["ball"], pf) if "ball" in top else ()
        perception = self.perception(top["perception"]) if "perception" in top else ()
        if name is None or teams is None or match is None or pf is None:
            return None
        home, away = teams
        if home is None or away is None:
            return None
        return Scenario(
            name=name, field=pf, home=home, away=away, match=match, seed=seed,
            description=description or "", penalties=penalties, ball_placements=placements,
            perception=perception, source=self.file,
        )  # fmt: skip

    def match(self, node: Node) -> MatchSpec | None:
        keys = {f.name: False for f in fields(MatchSpec)}
        m = self.mapping(node, "match", keys)
        if m is None:
            return None
        values: dict[str, Any] = {}
        limits = {
            "minutes": (0.0, 120.0, False, True),
            "physics_hz": (1, 2000, True, False),
            "decision_hz": (1, 1000, True, False),
            "initial_seconds": (0.0, 600.0, False, False),
            "ready_seconds": (0.0, 600.0, False, False),
            "set_seconds": (0.0, 600.0, False, False),
            "penalty_seconds": (0.0, 3600.0, False, False),
            "goal_box_limit": (0, MAX_PLAYERS, True, False),
        }
        for key, v in m.items():
            path = f"match.{key}"
            if key == "penalize_illegal_defender":
                b = self.boolean(v, path)
                if b is not None:
                    values[key] = b
                continue
            lo, hi, integer, lo_open = limits[key]
            x = self.number(v, path, lo, hi, integer=integer, lo_open=lo_open)
            if x is not None:
                values[key] = x
        spec = MatchSpec(**values)
        if spec.physics_hz % spec.decision_hz != 0:
            where = m.get("physics_hz", m.get("decision_hz", node))
            self.bad(
                where, "match.physics_hz",
                f"physics_hz ({spec.physics_hz}) must be a whole multiple of decision_hz "
                f"({spec.decision_hz})",
            )  # fmt: skip
            return None
        return spec

    def teams(self, node: Node) -> tuple[TeamSpec | None, TeamSpec | None] | None:
        m = self.mapping(node, "teams", {"home": True, "away": True})
        if m is None:
            return None
        home = self.team(m["home"], "teams.home") if "home" in m else None
        away = self.team(m["away"], "teams.away") if "away" in m else None
        return home, away

    def team(self, node: Node, path: str) -> TeamSpec | None:
        m = self.mapping(
            node, path,
            {"policy": False, "playbook": False, "players": False, "decider": False,
             "thresholds": False, "network": False, "brain": False},
        )  # fmt: skip
        if m is None:
            return None
        policy = "playbook"
        if "policy" in m:
            chosen = self.choice(m["policy"], f"{path}.policy", POLICIES)
            if chosen is None:
                return None
            policy = chosen
        pb: Playbook | None = None
        source = ""
        if "playbook" in m:
            pb, source = self.playbook(m["playbook"], f"{path}.playbook")
            if pb is None:
                return None
        elif policy == "playbook":
            self.bad(node, path, "missing required key 'playbook' (or set policy: simple)")
            return None
        team_size = pb.team_size if pb is not None else MAX_PLAYERS
        players = self.players(m["players"] if "players" in m else None, f"{path}.players",
                               team_size, pb)  # fmt: skip
        brain = self.brain(m, path) if policy == "playbook" else BrainConfig()
        net, changes = (NetworkConfig(), ())
        if "network" in m:
            result = self.network(m["network"], f"{path}.network", players or ())
            if result is None:
                return None
            net, changes = result
        if players is None or brain is None:
            return None
        return TeamSpec(policy, players, pb, source, brain, net, changes)

    def playbook(self, node: Node, path: str) -> tuple[Playbook | None, str]:
        ref = self.text(node, path)
        if ref is None:
            return None, ""
        candidate = (
            self.base / ref if self.injected else file_or_shipped(ref, self.base, "strategies")
        )
        if candidate is None:
            self.bad(node, path, f"no playbook {ref!r}: neither a shipped strategy name nor a "
                     f"file relative to {self.base}")  # fmt: skip
            return None, ""
        try:
            return self.load_playbook(candidate), ref
        except PlaybookError as exc:
            self.bad(node, path, f"playbook {ref!r} is not valid ({len(exc.problems)} problems)")
            self.problems.extend(exc.problems)
            return None, ""
        except OSError as exc:
            self.bad(node, path, f"cannot read playbook {ref!r}: {exc.strerror or exc}")
            return None, ""

    def players(
        self, node: Node | None, path: str, team_size: int, pb: Playbook | None
    ) -> tuple[int, ...] | None:
        """Player numbers: a list, or a count meaning 1..N. A playbook team is limited to the
        playbook's team size (and the numbers that have a backup position)."""
        limit = team_size
        if pb is not None:
            limit = min(team_size, max(BACKUP_PLAYER_NUMBERS))
        if node is None:
            return tuple(range(1, limit + 1))
        if isinstance(node, Scalar):
            n = self.number(node, path, 1, limit, integer=True)
            return None if n is None else tuple(range(1, int(n) + 1))
        items = self.seq(node, path, non_empty=False)
        if items is None:
            return None
        if not items:
            self.bad(node, path, "a team needs at least one player")
            return None
        out: list[int] = []
        for i, item in enumerate(items):
            n = self.number(item, f"{path}[{i}]", 1, limit, integer=True, unit="(a player number)")
            if n is None:
                continue
            if n in out:
                self.bad(item, f"{path}[{i}]", f"player {n} is listed twice")
                continue
            out.append(int(n))
        return tuple(out) if len(out) == len(items) else None

    def param(self, p: Param, node: Node, path: str) -> tuple[bool, object]:
        """(ok, value) of one parameter of the table, checked against its row."""
        if p.nullable and isinstance(node, Scalar) and node.value is None:
            return True, None
        if p.choices is not None:
            v = self.choice(node, path, p.choices, p.name)
            return v is not None, v
        lo, hi = p.range
        x = self.number(node, path, lo, hi, lo_open=p.lo_open, integer=p.type is int,
                        unit=p.unit)  # fmt: skip
        return x is not None, (float(x) if p.type is float and x is not None else x)

    def brain(self, m: dict[str, Node], path: str) -> BrainConfig | None:
        kw: dict[str, Any] = {}
        if "decider" in m:
            ok, kw["decider"] = self.param(BY_NAME["decider"], m["decider"], f"{path}.decider")
            if not ok:
                return None
        defaults = BrainConfig()
        if "thresholds" in m:
            t = self.mapping(
                m["thresholds"], f"{path}.thresholds", {"chaser": False, "defender": False}
            )
            if t is None:
                return None
            for key in ("chaser", "defender"):
                if key in t:
                    default = getattr(defaults, f"{key}_thresholds")
                    th = self.thresholds(t[key], f"{path}.thresholds.{key}", default)
                    if th is None:
                        return None
                    kw[f"{key}_thresholds"] = th
        if "brain" in m:
            rows = {p.name: p for p in section("brain") if p.name != "decider"}
            b = self.mapping(m["brain"], f"{path}.brain", dict.fromkeys(rows, False), RETIRED)
            if b is None:
                return None
            for key, v in b.items():
                ok, kw[key] = self.param(rows[key], v, f"{path}.brain.{key}")
                if not ok:
                    return None
        return BrainConfig(**kw)

    def thresholds(self, node: Node, path: str, default: Thresholds) -> Thresholds | None:
        t = self.mapping(node, path, {"epsilon": False, "delta": False, "lambda": False})
        if t is None:
            return None
        vals = {"epsilon": default.epsilon, "delta": default.delta, "lambda_": default.lambda_}
        for key, v in t.items():
            if path.endswith(".chaser"):  # the table's rows; DEFENDER ones are in metres
                ok, x = self.param(BY_NAME[key], v, f"{path}.{key}")
            else:
                x = self.number(v, f"{path}.{key}", 0.0, 1e6)
                ok, x = x is not None, (float(x) if x is not None else None)
            if not ok:
                return None
            vals["lambda_" if key == "lambda" else key] = x
        try:
            return Thresholds(**vals)
        except ValueError as exc:
            self.bad(node, path, str(exc))
            return None

    def network(
        self, node: Node, path: str, players: tuple[int, ...]
    ) -> tuple[NetworkConfig, tuple[LossChange, ...]] | None:
        m = self.mapping(
            node, path,
            {**{p.name: False for p in section("network")}, "burst": False, "pacing": False,
             "timeline": False},
        )  # fmt: skip
        if m is None:
            return None
        kw: dict[str, Any] = {}
        ok = True
        for p in section("network"):
            if p.name in m:
                good, kw[p.name] = self.param(p, m[p.name], f"{path}.{p.name}")
                ok &= good
        if "pacing" in m:
            kw["pacing"] = self.choice(m["pacing"], f"{path}.pacing", PACING_POLICIES)
            ok &= kw["pacing"] is not None
        if "burst" in m:
            kw["burst"] = self.burst(m["burst"], f"{path}.burst")
            ok &= kw["burst"] is not None
        changes: list[LossChange] = []
        if "timeline" in m:
            tl = self.timeline(m["timeline"], f"{path}.timeline", players)
            if tl is None:
                return None
            breakdowns, deaf, mute, changes = tl
            kw.update(breakdowns=breakdowns, deaf=deaf, mute=mute)
        if not ok:
            return None
        return NetworkConfig(**kw), tuple(changes)

    def burst(self, node: Node, path: str) -> GilbertElliott | None:
        keys = ("p_good_to_bad", "p_bad_to_good", "loss_in_good", "loss_in_bad")
        m = self.mapping(node, path, {"p_good_to_bad": True, "p_bad_to_good": True,
                                      "loss_in_good": False, "loss_in_bad": False})  # fmt: skip
        if m is None:
            return None
        kw = {}
        for key in keys:
            if key in m:
                x = self.number(m[key], f"{path}.{key}", 0.0, 1.0, unit="(a probability)")
                if x is None:
                    return None
                kw[key] = float(x)
        if len(kw) < 2:
            return None
        return GilbertElliott(**kw)

    def timeline(self, node: Node, path: str, players: tuple[int, ...]):
        items = self.seq(node, path, non_empty=False)
        if items is None:
            return None
        breakdowns: list[Window] = []
        deaf: list[RobotWindow] = []
        mute: list[RobotWindow] = []
        changes: list[LossChange] = []
        ok = True
        for i, item in enumerate(items):
            where = f"{path}[{i}]"
            m = self.mapping(item, where, {"from": True, "to": False, "breakdown": False,
                                           "deaf": False, "mute": False, "loss": False})  # fmt: skip
            if m is None:
                ok = False
                continue
            kinds = [k for k in ("breakdown", "deaf", "mute", "loss") if k in m]
            if len(kinds) != 1:
                self.bad(item, where, "give exactly one of breakdown, deaf, mute, loss")
                ok = False
                continue
            start = self.number(m["from"], f"{where}.from", 0.0, unit="s") if "from" in m else None
            end = math.inf
            if "to" in m:
                e = self.number(m["to"], f"{where}.to", 0.0, unit="s")
                if e is None:
                    ok = False
                    continue
                end = e
            if start is None:
                ok = False
                continue
            if end <= start:
                self.bad(m["to"], f"{where}.to", f"must be after 'from' ({start} s), got {end}")
                ok = False
                continue
            kind = kinds[0]
            v = m[kind]
            w = Window(float(start), float(end))
            if kind == "breakdown":
                b = self.boolean(v, f"{where}.breakdown")
                if b is None:
                    ok = False
                elif b:
                    breakdowns.append(w)
            elif kind == "loss":
                p = self.number(v, f"{where}.loss", 0.0, 1.0, unit="(a probability)")
                if p is None:
                    ok = False
                else:
                    changes.append(LossChange(w.start_s, w.end_s, float(p)))
            else:
                n = self.number(v, f"{where}.{kind}", 1, MAX_PLAYERS, integer=True,
                                unit="(a player number)")  # fmt: skip
                if n is None:
                    ok = False
                elif players and n not in players:
                    self.bad(v, f"{where}.{kind}", f"player {n} is not in the team (players: "
                             f"{', '.join(map(str, players))})")  # fmt: skip
                    ok = False
                else:
                    (deaf if kind == "deaf" else mute).append(RobotWindow(int(n), w))
        if not ok:
            return None
        return tuple(breakdowns), tuple(deaf), tuple(mute), changes

    def field(self, node: Node | None, teams) -> FieldGeometry | None:
        fields_of = []
        if teams is not None:
            fields_of = [
                t.playbook.field for t in teams if t is not None and t.playbook is not None
            ]
        if node is not None:
            name = self.choice(node, "field", list(FIELDS))
            if name is None:
                return None
            f = FIELDS[name]
            for other in fields_of:
                if other.name != f.name:
                    self.bad(
                        node,
                        "field",
                        f"field {f.name} differs from a playbook's ({other.name})",
                    )
                    return None
            return f
        if not fields_of:
            if teams is not None and all(t is not None for t in teams):
                return FIELDS["spl"]
            return None
        if any(f.name != fields_of[0].name for f in fields_of):
            self.bad(None, "teams", f"the two playbooks are for different fields "
                     f"({fields_of[0].name}, {fields_of[1].name})")  # fmt: skip
            return None
        return fields_of[0]

    def penalties(self, node: Node, teams) -> tuple[PenaltySpec, ...]:
        items = self.seq(node, "penalties", non_empty=False) or ()
        out = []
        for i, item in enumerate(items):
            where = f"penalties[{i}]"
            m = self.mapping(
                item, where, {"team": True, "player": True, "at": True, "seconds": False}
            )
            if m is None or len(m) < 3:
                continue
            team = self.choice(m["team"], f"{where}.team", TEAM_NAMES)
            player = self.number(m["player"], f"{where}.player", 1, MAX_PLAYERS, integer=True,
                                 unit="(a player number)")  # fmt: skip
            at = self.number(m["at"], f"{where}.at", 0.0, unit="s")
            seconds = 45.0
            if "seconds" in m:
                seconds = self.number(m["seconds"], f"{where}.seconds", 0.0, 3600.0, unit="s")
            if None in (team, player, at, seconds):
                continue
            t = TEAM_NAMES.index(team)
            spec = teams[t] if teams is not None else None
            if spec is not None and player not in spec.players:
                self.bad(m["player"], f"{where}.player", f"player {player} is not in the {team} "
                         f"team (players: {', '.join(map(str, spec.players))})")  # fmt: skip
                continue
            out.append(PenaltySpec(t, int(player), float(at), float(seconds)))
        return tuple(out)

    def ball(self, node: Node, pf: FieldGeometry | None) -> tuple[BallPlacement, ...]:
        items = self.seq(node, "ball", non_empty=False) or ()
        out = []
        for i, item in enumerate(items):
            where = f"ball[{i}]"
            m = self.mapping(item, where, {"at": True, "place": True})
            if m is None or len(m) < 2:
                continue
            at = self.number(m["at"], f"{where}.at", 0.0, unit="s")
            pts = self.seq(m["place"], f"{where}.place", non_empty=False)
            if pts is None or at is None:
                continue
            if len(pts) != 2:
                self.bad(m["place"], f"{where}.place", "expected [x, y]")
                continue
            hl = pf.half_length if pf is not None else math.inf
            hw = pf.half_width if pf is not None else math.inf
            x = self.number(pts[0], f"{where}.place[0]", -hl, hl, unit="m")
            y = self.number(pts[1], f"{where}.place[1]", -hw, hw, unit="m")
            if x is not None and y is not None:
                out.append(BallPlacement(float(at), float(x), float(y)))
        return tuple(out)

    def perception(self, node: Node) -> tuple[tuple[str, float], ...]:
        rows = {p.name: p for p in section("perception")}
        m = self.mapping(node, "perception", dict.fromkeys(rows, False))
        if m is None:
            return ()
        out = []
        for key, v in m.items():
            ok, x = self.param(rows[key], v, f"perception.{key}")
            if ok:
                out.append((key, x))
        return tuple(out)
