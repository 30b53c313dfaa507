"""The compiled all-chase opponent (``coordination.sim.fast.opponents``) against the reference
``BrainController`` over ``SimpleBrain``: the same outputs to the bit, on random inputs of
every state and on every frame of every shipped scenario with a simple team; a team of them
decided in one compiled call (``SimpleBank``) against the same team stepped robot by robot."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest

from coordination.brain import Decision, GameInfo, Perceived
from coordination.sim.controller import BrainController, Inputs, TeamDecoder
from coordination.sim.fast.opponents import FastSimpleController, SimpleBank
from coordination.sim.opponents import SimpleBrain
from coordination.sim.scenario import load
from playbook.field import FIELDS, FieldGeometry

ROOT = Path(__file__).resolve().parents[4]
SIMPLE_SCENARIOS = sorted(
    p.stem for p in (ROOT / "scenarios").glob("*.yaml") if "policy: simple" in p.read_text()
)
SECONDS = 30.0
STATES = ("INITIAL", "READY", "SET", "PLAYING", "FINISHED")


def _py(v):
    """numpy's scalars as Python's (``NBPLAYBOOK_NO_JIT=1`` runs the kernel on numpy), in
    tuples, lists, dicts and decisions."""
    if isinstance(v, tuple | list):
        return tuple(map(_py, v))
    if isinstance(v, dict):
        return tuple((k, _py(x)) for k, x in v.items())
    if isinstance(v, Decision):
        return _py(dataclasses.astuple(v))
    return v.item() if isinstance(v, np.generic) else v


def same(a, b) -> bool:
    """Equal to the bit: ``repr`` tells -0.0 from 0.0, and a bool from a number."""
    return repr(_py(a)) == repr(_py(b))


def _plain(out):
    """An output as nested plain values: what must be the same, field by field."""
    d = out.decision
    return (out.target, out.velocity, out.kick, out.message,
            (d.target, d.role, d.sub_role, d.formation, d.chasing, d.kick, d.backup, d.ball,
             d.ball_lost_for, d.chase_time))  # fmt: skip


def _pair(number: int, field: FieldGeometry, team_size: int):
    ref = BrainController(SimpleBrain(1, number, field, team_size), TeamDecoder(1))
    fast = FastSimpleController(SimpleBrain(1, number, field, team_size), TeamDecoder(1))
    return ref, fast


def _random_inputs(rng: np.random.Generator, field: FieldGeometry) -> Inputs:
    hl, hw = field.half_length, field.half_width
    near = rng.random() < 0.3  # a ball near the centre spot or the goal boxes, often
    bx = rng.normal(0.0, 0.1) if near else rng.uniform(-hl - 0.5, hl + 0.5)
    by = rng.normal(0.0, 0.1) if near else rng.uniform(-hw - 0.5, hw + 0.5)
    if rng.random() < 0.15:
        bx = rng.choice([-hl + 0.3, -hl, -hl + 0.6])  # round the own goal box
    age = float(rng.choice([math.inf, 0.0, rng.uniform(0, 1.9), 2.0, rng.uniform(2.1, 9)]))
    pose = (rng.uniform(-hl, hl), rng.uniform(-hw, hw), rng.uniform(-math.pi, math.pi))
    if rng.random() < 0.3:  # at the ball, facing the far goal: kicks
        pose = (bx - rng.uniform(0.05, 0.3), by + rng.normal(0, 0.05), rng.normal(0, 0.3))
    p = Perceived(pose, (float(bx), float(by)), age, int(rng.integers(0, 5)), False)
    g = GameInfo(float(rng.uniform(0, 600)), str(rng.choice(STATES)),
                 float(rng.choice([rng.uniform(0, 12), 10.0, math.inf])), bool(rng.random() < 0.5),
                 frozenset({1, 2, 3}))  # fmt: skip
    return Inputs(p, (), g, bool(rng.random() < 0.5))


@pytest.mark.parametrize("field", list(FIELDS.values()), ids=list(FIELDS))
def test_random_inputs_give_the_references_outputs(field):
    rng = np.random.default_rng(16)
    pairs = {(n, size): _pair(n, field, size) for size in (1, 4, 5) for n in range(1, size + 1)}
    keys = list(pairs)
    seen = {"chasing": 0, "kick": 0, "goalie chasing": 0}
    for _ in range(5000):
        ref, fast = pairs[keys[int(rng.integers(len(keys)))]]
        inputs = _random_inputs(rng, field)
        want = ref.step(inputs)
        assert same(_plain(fast.step(inputs)), _plain(want)), inputs
        d = want.decision
        seen["chasing"] += d.chasing
        seen["kick"] += d.kick
        seen["goalie chasing"] += d.chasing and d.role == "GOALIE"
    assert min(seen.values()) >= 20, seen  # every branch met, not only the quiet ones


@pytest.mark.parametrize("name", SIMPLE_SCENARIOS)
def test_every_frame_of_a_shipped_scenario_gives_the_references_outputs(name, monkeypatch):
    """The match (fast path) plays the compiled opponent robot by robot (no bank: each
    ``step`` called); each of its steps is replayed through the reference controller of
    the same robot."""
    import coordination.sim.fast as sim_fast
    from coordination.sim.match import Match

    monkeypatch.setattr(sim_fast, "ENABLED", True)  # with NBPLAYBOOK_NO_JIT=1 too (as Python)

    sc = load(ROOT / "scenarios" / f"{name}.yaml").with_minutes(SECONDS / 60.0)
    _one_by_one(monkeypatch)
    match = Match(sc)
    match.reset()
    steps = 0
    refs = {}
    for i, c in enumerate(match.controllers):
        if isinstance(c, FastSimpleController):
            b = c.brain
            refs[i] = BrainController(SimpleBrain(b.team, b.number, b.field, b._team_size))
            fast_step, ref_step = c.step, refs[i].step

            def checked(inputs, fast_step=fast_step, ref_step=ref_step):
                nonlocal steps
                out = fast_step(inputs)
                assert same(_plain(out), _plain(ref_step(inputs))), inputs
                steps += 1
                return out

            c.step = checked
    assert refs, f"{name}: no compiled opponent on the fast path"
    match.run()
    assert steps > len(refs) * SECONDS * sc.match.decision_hz * 0.5


def _one_by_one(monkeypatch) -> None:
    """``FastFrame`` steps each simple opponent's controller, as a team without a bank."""
    from coordination.sim.fast.frame import FastFrame

    bank_of = FastFrame._bank_of

    def no_simple_bank(self, rows):
        got = bank_of(self, rows)
        return None if isinstance(got, SimpleBank) else got

    monkeypatch.setattr(FastFrame, "_bank_of", no_simple_bank)


