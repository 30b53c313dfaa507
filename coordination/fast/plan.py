"""The playbook's answer to one situation, compiled (issue #16): the compiled copy of
``coordination.brain.plan.LibraryPlaybook.plan``, that is of ``playbook.evaluate.LazyPlan``
over ``playbook.runtime``, ``playbook.conditions`` and ``playbook.positions``.

``compile_playbook(pb) -> PlanTables`` flattens a loaded ``playbook.model.Playbook`` into two
numpy arrays once, ``PlanTables.ints`` (int64, ``ti`` below) and ``PlanTables.floats``
(float64, ``tf``); it raises ``PlanCompileError`` naming the part it cannot compile (a
condition, position or heading model, flag or assignment it does not know, a ``mirror`` chain
that loops, a condition of more than MAX_NODES predicates), so the caller keeps the
reference. Every kernel takes ``ti, tf`` first and plain numbers after, so it can be called
from other numba-compiled code (two arrays, not a tuple of them: numba pays reference counts
per array per call). Names stay on the Python side: ``PlanTables.strategies``,
``formations``, ``roles``, ``sub_roles``, ``assignments`` are tuples whose positions are the
codes the kernels answer with (``PlanTables.code(kind, name)``; -1 for a name the playbook
lacks, such as a brain's "GOALIE" in a playbook without one); ``state_code(name)`` gives a
game state's code, its index in ``playbook.situation.GAME_STATES``.

The situation, ``S`` below, is ``playbook.situation.Situation``'s fields in their order, as
numbers: ``ball_x, ball_y`` (float, m), ``game_state`` (int code), ``field_players`` (int; 0:
the playbook's full team, as ``resolve_situation``), ``goalie_active`` (bool),
``since_kickoff, ball_lost_for, game_time`` (float, s). It must be one ``Situation`` accepts
(finite ball and time, a known state, counts and durations >= 0): the kernels do not check.
``situation_numbers(situation)`` makes ``S`` from a ``Situation``.

Kernels (every answer bit-identical to the reference's):
  plan_strategy(ti, tf, field_players) -> strategy code       (``evaluate.choose_strategy``)
  plan_formation(ti, tf, *S, forced) -> formation code: ``forced`` when >= 0, else the one
      the conditions choose: ``LazyPlan.chosen`` (and ``.name`` unless forced)
  slot_count(ti, tf, formation, field_players) -> n           (``len(LazyPlan.roles)``)
  slot_role(ti, tf, formation, field_players, i) -> role code (``LazyPlan.roles[i]``)
  formation_assign(ti, tf, formation) -> assignment code      (``LazyPlan.assign``)
  formation_chase_time(ti, tf, formation) -> bool: chase_time (``Formation.on_ball``)
  formation_hold(ti, tf, formation) -> s                      (``LazyPlan.hold``)
  slot_target(ti, tf, formation, i, *S) -> (role, sub_role, x, y, heading): field slot
      ``i``'s target, the ball when ``i`` chases              (``LazyPlan.target(i)``)
  goalie_target(ti, tf, formation, *S) -> (role, sub_role, x, y, heading); role -1 (and
      zeros) when the goalie is inactive or the playbook has none (``.goalie_target()``)
  plan_targets(ti, tf, formation, *S, out) -> n: every field slot's ``slot_target`` into
      the rows of ``out`` (float64, at least ``PlanTables.max_slots`` x 5; codes as floats)
``CompiledPlaybook(pb)`` is a ``PlaybookSource`` (``plan(situation, formation=None)``) over
these kernels, for Python callers and the tests.

Layout. ``ti[:HEADER_INTS]``: H_DEFAULT_STRATEGY, H_MAX_FIELD_PLAYERS, H_SLOT_CAP (K),
H_CHASE_TIME (chase_time's assignment code), H_BY_PLAYERS (entries of by_players), then
O_<TABLE>: where each table starts (int tables in ``ti``, float tables in ``tf``).
``tf[:HEADER_FLOATS]``: the own goal box (F_BOX_X_MIN, F_BOX_Y_MIN, F_BOX_X_MAX,
F_BOX_Y_MAX), F_CLEARANCE (GOAL_BOX_CLEARANCE), F_HALF_LENGTH. Tables are row-major, one row
per item, of the widths below; -1 is "none"; a span is (start row, count):
  by_players [1]: strategy code for field players 0.. (-1: the default)
  strat_span, role_span [2]: each strategy's / role's span of ``choices``
  choices [3]: condition's first node, its root node, the formation / sub-role chosen
  cond_kind [1]: COND_* code; a condition's nodes are contiguous, children first
  cond_i [2]: ALL/ANY: span of ``cond_children``; NOT: child node; GAME_STATE: bit mask of
      state codes; FIELD_PLAYERS: min, max; GOALIE_ACTIVE / BALL_SIDE: 1 active / left
  cond_f [5] (tf): BALL_IN: x_min, y_min, x_max, y_max, margin; BALL_LOST_FOR /
      SINCE_KICKOFF_BELOW: seconds
  cond_children [1]: node indices
  form_i [3]: assignment code, goalie slot's role (-1: none), its pinned sub-role
  form_hold [1] (tf)
  form_slots [2 (K + 1)]: per formation, the span of ``slots`` for 0..K field players
      (``Formation.slots_for``; K and more: all)
  slots [2]: role, pinned sub-role (-1: the role's conditions choose)
  sub_i [5]: POS_* code, HEAD_* code, avoids the own goal box, mirrored (a ``mirror``
      chain's odd number of reflections, resolved to the model it ends at), the sample set
      or path of the position
  sub_f [7] (tf): POINT: x, y; BALL_OFFSET: dx, dy, x_min, y_min, x_max, y_max; [6]: the
      FIXED heading's angle
  samp_i [3]: span of ``samp_pts``, the set's triangulation (``tri_i`` row)
  samp_pts [4] (tf): sample ball x, y, target x, y (``Samples.effective``)
  tri_i [4]: span of ``tris``, span of ``edges``: ``Samples.triangulation``, the one the
      reference built, one row per triangulation object (a formation's team samples share)
  tris [3], edges [2]: sample indices within the set
  path_i [4]: span of ``legs``, number of waypoints, closed
  path_f [4] (tf): speed, total length, first waypoint x, y
  legs [5] (tf): from x, y, to x, y, length (lengths and total as ``path_point`` sums them)
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from coordination.fast import jit
from playbook import conditions as cond
from playbook import positions as pos
from playbook import runtime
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
MAX_NODES = 63  # predicates in one condition (its values are the bits of an int64)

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


# The int tables of ``ti`` and the float tables of ``tf``, in order (the module docstring);
# ``ti[O_<NAME>]`` is where table NAME starts.
_INT_TABLES = (
    "by_players", "strat_span", "role_span", "choices", "cond_kind", "cond_i",
    "cond_children", "form_i", "form_slots", "slots", "sub_i", "samp_i", "tri_i", "tris",
    "edges", "path_i",
)  # fmt: skip
_FLOAT_TABLES = ("cond_f", "form_hold", "sub_f", "samp_pts", "path_f", "legs")

H_DEFAULT_STRATEGY = 0
H_MAX_FIELD_PLAYERS = 1
H_SLOT_CAP = 2
H_CHASE_TIME = 3
H_BY_PLAYERS = 4  # how many entries by_players has
O_BY_PLAYERS = 5
O_STRAT_SPAN = 6
O_ROLE_SPAN = 7
O_CHOICES = 8
O_COND_KIND = 9
O_COND_I = 10
O_COND_CHILDREN = 11
O_FORM_I = 12
O_FORM_SLOTS = 13
O_SLOTS = 14
O_SUB_I = 15
O_SAMP_I = 16
O_TRI_I = 17
O_TRIS = 18
O_EDGES = 19
O_PATH_I = 20
O_COND_F = 21
O_FORM_HOLD = 22
O_SUB_F = 23
O_SAMP_PTS = 24
O_PATH_F = 25
O_LEGS = 26
HEADER_INTS = 27

F_BOX_X_MIN = 0
F_BOX_Y_MIN = 1
F_BOX_X_MAX = 2
F_BOX_Y_MAX = 3
F_CLEARANCE = 4
F_HALF_LENGTH = 5
HEADER_FLOATS = 6


@dataclass(frozen=True, eq=False)
class PlanTables:
    """A compiled playbook: ``ints`` and ``floats`` for the kernels (``ti``, ``tf``), and the
    name tables of their codes. Compared by identity (the arrays have no single truth)."""

    ints: np.ndarray
    floats: np.ndarray
    strategies: tuple[str, ...]
    formations: tuple[str, ...]
    roles: tuple[str, ...]
    sub_roles: tuple[str, ...]
    assignments: tuple[str, ...]
    goalie_number: int | None = field(default=None)

    @property
    def max_slots(self) -> int:
        """The most field slots any formation has, whatever the number of players."""
        cap = int(self.ints[H_SLOT_CAP])
        spans = self.ints[self.ints[O_FORM_SLOTS] :][: 2 * (cap + 1) * len(self.formations)]
        return int(spans[1::2].max(initial=0))

    def code(self, kind: str, name: str) -> int:
        """The code of ``name`` among ``kind`` ('strategies', 'formations', 'roles',
        'sub_roles', 'assignments'); -1 for a name the playbook does not have."""
        names = getattr(self, kind)
        return names.index(name) if name in names else -1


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
            if root - first >= MAX_NODES:
                raise PlanCompileError(
                    f"{where}[{k}]: a condition of {root - first + 1} predicates; "
                    f"at most {MAX_NODES} compile"
                )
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
        if of not in pb.sub_roles:
            raise PlanCompileError(f"sub_roles.{name}: mirror of unknown sub-role {of!r}")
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


def _flat(tables, names, dtype, header: list, offset: int) -> np.ndarray:
    """``header`` followed by every table of ``names`` flattened; each table's start is
    appended to ``header`` first."""
    parts = []
    at = offset
    for name in names:
        a = np.asarray(tables[name], dtype=dtype).reshape(-1)
        header.append(at)
        parts.append(a)
        at += a.size
    return np.concatenate(parts) if parts else np.zeros(0, dtype)


def compile_playbook(pb: Playbook) -> PlanTables:
    """The flat tables of ``pb`` (see the module docstring); PlanCompileError naming the part
    it cannot compile."""
    dangling = pb.check_references()
    if dangling:
        raise PlanCompileError(f"{pb.name}: {dangling[0]}")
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
    default, chase_time = b.strategies.index(pb.default_strategy), b.assignments.index("chase_time")
    ints = dict(
        by_players=by_players, strat_span=strat_span, role_span=role_span, choices=b.choices,
        cond_kind=b.cond_kind, cond_i=b.cond_i, cond_children=b.cond_children, form_i=form_i,
        form_slots=spans, slots=b.slots, sub_i=[r[0] for r in sub_rows], samp_i=b.samp_i,
        tri_i=b.tri_i, tris=b.tris, edges=b.edges, path_i=b.path_i,
    )  # fmt: skip
    floats = dict(
        cond_f=b.cond_f, form_hold=hold, sub_f=[r[1] for r in sub_rows], samp_pts=b.samp_pts,
        path_f=b.path_f, legs=b.legs,
    )  # fmt: skip
    header = [default, pb.max_field_players, cap, chase_time, len(by_players)]
    box = pb.field.region("own_goal_box")
    fhead = [box.x_min, box.y_min, box.x_max, box.y_max, pos.GOAL_BOX_CLEARANCE]
    fhead.append(pb.field.half_length)
    int_body = _flat(ints, _INT_TABLES, np.int64, header, HEADER_INTS)
    float_body = _flat(floats, _FLOAT_TABLES, np.float64, header, HEADER_FLOATS)
    ti = np.ascontiguousarray(np.concatenate([np.array(header, np.int64), int_body]))
    tf = np.ascontiguousarray(np.concatenate([np.array(fhead, np.float64), float_body]))
    goalie_number = pb.goalie_number if pb.goalie is not None else None
    return PlanTables(
        ti, tf, b.strategies, b.formations, b.roles, b.sub_roles, b.assignments, goalie_number
    )


# ---------------------------------------------------------------- kernels: choices
# Every kernel takes the two flat tables first; ``ti[O_X]`` is where table X starts. A numba
# function that takes arrays pays for their reference counts on every call (some 25 ns for
# the pair), so the helpers called per predicate or per number take scalars.


_in_rect = jit(runtime.in_rect)  # the reference's own, compiled


@jit
def _resolve(field_players, max_field_players):
    """``evaluate.resolve_situation``: 0 asks for the full team."""
    return max_field_players if field_players == 0 else field_players


@jit
def _leaf(
    k, i0, i1, f0, f1, f2, f3, f4, bx, by, state, fp, goalie_active, since_kickoff, lost_for
):  # fmt: skip
    """Whether a leaf predicate of kind ``k`` (its ints i0, i1 and floats f0..f4) holds:
    ``playbook.conditions``' ``holds``."""
    if k == COND_ALWAYS:
        return True
    if k == COND_BALL_IN:
        return _in_rect(bx, by, f0, f1, f2, f3, f4)
    if k == COND_BALL_SIDE:
        return (by >= 0.0) == (i0 == 1)
    if k == COND_BALL_LOST_FOR:
        return lost_for >= f0
    if k == COND_SINCE_KICKOFF_BELOW:
        return since_kickoff < f0
    if k == COND_GAME_STATE:
        return (i0 >> state) & 1 == 1
    if k == COND_FIELD_PLAYERS:
        return i0 <= fp <= i1
    # COND_GOALIE_ACTIVE
    return goalie_active == (i0 == 1)


