"""The runtime's selection functions (the ones the library's ``evaluate`` and the exported
module's ``plan`` both call) over small tables built by hand, against hand-computed targets,
headings and error messages: a bug here would pass every comparison of the two paths."""

from __future__ import annotations

import math

import pytest

from playbook import runtime

STATES = ("INITIAL", "READY", "SET", "PLAYING", "FINISHED")
OK = dict(
    ball_x=0.0,
    ball_y=0.0,
    game_state="PLAYING",
    field_players=0,
    since_kickoff=0.0,
    ball_lost_for=0.0,
    game_time=0.0,
)


def check(**changes):
    runtime.check_situation(**{**OK, **changes}, states=STATES)


def test_the_edges_of_a_good_situation_are_accepted():
    check()  # no field players, kick-off this instant, ball just seen: all allowed
    check(since_kickoff=0.5, ball_lost_for=0.5, field_players=4, game_state="READY")


@pytest.mark.parametrize(
    "changes, message",
    [
        (dict(ball_x=math.nan), "ball_x must be a finite number of metres or seconds"),
        (dict(ball_y=math.inf), "ball_y must be a finite number of metres or seconds"),
        (dict(game_time=-math.inf), "game_time must be a finite number of metres or seconds"),
        (dict(ball_y=math.nan, game_time=math.nan), "ball_y must be a finite"),  # the first bad
        (
            dict(game_state="PAUSED"),
            "game_state must be one of INITIAL, READY, SET, PLAYING, FINISHED",
        ),
        (dict(field_players=-1), "field_players must be >= 0"),
        (dict(since_kickoff=-0.1), "since_kickoff must be >= 0 seconds"),
        (dict(since_kickoff=math.nan), "since_kickoff must be >= 0 seconds"),
        (dict(ball_lost_for=-0.1), "ball_lost_for must be >= 0 seconds"),
        (dict(ball_lost_for=math.nan), "ball_lost_for must be >= 0 seconds"),
    ],
    ids=lambda v: "-".join(v) if isinstance(v, dict) else None,
)
def test_a_bad_situation_is_named(changes, message):
    with pytest.raises(ValueError) as err:
        check(**changes)
    assert str(err.value).startswith(message)


HALF = 4.5  # the opponent goal's centre is (HALF, 0)


def test_facing_the_opponent_goal():
    assert runtime.heading_face_opponent_goal(0.0, 0.0, 9.0, 9.0, 1.0, HALF) == 0.0
    assert runtime.heading_face_opponent_goal(0.5, 3.0, 0.0, 0.0, 1.0, HALF) == pytest.approx(
        math.atan2(-3.0, 4.0)
    )
    # On the goal's centre itself there is no direction: straight ahead (+x).
    assert runtime.heading_face_opponent_goal(HALF, 0.0, 0.0, 0.0, 1.0, HALF) == 0.0


def test_facing_the_ball():
    assert runtime.heading_face_ball(0.0, 0.0, 0.0, 2.0, 1.0, HALF) == pytest.approx(math.pi / 2)
    # Standing on the ball: toward the opponent goal, from (0.5, 3) that is atan2(-3, 4).
    assert runtime.heading_face_ball(0.5, 3.0, 0.5, 3.0, 1.0, HALF) == pytest.approx(
        math.atan2(-3.0, 4.0)
    )
    # On the ball on the goal's centre: +x.
    assert runtime.heading_face_ball(HALF, 0.0, HALF, 0.0, 1.0, HALF) == 0.0


def test_a_fixed_heading_is_the_angle():
    assert runtime.heading_fixed(1.0, 2.0, 3.0, 4.0, 0.75, HALF) == 0.75


QUESTION = (1.0, 2.0, "PLAYING", 2, True, 30.0, 0.0)  # the arguments every chooser gets
BOX = (-4.5, -1.1, -3.9, 1.1)  # own goal box: x_min, y_min, x_max, y_max
CLEARANCE = 0.2  # grown box: x in (-4.7, -3.7), y in (-1.3, 1.3)


def _role(name):
    """A role that chooses ``name`` for the question asked, and says so otherwise."""
    return lambda *q: name if q == QUESTION else "asked the wrong question"


def _at(x, y):
    return lambda bx, by, game_time: (x, y)


