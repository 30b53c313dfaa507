"""What the playbook answers, worked out by hand for the small playbook of conftest.py."""

import math

import pytest

from playbook.evaluate import evaluate
from playbook.model import Slot
from playbook.situation import Situation


def roles(plan):
    return [(t.role, t.sub_role) for t in plan.targets]


def test_normal_chaser_targets_ball_and_others_follow_models(small_playbook):
    plan = evaluate(small_playbook, Situation(1.0, -0.5))
    assert (plan.strategy, plan.formation) == ("sWin", "Normal")
    assert roles(plan) == [
        ("CHASER", "CHASE_NORMAL"),
        ("DEFENDER", "DEFEND"),
        ("ATTACKER", "ATTACK_LEFT"),  # ball on the right (y < 0): attack the left wing
        ("GOALIE", "KEEPER"),
    ]
    chaser, defender, attacker, goalie = plan.targets
    assert (chaser.x, chaser.y) == (1.0, -0.5)
    # defender: clip((1 - 1.5, -0.5), (-2.3, -1), (-1, 1)) = (-1.0, -0.5)
    assert (defender.x, defender.y) == pytest.approx((-1.0, -0.5))
    # facing the ball from (-1, -0.5): straight along +x
    assert defender.heading == pytest.approx(0.0)
    # attacker: clip((2, 0.5), (0, 0.5), (2, 1.5)) = (2.0, 0.5)
    assert (attacker.x, attacker.y) == pytest.approx((2.0, 0.5))
    assert (goalie.x, goalie.y, goalie.heading) == (-2.8, 0.0, 0.0)


def test_mirror_sub_role_reflects_ball_and_position(small_playbook):
    plan = evaluate(small_playbook, Situation(1.0, 0.5))
    attacker = plan.targets[2]
    assert attacker.sub_role == "ATTACK_RIGHT"
    # mirror of ATTACK_LEFT for ball (1, -0.5) = (2, 0.5) -> reflected (2, -0.5)
    assert (attacker.x, attacker.y) == pytest.approx((2.0, -0.5))


def test_chaser_standing_on_ball_faces_opponent_goal(small_playbook):
    chaser = evaluate(small_playbook, Situation(0.0, 1.0)).targets[0]
    assert chaser.heading == pytest.approx(math.atan2(-1.0, 3.0))


def test_goalbox_pins_sub_roles(small_playbook):
    plan = evaluate(small_playbook, Situation(-2.8, 0.2))
    assert plan.formation == "Goalbox"
    assert roles(plan)[:3] == [
        ("DEFENDER", "LEFT_DEEP_BACK"),
        ("DEFENDER", "RIGHT_DEEP_BACK"),
        ("ATTACKER", "MIDFIELD"),
    ]
    left, right = plan.targets[0], plan.targets[1]
    assert (right.x, right.y) == (-2.2, -1.8)
    assert (left.x, left.y) == pytest.approx((-2.2, 1.8))


def test_roles_by_players_and_strategy_by_players(small_playbook):
    two = evaluate(small_playbook, Situation(0.0, 0.0, field_players=2))
    assert roles(two)[:2] == [("CHASER", "CHASE_NORMAL"), ("DEFENDER", "DEFEND")]
    one_box = evaluate(small_playbook, Situation(-2.8, 0.0, field_players=1))
    # one field player: strategy sSolo, which only knows Normal
    assert (one_box.strategy, one_box.formation) == ("sSolo", "Normal")
    forced = evaluate(small_playbook, Situation(-2.8, 0.0, field_players=1), strategy="sWin")
    assert roles(forced)[:1] == [("DEFENDER", "LEFT_DEEP_BACK")]


def test_chaser_around_box_stays_out_of_own_goal_box(small_playbook):
    # ball in the goal box but formation forced to Normal: CHASE_AROUND_BOX keeps 5 cm out
    plan = evaluate(small_playbook, Situation(-2.7, 0.0), formation="Normal")
    chaser = plan.targets[0]
    assert chaser.sub_role == "CHASE_AROUND_BOX"
    box = small_playbook.field.region("own_goal_box")
    assert not box.contains(chaser.x, chaser.y, margin=0.049)


def test_game_state_and_ball_lost_select_formations(small_playbook):
    assert evaluate(small_playbook, Situation(0.0, 0.0, game_state="READY")).formation == "Ready"
    assert evaluate(small_playbook, Situation(0.0, 0.0, ball_lost_for=5.0)).formation == "Finder"
    assert evaluate(small_playbook, Situation(0.0, 0.0, ball_lost_for=4.9)).formation == "Normal"


def test_path_moves_with_game_time(small_playbook):
    # open path (0,0)-(1,0) at 0.5 m/s: after 3 s it has walked 1.5 m: there and 0.5 back
    plan = evaluate(small_playbook, Situation(0.0, 0.0, ball_lost_for=9.0, game_time=3.0))
    searcher = plan.targets[0]
    assert searcher.sub_role == "SEARCH_ROAM"
    assert (searcher.x, searcher.y) == pytest.approx((0.5, 0.0))


def test_goalie_absent_when_inactive(small_playbook):
    plan = evaluate(small_playbook, Situation(0.0, 0.0, goalie_active=False))
    assert [t.role for t in plan.targets] == ["CHASER", "DEFENDER", "ATTACKER"]


def test_unknown_forced_names_raise(small_playbook):
    with pytest.raises(KeyError):
        evaluate(small_playbook, Situation(0.0, 0.0), formation="Nope")


def test_check_references_names_dangling_role(small_playbook):
    from dataclasses import replace

    broken = dict(small_playbook.formations)
    broken["Normal"] = replace(broken["Normal"], roles=(Slot("CHASER"), Slot("DEFENDR")))
    pb = replace(small_playbook, formations=broken)
    assert pb.check_references() == ["formations.Normal.roles[1]: unknown role 'DEFENDR'"]


@pytest.mark.parametrize(
    "kwargs",
    [
        {"ball_x": math.nan, "ball_y": 0.0},
        {"ball_x": 0.0, "ball_y": math.inf},
        {"ball_x": 0.0, "ball_y": 0.0, "game_state": "PLAYIN"},
        {"ball_x": 0.0, "ball_y": 0.0, "ball_lost_for": -1.0},
        {"ball_x": 0.0, "ball_y": 0.0, "field_players": -1},
    ],
)
def test_bad_situations_rejected(kwargs):
    with pytest.raises(ValueError):
        Situation(**kwargs)
