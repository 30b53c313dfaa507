"""Matches whose robots ask the compiled plan (CompiledPlaybook) instead of the library's
LazyPlan, frame by frame against the same match on LazyPlan: every shipped scenario, 20 s of
game, every robot's decision and pose the same at every decision frame."""

from pathlib import Path

import pytest

from coordination.brain import PlaybookBrain
from coordination.fast.plan import CompiledPlaybook
from coordination.sim import scenario as scenarios
from coordination.sim.controller import BrainController
from coordination.sim.match import Match, team_brain_config
from coordination.sim.reference import reference_path
from coordination.sim.skills import SIM_SKILLS

ROOT = Path(__file__).resolve().parents[3]
SCENARIOS = sorted((ROOT / "scenarios").glob("*.yaml"))
SECONDS = 20.0


def _compiled_controllers(sc):
    sources = {}

    def factory(team, number):
        spec = sc.teams[team]
        source = sources.setdefault(team, CompiledPlaybook(spec.playbook))
        brain = PlaybookBrain(team, number, source, team_brain_config(spec), skills=SIM_SKILLS)
        return BrainController(brain)

    return {
        (t, n): factory for t, spec in enumerate(sc.teams) if spec.policy == "playbook"
        for n in spec.players
    }  # fmt: skip


def _frames(sc, controllers=None):
    match = Match(sc, controllers=controllers)
    match.reset()
    out = []
    while not match.step():
        snap = match.snapshot()
        out.append((tuple(match.decisions), [r.pose for r in snap.robots], snap.ball))
    return out


@pytest.mark.slow
@pytest.mark.parametrize("path", SCENARIOS, ids=lambda p: p.stem)
def test_a_match_on_the_compiled_plan_is_the_same_match(path):
    sc = scenarios.load(path).with_minutes(SECONDS / 60.0)
    controllers = _compiled_controllers(sc)
    assert controllers
    # Both on the reference path, so that the plan is the one difference: left to itself the
    # match would give its robots the compiled brain, which asks the compiled plan too.
    with reference_path():
        compiled, reference = _frames(sc, controllers), _frames(sc)
    assert len(compiled) == len(reference) > 0
    for frame, (a, b) in enumerate(zip(compiled, reference, strict=True)):
        assert a == b, f"{path.stem}, frame {frame}"
