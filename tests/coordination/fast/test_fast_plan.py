"""The compiled plan (coordination.fast.plan) against the reference, LazyPlan through
LibraryPlaybook: every shipped playbook, thousands of seeded random situations, every slot,
chosen and forced formations, every float bit for bit."""

from __future__ import annotations

import math
import struct
from dataclasses import dataclass, replace
from pathlib import Path
from typing import ClassVar

import numpy as np
import pytest

from coordination.brain.plan import LibraryPlaybook
from coordination.fast import jit
from coordination.fast.plan import (
    CompiledPlaybook,
    PlanCompileError,
    compile_playbook,
    goalie_target,
    plan_formation,
    plan_targets,
    situation_numbers,
    slot_count,
    slot_target,
)
from playbook import conditions as cond
from playbook import io
from playbook import positions as pos
from playbook.commands.import_helios import full_playbook
from playbook.io.helios import parse, to_sub_roles
from playbook.model import FormationChoice, Role, Strategy, SubRole, SubRoleChoice
from playbook.shipped import shipped_files
from playbook.situation import GAME_STATES, Situation

ROOT = Path(__file__).resolve().parents[3]
HELIOS_JSON = ROOT / "strategies" / "helios" / "five-a-side.json"
SITUATIONS = 2000


def _helios_import():
    """The shipped HELIOS formation imported as ``samples`` sub-roles (import-helios --full)."""
    formation = parse(HELIOS_JSON)
    pb = io.load(ROOT / "strategies" / "helios" / "five-a-side.yaml")
    subs = to_sub_roles(formation, pb.field, [1, 2, 3, 4, 5], None)
    return full_playbook(subs, pb.field, str(HELIOS_JSON))


def _synthetic():
    """spl7 rebuilt to use every condition and position model (and their corner cases) that
    no shipped playbook uses: All / Any / Not (empty ones too), goalie_active,
    field_players, open, one-point, still and zero-length-leg paths, collinear, one-point
    and mirrored samples, mirror chains of two and three, a fixed heading, a point pushed out
    of the own goal box."""
    pb = io.load(ROOT / "strategies" / "spl7.yaml")
    box = pb.field.region("own_goal_box")
    inside = ((box.x_min + box.x_max) / 2.0, box.y_max - (box.x_max - box.x_min) / 2.0)
    line = (pos.Sample((-1.0, -1.0), (-2.0, 0.5)), pos.Sample((1.0, 1.0), (0.0, 1.5)),
            pos.Sample((0.0, 0.0), (-1.0, 1.0)))  # fmt: skip
    corner = (pos.Sample((0.0, 0.5), (-1.0, 0.5)), pos.Sample((2.0, 2.0), (1.0, 1.5)),
              pos.Sample((-2.0, 1.0), (-3.0, 1.0)), pos.Sample((1.0, -0.5), (0.0, -0.2)))  # fmt: skip
    models = {
        "SEARCH_LEFT_BACK": pos.Path(((-1.0, 1.0), (1.0, 1.5), (2.0, -0.5)), 0.4, False),
        "SEARCH_LEFT_FRONT": pos.Path(((1.5, 1.0),), 0.3),
        "SEARCH_CENTRE": pos.Path(((0.5, 0.0), (1.0, 0.0)), 0.0),
        "SEARCH_ROAM": pos.Path(((2.5, 1.2), (2.5, 1.2), (3.8, -1.2)), 0.3),
        "MIDFIELD_WAIT": pos.Samples(line),
        "GOALBOX_SUPPORT": pos.Samples((pos.Sample((0.0, 0.0), (-2.0, 0.3)),)),
        "GOALBOX_LEFT_OUTLET": pos.Samples(corner, mirror_y=True),
        "RIGHT_DEEP_BACK": pos.Mirror("RIGHT_BACK"),
        "KICKOFF_SUPPORT": pos.FixedPoint(inside),
    }
    subs = {n: replace(s, position=models.get(n, s.position)) for n, s in pb.sub_roles.items()}
    subs["KICKOFF_SUPPORT"] = replace(
        subs["KICKOFF_SUPPORT"], heading=pos.FixedHeading(2.5), flags=frozenset(_AVOID)
    )
    lost, lit = cond.BallLostFor(3.0), cond.GameStateIs(("PLAYING",))
    odd = Strategy("sOdd", (
        FormationChoice("Finder", cond.Any(())),
        FormationChoice("Goalbox", cond.All((cond.GoalieActive(False), cond.Any((
            cond.BallSide("right"), cond.FieldPlayers(2, 3)))))),
        FormationChoice("Backline", cond.Not(cond.Any((lit, lost)))),
        FormationChoice("Finder", cond.All((lost, cond.Not(cond.Not(lit))))),
        FormationChoice("Normal", cond.All((cond.Not(cond.BallInRect(-1.0, -1.0, 1.0, 1.0)),
                                            cond.SinceKickoffBelow(5.0)))),
        FormationChoice("KickoffPlay", cond.All(())),
    ))  # fmt: skip
    chaser = Role("CHASER", (
        SubRoleChoice("CHASE_AROUND_BOX", cond.All((
            cond.BallIn("own_goal_box", 0.5), cond.Not(cond.GoalieActive(True))))),
        SubRoleChoice("CHASE_NORMAL", cond.Any((
            cond.FieldPlayers(1, 3), cond.GameStateIs(("PLAYING", "READY"))))),
        SubRoleChoice("KICKOFF_CENTRE"),
    ))  # fmt: skip
    out = replace(
        pb, sub_roles=subs, strategies={**pb.strategies, "sOdd": odd},
        roles={**pb.roles, "CHASER": chaser}, default_strategy="sOdd",
    )  # fmt: skip
    assert out.check_references() == []
    return out


