"""Each stage of the pipeline on rendered and hand-made frames."""

import math
from dataclasses import replace

import numpy as np
import pytest
from vision_kit import CLEAN, H, W, level_camera, paint, view

from agent.vision.ball import find_ball
from agent.vision.camera import planar_pose
from agent.vision.colors import Color, lut
from agent.vision.goals import Certainty, _last_good, find_posts
from agent.vision.lines import create_lines, extend_lines, find_lines, make_line, pairs
from agent.vision.params import VisionParams
from agent.vision.process import Vision, process
from agent.vision.render import Effects, Scene, SceneRobot
from agent.vision.scan import runs, scan
from agent.vision.table import ColorTable, shipped_table

P = VisionParams()
T = shipped_table()


def relative(robot_pose, x, y):
    p = np.linalg.inv(planar_pose(*robot_pose)) @ [x, y, 0.0, 1.0]
    return math.hypot(p[0], p[1]), math.atan2(p[1], p[0])


# -- scanlines ------------------------------------------------------------------------------


def test_runs_bridge_one_pixel_gaps():
    mask = np.zeros((10, 2), dtype=bool)
    mask[2:5, 0] = True
    mask[6:9, 0] = True  # gap of one at row 5: one run 2..8
    mask[1:3, 1] = True
    mask[5:7, 1] = True  # gap of two: two runs
    r = runs(mask)
    assert sorted(zip(r.col.tolist(), r.top.tolist(), r.bottom.tolist(), strict=True)) == [
        (0, 2, 8), (1, 1, 2), (1, 5, 6),
    ]  # fmt: skip


def test_field_edge_on_a_hand_made_frame():
    m = np.zeros((H, W), dtype=int)  # wall above
    m[200:] = 1  # carpet from row 200 down
    frame = paint(m, ["wall", "carpet"])
    s = scan(frame, level_camera(), T, 4)
    assert np.all(s.field_edge == 200)
    assert (s.classes[200:] == Color.GREEN).all() and (s.classes[:200] == Color.UNDEFINED).all()


# -- ball -----------------------------------------------------------------------------------


def _disc_frame(cx, cy, r, around="carpet", inside="ball"):
    yy, xx = np.mgrid[0:H, 0:W]
    m = np.zeros((H, W), dtype=int)
    m[(xx - cx) ** 2 + (yy - cy) ** 2 <= r * r] = 1
    return paint(m, [around, inside])


def test_ball_on_a_hand_made_frame_and_its_distance_from_size():
    cam = level_camera(0.5, 0.3)
    # A ball at 1.5 m straight ahead: where it projects and how big, by hand.
    rb = P.field.ball_diameter / 2
    u, v, _ = cam.project(np.array([[1.5, 0.0, rb]]))
    rng = math.dist((1.5, 0.0, rb), cam.position)
    radius = cam.intrinsics.fx * math.tan(math.asin(rb / rng))
    ball, _ = find_ball(
        _disc_frame(u[0], v[0], radius), cam, T, scan(_disc_frame(u[0], v[0], radius), cam, T, 4), P
    )
    assert ball is not None
    assert ball.distance == pytest.approx(1.5, rel=0.05)
    assert ball.bearing == pytest.approx(0.0, abs=0.02)


def test_ball_filters_reject_what_a_ball_cannot_be():
    cam = level_camera(0.5, 0.3)
    u, v, _ = cam.project(np.array([[1.5, 0.0, 0.04]]))
    f = _disc_frame(u[0], v[0], 30)  # far too big for a ball at that place
    assert find_ball(f, cam, T, scan(f, cam, T, 4), P)[0] is None
    hz = cam.horizon_rows(np.array([320.0]))[0]
    f = _disc_frame(320, hz - 30, 6)  # above the horizon
    assert find_ball(f, cam, T, scan(f, cam, T, 4), P)[0] is None
    # Orange the right size and place, but on a red uniform rather than the field.
    f = _disc_frame(u[0], v[0], 8, around="red")
    assert find_ball(f, cam, T, scan(f, cam, T, 4), P)[0] is None


def test_rendered_ball_distance_and_bearing():
    scene = Scene(ball=(2.0, 0.6))
    pose = (-0.5, 0.2, 0.1)
    r = view(scene, pose, pitch=0.25)
    res = process(r.frame, r.camera)
    d, b = relative(pose, *scene.ball)
    assert res.ball is not None
    assert res.ball.distance == pytest.approx(d, rel=0.05)
    assert res.ball.bearing == pytest.approx(b, abs=0.02)


def test_ball_cut_by_the_frame_is_fitted_as_a_circle():
    # Put the ball where its centre projects 4 px inside the image's right edge.
    cam = level_camera(0.51, 0.3)
    ys = np.linspace(-0.2, -0.8, 601)
    u, _, _ = cam.project(np.stack([np.full_like(ys, 1.0), ys, np.full_like(ys, 0.04)], axis=1))
    scene = Scene(ball=(1.0, float(ys[np.argmin(np.abs(u - (W - 4)))])))
    r = view(scene, pitch=0.3, effects=CLEAN)
    res = process(r.frame, r.camera)
    assert res.ball is not None
    assert res.ball.centre[0] + res.ball.radius > W - 1
    assert any(what == "frame" for _, what in res.ball.occluded)
    assert res.ball.from_fit
    assert res.ball.distance == pytest.approx(math.hypot(*scene.ball), rel=0.1)


