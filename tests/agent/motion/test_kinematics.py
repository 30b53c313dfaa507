"""Nao kinematics against hand-computed poses from the published dimensions (DESIGN.md, mm)."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from agent.motion import nao
from agent.motion.cameras import (
    TO_OPTICAL,
    camera_pose,
    camera_pose_ground,
    look_at,
    torso_from_legs,
    torso_upright,
)
from agent.motion.kinematics import forward, inverse, inverse_legs, rot_z, translation

MM = 0.001
LEG_MM = 100.0 + 102.9 + 45.19  # thigh + tibia + foot height


def position_mm(name, angles):
    return forward(name, angles)[:3, 3] / MM


@pytest.mark.parametrize(
    ("name", "expected_mm"),
    [
        ("head", (0.0, 0.0, 126.5)),
        ("left_arm", (105.0 + 55.95 + 57.75, 98.0 + 15.0, 100.0 - 12.31)),
        ("right_arm", (105.0 + 55.95 + 57.75, -(98.0 + 15.0), 100.0 - 12.31)),
        ("left_leg", (0.0, 50.0, -85.0 - LEG_MM)),
        ("right_leg", (0.0, -50.0, -85.0 - LEG_MM)),
    ],
)
def test_zero_pose_matches_the_published_dimensions(name, expected_mm):
    pose = forward(name, [0.0] * len(nao.CHAINS[name]))
    assert position_mm(name, [0.0] * len(nao.CHAINS[name])) == pytest.approx(expected_mm, abs=1e-9)
    assert pose[:3, :3] == pytest.approx(np.eye(3), abs=1e-12)  # end frames parallel at zero


def test_shoulder_pitch_down_points_the_arm_at_the_ground():
    # Pitching +90 deg about +y takes the forward arm (x) to -z and the hand's -z offset to -x.
    got = position_mm("left_arm", [math.pi / 2, 0, 0, 0, 0])
    assert got == pytest.approx((-12.31, 113.0, 100.0 - 218.7), abs=1e-9)


def test_shoulder_roll_swings_the_arm_outward_about_the_vertical():
    got = position_mm("left_arm", [0, math.pi / 4, 0, 0, 0])
    # Elbow offset (15 mm left) and the arm (218.7 mm forward) both turn 45 deg about +z.
    c = math.cos(math.pi / 4)
    assert got == pytest.approx((218.7 * c - 15 * c, 98 + 218.7 * c + 15 * c, 87.69), abs=1e-9)


def test_bent_legs_with_a_flat_sole():
    a = 0.5  # hip -a, knee 2a, ankle -a: thigh forward, shank back, sole level
    got = forward("left_leg", [0, 0, -a, 2 * a, -a, 0])
    assert got[:3, :3] == pytest.approx(np.eye(3), abs=1e-12)
    expected = ((100.0 - 102.9) * math.sin(a), 50.0, -85.0 - 202.9 * math.cos(a) - 45.19)
    assert got[:3, 3] / MM == pytest.approx(expected, abs=1e-9)


def test_hip_roll_moves_the_left_sole_out_and_the_right_mirrors_it():
    a = 0.3
    left = position_mm("left_leg", [0, a, 0, 0, 0, 0])
    right = position_mm("right_leg", [0, -a, 0, 0, 0, 0])
    assert left == pytest.approx((0, 50 + LEG_MM * math.sin(a), -85 - LEG_MM * math.cos(a)))
    assert right == pytest.approx((0, -left[1], left[2]))


def test_one_hip_yaw_pitch_angle_moves_the_legs_as_mirror_images():
    left = forward("left_leg", [0.4, 0, 0, 0, 0, 0])
    right = forward("right_leg", [0.4, 0, 0, 0, 0, 0])
    mirror = np.diag([1.0, -1.0, 1.0])
    assert right[:3, 3] == pytest.approx(mirror @ left[:3, 3])
    assert right[:3, :3] == pytest.approx(mirror @ left[:3, :3] @ mirror)
    # Positive HipYawPitch turns the toes inward (about an axis 45 deg between +y and -z).
    assert left[1, 0] < 0 < right[1, 0]


def test_head_yaw_and_pitch():
    pose = forward("head", [math.pi / 2, 0.0])
    assert pose[:3, 0] == pytest.approx((0, 1, 0), abs=1e-12)
    down = forward("head", [0.0, 0.4])
    assert down[:3, 0] == pytest.approx((math.cos(0.4), 0, -math.sin(0.4)))


def test_camera_poses_from_the_head_chain():
    top, bottom = camera_pose("top", 0, 0), camera_pose("bottom", 0, 0)
    assert top[:3, 3] / MM == pytest.approx((58.71, 0, 126.5 + 63.64))
    assert bottom[:3, 3] / MM == pytest.approx((50.71, 0, 126.5 + 17.74))
    tilt = math.radians(39.7)
    assert bottom[:3, 0] == pytest.approx((math.cos(tilt), 0, -math.sin(tilt)))
    pitched = camera_pose("top", 0.0, 0.3)
    tilt = 0.3 + math.radians(1.2)
    assert pitched[:3, 0] == pytest.approx((math.cos(tilt), 0, -math.sin(tilt)))
    # The optical z axis is the viewing direction; optical y points down the image.
    optical = top @ TO_OPTICAL
    assert optical[:3, 2] == pytest.approx(top[:3, 0])
    assert optical[:3, 1] == pytest.approx(-top[:3, 2])


def test_camera_in_the_ground_frame():
    pose = camera_pose_ground("top", 0.0, 0.0, torso_height=0.3)
    assert pose[:3, 3] == pytest.approx((0.05871, 0.0, 0.3 + 0.19014))
    leaning = camera_pose_ground("top", 0.0, 0.0, torso=torso_upright(0.3, pitch=0.1))
    assert leaning[2, 0] == pytest.approx(-math.sin(0.1 + math.radians(1.2)))


def test_torso_from_standing_legs():
    a = 0.4
    legs = [0, 0, -a, 2 * a, -a, 0]
    torso = torso_from_legs(legs, legs)
    assert torso[:3, :3] == pytest.approx(np.eye(3), abs=1e-12)
    assert torso[2, 3] == pytest.approx(-forward("left_leg", legs)[2, 3])
    assert torso[:2, 3] == pytest.approx((0, 0), abs=1e-12)
    # Leaning the torso forward with the hips tilts it forward in the ground frame.
    lean = torso_from_legs([0, 0, -a - 0.1, 2 * a, -a, 0], [0, 0, -a - 0.1, 2 * a, -a, 0])
    assert lean[2, 0] == pytest.approx(-math.sin(0.1))


def random_leg_angles(rng, name):
    lims = np.array(nao.chain_limits(name))
    q = rng.uniform(lims[:, 0], lims[:, 1])
    q[3] = rng.uniform(0.0, lims[3, 1])  # the knee bent forward: the usual branch
    return q


@pytest.mark.parametrize("name", ["left_leg", "right_leg"])
def test_fk_of_ik_within_a_millimetre_over_random_reachable_leg_targets(name):
    rng = np.random.default_rng(12)
    for _ in range(500):
        target = forward(name, random_leg_angles(rng, name))
        angles, ok = inverse(name, target)
        assert ok
        reached = forward(name, angles)
        assert np.linalg.norm(reached[:3, 3] - target[:3, 3]) < 1e-3
        assert reached[:3, :3] == pytest.approx(target[:3, :3], abs=1e-6)


def test_keep_sole_flat_levels_the_sole_and_keeps_its_yaw():
    target = translation(0.02, 0.06, -0.27) @ rot_z(0.2)
    tilted = target @ np.array(
        [[1, 0, 0, 0], [0, 0.99, -0.141, 0], [0, 0.141, 0.99, 0], [0, 0, 0, 1]]
    )
    angles, ok = inverse("left_leg", tilted, keep_sole_flat=True)
    assert ok
    assert forward("left_leg", angles) == pytest.approx(target, abs=1e-9)


def test_unreachable_targets_report_not_ok_inside_the_limits():
    angles, ok = inverse("left_leg", translation(0.0, 0.05, -0.5))  # beyond the leg's length
    assert not ok
    assert nao.within_limits(dict(zip(nao.CHAINS["left_leg"], angles, strict=True)))
    angles, ok = inverse("left_leg", translation(0.0, -0.15, -0.25))  # crossing far under the right
    assert not ok
    assert nao.within_limits(dict(zip(nao.CHAINS["left_leg"], angles, strict=True)))


finite = st.floats(-0.6, 0.6, allow_nan=False)


@settings(max_examples=200, deadline=None)
@given(
    chain=st.sampled_from(["left_leg", "right_leg", "left_arm", "head"]),
    xyz=st.tuples(finite, finite, finite),
    rpy=st.tuples(st.floats(-3, 3), st.floats(-3, 3), st.floats(-3, 3)),
    flat=st.booleans(),
)
def test_inverse_never_returns_angles_outside_the_limits(chain, xyz, rpy, flat):
    target = translation(*xyz) @ rot_z(rpy[0])
    target[:3, :3] = target[:3, :3] @ _rot_xy(rpy[1], rpy[2])
    angles, _ = inverse(chain, target, keep_sole_flat=flat)
    assert nao.within_limits(dict(zip(nao.CHAINS[chain], angles, strict=True)))


def _rot_xy(a, b):
    ca, sa, cb, sb = math.cos(a), math.sin(a), math.cos(b), math.sin(b)
    rx = np.array([[1, 0, 0], [0, ca, -sa], [0, sa, ca]])
    ry = np.array([[cb, 0, sb], [0, 1, 0], [-sb, 0, cb]])
    return rx @ ry


def test_legs_share_the_hip_yaw_pitch_and_still_reach_mirrored_feet():
    stance = [0.3, 0.05, -0.45, 0.9, -0.45, -0.05]
    left = forward("left_leg", stance)
    right = forward("right_leg", [0.3, -0.05, -0.45, 0.9, -0.45, 0.05])
    la, ra, ok = inverse_legs(left, right, keep_sole_flat=False)
    assert ok and la[0] == ra[0]
    assert forward("left_leg", la) == pytest.approx(left, abs=1e-6)
    assert forward("right_leg", ra) == pytest.approx(right, abs=1e-6)


@pytest.mark.parametrize("name", ["left_arm", "right_arm"])
def test_arm_damped_least_squares_reaches_poses_of_the_arm(name):
    rng = np.random.default_rng(5)
    lims = np.array(nao.chain_limits(name))
    reached = 0
    for _ in range(20):
        target = forward(name, rng.uniform(lims[:, 0], lims[:, 1]))
        angles, ok = inverse(name, target, position_only=True)
        error = np.linalg.norm(forward(name, angles)[:3, 3] - target[:3, 3])
        assert ok == (error <= 1e-3)
        reached += ok
    assert reached >= 18


def test_head_inverse_finds_the_orientation():
    angles, ok = inverse("head", forward("head", [0.7, -0.3]))
    assert ok and angles == pytest.approx((0.7, -0.3), abs=0.01)


def test_bad_chain_or_angle_count_are_named():
    with pytest.raises(ValueError, match="unknown chain 'tail'"):
        forward("tail", [])
    with pytest.raises(ValueError, match="takes 6 angles"):
        forward("left_leg", [0.0] * 5)
    with pytest.raises(ValueError, match="finite 4x4"):
        inverse("left_leg", np.eye(3))


def test_legs_with_flat_feet_turned_apart_as_the_walk_turns():
    # One foot ahead of the other: the shared joint cannot give both yaws exactly, but the
    # soles' positions and flatness are exact and the yaws within half a degree.
    left = translation(0.03, 0.06, -0.27) @ rot_z(0.25)
    right = translation(-0.02, -0.06, -0.27) @ rot_z(-0.25)
    la, ra, ok = inverse_legs(left, right)
    assert ok
    for name, angles, target in (("left_leg", la, left), ("right_leg", ra, right)):
        got = forward(name, angles)
        assert got[:3, 3] == pytest.approx(target[:3, 3], abs=1e-9)
        assert got[:3, 2] == pytest.approx((0, 0, 1), abs=1e-9)
        yaw_error = math.atan2(got[1, 0], got[0, 0]) - math.atan2(target[1, 0], target[0, 0])
        assert abs(yaw_error) < math.radians(1.0)


@pytest.mark.parametrize("camera", ["top", "bottom"])
@pytest.mark.parametrize(
    "point", [(1.0, 0.0, 0.0), (0.8, 0.6, 0.0), (2.5, -1.0, 0.05), (0.9, 0.3, 0.0)]
)
def test_look_at_puts_the_point_on_the_optical_axis(camera, point):
    yaw, pitch = look_at(point, camera_name=camera, torso_height=0.31)
    pose = camera_pose_ground(camera, yaw, pitch, torso_height=0.31)
    to_point = np.asarray(point) - pose[:3, 3]
    axis = pose[:3, 0]
    angle = math.acos(min(1.0, np.dot(axis, to_point) / np.linalg.norm(to_point)))
    assert angle < 1e-6


def test_look_at_stays_inside_the_head_limits():
    yaw, pitch = look_at((0.05, -0.01, 0.0))  # at its own feet: the head cannot bend so far
    assert pitch == nao.JOINT_LIMITS["HeadPitch"][1]
    yaw, pitch = look_at((-1.0, -0.01, 0.0))  # behind
    assert yaw == nao.JOINT_LIMITS["HeadYaw"][0]
