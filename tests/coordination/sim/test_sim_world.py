"""The physical world: ball friction and bounces, the walk's limits, kicks and falls."""

import itertools
import math

import numpy as np
import pytest

from coordination.sim.walk import NAO_WALK, WalkLimits, clip_speed, limit_command, walk_command
from coordination.sim.world import RobotSpec, World, WorldConfig
from playbook.field import SPL

DT = 1.0 / 30.0
SUBSTEPS = 2


def make_world(n: int = 1, **config) -> World:
    return World(SPL, [RobotSpec(0, i + 1) for i in range(n)], np.random.default_rng(1),
                 WorldConfig(**config))  # fmt: skip


STILL = [(0.0, 0.0, 0.0)]


def frame(world: World, wanted) -> None:
    """One decision frame: drive, then the physics steps."""
    world.drive(wanted, DT, world.state().poses[:, 2].tolist())
    for _ in range(SUBSTEPS):
        world.step(DT / SUBSTEPS)


def test_ball_slows_down_by_rolling_friction_and_stops():
    w = make_world()
    w.place_ball(-2.0, 0.0)
    w.ball_body.velocity = (1.5, 0.0)
    speeds = []
    for _ in range(150):  # 5 s
        frame(w, STILL)
        speeds.append(float(np.hypot(*w.state().ball_velocity)))
    assert all(b <= a + 1e-12 for a, b in itertools.pairwise(speeds))
    assert speeds[-1] == 0.0
    # Constant deceleration: v^2 / (2 a) metres.
    travelled = w.state().ball[0] + 2.0
    assert travelled == pytest.approx(1.5**2 / (2 * WorldConfig().ball_decel_mps2), rel=0.03)


def test_ball_bounces_off_a_post():
    w = make_world()
    (px, py), _ = SPL.goal_post_centres(1)
    w.place_ball(px - 1.0, py)
    w.ball_body.velocity = (2.0, 0.0)
    for _ in range(30):
        frame(w, STILL)
    s = w.state()
    assert s.ball_velocity[0] < -0.5  # came back
    assert s.ball[0] < px


def test_ball_bounces_off_a_robot():
    w = make_world()
    w.place_robot(0, 0.0, 0.0, 0.0)
    w.place_ball(-1.0, 0.0)
    w.ball_body.velocity = (2.0, 0.0)
    for _ in range(30):
        frame(w, STILL)
    assert w.state().ball_velocity[0] < 0.0
    assert w.last_touch == 0


