"""The playbook's answer to one situation, compiled (issue #16): the compiled copy of
``coordination.brain.plan.LibraryPlaybook.plan``, that is of ``playbook.evaluate.LazyPlan``
over ``playbook.runtime``, ``playbook.conditions`` and ``playbook.positions``.

``compile_playbook(pb) -> PlanTables`` flattens a loaded ``playbook.model.Playbook`` into
numpy tables once; it raises ``PlanCompileError`` naming the part it cannot compile (a
condition, position or heading model, flag or assignment it does not know, or a ``mirror``
chain that loops), so the caller keeps the reference. ``PlanTables.arrays`` (a ``PlanArrays``
named tuple of arrays) is what every kernel takes first; it can be passed into and through
other numba-compiled functions. Names stay on the Python side: ``PlanTables.strategies``,
``formations``, ``roles``, ``sub_roles``, ``assignments`` are tuples whose positions are the
codes the kernels answer with; ``GAME_STATES`` (``playbook.situation``) gives the game-state
codes, ``state_code(name)`` looks one up.

The situation, ``S`` below, is ``playbook.situation.Situation``'s fields in their order, as
numbers: ``ball_x, ball_y`` (float, m), ``game_state`` (int code), ``field_players`` (int; 0:
the playbook's full team, as ``resolve_situation``), ``goalie_active`` (bool),
``since_kickoff, ball_lost_for, game_time`` (float, s). It must be one ``Situation`` accepts
(finite ball and time, a known state, counts and durations >= 0): the kernels do not check.

Kernels (``t`` is ``PlanTables.arrays``; every answer is bit-identical to the reference's):
  plan_strategy(t, field_players) -> strategy code             (``evaluate.choose_strategy``)
  plan_formation(t, *S, forced) -> formation code: ``forced`` when >= 0, else the one the
      conditions choose, ``LazyPlan.chosen`` (``LazyPlan(..., formation=name).name``)
  slot_count(t, formation, field_players) -> n                 (``len(LazyPlan.slots)``)
  slot_role(t, formation, field_players, i) -> role code       (``LazyPlan.roles[i]``)
  formation_assign(t, formation) -> assignment code            (``LazyPlan.assign``)
  formation_chase_time(t, formation) -> bool: assign is chase_time (``Formation.on_ball``)
  formation_hold(t, formation) -> s                            (``LazyPlan.hold``)
  slot_target(t, formation, i, *S) -> (role, sub_role, x, y, heading): field slot ``i``'s
      target, the ball when ``i`` chases                       (``LazyPlan.target(i)``)
  goalie_target(t, formation, *S) -> (role, sub_role, x, y, heading); role -1 (and zeros) when
      the goalie is inactive or the playbook has none          (``LazyPlan.goalie_target()``)
``CompiledPlaybook(pb)`` answers ``PlaybookSource.plan`` with these kernels, from Python.

Tables (``PlanArrays``; int64 unless said; -1 is "none"; a span is (start, count)):
  head_i[4]: default strategy, max field players, slot cap K, chase_time's assignment code
  head_f[6] float: own goal box x_min, y_min, x_max, y_max, GOAL_BOX_CLEARANCE, half length
  strat_by_players[m]: strategy code for field players 0..m-1, -1: the default
  strat_span[strategies, 2], role_span[roles, 2]: spans of ``choices``
  choices[c, 3]: condition's first node, its root node, the formation / sub-role chosen
  cond_kind[nodes]: COND_* code; nodes of one condition are contiguous, children first
  cond_i[nodes, 2]: ALL/ANY: span of ``cond_children``; NOT: child node; GAME_STATE: bit mask
      of state codes; FIELD_PLAYERS: min, max; GOALIE_ACTIVE / BALL_SIDE: 1 active / left
  cond_f[nodes, 5] float: BALL_IN: x_min, y_min, x_max, y_max, margin; BALL_LOST_FOR /
      SINCE_KICKOFF_BELOW: seconds
  cond_children[...]: node indices
  form_i[formations, 3]: assignment code, goalie slot's role, its pinned sub-role
  form_hold[formations] float
  form_slots[formations, K + 1, 2]: span of ``slots`` for field players 0..K (K: all)
  slots[n, 2]: role, pinned sub-role
  sub_i[sub_roles, 5]: POS_* code, HEAD_* code, avoids the own goal box, mirrored (a ``mirror``
      chain's odd number of reflections), the sample set / path of the position
  sub_f[sub_roles, 7] float: POINT: x, y; BALL_OFFSET: dx, dy, x_min, y_min, x_max, y_max;
      [6]: the FIXED heading's angle
  samp_i[sets, 3]: span of ``samp_pts``, the set's triangulation (``tri_i`` row)
  samp_pts[n, 4] float: sample ball x, y, target x, y (``Samples.effective``)
  tri_i[triangulations, 4]: span of ``tris``, span of ``edges`` (``Samples.triangulation``,
      one row per triangulation object: a formation's team samples share theirs)
  tris[n, 3], edges[n, 2]: sample indices within the set
  path_i[paths, 4]: span of ``legs``, number of waypoints, closed
  path_f[paths, 4] float: speed, total length, first waypoint x, y
  legs[n, 5] float: from x, y, to x, y, length
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np

from coordination.fast import jit
from playbook import conditions as cond
from playbook import positions as pos
from playbook.model import ASSIGNMENTS, Playbook, Slot
from playbook.situation import GAME_STATES, Situation

_EPS = 1e-12  # playbook.runtime's

COND_ALWAYS = 0
COND_BALL_IN = 1  # BallIn and BallInRect (margin 0.0, as the reference passes)
COND_BALL_SIDE = 2
COND_BALL_LOST_FOR = 3
COND_SINCE_KICKOFF_BELOW = 4
COND_GAME_STATE = 5
COND_FIELD_PLAYERS = 6
COND_GOALIE_ACTIVE = 7
COND_ALL = 8
COND_ANY = 9
COND_NOT = 10

POS_POINT = 0
POS_BALL_OFFSET = 1
POS_SAMPLES = 2  # Samples and TeamSamples
POS_PATH = 3

HEAD_FACE_BALL = 0
HEAD_FIXED = 1
HEAD_FACE_OPPONENT_GOAL = 2

_HEADINGS = {
    pos.FaceBall: HEAD_FACE_BALL,
    pos.FixedHeading: HEAD_FIXED,
    pos.FaceOpponentGoal: HEAD_FACE_OPPONENT_GOAL,
}
_FLAGS = frozenset(("avoid_own_goal_box",))


class PlanCompileError(ValueError):
    """A playbook part the compiled plan cannot evaluate; the caller keeps the reference."""


class PlanArrays(NamedTuple):
    """The tables every kernel reads (layout: the module docstring)."""

    head_i: np.ndarray
    head_f: np.ndarray
    strat_by_players: np.ndarray
    strat_span: np.ndarray
    role_span: np.ndarray
    choices: np.ndarray
    cond_kind: np.ndarray
    cond_i: np.ndarray
    cond_f: np.ndarray
    cond_children: np.ndarray
    form_i: np.ndarray
    form_hold: np.ndarray
    form_slots: np.ndarray
    slots: np.ndarray
    sub_i: np.ndarray
    sub_f: np.ndarray
    samp_i: np.ndarray
    samp_pts: np.ndarray
    tri_i: np.ndarray
    tris: np.ndarray
    edges: np.ndarray
    path_i: np.ndarray
    path_f: np.ndarray
    legs: np.ndarray


@dataclass(frozen=True)
class PlanTables:
    """A compiled playbook: ``arrays`` for the kernels, the name tables of their codes."""

    arrays: PlanArrays
    strategies: tuple[str, ...]
    formations: tuple[str, ...]
    roles: tuple[str, ...]
    sub_roles: tuple[str, ...]
    assignments: tuple[str, ...]
    goalie_number: int | None = field(default=None)


def state_code(name: str) -> int:
    """The code of game state ``name`` (its index in ``GAME_STATES``)."""
    return GAME_STATES.index(name)


# ---------------------------------------------------------------- building the tables


class _Builder:
    """Rows of the tables, appended while walking the playbook."""

    def __init__(self, pb: Playbook) -> None:
        self.pb = pb
        self.strategies = tuple(pb.strategies)
        self.formations = tuple(pb.formations)
        self.roles = tuple(pb.roles)
        self.sub_roles = tuple(pb.sub_roles)
        self.assignments = tuple(ASSIGNMENTS)
        self.choices: list[tuple[int, int, int]] = []
        self.cond_kind: list[int] = []
        self.cond_i: list[tuple[int, int]] = []
        self.cond_f: list[tuple[float, ...]] = []
        self.cond_children: list[int] = []
        self.slots: list[tuple[int, int]] = []
        self.samp_i: list[tuple[int, int, int]] = []
        self.samp_pts: list[tuple[float, float, float, float]] = []
        self.tri_rows: dict[int, int] = {}
        self.tri_i: list[tuple[int, int, int, int]] = []
        self.tris: list[tuple[int, int, int]] = []
        self.edges: list[tuple[int, int]] = []
        self.path_i: list[tuple[int, int, int, int]] = []
        self.path_f: list[tuple[float, float, float, float]] = []
        self.legs: list[tuple[float, float, float, float, float]] = []

    def node(self, kind: int, ints=(0, 0), floats=(0.0, 0.0, 0.0, 0.0, 0.0)) -> int:
        self.cond_kind.append(kind)
        self.cond_i.append(tuple(ints))  # type: ignore[arg-type]
        self.cond_f.append(tuple(float(v) for v in floats))
        return len(self.cond_kind) - 1

    def condition(self, c: object, where: str) -> int:
        """Append condition ``c``'s nodes, children first; the root node's index."""
        kind = type(c)
        if kind is cond.Always:
            return self.node(COND_ALWAYS)
        if kind is cond.BallIn:
            r = c.rect(self.pb.field)  # type: ignore[attr-defined]
            return self.node(COND_BALL_IN, floats=(r.x_min, r.y_min, r.x_max, r.y_max, c.margin))  # type: ignore[attr-defined]
        if kind is cond.BallInRect:
            return self.node(COND_BALL_IN, floats=(c.x_min, c.y_min, c.x_max, c.y_max, 0.0))  # type: ignore[attr-defined]
        if kind is cond.BallSide:
            return self.node(COND_BALL_SIDE, ints=(int(c.side == "left"), 0))  # type: ignore[attr-defined]
        if kind is cond.BallLostFor:
            return self.node(COND_BALL_LOST_FOR, floats=(c.seconds, 0, 0, 0, 0))  # type: ignore[attr-defined]
        if kind is cond.SinceKickoffBelow:
            return self.node(COND_SINCE_KICKOFF_BELOW, floats=(c.seconds, 0, 0, 0, 0))  # type: ignore[attr-defined]
        if kind is cond.GameStateIs:
            mask = sum(1 << i for i, s in enumerate(GAME_STATES) if s in c.states)  # type: ignore[attr-defined]
            return self.node(COND_GAME_STATE, ints=(mask, 0))
        if kind is cond.FieldPlayers:
            return self.node(COND_FIELD_PLAYERS, ints=(c.minimum, c.maximum))  # type: ignore[attr-defined]
        if kind is cond.GoalieActive:
            return self.node(COND_GOALIE_ACTIVE, ints=(int(bool(c.active)), 0))  # type: ignore[attr-defined]
        if kind in (cond.All, cond.Any):
            kids = [self.condition(item, where) for item in c.items]  # type: ignore[attr-defined]
            start = len(self.cond_children)
            self.cond_children.extend(kids)
            code = COND_ALL if kind is cond.All else COND_ANY
            return self.node(code, ints=(start, len(kids)))
        if kind is cond.Not:
            return self.node(COND_NOT, ints=(self.condition(c.item, where), 0))  # type: ignore[attr-defined]
        raise PlanCompileError(f"{where}: condition {kind.__name__} cannot be compiled")

    def choice_span(self, choices, names: tuple[str, ...], where: str) -> tuple[int, int]:
        start = len(self.choices)
        for k, ch in enumerate(choices):
            first = len(self.cond_kind)
            root = self.condition(ch.when, f"{where}[{k}]")
            self.choices.append((first, root, names.index(ch.chosen)))
        return (start, len(self.choices) - start)

    def slot_list(self, slots: tuple[Slot, ...]) -> tuple[int, int]:
        start = len(self.slots)
        for s in slots:
            self.slots.append(self.slot(s))
        return (start, len(slots))

    def slot(self, s: Slot) -> tuple[int, int]:
        sub = -1 if s.sub_role is None else self.sub_roles.index(s.sub_role)
        return (self.roles.index(s.role), sub)


def _formation_tables(b: _Builder):
    """(form_i, form_hold, form_slots, K): each formation's slots for 0..K field players."""
    pb = b.pb
    cap = 1 + max(max([len(f.roles), *f.roles_by_players.keys()]) for f in pb.formations.values())
    form_i, hold, spans = [], [], []
    for name in b.formations:
        f = pb.formations[name]
        if f.assign not in b.assignments:
            raise PlanCompileError(f"formations.{name}: assignment {f.assign!r} unknown")
        goalie = f.goalie or pb.goalie
        g_role, g_sub = b.slot(goalie) if goalie is not None else (-1, -1)
        form_i.append((b.assignments.index(f.assign), g_role, g_sub))
        hold.append(float(f.hold))
        spans.append([b.slot_list(f.slots_for(n)) for n in range(cap + 1)])
    return form_i, hold, spans, cap


