"""The fast frame (``coordination.sim.fast.frame.FastFrame``) against ``Match``'s own
methods on what the shipped scenarios do not exercise in their first 30 s: a scheduled loss
change, penalties and ball placements falling due, the live view's network knobs turned
mid-match, and controllers that answer with a walk velocity instead of a target."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import pytest

from coordination.sim.controller import Output
from coordination.sim.scenario import BallPlacement, LossChange, PenaltySpec, load

ROOT = Path(__file__).resolve().parents[4]
SECONDS = 20.0


def _scenario():
    sc = load(ROOT / "scenarios" / "five-a-side.yaml").with_minutes(SECONDS / 60.0).with_seed(3)
    home = replace(sc.home, loss_changes=(LossChange(14.0, 16.0, 0.9),))
    return replace(
        sc, home=home,
        penalties=(PenaltySpec(0, 2, 13.5, 3.0), PenaltySpec(1, 4, 15.0, 2.0)),
        ball_placements=(BallPlacement(14.5, 1.0, -0.5), BallPlacement(17.0, -2.0, 1.0)),
    )  # fmt: skip


class _Spinner:
    """Walks by velocity: forward and turning, faster than the walk allows (the body
    clips), a different command every frame."""

    def __init__(self, team, number):
        self.k = number

    def step(self, inputs):
        self.k += 1
        return Output(velocity=(0.5 * (self.k % 3 - 1), 0.3, 2.0 * (self.k % 5 - 2)))


def _frames(sc, knobs, controllers=None):
    from coordination.sim.match import Match

    match = Match(sc, controllers=controllers)
    match.reset()
    out = []
    while not match.step():
        knobs(match)
        snap = match.snapshot()
        out.append((tuple(match.decisions), snap, match.kicks, match.world.falls))
    gens = [match.world._rng, match.perception._rng, match.referee._rng]
    gens += [net._rng for net in match.networks if net is not None]
    out.append([str(g.bit_generator.state) for g in gens])  # every draw made, none more
    return out, match.report()


def _knobs(match):
    frame = match.frame
    if frame == 420:
        match.set_loss(0.6)
        match.set_deaf(3, True)
        match.set_mute(4, True, team=1)
    elif frame == 480:
        match.set_breakdown(True, team=1)
    elif frame == 500:
        match.set_breakdown(False, team=1)
        match.set_deaf(3, False)
        match.set_mute(4, False, team=1)


@pytest.mark.parametrize("velocity", [False, True], ids=["targets", "velocities"])
def test_the_fast_frame_is_the_reference_through_every_event(velocity):
    from coordination.sim.reference import reference_path

    sc = _scenario()
    controllers = {(1, n): _Spinner for n in sc.away.players} if velocity else None
    fast, fast_report = _frames(sc, _knobs, controllers)
    with reference_path():
        ref, ref_report = _frames(sc, _knobs, controllers)
    assert len(fast) == len(ref) > 500
    assert fast[-1] == ref[-1]  # the generators end where the reference's do
    for k, (a, b) in enumerate(zip(fast, ref, strict=True)):
        assert a == b, f"frame {k}"
    wall = ("wall_seconds", "realtime_factor")
    assert {k: v for k, v in fast_report.items() if k not in wall} == {
        k: v for k, v in ref_report.items() if k not in wall
    }
    assert fast_report["penalties"] == 2


def test_the_reference_path_plays_match_own_methods_and_the_default_the_fast_frame():
    import coordination.sim.fast as sim_fast
    from coordination.sim.fast.frame import FastFrame
    from coordination.sim.match import Match
    from coordination.sim.perception import BallTracker
    from coordination.sim.reference import reference_path

    sc = _scenario()
    fast = Match(sc)
    fast.reset()
    assert isinstance(fast._fast, FastFrame) == sim_fast.ENABLED
    with reference_path():
        assert not sim_fast.ENABLED
        ref = Match(sc)
        ref.reset()
    assert ref._fast is None and type(ref.tracker) is BallTracker
    assert sim_fast.ENABLED == isinstance(fast._fast, FastFrame)
