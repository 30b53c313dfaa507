"""The compiled perception (``coordination.sim.fast.perception``) against the reference, bit
for bit: every recorded ``Perception.observe`` and ``BallTracker.update`` call of shipped
matches, replayed from the generator state it started with, and random scenes with edges."""

from __future__ import annotations

import math

import numpy as np

from coordination.sim.fast.perception import (
    FastBallTracker,
    observe,
    pack_perception,
    pack_tracker,
    update,
    visible,
)
from coordination.sim.perception import PerceptionConfig, TrackerConfig
from coordination.sim.perception import visible as ref_visible


def _observe(config, poses, can_see, on_field, ball, dt, error, rng_state):
    """The compiled observe on one recorded call, drawing as the fast frame does (standard
    normals, then uniforms, into kept arrays)."""
    rng = np.random.default_rng()
    rng.bit_generator.state = rng_state
    n = len(poses)
    normal, uniform = np.zeros((n, 3)), np.zeros((n, 3))
    rng.standard_normal(out=normal)
    rng.random(out=uniform)
    est, seen, rel = np.empty((n, 3)), np.empty(n, dtype=np.bool_), np.empty((n, 2))
    observe(error, normal, uniform, np.array(poses, dtype=np.float64).reshape(n, 3),
            np.array(can_see, dtype=np.bool_), np.array(on_field, dtype=np.bool_), ball[0],
            ball[1], pack_perception(config), dt, est, seen, rel)  # fmt: skip
    return est, seen, rel


def test_observe_is_the_recorded_reference(recorded):
    calls = recorded["observe"]
    assert len(calls) > 1000
    config = PerceptionConfig()
    sightings = 0
    for poses, can_see, on_field, ball, dt, error, rng_state, obs, error_after in calls:
        error = error.copy()
        est, seen, rel = _observe(config, poses, can_see, on_field, ball, dt, error, rng_state)
        assert np.array_equal(error, error_after)
        assert est.tolist() == [list(p) for p in obs.pose_estimate]
        assert seen.tolist() == obs.ball_seen
        assert rel.tolist() == [list(r) for r in obs.ball_relative]
        sightings += sum(obs.ball_seen)
    assert sightings > 1000


def test_update_is_the_recorded_reference(recorded):
    calls = recorded["update"]
    assert len(calls) > 1000
    for now, dt, obs, config, bounds, (ball, vel, last, frames), after in calls:
        t = FastBallTracker(len(ball), bounds, config)
        t.ball_xy[:] = ball
        t.velocity_xy[:] = vel
        t.seen_at[:] = last
        t.frames[:] = frames
        n = len(ball)
        update(now, dt, np.array(obs.ball_seen, dtype=np.bool_),
               np.array(obs.ball_relative, dtype=np.float64).reshape(n, 2),
               np.array(obs.pose_estimate, dtype=np.float64).reshape(n, 3), t.ball_xy,
               t.velocity_xy, t.seen_at, t.frames, t.packed)  # fmt: skip
        assert (t.ball, t.velocity, t.last_seen, t.frames_seen) == after


def test_visible_is_the_reference_on_random_crowded_scenes():
    """Random scenes, many robots close together (blocked views), robots on the ball
    (range zero), robots off the field (blocking nothing)."""
    config = PerceptionConfig()
    p = pack_perception(config)
    rng = np.random.default_rng(7)
    for k in range(1500):
        n = int(rng.integers(1, 12))
        poses = rng.uniform(-2.0, 2.0, (n, 3))
        poses[:, 2] *= 2.0
        ball = tuple(rng.uniform(-2.0, 2.0, 2).tolist())
        if k % 10 == 0:
            poses[0, :2] = ball
        can_see = rng.random(n) < 0.9
        on_field = rng.random(n) < 0.9
        ok, ranges, bearings = np.empty(n, dtype=np.bool_), np.empty(n), np.empty(n)
        visible(poses, can_see, on_field, ball[0], ball[1], p, ok, ranges, bearings)
        ref = ref_visible([tuple(q) for q in poses.tolist()], can_see.tolist(),
                          on_field.tolist(), ball, config)  # fmt: skip
        assert list(zip(ok.tolist(), ranges.tolist(), bearings.tolist(), strict=True)) == ref


def test_the_fast_tracker_reads_as_the_reference_and_forgets_alike():
    from coordination.sim.perception import BallTracker

    t = FastBallTracker(3, (5.2, 3.7), TrackerConfig())
    r = BallTracker(3, (5.2, 3.7))
    assert (t.ball, t.velocity, t.last_seen, t.frames_seen) == (
        r.ball, r.velocity, r.last_seen, r.frames_seen)  # fmt: skip
    t.seen_at[1], t.frames[1], t.velocity_xy[1] = 2.0, 4, (0.5, -0.5)
    assert t.age(3.0) == [math.inf, 1.0, math.inf]
    t.forget(1)
    r.forget(1)
    assert (t.velocity, t.last_seen, t.frames_seen) == (r.velocity, r.last_seen, r.frames_seen)
    assert pack_tracker(TrackerConfig(), (5.2, 3.7))[-2:].tolist() == [5.2, 3.7]


def test_the_fast_frame_draws_are_the_reference_draws():
    """numpy's normal(0, 1, shape) is 0.0 + 1.0 * z over the very draws z that
    standard_normal(out=) makes, and random(out=) is random(shape): the same numbers and
    the generator left in the same state."""
    ref, fast = np.random.default_rng(11), np.random.default_rng(11)
    normal, uniform = np.zeros((10, 3)), np.zeros((10, 3))
    for _ in range(3000):
        a, b = ref.normal(0.0, 1.0, (10, 3)), ref.random((10, 3))
        fast.standard_normal(out=normal)
        fast.random(out=uniform)
        assert np.array_equal(a, 0.0 + normal) and np.array_equal(b, uniform)
    assert ref.bit_generator.state == fast.bit_generator.state


def test_observe_reads_a_standard_normal_as_normal_0_1_to_the_sign_of_zero():
    """A draw of -0.0 is +0.0 from numpy's normal(0, 1) (0.0 + -0.0): the pose error too."""
    c = PerceptionConfig()
    n = 2
    error = np.zeros((n, 3))
    normal = np.full((n, 3), -0.0)
    est, seen, rel = np.empty((n, 3)), np.empty(n, dtype=np.bool_), np.empty((n, 2))
    observe(error, normal, np.zeros((n, 3)), np.zeros((n, 3)), np.zeros(n, dtype=np.bool_),
            np.ones(n, dtype=np.bool_), 1.0, 0.0, pack_perception(c), 1.0 / 30.0, est, seen,
            rel)  # fmt: skip
    assert all(math.copysign(1.0, e) == 1.0 for e in error.ravel().tolist())