def _resolve_mirror(pb: Playbook, name: str) -> tuple[object, int]:
    """(the model a ``mirror`` chain from sub-role ``name`` ends at, reflections mod 2)."""
    model = pb.sub_roles[name].position
    seen = {name}
    flips = 0
    while type(model) is pos.Mirror:
        of = model.of  # type: ignore[attr-defined]
        if of in seen:
            raise PlanCompileError(f"sub_roles.{name}: mirror chain loops at {of!r}")
        seen.add(of)
        model = pb.sub_roles[of].position
        flips ^= 1
    return model, flips


def _sample_set(b: _Builder, model: pos.Samples) -> int:
    eff = model.effective
    tri = model.triangulation
    row = b.tri_rows.get(id(tri))
    if row is None:
        row = len(b.tri_i)
        b.tri_rows[id(tri)] = row
        b.tri_i.append((len(b.tris), len(tri.triangles), len(b.edges), len(tri.edges)))
        b.tris.extend(tri.triangles)
        b.edges.extend(tri.edges)
    b.samp_i.append((len(b.samp_pts), len(eff), row))
    b.samp_pts.extend((s.ball[0], s.ball[1], s.target[0], s.target[1]) for s in eff)
    return len(b.samp_i) - 1


def _path(b: _Builder, model: pos.Path) -> int:
    wps = model.waypoints
    legs = [(wps[i], wps[i + 1]) for i in range(len(wps) - 1)]
    if model.closed:
        legs.append((wps[-1], wps[0]))
    # The lengths and their total as playbook.runtime.path_point computes them.
    lengths = [math.hypot(q[0] - p[0], q[1] - p[1]) for p, q in legs]
    total = sum(lengths)
    b.path_i.append((len(b.legs), len(legs), len(wps), int(bool(model.closed))))
    b.path_f.append((float(model.speed), float(total), float(wps[0][0]), float(wps[0][1])))
    b.legs.extend((p[0], p[1], q[0], q[1], n) for (p, q), n in zip(legs, lengths, strict=True))
    return len(b.path_i) - 1


