"""The referee: game states, goals, ball out, penalties and illegal defenders, judged on
hand-made world states (no physics)."""

import math

import numpy as np
import pytest

from coordination.sim.referee import (
    FINISHED,
    INITIAL,
    PLAYING,
    READY,
    SET,
    PlaceBall,
    PlaceRobot,
    Referee,
    RefereeConfig,
    RemoveRobot,
    ScheduledPenalty,
    to_team,
)
from coordination.sim.world import RobotSpec, WorldState
from playbook.field import SPL

DT = 0.1
ROBOTS = [RobotSpec(0, 1), RobotSpec(0, 2), RobotSpec(0, 3), RobotSpec(1, 1), RobotSpec(1, 2)]
QUICK = RefereeConfig(initial_seconds=0.1, ready_seconds=0.5, set_seconds=0.2,
                      illegal_defender_grace_s=0.3, penalty_seconds=2.0)  # fmt: skip


def state(poses, ball=(0.0, 0.0)) -> WorldState:
    p = np.asarray(poses, dtype=float)
    return WorldState(p, np.zeros((len(p), 2)), np.asarray(ball, dtype=float), np.zeros(2))


LEGAL = [
    (-1.0, 0.0, 0.0),
    (-2.0, 1.0, 0.0),
    (-2.0, -1.0, 0.0),
    (1.0, 0.0, math.pi),
    (2.0, 1.0, math.pi),
]


def referee(**kw) -> Referee:
    return Referee(SPL, ROBOTS, (1, 1), np.random.default_rng(2), kw.pop("match_seconds", 60.0),
                   kw.pop("config", QUICK), **kw)  # fmt: skip


def run_until(ref, target_state, poses=LEGAL, ball=(0.0, 0.0), start=0.0, on_field=None):
    on = np.ones(len(ROBOTS), bool) if on_field is None else on_field
    t = start
    acts = []
    while ref.state != target_state:
        acts += ref.update(t, DT, state(poses, ball), on, None)
        t += DT
        assert t < 100
    return t, acts


def test_game_states_run_initial_ready_set_playing_finished():
    ref = referee(match_seconds=3.0)
    seen = [ref.state]
    on = np.ones(len(ROBOTS), bool)
    t = 0.0
    while t < 4.0:
        ref.update(t, DT, state(LEGAL), on, None)
        if ref.state != seen[-1]:
            seen.append(ref.state)
        t += DT
    assert seen == [INITIAL, READY, SET, PLAYING, FINISHED]


def test_start_places_everyone_on_the_own_sideline_and_the_ball_on_the_spot():
    ref = referee()
    acts = ref.start()
    assert acts[0] == PlaceBall(0.0, 0.0)
    for a in acts[1:]:
        assert isinstance(a, PlaceRobot)
        team = ROBOTS[a.robot].team
        x, y, _ = to_team(team, a.x, a.y)
        assert x < 0 and y == pytest.approx(-SPL.half_width)


def test_set_carries_robots_in_illegal_kickoff_positions_to_their_placement():
    ref = referee()
    poses = list(LEGAL)
    poses[1] = (1.0, 0.0, 0.0)  # home robot in the opponent half
    poses[4] = (0.3, 0.0, math.pi)  # away (defending) robot inside the centre circle
    _, acts = run_until(ref, SET, poses)
    moved = sorted(a.robot for a in acts if isinstance(a, PlaceRobot))
    assert moved == [1, 4]
    for a in acts:
        if isinstance(a, PlaceRobot):
            x, y, _ = to_team(ROBOTS[a.robot].team, a.x, a.y)
            assert x < 0 and math.hypot(x, y) >= SPL.centre_circle_diameter / 2


def test_goal_when_the_whole_ball_crosses_the_line_between_the_posts():
    ref = referee()
    t, _ = run_until(ref, PLAYING)
    r = SPL.ball_diameter / 2
    # On the line, half over: not yet.
    acts = ref.update(t, DT, state(LEGAL, (SPL.half_length + r * 0.5, 0.3)), np.ones(5, bool), 0)
    assert ref.state == PLAYING and acts == []
    acts = ref.update(
        t + DT, DT, state(LEGAL, (SPL.half_length + r + 0.01, 0.3)), np.ones(5, bool), 0
    )
    assert ref.score == [1, 0]
    assert ref.state == READY
    assert ref.kickoff_team == 1  # the team that conceded kicks off
    assert acts == [PlaceBall(0.0, 0.0)]
    assert [e.kind for e in ref.events].count("goal") == 1


