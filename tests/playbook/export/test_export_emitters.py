"""The export's emitters, one model or condition at a time, against the code written out by
hand: what each generated function says it does (its docstring), the call it makes, the data
it carries, and the located error for what cannot be exported."""

from __future__ import annotations

import types

import pytest

from playbook import conditions as c
from playbook.export.conditions_code import expression
from playbook.export.positions_code import PositionCode, check_mirrors, heading_code, position_code
from playbook.field import SPL
from playbook.positions import (
    BallOffset,
    FaceBall,
    FaceOpponentGoal,
    FixedHeading,
    FixedPoint,
    Mirror,
    Path,
    Sample,
    Samples,
    TeamSamples,
)


def test_fixed_point_and_ball_offset():
    assert position_code(FixedPoint((1, -0.5)), "S") == PositionCode(
        "point: a fixed point.", ("return (1, -0.5)",)
    )
    box = BallOffset((-1, 0.5), (-3, -2), (0, 2))
    assert position_code(box, "S") == PositionCode(
        "ball_offset (box): clip(ball + offset, min, max).",
        ("return ball_offset(bx, by, -1, 0.5, -3, -2, 0, 2)",),
    )
    line = BallOffset((0, 0), (-2, -1), (-2, 1))
    assert position_code(line, "S").doc == "ball_offset (x-line): clip(ball + offset, min, max)."


def test_samples_single_and_on_a_line():
    one = Samples((Sample((1, 1), (0.5, 0.5)),))
    assert position_code(one, "S") == PositionCode(
        "samples: 1 drawn (1 in all), a single sample.",
        (
            "return interpolate(",
            "    bx, by, _BALLS_S, _TARGETS_S, _TRIANGLES_S, _EDGES_S",
            ")",
        ),
        (
            "_BALLS_S = (\n    (1, 1),\n)",
            "_TARGETS_S = (\n    (0.5, 0.5),\n)",
            "_TRIANGLES_S = ()",
            "_EDGES_S = ()",
        ),
    )
    # two samples on y = 0 mirror onto themselves: still two, one segment
    line = Samples((Sample((1, 0), (0, 0)), Sample((2, 0), (1, 0))), mirror_y=True)
    code = position_code(line, "L")
    assert code.doc == (
        "samples: 2 drawn, mirrored in y (2 in all), on one line: blended along its 1 segments."
    )
    assert code.data[3] == "_EDGES_L = (\n    (0, 1),\n)"


def test_samples_triangle_and_mirror_count():
    tri = Samples((Sample((0, 1), (0, 0)), Sample((1, 1), (1, 0)), Sample((0, 2), (0, 1))),
                  mirror_y=True)  # fmt: skip
    # three drawn, three mirror images: six in all
    assert position_code(tri, "T").doc.startswith("samples: 3 drawn, mirrored in y (6 in all), ")
    plain = Samples((Sample((0, 1), (0, 0)), Sample((1, 1), (1, 0)), Sample((0, 2), (0, 1))))
    assert position_code(plain, "T").doc == (
        "samples: 3 drawn (3 in all), blended over 1 precomputed Delaunay triangles."
    )


def test_paths_and_mirrors():
    open_path = Path(((0, 0), (1, 0)), speed=0.25, closed=False)
    assert position_code(open_path, "P") == PositionCode(
        "path: 2 waypoints at 0.25 m/s, open, walked there and back, from game time 0.",
        ("return path_point(_WAYPOINTS_P, False, 0.25, game_time)",),
        ("_WAYPOINTS_P = (\n    (0, 0),\n    (1, 0),\n)",),
    )
    closed = position_code(Path(((0, 0),), speed=0.5), "P")
    assert closed.doc == "path: 1 waypoints at 0.5 m/s, closed, from game time 0."
    assert closed.body == ("return path_point(_WAYPOINTS_P, True, 0.5, game_time)",)
    assert position_code(Mirror("OTHER"), "M") == PositionCode(
        "mirror: sub_role_OTHER for the ball reflected in the x axis, reflected back.",
        ("mx, my = mirror_y(bx, by)", "x, y = sub_role_OTHER(mx, my, game_time)",
         "return mirror_y(x, y)"),
    )  # fmt: skip


def test_headings():
    assert heading_code(FaceBall(), "S") == ("heading_face_ball", "0.0")
    assert heading_code(FixedHeading(0.5), "S") == ("heading_fixed", "0.5")
    assert heading_code(FaceOpponentGoal(), "S") == ("heading_face_opponent_goal", "0.0")


def forced(obj, **fields):
    """A frozen model with fields set past its own checks, as a hostile caller could."""
    for k, v in fields.items():
        object.__setattr__(obj, k, v)
    return obj


