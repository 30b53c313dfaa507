"""The compiled walk (``coordination.sim.fast.walk``) and world phases
(``coordination.sim.fast.world``) against the reference functions, bit for bit: random
inputs with edge cases, and the recorded calls of shipped matches."""

from __future__ import annotations

import math

import numpy as np
import pytest

from coordination.sim.fast.walk import limit_command, pack_walk, walk_command
from coordination.sim.fast.world import STILL, TARGET, VELOCITY, drive, state
from coordination.sim.walk import NAO_WALK
from coordination.sim.walk import limit_command as ref_limit
from coordination.sim.walk import walk_command as ref_walk

W = pack_walk(NAO_WALK)


def _same(a, b):
    """Equal floats, the sign of zero included (NaN equal to NaN)."""
    return all(
        (x == y and math.copysign(1.0, x) == math.copysign(1.0, y)) or (x != x and y != y)
        for x, y in zip(a, b, strict=True)
    )


def _commands(rng, k):
    out = rng.normal(0.0, 0.4, (k, 3)).tolist()
    out += [[0.0, 0.0, 0.0], [-0.0, 0.0, -0.0], [0.3, 0.0, 1.0], [-0.15, 0.2, -1.0],
            [1e-300, -1e-300, 5e-324], [math.inf, 0.0, 0.0], [0.0, 0.0, math.inf]]  # fmt: skip
    return out


def test_limit_command_is_the_reference_bit_for_bit():
    rng = np.random.default_rng(1)
    prev, wanted = _commands(rng, 3000), _commands(rng, 3000)
    dts = [0.0, 1.0 / 30.0, 0.1, 1.0]
    for k, (p, w) in enumerate(zip(prev, wanted, strict=True)):
        if not all(map(math.isfinite, p)):
            continue  # a previous command is one the walk reached: finite
        dt = dts[k % len(dts)]
        assert _same(limit_command(*p, *w, W, dt), ref_limit(tuple(p), tuple(w), NAO_WALK, dt)), (
            p, w, dt)  # fmt: skip


def test_walk_command_is_the_reference_bit_for_bit():
    rng = np.random.default_rng(2)
    poses = rng.uniform(-5.0, 5.0, (4000, 3)).tolist()
    targets = (np.array(poses) + rng.normal(0.0, 0.5, (4000, 3)) ** 3).tolist()
    # Edge cases: on the target, within the deadbands, exactly at the blend's ends.
    poses += [[0.0, 0.0, 0.0]] * 5 + [[1.0, 1.0, math.pi]]
    targets += [[0.0, 0.0, 0.0], [0.01, 0.0, 0.04], [0.25, 0.0, 0.0], [0.6, 0.0, 0.0],
                [0.0, 0.0, -math.pi], [1.0, 1.0, -math.pi]]  # fmt: skip
    for p, t in zip(poses, targets, strict=True):
        assert _same(walk_command(*p, *t, W), ref_walk(tuple(p), tuple(t), NAO_WALK)), (p, t)


def test_drive_is_the_recorded_walk_and_drive(recorded):
    """Every recorded frame: the walk commands ``Match._walk`` gave every robot on the field
    (in robot order), then ``World.drive``: the commands applied and the batch records."""
    walks = iter(recorded["walk"])
    drives = recorded["drive"]
    assert len(drives) > 1000
    modes_seen = set()
    for command, wanted, dt, headings, fallen, busy, on, t, bv, rows, after, records in drives:
        n = len(command)
        mode = np.full(n, STILL, dtype=np.int64)
        asked = np.zeros((n, 3))
        est = np.zeros((n, 3))
        teams = np.zeros(n, dtype=np.int64)
        for i in range(n):
            if not on[i]:
                continue
            team, pose_est, out, cmd = next(walks)
            assert cmd == wanted[i]
            teams[i] = team
            est[i] = pose_est
            if out.velocity is not None:
                mode[i], asked[i] = VELOCITY, out.velocity
            elif out.target is not None:
                mode[i], asked[i] = TARGET, out.target
            modes_seen.add(int(mode[i]))
        poses = np.zeros((n, 3))
        poses[:, 2] = headings
        cmd_arr = np.array(command, dtype=np.float64).reshape(n, 3)
        out = np.empty_like(records)
        drive(mode, asked, est, teams, cmd_arr, np.array(fallen), np.array(busy),
              np.array(on, dtype=np.bool_), t, W, dt, poses, bv[0], bv[1],
              np.array(rows, dtype=np.int64), out)  # fmt: skip
        assert cmd_arr.tolist() == [list(c) for c in after]
        assert np.array_equal(out, records)
    assert next(walks, None) is None
    assert TARGET in modes_seen