@jit
def _choose(ti, tf, span, bx, by, state, fp, goalie_active, since_kickoff, lost_for):
    """The code ``model.first_holding`` chooses from the choices at ``ti[span]`` (start,
    count): the first whose condition holds, else the last. A condition's nodes are
    evaluated in order, children first, each once (the predicates are pure, so this equals
    the reference's short cut); node ``j``'s value is bit ``j - first`` of ``val``."""
    start, count = ti[span], ti[span + 1]
    at, kinds, cis, cfs = ti[O_CHOICES], ti[O_COND_KIND], ti[O_COND_I], ti[O_COND_F]
    kids = ti[O_COND_CHILDREN]
    for c in range(at + 3 * start, at + 3 * (start + count), 3):
        first, root = ti[c], ti[c + 1]
        val = 0
        for j in range(first, root + 1):
            k = ti[kinds + j]
            ci = cis + 2 * j
            if k == COND_ALL or k == COND_ANY:
                v = k == COND_ALL
                for n in range(kids + ti[ci], kids + ti[ci] + ti[ci + 1]):
                    if ((val >> (ti[n] - first)) & 1 == 1) != v:
                        v = not v
                        break
            elif k == COND_NOT:
                v = (val >> (ti[ci] - first)) & 1 == 0
            else:
                cf = cfs + 5 * j
                v = _leaf(
                    k, ti[ci], ti[ci + 1], tf[cf], tf[cf + 1], tf[cf + 2], tf[cf + 3],
                    tf[cf + 4], bx, by, state, fp, goalie_active, since_kickoff, lost_for,
                )  # fmt: skip
            if v:
                val |= 1 << (j - first)
        if (val >> (root - first)) & 1 == 1:
            return ti[c + 2]
    return ti[at + 3 * (start + count - 1) + 2]