def _sub_role_row(b: _Builder, name: str):
    """(sub_i row, sub_f row) of sub-role ``name``."""
    sub = b.pb.sub_roles[name]
    unknown = sub.flags - _FLAGS
    if unknown:
        raise PlanCompileError(f"sub_roles.{name}: flag {sorted(unknown)[0]!r} unknown")
    heading = _HEADINGS.get(type(sub.heading))
    if heading is None:
        raise PlanCompileError(
            f"sub_roles.{name}: heading model {type(sub.heading).__name__} cannot be compiled"
        )
    angle = float(sub.heading.angle) if heading == HEAD_FIXED else 0.0  # type: ignore[attr-defined]
    model, flips = _resolve_mirror(b.pb, name)
    kind = type(model)
    f = [0.0] * 6
    param = -1
    if kind is pos.FixedPoint:
        code, f[:2] = POS_POINT, model.at  # type: ignore[attr-defined]
    elif kind is pos.BallOffset:
        code = POS_BALL_OFFSET
        f = [*model.offset, *model.minimum, *model.maximum]  # type: ignore[attr-defined]
    elif kind in (pos.Samples, pos.TeamSamples):
        code, param = POS_SAMPLES, _sample_set(b, model)  # type: ignore[arg-type]
    elif kind is pos.Path:
        code, param = POS_PATH, _path(b, model)  # type: ignore[arg-type]
    else:
        raise PlanCompileError(
            f"sub_roles.{name}: position model {kind.__name__} cannot be compiled"
        )
    avoid = int("avoid_own_goal_box" in sub.flags)
    return (code, heading, avoid, flips, param), (*(float(v) for v in f), angle)


