"""The numeric core at its boundaries, against values worked out by hand.

Written against the survivors of a mutation pass (scripts/mutation.sh runtime): each case sits
where a changed comparison, sign or index would give a different answer, and its expected value
comes from the geometry, not from running the code.
"""

import math

import pytest

from playbook import runtime


def test_ball_offset_adds_the_y_offset():
    # ball (0, 0.25) + offset (0, 0.5) = (0, 0.75), inside x in [-3, 0], y in [-1, 1]
    assert runtime.ball_offset(0.0, 0.25, 0.0, 0.5, -3.0, -1.0, 0.0, 1.0) == (0.0, 0.75)


# rectangle x in [0, 2], y in [0, 1] grown by 0.5: x in [-0.5, 2.5], y in [-0.5, 1.5]
@pytest.mark.parametrize(
    "x, y, want",
    [
        (1.0, 0.5, True),  # interior
        (-0.5, 0.5, True),  # on the grown -x edge (the edge belongs to the rectangle)
        (2.5, 0.5, True),  # on the grown +x edge
        (1.0, -0.5, True),  # on the grown -y edge
        (1.0, 1.5, True),  # on the grown +y edge
        (-0.5, -0.5, True),  # corner
        (2.5, 1.5, True),  # opposite corner
        (-0.25, 0.5, True),  # in the margin left of x_min
        (2.25, 0.5, True),  # in the margin right of x_max
        (1.0, -0.25, True),  # in the margin below y_min
        (1.0, 1.25, True),  # in the margin above y_max
        (-0.75, 0.5, False),  # x outside, y inside
        (1.0, 1.75, False),  # y outside, x inside
        (3.0, 2.0, False),
    ],
)
def test_in_rect_with_margin(x, y, want):
    assert runtime.in_rect(x, y, 0.0, 0.0, 2.0, 1.0, 0.5) is want


def test_in_rect_negative_margin_shrinks():
    # shrunk by 0.25: x in [0.25, 1.75]
    assert runtime.in_rect(0.125, 0.5, 0.0, 0.0, 2.0, 1.0, -0.25) is False
    assert runtime.in_rect(0.25, 0.5, 0.0, 0.0, 2.0, 1.0, -0.25) is True


# Own box x in [-3, -2.5], y in [-1.5, 1.5], margin 0.25: grown x in [-3.25, -2.25],
# y in [-1.75, 1.75]. All numbers are exact in binary, so ties are exact.
BOX = (-3.0, -1.5, -2.5, 1.5, 0.25)


def test_push_out_on_the_grown_minus_x_edge_stays():
    assert runtime.push_out_of_rect(-3.25, 0.0, *BOX) == (-3.25, 0.0)


def test_push_out_inside_the_margin_below_x_min_is_pushed():
    # (-3.125, 0): +x side 0.875 away, +y/-y sides 1.75 away -> +x
    assert runtime.push_out_of_rect(-3.125, 0.0, *BOX) == (-2.25, 0.0)


def test_push_out_inside_the_margin_below_y_min_goes_to_minus_y():
    # (-2.75, -1.625): -y side 0.125 away, +x 0.5, +y 3.375 -> (-2.75, -1.75)
    assert runtime.push_out_of_rect(-2.75, -1.625, *BOX) == (-2.75, -1.75)


def test_push_out_tie_between_plus_x_and_plus_y_goes_to_plus_x():
    # (-2.5, 1.5): 0.25 from the +x side and 0.25 from the +y side
    assert runtime.push_out_of_rect(-2.5, 1.5, *BOX) == (-2.25, 1.5)


def test_push_out_tie_between_plus_y_and_minus_y_goes_to_plus_y():
    # box x in [-3, -1], y in [-0.5, 0.5], no margin; (-2, 0): +x 1 away, +y and -y 0.5
    assert runtime.push_out_of_rect(-2.0, 0.0, -3.0, -0.5, -1.0, 0.5, 0.0) == (-2.0, 0.5)


@pytest.mark.parametrize(
    "tx, ty, want",
    [
        (0.0, 1.0, math.pi / 2),  # straight along +y: dx is 0 but dy is not
        (-1.0, 0.0, math.pi),  # dy is 0 but dx is not
        (0.5, 0.0, 0.0),
        (0.0, 0.5, math.pi / 2),
        (1e-9, 0.0, 0.0),  # 1 nm apart is not "the same point": the tolerance is strict
        (0.0, 1e-9, math.pi / 2),
    ],
)
def test_heading_to_points_that_differ_in_one_axis(tx, ty, want):
    assert runtime.heading_to(0.0, 0.0, tx, ty, 9.0) == pytest.approx(want)


def test_heading_to_coincident_within_tolerance_falls_back():
    assert runtime.heading_to(0.0, 0.0, 5e-10, -5e-10, 9.0) == 9.0


