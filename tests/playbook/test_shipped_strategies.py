"""The playbooks shipped in strategies/ load cleanly and behave as the seed describes them
(Northern Bites 2008 report, section 4.2)."""

import itertools
import math
from pathlib import Path

import pytest

from playbook.evaluate import evaluate
from playbook.io import load
from playbook.positions import Mirror, Samples
from playbook.situation import Situation

STRATEGIES = Path(__file__).resolve().parents[2] / "strategies"
FILES = sorted(STRATEGIES.glob("*.yaml"))
MODELINE = "# yaml-language-server: $schema=../playbook/playbook.schema.json"


@pytest.fixture(scope="module")
def nbites():
    return load(STRATEGIES / "nbites2008.yaml")


@pytest.fixture(scope="module")
def defensive():
    return load(STRATEGIES / "defensive.yaml")


@pytest.fixture(scope="module")
def spl7():
    return load(STRATEGIES / "spl7.yaml")


def field_targets(plan):
    return [t for t in plan.targets if t.role != "GOALIE"]


def goalie_target(plan):
    (g,) = [t for t in plan.targets if t.role == "GOALIE"]
    return g


def grid(pb, nx=13, ny=9):
    b = pb.field.bounds
    xs = [b.x_min + i * (b.x_max - b.x_min) / (nx - 1) for i in range(nx)]
    ys = [b.y_min + j * (b.y_max - b.y_min) / (ny - 1) for j in range(ny)]
    return list(itertools.product(xs, ys))


# ---------------------------------------------------------------------------- every file


def test_the_three_playbooks_are_shipped():
    assert {f.name for f in FILES} >= {"nbites2008.yaml", "defensive.yaml", "spl7.yaml"}


@pytest.mark.parametrize("path", FILES, ids=lambda p: p.name)
def test_file_loads_and_starts_with_the_schema_modeline(path):
    assert path.read_text(encoding="utf-8").splitlines()[0] == MODELINE
    pb = load(path)
    assert pb.check_references() == []


@pytest.mark.parametrize("path", FILES, ids=lambda p: p.name)
def test_every_target_of_every_formation_stays_on_the_field(path):
    pb = load(path)
    bounds = pb.field.bounds
    for name in pb.formations:
        for n in range(1, pb.max_field_players + 1):
            for (x, y), game_time in itertools.product(grid(pb), (0.0, 47.0)):
                plan = evaluate(
                    pb, Situation(x, y, field_players=n, game_time=game_time), formation=name
                )
                assert len(field_targets(plan)) == n, (name, n)
                for t in plan.targets:
                    assert bounds.contains(t.x, t.y, 1e-9), (name, n, x, y, t)
                    assert math.isfinite(t.heading)


# ------------------------------------------------------------------------ nbites2008: sWin


def test_nbites_is_the_seeds_system(nbites):
    assert (nbites.field.name, nbites.team_size, nbites.max_field_players) == ("nao2008", 4, 3)
    assert list(nbites.strategies) == ["sWin"]
    assert set(nbites.formations) == {"Normal", "KickoffPlay", "Kickoff", "Goalbox", "Finder"}
    assert set(nbites.roles) == {"CHASER", "ATTACKER", "DEFENDER", "SEARCHER", "GOALIE"}
    assert {"CHASE_NORMAL", "CHASE_AROUND_BOX", "LEFT_DEEP_BACK", "RIGHT_DEEP_BACK"} <= set(
        nbites.sub_roles
    )
    models = [s.position for s in nbites.sub_roles.values()]
    assert any(isinstance(m, Samples) and m.mirror_y for m in models)
    assert any(isinstance(m, Mirror) for m in models)


def test_goalbox_two_deep_backs_beside_the_box_and_one_near_midfield(nbites):
    box = nbites.field.region("own_goal_box")
    for ball in [(-2.7, 0.3), (-2.9, -1.2), (-2.5, 1.4), (-3.0, 0.0)]:
        plan = evaluate(nbites, Situation(*ball))
        assert plan.formation == "Goalbox"
        left, right, attacker = field_targets(plan)
        assert [t.role for t in (left, right, attacker)] == ["DEFENDER", "DEFENDER", "ATTACKER"]
        assert (left.sub_role, right.sub_role) == ("LEFT_DEEP_BACK", "RIGHT_DEEP_BACK")
        assert left.y > 0 > right.y
        for back in (left, right):
            assert not box.contains(back.x, back.y)  # no illegal defender
            assert box.x_min <= back.x <= box.x_max + 0.3  # to the side of the box
        assert abs(attacker.x) < 1.0
        # "the goalie becomes responsible for controlling the ball"
        keeper = goalie_target(plan)
        assert (keeper.sub_role, keeper.x, keeper.y) == ("GOALIE_CHASE", *ball)