def test_away_goal_at_the_home_end():
    ref = referee()
    t, _ = run_until(ref, PLAYING)
    ref.update(t, DT, state(LEGAL, (-SPL.half_length - 0.1, -0.5)), np.ones(5, bool), 1)
    assert ref.score == [0, 1]
    assert ref.kickoff_team == 0


def test_ball_past_the_goal_line_outside_the_posts_is_out_not_a_goal():
    ref = referee()
    t, _ = run_until(ref, PLAYING)
    acts = ref.update(t, DT, state(LEGAL, (SPL.half_length + 0.1, 1.5)), np.ones(5, bool), 0)
    assert ref.score == [0, 0] and ref.state == PLAYING
    (a,) = acts
    assert isinstance(a, PlaceBall)
    assert SPL.bounds.contains(a.x, a.y)
    # Home played it out: it comes back toward the home goal.
    assert a.x < SPL.half_length - 0.5 + 0.2


def test_ball_out_over_the_sideline_is_replaced_inside_and_back_toward_the_kickers_goal():
    ref = referee()
    t, _ = run_until(ref, PLAYING)
    acts = ref.update(t, DT, state(LEGAL, (1.0, SPL.half_width + 0.2)), np.ones(5, bool), 0)
    (a,) = acts
    assert isinstance(a, PlaceBall)
    assert a.y == pytest.approx(SPL.half_width - 0.4, abs=0.2)
    assert a.x == pytest.approx(0.0, abs=0.2)  # 1 m back toward the home goal
    assert ref.events[-1].kind == "ball_out"


def test_scheduled_penalty_removes_a_robot_for_its_time_then_brings_it_back():
    ref = referee(penalties=[ScheduledPenalty(robot=2, at_s=1.0, seconds=3.0)])
    on = np.ones(5, bool)
    removed_at = returned_at = None
    for k in range(60):
        t = k * DT
        acts = ref.update(t, DT, state(LEGAL, (1.0, 1.0)), on, None)
        for a in acts:
            if isinstance(a, RemoveRobot) and a.robot == 2:
                removed_at = t
                on[2] = False
            if isinstance(a, PlaceRobot) and a.robot == 2 and removed_at is not None:
                returned_at = t
                on[2] = True
                x, y, _ = to_team(0, a.x, a.y)
                assert x == pytest.approx(-SPL.half_length + SPL.penalty_mark_distance)
                assert y == pytest.approx(-SPL.half_width)  # away from the ball (y > 0)
        assert ref.penalized(t)[2] == (removed_at is not None and returned_at is None)
    assert removed_at == pytest.approx(1.0)
    assert returned_at - removed_at == pytest.approx(3.0, abs=DT + 1e-9)


def test_illegal_defender_is_timed_and_penalised():
    ref = referee()
    t, _ = run_until(ref, PLAYING)
    box = SPL.region("own_goal_box")
    inside = (box.x_min + 0.2, 0.0, 0.0)
    poses = list(LEGAL)
    poses[0] = inside  # home goalie (player 1) in its box: legal on its own
    on = np.ones(5, bool)
    ref.update(t, DT, state(poses), on, None)
    assert ref.illegal_defender_seconds == [0.0, 0.0]
    poses[2] = (box.x_min + 0.3, 0.5, 0.0)  # and a field player: one too many
    acts = []
    for k in range(6):
        new = ref.update(t + (k + 1) * DT, DT, state(poses), on, None)
        for a in new:
            if isinstance(a, RemoveRobot):
                on[a.robot] = False
        acts += new
    # Timed for the grace period, then the penalty ends it.
    assert ref.illegal_defender_seconds[0] == pytest.approx(QUICK.illegal_defender_grace_s)
    assert ref.illegal_defender_seconds[1] == 0.0
    assert [a for a in acts if isinstance(a, RemoveRobot)] == [RemoveRobot(2)]
    assert ref.events[-1].detail == "illegal defender"


def test_illegal_defender_is_only_timed_when_penalties_are_off():
    from dataclasses import replace

    ref = referee(config=replace(QUICK, penalize_illegal_defender=False))
    t, _ = run_until(ref, PLAYING)
    box = SPL.region("opponent_goal_box")  # the away team's own box
    poses = list(LEGAL)
    poses[3] = (box.x_max - 0.2, 0.0, math.pi)
    poses[4] = (box.x_max - 0.3, -0.4, math.pi)
    acts = []
    for k in range(10):
        acts += ref.update(t + k * DT, DT, state(poses), np.ones(5, bool), None)
    assert ref.illegal_defender_seconds[1] == pytest.approx(1.0)
    assert not any(isinstance(a, RemoveRobot) for a in acts)
