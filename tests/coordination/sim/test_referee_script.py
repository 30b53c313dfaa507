"""The referee through a scripted match, frame by frame, against the event log and the actions
worked out by hand from its rules (coordination/sim/referee.py's docstring) on the SPL field:
half length 4.5 m, half width 3 m, goal 1.5 m wide, ball radius 0.05 m, centre circle 0.75 m,
penalty mark 1.3 m from the goal line. Frames are 0.125 s and every duration a multiple of it,
so each transition falls on a known frame."""

from __future__ import annotations

import math

import numpy as np
import pytest

from coordination.sim.referee import (
    FINISHED,
    INITIAL,
    PLAYING,
    READY,
    SET,
    Event,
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

DT = 0.125
CFG = RefereeConfig(initial_seconds=0.125, ready_seconds=0.25, set_seconds=0.125,
                    illegal_defender_grace_s=0.375, penalty_seconds=0.25,
                    placement_jitter_m=0.05)  # fmt: skip
ROBOTS = [RobotSpec(0, 1), RobotSpec(0, 2), RobotSpec(0, 3), RobotSpec(0, 4), RobotSpec(1, 3)]
# Home in its own half, the away robot in its own (+x) half, all outside the circle.
LEGAL = [(-2.0, -2.0, 0.0), (-2.0, -1.0, 0.0), (-2.0, 1.0, 0.0), (-2.0, 2.0, 0.0),
         (2.0, 0.0, math.pi)]  # fmt: skip


def world(poses=LEGAL, ball=(0.0, 0.0)) -> WorldState:
    p = np.asarray(poses, dtype=float)
    return WorldState(p, np.zeros((len(p), 2)), np.asarray(ball, dtype=float), np.zeros(2))


def referee(penalties=(), match_seconds=600.0, seed=3) -> Referee:
    return Referee(SPL, ROBOTS, (1, 1), np.random.default_rng(seed), match_seconds, CFG,
                   penalties)  # fmt: skip


def to_playing(ref: Referee, start: float = 0.0, poses=LEGAL) -> float:
    """Frames until PLAYING; the time of the first PLAYING frame."""
    t = start
    while ref.state != PLAYING:
        ref.update(t, DT, world(poses), [True] * 5, None)
        t += DT
    return t - DT


def test_to_team_is_a_half_turn_about_the_centre():
    assert to_team(0, 1.0, 2.0, 0.5) == (1.0, 2.0, 0.5)
    assert to_team(0, 1.0, 2.0) == (1.0, 2.0, 0.0)  # a point without a heading faces +x
    x, y, h = to_team(1, 1.0, 2.0, 0.5)
    assert (x, y) == (-1.0, -2.0) and h == pytest.approx(0.5 - math.pi)
    assert to_team(1, 0.0, 0.0, -2.0)[2] == pytest.approx(math.pi - 2.0)
    assert to_team(1, 0.0, 0.0, math.pi / 2)[2] == pytest.approx(-math.pi / 2)


def test_start_places_everyone_on_the_own_sideline():
    # home's four robots at -4.5 (k + 1) / 5 on the -y sideline, facing +y; away's one robot at
    # -4.5 / 2 in its own frame: world (2.25, 3), facing -y
    ref = referee()
    acts = ref.start()
    assert acts[0] == PlaceBall(0.0, 0.0)
    places = [(a.robot, round(a.x, 9), round(a.y, 9), round(a.heading, 9)) for a in acts[1:]]
    q = round(math.pi / 2, 9)
    assert places == [(0, -0.9, -3.0, q), (1, -1.8, -3.0, q), (2, -2.7, -3.0, q),
                      (3, -3.6, -3.0, q), (4, 2.25, 3.0, -q)]  # fmt: skip
    assert ref.events == [Event(0.0, "state", INITIAL)]


def test_manual_placement_positions():
    ref = referee()
    # fractions of the half length and width: player 1 (-0.95, 0), 2 (-0.55, 0),
    # 3 (-0.4, 0.55); the away player 3 mirrored, facing -x
    assert ref.placement(0) == pytest.approx((-4.275, 0.0, 0.0))
    assert ref.placement(1) == pytest.approx((-2.475, 0.0, 0.0))
    assert ref.placement(2) == pytest.approx((-1.8, 1.65, 0.0))
    assert ref.placement(4) == pytest.approx((1.8, -1.65, -math.pi))
    odd = Referee(SPL, [RobotSpec(0, 9)], (1, 1), np.random.default_rng(0), 60.0, CFG)
    assert odd.placement(0) == pytest.approx((-2.25, 0.0, 0.0))  # a number with no entry


def test_the_state_clock_and_the_event_log():
    ref = referee(penalties=[ScheduledPenalty(3, 1.5, 0.25), ScheduledPenalty(2, 1.5, 0.25)],
                  match_seconds=2.0)  # fmt: skip
    ref.start()
    on = [True] * 5
    log = {}
    for k in range(18):
        t = k * DT
        ball = (0.0, 0.0)
        touch = None
        if t == 0.625:
            ball, touch = (1.0, 3.0625), 1  # over the +y sideline, away touched it
        elif t == 0.75:
            ball = (-1.0, -3.0625)  # over the -y sideline, nobody touched it
        elif t == 0.875:
            ball, touch = (4.5625, 0.25), 0  # the whole ball in the away goal
        log[t] = (ref.since_kickoff(t), ref.update(t, DT, world(ball=ball), on, touch))
        for a in log[t][1]:
            if isinstance(a, RemoveRobot):
                on[a.robot] = False
            if isinstance(a, PlaceRobot) and a.robot in (2, 3) and t > 1.5:
                on[a.robot] = True
    # INITIAL 0.125 s, READY 0.25 s, SET 0.125 s: PLAYING from 0.5. The goal at 0.875 sends
    # the game back to READY (away kicks off), SET at 1.125, PLAYING at 1.25; the match ends
    # at 2.0 exactly. The two penalties due at 1.5 go in robot order, and both robots come
    # back at 1.75.
    assert ref.events == [
        Event(0.0, "state", INITIAL),
        Event(0.125, "state", READY),
        Event(0.375, "state", SET),
        Event(0.5, "state", PLAYING),
        Event(0.625, "ball_out", team=1),
        Event(0.75, "ball_out", team=-1),
        Event(0.875, "goal", team=0),
        Event(0.875, "state", READY),
        Event(1.125, "state", SET),
        Event(1.25, "state", PLAYING),
        Event(1.5, "penalty", "scheduled", team=0, robot=2),
        Event(1.5, "penalty", "scheduled", team=0, robot=3),
        Event(1.75, "unpenalty", team=0, robot=2),
        Event(1.75, "unpenalty", team=0, robot=3),
        Event(2.0, "state", FINISHED),
    ]
    assert ref.score == [1, 0] and ref.kickoff_team == 1
    # seconds of PLAYING, 0 outside it
    assert [log[t][0] for t in (0.375, 0.5, 0.75, 1.0, 1.375)] == [0.0, 0.0, 0.25, 0.0, 0.125]
    assert log[0.875][1] == [PlaceBall(0.0, 0.0)]
    # the ball put back: 0.4 m inside the sideline, 1 m toward the goal of the team that
    # touched it (away: +x), plus the referee's placement jitter, the generator's normal
    # draws in pairs
    twin = np.random.default_rng(3)
    jx, jy = twin.normal(0.0, 0.05, 2)
    kx, ky = twin.normal(0.0, 0.05, 2)
    for t, want in ((0.625, (2.0 + jx, 2.6 + jy)), (0.75, (-1.0 + kx, -2.6 + ky))):
        (placed,) = log[t][1]
        assert isinstance(placed, PlaceBall)
        assert (placed.x, placed.y) == pytest.approx(want, abs=1e-12)


def test_two_goals_count_two():
    ref = referee()
    ref.start()
    t = to_playing(ref)
    ref.update(t + DT, DT, world(ball=(-4.5625, 0.0)), [True] * 5, 1)  # away scores at -x
    assert ref.score == [0, 1] and ref.kickoff_team == 0
    t = to_playing(ref, t + 2 * DT)
    ref.update(t + DT, DT, world(ball=(-4.5625, 0.0)), [True] * 5, 1)
    assert ref.score == [0, 2]


def test_penalised_until_the_end_of_its_time_exactly():
    ref = referee()
    acts = []
    ref.penalize(1, 1.0, 0.25, acts, "test")
    assert acts == [RemoveRobot(1)]
    assert ref.penalized(1.125)[1] and not ref.penalized(1.25)[1]
    assert not ref.penalized(1.125)[0]


@pytest.mark.parametrize(
    ("ball", "robot", "want"),
    [
        # home robot: the penalty-mark line x = -4.5 + 1.3, the sideline away from the ball
        ((0.0, 0.5), 1, (-3.2, -3.0, math.pi / 2)),
        ((0.0, 0.0), 1, (-3.2, -3.0, math.pi / 2)),  # level with the centre: the -y side
        ((0.0, -1.0), 1, (-3.2, 3.0, -math.pi / 2)),
        # away robot: ball at world y = 1 is y = -1 in its frame, so it returns on its +y
        # side: world (3.2, -3), facing +y
        ((0.0, 1.0), 4, (3.2, -3.0, math.pi / 2)),
    ],
)
def test_a_returning_robot_comes_back_away_from_the_ball(ball, robot, want):
    ref = referee()
    acts = []
    ref.penalize(robot, 0.0, 0.25, acts, "test")
    on = [i != robot for i in range(5)]
    back = ref.update(0.25, DT, world(ball=ball), on, None)
    place = [a for a in back if isinstance(a, PlaceRobot)]
    assert len(place) == 1 and place[0].robot == robot
    assert (place[0].x, place[0].y, place[0].heading) == pytest.approx(want)
    # still off the field a frame later (the match has not put it back yet): nothing more
    assert [a for a in ref.update(0.375, DT, world(ball=ball), on, None)
            if isinstance(a, PlaceRobot)] == []  # fmt: skip


def test_set_carries_only_robots_in_illegal_kickoff_positions():
    # Home kicks off first. At SET: home robots must be in their own half (x < 0, the halfway
    # line is not in it); the defending away robot also outside the 0.75 m circle.
    cases = [
        ((-0.5, 0.0, 0.0), False),  # home, in the circle: the kicking team may be there
        ((0.0, 2.0, 0.0), True),  # home, on the halfway line
        ((0.5, 2.0, 0.0), True),  # home, in the opponent half
        ((-3.0, 1.0, 0.0), False),
    ]
    for away_pose, away_moved in [
        ((0.5, 0.25, math.pi), True),  # inside the circle
        ((0.75, 0.0, math.pi), False),  # exactly on it
        ((0.25, -1.0, math.pi), False),  # 1.03 m from the centre, though only 0.25 m in x
    ]:
        poses = [c[0] for c in cases] + [away_pose]
        ref = referee()
        ref.start()
        on = [True] * 5
        acts = []
        t = 0.0
        while ref.state != SET:
            acts = ref.update(t, DT, world(poses), on, None)
            t += DT
        moved = sorted(a.robot for a in acts if isinstance(a, PlaceRobot))
        want = [i for i, c in enumerate(cases) if c[1]] + ([4] if away_moved else [])
        assert moved == want, away_pose


def test_set_keeps_a_penalty_of_the_same_frame_and_skips_robots_off_the_field():
    # A penalty due in the frame READY ends still removes its robot; an off-field robot in an
    # illegal place is not carried, and the robots after it are still looked at.
    ref = referee(penalties=[ScheduledPenalty(0, 0.375, 5.0)])
    ref.start()
    poses = list(LEGAL)
    poses[1] = (1.0, 1.0, 0.0)  # off the field, in the opponent half
    poses[2] = (1.0, -1.0, 0.0)  # on the field, in the opponent half
    on = [True, False, True, True, True]
    acts = []
    for k in range(4):
        acts = ref.update(k * DT, DT, world(poses), on, None)
    assert ref.state == SET
    assert RemoveRobot(0) in acts
    assert [a.robot for a in acts if isinstance(a, PlaceRobot)] == [2]


def test_the_box_timer_starts_afresh_after_a_penalty():
    # Numbers 2 and 3 crowd the box with the goalie outside: number 3 goes after the grace.
    # The next frame number 4 walks in beside number 2: a new violation, timed from zero.
    ref = referee()
    ref.start()
    t = to_playing(ref)
    box = [(-4.25, 0.0, 0.0), (-4.25, 0.5, 0.0), (-4.25, -0.5, 0.0)]
    poses = list(LEGAL)
    poses[1], poses[2] = box[0], box[1]
    on = [True] * 5
    removed = []
    for k in range(1, 8):
        if k == 4:
            poses[3] = box[2]
        for a in ref.update(t + k * DT, DT, world(poses), on, None):
            if isinstance(a, RemoveRobot):
                on[a.robot] = False
                removed.append((a.robot, k))
    assert removed == [(2, 3), (3, 6)]


def test_robots_off_the_field_do_not_hide_the_others_in_the_box():
    ref = referee()
    ref.start()
    t = to_playing(ref)
    poses = list(LEGAL)
    poses[0] = (-4.25, 1.0, 0.0)  # the goalie, in the box but off the field
    poses[1], poses[2] = (-4.25, 0.0, 0.0), (-4.25, 0.5, 0.0)
    on = [False, True, True, True, True]
    removed = []
    for k in range(1, 5):
        removed += [a.robot for a in ref.update(t + k * DT, DT, world(poses), on, None)
                    if isinstance(a, RemoveRobot)]  # fmt: skip
    assert removed == [2]


def test_robots_on_the_goal_line_and_the_box_sides_are_in_the_box():
    box = SPL.region("own_goal_box")
    ref = referee()
    poses = [(box.x_min, 0.0, 0.0), (-4.25, box.y_min, 0.0), (box.x_max, box.y_max, 0.0),
             (-4.25, 0.0, 0.0), (-box.x_min, 0.0, math.pi)]  # fmt: skip
    counts = ref.goal_box_counts(world(poses), [True] * 5)
    assert [list(c) for c in counts] == [[0, 1, 2, 3], [4]]
    assert ref._in_own_box(world(poses), [True] * 5) == [[0, 1, 2, 3], [4]]
