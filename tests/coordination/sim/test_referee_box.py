"""The illegal-defender rule with several robots in the box, and the ball rules at their lines.

The rule as the referee implements it (module docstring): more than ``goal_box_limit`` robots of
a team in its own goal box is illegal; after ``illegal_defender_grace_s`` of it, field players
in the box, highest number first, are penalised until the box is legal again; the goalie is
never the one taken out. The numbers are exact in binary (frames of 0.125 s, a grace of
0.375 s), so "after the grace" is hit exactly.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from coordination.sim.referee import (
    PLAYING,
    READY,
    PlaceBall,
    PlaceRobot,
    Referee,
    RefereeConfig,
    RemoveRobot,
)
from coordination.sim.world import RobotSpec, WorldState
from playbook.field import SPL

DT = 0.125
CFG = RefereeConfig(initial_seconds=0.125, ready_seconds=0.25, set_seconds=0.125,
                    illegal_defender_grace_s=0.375, penalty_seconds=2.0,
                    placement_jitter_m=0.0)  # fmt: skip
BOX = SPL.region("own_goal_box")  # home's own box: x in [-4.5, -3.9], y in [-1.1, 1.1]
IN_BOX = [(-4.25, y, 0.0) for y in (0.0, 0.5, -0.5, 1.0)]


def world(poses, ball=(0.0, 0.0)) -> WorldState:
    p = np.asarray(poses, dtype=float)
    return WorldState(p, np.zeros((len(p), 2)), np.asarray(ball, dtype=float), np.zeros(2))


def legal_poses(robots):
    """Each robot in its own half, outside the centre circle and the goal box."""
    out = []
    for k, r in enumerate(robots):
        x = -2.0 if r.team == 0 else 2.0
        out.append((x, -2.0 + k * 0.5, 0.0 if r.team == 0 else math.pi))
    return out


def playing(robots, goalies=(1, 1), config=CFG):
    ref = Referee(SPL, robots, goalies, np.random.default_rng(0), 600.0, config)
    ref.start()
    poses = legal_poses(robots)
    on = [True] * len(robots)
    t = 0.0
    while ref.state != PLAYING:
        ref.update(t, DT, world(poses), on, None)
        t += DT
    return ref, t


def frames(ref, t, poses, n, on=None):
    """n frames from t; robots removed by the referee leave the field. -> (removed, times)."""
    on = [True] * len(poses) if on is None else list(on)
    removed = []
    for k in range(n):
        now = t + k * DT
        for a in ref.update(now, DT, world(poses), on, None):
            if isinstance(a, RemoveRobot):
                on[a.robot] = False
                removed.append((a.robot, now))
    return removed


HOME4 = [RobotSpec(0, 1), RobotSpec(0, 2), RobotSpec(0, 3), RobotSpec(0, 4), RobotSpec(1, 1)]


def test_two_field_players_in_the_box_the_higher_number_goes():
    # robots 2 and 3 (rows 1, 2) in the box, the goalie outside: one too many; after the grace
    # (3 frames of 0.125 s) number 3 is penalised, number 2 stays.
    ref, t = playing(HOME4)
    poses = legal_poses(HOME4)
    poses[1], poses[2] = IN_BOX[0], IN_BOX[1]
    removed = frames(ref, t, poses, 6)
    assert removed == [(2, t + 2 * DT)]
    assert ref.illegal_defender_seconds[0] == pytest.approx(0.375)


def test_the_goalie_stays_even_with_the_highest_number():
    # goalie is number 3 (row 2); number 1 (row 0) and the goalie in the box: number 1 goes
    ref, t = playing(HOME4, goalies=(3, 1))
    poses = legal_poses(HOME4)
    poses[0], poses[2] = IN_BOX[0], IN_BOX[1]
    assert frames(ref, t, poses, 6) == [(0, t + 2 * DT)]


def test_every_excess_field_player_goes_at_once():
    # goalie + three field players in the box, limit 1: three too many, all three field players
    ref, t = playing(HOME4)
    poses = legal_poses(HOME4)
    for row in range(4):
        poses[row] = IN_BOX[row]
    removed = frames(ref, t, poses, 6)
    assert sorted(r for r, _ in removed) == [1, 2, 3]
    assert {when for _, when in removed} == {t + 2 * DT}
    # highest number first
    assert [r for r, _ in removed] == [3, 2, 1]


def test_a_larger_limit_takes_out_only_the_excess():
    from dataclasses import replace

    ref, t = playing(HOME4, config=replace(CFG, goal_box_limit=2))
    poses = legal_poses(HOME4)
    for row in range(4):
        poses[row] = IN_BOX[row]
    # four in the box, two allowed: numbers 4 and 3 go
    assert sorted(r for r, _ in frames(ref, t, poses, 6)) == [2, 3]


def test_exactly_the_limit_is_legal_and_untimed():
    ref, t = playing(HOME4)
    poses = legal_poses(HOME4)
    poses[1] = IN_BOX[0]
    assert frames(ref, t, poses, 10) == []
    assert ref.illegal_defender_seconds == [0.0, 0.0]


def test_the_box_edges_belong_to_the_box():
    # one robot exactly on the box's front edge, one exactly on its side edge
    ref, t = playing(HOME4)
    poses = legal_poses(HOME4)
    poses[1] = (BOX.x_max, 0.0, 0.0)
    poses[2] = (-4.25, BOX.y_max, 0.0)
    assert frames(ref, t, poses, 6) == [(2, t + 2 * DT)]


def test_just_outside_the_box_does_not_count():
    ref, t = playing(HOME4)
    poses = legal_poses(HOME4)
    poses[1] = IN_BOX[0]
    poses[2] = (BOX.x_max + 0.01, 0.0, 0.0)
    poses[3] = (-4.25, BOX.y_min - 0.01, 0.0)
    assert frames(ref, t, poses, 6) == []


def test_the_grace_is_counted_afresh_after_the_box_is_legal_again():
    # illegal for two frames (0.25 s), legal for one, illegal for two: never 0.375 s in a row
    ref, t = playing(HOME4)
    legal = legal_poses(HOME4)
    crowded = list(legal)
    crowded[1], crowded[2] = IN_BOX[0], IN_BOX[1]
    removed = []
    for k, poses in enumerate([crowded, crowded, legal, crowded, crowded, legal]):
        removed += frames(ref, t + k * DT, poses, 1)
    assert removed == []
    assert ref.illegal_defender_seconds[0] == pytest.approx(0.5)


def test_robots_off_the_field_are_not_in_the_box():
    ref, t = playing(HOME4)
    poses = legal_poses(HOME4)
    poses[1], poses[2] = IN_BOX[0], IN_BOX[1]
    assert frames(ref, t, poses, 6, on=[True, True, False, True, True]) == []


def test_each_team_is_judged_in_its_own_box():
    # Away (team 1) defends the +x box. Two away field players there are illegal; two home
    # robots in the +x box (the opponent's box) are not.
    robots = [RobotSpec(0, 1), RobotSpec(0, 2), RobotSpec(0, 3),
              RobotSpec(1, 1), RobotSpec(1, 2), RobotSpec(1, 3)]  # fmt: skip
    ref, t = playing(robots)
    poses = legal_poses(robots)
    poses[1], poses[2] = (4.25, 0.5, 0.0), (4.25, -0.5, 0.0)
    poses[4], poses[5] = (4.25, 1.0, math.pi), (4.25, 0.0, math.pi)
    removed = frames(ref, t, poses, 6)
    assert removed == [(5, t + 2 * DT)]
    assert ref.illegal_defender_seconds == pytest.approx([0.0, 0.375])


def test_both_teams_crowding_their_boxes_are_both_penalised():
    robots = [RobotSpec(0, 1), RobotSpec(0, 2), RobotSpec(0, 3),
              RobotSpec(1, 1), RobotSpec(1, 2), RobotSpec(1, 3)]  # fmt: skip
    ref, t = playing(robots)
    poses = legal_poses(robots)
    poses[1], poses[2] = IN_BOX[0], IN_BOX[1]
    poses[4], poses[5] = (4.25, 1.0, math.pi), (4.25, 0.0, math.pi)
    removed = frames(ref, t, poses, 6)
    assert sorted(removed) == [(2, t + 2 * DT), (5, t + 2 * DT)]


def test_goal_box_counts_lists_each_teams_robots_in_its_own_box():
    robots = [RobotSpec(0, 1), RobotSpec(0, 2), RobotSpec(1, 1), RobotSpec(1, 2)]
    ref, _ = playing(robots)
    poses = [IN_BOX[0], (4.25, 0.0, 0.0), (4.25, 0.5, math.pi), (BOX.x_max, BOX.y_min, 0.0)]
    counts = ref.goal_box_counts(world(poses), [True, True, True, True])
    assert [list(c) for c in counts] == [[0], [2]]
    counts = ref.goal_box_counts(world(poses), [False, True, True, True])
    assert [list(c) for c in counts] == [[], [2]]


# -- the ball rules, at their lines (SPL: half length 4.5, half width 3, goal 1.5 wide,
#    ball radius 0.05) --------------------------------------------------------------------------


def test_the_whole_ball_must_cross_the_goal_line():
    ref, t = playing(HOME4)
    poses = legal_poses(HOME4)
    on = [True] * 5
    # centre exactly one radius past the line: the ball touches the line, no goal
    assert ref.update(t, DT, world(poses, (4.55, 0.0)), on, 0) == []
    assert ref.score == [0, 0]
    acts = ref.update(t + DT, DT, world(poses, (4.5625, 0.0)), on, 0)
    assert acts == [PlaceBall(0.0, 0.0)] and ref.score == [1, 0] and ref.state == READY
    assert ref.kickoff_team == 1  # the team that conceded kicks off


def test_a_ball_past_the_line_beside_the_post_is_out():
    # between the posts means |y| < 0.75; at y = 0.75 exactly the ball is outside the goal
    ref, t = playing(HOME4)
    poses = legal_poses(HOME4)
    acts = ref.update(t, DT, world(poses, (4.625, 0.75)), [True] * 5, 0)
    # home (0) played it out: 1 m back toward home's goal, 0.5 m from the line at most, y
    # kept: (4.625 - 1, 0.75)
    assert acts == [PlaceBall(3.625, 0.75)]
    assert ref.score == [0, 0]


@pytest.mark.parametrize(
    ("ball", "touch", "want"),
    [
        ((1.0, 3.0625), 0, (0.0, 2.6)),  # over the +y sideline, home touched: 1 m toward -x
        ((1.0, -3.0625), 1, (2.0, -2.6)),  # over the -y sideline, away touched: toward +x
        ((1.0, 3.0625), None, (1.0, 2.6)),  # nobody touched it: put back where it left
        ((4.25, 3.0625), 1, (4.0, 2.6)),  # never closer than 0.5 m to a goal line
        ((-4.25, -3.0625), 0, (-4.0, -2.6)),
    ],
)
def test_ball_out_over_the_sideline(ball, touch, want):
    ref, t = playing(HOME4)
    acts = ref.update(t, DT, world(legal_poses(HOME4), ball), [True] * 5, touch)
    assert len(acts) == 1 and isinstance(acts[0], PlaceBall)
    assert (acts[0].x, acts[0].y) == pytest.approx(want)


def test_a_ball_on_the_sideline_is_in():
    ref, t = playing(HOME4)
    assert ref.update(t, DT, world(legal_poses(HOME4), (1.0, 3.05)), [True] * 5, 0) == []


def test_a_penalised_robot_returns_on_the_side_away_from_the_ball():
    # penalty 2 s; home robot returns at the penalty mark line x = -4.5 + 1.3 on the sideline
    # away from the ball, facing the field
    ref, t = playing(HOME4)
    poses = legal_poses(HOME4)
    acts = []
    ref.penalize(1, t, 2.0, acts, "test")
    on = [True, False, True, True, True]
    back = []
    for k in range(1, 20):
        for a in ref.update(t + k * DT, DT, world(poses, (0.0, 1.0)), on, None):
            if isinstance(a, PlaceRobot):
                back.append((t + k * DT, a))
    when, place = back[0]
    assert when == pytest.approx(t + 2.0)
    assert (place.robot, place.x, place.y) == (1, pytest.approx(-3.2), pytest.approx(-3.0))
    assert place.heading == pytest.approx(math.pi / 2)