TABLES = (
    {
        "F": (lambda n: (("A", None), ("B", "pinned"), ("C", "inside"))[:n], True, ("G", None)),
        "Q": (lambda n: (("A", None),)[:n], False, None),
        "P": (lambda n: (("A", None),)[:n], False, ("G", "pinned_keeper")),
    },
    {
        "A": _role("lead"),
        "B": _role("not this one"),
        "C": _role("not this one"),
        "G": _role("keeper"),
    },
    {
        # position model, heading function, its angle, avoid the own goal box
        "lead": (lambda bx, by, t: (bx - 1.0, by + t), runtime.heading_fixed, 0.5, False),
        "pinned": (_at(-4.2, -1.0), runtime.heading_face_opponent_goal, 0.0, True),
        "inside": (_at(-4.0, 0.5), runtime.heading_face_ball, 0.0, True),
        "keeper": (_at(-4.4, 0.0), runtime.heading_face_ball, 0.0, False),
        "pinned_keeper": (lambda bx, by, t: (-4.2, -1.0 + t), runtime.heading_fixed, 0.25, True),
    },
    BOX,
    CLEARANCE,
    HALF,
)


def test_a_formation_plans_its_slots_then_the_goalie():
    got = runtime.plan_targets(TABLES, "F", 2, True, QUESTION, 1.0, 2.0, 3.0)
    assert [t[:2] for t in got] == [("A", "lead"), ("B", "pinned"), ("G", "keeper")]
    # Slot 0 of a chase_time formation goes to the ball, with its sub-role's heading.
    assert got[0] == ("A", "lead", 1.0, 2.0, 0.5)
    # (-4.2, -1.0) is 0.3 m inside the grown box's -y side, 0.5 m inside its +x side.
    _, _, x, y, h = got[1]
    assert (x, y) == pytest.approx((-4.2, -1.3))
    assert h == pytest.approx(math.atan2(1.3, 4.5 + 4.2))
    # The goalie keeps its spot in the box and faces the ball at (1, 2).
    _, _, x, y, h = got[2]
    assert (x, y, h) == pytest.approx((-4.4, 0.0, math.atan2(2.0, 5.4)))


def test_all_three_slots_and_no_goalie_when_it_is_not_active():
    got = runtime.plan_targets(TABLES, "F", 3, False, QUESTION, 1.0, 2.0, 3.0)
    assert [t[:2] for t in got] == [("A", "lead"), ("B", "pinned"), ("C", "inside")]
    # (-4.0, 0.5): 0.3 m from the grown +x side, 0.8 m from +y: out through +x.
    _, _, x, y, h = got[2]
    assert (x, y) == pytest.approx((-3.7, 0.5))
    assert h == pytest.approx(math.atan2(2.0 - 0.5, 1.0 + 3.7))


def test_without_chase_time_slot_0_follows_its_position_model():
    got = runtime.plan_targets(TABLES, "Q", 1, True, QUESTION, 1.0, 2.0, 3.0)
    assert got == [("A", "lead", 0.0, 5.0, 0.5)]  # (bx - 1, by + game_time); no goalie slot
    assert all(type(v) is float for v in got[0][2:])


def test_a_pinned_goalie_sub_role_is_kept_and_placed_like_any_slot():
    got = runtime.plan_targets(TABLES, "P", 1, True, QUESTION, 1.0, 2.0, 0.1)
    assert got[0] == ("A", "lead", 0.0, 2.1, 0.5)
    # (-4.2, -0.9) at game time 0.1: 0.4 m inside the grown -y side, 0.5 m inside +x.
    role, sub_role, x, y, h = got[1]
    assert (role, sub_role, h) == ("G", "pinned_keeper", 0.25)
    assert (x, y) == pytest.approx((-4.2, -1.3))


def test_slot_sub_role_pinned_or_chosen():
    roles = TABLES[1]
    assert runtime.slot_sub_role(roles, "A", None, QUESTION) == "lead"
    assert runtime.slot_sub_role(roles, "A", "pinned", QUESTION) == "pinned"


def test_choosing_strategy_and_formation():
    by_players = {1: "alone", 3: "three"}
    assert runtime.choose_strategy(by_players, "default", 3) == "three"
    assert runtime.choose_strategy(by_players, "default", 2) == "default"
    strategies = {"s": lambda *q: "F" if q == QUESTION else "wrong"}
    assert runtime.choose_formation(strategies, "s", QUESTION) == "F"
