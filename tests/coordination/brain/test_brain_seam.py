"""The brain asks its playbook only what ``PlaybookSource`` names: a source that offers
nothing more (as an adapter over the exported module would) plays the same match."""

from pathlib import Path

from coordination.brain import LibraryPlaybook, PlaybookBrain
from coordination.sim import scenario as scenarios
from coordination.sim.controller import BrainController
from coordination.sim.match import Match
from coordination.sim.skills import SIM_SKILLS

ROOT = Path(__file__).resolve().parents[3]


class Answer:
    """A plan answer with only the protocol's attributes, copied out of the library's."""

    __slots__ = ("name", "chosen", "assign", "hold", "roles", "_view")

    def __init__(self, view):
        self._view = view
        self.name, self.chosen, self.assign = view.name, view.chosen, view.assign
        self.hold, self.roles = view.hold, view.roles

    def target(self, i):
        return self._view.target(i)

    def goalie_target(self):
        return self._view.goalie_target()


class Narrow:
    """A playbook source with the field, the goalie's number and ``plan``, nothing else."""

    __slots__ = ("field", "goalie_number", "_lib", "calls")

    def __init__(self, pb):
        self._lib = LibraryPlaybook(pb)
        self.field, self.goalie_number = self._lib.field, self._lib.goalie_number
        self.calls = 0

    def plan(self, situation, formation=None):
        self.calls += 1
        return Answer(self._lib.plan(situation, formation))


def report(sc, controllers=None):
    m = Match(sc, controllers=controllers)
    m.reset()
    r = m.run()
    return {k: v for k, v in r.items() if k not in ("wall_seconds", "realtime_factor")}


def test_a_narrow_playbook_source_plays_the_same_match():
    sc = scenarios.load(ROOT / "scenarios" / "kickoff-play.yaml").with_minutes(0.4)
    sources = []

    def factory(team, number):
        spec = sc.teams[team]
        sources.append(Narrow(spec.playbook))
        brain = PlaybookBrain(team, number, sources[-1], spec.brain, skills=SIM_SKILLS)
        return BrainController(brain)

    narrow = report(sc, {(0, n): factory for n in sc.home.players})
    assert narrow == report(sc)
    assert sources and all(s.calls > 0 for s in sources)
