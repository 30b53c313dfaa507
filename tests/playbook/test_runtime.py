"""The numeric core, against values worked out by hand."""

import math

import pytest

from playbook import runtime


@pytest.mark.parametrize(
    "v, lo, hi, want",
    [(0.5, 0.0, 1.0, 0.5), (-2.0, -1.0, 1.0, -1.0), (3.0, -1.0, 1.0, 1.0), (1.0, 1.0, 1.0, 1.0)],
)
def test_clip(v, lo, hi, want):
    assert runtime.clip(v, lo, hi) == want


def test_ball_offset_clips_each_axis():
    # ball (2, 1.5) + offset (-1.5, 0) = (0.5, 1.5): x clipped to max 0.0, y to max 1.0
    assert runtime.ball_offset(2.0, 1.5, -1.5, 0.0, -3.0, -1.0, 0.0, 1.0) == (0.0, 1.0)
    assert runtime.ball_offset(-1.0, 0.2, -1.5, 0.0, -3.0, -1.0, 0.0, 1.0) == (-2.5, 0.2)
    # x-line: min x == max x pins x whatever the ball does
    assert runtime.ball_offset(2.0, 0.3, 0.0, 0.0, -2.0, -1.0, -2.0, 1.0) == (-2.0, 0.3)


def test_push_out_of_rect_moves_to_nearest_side_plus_margin():
    # own goal box x in [-3, -2.4], y in [-1.5, 1.5]; (-2.5, 0) is 0.1 from the +x side
    x, y = runtime.push_out_of_rect(-2.5, 0.0, -3.0, -1.5, -2.4, 1.5, 0.05)
    assert (x, y) == pytest.approx((-2.35, 0.0))
    # near the +y side: (-2.8, 1.4) is 0.1 + 0.05 from y = 1.55
    assert runtime.push_out_of_rect(-2.8, 1.4, -3.0, -1.5, -2.4, 1.5, 0.05) == pytest.approx(
        (-2.8, 1.55)
    )
    # outside stays put
    assert runtime.push_out_of_rect(0.0, 0.0, -3.0, -1.5, -2.4, 1.5, 0.05) == (0.0, 0.0)


def test_heading_to_and_fallback():
    assert runtime.heading_to(0.0, 0.0, 1.0, 1.0, 9.0) == pytest.approx(math.pi / 4)
    assert runtime.heading_to(1.0, 1.0, 1.0, 1.0, 9.0) == 9.0


def test_interpolate_inside_triangle_is_barycentric():
    balls = ((0.0, 0.0), (2.0, 0.0), (0.0, 2.0))
    targets = ((0.0, 0.0), (4.0, 0.0), (0.0, -2.0))
    tri = ((0, 1, 2),)
    edges = ((0, 1), (0, 2), (1, 2))
    # (0.5, 0.5): weights 0.5, 0.25, 0.25 -> (1.0, -0.5)
    assert runtime.interpolate(0.5, 0.5, balls, targets, tri, edges) == pytest.approx((1.0, -0.5))
    # at a corner: exactly that sample
    assert runtime.interpolate(2.0, 0.0, balls, targets, tri, edges) == pytest.approx((4.0, 0.0))


def test_interpolate_outside_hull_uses_nearest_hull_point():
    balls = ((0.0, 0.0), (2.0, 0.0), (0.0, 2.0))
    targets = ((0.0, 0.0), (4.0, 0.0), (0.0, -2.0))
    tri = ((0, 1, 2),)
    edges = ((0, 1), (0, 2), (1, 2))
    # (1, -5): nearest hull point is (1, 0), halfway along edge 0-1 -> (2, 0)
    assert runtime.interpolate(1.0, -5.0, balls, targets, tri, edges) == pytest.approx((2.0, 0.0))
    # (5, 5): nearest point is (1, 1), halfway along edge 1-2 -> (2, -1)
    assert runtime.interpolate(5.0, 5.0, balls, targets, tri, edges) == pytest.approx((2.0, -1.0))


def test_interpolate_single_sample_and_line():
    assert runtime.interpolate(3.0, 3.0, ((0.0, 0.0),), ((1.0, 2.0),), (), ()) == (1.0, 2.0)
    balls = ((0.0, 0.0), (1.0, 0.0), (3.0, 0.0))
    targets = ((0.0, 0.0), (1.0, 1.0), (1.0, 3.0))
    edges = ((0, 1), (1, 2))
    # x = 2 lies halfway between samples 1 and 2
    assert runtime.interpolate(2.0, 1.0, balls, targets, (), edges) == pytest.approx((1.0, 2.0))


def test_path_point_closed_loops_and_open_goes_back():
    square = ((0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0))
    # closed perimeter 4 m at 0.5 m/s: t = 3 s -> s = 1.5 -> (1, 0.5)
    assert runtime.path_point(square, True, 0.5, 3.0) == pytest.approx((1.0, 0.5))
    # t = 9 s -> s = 4.5 mod 4 = 0.5 -> (0.5, 0)
    assert runtime.path_point(square, True, 0.5, 9.0) == pytest.approx((0.5, 0.0))
    line = ((0.0, 0.0), (2.0, 0.0))
    # open, length 2, at 1 m/s: t = 3 s -> 3 m = there (2) and back 1 -> (1, 0)
    assert runtime.path_point(line, False, 1.0, 3.0) == pytest.approx((1.0, 0.0))
    assert runtime.path_point(((1.0, 1.0),), True, 1.0, 5.0) == (1.0, 1.0)


def test_runtime_imports_only_math():
    import ast
    import inspect

    tree = ast.parse(inspect.getsource(runtime))
    imported = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            imported |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom):
            imported.add(node.module or "")
    # The exporter copies this module into robot code: standard library only.
    assert imported == {"math"}