@pytest.mark.parametrize(
    ("make", "message"),
    [
        (lambda: position_code(object(), "S"),
         "S: cannot export position type object; known: point, ball_offset, samples, "
         "team_samples, path, mirror"),
        (lambda: heading_code(object(), "S"),
         "S: cannot export heading type object; known: face_ball, fixed, face_opponent_goal"),
        (lambda: position_code(forced(FixedPoint((0, 0)), at=("a", 0)), "S"),
         "S.at: expected a number, got str"),
        (lambda: position_code(forced(BallOffset((0, 0), (0, 0), (1, 1)), offset=(0, "a")), "S"),
         "S.position.offset: expected a number, got str"),
        (lambda: position_code(forced(BallOffset((0, 0), (0, 0), (1, 1)), minimum=("a", 0)),
                               "S"), "S.position.min: expected a number, got str"),
        (lambda: position_code(forced(BallOffset((0, 0), (0, 0), (1, 1)), maximum=(0, "a")),
                               "S"), "S.position.max: expected a number, got str"),
        (lambda: position_code(Samples(()), "S"), "S.samples: at least one sample is needed"),
        (lambda: position_code(TeamSamples((), formation="F"), "S"),
         "S.position: at least one sample is needed"),
        (lambda: position_code(TeamSamples((Sample((0, 0), (0, 0)),), formation="1F"), "S"),
         "S.position.formation: '1F' is not a name"),
        (lambda: position_code(Path(()), "S"), "S.path: at least one waypoint is needed"),
        (lambda: position_code(Path(((0, 0),), speed="x"), "S"),
         "S.path.speed: expected a number, got str"),
        (lambda: position_code(Path((("a", 0),)), "S"), "S.path: expected a number, got str"),
        (lambda: position_code(Mirror("1x"), "S"), "S.position.of: '1x' is not a name"),
        (lambda: heading_code(forced(FixedHeading(0.0), angle="a"), "S"),
         "S.heading.angle: expected a number, got str"),
    ],
)  # fmt: skip
def test_what_cannot_be_exported_is_located(make, message):
    with pytest.raises(ValueError, match="^" + message.replace("(", r"\(").replace(")", r"\)")):
        make()


def test_samples_that_are_not_numbers_are_located():
    bad = Samples((Sample((0, 0), (0, 0)),))
    object.__setattr__(bad, "samples", (Sample((0, 0), ("a", 0)),))
    bad.__dict__.pop("effective", None)
    bad.__dict__.pop("triangulation", None)
    with pytest.raises(ValueError, match="^S.samples: expected a number, got str$"):
        position_code(bad, "S")


def test_mirror_chains_are_checked():
    def sub(model):
        return types.SimpleNamespace(position=model)

    with pytest.raises(ValueError, match=r"^sub_roles\.A\.position\.of: unknown sub-role 'B'$"):
        check_mirrors({"A": sub(Mirror("B"))})
    with pytest.raises(ValueError, match=r"^sub_roles\.B\.position\.of: unknown sub-role 'C'$"):
        check_mirrors({"A": sub(Mirror("B")), "B": sub(Mirror("C"))})
    with pytest.raises(ValueError, match=r"^sub_roles\.A: mirror loop A -> B -> A$"):
        check_mirrors({"A": sub(Mirror("B")), "B": sub(Mirror("A"))})
    check_mirrors({"A": sub(Mirror("B")), "B": sub(FixedPoint((0, 0)))})


@pytest.mark.parametrize(
    ("cond", "code"),
    [
        (c.ALWAYS, "True"),
        (c.BallIn("own_goal_box", 0.05), "in_rect(bx, by, *REGION_OWN_GOAL_BOX, 0.05)"),
        (c.BallIn("middle_third"), "in_rect(bx, by, *REGION_MIDDLE_THIRD, 0.0)"),
        (c.BallInRect(-1, 0, 1, 2.5), "in_rect(bx, by, -1, 0, 1, 2.5, 0.0)"),
        (c.BallSide("left"), "by >= 0.0"),
        (c.BallSide("right"), "not by >= 0.0"),
        (c.BallLostFor(5), "ball_lost_for >= 5"),
        (c.SinceKickoffBelow(10.5), "since_kickoff < 10.5"),
        (c.GameStateIs(("PLAYING",)), "game_state in ('PLAYING',)"),
        (c.GameStateIs(("READY", "SET")), "game_state in ('READY', 'SET')"),
        (c.FieldPlayers(1, 3), "1 <= field_players <= 3"),
        (c.GoalieActive(True), "goalie_active == True"),
        (c.All(()), "True"),
        (c.Any(()), "False"),
        (c.All((c.ALWAYS, c.BallSide("left"))), "(True) and (by >= 0.0)"),
        (c.Any((c.BallLostFor(1), c.GoalieActive(False))),
         "(ball_lost_for >= 1) or (goalie_active == False)"),
        (c.Not(c.BallSide("left")), "not (by >= 0.0)"),
    ],
)  # fmt: skip
def test_condition_code(cond, code):
    assert expression(cond, SPL) == code


@pytest.mark.parametrize(
    ("make", "message"),
    [
        (lambda: forced(c.BallIn("own_goal_box"), region="moon"),
         "ball_in: unknown region 'moon'; known: field, own_half"),
        (lambda: forced(c.BallIn("own_goal_box"), margin="a"),
         "ball_in.margin: expected a number, got str"),
        (lambda: forced(c.BallInRect(0, 0, 1, 1), y_max="a"),
         "ball_in_rect: expected a number, got str"),
        (lambda: forced(c.BallSide("left"), side="up"),
         "ball_side: expected left or right, got 'up'"),
        (lambda: forced(c.BallLostFor(1), seconds="a"), "ball_lost_for: expected a number"),
        (lambda: forced(c.SinceKickoffBelow(1), seconds="a"),
         "since_kickoff_below: expected a number"),
        (lambda: forced(c.GameStateIs(("PLAYING",)), states=("NAPPING",)),
         "game_state: unknown state 'NAPPING'; known: INITIAL, READY"),
        (lambda: forced(c.FieldPlayers(1, 2), minimum="a"), "field_players.min: expected a number"),
        (lambda: forced(c.FieldPlayers(1, 2), maximum="a"), "field_players.max: expected a number"),
        (lambda: forced(c.GoalieActive(True), active=1), "goalie_active: expected true or false"),
        (lambda: object(), "cannot export condition object; known: all, always, any, ball_in, "),
    ],
)  # fmt: skip
def test_conditions_that_cannot_be_exported_are_located(make, message):
    with pytest.raises(ValueError, match="^" + message.replace("(", r"\(").replace(")", r"\)")):
        expression(make(), SPL)