@pytest.mark.parametrize(
    "wanted",
    [(1.0, 0.0, 0.0), (-1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (1.0, 1.0, 5.0), (-0.5, -2.0, -5.0)],
)
def test_robot_speed_never_exceeds_the_walk_limits(wanted):
    w = make_world()
    w.place_robot(0, 0.0, 0.0, 0.3)
    lim = NAO_WALK
    for _ in range(90):
        frame(w, [wanted])
        vx, vy, om = w.command[0]
        ax = lim.forward_mps if vx >= 0 else lim.backward_mps
        assert (vx / ax) ** 2 + (vy / lim.sideways_mps) ** 2 <= 1.0 + 1e-9
        assert abs(om) <= lim.turn_radps + 1e-12
        speed = float(np.hypot(*w.state().velocities[0]))
        assert speed <= max(lim.forward_mps, lim.sideways_mps) + 1e-9


def test_acceleration_is_limited():
    w = make_world()
    w.place_robot(0, 0.0, 0.0, 0.0)
    previous = (0.0, 0.0, 0.0)
    for _ in range(30):
        frame(w, [(0.3, 0.0, 1.0)])
        step = [a - b for a, b in zip(w.command[0], previous, strict=True)]
        assert math.hypot(step[0], step[1]) <= NAO_WALK.accel_mps2 * DT + 1e-12
        assert abs(step[2]) <= NAO_WALK.turn_accel_radps2 * DT + 1e-12
        previous = w.command[0]
    # It takes 0.5 s to reach full speed at 0.6 m/s^2; a third of a second is not enough.
    w2 = make_world()
    w2.place_robot(0, 0.0, 0.0, 0.0)
    for _ in range(10):
        frame(w2, [(0.3, 0.0, 0.0)])
    assert w2.command[0][0] == pytest.approx(0.2, abs=1e-9)


def test_limit_command_stays_inside_the_speed_region():
    rng = np.random.default_rng(5)
    lim = WalkLimits()
    for prev, wanted in zip(
        rng.normal(0, 0.3, (200, 3)), rng.normal(0, 1.0, (200, 3)), strict=True
    ):
        vx, vy, w = limit_command(clip_speed(tuple(prev), lim), tuple(wanted), lim, 0.1)
        ax = lim.forward_mps if vx >= 0 else lim.backward_mps
        assert (vx / ax) ** 2 + (vy / lim.sideways_mps) ** 2 <= 1 + 1e-9
        assert abs(w) <= lim.turn_radps


def test_walk_command_reaches_a_target_pose():
    w = make_world()
    w.place_robot(0, -1.0, -1.0, 0.0)
    target = (1.0, 0.5, math.pi / 2)
    for _ in range(30 * 20):
        pose = tuple(w.state().poses[0].tolist())
        w.drive([walk_command(pose, target, NAO_WALK)], DT, [pose[2]])
        for _ in range(SUBSTEPS):
            w.step(DT / SUBSTEPS)
    x, y, h = w.state().poses[0]
    assert math.hypot(x - 1.0, y - 0.5) < 0.05
    assert abs(h - math.pi / 2) < 0.1


def test_kick_moves_the_ball_when_it_is_in_reach_and_in_front():
    w = make_world()
    w.place_robot(0, 0.0, 0.0, 0.0)
    r = WorldConfig().robot_radius_m + SPL.ball_diameter / 2
    w.place_ball(r + 0.03, 0.0)
    assert w.kick(0)
    assert w.kicking()[0]
    v = w.state().ball_velocity
    assert math.hypot(*v) == pytest.approx(WorldConfig().kick_speed_mps)
    assert v[0] > 2.0
    for _ in range(30):
        frame(w, STILL)
    assert w.state().ball[0] > 1.0


@pytest.mark.parametrize("ball", [(-0.3, 0.0), (0.0, 0.3), (0.6, 0.0)])
def test_no_kick_when_the_ball_is_behind_beside_or_far(ball):
    w = make_world()
    w.place_robot(0, 0.0, 0.0, 0.0)
    w.place_ball(*ball)
    assert not w.kick(0)
    assert tuple(w.state().ball_velocity) == (0.0, 0.0)


def test_hard_collision_makes_robots_fall_for_the_get_up_time():
    w = make_world(2, fall_probability=1.0, get_up_seconds=2.0)
    w.place_robot(0, -1.0, 0.0, 0.0)
    w.place_robot(1, 1.0, 0.0, math.pi)
    fell_at = None
    for k in range(150):
        frame(w, [(0.3, 0.0, 0.0), (0.3, 0.0, 0.0)])
        if fell_at is None and all(w.fallen()):
            fell_at = k
    assert fell_at is not None
    assert w.falls == 2
    # Down for the get-up time, standing still, then walking again.
    w2 = make_world(2, fall_probability=1.0, get_up_seconds=2.0)
    w2.place_robot(0, -1.0, 0.0, 0.0)
    w2.place_robot(1, 1.0, 0.0, math.pi)
    for _ in range(fell_at + 1):
        frame(w2, [(0.3, 0.0, 0.0), (0.3, 0.0, 0.0)])
    down = 0
    while w2.fallen()[0]:
        frame(w2, [(0.3, 0.0, 0.0), (0.0, 0.0, 0.0)])
        assert w2.command[0] == (0.0, 0.0, 0.0)
        down += 1
    assert down * DT == pytest.approx(2.0, abs=2 * DT)
    frame(w2, [(0.3, 0.0, 0.0), (0.0, 0.0, 0.0)])
    assert w2.command[0][0] > 0.0


def test_gentle_contact_does_not_make_a_robot_fall():
    w = make_world(2, fall_probability=1.0)
    w.place_robot(0, -0.5, 0.0, 0.0)
    w.place_robot(1, 0.0, 0.0, 0.0)
    for _ in range(60):
        frame(w, [(0.3, 0.0, 0.0), (0.0, 0.0, 0.0)])
    assert w.falls == 0


def test_a_removed_robot_collides_with_nothing():
    w = make_world(2)
    w.place_robot(0, 0.0, 2.0, 0.0)
    w.place_robot(1, 0.5, 0.0, 0.0)
    w.remove_robot(1)
    assert not w.on_field[1]
    assert w.state().poses[1, 1] > SPL.carpet.y_max
    w.place_ball(-1.0, 0.0)
    w.ball_body.velocity = (2.0, 0.0)
    for _ in range(30):
        frame(w, STILL * 2)
    assert w.state().ball[0] > 0.7  # rolled straight through where the robot stood (0.35)