def test_ten_centimetre_buffer_at_the_goal_box(nbites):
    # 3 cm outside the box: field players still play Normal, the goalie already chases
    plan = evaluate(nbites, Situation(-2.37, 0.0))
    assert plan.formation == "Normal"
    assert goalie_target(plan).sub_role == "GOALIE_CHASE"
    chaser = field_targets(plan)[0]
    assert chaser.sub_role == "CHASE_AROUND_BOX"
    # 3 cm inside: still not the field players' give-up point (5 cm)
    assert evaluate(nbites, Situation(-2.43, 0.0)).formation == "Normal"
    # 6 cm inside: Goalbox
    assert evaluate(nbites, Situation(-2.46, 0.0)).formation == "Goalbox"
    # 10 cm outside: the goalie stays in goal
    assert goalie_target(evaluate(nbites, Situation(-2.3, 0.0))).sub_role == "GOALIE_NORMAL"


def test_chase_around_box_keeps_the_chaser_out_of_the_box(nbites):
    box = nbites.field.region("own_goal_box")
    for ball in [(-2.2, 0.5), (-2.35, -1.0), (-2.97, 1.47), (-2.6, 1.6)]:
        plan = evaluate(nbites, Situation(*ball))
        assert plan.formation == "Normal", ball
        chaser = field_targets(plan)[0]
        assert chaser.sub_role == "CHASE_AROUND_BOX"
        assert not box.contains(chaser.x, chaser.y)
    plan = evaluate(nbites, Situation(1.0, 0.0))
    assert field_targets(plan)[0].sub_role == "CHASE_NORMAL"


def test_finder_after_five_seconds_without_the_ball(nbites):
    assert evaluate(nbites, Situation(0.0, 0.0, ball_lost_for=4.9)).formation == "Normal"
    plans = [
        evaluate(nbites, Situation(0.5, 0.5, ball_lost_for=6.0, game_time=t)) for t in (0.0, 20.0)
    ]
    assert {p.formation for p in plans} == {"Finder"}
    a, b = (field_targets(p) for p in plans)
    assert [t.role for t in a] == ["SEARCHER"] * 3
    moved = [math.hypot(s.x - e.x, s.y - e.y) > 1.0 for s, e in zip(a, b, strict=True)]
    assert sorted(moved) == [False, False, True]  # "two ... static ... a third ... roam"


def test_kickoff_setup_defender_centre_wing(nbites):
    for state in ("READY", "SET"):
        plan = evaluate(nbites, Situation(0.0, 0.0, game_state=state))
        assert plan.formation == "Kickoff"
        by_role = {t.role: t for t in field_targets(plan)}
        assert set(by_role) == {"CHASER", "DEFENDER", "ATTACKER"}
        assert by_role["DEFENDER"].x < -1.0  # "in position to start playing defense"
        assert abs(by_role["CHASER"].y) < 0.2 and by_role["CHASER"].x > -1.0  # "in the center"
        assert abs(by_role["ATTACKER"].y) > 1.0  # "on the wing"
        for t in plan.targets:
            assert t.x <= 0.0  # all in the own half
            assert math.hypot(t.x, t.y) > nbites.field.centre_circle_diameter / 2


def test_kickoff_has_setups_for_one_and_two_field_players(nbites):
    full = field_targets(evaluate(nbites, Situation(0.0, 0.0, game_state="READY")))
    one = field_targets(evaluate(nbites, Situation(0.0, 0.0, game_state="READY", field_players=1)))
    two = field_targets(evaluate(nbites, Situation(0.0, 0.0, game_state="READY", field_players=2)))
    assert (len(one), len(two)) == (1, 2)
    assert one[0].role == "CHASER"
    assert [t.role for t in two] == ["CHASER", "DEFENDER"]
    assert two[1].sub_role != full[1].sub_role  # its own set-up, not the first two of three


def test_kickoff_play_keeps_roles_then_normal(nbites):
    plan = evaluate(nbites, Situation(0.3, 0.0, since_kickoff=3.0))
    assert plan.formation == "KickoffPlay"
    assert nbites.formations["KickoffPlay"].hold > 0
    chaser, defender, attacker = field_targets(plan)
    assert (chaser.x, chaser.y) == (0.3, 0.0)
    assert attacker.x > 0.3 and attacker.y > 1.0  # "move up the wing"
    assert defender.x < -1.0
    assert evaluate(nbites, Situation(0.3, 0.0, since_kickoff=30.0)).formation == "Normal"
    # Kickoff Play only once play has begun
    ready = Situation(0.0, 0.0, game_state="READY", since_kickoff=0.0)
    assert evaluate(nbites, ready).formation == "Kickoff"