@jit
def plan_strategy(ti, tf, field_players):
    """The strategy's code; mirrors ``playbook.evaluate.choose_strategy`` (with
    ``resolve_situation``)."""
    fp = _resolve(field_players, ti[H_MAX_FIELD_PLAYERS])
    if fp < ti[H_BY_PLAYERS] and ti[ti[O_BY_PLAYERS] + fp] >= 0:
        return ti[ti[O_BY_PLAYERS] + fp]
    return ti[H_DEFAULT_STRATEGY]


@jit
def plan_formation(
    ti, tf, ball_x, ball_y, game_state, field_players, goalie_active, since_kickoff,
    ball_lost_for, game_time, forced,
):  # fmt: skip
    """The formation in force: ``forced`` when >= 0, else the one the strategy's conditions
    choose; mirrors ``playbook.evaluate.LazyPlan``'s ``name`` / ``chosen``."""
    if forced >= 0:
        return forced
    fp = _resolve(field_players, ti[H_MAX_FIELD_PLAYERS])
    strategy = ti[H_DEFAULT_STRATEGY]
    if fp < ti[H_BY_PLAYERS] and ti[ti[O_BY_PLAYERS] + fp] >= 0:
        strategy = ti[ti[O_BY_PLAYERS] + fp]
    span = ti[O_STRAT_SPAN] + 2 * strategy
    return _choose(
        ti, tf, span, ball_x, ball_y, game_state, fp, goalie_active, since_kickoff, ball_lost_for
    )


