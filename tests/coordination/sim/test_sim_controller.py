"""The controller interface: the match hosts every robot through ``Controller.step`` alone,
with packets as bytes, so a caller can put its own controller on any robot."""

import math
from pathlib import Path

from coordination.brain import PlaybookBrain
from coordination.sim import scenario as scenarios
from coordination.sim.controller import BrainController, Inputs, Output
from coordination.sim.match import Match
from coordination.sim.skills import SIM_SKILLS

ROOT = Path(__file__).resolve().parents[3]


def scenario(name: str, seconds: float):
    return scenarios.load(ROOT / "scenarios" / f"{name}.yaml").with_minutes(seconds / 60.0)


def without_wall(report: dict) -> dict:
    return {k: v for k, v in report.items() if k not in ("wall_seconds", "realtime_factor")}


def play(sc, controllers=None):
    m = Match(sc, controllers=controllers)
    m.reset()
    return m, m.run()


def test_the_playbook_brain_supplied_by_the_caller_plays_as_the_default():
    sc = scenario("loss-30", 20)
    made = []

    def factory(team, number):
        made.append((team, number))
        # Its own decoder per robot, not the team's shared one: decoding is pure, so the
        # match is the same.
        home = sc.teams[team]
        brain = PlaybookBrain(team, number, home.playbook, home.brain, skills=SIM_SKILLS)
        return BrainController(brain)

    controllers = {(0, n): factory for n in sc.home.players}
    _, default = play(sc)
    _, supplied = play(sc, controllers)
    assert sorted(made) == [(0, n) for n in sorted(sc.home.players)]
    assert without_wall(supplied) == without_wall(default)


class Recorder:
    """Stands still and never talks, remembering what it was given."""

    def __init__(self):
        self.inputs: list[Inputs] = []

    def step(self, inputs: Inputs) -> Output:
        self.inputs.append(inputs)
        return Output()


def test_a_silent_controller_is_heard_by_nobody_and_hears_its_teammates_as_bytes():
    sc = scenario("perfect-comm", 20)
    rec = Recorder()
    m = Match(sc, controllers={(0, 2): lambda team, number: rec})
    m.reset()
    start = next(r.pose for r in m.snapshot().robots if (r.team, r.number) == (0, 2))
    sent = []
    while not m.step():
        sent.extend(m.snapshot().sent)
    end = next(r.pose for r in m.snapshot().robots if (r.team, r.number) == (0, 2))
    assert (0, 2) not in sent and (0, 3) in sent
    assert any(i.may_send for i in rec.inputs)  # it had send slots, and let them pass
    heard = [b for i in rec.inputs for b in i.heard]
    assert heard and all(type(b) is bytes for b in heard)
    assert math.dist(start[:2], end[:2]) < 0.05  # no target, no velocity: it stands


class Forward:
    """Walks straight ahead at 0.1 m/s once play starts."""

    def step(self, inputs: Inputs) -> Output:
        if inputs.game.state != "PLAYING":
            return Output()
        return Output(velocity=(0.1, 0.0, 0.0))


def test_a_velocity_output_drives_the_robot():
    sc = scenario("perfect-comm", 40)
    m = Match(sc, controllers={(1, 3): lambda team, number: Forward()})
    m.reset()
    poses = []
    while not m.step():
        snap = m.snapshot()
        if snap.state == "PLAYING":
            poses.append(next(r.pose for r in snap.robots if (r.team, r.number) == (1, 3)))
    (x0, y0, h0), (x1, y1, _) = poses[0], poses[-1]
    moved = (x1 - x0) * math.cos(h0) + (y1 - y0) * math.sin(h0)
    assert moved > 0.3  # mostly along its heading, far more than standing still drifts
