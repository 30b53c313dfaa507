"""Every position type, and every heading type, against positions worked out by hand.

The library's preview, PlanView and the exported module all compute positions through one
core (playbook/runtime.py), so comparing them with each other cannot catch a bug in it. These
cases are independent: each expected value is derived in its comment from the 2008 editor's
definition of the type, at interior points, on edges and at corners.
"""

import math

import pytest

from playbook.field import NAO2008
from playbook.positions import (
    POSITION_TYPES,
    BallOffset,
    FaceBall,
    FaceOpponentGoal,
    FixedHeading,
    FixedPoint,
    Mirror,
    Path,
    PositionContext,
    Sample,
    Samples,
    TeamSamples,
    model_type,
    normalise_angle,
    triangulate,
)


def ctx(game_time=0.0, models=None):
    return PositionContext(NAO2008, game_time, (models or {}).__getitem__)


def test_fixed_point_ignores_the_ball():
    for ball in ((0.0, 0.0), (3.0, 2.0), (-3.0, -2.0)):
        assert FixedPoint((-2.5, 0.5)).position(ball, ctx()) == (-2.5, 0.5)


# A box offset: stand 1 m behind the ball and 0.5 m to its right, within x in [-2.5, 0],
# y in [-1, 1].
BOX = BallOffset(offset=(-1.0, -0.5), minimum=(-2.5, -1.0), maximum=(0.0, 1.0))


@pytest.mark.parametrize(
    "ball, want",
    [
        ((0.5, 0.75), (-0.5, 0.25)),  # interior: ball + offset
        ((2.0, 0.75), (0.0, 0.25)),  # past the +x edge: x clipped to 0
        ((-3.0, 0.75), (-2.5, 0.25)),  # past the -x edge
        ((0.5, 2.0), (-0.5, 1.0)),  # past the +y edge: y clipped to 1
        ((0.5, -1.0), (-0.5, -1.0)),  # past the -y edge
        ((1.0, 1.5), (0.0, 1.0)),  # exactly on the +x, +y corner
        ((3.0, 2.0), (0.0, 1.0)),  # beyond the +x, +y corner
        ((-3.0, -2.0), (-2.5, -1.0)),  # beyond the -x, -y corner
        ((-3.0, 2.0), (-2.5, 1.0)),  # beyond the -x, +y corner
    ],
)
def test_ball_offset_box(ball, want):
    assert BOX.position(ball, ctx()) == pytest.approx(want)


def test_ball_offset_limits_default_to_the_outer_lines():
    # the 2008 field is 6 m x 4 m
    assert BallOffset.default_limits(NAO2008) == ((-3.0, -2.0), (3.0, 2.0))


def test_ball_offset_lines_and_point():
    x_line = BallOffset((0.0, 0.0), (-2.0, -1.0), (-2.0, 1.0))
    assert x_line.variant == "x_line"
    assert x_line.position((1.0, 0.5), ctx()) == (-2.0, 0.5)  # follows the ball in y
    assert x_line.position((1.0, 1.5), ctx()) == (-2.0, 1.0)  # up to the line's end
    y_line = BallOffset((0.5, 0.0), (-1.0, 0.25), (1.0, 0.25))
    assert y_line.variant == "y_line"
    assert y_line.position((0.0, -1.0), ctx()) == (0.5, 0.25)  # follows the ball in x
    assert y_line.position((2.0, -1.0), ctx()) == (1.0, 0.25)
    point = BallOffset((0.5, 0.5), (-1.0, 0.25), (-1.0, 0.25))
    assert point.variant == "point"
    assert point.position((2.0, -1.0), ctx()) == (-1.0, 0.25)