# -- goals ----------------------------------------------------------------------------------


def test_last_good_stops_at_the_bad_limit():
    # A table that makes Y = 100 yellow and everything else undefined, and one column of a
    # frame: yellow but for rows 40, 200 and 201 (the path runs past the first piece
    # classified, 128 px).
    data = ColorTable.empty().data.copy()
    data[100 >> 1] = Color.YELLOW
    table = ColorTable(data)
    frame = np.zeros((300, 2, 2), dtype=np.uint8)
    frame[:, 0, 0] = 100
    frame[[40, 200, 201], 0, 0] = 0
    member = lut({Color.YELLOW})
    rows, cols = np.arange(300), np.zeros(300, dtype=int)
    assert _last_good(frame, table, member, rows, cols, 3) == 199  # the third bad one is 201
    assert _last_good(frame, table, member, rows, cols, 1) == 39
    assert _last_good(frame, table, member, rows, cols, 4) == 299  # never stopped
    assert _last_good(frame, table, member, rows[40:], cols[40:], 1) == -1
    assert _last_good(frame, table, member, rows[::-1], cols, 2) == 97  # up from 299: row 202


def test_both_posts_of_the_goal_ahead_with_sides_and_distances():
    scene = Scene(ball=None)
    pose = (0.5, 0.0, 0.0)
    r = view(scene, pose, pitch=0.05)
    posts = find_posts(r.frame, r.camera, T, scan(r.frame, r.camera, T, 4), P)
    assert [(p.colour, p.side) for p in sorted(posts, key=lambda p: p.rect[0])] == [
        ("yellow", "left"), ("yellow", "right"),
    ]  # fmt: skip
    for p in posts:
        assert p.id_certainty >= Certainty.LIKELY
        y = 0.75 if p.side == "left" else -0.75  # left post of the goal at +x is at +y
        d, b = relative(pose, 3.0, y)
        assert p.distance == pytest.approx(d, rel=0.1)
        assert p.bearing == pytest.approx(b, abs=0.03)


def test_one_post_identified_by_its_crossbar():
    r = view(
        Scene(ball=None), (1.0, -1.2, 0.55), pitch=0.1
    )  # the blue... no: the yellow right post
    posts = find_posts(r.frame, r.camera, T, scan(r.frame, r.camera, T, 4), P)
    sides = {p.side for p in posts if p.colour == "yellow"}
    assert "right" in sides or sides == {"left", "right"}


def test_white_goals_switch():
    scene = Scene(ball=None, goals={-1: "white", 1: "white"})
    r = view(scene, (0.5, 0.0, 0.0), pitch=0.05)
    p = VisionParams(goals={-1: "white", 1: "white"})
    posts = find_posts(r.frame, r.camera, T, scan(r.frame, r.camera, T, 4), p)
    assert {q.side for q in posts} == {"left", "right"}


# -- lines and corners ----------------------------------------------------------------------


def test_pairs_take_the_first_uphill_and_the_last_of_close_downhills():
    dd = np.zeros((1, 30), dtype=np.int16)
    dd[0, 4] = 30  # uphill: first white at 5
    dd[0, 6] = 30  # a second uphill inside the line: ignored
    dd[0, 9] = -30
    dd[0, 10] = -25  # soft downhill edge over two pixels: the line ends at 10
    line, s, e = pairs(dd, np.array([30]), 20, 20)
    assert (line.tolist(), s.tolist(), e.tolist()) == ([0], [5], [10])


def test_create_lines_needs_three_points_and_splits_two_lines():
    xs = np.array([0, 10, 20, 30, 5, 15, 400.0])
    ys = np.array([100, 110, 120, 130, 300, 300, 50.0])
    order = np.lexsort((ys, xs))
    groups, unused = create_lines(xs[order], ys[order], P, W)
    lines = [sorted(order[g].tolist()) for g in groups]
    assert lines == [[0, 1, 2, 3]]  # the pair and the lone point make no line
    assert unused.sum() == 3


def test_regression_of_an_upright_line():
    line = make_line([100, 101, 100, 101], [10, 50, 90, 130])
    assert abs(line.direction[0]) < 0.05 and line.length == pytest.approx(120, abs=1)


def test_a_hand_made_line_on_green():
    m = np.zeros((H, W), dtype=int)
    yy, xx = np.mgrid[0:H, 0:W]
    m[np.abs(yy - (300 + 0.2 * xx)) <= 4] = 1  # a white stripe, slope 0.2
    frame = paint(m, ["carpet", "line"])
    cam = level_camera(0.5, 0.6)
    lines, xs, ys = find_lines(frame, cam, T, scan(frame, cam, T, 4), P)
    assert len(lines) == 1
    dx, dy = lines[0].direction
    assert dy / dx == pytest.approx(0.2, abs=0.01)
    assert lines[0].distance(np.array([320.0]), np.array([364.0]))[0] < 1.5


