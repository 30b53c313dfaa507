"""The ZMP preview-control walk: balance in the cart-table model, limits, odometry."""

import math

import numpy as np
import pytest

from agent.motion import nao
from agent.motion.footsteps import WALK_LIMITS, WalkParams, relative
from agent.motion.kinematics import forward
from agent.motion.preview import GRAVITY, CartTable, PreviewController
from agent.motion.walk import WalkGenerator

CYCLE = 0.012  # LoLA
#: No sole size is published; a conservative support rectangle under the ankle (DESIGN.md):
#: 0.10 m long, 0.05 m wide, centred below the ankle joints.
SOLE_LENGTH, SOLE_WIDTH = 0.10, 0.05


def sole_corners(foot):
    c, s = math.cos(foot[3]), math.sin(foot[3])
    return [
        (foot[0] + c * dx - s * dy, foot[1] + s * dx + c * dy)
        for dx in (-SOLE_LENGTH / 2, SOLE_LENGTH / 2)
        for dy in (-SOLE_WIDTH / 2, SOLE_WIDTH / 2)
    ]


def hull(points):
    """Convex hull, counter-clockwise (monotone chain)."""
    pts = sorted(set(points))

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return lower[:-1] + upper[:-1]


def inside_margin(point, polygon):
    """Distance from ``point`` to the nearest edge; negative outside."""
    margin = math.inf
    for a, b in zip(polygon, polygon[1:] + polygon[:1], strict=True):
        ex, ey = b[0] - a[0], b[1] - a[1]
        margin = min(margin, (ex * (point[1] - a[1]) - ey * (point[0] - a[0])) / math.hypot(ex, ey))
    return margin


def support_polygon(sample):
    if sample.support == "both":
        return hull(sole_corners(sample.left) + sole_corners(sample.right))
    return hull(sole_corners(sample.left if sample.support == "left" else sample.right))


def run(walk, seconds, cycle=CYCLE):
    return [walk.sample(cycle) for _ in range(round(seconds / cycle))]


def test_twenty_steps_with_turns_keep_the_cart_table_zmp_inside_the_support_polygon():
    walk = WalkGenerator()
    samples = []
    for command, seconds in [
        ((0.3, 0.0, 0.0), 1.8),
        ((0.2, 0.0, 0.6), 1.5),
        ((0.0, 0.15, 0.0), 1.2),
        ((0.1, 0.0, -1.0), 1.5),
        ((-0.15, -0.1, 0.3), 1.2),
    ]:
        walk.set_velocity(command)
        samples += run(walk, seconds)
    walk.stop()
    samples += run(walk, 1.5)
    supports = [s.support for s in samples]
    steps = sum(
        1 for a, b in zip(supports, supports[1:], strict=False) if a == "both" and b != "both"
    )
    assert steps >= 20
    assert samples[-1].standing
    turned = sum(abs(s.command[2]) > 0.5 for s in samples)
    assert turned > 100  # the walk really turned
    worst = min(inside_margin(s.zmp, support_polygon(s)) for s in samples)
    assert worst > 0.0, f"the ZMP left the support polygon by {-worst:.4f} m"
    assert all(s.ik_ok for s in samples)


def test_the_walk_reaches_the_commanded_speed_and_its_odometry_says_so():
    walk = WalkGenerator()
    walk.set_velocity((0.25, 0.0, 0.0))
    run(walk, 3.0)
    start = walk.sample(CYCLE)
    run(walk, 3.0 - CYCLE)
    end = walk.sample(CYCLE)
    speed = (end.torso[0] - start.torso[0]) / (end.time - start.time)
    assert speed == pytest.approx(0.25, rel=0.05)
    assert abs(end.torso[1]) < 0.03 and abs(end.torso[2]) < 1e-9


def test_turning_on_the_spot_turns_at_the_commanded_rate():
    walk = WalkGenerator()
    walk.set_velocity((0.0, 0.0, 0.8))
    run(walk, 3.0)
    a = walk.sample(CYCLE)
    run(walk, 1.2 - CYCLE)
    b = walk.sample(CYCLE)
    turned = math.remainder(b.torso[2] - a.torso[2], 2 * math.pi)
    assert turned / (b.time - a.time) == pytest.approx(0.8, rel=0.05)
    assert math.hypot(b.torso[0], b.torso[1]) < 0.05