# Four samples on a 2 m x 2 m square whose targets do not lie on one plane:
# ball (0,0) -> (-2, 0), (2,0) -> (-1, 0), (2,2) -> (-1, 1), (0,2) -> (-2, 2). Delaunay may
# split a square along either diagonal, so only what does not depend on the split is checked
# here: the samples themselves, the hull's sides and the outside. The interior is checked on a
# single triangle below.
def test_samples_corners_edges_and_outside():
    s = Samples(
        (
            Sample((0.0, 0.0), (-2.0, 0.0)),
            Sample((2.0, 0.0), (-1.0, 0.0)),
            Sample((2.0, 2.0), (-1.0, 1.0)),
            Sample((0.0, 2.0), (-2.0, 2.0)),
        )
    )
    # at each corner sample: its own target
    for sample in s.samples:
        assert s.position(sample.ball, ctx()) == pytest.approx(sample.target)
    # on the hull edge y = 0 halfway: the mean of (-2, 0) and (-1, 0)
    assert s.position((1.0, 0.0), ctx()) == pytest.approx((-1.5, 0.0))
    # on the hull edge x = 0, a quarter of the way from (0,0) to (0,2): (-2, 0.5)
    assert s.position((0.0, 0.5), ctx()) == pytest.approx((-2.0, 0.5))
    # outside below the edge y = 0: projected to (1.5, 0): 3/4 of the way from -2 to -1
    assert s.position((1.5, -3.0), ctx()) == pytest.approx((-1.25, 0.0))
    # outside beyond the (2, 2) corner: that corner's target
    assert s.position((4.0, 5.0), ctx()) == pytest.approx((-1.0, 1.0))
    # outside beyond the (0, 0) corner
    assert s.position((-1.0, -1.0), ctx()) == pytest.approx((-2.0, 0.0))


def test_samples_interior_of_one_triangle():
    # One triangle (1, 1), (3, 1), (1, 3) with targets (0, 0), (2, 0), (0, 1): the plane
    # through them is ((x - 1), (y - 1) / 2). At the centroid (5/3, 5/3): (2/3, 1/3).
    s = Samples(
        (
            Sample((1.0, 1.0), (0.0, 0.0)),
            Sample((3.0, 1.0), (2.0, 0.0)),
            Sample((1.0, 3.0), (0.0, 1.0)),
        )
    )
    assert s.position((5.0 / 3.0, 5.0 / 3.0), ctx()) == pytest.approx((2.0 / 3.0, 1.0 / 3.0))
    assert s.position((2.5, 1.25), ctx()) == pytest.approx((1.5, 0.125))
    # on the hypotenuse (2, 2): halfway between (2, 0) and (0, 1)
    assert s.position((2.0, 2.0), ctx()) == pytest.approx((1.0, 0.5))


def test_samples_mirror_y_reflects_targets_too():
    # one sample off the axis and one on it; mirroring adds (1, -1) -> (0.5, -0.75)
    s = Samples((Sample((1.0, 1.0), (0.5, 0.75)), Sample((0.0, 0.0), (-1.0, 0.0))), mirror_y=True)
    assert [x.ball for x in s.effective] == [(1.0, 1.0), (0.0, 0.0), (1.0, -1.0)]
    assert s.effective[2].target == (0.5, -0.75)
    assert s.position((1.0, -1.0), ctx()) == pytest.approx((0.5, -0.75))
    # without mirror_y the samples are taken as they are
    plain = Samples((Sample((1.0, 1.0), (0.5, 0.75)),))
    assert plain.effective == plain.samples


def test_single_sample_everywhere():
    s = Samples((Sample((1.0, 1.0), (0.25, -0.5)),))
    assert s.position((-3.0, 2.0), ctx()) == (0.25, -0.5)


SQUARE_PATH = ((0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0))


@pytest.mark.parametrize(
    "t, want",
    [
        (0.0, (0.0, 0.0)),  # the start
        (2.5, (0.5, 0.0)),  # 0.5 m along the first leg at 0.2 m/s
        (7.5, (1.0, 0.5)),  # 1.5 m: halfway up the second leg
        (10.0, (1.0, 1.0)),  # 2 m: the second corner
        (17.5, (0.0, 0.5)),  # 3.5 m: on the closing leg
        (22.5, (0.5, 0.0)),  # 4.5 m: round again
    ],
)
def test_closed_path_at_the_default_speed(t, want):
    assert Path(SQUARE_PATH).position((0.0, 0.0), ctx(t)) == pytest.approx(want)