def _array(rows, dtype, width: int) -> np.ndarray:
    a = np.array(rows, dtype=dtype)
    return np.ascontiguousarray(a.reshape(-1, width) if width else a)


def compile_playbook(pb: Playbook) -> PlanTables:
    """The flat tables of ``pb`` (see the module docstring); PlanCompileError naming the part
    it cannot compile."""
    b = _Builder(pb)
    strat_span = [
        b.choice_span(pb.strategies[n].formations, b.formations, f"strategies.{n}.formations")
        for n in b.strategies
    ]
    role_span = [
        b.choice_span(pb.roles[n].sub_roles, b.sub_roles, f"roles.{n}.sub_roles") for n in b.roles
    ]
    form_i, hold, spans, cap = _formation_tables(b)
    sub_rows = [_sub_role_row(b, n) for n in b.sub_roles]
    by_players = [-1] * (1 + max(pb.strategy_by_players, default=-1))
    for n, s in pb.strategy_by_players.items():
        by_players[n] = b.strategies.index(s)
    box = pb.field.region("own_goal_box")
    default, chase_time = b.strategies.index(pb.default_strategy), b.assignments.index("chase_time")
    head_i = [default, pb.max_field_players, cap, chase_time]
    head_f = [box.x_min, box.y_min, box.x_max, box.y_max, pos.GOAL_BOX_CLEARANCE]
    head_f.append(pb.field.half_length)
    i64, f64 = np.int64, np.float64
    arrays = PlanArrays(
        head_i=_array(head_i, i64, 0),
        head_f=_array(head_f, f64, 0),
        strat_by_players=_array(by_players, i64, 0),
        strat_span=_array(strat_span, i64, 2),
        role_span=_array(role_span, i64, 2),
        choices=_array(b.choices, i64, 3),
        cond_kind=_array(b.cond_kind, i64, 0),
        cond_i=_array(b.cond_i, i64, 2),
        cond_f=_array(b.cond_f, f64, 5),
        cond_children=_array(b.cond_children, i64, 0),
        form_i=_array(form_i, i64, 3),
        form_hold=_array(hold, f64, 0),
        form_slots=_array(spans, i64, 2).reshape(len(b.formations), cap + 1, 2),
        slots=_array(b.slots, i64, 2),
        sub_i=_array([r[0] for r in sub_rows], i64, 5),
        sub_f=_array([r[1] for r in sub_rows], f64, 7),
        samp_i=_array(b.samp_i, i64, 3),
        samp_pts=_array(b.samp_pts, f64, 4),
        tri_i=_array(b.tri_i, i64, 4),
        tris=_array(b.tris, i64, 3),
        edges=_array(b.edges, i64, 2),
        path_i=_array(b.path_i, i64, 4),
        path_f=_array(b.path_f, f64, 4),
        legs=_array(b.legs, f64, 5),
    )
    goalie_number = pb.goalie_number if pb.goalie is not None else None
    return PlanTables(
        arrays, b.strategies, b.formations, b.roles, b.sub_roles, b.assignments, goalie_number
    )


