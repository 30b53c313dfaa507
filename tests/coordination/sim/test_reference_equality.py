"""The simulator's fast path against the reference, frame by frame: every shipped scenario,
30 s of game with the golden seed, played once as shipped and once on the reference path
(``coordination.sim.reference.reference_path``: every speed-up off, e.g. every teammate
predicted whole by ``coordination.teammates.predict`` every frame). Each frame: the same
decision for every robot, and every pose within 1e-9 m."""

from __future__ import annotations

import math

import pytest
from sim_golden import SECONDS, SEED, shipped

from coordination.brain import mates

POSE_TOLERANCE_M = 1e-9


def _frames(path):
    """(decisions, poses, ball) after every decision frame of ``path``."""
    from coordination.sim.match import Match
    from coordination.sim.scenario import load

    match = Match(load(path).with_minutes(SECONDS / 60.0).with_seed(SEED))
    match.reset()
    out = []
    while not match.step():
        snap = match.snapshot()
        out.append((tuple(match.decisions), [r.pose for r in snap.robots], snap.ball))
    return out


@pytest.mark.parametrize("path", shipped(), ids=lambda p: p.stem)
def test_fast_path_matches_reference_frame_by_frame(path):
    from coordination.sim.reference import reference_path

    fast = _frames(path)
    with reference_path():
        reference = _frames(path)
    assert len(fast) == len(reference) > 0
    for frame, ((d_fast, p_fast, b_fast), (d_ref, p_ref, b_ref)) in enumerate(
        zip(fast, reference, strict=True)
    ):
        assert d_fast == d_ref, f"frame {frame}: decisions differ"
        for a, b in zip(p_fast, p_ref, strict=True):
            assert math.dist(a[:2], b[:2]) <= POSE_TOLERANCE_M, f"frame {frame}: {a} vs {b}"
            assert abs(a[2] - b[2]) <= POSE_TOLERANCE_M, f"frame {frame}: heading"
        assert math.dist(b_fast, b_ref) <= POSE_TOLERANCE_M, f"frame {frame}: ball"


def test_a_prediction_read_late_is_the_prediction_read_at_once():
    from coordination.chase_time import RobotConfig
    from coordination.messages import TeamMessage
    from coordination.teammates import PredictionParams

    msg = TeamMessage(3, 7, (-1.0, 0.5, 0.4), (0.8, -0.2), 0.1, True, 2.5, 3.0, "SUPPORTER",
                      False, False, target_field=(0.5, 2.0), walk_speed_mps=0.2)  # fmt: skip
    heard = mates.Heard(msg, at=10.0)
    kw = dict(opponent_goal=(4.5, 0.0), own_goal=(-4.5, 0.0), robot=RobotConfig(),
              params=PredictionParams(), lined_up_bonus_s=1.0)  # fmt: skip
    lazy = heard.predicted(12.5, (1.0, 1.0), **kw)
    ref = mates.predicted_by_reference(heard, 12.5, (1.0, 1.0), **kw)
    assert lazy.chaser == ref.chaser
    assert lazy.defender == ref.defender
    assert lazy.position == ref.position
    assert lazy.position != heard.position  # it walked toward its target


def test_the_reference_path_turns_every_speed_up_off_and_back_on():
    from coordination.brain.frame import Decision
    from coordination.sim.reference import reference_path
    from playbook.records import QUICKENED

    fast_predicted, fast_init = mates.Heard.predicted, Decision.__init__
    assert Decision in QUICKENED
    with reference_path():
        assert mates.Heard.predicted is mates.predicted_by_reference
        assert Decision.__init__ is QUICKENED[Decision][0]
    assert mates.Heard.predicted is fast_predicted and Decision.__init__ is fast_init