@pytest.mark.parametrize(
    "t, want",
    [
        (5.0, (1.0, 0.0)),  # 1 m out
        (15.0, (0.0, 1.0)),  # 3 m: the far end of the open path
        (17.5, (0.5, 1.0)),  # 3.5 m: 0.5 m back along the last leg
        (22.5, (1.0, 0.5)),  # 4.5 m: back down the middle leg
        (27.5, (0.5, 0.0)),  # 5.5 m: back along the first leg
        (30.0, (0.0, 0.0)),  # 6 m: home, then out again
    ],
)
def test_open_path_walks_back(t, want):
    path = Path(SQUARE_PATH, speed=0.2, closed=False)
    assert path.position((2.0, 2.0), ctx(t)) == pytest.approx(want)


def test_mirror_reflects_ball_and_position():
    # the other sub-role stands at ball + (-1, 0.25) within x in [-3, 0], y in [-2, 2].
    # Ball (1, 0.5) reflected: (1, -0.5); there the other stands at (0, -0.25); reflected back:
    # (0, 0.25).
    other = BallOffset((-1.0, 0.25), (-3.0, -2.0), (0.0, 2.0))
    m = Mirror("RIGHT")
    assert m.position((1.0, 0.5), ctx(models={"RIGHT": other})) == pytest.approx((0.0, 0.25))
    # Of a fixed point (-2, -1): always (-2, 1)
    fixed = FixedPoint((-2.0, -1.0))
    assert m.position((0.3, 0.7), ctx(models={"RIGHT": fixed})) == (-2.0, 1.0)


def test_mirror_of_a_path_reads_the_game_time():
    # the other sub-role walks the square at 0.2 m/s: at t = 7.5 s it is at (1, 0.5);
    # the mirror stands at (1, -0.5)
    m = Mirror("WALKER")
    got = m.position((0.0, 0.0), ctx(7.5, models={"WALKER": Path(SQUARE_PATH)}))
    assert got == pytest.approx((1.0, -0.5))


def test_face_ball_heading():
    field = NAO2008
    # from (0, 0) toward the ball at (1, 1): 45 degrees
    assert FaceBall().heading((0.0, 0.0), (1.0, 1.0), field) == pytest.approx(math.pi / 4)
    # standing on the ball at (0, 1): face the opponent goal centre (3, 0): atan2(-1, 3)
    assert FaceBall().heading((0.0, 1.0), (0.0, 1.0), field) == pytest.approx(math.atan2(-1, 3))


def test_headings_standing_on_the_opponent_goal_centre_face_along_plus_x():
    # Nothing to face from the goal centre itself: the fallback is heading 0 (toward +x).
    goal = (NAO2008.half_length, 0.0)
    assert FaceBall().heading(goal, goal, NAO2008) == 0.0
    assert FaceOpponentGoal().heading(goal, (0.0, 0.0), NAO2008) == 0.0


def test_face_opponent_goal_and_fixed_heading():
    field = NAO2008
    assert FaceOpponentGoal().heading((1.0, -2.0), (0.0, 0.0), field) == pytest.approx(
        math.atan2(2.0, 2.0)
    )
    assert FixedHeading(1.25).heading((1.0, -2.0), (0.0, 0.0), field) == 1.25
    assert FixedHeading().heading((1.0, -2.0), (0.0, 0.0), field) == 0.0


@pytest.mark.parametrize(
    "a, want",
    [
        (0.5, 0.5),
        (math.pi, math.pi),  # the interval is (-pi, pi]: pi stays
        (-math.pi, math.pi),  # -pi becomes pi
        (3.0 * math.pi / 2.0, -math.pi / 2.0),
        (-3.0 * math.pi / 2.0, math.pi / 2.0),
        (2.0 * math.pi + 0.25, 0.25),
        (-2.0 * math.pi - 0.25, -0.25),
        (4.0 * math.pi + 0.25, 0.25),
        (3.5 * math.pi, -math.pi / 2.0),
    ],
)
def test_normalise_angle(a, want):
    assert normalise_angle(a) == pytest.approx(want)


def test_path_defaults_are_the_roaming_searcher():
    # 0.2 m/s, looping
    p = Path(SQUARE_PATH)
    assert (p.speed, p.closed) == (0.2, True)


def test_the_registries_and_unknown_names():
    assert set(POSITION_TYPES) == {
        "point", "ball_offset", "samples", "team_samples", "path", "mirror"
    }  # fmt: skip
    assert model_type("path") is Path
    with pytest.raises(
        KeyError,
        match="unknown position type 'pathh'; known: point, ball_offset, samples, team_samples, path",
    ):
        model_type("pathh")