def test_box_corners_found_and_identified_with_a_post():
    # The goalie's view from the own goal's centre, turned toward the box's left corner.
    pose = (-2.9, 0.6, 0.6)
    r = view(Scene(ball=None), pose, pitch=0.35)
    res = process(r.frame, r.camera)
    names = {n for c in res.corners for n in c.candidates}
    assert res.corners, "no corner found"
    assert "own_goal_area_front_plus_y" in names or "own_goal_area_goal_line_plus_y" in names


def test_centre_circle_chords_make_the_vision_drop_corners():
    r = view(Scene(ball=None), (-0.9, 0.0, 0.0), pitch=0.45)
    res = process(r.frame, r.camera)
    assert res.at_centre_circle or not res.corners


# -- robots, faults -------------------------------------------------------------------------


def test_robots_by_marking_colour_with_distance():
    scene = Scene(ball=None, robots=(SceneRobot(1.5, 0.4, "red"), SceneRobot(2.5, -0.6, "blue")))
    r = view(scene, pitch=0.15)
    res = process(r.frame, r.camera)
    by_team = {q.team: q for q in res.robots}
    assert set(by_team) == {"red", "blue"}
    for rb in scene.robots:
        d, b = relative((0, 0, 0), rb.x, rb.y)
        assert by_team[rb.team].distance == pytest.approx(d, rel=0.1)
        assert by_team[rb.team].bearing == pytest.approx(b, abs=0.05)


def test_uv_swap_check_at_start():
    scene = Scene(ball=(1.2, 0.1))
    clean = view(scene, pitch=0.3)
    swapped = view(scene, pitch=0.3, effects=Effects(fault="uv_swap"))
    empty = view(Scene(ball=None), pitch=0.3)
    v = Vision()
    assert v.start(empty.frame, empty.camera) is None and v.uv_swapped is None
    assert v.start(swapped.frame, swapped.camera) is True
    assert v.process(swapped.frame, swapped.camera).ball is not None
    assert process(swapped.frame, swapped.camera).ball is None  # unswapped, the ball is lost
    assert Vision().start(clean.frame, clean.camera) is False


def test_black_frame_is_reported():
    r = view(Scene(), effects=Effects(fault="black"))
    res = process(r.frame, r.camera)
    assert res.camera_fault == "black" and res.ball is None


def test_process_takes_a_bare_pose_and_rejects_a_bad_frame():
    r = view(Scene(ball=(1.0, 0.0)), pitch=0.3)
    assert process(r.frame, r.camera.pose).ball is not None
    with pytest.raises(ValueError):
        process(r.frame[:, :5], r.camera.pose)


def test_grow_is_the_eight_connected_dilation():
    from scipy import ndimage

    from agent.vision.ball import grow

    rng = np.random.default_rng(7)
    for _ in range(50):
        mask = rng.random(tuple(rng.integers(1, 25, 2))) < 0.1
        for k in (1, 2, 3):
            want = ndimage.binary_dilation(mask, structure=np.ones((3, 3), bool), iterations=k)
            assert np.array_equal(grow(mask, k), want)


def test_goalie_extends_an_upright_line_along_its_white_tape():
    # White tape 6 px wide from row 150 to 349 on green; the line was found from rows 220-280
    # only. Traced every 4 px while the pixel is white with green 5 px to a side, it reaches
    # within a step of both ends of the tape and no further.
    m = np.zeros((480, 640), dtype=int)
    m[150:350, 300:306] = 1
    frame = paint(m, ["carpet", "line"])
    ys = np.arange(220.0, 281.0, 12.0)
    line = make_line(np.full(len(ys), 303.0), ys)
    (out,) = extend_lines(frame, T, [line], replace(P, goalie=True), None)
    assert 150 <= out.ys.min() < 154 and 346 <= out.ys.max() < 350
    up, down = np.arange(216.0, 149.0, -4.0), np.arange(284.0, 350.0, 4.0)
    assert sorted(out.ys) == sorted([*ys, *up, *down])
    flat = make_line(np.arange(100.0, 160.0, 12.0), np.full(5, 200.0))
    assert extend_lines(frame, T, [flat], P, None) == [flat]  # not upright: left alone


def test_post_edge_fit_is_least_squares_and_survives_one_row():
    from agent.vision.goals import _line_fit

    # Points on column = 0.5 * row + 3 (hand-computed): the fit gives that line back.
    rows = np.array([10.0, 12.0, 14.0, 20.0])
    assert _line_fit(rows, 0.5 * rows + 3.0) == pytest.approx((0.5, 3.0))
    # Every sample on one row: level through the mean column rather than a division by zero.
    assert _line_fit(np.full(3, 7.0), np.array([1.0, 2.0, 6.0])) == (0.0, 3.0)