def test_normal_chaser_defender_attacker(nbites):
    goal = nbites.field.own_goal
    for x, y in grid(nbites):
        if x < -2.2:  # at the goal box other formations and sub-roles take over
            continue
        plan = evaluate(nbites, Situation(x, y))
        assert plan.formation == "Normal"
        chaser, defender, attacker = field_targets(plan)
        assert [t.role for t in (chaser, defender, attacker)] == ["CHASER", "DEFENDER", "ATTACKER"]
        assert (chaser.x, chaser.y) == (x, y)  # one, and only one, robot goes to the ball
        # the defender stands between the ball and the own goal
        assert math.dist((defender.x, defender.y), goal) < math.dist((x, y), goal)
        assert defender.x < x
        # the attacker waits upfield of the defender on the far wing
        assert attacker.x > defender.x
        if abs(y) > 0.2:
            assert attacker.y * y < 0
    # fewer field players keep the first slots: a chaser, then a defender
    assert [t.role for t in field_targets(evaluate(nbites, Situation(1, 1, field_players=2)))] == [
        "CHASER",
        "DEFENDER",
    ]


def test_goalie_guards_the_goal(nbites):
    for x, y in grid(nbites):
        keeper = goalie_target(evaluate(nbites, Situation(x, y)))
        if keeper.sub_role == "GOALIE_NORMAL":
            assert keeper.x == pytest.approx(-2.8) and abs(keeper.y) <= 0.6


# ------------------------------------------------------------------- defensive: sDefensive


def test_defensive_every_formation_has_two_defenders_at_full_strength(defensive):
    assert list(defensive.strategies) == ["sDefensive"]
    assert defensive.max_field_players == 3
    for name in defensive.formations:
        for x, y in grid(defensive, 7, 5):
            plan = evaluate(defensive, Situation(x, y), formation=name)
            assert [t.role for t in field_targets(plan)].count("DEFENDER") == 2, name


def test_defensive_always_fields_two_defenders_with_two_or_more(defensive):
    states = [
        dict(game_state="READY"),
        dict(),
        dict(since_kickoff=2.0),
        dict(ball_lost_for=8.0, game_time=30.0),
    ]
    seen = set()
    for n, extra, (x, y) in itertools.product((2, 3), states, grid(defensive, 9, 5)):
        plan = evaluate(defensive, Situation(x, y, field_players=n, **extra))
        seen.add(plan.formation)
        assert [t.role for t in field_targets(plan)].count("DEFENDER") == 2, (n, extra, x, y)
    assert seen == set(defensive.formations)


def test_defensive_clearer_chases_only_in_the_back_third(defensive):
    back = evaluate(defensive, Situation(-1.5, 0.5, field_players=2))
    up = evaluate(defensive, Situation(1.5, 0.5, field_players=2))
    assert back.formation == up.formation == "TwoBacks"
    clearer = [t for t in field_targets(back) if t.sub_role == "CLEARER"][0]
    assert (clearer.x, clearer.y) == (-1.5, 0.5)
    clearer = [t for t in field_targets(up) if t.sub_role == "CLEARER"][0]
    assert clearer.x == -1.0


# ---------------------------------------------------------------------------- spl7: 7 a side


def test_spl7_is_seven_a_side(spl7):
    assert (spl7.field.name, spl7.team_size, spl7.max_field_players) == ("spl", 7, 6)
    assert spl7.strategy_for(6).name == spl7.strategy_for(3).name == "sWin7"
    assert spl7.strategy_for(1).name == spl7.strategy_for(2).name == "sHold"


def test_spl7_full_strength_normal(spl7):
    box = spl7.field.region("own_goal_box")
    for x, y in grid(spl7):
        plan = evaluate(spl7, Situation(x, y))
        if box.contains(x, y, 0.5):
            continue
        assert plan.formation == "Normal"
        fts = field_targets(plan)
        assert len(fts) == 6 and len(plan.targets) == 7
        roles = [t.role for t in fts]
        assert roles[0] == "CHASER" and roles.count("CHASER") == 1
        assert roles.count("DEFENDER") == 2 and roles.count("ATTACKER") == 2
        for a, b in itertools.combinations(plan.targets, 2):
            assert math.hypot(a.x - b.x, a.y - b.y) > 0.2, (x, y, a, b)


def test_spl7_line_ups_for_every_number_of_field_players(spl7):
    for n in range(1, 7):
        plan = evaluate(spl7, Situation(1.0, -0.5, field_players=n))
        assert len(field_targets(plan)) == n
        roles = [t.role for t in field_targets(plan)]
        if n >= 2:
            assert "DEFENDER" in roles
        if n >= 3:
            assert roles[0] == "CHASER"


def test_spl7_kickoff_in_own_half_outside_the_centre_circle(spl7):
    radius = spl7.field.centre_circle_diameter / 2
    for n in range(1, 7):
        plan = evaluate(spl7, Situation(0.0, 0.0, game_state="READY", field_players=n))
        assert plan.formation == "Kickoff"
        for t in plan.targets:
            assert t.x < 0 and math.hypot(t.x, t.y) > radius
        pts = {(round(t.x, 3), round(t.y, 3)) for t in plan.targets}
        assert len(pts) == len(plan.targets)