@pytest.mark.parametrize(
    "points, want",
    [
        # on a line along -x: ordered by x ascending whatever the input order
        (((2.0, 0.0), (0.0, 0.0), (1.0, 0.0)), ((1, 2), (2, 0))),
        # a vertical line: ordered by y ascending
        (((0.0, 3.0), (0.0, 1.0), (0.0, 2.0)), ((1, 2), (2, 0))),
        # a line falling to the right: ordered by x ascending
        (((1.0, -1.0), (-1.0, 1.0), (0.0, 0.0)), ((1, 2), (2, 0))),
        # two points are a line too
        (((1.0, 1.0), (0.0, 0.0)), ((1, 0),)),
        # lines away from the origin
        (((10.0, 1.0), (12.0, 1.0), (11.0, 1.0)), ((0, 2), (2, 1))),
        (((2.0, -1.0), (2.0, 1.0), (2.0, 0.0)), ((0, 2), (2, 1))),
        (((2.0, 1.0), (4.0, -1.0)), ((0, 1),)),
        (((-1.0, 1.0), (1.0, -1.0)), ((0, 1),)),
    ],
)
def test_triangulate_collinear_orders_along_the_line(points, want):
    tri = triangulate(points)
    assert tri.triangles == ()
    assert tri.edges == want


def test_triangulate_nearly_collinear_is_a_line():
    # 1e-12 m off the line: not a usable triangle
    tri = triangulate(((0.0, 0.0), (1.0, 1e-12), (2.0, 0.0)))
    assert tri.triangles == ()
    assert tri.edges == ((0, 1), (1, 2))


def test_triangulate_flatness_is_relative_to_the_spread():
    # The points count as one line when they are flatter than 1e-9 of their spread (and
    # never less than 1 nm): 3 nm off a 20 m line is a line...
    tri = triangulate(((-10.0, 0.0), (0.0, 3e-9), (10.0, 0.0)))
    assert (tri.triangles, tri.edges) == ((), ((0, 1), (1, 2)))
    # ...while 1.5 nm off a 1 m line is a (very flat) triangle.
    tri = triangulate(((0.0, 0.0), (0.5, 1.5e-9), (1.0, 0.0)))
    assert [sorted(t) for t in tri.triangles] == [[0, 1, 2]]


def test_triangulate_a_triangle_and_a_square():
    tri = triangulate(((0.0, 0.0), (1.0, 0.0), (0.0, 1.0)))
    assert [sorted(t) for t in tri.triangles] == [[0, 1, 2]]
    assert tri.edges == ((0, 1), (0, 2), (1, 2))
    sq = triangulate(((0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0), (0.5, 0.5)))
    # the centre point joins all four corners: four triangles, and the hull is the square
    assert len(sq.triangles) == 4
    assert all(4 in t for t in sq.triangles)
    assert sq.edges == ((0, 1), (0, 3), (1, 2), (2, 3))


def test_team_samples_blend_like_samples_and_share_one_triangulation():
    # Ball at three corners of a right triangle; each sub-role's targets are its own column.
    balls = ((0.0, 0.0), (2.0, 0.0), (0.0, 2.0))
    a = TeamSamples(
        tuple(Sample(b, t) for b, t in zip(balls, ((0, 0), (2, 0), (0, 2)), strict=True)),
        formation="F",
    )
    b = TeamSamples(
        tuple(Sample(b, t) for b, t in zip(balls, ((1, 1), (1, 1), (1, 3)), strict=True)),
        formation="F",
    )
    # One triangle (the three points) and its three hull edges, shared by both sub-roles.
    assert a.triangulation is b.triangulation
    assert sorted(a.triangulation.triangles[0]) == [0, 1, 2]
    assert len(a.triangulation.edges) == 3
    # At ball (0.5, 0.5) the barycentric weights are 0.5, 0.25, 0.25: a follows the ball,
    # b gives (1, 1) + 0.25 * (0, 2).
    assert a.position((0.5, 0.5), ctx()) == pytest.approx((0.5, 0.5))
    assert b.position((0.5, 0.5), ctx()) == pytest.approx((1.0, 1.5))
    assert POSITION_TYPES["team_samples"] is TeamSamples
