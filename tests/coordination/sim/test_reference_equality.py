"""The simulator's fast path against the reference, frame by frame: every shipped scenario,
30 s of game with the golden seed, played once as shipped (teammates' travel times
remembered between the robots and frames that ask the same question) and once with every
travel time worked out afresh by ``coordination.chase_time`` (the reference). Each frame:
the same decision for every robot, and every pose within 1e-9 m."""

from __future__ import annotations

import math

import pytest
from sim_golden import SECONDS, SEED, shipped

from coordination import teammates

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
def test_fast_path_matches_reference_frame_by_frame(path, monkeypatch):
    teammates._cached_travel_s.cache_clear()
    fast = _frames(path)
    monkeypatch.setattr(teammates, "_cached_travel_s", teammates._travel_s)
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


def test_remembered_travel_time_is_the_reference_value():
    from coordination.chase_time import RobotConfig

    robot = RobotConfig()
    args = ((0.5, -1.0, 0.3), (2.0, 1.5), (4.5, 0.0), robot)
    teammates._cached_travel_s.cache_clear()
    first = teammates._cached_travel_s(*args)
    again = teammates._cached_travel_s(*args)
    assert teammates._cached_travel_s.cache_info().hits == 1
    assert first == again == teammates._travel_s(*args)