@pytest.fixture
def world():
    from coordination.sim.world import RobotSpec, World
    from playbook.field import SPL

    specs = [RobotSpec(t, k) for t in (0, 1) for k in (1, 2, 3)]
    w = World(SPL, specs, np.random.default_rng(3))
    rng = np.random.default_rng(4)
    for i in range(len(specs)):
        w.place_robot(i, *rng.uniform(-3.0, 3.0, 2).tolist(), float(rng.uniform(-7.0, 7.0)))
    return w


def test_state_is_world_state_bit_for_bit(world):
    import pymunk.batch as batch

    from coordination.sim.world import _STATE_FIELDS

    rng = np.random.default_rng(5)
    for _ in range(60):
        for b in world.robot_bodies:
            b.velocity = tuple(rng.normal(0.0, 0.5, 2).tolist())
            b.angular_velocity = float(rng.normal(0.0, 3.0))
        world.step(1.0 / 60.0)
        ref = world.state()
        buf = world._read_buf
        buf.clear()
        batch.get_space_bodies(world.space, _STATE_FIELDS, buf)
        rec = np.frombuffer(buf.float_buf(), dtype=np.float64)
        got = state(rec, world._records.astype(np.int64), world._bodies.astype(np.int64), world.n)
        for a, b in zip(got, (ref.poses, ref.velocities, ref.ball, ref.ball_velocity),
                        strict=True):  # fmt: skip
            assert np.array_equal(a, b)


def _twin_worlds():
    from coordination.sim.world import RobotSpec, World
    from playbook.field import SPL

    specs = [RobotSpec(t, k) for t in (0, 1) for k in (1, 2, 3)]
    out = []
    for _ in range(2):
        w = World(SPL, specs, np.random.default_rng(3))
        rng = np.random.default_rng(4)
        for i in range(len(specs)):  # crowded: robots meet, some fall
            w.place_robot(i, *rng.uniform(-0.6, 0.6, 2).tolist(), float(rng.uniform(-7.0, 7.0)))
        w.place_ball(0.1, 0.0)
        out.append(w)
    return out


def test_bodies_read_write_and_step_are_pymunks_own():
    """``Bodies`` (the fast frame's batch read, batch write and space step) against
    ``pymunk.batch`` and ``Space.step`` on a twin world: the same records, the same bodies
    after every step (collisions and falls included), bit for bit."""
    import pymunk.batch as batch

    from coordination.sim.fast.world import Bodies
    from coordination.sim.world import _DRIVE_FIELDS, _STATE_FIELDS

    ref, fast = _twin_worlds()
    bodies = Bodies(fast)
    fast.step_space = bodies.step
    rng = np.random.default_rng(5)
    for _ in range(240):
        drive = rng.normal(0.0, 0.8, ref._drive.shape)
        drive[[k for k, r in enumerate(ref._drive_rows) if r < 0]] = 0.0
        ref._drive[:] = drive
        fast._drive[:] = drive
        batch.set_space_bodies(ref.space, _DRIVE_FIELDS, ref._drive_buf)
        bodies.write()
        for _ in range(2):
            ref.step(1.0 / 60.0)
            fast.step(1.0 / 60.0)
        buf = ref._read_buf
        buf.clear()
        batch.get_space_bodies(ref.space, _STATE_FIELDS, buf)
        want = np.frombuffer(buf.float_buf(), dtype=np.float64).copy()
        got = bodies.read()
        assert got.tobytes() == want.tobytes()
        assert fast.fallen_until == ref.fallen_until and fast.falls == ref.falls
    assert ref.falls > 0  # the crowd did collide hard


def test_the_fast_step_refuses_work_left_for_after_the_step():
    """pymunk runs post-step callbacks after its solver; the fast step has none to run
    (the world's callbacks leave none) and says so rather than skip one."""
    from coordination.sim.fast.world import Bodies

    world, _ = _twin_worlds()
    bodies = Bodies(world)
    bodies.step(1.0 / 60.0)
    world.space.add_post_step_callback(lambda space, key: None, "left")
    with pytest.raises(RuntimeError, match="left for after a physics step"):
        bodies.step(1.0 / 60.0)