@jit
def _slots_at(formation, fp, cap, form_slots):
    """Where in ``ti`` the (start, count) of the formation's slots for ``fp`` players is."""
    return form_slots + 2 * (formation * (cap + 1) + (fp if fp < cap else cap))


@jit
def slot_count(ti, tf, formation, field_players):
    """The number of field slots; mirrors ``len(LazyPlan.slots)`` (``Formation.slots_for``)."""
    fp = _resolve(field_players, ti[H_MAX_FIELD_PLAYERS])
    return ti[_slots_at(formation, fp, ti[H_SLOT_CAP], ti[O_FORM_SLOTS]) + 1]


@jit
def slot_role(ti, tf, formation, field_players, i):
    """Field slot ``i``'s role code; mirrors ``LazyPlan.roles[i]``."""
    fp = _resolve(field_players, ti[H_MAX_FIELD_PLAYERS])
    first = ti[_slots_at(formation, fp, ti[H_SLOT_CAP], ti[O_FORM_SLOTS])]
    return ti[ti[O_SLOTS] + 2 * (first + i)]


@jit
def formation_assign(ti, tf, formation):
    """The formation's assignment code (``PlanTables.assignments``); ``LazyPlan.assign``."""
    return ti[ti[O_FORM_I] + 3 * formation]