def test_nearest_on_segment_off_the_axes():
    # a (1, 1), b (3, 3), p (3, 1): projection t = (2*2 + 0*2) / 8 = 0.5 -> q (2, 2), d^2 = 2
    t, d2 = runtime.nearest_on_segment(3.0, 1.0, 1.0, 1.0, 3.0, 3.0)
    assert (t, d2) == pytest.approx((0.5, 2.0))
    # p (1, 4): t = (0*2 + 3*2) / 8 = 0.75 -> q (2.5, 2.5), d^2 = 1.5^2 + 1.5^2 = 4.5
    assert runtime.nearest_on_segment(1.0, 4.0, 1.0, 1.0, 3.0, 3.0) == pytest.approx((0.75, 4.5))


def test_nearest_on_zero_length_segment_is_that_point():
    t, d2 = runtime.nearest_on_segment(4.0, 5.0, 1.0, 1.0, 1.0, 1.0)
    assert d2 == pytest.approx(25.0)
    assert 0.0 <= t <= 1.0


# A square of samples, offset from the axes so no coordinate is zero:
#   0 (1, 1) -> (0, 0)    1 (3, 1) -> (1, 0)    2 (3, 3) -> (1, 1)    3 (1, 3) -> (0, 4)
# split along the diagonal 0-2. Below it (triangle 0-1-2) the plane through the three targets
# is f_A(x, y) = ((x - 1) / 2, (y - 1) / 2); above it (triangle 0-2-3)
# f_B(x, y) = ((x - 1) / 2, -1.5 (x - 1) + 2 (y - 1)). The two agree on the diagonal.
SQ_BALLS = ((1.0, 1.0), (3.0, 1.0), (3.0, 3.0), (1.0, 3.0))
SQ_TARGETS = ((0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 4.0))
SQ_EDGES = ((0, 1), (1, 2), (2, 3), (3, 0))


def f_a(x, y):
    return ((x - 1.0) / 2.0, (y - 1.0) / 2.0)


def f_b(x, y):
    return ((x - 1.0) / 2.0, -1.5 * (x - 1.0) + 2.0 * (y - 1.0))


# The same two triangles with their corners listed in each order, so that every one of the
# three barycentric weights takes its turn at being the negative (or zero) one.
ORDERS = [((0, 1, 2), (0, 3, 2)), ((1, 0, 2), (3, 0, 2)), ((0, 2, 1), (0, 2, 3))]


@pytest.mark.parametrize("triangles", ORDERS)
@pytest.mark.parametrize(
    "p, f", [((2.5, 1.5), f_a), ((2.75, 1.25), f_a), ((1.5, 2.5), f_b), ((1.25, 2.0), f_b)]
)
def test_interpolate_is_the_plane_of_the_triangle_holding_the_point(triangles, p, f):
    got = runtime.interpolate(p[0], p[1], SQ_BALLS, SQ_TARGETS, triangles, SQ_EDGES)
    assert got == pytest.approx(f(*p), abs=1e-12)


@pytest.mark.parametrize("zero_at", [0, 1, 2])
def test_interpolate_on_the_diagonal_whichever_weight_is_zero(zero_at):
    # Put the corner off the diagonal (1 in one triangle, 3 in the other) at the same place in
    # both lists, so the weight that is exactly 0 on the diagonal is w1, w2 or w3 in both.
    tri_a, tri_b = [0, 2], [0, 2]
    tri_a.insert(zero_at, 1)
    tri_b.insert(zero_at, 3)
    got = runtime.interpolate(
        2.0, 2.0, SQ_BALLS, SQ_TARGETS, (tuple(tri_a), tuple(tri_b)), SQ_EDGES
    )
    assert got == pytest.approx((0.5, 0.5), abs=1e-12)


def test_interpolate_skips_a_degenerate_triangle_and_reads_the_next():
    # Triangle 0-1-4 has its corners on one line (4 is the midpoint of 0-1): it is skipped,
    # and the point inside triangle 0-1-2 is read from that one's plane.
    balls = SQ_BALLS + ((2.0, 1.0),)
    targets = SQ_TARGETS + ((0.5, 0.0),)
    got = runtime.interpolate(2.5, 1.5, balls, targets, ((0, 1, 4), (0, 1, 2)), SQ_EDGES)
    assert got == pytest.approx(f_a(2.5, 1.5), abs=1e-12)


def test_interpolate_outside_the_square():
    # (2, -1): nearest hull point (2, 1), the midpoint of side 0-1 -> (0.5, 0)
    got = runtime.interpolate(2.0, -1.0, SQ_BALLS, SQ_TARGETS, ORDERS[0], SQ_EDGES)
    assert got == pytest.approx((0.5, 0.0))
    # (0, 2.5): nearest hull point (1, 2.5) on side 3-0, a quarter of the way from 3 to 0:
    # 3 -> (0, 4), 0 -> (0, 0): (0, 4 - 0.25 * 4) = (0, 3)
    got = runtime.interpolate(0.0, 2.5, SQ_BALLS, SQ_TARGETS, ORDERS[0], SQ_EDGES)
    assert got == pytest.approx((0.0, 3.0))


def test_interpolate_two_samples_one_segment():
    # samples (1, 1) -> (0, 2) and (3, 1) -> (2, 6); (2.5, 7) projects to t = 0.75
    got = runtime.interpolate(
        2.5, 7.0, ((1.0, 1.0), (3.0, 1.0)), ((0.0, 2.0), (2.0, 6.0)), (), ((0, 1),)
    )
    assert got == pytest.approx((1.5, 5.0))