# ---------------------------------------------------------------- kernels: choices


@jit
def _leaf(t, j, bx, by, state, fp, goalie_active, since_kickoff, lost_for):
    """Whether leaf node ``j`` holds (``playbook.conditions``' ``holds``)."""
    k = t.cond_kind[j]
    if k == COND_ALWAYS:
        return True
    if k == COND_BALL_IN:
        f = t.cond_f[j]
        m = f[4]
        return f[0] - m <= bx <= f[2] + m and f[1] - m <= by <= f[3] + m
    if k == COND_BALL_SIDE:
        return (by >= 0.0) == (t.cond_i[j, 0] == 1)
    if k == COND_BALL_LOST_FOR:
        return lost_for >= t.cond_f[j, 0]
    if k == COND_SINCE_KICKOFF_BELOW:
        return since_kickoff < t.cond_f[j, 0]
    if k == COND_GAME_STATE:
        return (t.cond_i[j, 0] >> state) & 1 == 1
    if k == COND_FIELD_PLAYERS:
        return t.cond_i[j, 0] <= fp <= t.cond_i[j, 1]
    # COND_GOALIE_ACTIVE
    return goalie_active == (t.cond_i[j, 0] == 1)


@jit
def _holds(t, first, root, bx, by, state, fp, goalie_active, since_kickoff, lost_for):
    """Whether the condition of nodes first..root holds; every node is evaluated once,
    children first (the predicates are pure, so this equals the reference's short cut)."""
    if first == root and t.cond_kind[root] < COND_ALL:
        return _leaf(t, root, bx, by, state, fp, goalie_active, since_kickoff, lost_for)
    val = np.empty(root - first + 1, np.bool_)
    for j in range(first, root + 1):
        k = t.cond_kind[j]
        if k == COND_ALL or k == COND_ANY:
            start = t.cond_i[j, 0]
            v = k == COND_ALL
            for c in range(start, start + t.cond_i[j, 1]):
                if val[t.cond_children[c] - first] != v:
                    v = not v
                    break
            val[j - first] = v
        elif k == COND_NOT:
            val[j - first] = not val[t.cond_i[j, 0] - first]
        else:
            val[j - first] = _leaf(
                t, j, bx, by, state, fp, goalie_active, since_kickoff, lost_for
            )  # fmt: skip
    return val[root - first]


@jit
def _first_holding(t, span, bx, by, state, fp, goalie_active, since_kickoff, lost_for):
    """The code ``model.first_holding`` chooses from the choices ``span``: the first whose
    condition holds, else the last."""
    start, count = span[0], span[1]
    for c in range(start, start + count):
        ch = t.choices[c]
        if _holds(t, ch[0], ch[1], bx, by, state, fp, goalie_active, since_kickoff, lost_for):
            return ch[2]
    return t.choices[start + count - 1, 2]


