"""Compiled copies of ``coordination.sim.world``'s per-frame reading and driving: every body's
state out of one pymunk batch record, and the walk commands of all robots turned into body
velocities (``World.drive`` with ``Match._walk`` before it) in one call."""

from __future__ import annotations

import math

import numpy as np

from coordination.fast import jit
from coordination.sim.fast.walk import limit_command, walk_command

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
