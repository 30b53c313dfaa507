"""The compiled all-chase opponent (``coordination.sim.fast.opponents``) against the reference
``BrainController`` over ``SimpleBrain``: the same outputs to the bit, on random inputs of
every state and on every frame of every shipped scenario with a simple team."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from coordination.brain import GameInfo, Perceived
from coordination.sim.controller import BrainController, Inputs, TeamDecoder
from coordination.sim.fast.opponents import FastSimpleController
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
    """numpy's scalars as Python's (``NBPLAYBOOK_NO_JIT=1`` runs the kernel on numpy)."""
    if isinstance(v, tuple):
        return tuple(map(_py, v))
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
    """The match (fast path) plays the compiled opponent; each of its steps is replayed
    through the reference controller of the same robot."""
    import coordination.sim.fast as sim_fast
    from coordination.sim.match import Match

    monkeypatch.setattr(sim_fast, "ENABLED", True)  # with NBPLAYBOOK_NO_JIT=1 too (as Python)

    sc = load(ROOT / "scenarios" / f"{name}.yaml").with_minutes(SECONDS / 60.0)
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