@jit
def _field_players(t, field_players):
    """``evaluate.resolve_situation``: 0 asks for the full team."""
    if field_players == 0:
        return t.head_i[1]
    return field_players


@jit
def plan_strategy(t, field_players):
    """The strategy's code; mirrors ``playbook.evaluate.choose_strategy`` (with
    ``resolve_situation``)."""
    fp = _field_players(t, field_players)
    if fp < t.strat_by_players.shape[0] and t.strat_by_players[fp] >= 0:
        return t.strat_by_players[fp]
    return t.head_i[0]


@jit
def plan_formation(
    t, ball_x, ball_y, game_state, field_players, goalie_active, since_kickoff,
    ball_lost_for, game_time, forced,
):  # fmt: skip
    """The formation in force: ``forced`` when >= 0, else the one the strategy's conditions
    choose; mirrors ``playbook.evaluate.LazyPlan``'s ``name`` / ``chosen``."""
    if forced >= 0:
        return forced
    fp = _field_players(t, field_players)
    span = t.strat_span[plan_strategy(t, fp)]
    return _first_holding(
        t, span, ball_x, ball_y, game_state, fp, goalie_active, since_kickoff, ball_lost_for
    )


@jit
def _slot_span(t, formation, field_players):
    fp = _field_players(t, field_players)
    cap = t.head_i[2]
    return t.form_slots[formation, fp if fp < cap else cap]


@jit
def slot_count(t, formation, field_players):
    """The number of field slots; mirrors ``len(LazyPlan.slots)`` (``Formation.slots_for``)."""
    return _slot_span(t, formation, field_players)[1]


@jit
def slot_role(t, formation, field_players, i):
    """Field slot ``i``'s role code; mirrors ``LazyPlan.roles[i]``."""
    return t.slots[_slot_span(t, formation, field_players)[0] + i, 0]


@jit
def formation_assign(t, formation):
    """The formation's assignment code (``PlanTables.assignments``); ``LazyPlan.assign``."""
    return t.form_i[formation, 0]


@jit
def formation_chase_time(t, formation):
    """Whether the formation assigns by chase time (its slot 0 plays the ball)."""
    return t.form_i[formation, 0] == t.head_i[3]


@jit
def formation_hold(t, formation):
    """The formation's kick-off hold, s; ``LazyPlan.hold``."""
    return t.form_hold[formation]


# ---------------------------------------------------------------- kernels: targets


@jit
def _clip(v, lo, hi):
    if v < lo:
        return lo
    if v > hi:
        return hi
    return v


@jit
def _nearest_on_segment(px, py, ax, ay, bx, by):
    ex, ey = bx - ax, by - ay
    ll = ex * ex + ey * ey
    if ll <= _EPS:
        t = 0.0
    else:
        t = _clip(((px - ax) * ex + (py - ay) * ey) / ll, 0.0, 1.0)
    qx, qy = ax + t * ex, ay + t * ey
    return (t, (px - qx) ** 2 + (py - qy) ** 2)


@jit
def _interpolate(t, sample_set, px, py):
    """``playbook.runtime.interpolate`` over sample set ``sample_set``."""
    p0, _n, tri = t.samp_i[sample_set, 0], t.samp_i[sample_set, 1], t.samp_i[sample_set, 2]
    pts = t.samp_pts
    t0, nt, e0, ne = t.tri_i[tri, 0], t.tri_i[tri, 1], t.tri_i[tri, 2], t.tri_i[tri, 3]
    for r in range(t0, t0 + nt):
        i, j, k = p0 + t.tris[r, 0], p0 + t.tris[r, 1], p0 + t.tris[r, 2]
        ax, ay = pts[i, 0], pts[i, 1]
        bx, by = pts[j, 0], pts[j, 1]
        cx, cy = pts[k, 0], pts[k, 1]
        det = (by - cy) * (ax - cx) + (cx - bx) * (ay - cy)
        if abs(det) <= _EPS:
            continue
        w1 = ((by - cy) * (px - cx) + (cx - bx) * (py - cy)) / det
        w2 = ((cy - ay) * (px - cx) + (ax - cx) * (py - cy)) / det
        w3 = 1.0 - w1 - w2
        if w1 >= -1e-12 and w2 >= -1e-12 and w3 >= -1e-12:
            tx = w1 * pts[i, 2] + w2 * pts[j, 2] + w3 * pts[k, 2]
            ty = w1 * pts[i, 3] + w2 * pts[j, 3] + w3 * pts[k, 3]
            return (tx, ty)
    if ne == 0:
        return (pts[p0, 2], pts[p0, 3])
    best_t, best_d, best_e = 0.0, math.inf, e0
    for e in range(e0, e0 + ne):
        a, b = p0 + t.edges[e, 0], p0 + t.edges[e, 1]
        s, d = _nearest_on_segment(px, py, pts[a, 0], pts[a, 1], pts[b, 0], pts[b, 1])
        if d < best_d - 1e-15:
            best_t, best_d, best_e = s, d, e
    a, b = p0 + t.edges[best_e, 0], p0 + t.edges[best_e, 1]
    return (
        pts[a, 2] + best_t * (pts[b, 2] - pts[a, 2]),
        pts[a, 3] + best_t * (pts[b, 3] - pts[a, 3]),
    )