_AVOID = ("avoid_own_goal_box",)


def _playbooks():
    out = {p.stem: io.load(p) for p in shipped_files("strategies")}
    out["synthetic"] = _synthetic()
    out["helios-five-a-side"] = io.load(ROOT / "strategies" / "helios" / "five-a-side.yaml")
    out["helios-import"] = _helios_import()
    return out


PLAYBOOKS = _playbooks()


def test_every_shipped_playbook_is_here():
    assert {"spl7", "nbites2008", "defensive"} <= set(PLAYBOOKS)


def _walk(c, out):
    out.append(c)
    for item in getattr(c, "items", ()):
        _walk(item, out)
    if isinstance(c, cond.Not):
        _walk(c.item, out)
    return out


def _conditions(pb):
    found = []
    for s in pb.strategies.values():
        for ch in s.formations:
            _walk(ch.when, found)
    for r in pb.roles.values():
        for ch in r.sub_roles:
            _walk(ch.when, found)
    return found


def _edges(pb):
    """Ball coordinates and durations where a condition or a sample changes: ties."""
    xs, ys, secs = [0.0, -0.0], [0.0, -0.0], [0.0]
    for c in _conditions(pb):
        if isinstance(c, (cond.BallIn, cond.BallInRect)):
            r = c.rect(pb.field) if isinstance(c, cond.BallIn) else c
            m = getattr(c, "margin", 0.0)
            xs += [r.x_min - m, r.x_max + m]
            ys += [r.y_min - m, r.y_max + m]
        if isinstance(c, (cond.BallLostFor, cond.SinceKickoffBelow)):
            secs.append(float(c.seconds))
    for sub in pb.sub_roles.values():
        if isinstance(sub.position, pos.Samples):
            for s in sub.position.effective:
                xs.append(float(s.ball[0]))
                ys.append(float(s.ball[1]))
    box = pb.field.region("own_goal_box")
    xs += [box.x_min, box.x_max, box.x_max + pos.GOAL_BOX_CLEARANCE]
    ys += [box.y_min, box.y_max, box.y_max + pos.GOAL_BOX_CLEARANCE]
    return xs, ys, secs


def _situations(pb, n, seed):
    rng = np.random.default_rng(seed)
    xs, ys, secs = _edges(pb)
    hl, hw = pb.field.half_length, pb.field.half_width
    out = []
    for k in range(n):
        pick = rng.integers(4)
        if pick == 0:  # on a condition's or sample's edge, or the centre
            bx, by = float(rng.choice(xs)), float(rng.choice(ys))
        elif pick == 1:  # beyond the field
            bx, by = (float(v) for v in rng.uniform(-3.0, 3.0, 2) * (hl, hw))
        else:
            bx, by = (float(v) for v in rng.uniform(-1.1, 1.1, 2) * (hl, hw))
        lost = float(rng.choice([0.0, math.inf, float(rng.choice(secs)), rng.uniform(0, 12)]))
        kick = float(rng.choice([math.inf, float(rng.choice(secs)), rng.uniform(0, 20)]))
        gt = float(rng.choice([0.0, rng.uniform(-5.0, 700.0), rng.uniform(0, 1e5)]))
        state = GAME_STATES[k % len(GAME_STATES)]
        players = int(rng.choice([*range(8), 11, 40]))
        out.append(Situation(bx, by, state, players, bool(rng.integers(2)), kick, lost, gt))
    return out


