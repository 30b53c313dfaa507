"""Compiled copies of ``coordination.sim.walk``: the walk controller and the walk's limits,
one robot per call, arithmetic in the reference's order (bit-identical results).

Limits and gains travel as one flat array made by ``pack_walk``; the ``W_*`` constants name
its entries."""

from __future__ import annotations

import math

import numpy as np

from coordination.fast import jit
from coordination.fast.mathops import hypot, wrap_angle
from coordination.sim.walk import DEFAULT_GAINS, WalkGains, WalkLimits

(W_FORWARD, W_BACKWARD, W_SIDEWAYS, W_TURN, W_ACCEL, W_TURN_ACCEL, W_POSITION_GAIN,
 W_TURN_GAIN, W_FAR, W_NEAR, W_ARRIVE_M, W_ARRIVE_RAD) = range(12)  # fmt: skip


def pack_walk(limits: WalkLimits, gains: WalkGains = DEFAULT_GAINS) -> np.ndarray:
    """``limits`` and ``gains`` as the flat array the kernels read (``W_*`` indices)."""
    return np.array([
        limits.forward_mps, limits.backward_mps, limits.sideways_mps, limits.turn_radps,
        limits.accel_mps2, limits.turn_accel_radps2, gains.position_gain, gains.turn_gain,
        gains.far_m, gains.near_m, gains.arrive_m, gains.arrive_rad,
    ], dtype=np.float64)  # fmt: skip


@jit
def limit_command(px, py, pw, wx, wy, ww, w, dt):
    """``coordination.sim.walk.limit_command(previous, wanted, limits, dt)``."""
    tx, ty, tw = wx, wy, ww
    ax = w[W_FORWARD] if tx >= 0.0 else w[W_BACKWARD]
    r = hypot(tx / ax, ty / w[W_SIDEWAYS])
    if r > 1.0:
        tx, ty = tx / r, ty / r
    lo, hi = -w[W_TURN], w[W_TURN]
    tw = lo if lo > tw else tw
    tw = hi if hi < tw else tw
    dx, dy = tx - px, ty - py
    step = hypot(dx, dy)
    max_step = w[W_ACCEL] * dt
    if step > max_step:
        dx, dy = dx * max_step / step, dy * max_step / step
    max_turn = w[W_TURN_ACCEL] * dt
    dw = tw - pw
    dw = -max_turn if -max_turn > dw else dw
    dw = max_turn if max_turn < dw else dw
    return px + dx, py + dy, pw + dw


@jit
def walk_command(px, py, pth, tx, ty, tth, w):
    """``coordination.sim.walk.walk_command(pose, target, limits, gains)``."""
    dx, dy = tx - px, ty - py
    c, s = math.cos(pth), math.sin(pth)
    rx, ry = c * dx + s * dy, -s * dx + c * dy
    dist = hypot(rx, ry)
    final_error = wrap_angle(tth - pth)
    if dist < w[W_ARRIVE_M] and abs(final_error) < w[W_ARRIVE_RAD]:
        return 0.0, 0.0, 0.0
    travel = math.atan2(ty - py, tx - px)
    blend = (dist - w[W_NEAR]) / (w[W_FAR] - w[W_NEAR])
    blend = 0.0 if 0.0 > blend else blend
    blend = 1.0 if 1.0 < blend else blend
    heading = tth + blend * wrap_angle(travel - tth)
    turn_error = wrap_angle(heading - pth)
    if blend > 0.0:
        facing = math.cos(turn_error)
        facing = 0.2 if 0.2 > facing else facing
        facing = 1.0 if 1.0 < facing else facing
    else:
        facing = 1.0
    k = w[W_POSITION_GAIN] * facing
    vx, vy, om = k * rx, k * ry, w[W_TURN_GAIN] * turn_error
    ax = w[W_FORWARD] if vx >= 0.0 else w[W_BACKWARD]
    r = hypot(vx / ax, vy / w[W_SIDEWAYS])
    if r > 1.0:
        vx, vy = vx / r, vy / r
    lo, hi = -w[W_TURN], w[W_TURN]
    om = lo if lo > om else om
    return vx, vy, (hi if hi < om else om)
