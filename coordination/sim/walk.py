"""The walk: from a target pose to an omnidirectional command (vx, vy, omega) in the robot
frame, within Nao-like speed and acceleration limits.

Commands and poses are (x, y, theta) tuples, one robot per call: with a team or two of
robots, plain float arithmetic is several times faster than numpy's per-call overhead.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from playbook.runtime import wrap_angle

Command = tuple[float, float, float]
Pose = tuple[float, float, float]


@dataclass(frozen=True)
class WalkLimits:
    """What a Nao walk can do (DESIGN.md: modern walks 0.25-0.35 m/s forward, 0.2 m/s
    sideways, about 1 rad/s turning). Speeds in m/s and rad/s, accelerations in m/s^2 and
    rad/s^2. The translational limit is an ellipse per half: forward (or backward) against
    sideways, so walking diagonally is slower than either pure direction."""

    forward_mps: float = 0.30
    backward_mps: float = 0.15
    sideways_mps: float = 0.20
    turn_radps: float = 1.0
    accel_mps2: float = 0.6
    turn_accel_radps2: float = 4.0

    def __post_init__(self) -> None:
        for name, value in vars(self).items():
            if not (value > 0 and math.isfinite(value)):
                raise ValueError(f"{name} must be positive and finite, got {value}")


NAO_WALK = WalkLimits()


@dataclass(frozen=True)
class WalkGains:
    """How the controller approaches a target. far_m: beyond this distance the robot turns to
    face where it walks (forward is its fastest direction); near_m: within it the robot turns to
    the target heading; between the two the headings blend. The gains (1/s) set how early it
    slows down; the deadbands stop it dithering on the spot."""

    position_gain: float = 2.0
    turn_gain: float = 3.0
    far_m: float = 0.6
    near_m: float = 0.25
    arrive_m: float = 0.02
    arrive_rad: float = 0.05


DEFAULT_GAINS = WalkGains()


def to_robot_frame(pose: Pose, x: float, y: float) -> tuple[float, float]:
    """A field-frame point seen from a field-frame pose, robot frame."""
    dx, dy = x - pose[0], y - pose[1]
    c, s = math.cos(pose[2]), math.sin(pose[2])
    return (c * dx + s * dy, -s * dx + c * dy)


def clip_speed(cmd: Command, limits: WalkLimits) -> Command:
    """``cmd`` scaled into the speed limits; the direction of travel is kept."""
    vx, vy, w = cmd
    ax = limits.forward_mps if vx >= 0.0 else limits.backward_mps
    r = math.hypot(vx / ax, vy / limits.sideways_mps)
    if r > 1.0:
        vx, vy = vx / r, vy / r
    return (vx, vy, min(max(w, -limits.turn_radps), limits.turn_radps))


def limit_command(previous: Command, wanted: Command, limits: WalkLimits, dt: float) -> Command:
    """The command a walk can reach within ``dt`` seconds from ``previous`` toward ``wanted``.

    ``wanted`` is first clipped to the speed limits, then the change is limited by the
    accelerations. The speed region is convex and ``previous`` lies in it, so moving part of
    the way toward a point inside it never leaves it: the result respects both limits.

    >>> limit_command((0.0, 0.0, 0.0), (1.0, 0.0, 0.0), WalkLimits(), 0.1)
    (0.06, 0.0, 0.0)
    """
    tx, ty, tw = wanted  # clip_speed, written out
    ax = limits.forward_mps if tx >= 0.0 else limits.backward_mps
    r = math.hypot(tx / ax, ty / limits.sideways_mps)
    if r > 1.0:
        tx, ty = tx / r, ty / r
    # min(max(v, lo), hi) written as comparisons (the same value, NaN and -0.0 included).
    lo, hi = -limits.turn_radps, limits.turn_radps
    tw = lo if lo > tw else tw
    tw = hi if hi < tw else tw
    px, py, pw = previous
    dx, dy = tx - px, ty - py
    step = math.hypot(dx, dy)
    max_step = limits.accel_mps2 * dt
    if step > max_step:
        dx, dy = dx * max_step / step, dy * max_step / step
    max_turn = limits.turn_accel_radps2 * dt
    dw = tw - pw
    dw = -max_turn if -max_turn > dw else dw
    dw = max_turn if max_turn < dw else dw
    return (px + dx, py + dy, pw + dw)


def walk_command(
    pose: Pose, target: Pose, limits: WalkLimits, gains: WalkGains = DEFAULT_GAINS
) -> Command:
    """The wanted omni command, robot frame, that brings field-frame ``pose`` to ``target``.
    Far away the robot faces its path; close by it turns to the target heading. Speeds are
    clipped to the limits; accelerations are left to ``limit_command``."""
    # to_robot_frame, wrap and clip_speed written out: this runs for every robot every frame.
    px, py, pth = pose
    tx, ty, tth = target
    dx, dy = tx - px, ty - py
    c, s = math.cos(pth), math.sin(pth)
    rx, ry = c * dx + s * dy, -s * dx + c * dy
    dist = math.hypot(rx, ry)
    final_error = wrap_angle(tth - pth)
    if dist < gains.arrive_m and abs(final_error) < gains.arrive_rad:
        return (0.0, 0.0, 0.0)
    travel = math.atan2(ty - py, tx - px)
    # min(max(v, lo), hi) written as comparisons (the same value, NaN and -0.0 included).
    blend = (dist - gains.near_m) / (gains.far_m - gains.near_m)
    blend = 0.0 if 0.0 > blend else blend
    blend = 1.0 if 1.0 < blend else blend
    heading = tth + blend * wrap_angle(travel - tth)
    turn_error = wrap_angle(heading - pth)
    # Sideways is slow: while the path is far off the nose, mostly turn first.
    if blend > 0.0:
        facing = math.cos(turn_error)
        facing = 0.2 if 0.2 > facing else facing
        facing = 1.0 if 1.0 < facing else facing
    else:
        facing = 1.0
    k = gains.position_gain * facing
    vx, vy, w = k * rx, k * ry, gains.turn_gain * turn_error
    ax = limits.forward_mps if vx >= 0.0 else limits.backward_mps
    r = math.hypot(vx / ax, vy / limits.sideways_mps)
    if r > 1.0:
        vx, vy = vx / r, vy / r
    lo, hi = -limits.turn_radps, limits.turn_radps
    w = lo if lo > w else w
    return (vx, vy, hi if hi < w else w)