def test_steps_stay_within_the_step_and_acceleration_limits():
    params = WalkParams()
    fwd, back, lateral, turn = params.max_step
    commands = []
    # Every step executed, from the walk's own record of the step it is in.
    walk = WalkGenerator(params)
    seen = []
    for command in [(2.0, 1.0, 5.0), (-2.0, -1.0, -5.0), (0.3, -0.15, 1.0)]:  # beyond limits
        walk.set_velocity(command)
        for _ in range(200):
            walk.sample(CYCLE)
            if walk.steps and (not seen or seen[-1] is not walk.steps[0]):
                seen.append(walk.steps[0])
    for step in seen:
        move = relative(step.before.frame, step.after.frame)
        assert -back - 1e-9 <= move[0] <= fwd + 1e-9
        assert abs(move[1]) <= lateral + 1e-9 and abs(move[2]) <= turn + 1e-9
        commands.append(step.after.command)
    t = params.step_duration
    for a, b in zip(commands, commands[1:], strict=False):
        assert math.hypot(b[0] - a[0], b[1] - a[1]) <= WALK_LIMITS.accel_mps2 * t + 1e-9
        assert abs(b[2] - a[2]) <= WALK_LIMITS.turn_accel_radps2 * t + 1e-9
    assert len(seen) > 15


def test_feet_never_cross_and_the_swing_foot_lifts():
    walk = WalkGenerator()
    walk.set_velocity((0.0, -0.15, -0.5))
    samples = run(walk, 4.0)
    for s in samples:
        rel = relative(s.right[:2] + (s.right[3],), s.left[:2] + (s.left[3],))
        assert rel[1] > 2 * nao.HIP_OFFSET_Y - 0.02  # the left foot stays left of the right
    assert max(max(s.left[2], s.right[2]) for s in samples) == pytest.approx(0.02, abs=1e-3)


def test_stop_brings_the_feet_together_and_the_com_between_them():
    walk = WalkGenerator()
    walk.set_velocity((0.2, 0.1, 0.4))
    run(walk, 2.0)
    walk.stop()
    end = run(walk, 3.0)[-1]
    assert end.standing and end.support == "both"
    mid = ((end.left[0] + end.right[0]) / 2, (end.left[1] + end.right[1]) / 2)
    assert end.com == pytest.approx(mid, abs=2e-3)
    assert math.dist(end.left[:2], end.right[:2]) == pytest.approx(2 * nao.HIP_OFFSET_Y)


def test_walk_to_a_target_arrives_there():
    walk = WalkGenerator()
    walk.walk_to((0.6, 0.2, 0.5))
    for _ in range(round(8.0 / CYCLE)):
        s = walk.sample(CYCLE)
    assert math.dist(s.torso[:2], (0.6, 0.2)) < 0.04
    assert abs(s.torso[2] - 0.5) < 0.08


def test_sampling_rate_does_not_change_the_walk():
    a, b = WalkGenerator(), WalkGenerator()
    a.set_velocity((0.2, 0.05, 0.3))
    b.set_velocity((0.2, 0.05, 0.3))
    fine = run(a, 2.4, cycle=0.012)
    coarse = run(b, 2.4, cycle=0.02)
    by_time = {round(s.time, 6): s for s in fine}
    for s in coarse:
        twin = by_time.get(round(s.time, 6))
        if twin is not None:
            assert twin.com == pytest.approx(s.com, abs=1e-9)
            assert twin.left_leg == pytest.approx(s.left_leg, abs=1e-9)


def test_leg_angles_put_the_soles_where_the_walk_wants_them():
    walk = WalkGenerator()
    walk.set_velocity((0.2, 0.0, 0.5))
    for s in run(walk, 2.0)[::17]:
        sole = forward("left_leg", s.left_leg)
        dx, dy = s.left[0] - s.torso[0], s.left[1] - s.torso[1]
        c, si = math.cos(s.torso[2]), math.sin(s.torso[2])
        want = (c * dx + si * dy, -si * dx + c * dy, s.left[2] - walk.params.com_height)
        assert sole[:3, 3] == pytest.approx(want, abs=1e-6)
        assert sole[2, 2] == pytest.approx(1.0, abs=1e-9)  # flat


def test_preview_gains_track_a_zmp_step_without_steady_state_error():
    ctl = PreviewController(dt=0.02, frames=60, com_height=0.31)
    cart = CartTable(ctl, (0.0, 0.0))
    reference = np.zeros((400 + 61, 2))
    reference[100:] = (0.05, -0.03)
    for k in range(400):
        cart.step(reference[k : k + 61])
    assert cart.zmp() == pytest.approx((0.05, -0.03), abs=1e-4)
    assert cart.state[0] == pytest.approx((0.05, -0.03), abs=1e-4)
    # The ZMP is the cart-table's: p = c - z_c / g * c''.
    assert ctl.c[2] == pytest.approx(-0.31 / GRAVITY)


def test_bad_walk_parameters_are_named():
    with pytest.raises(ValueError, match="double_support must be a whole number"):
        WalkParams(double_support=0.05)
    with pytest.raises(ValueError, match="shorter than step_duration"):
        WalkParams(double_support=0.3)
