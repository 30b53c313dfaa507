"""``Metrics`` counted from name codes: hand-worked frames, the same from a list of
``Decision`` as from ``Decisions``."""

import math

import pytest

from coordination.brain import Decision
from coordination.sim.fast.brains import Decisions
from coordination.sim.metrics import Metrics


def _d(role: str, formation: str = "Normal", chasing: bool = False, backup: bool = False):
    return Decision((0.0, 0.0, 0.0), role, "", formation, chasing, False, backup, (0.0, 0.0),
                    0.0)  # fmt: skip


# Robots 0, 1 home (numbers 1, 2), robot 2 away (number 5); away's backup spot at (1, 0).
FRAMES = [
    ([_d("CHASER", chasing=True), _d("DEFENDER"), _d("GOALIE", backup=True)], [0.5, 9.0, 9.0]),
    ([_d("DEFENDER"), _d("CHASER", chasing=True), _d("GOALIE", backup=True)], [9.0, 9.0, 9.0]),
    ([_d("CHASER", "Kickoff"), None, _d("SEARCHER")], [1.0, 9.0, 1.0]),
    ([_d("CHASER", chasing=True), _d("CHASER", chasing=True), None], [1.0, 9.0, 1.0]),
]
POSES = [(0.0, 0.0, 0.0), (1.0, 1.0, 0.0), (1.2, 0.1, 0.0)]


def _play(as_decisions: bool) -> dict:
    m = Metrics([0, 0, 1], [1, 2, 5])
    backup = [None, None, (1.0, 0.0)]
    for k, (decisions, ages) in enumerate(FRAMES):
        if k == 3:
            m.not_playing()  # the DEFENDER -> CHASER of robot 0 across it is not counted
        if as_decisions:
            d = Decisions(3)
            for i, x in enumerate(decisions):
                d[i] = x
            decisions = d
        m.frame(0.5, decisions, ages, POSES, backup)
    return m.summary()


@pytest.mark.parametrize("as_decisions", [False, True])
def test_hand_counted_frames(as_decisions):
    s = _play(as_decisions)
    # home: 1, 1, 0 (ball known: 1.0 < 2), 2+ chasers; away: 0 chasers and the ball unknown
    # (9 s), unknown, known (1 s), unknown (no robot with a decision).
    assert s["chasers"]["home"] == {"0": 0.25, "1": 0.5, "2+": 0.25, "ball_unknown": 0.0}
    assert s["chasers"]["away"] == {"0": 0.25, "1": 0.0, "2+": 0.0, "ball_unknown": 0.75}
    assert s["one_chaser_ball_known"]["away"] == 0.0
    # Home: in frame 1 both swap (decisions), in frame 2 robot 0 swaps as its formation
    # changes (Kickoff). Away: GOALIE -> SEARCHER in frame 2 (a decision). 2 s of play.
    minutes = 2.0 / 60.0
    assert s["role_switches_per_minute"]["home"] == pytest.approx(2 / minutes)
    assert s["formation_role_switches_per_minute"]["home"] == pytest.approx(1 / minutes)
    assert s["role_switches_per_minute"]["away"] == pytest.approx(1 / minutes)
    assert s["role_switch_pairs"] == {"home": {"CHASER<->DEFENDER": 3},
                                      "away": {"GOALIE<->SEARCHER": 1}}  # fmt: skip
    assert s["backup_position_seconds"] == {"home": 0.0, "away": 1.0}
    assert s["backup_reached"] == {"home": [], "away": [5]}  # 0.22 m from (1, 0) <= 0.3
    assert s["formation_seconds"]["home"] == {"Kickoff": 0.5, "Normal": 3.0}
    assert s["formation_seconds"]["away"] == {"Normal": 1.5}


def test_a_list_and_decisions_count_the_same():
    assert _play(False) == _play(True)
    assert not math.isnan(_play(True)["chasers"]["home"]["1"])