@jit
def _path_point(t, path, time):
    """``playbook.runtime.path_point`` of path ``path``."""
    speed, total = t.path_f[path, 0], t.path_f[path, 1]
    if t.path_i[path, 2] == 1 or speed <= 0.0 or total <= _EPS:
        return (t.path_f[path, 2], t.path_f[path, 3])
    closed = t.path_i[path, 3] == 1
    elapsed = time
    if 0.0 > elapsed:  # max(time, 0.0), which keeps time unless 0.0 is larger
        elapsed = 0.0
    s = (elapsed * speed) % (total if closed else 2.0 * total)
    if s > total:
        s = 2.0 * total - s
    l0, nl = t.path_i[path, 0], t.path_i[path, 1]
    for i in range(l0, l0 + nl):
        leg = t.legs[i]
        length = leg[4]
        if s <= length:
            u = 0.0 if length <= _EPS else s / length
            return (leg[0] + u * (leg[2] - leg[0]), leg[1] + u * (leg[3] - leg[1]))
        s -= length
    return (t.legs[l0 + nl - 1, 2], t.legs[l0 + nl - 1, 3])


@jit
def _position(t, sub, bx, by, game_time):
    """Where sub-role ``sub`` stands for the ball (its ``position`` model)."""
    kind, flips, param = t.sub_i[sub, 0], t.sub_i[sub, 3], t.sub_i[sub, 4]
    if flips == 1:  # Mirror: the model's answer for the reflected ball, reflected back
        by = -by
    f = t.sub_f[sub]
    if kind == POS_POINT:
        x, y = f[0], f[1]
    elif kind == POS_BALL_OFFSET:
        x, y = _clip(bx + f[0], f[2], f[4]), _clip(by + f[1], f[3], f[5])
    elif kind == POS_SAMPLES:
        x, y = _interpolate(t, param, bx, by)
    else:
        x, y = _path_point(t, param, game_time)
    if flips == 1:
        y = -y
    return (x, y)


@jit
def _heading_to(fx, fy, tx, ty, fallback):
    dx, dy = tx - fx, ty - fy
    if abs(dx) < 1e-9 and abs(dy) < 1e-9:
        return fallback
    return math.atan2(dy, dx)


@jit
def _push_out_of_box(t, x, y):
    """``playbook.runtime.push_out_of_rect`` out of the own goal box."""
    h = t.head_f
    m = h[4]
    gx0, gy0, gx1, gy1 = h[0] - m, h[1] - m, h[2] + m, h[3] + m
    if not (gx0 < x < gx1 and gy0 < y < gy1):
        return (x, y)
    best, bx, by = gx1 - x, gx1, y
    if gy1 - y < best:
        best, bx, by = gy1 - y, x, gy1
    if y - gy0 < best:
        best, bx, by = y - gy0, x, gy0
    return (bx, by)


@jit
def _target(t, role, sub, bx, by, game_time, on_ball):
    """``playbook.runtime.slot_target``: (role, sub_role, x, y, heading)."""
    if on_ball:
        x, y = bx, by
    else:
        x, y = _position(t, sub, bx, by, game_time)
    if t.sub_i[sub, 2] == 1:
        x, y = _push_out_of_box(t, x, y)
    hk = t.sub_i[sub, 1]
    half_length = t.head_f[5]
    if hk == HEAD_FIXED:
        h = t.sub_f[sub, 6]
    elif hk == HEAD_FACE_OPPONENT_GOAL:
        h = _heading_to(x, y, half_length, 0.0, 0.0)
    else:
        h = _heading_to(x, y, bx, by, _heading_to(x, y, half_length, 0.0, 0.0))
    return (role, sub, x, y, h)


@jit
def _slot_sub_role(t, role, pinned, bx, by, state, fp, goalie_active, since_kickoff, lost_for):
    """``playbook.runtime.slot_sub_role``: the pinned sub-role, else the role's choice."""
    if pinned >= 0:
        return pinned
    return _first_holding(
        t, t.role_span[role], bx, by, state, fp, goalie_active, since_kickoff, lost_for
    )


