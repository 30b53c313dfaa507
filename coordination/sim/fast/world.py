"""Compiled copies of ``coordination.sim.world``'s per-frame reading and driving: every body's
state out of one pymunk batch record, and the walk commands of all robots turned into body
velocities (``World.drive`` with ``Match._walk`` before it) in one call. ``Bodies`` makes the
same pymunk calls as ``pymunk.batch`` and ``pymunk.Space.step`` without their per-call
Python set-up."""

from __future__ import annotations

import math

import numpy as np
from pymunk._chipmunk_cffi import ffi, lib

from coordination.fast import jit
from coordination.sim.fast.walk import limit_command, walk_command
from coordination.sim.world import _DRIVE_FIELDS, _STATE_FIELDS

STILL, TARGET, VELOCITY = 0, 1, 2  # what a robot's controller asked for (``drive``'s modes)


@jit
def state_into(rec, records, bodies, n, poses, velocities, ball, ball_velocity):
    """``World.state`` into the given arrays: ``rec`` is the batch's float records (angle, x,
    y, vx, vy per body), record ``records[j]`` belongs to body ``bodies[j]`` (robots 0..n-1,
    then the ball)."""
    for j in range(records.size):
        k = records[j] * 5
        b = bodies[j]
        if b == n:
            ball[0] = rec[k + 1]
            ball[1] = rec[k + 2]
            ball_velocity[0] = rec[k + 3]
            ball_velocity[1] = rec[k + 4]
            continue
        poses[b, 0] = rec[k + 1]
        poses[b, 1] = rec[k + 2]
        poses[b, 2] = (rec[k] + math.pi) % (2.0 * math.pi) - math.pi
        velocities[b, 0] = rec[k + 3]
        velocities[b, 1] = rec[k + 4]


@jit
def state(rec, records, bodies, n):
    """``World.state`` as new arrays (poses, velocities, ball, ball_velocity)."""
    out = (np.empty((n, 3)), np.empty((n, 2)), np.empty(2), np.empty(2))
    state_into(rec, records, bodies, n, out[0], out[1], out[2], out[3])
    return out


@jit
def drive(mode, asked, estimate, teams, command, fallen_until, busy_until, on_field, t, w, dt,
          poses, ball_vx, ball_vy, drive_rows, out):  # fmt: skip
    """``Match._walk`` for every robot, then ``World.drive``: ``mode[i]`` says what robot i's
    controller asked (``STILL``, a ``TARGET`` in its team frame, or a ``VELOCITY``; the
    numbers in ``asked[i]``); the walk follows the pose ``estimate`` (world frame). Updates
    ``command`` (as applied, robot frame) and writes the batch records into ``out`` (rows
    by ``drive_rows``: 0 the ball, i + 1 robot i, -1 the static body); the headings are
    ``poses[:, 2]``."""
    n = mode.size
    values = np.empty((n + 1, 3))
    values[0, 0] = ball_vx
    values[0, 1] = ball_vy
    values[0, 2] = 0.0
    for i in range(n):
        wx, wy, ww = 0.0, 0.0, 0.0
        if mode[i] == VELOCITY:
            wx, wy, ww = asked[i, 0], asked[i, 1], asked[i, 2]
        elif mode[i] == TARGET:
            tx, ty, th = asked[i, 0], asked[i, 1], asked[i, 2]
            if teams[i] == 1:
                tx, ty, th = -tx, -ty, th + math.pi
            wx, wy, ww = walk_command(estimate[i, 0], estimate[i, 1], estimate[i, 2], tx, ty,
                                      th, w)  # fmt: skip
        if fallen_until[i] > t or busy_until[i] > t or not on_field[i]:
            cx, cy, cw = 0.0, 0.0, 0.0
        else:
            cx, cy, cw = limit_command(command[i, 0], command[i, 1], command[i, 2], wx, wy, ww,
                                       w, dt)  # fmt: skip
        command[i, 0] = cx
        command[i, 1] = cy
        command[i, 2] = cw
        c, s = math.cos(poses[i, 2]), math.sin(poses[i, 2])
        values[i + 1, 0] = c * cx - s * cy
        values[i + 1, 1] = s * cx + c * cy
        values[i + 1, 2] = cw
    for k in range(drive_rows.size):
        r = drive_rows[k]
        for f in range(3):
            out[k, f] = values[r, f] if r >= 0 else 0.0


