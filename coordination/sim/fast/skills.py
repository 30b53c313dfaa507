"""Compiled copies of the simulator's ball skills (``coordination.sim.skills``), for the
compiled brain (``coordination.sim.fast.brains``): the same arithmetic in the same order."""

from __future__ import annotations

import math

from coordination.fast import jit
from coordination.fast.mathops import hypot, wrap_angle
from coordination.sim.skills import (
    BEHIND_TOLERANCE_RAD,
    KICK_ALIGN_RAD,
    KICK_DISTANCE_M,
    ORBIT_M,
    SEARCH_TURN_RAD,
)


@jit
def approach(x: float, y: float, th: float, bx: float, by: float, goal_x: float,
             goal_y: float) -> tuple[float, float, float]:  # fmt: skip
    """``coordination.sim.skills.approach``."""
    gx, gy = goal_x - bx, goal_y - by
    g = hypot(gx, gy)
    if g == 0.0:
        g = 1.0
    ux, uy = gx / g, gy / g
    want = math.atan2(uy, ux)
    rx, ry = x - bx, y - by
    dist = hypot(rx, ry)
    off = math.atan2(-uy * rx + ux * ry, -ux * rx - uy * ry) if dist > 1e-9 else 0.0
    if abs(off) < BEHIND_TOLERANCE_RAD:
        return (bx + ux * 0.15, by + uy * 0.15, want)
    c, s = math.cos(off * 0.5), math.sin(off * 0.5)
    ox, oy = -c * ux + s * uy, -s * ux - c * uy
    radius = 0.25 if 0.25 > dist else dist
    radius = ORBIT_M if ORBIT_M < radius else radius
    tx, ty = bx + ox * radius, by + oy * radius
    return (tx, ty, math.atan2(by - ty, bx - tx))


@jit
def ready_to_kick(x: float, y: float, th: float, bx: float, by: float, goal_x: float,
                  goal_y: float) -> bool:  # fmt: skip
    """``coordination.sim.skills.ready_to_kick``."""
    dx, dy = bx - x, by - y
    c, s = math.cos(th), math.sin(th)
    fx, fy = c * dx + s * dy, -s * dx + c * dy
    want = math.atan2(goal_y - by, goal_x - bx)
    facing = abs(wrap_angle(th - want))
    return (
        hypot(fx, fy) < KICK_DISTANCE_M and abs(math.atan2(fy, fx)) < KICK_ALIGN_RAD
        and facing < KICK_ALIGN_RAD
    )  # fmt: skip


@jit
def search_turn(x: float, y: float, th: float) -> tuple[float, float, float]:
    """``coordination.sim.skills.search_turn``."""
    return (x, y, th + SEARCH_TURN_RAD)