@jit
def formation_chase_time(ti, tf, formation):
    """Whether the formation assigns by chase time (its slot 0 plays the ball)."""
    return ti[ti[O_FORM_I] + 3 * formation] == ti[H_CHASE_TIME]


@jit
def formation_hold(ti, tf, formation):
    """The formation's kick-off hold, s; ``LazyPlan.hold``."""
    return tf[ti[O_FORM_HOLD] + formation]


# ---------------------------------------------------------------- kernels: targets

# The reference's own functions, compiled (they call no other function of it).
_clip = jit(runtime.clip)
_heading_to = jit(runtime.heading_to)
_push_out = jit(runtime.push_out_of_rect)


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
def _interpolate(ti, tf, sample_set, px, py):
    """``playbook.runtime.interpolate`` over sample set ``sample_set``; a sample's ball is at
    ``tf[p + 4 * i]``, its target 2 further."""
    row = ti[O_SAMP_I] + 3 * sample_set
    p = ti[O_SAMP_PTS] + 4 * ti[row]
    tri = ti[O_TRI_I] + 4 * ti[row + 2]
    t0, nt, e0, ne = ti[tri], ti[tri + 1], ti[tri + 2], ti[tri + 3]
    for r in range(ti[O_TRIS] + 3 * t0, ti[O_TRIS] + 3 * (t0 + nt), 3):
        i, j, k = p + 4 * ti[r], p + 4 * ti[r + 1], p + 4 * ti[r + 2]
        ax, ay = tf[i], tf[i + 1]
        bx, by = tf[j], tf[j + 1]
        cx, cy = tf[k], tf[k + 1]
        det = (by - cy) * (ax - cx) + (cx - bx) * (ay - cy)
        if abs(det) <= _EPS:
            continue
        w1 = ((by - cy) * (px - cx) + (cx - bx) * (py - cy)) / det
        w2 = ((cy - ay) * (px - cx) + (ax - cx) * (py - cy)) / det
        w3 = 1.0 - w1 - w2
        if w1 >= -1e-12 and w2 >= -1e-12 and w3 >= -1e-12:
            tx = w1 * tf[i + 2] + w2 * tf[j + 2] + w3 * tf[k + 2]
            ty = w1 * tf[i + 3] + w2 * tf[j + 3] + w3 * tf[k + 3]
            return (tx, ty)
    if ne == 0:
        return (tf[p + 2], tf[p + 3])
    best_t, best_d, best_e = 0.0, math.inf, ti[O_EDGES] + 2 * e0
    for e in range(ti[O_EDGES] + 2 * e0, ti[O_EDGES] + 2 * (e0 + ne), 2):
        a, b = p + 4 * ti[e], p + 4 * ti[e + 1]
        s, d = _nearest_on_segment(px, py, tf[a], tf[a + 1], tf[b], tf[b + 1])
        if d < best_d - 1e-15:
            best_t, best_d, best_e = s, d, e
    a, b = p + 4 * ti[best_e], p + 4 * ti[best_e + 1]
    return (
        tf[a + 2] + best_t * (tf[b + 2] - tf[a + 2]),
        tf[a + 3] + best_t * (tf[b + 3] - tf[a + 3]),
    )