class Bodies:
    """``world``'s batch read (``World.state``'s ``get_space_bodies`` into its read buffer),
    batch write (``World.drive``'s ``set_space_bodies`` from its drive buffer) and physics
    step (``pymunk.Space.step``), each the very C calls ``pymunk.batch`` and ``Space.step``
    make, with what they build per call (the batch descriptor, the iterator's address, a
    numpy view of the records) made once. The records' view is made again whenever pymunk
    moves or resizes its array (it never does while the space keeps its bodies)."""

    def __init__(self, world) -> None:  # type: ignore[no-untyped-def]
        self.space = world.space
        self._cp_space = world.space._space
        self._each = lib.cpSpaceEachBody
        self._cp_step = lib.cpHastySpaceStep if world.space.threaded else lib.cpSpaceStep
        self._get = ffi.addressof(lib, "pmSpaceBodyGetIteratorFuncBatched")
        self._set = ffi.addressof(lib, "pmSpaceBodySetIteratorFuncBatched")
        read, drive = world._read_buf, world._drive_buf
        self._read_data = _batch_data(_STATE_FIELDS, read)
        self._read_floats, self._read_ints = read._float_arr, read._int_arr
        self._drive_data = _batch_data(_DRIVE_FIELDS, drive)
        self._drive_floats = drive._float_arr
        self._drive_count = drive._float_arr.num
        self._at = None
        self._count = -1
        self._records = np.zeros(0)

    def read(self) -> np.ndarray:
        """Every body's batch record (angle, x, y, vx, vy), as ``World.state`` reads them;
        valid until the next ``read``."""
        floats = self._read_floats
        floats.num = 0  # Buffer.clear
        self._read_ints.num = 0
        self._each(self._cp_space, self._get, self._read_data)
        if floats.arr != self._at or floats.num != self._count:
            self._at, self._count = floats.arr, floats.num
            size = ffi.sizeof("cpFloat") * floats.num
            self._records = np.frombuffer(ffi.buffer(floats.arr, size), dtype=np.float64)
        return self._records

    def write(self) -> None:
        """The drive buffer's records to the bodies (``set_space_bodies``)."""
        floats = self._drive_floats
        floats.num = 0  # the setter walks the array from its start
        self._each(self._cp_space, self._set, self._drive_data)
        floats.num = self._drive_count

    def step(self, dt: float) -> None:
        """``Space.step(dt)``: pymunk's own step while bodies wait for its checks, else
        the locked solver step as it makes it. The world's collision callbacks only note
        what they saw (falls are decided after the step), so nothing is left to add,
        remove or call after it; were that to change, the step says so rather than go on
        without it."""
        space = self.space
        if space._bodies_to_check:
            space.step(dt)
            return
        try:
            space._locked = True
            self._cp_step(self._cp_space, dt)
            space._removed_shapes.clear()
        finally:
            space._locked = False
        if space._add_later or space._remove_later or space._post_step_callbacks:
            raise RuntimeError(
                "work was left for after a physics step (a post-step callback, a body or "
                "shape to add or remove): the fast frame's step "
                "(coordination.sim.fast.world.Bodies.step) does not carry that out"
            )


def _batch_data(fields, buffer):  # type: ignore[no-untyped-def]
    """The descriptor ``pymunk.batch`` makes on every call."""
    data = ffi.new("pmBatchedData *")
    data.fields = fields.value
    data.floatArray = buffer._float_arr
    data.intArray = buffer._int_arr
    return data