def _bits(v):
    return struct.pack("<d", float(v))


def _same_target(a, b):
    if a is None or b is None:
        return a is None and b is None
    return (a.role, a.sub_role) == (b.role, b.sub_role) and all(
        _bits(getattr(a, k)) == _bits(getattr(b, k)) for k in ("x", "y", "heading")
    )


def _assert_same(fast, ref, where):
    got = (fast.name, fast.chosen, fast.assign, fast.hold, fast.roles)
    assert got == (ref.name, ref.chosen, ref.assign, ref.hold, ref.roles), where
    for i in range(len(ref.roles)):
        assert _same_target(fast.target(i), ref.target(i)), (where, i)
    assert _same_target(fast.goalie_target(), ref.goalie_target()), (where, "goalie")


@pytest.mark.parametrize("name", sorted(PLAYBOOKS))
def test_every_answer_is_the_reference(name):
    pb = PLAYBOOKS[name]
    fast, ref = CompiledPlaybook(pb), LibraryPlaybook(pb)
    assert fast.goalie_number == ref.goalie_number
    for k, s in enumerate(_situations(pb, SITUATIONS, seed=16)):
        _assert_same(fast.plan(s), ref.plan(s), (name, k, s))


@pytest.mark.parametrize("name", sorted(PLAYBOOKS))
def test_every_forced_formation_is_the_reference(name):
    pb = PLAYBOOKS[name]
    fast, ref = CompiledPlaybook(pb), LibraryPlaybook(pb)
    for k, s in enumerate(_situations(pb, SITUATIONS, seed=1016)):
        for f in pb.formations:
            _assert_same(fast.plan(s, formation=f), ref.plan(s, formation=f), (name, k, f, s))


@pytest.mark.parametrize("name", ["spl7", "synthetic", "defensive"])
def test_the_situations_reach_every_formation_and_sub_role(name):
    """The random situations are not all alike: between them, the conditions choose every
    formation a strategy lists and most sub-roles."""
    pb = PLAYBOOKS[name]
    ref = LibraryPlaybook(pb)
    formations, sub_roles = set(), set()
    for s in _situations(pb, SITUATIONS, seed=16):
        plan = ref.plan(s)
        formations.add(plan.chosen)
        sub_roles.update(plan.target(i).sub_role for i in range(len(plan.roles)))
    listed = {ch.formation for st in pb.strategies.values() for ch in st.formations}
    assert formations == listed
    assert len(sub_roles) >= 0.6 * len(pb.sub_roles)


@jit
def _all_targets(ti, tf, bx, by, state, fp, goalie, kick, lost, gt):
    """The kernels called from another compiled function, as the compiled brain calls them."""
    f = plan_formation(ti, tf, bx, by, state, fp, goalie, kick, lost, gt, -1)
    n = slot_count(ti, tf, f, fp)
    out = np.empty((n + 1, 3))
    for i in range(n):
        _r, _s, x, y, h = slot_target(ti, tf, f, i, bx, by, state, fp, goalie, kick, lost, gt)
        out[i, 0], out[i, 1], out[i, 2] = x, y, h
    _r, _s, x, y, h = goalie_target(ti, tf, f, bx, by, state, fp, goalie, kick, lost, gt)
    out[n, 0], out[n, 1], out[n, 2] = x, y, h
    return f, out


def test_the_kernels_run_inside_compiled_code():
    pb = PLAYBOOKS["spl7"]
    tables, ref = compile_playbook(pb), LibraryPlaybook(pb)
    for s in _situations(pb, 200, seed=7):
        f, out = _all_targets(tables.ints, tables.floats, *situation_numbers(s))
        plan = ref.plan(s)
        assert tables.formations[f] == plan.chosen
        got = [tuple(row) for row in out[: len(plan.roles)]]
        assert got == [(t.x, t.y, t.heading) for t in map(plan.target, range(len(plan.roles)))]
        g = plan.goalie_target()
        if g is not None:
            assert tuple(out[-1]) == (g.x, g.y, g.heading)


