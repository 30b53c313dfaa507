"""Camera model, field objects and the renderer, against hand-computed values."""

import math

import numpy as np
import pytest
from vision_kit import CLEAN, level_camera, view

from agent.vision.camera import Camera, Intrinsics, look_pose
from agent.vision.dataset import load_frame, save_frame, truth_of
from agent.vision.objects import seen_as_inner
from agent.vision.render import ID_BALL, Effects, Scene, render
from agent.vision.yuv import swap_uv
from playbook.field import NAO2008


def test_focal_length_from_the_nao_field_of_view():
    k = Intrinsics()
    assert k.fx == pytest.approx(320 / math.tan(math.radians(30.5)))
    assert k.fy == pytest.approx(240 / math.tan(math.radians(23.8)))


def test_centre_ray_meets_the_ground_at_height_over_tan_pitch():
    cam = level_camera(0.5, 0.3)
    x, y = cam.ground_point(320.0, 240.0)
    assert float(x) == pytest.approx(0.5 / math.tan(0.3))
    assert float(y) == pytest.approx(0.0, abs=1e-12)
    # the horizon lies fy * tan(pitch) above the image centre
    assert cam.horizon_rows(np.array([320.0]))[0] == pytest.approx(
        240 - cam.intrinsics.fy * math.tan(0.3)
    )


def test_project_inverts_ground_point():
    cam = Camera(Intrinsics(), look_pose(0.5, 0.25, yaw=0.4, roll=0.05))
    u, v = np.array([100.5, 400.5]), np.array([300.5, 450.5])
    x, y = cam.ground_point(u, v)
    pu, pv, front = cam.project(np.stack([x, y, np.zeros(2)], axis=1))
    assert front.all()
    assert np.allclose(pu, u) and np.allclose(pv, v)


def test_a_camera_looking_up_does_not_see_the_ground_above_the_horizon():
    cam = level_camera(0.5, -0.2)
    x, _ = cam.ground_point(320.0, 100.0)
    assert np.isnan(x)


def test_goalie_in_its_box_sees_the_box_corners_as_inner():
    box = {c.name: c for c in NAO2008.concrete_corners}["own_goal_area_front_plus_y"]
    assert box.position == (-2.4, 1.5)
    assert seen_as_inner(box, (-2.8, 0.0))  # the goalie, inside the box
    assert not seen_as_inner(box, (0.0, 0.0))  # an attacker at the centre


def test_rendered_ball_covers_its_projected_disc():
    scene = Scene(ball=(1.5, 0.0))
    r = view(scene, pitch=0.3, effects=CLEAN)
    truth = truth_of(scene, (0.0, 0.0, 0.0), r)
    assert truth.ball is not None
    assert truth.ball.distance == pytest.approx(1.5)
    # Area of the ball's image: the disc of the apparent radius, within a pixel's rim.
    area = math.pi * truth.ball.radius**2
    assert abs((r.ids == ID_BALL).sum() - area) < 2 * math.pi * truth.ball.radius + 4


def test_render_is_deterministic_and_faults_are_applied():
    scene = Scene(ball=(1.0, 0.2))
    a = view(scene, seed=5)
    b = view(scene, seed=5)
    assert np.array_equal(a.frame, b.frame)
    swapped = view(scene, seed=5, effects=Effects(fault="uv_swap"))
    assert np.array_equal(swapped.frame, swap_uv(a.frame))
    black = view(scene, seed=5, effects=Effects(fault="black"))
    assert black.frame[..., 0].max() <= 2
    with pytest.raises(ValueError):
        Effects(fault="smoke")


def test_render_at_320x240():
    r = view(Scene(ball=(1.0, 0.0)), size=(320, 240))
    assert r.frame.shape == (240, 320, 2)
    assert (r.ids == ID_BALL).sum() > 20


def test_saved_frames_round_trip_with_truth(tmp_path):
    scene = Scene(ball=(1.2, -0.3))
    r = render(scene, (0.5, 0.5, 0.2), look_pose(0.51, 0.3))
    truth = truth_of(scene, (0.5, 0.5, 0.2), r)
    path = tmp_path / "f.npz"
    save_frame(path, r, truth)
    back = load_frame(path)
    assert np.array_equal(back.frame, r.frame)
    assert np.allclose(back.camera.pose, r.camera.pose)
    assert back.truth == truth
    (tmp_path / "bad.npz").write_bytes(b"x")
    with pytest.raises(ValueError, match="bad.npz"):
        load_frame(tmp_path / "bad.npz")


@pytest.mark.parametrize("size", [(640, 480), (320, 240), (37, 23)])
def test_every_pixel_s_ray_is_the_ray_through_its_centre(size):
    rng = np.random.default_rng(3)
    k = Intrinsics(*size)
    for _ in range(3):
        cam = Camera(k, look_pose(*rng.uniform(-1, 1, 2), 0.5, rng.uniform(-0.5, 0.8)))
        vv, uu = np.mgrid[0 : k.height, 0 : k.width]
        assert np.array_equal(cam.pixel_rays(), cam.rays(uu.ravel() + 0.5, vv.ravel() + 0.5))


def test_line_pixels_are_those_within_half_a_line_width_of_a_line():
    # The renderer tests each line only near it; the set of line pixels must be the one the
    # plain test over every ground pixel gives (segment distance <= half the line width).
    from agent.vision.render import ID_CARPET, ID_LINE

    for pitch, yaw, x in [(0.5, 0.0, -3.0), (0.35, 0.6, 0.5), (0.8, -1.2, 2.9)]:
        r = view(Scene(ball=None), (x, 0.0, 0.0), pitch=pitch, yaw=yaw, effects=CLEAN)
        cam = Camera(r.camera.intrinsics, r.camera_field)
        k = cam.intrinsics
        vv, uu = np.mgrid[0 : k.height, 0 : k.width]
        gx, gy = cam.ground_point(uu.ravel() + 0.5, vv.ravel() + 0.5)
        f, half = NAO2008, NAO2008.line_width / 2.0
        near = np.zeros(gx.shape, dtype=bool)
        for line in f.concrete_lines:
            ex, ey = line.x2 - line.x1, line.y2 - line.y1
            s = np.clip(((gx - line.x1) * ex + (gy - line.y1) * ey) / (ex * ex + ey * ey), 0, 1)
            near |= np.hypot(gx - line.x1 - s * ex, gy - line.y1 - s * ey) <= half
        near |= np.abs(np.hypot(gx, gy) - f.centre_circle_diameter / 2.0) <= half
        near &= (np.abs(gx) <= f.carpet.x_max) & (np.abs(gy) <= f.carpet.y_max)
        ground = np.isin(r.ids, (ID_LINE, ID_CARPET)).ravel()  # not hidden by a goal
        lines = (r.ids == ID_LINE).ravel()[ground]
        assert lines.sum() > 50
        assert np.array_equal(lines, near[ground])