@jit
def _path_point(ti, tf, path, time):
    """``playbook.runtime.path_point`` of path ``path``."""
    pi, pf = ti[O_PATH_I] + 4 * path, ti[O_PATH_F] + 4 * path
    speed, total = tf[pf], tf[pf + 1]
    if ti[pi + 2] == 1 or speed <= 0.0 or total <= _EPS:
        return (tf[pf + 2], tf[pf + 3])
    closed = ti[pi + 3] == 1
    elapsed = time
    if 0.0 > elapsed:  # max(time, 0.0), which keeps time unless 0.0 is larger
        elapsed = 0.0
    s = (elapsed * speed) % (total if closed else 2.0 * total)
    if s > total:
        s = 2.0 * total - s
    first = ti[O_LEGS] + 5 * ti[pi]
    last = first + 5 * (ti[pi + 1] - 1)
    for g in range(first, last + 5, 5):
        length = tf[g + 4]
        if s <= length:
            u = 0.0 if length <= _EPS else s / length
            return (tf[g] + u * (tf[g + 2] - tf[g]), tf[g + 1] + u * (tf[g + 3] - tf[g + 1]))
        s -= length
    return (tf[last + 2], tf[last + 3])


@jit
def _target(ti, tf, role, sub, bx, by, game_time, on_ball):
    """``playbook.runtime.slot_target`` of sub-role ``sub``: (role, sub_role, x, y,
    heading); its position model's answer unless ``on_ball``."""
    si, f = ti[O_SUB_I] + 5 * sub, ti[O_SUB_F] + 7 * sub
    if on_ball:
        x, y = bx, by
    else:
        kind, flips = ti[si], ti[si + 3]
        qy = -by if flips == 1 else by  # a mirror: the reflected ball, the answer reflected
        if kind == POS_POINT:
            x, y = tf[f], tf[f + 1]
        elif kind == POS_BALL_OFFSET:
            x, y = (
                _clip(bx + tf[f], tf[f + 2], tf[f + 4]),
                _clip(qy + tf[f + 1], tf[f + 3], tf[f + 5]),
            )
        elif kind == POS_SAMPLES:
            x, y = _interpolate(ti, tf, ti[si + 4], bx, qy)
        else:
            x, y = _path_point(ti, tf, ti[si + 4], game_time)
        if flips == 1:
            y = -y
    if ti[si + 2] == 1:
        x, y = _push_out(
            x, y, tf[F_BOX_X_MIN], tf[F_BOX_Y_MIN], tf[F_BOX_X_MAX], tf[F_BOX_Y_MAX],
            tf[F_CLEARANCE],
        )  # fmt: skip
    hk, half_length = ti[si + 1], tf[F_HALF_LENGTH]
    if hk == HEAD_FIXED:
        h = tf[f + 6]
    elif hk == HEAD_FACE_OPPONENT_GOAL:
        h = _heading_to(x, y, half_length, 0.0, 0.0)
    else:
        # The fallback (toward their goal) worked out only when it is the answer: the target
        # on the ball (a NaN from NaN inputs stays the answer, as atan2's).
        h = _heading_to(x, y, bx, by, math.nan)
        if math.isnan(h) and abs(bx - x) < 1e-9 and abs(by - y) < 1e-9:
            h = _heading_to(x, y, half_length, 0.0, 0.0)
    return (role, sub, x, y, h)