@pytest.mark.parametrize("name", sorted(PLAYBOOKS))
def test_every_slot_at_once_is_the_reference(name):
    pb = PLAYBOOKS[name]
    tables, ref = compile_playbook(pb), LibraryPlaybook(pb)
    ti, tf = tables.ints, tables.floats
    most = max(len(f.slots_for(n)) for f in pb.formations.values() for n in range(1, 12))
    assert tables.max_slots == most
    out = np.full((tables.max_slots, 5), np.nan)
    for s in _situations(pb, 300, seed=5):
        plan = ref.plan(s)
        f = tables.formations.index(plan.name)
        n = plan_targets(ti, tf, f, *situation_numbers(s), out)
        assert n == len(plan.roles)
        for i in range(n):
            t = plan.target(i)
            codes = (tables.roles.index(t.role), tables.sub_roles.index(t.sub_role))
            assert tuple(out[i]) == (*codes, t.x, t.y, t.heading)
    short = np.full((0, 5), np.nan)
    assert plan_targets(ti, tf, 0, *situation_numbers(Situation(0.0, 0.0)), short) > 0


@dataclass(frozen=True)
class Spiral:
    """A position model the compiled plan does not know."""

    kind: ClassVar[str] = "spiral"

    def position(self, ball, ctx):
        return ball


@dataclass(frozen=True)
class Sometimes:
    key: ClassVar[str] = "sometimes"

    def holds(self, situation, field):
        return True


@dataclass(frozen=True)
class FaceCorner:
    kind: ClassVar[str] = "face_corner"

    def heading(self, target, ball, field):
        return 1.0


def _with_sub_role(pb, name, **changes):
    subs = dict(pb.sub_roles)
    subs[name] = replace(subs[name], **changes)
    return replace(pb, sub_roles=subs)


def test_an_uncompilable_playbook_is_named():
    pb = PLAYBOOKS["spl7"]
    name = next(iter(pb.sub_roles))
    with pytest.raises(PlanCompileError, match=rf"sub_roles\.{name}: position model Spiral"):
        compile_playbook(_with_sub_role(pb, name, position=Spiral()))
    with pytest.raises(PlanCompileError, match=rf"sub_roles\.{name}: heading model FaceCorner"):
        compile_playbook(_with_sub_role(pb, name, heading=FaceCorner()))
    with pytest.raises(PlanCompileError, match=rf"sub_roles\.{name}: flag 'hover'"):
        compile_playbook(_with_sub_role(pb, name, flags=frozenset({"hover"})))
    strat = next(iter(pb.strategies.values()))
    choices = (FormationChoice(strat.formations[0].formation, cond.Not(Sometimes())),)
    odd = replace(pb, strategies={**pb.strategies, strat.name: Strategy(strat.name, choices)})
    with pytest.raises(PlanCompileError, match=rf"strategies\.{strat.name}.*Sometimes"):
        compile_playbook(odd)


def test_a_dangling_name_is_named():
    pb = PLAYBOOKS["spl7"]
    strat = next(iter(pb.strategies.values()))
    odd = Strategy(strat.name, (FormationChoice("Nowhere"),))
    with pytest.raises(PlanCompileError, match="unknown formation 'Nowhere'"):
        compile_playbook(replace(pb, strategies={**pb.strategies, strat.name: odd}))


def test_a_mirror_loop_is_named():
    pb = PLAYBOOKS["spl7"]
    a, b = list(pb.sub_roles)[:2]
    subs = dict(pb.sub_roles)
    subs[a] = SubRole(a, pos.Mirror(b))
    subs[b] = SubRole(b, pos.Mirror(a))
    with pytest.raises(PlanCompileError, match=rf"sub_roles\.{a}: mirror chain loops"):
        compile_playbook(replace(pb, sub_roles=subs))
    subs[b] = SubRole(b, pos.Mirror("NOBODY"))
    with pytest.raises(PlanCompileError, match=rf"sub_roles\.{a}: mirror of unknown sub-role"):
        compile_playbook(replace(pb, sub_roles=subs))


def test_the_layout_constants_name_the_tables_in_order():
    from coordination.fast import plan

    names = plan._INT_TABLES + plan._FLOAT_TABLES
    assert [getattr(plan, f"O_{n.upper()}") for n in names] == list(
        range(plan.O_BY_PLAYERS, plan.O_BY_PLAYERS + len(names))
    )
    assert plan.HEADER_INTS == plan.O_BY_PLAYERS + len(names)
    tables = compile_playbook(PLAYBOOKS["spl7"])
    assert tables.ints.dtype == np.int64 and tables.floats.dtype == np.float64
    assert tables.code("roles", "GOALIE") == tables.roles.index("GOALIE")
    assert tables.code("roles", "NO_SUCH_ROLE") == -1
    assert tables.code("formations", "Normal") == tables.formations.index("Normal")