def _played(name: str):
    """Every frame of ``name`` on the fast path (decisions, poses, ball, the metrics' chaser
    counts, each simple team's decoder counts), its simple teams decided by their bank
    (``banked``) or robot by robot; and how many frames a bank decided."""
    from coordination.sim.match import Match

    sc = load(ROOT / "scenarios" / f"{name}.yaml").with_minutes(SECONDS / 60.0)
    calls = 0
    decide = SimpleBank.decide

    def counted(*args):
        nonlocal calls
        calls += 1
        return decide(*args)

    match = Match(sc)
    match.reset()
    simple = [c for c in match.controllers if isinstance(c, FastSimpleController)]
    assert simple and all(isinstance(c.bank, SimpleBank) for c in simple)
    decoders = [c._decoder for c in simple]
    for c in simple:
        c.bank.decide = counted.__get__(c.bank)
    frames = []
    while not match.step():
        snap = match.snapshot()
        frames.append((tuple(match.decisions), [r.pose for r in snap.robots], snap.ball,
                       match.kicks, [dict(d.decoder._counts) for d in decoders]))  # fmt: skip
    report = match.report()
    del report["wall_seconds"], report["realtime_factor"]
    return frames, report, calls


@pytest.mark.parametrize("name", SIMPLE_SCENARIOS)
def test_a_simple_team_in_one_call_plays_the_frames_of_its_robots_stepped_one_by_one(
    name, monkeypatch
):
    import coordination.sim.fast as sim_fast

    monkeypatch.setattr(sim_fast, "ENABLED", True)  # with NBPLAYBOOK_NO_JIT=1 too (as Python)
    banked, report, calls = _played(name)
    _one_by_one(monkeypatch)
    alone, report_alone, calls_alone = _played(name)
    assert calls >= len(banked) > 0 and calls_alone == 0
    assert len(banked) == len(alone)
    for k, (a, b) in enumerate(zip(banked, alone, strict=True)):
        assert same(a, b), f"{name}: frame {k} differs"
    assert report == report_alone


def test_a_simple_team_bank_does_not_outlive_its_match(monkeypatch):
    import gc
    import weakref

    import coordination.sim.fast as sim_fast
    from coordination.sim.match import Match

    monkeypatch.setattr(sim_fast, "ENABLED", True)

    match = Match(load(ROOT / "scenarios" / "loss-30.yaml").with_minutes(0.05))
    match.reset()
    match.run()
    (bank,) = {
        id(c.bank): c.bank for c in match.controllers if isinstance(c, FastSimpleController)
    }.values()
    gone = weakref.ref(bank)
    del match, bank
    gc.collect()
    assert gone() is None