@jit
def slot_target(
    ti, tf, formation, i, ball_x, ball_y, game_state, field_players, goalie_active,
    since_kickoff, ball_lost_for, game_time,
):  # fmt: skip
    """(role, sub_role, x, y, heading) of field slot ``i``; mirrors
    ``playbook.evaluate.LazyPlan.target(i)`` (the chaser's target is the ball)."""
    fp = _resolve(field_players, ti[H_MAX_FIELD_PLAYERS])
    first = ti[_slots_at(formation, fp, ti[H_SLOT_CAP], ti[O_FORM_SLOTS])]
    slot = ti[O_SLOTS] + 2 * (first + i)
    role, sub = ti[slot], ti[slot + 1]
    if sub < 0:
        span = ti[O_ROLE_SPAN] + 2 * role
        sub = _choose(
            ti, tf, span, ball_x, ball_y, game_state, fp, goalie_active, since_kickoff,
            ball_lost_for,
        )  # fmt: skip
    on_ball = i == 0 and ti[ti[O_FORM_I] + 3 * formation] == ti[H_CHASE_TIME]
    return _target(ti, tf, role, sub, ball_x, ball_y, game_time, on_ball)


@jit
def goalie_target(
    ti, tf, formation, ball_x, ball_y, game_state, field_players, goalie_active,
    since_kickoff, ball_lost_for, game_time,
):  # fmt: skip
    """(role, sub_role, x, y, heading) of the goalie, role -1 when there is none or it is
    not active; mirrors ``playbook.evaluate.LazyPlan.goalie_target()``."""
    row = ti[O_FORM_I] + 3 * formation
    role, sub = ti[row + 1], ti[row + 2]
    if role < 0 or not goalie_active:
        return (-1, -1, 0.0, 0.0, 0.0)
    if sub < 0:
        fp = _resolve(field_players, ti[H_MAX_FIELD_PLAYERS])
        span = ti[O_ROLE_SPAN] + 2 * role
        sub = _choose(
            ti, tf, span, ball_x, ball_y, game_state, fp, goalie_active, since_kickoff,
            ball_lost_for,
        )  # fmt: skip
    return _target(ti, tf, role, sub, ball_x, ball_y, game_time, False)


@jit
def plan_targets(
    ti, tf, formation, ball_x, ball_y, game_state, field_players, goalie_active,
    since_kickoff, ball_lost_for, game_time, out,
):  # fmt: skip
    """Every field slot's target into ``out`` (float64, n x 5 or more): row i is
    ``slot_target(ti, tf, formation, i, *S)`` with the codes as floats; returns n, the slot
    count, and writes nothing when ``out`` has fewer than n rows (``PlanTables.max_slots``
    rows always do). Mirrors ``[LazyPlan.target(i) for i in range(len(LazyPlan.roles))]``."""
    n = slot_count(ti, tf, formation, field_players)
    if out.shape[0] < n or out.shape[1] < 5:
        return n
    for i in range(n):
        role, sub, x, y, h = slot_target(
            ti, tf, formation, i, ball_x, ball_y, game_state, field_players, goalie_active,
            since_kickoff, ball_lost_for, game_time,
        )  # fmt: skip
        out[i, 0], out[i, 1], out[i, 2], out[i, 3], out[i, 4] = role, sub, x, y, h
    return n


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
        ti, tf = tables.ints, tables.floats
        self._tables, self._s = tables, s
        self.formation = plan_formation(ti, tf, *s, formation)
        self._chosen = self.formation if formation < 0 else -1
        f = self.formation
        self.name = tables.formations[f]
        self.assign = tables.assignments[formation_assign(ti, tf, f)]
        self.hold = float(formation_hold(ti, tf, f))
        n = slot_count(ti, tf, f, s[3])
        self.roles = tuple(tables.roles[slot_role(ti, tf, f, s[3], i)] for i in range(n))

    @property
    def chosen(self) -> str:
        if self._chosen < 0:
            self._chosen = plan_formation(self._tables.ints, self._tables.floats, *self._s, -1)
        return self._tables.formations[self._chosen]

    def _named(self, answer) -> CompiledTarget:
        role, sub, x, y, h = answer
        return CompiledTarget(
            self._tables.roles[role], self._tables.sub_roles[sub], float(x), float(y), float(h)
        )

    def target(self, i: int) -> CompiledTarget:
        if not 0 <= i < len(self.roles):
            raise IndexError(f"slot {i} of {len(self.roles)}")
        return self._named(
            slot_target(self._tables.ints, self._tables.floats, self.formation, i, *self._s)
        )

    def goalie_target(self) -> CompiledTarget | None:
        answer = goalie_target(self._tables.ints, self._tables.floats, self.formation, *self._s)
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