@jit
def slot_target(
    t, formation, i, ball_x, ball_y, game_state, field_players, goalie_active,
    since_kickoff, ball_lost_for, game_time,
):  # fmt: skip
    """(role, sub_role, x, y, heading) of field slot ``i``; mirrors
    ``playbook.evaluate.LazyPlan.target(i)`` (the chaser's target is the ball)."""
    fp = _field_players(t, field_players)
    slot = t.slots[_slot_span(t, formation, fp)[0] + i]
    role = slot[0]
    sub = _slot_sub_role(
        t, role, slot[1], ball_x, ball_y, game_state, fp, goalie_active, since_kickoff,
        ball_lost_for,
    )  # fmt: skip
    on_ball = i == 0 and formation_chase_time(t, formation)
    return _target(t, role, sub, ball_x, ball_y, game_time, on_ball)


@jit
def goalie_target(
    t, formation, ball_x, ball_y, game_state, field_players, goalie_active,
    since_kickoff, ball_lost_for, game_time,
):  # fmt: skip
    """(role, sub_role, x, y, heading) of the goalie, role -1 when there is none or it is
    not active; mirrors ``playbook.evaluate.LazyPlan.goalie_target()``."""
    role = t.form_i[formation, 1]
    if role < 0 or not goalie_active:
        return (-1, -1, 0.0, 0.0, 0.0)
    fp = _field_players(t, field_players)
    sub = _slot_sub_role(
        t, role, t.form_i[formation, 2], ball_x, ball_y, game_state, fp, goalie_active,
        since_kickoff, ball_lost_for,
    )  # fmt: skip
    return _target(t, role, sub, ball_x, ball_y, game_time, False)


# ---------------------------------------------------------------- the answer, from Python


@dataclass(frozen=True)
class CompiledTarget:
    """One slot's answer, as ``playbook.evaluate.Target``."""

    role: str
    sub_role: str
    x: float
    y: float
    heading: float


class CompiledPlan:
    """``PlanAnswer`` over the kernels: what ``LazyPlan`` answers, with the same numbers."""

    def __init__(self, tables: PlanTables, s: tuple, formation: int) -> None:
        t = tables.arrays
        self._tables, self._s = tables, s
        self.formation = plan_formation(t, *s, formation)
        self._chosen = self.formation if formation < 0 else -1
        f = self.formation
        self.name = tables.formations[f]
        self.assign = tables.assignments[formation_assign(t, f)]
        self.hold = float(formation_hold(t, f))
        n = slot_count(t, f, s[3])
        self.roles = tuple(tables.roles[slot_role(t, f, s[3], i)] for i in range(n))

    @property
    def chosen(self) -> str:
        if self._chosen < 0:
            self._chosen = plan_formation(self._tables.arrays, *self._s, -1)
        return self._tables.formations[self._chosen]

    def _named(self, answer) -> CompiledTarget:
        role, sub, x, y, h = answer
        return CompiledTarget(
            self._tables.roles[role], self._tables.sub_roles[sub], float(x), float(y), float(h)
        )

    def target(self, i: int) -> CompiledTarget:
        if not 0 <= i < len(self.roles):
            raise IndexError(f"slot {i} of {len(self.roles)}")
        return self._named(slot_target(self._tables.arrays, self.formation, i, *self._s))

    def goalie_target(self) -> CompiledTarget | None:
        answer = goalie_target(self._tables.arrays, self.formation, *self._s)
        return None if answer[0] < 0 else self._named(answer)


class CompiledPlaybook:
    """A ``coordination.brain.plan.PlaybookSource`` answering with the compiled plan;
    PlanCompileError for a playbook it cannot compile."""

    def __init__(self, pb: Playbook) -> None:
        self.tables = compile_playbook(pb)
        self.field = pb.field
        self.goalie_number = self.tables.goalie_number
        self._formation_codes = {n: i for i, n in enumerate(self.tables.formations)}

    def plan(self, situation: Situation, formation: str | None = None) -> CompiledPlan:
        s = situation_numbers(situation)
        forced = -1 if formation is None else self._formation_codes[formation]
        return CompiledPlan(self.tables, s, forced)


def situation_numbers(s: Situation) -> tuple:
    """``s``'s fields as the kernels take them (``S`` in the module docstring)."""
    return (
        float(s.ball_x), float(s.ball_y), state_code(s.game_state), int(s.field_players),
        bool(s.goalie_active), float(s.since_kickoff), float(s.ball_lost_for),
        float(s.game_time),
    )  # fmt: skip
