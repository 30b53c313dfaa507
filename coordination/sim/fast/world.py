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
def state(rec, records, bodies, n):
    """``World.state``: ``rec`` is the batch's float records (angle, x, y, vx, vy per body),
    record ``records[j]`` belongs to body ``bodies[j]`` (robots 0..n-1, then the ball).
    Returns (poses, velocities, ball, ball_velocity)."""
    rows = np.empty((n + 1, 5))
    for j in range(records.size):
        k = records[j] * 5
        b = bodies[j]
        for f in range(5):
            rows[b, f] = rec[k + f]
    poses = np.empty((n, 3))
    velocities = np.empty((n, 2))
    for i in range(n):
        poses[i, 0] = rows[i, 1]
        poses[i, 1] = rows[i, 2]
        poses[i, 2] = (rows[i, 0] + math.pi) % (2.0 * math.pi) - math.pi
        velocities[i, 0] = rows[i, 3]
        velocities[i, 1] = rows[i, 4]
    ball = np.empty(2)
    ball_velocity = np.empty(2)
    ball[0] = rows[n, 1]
    ball[1] = rows[n, 2]
    ball_velocity[0] = rows[n, 3]
    ball_velocity[1] = rows[n, 4]
    return poses, velocities, ball, ball_velocity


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