SQUARE = ((0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0))


def test_closed_path_on_the_closing_leg():
    # perimeter 4 m at 1 m/s; t = 3.5 s is halfway along the closing leg (0, 1) -> (0, 0)
    assert runtime.path_point(SQUARE, True, 1.0, 3.5) == pytest.approx((0.0, 0.5))


def test_path_in_the_first_second():
    # 0.5 s at 1 m/s: half way along the first leg
    assert runtime.path_point(SQUARE, True, 1.0, 0.5) == pytest.approx((0.5, 0.0))
    assert runtime.path_point(SQUARE, False, 1.0, 0.25) == pytest.approx((0.25, 0.0))


def test_path_leg_that_starts_off_the_x_axis():
    # leg (1, 1) -> (0, 1) of the square starts at y = 1: at s = 2.5 the point is (0.5, 1)
    assert runtime.path_point(SQUARE, True, 1.0, 2.5) == pytest.approx((0.5, 1.0))
    # a path whose y moves on a leg starting at y = 1: (2, 1) -> (2, 3), s = 1.5 -> (2, 2.5)
    assert runtime.path_point(((2.0, 1.0), (2.0, 3.0)), False, 1.0, 1.5) == pytest.approx(
        (2.0, 2.5)
    )


@pytest.mark.parametrize(
    "time, want",
    [
        (2.5, (1.5, 0.0)),  # 2 m out, then 0.5 m back
        (3.5, (0.5, 0.0)),  # 1.5 m back
        (5.0, (1.0, 0.0)),  # one round trip is 4 m: 5 m is 1 m out again
        (6.5, (1.5, 0.0)),  # 2.5 m into the second trip: 0.5 m back from the end
    ],
)
def test_open_path_return_leg(time, want):
    assert runtime.path_point(((0.0, 0.0), (2.0, 0.0)), False, 1.0, time) == pytest.approx(want)


def test_open_path_return_leg_over_several_legs():
    # L-shaped open path (0,0) -> (2,0) -> (2,1), 3 m; at 1 m/s t = 4.5 s is 1.5 m back from
    # the end: 1 m down the vertical leg and 0.5 m along the horizontal one -> (1.5, 0)
    path = ((0.0, 0.0), (2.0, 0.0), (2.0, 1.0))
    assert runtime.path_point(path, False, 1.0, 4.5) == pytest.approx((1.5, 0.0))
    assert runtime.path_point(path, False, 1.0, 3.5) == pytest.approx((2.0, 0.5))


def test_path_at_the_far_end_after_rounding():
    # Legs of 0.1, 0.2 and 0.3 m: after subtracting the first two legs from the whole length,
    # rounding leaves a little more than 0.3, so the walk is past the last leg by an ulp.
    # The walker is at the far end.
    path = ((0.0, 0.0), (0.1, 0.0), (0.1, 0.2), (0.1, 0.5))
    total = 0.1 + 0.2 + 0.3
    assert runtime.path_point(path, False, 1.0, total) == pytest.approx((0.1, 0.5))


def test_path_that_does_not_walk_stays_at_its_first_waypoint():
    path = ((1.0, 2.0), (3.0, 2.0))
    assert runtime.path_point(path, False, -1.0, 0.5) == (1.0, 2.0)
    assert runtime.path_point(path, True, 0.0, 0.5) == (1.0, 2.0)
    assert runtime.path_point(((1.0, 2.0),), False, 1.0, 0.5) == (1.0, 2.0)


def test_path_whose_waypoints_coincide_stays_there():
    assert runtime.path_point(((1.0, 2.0), (1.0, 2.0)), True, 1.0, 0.5) == (1.0, 2.0)


def test_path_with_a_repeated_waypoint():
    # the zero-length leg (0,0) -> (0,0) is stood on, not divided by
    path = ((0.0, 0.0), (0.0, 0.0), (1.0, 0.0))
    assert runtime.path_point(path, False, 1.0, 0.0) == (0.0, 0.0)
    assert runtime.path_point(path, False, 1.0, 0.5) == pytest.approx((0.5, 0.0))


def test_mirror_y_reflects_in_the_x_axis():
    assert runtime.mirror_y(1.5, 2.0) == (1.5, -2.0)
    assert runtime.mirror_y(-1.0, -0.5) == (-1.0, 0.5)


@pytest.mark.parametrize(
    ("a", "want"),
    [
        (0.25, 0.25),
        (math.pi, -math.pi),  # [-pi, pi): pi wraps to -pi
        (-math.pi, -math.pi),
        (2.0 * math.pi, 0.0),
        (1.5 * math.pi, -0.5 * math.pi),
        (4.0 * math.pi + 0.25, 0.25),
    ],
)
def test_wrap_angle(a, want):
    assert runtime.wrap_angle(a) == pytest.approx(want, abs=1e-12)


def test_on_ball_is_the_first_slot_of_a_chase_time_formation():
    assert runtime.on_ball(0, True)
    assert not runtime.on_ball(1, True)
    assert not runtime.on_ball(0, False)
