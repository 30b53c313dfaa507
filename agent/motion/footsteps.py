"""Footsteps of the omnidirectional walk: from a wanted (vx, vy, omega) to the next steps,
within the walk's step-size and acceleration limits, and each step's ZMP reference and foot
trajectories.

Poses are (x, y, heading) in the walk's world (odometry) frame. The **walk frame** is where
the robot's stance is centred: the feet stand ``foot_spacing`` to either side of it. A step
moves the walk frame by (vx T, vy T, omega T) for step duration T, except that sideways and
turning displacements go to the foot on the side of the motion only (twice as far), so the
feet never cross: stepping left opens with the left foot and closes with the right.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from functools import cached_property

import numpy as np

from agent.motion.nao import HIP_OFFSET_Y, WALK_COM_HEIGHT
from agent.platform.base import Pose2D, Velocity
from coordination.sim.walk import NAO_WALK, WalkLimits, limit_command
from playbook.runtime import wrap_angle

Foot = str  # "left" or "right"
WALK_LIMITS = replace(NAO_WALK, sideways_mps=0.15)
XY = tuple[float, float]


@dataclass(frozen=True)
class WalkParams:
    """The walk's settings. Preview control as DESIGN.md has Northern Bites': ``dt`` 0.02 s,
    60 preview frames (1.2 s), CoM height 0.31 m. Speeds and accelerations are the Nao walk
    limits the simulator uses (``coordination.sim.walk.NAO_WALK``, from DESIGN.md's modern
    walks) except sideways: at this step rate 0.2 m/s would open the feet past the ankle roll
    limits, so this walk reaches 0.15 m/s (``WALK_LIMITS``). A double support of a third of
    the step keeps the cart-table ZMP well inside the feet. Times in s, lengths in m."""

    dt: float = 0.02
    preview_frames: int = 60
    com_height: float = WALK_COM_HEIGHT
    step_duration: float = 0.30
    double_support: float = 0.10
    start_duration: float = 0.60  # a wait, then the ZMP's move onto the first support foot
    step_height: float = 0.02
    foot_spacing: float = HIP_OFFSET_Y
    limits: WalkLimits = field(default_factory=lambda: WALK_LIMITS)

    def __post_init__(self) -> None:
        for name in ("dt", "com_height", "step_duration", "double_support", "start_duration"):
            if not getattr(self, name) > 0:
                raise ValueError(f"{name} must be positive")
        for name in ("step_duration", "double_support", "start_duration"):
            frames = getattr(self, name) / self.dt
            if abs(frames - round(frames)) > 1e-6:
                raise ValueError(f"{name} must be a whole number of dt ({self.dt} s)")
        if self.double_support >= self.step_duration:
            raise ValueError("double_support must be shorter than step_duration")

    @property
    def step_frames(self) -> int:
        return round(self.step_duration / self.dt)

    @property
    def ds_frames(self) -> int:
        return round(self.double_support / self.dt)

    @property
    def start_frames(self) -> int:
        return round(self.start_duration / self.dt)

    @property
    def max_step(self) -> tuple[float, float, float, float]:
        """Largest walk-frame move of one step: forward, backward, sideways, turn."""
        t, lim = self.step_duration, self.limits
        return (lim.forward_mps * t, lim.backward_mps * t, 2 * lim.sideways_mps * t,
                2 * lim.turn_radps * t)  # fmt: skip


def compose(pose: Pose2D, delta: Pose2D) -> Pose2D:
    """``delta`` (in ``pose``'s frame) applied to ``pose``."""
    x, y, th = pose
    c, s = math.cos(th), math.sin(th)
    return (
        x + c * delta[0] - s * delta[1],
        y + s * delta[0] + c * delta[1],
        wrap_angle(th + delta[2]),
    )


def relative(origin: Pose2D, pose: Pose2D) -> Pose2D:
    """``pose`` seen from ``origin``."""
    dx, dy = pose[0] - origin[0], pose[1] - origin[1]
    c, s = math.cos(origin[2]), math.sin(origin[2])
    return (c * dx + s * dy, -s * dx + c * dy, wrap_angle(pose[2] - origin[2]))


def side(foot: Foot) -> float:
    return 1.0 if foot == "left" else -1.0


def other(foot: Foot) -> Foot:
    return "right" if foot == "left" else "left"


@dataclass(frozen=True)
class Stance:
    """Where the feet stand between steps, which foot swings next, the command the last step
    used, and where the ZMP rests."""

    left: Pose2D
    right: Pose2D
    frame: Pose2D
    next_swing: Foot = "left"
    command: Velocity = (0.0, 0.0, 0.0)
    zmp: XY = (0.0, 0.0)

    @staticmethod
    def standing(frame: Pose2D, spacing: float) -> Stance:
        left, right = compose(frame, (0, spacing, 0)), compose(frame, (0, -spacing, 0))
        mid = (0.5 * (left[0] + right[0]), 0.5 * (left[1] + right[1]))
        return Stance(left, right, frame, zmp=mid)

    def foot(self, name: Foot) -> Pose2D:
        return self.left if name == "left" else self.right

    def together(self, spacing: float) -> bool:
        """Both feet where a standing stance on the walk frame puts them."""
        want = Stance.standing(self.frame, spacing)
        return all(
            abs(a - b) < 1e-9
            for a, b in zip(self.left + self.right, want.left + want.right, strict=True)
        )

    @property
    def midpoint(self) -> XY:
        return (0.5 * (self.left[0] + self.right[0]), 0.5 * (self.left[1] + self.right[1]))


@dataclass(frozen=True)
class Step:
    """One step (``swing`` set) or a shift of the ZMP with both feet down (``swing`` None).

    Frames 0..ds_frames-1 are double support, in which the ZMP reference moves linearly from
    ``zmp_from`` to ``zmp_to``; in the single support after it the swing foot travels from
    its pose in ``before`` to its pose in ``after``."""

    before: Stance
    after: Stance
    swing: Foot | None
    ds_frames: int
    ss_frames: int
    zmp_from: XY
    zmp_to: XY
    hold_frames: int = 0

    @property
    def frames(self) -> int:
        return self.ds_frames + self.ss_frames

    @cached_property
    def zmp_reference(self) -> np.ndarray:
        """The ZMP reference at the start of every frame of the step, frames x 2: held for
        ``hold_frames``, then a smooth move that arrives as the single support begins."""
        ref = np.empty((self.frames, 2))
        moving = self.ds_frames - self.hold_frames
        ramp = np.concatenate([np.zeros(self.hold_frames), np.arange(moving) / moving])
        ramp = 0.5 - 0.5 * np.cos(np.pi * ramp)
        start, end = np.asarray(self.zmp_from), np.asarray(self.zmp_to)
        ref[: self.ds_frames] = start + np.outer(ramp, end - start)
        ref[self.ds_frames :] = end
        return ref

    def support(self, frame: float) -> str:
        """ "both", "left" or "right" at ``frame`` frames into the step."""
        if self.swing is None or frame < self.ds_frames:
            return "both"
        return other(self.swing)

    def feet(self, frame: float, height: float) -> tuple[FootPose, FootPose]:
        """(left, right) as (x, y, z, heading) at ``frame`` (may be fractional) frames in."""
        left = (*self.before.left[:2], 0.0, self.before.left[2])
        right = (*self.before.right[:2], 0.0, self.before.right[2])
        if self.swing is None or frame <= self.ds_frames:
            return left, right
        s = min(1.0, (frame - self.ds_frames) / self.ss_frames)
        a, b = self.before.foot(self.swing), self.after.foot(self.swing)
        k = s * s * s * (10 - 15 * s + 6 * s * s)  # zero speed and acceleration at both ends
        moving = (
            a[0] + k * (b[0] - a[0]),
            a[1] + k * (b[1] - a[1]),
            height * 0.5 * (1 - math.cos(2 * math.pi * s)),
            wrap_angle(a[2] + k * wrap_angle(b[2] - a[2])),
        )
        return (moving, right) if self.swing == "left" else (left, moving)


FootPose = tuple[float, float, float, float]  # x, y, z (lift), heading
#: What the walk wants next, given the stance it would step from; None: stop.
Want = Callable[[Stance], Velocity | None]


def step_move(command: Velocity, swing: Foot, params: WalkParams) -> Pose2D:
    """The walk-frame move of one step of ``swing`` at ``command``, within the step limits."""
    t = params.step_duration
    fwd, back, lateral, turn = params.max_step
    vx, vy, w = command
    sx = min(max(vx * t, -back), fwd)
    sy = 2 * vy * t if vy * side(swing) > 0 else 0.0
    sw = 2 * w * t if w * side(swing) > 0 else 0.0
    return (sx, min(max(sy, -lateral), lateral), min(max(sw, -turn), turn))


def next_step(stance: Stance, wanted: Velocity | None, params: WalkParams, first: bool) -> Step:
    """The step from ``stance`` toward ``wanted`` (None: stop): the command moves toward it
    within the accelerations; once it is zero, one closing step brings the feet together and
    a shift returns the ZMP between them."""
    target = (0.0, 0.0, 0.0) if wanted is None else wanted
    command = limit_command(stance.command, target, params.limits, params.step_duration)
    stopping = wanted is None or not any(target)
    if stopping and not any(command) and stance.together(params.foot_spacing):
        after = Stance(stance.left, stance.right, stance.frame, stance.next_swing, command,
                       stance.midpoint)  # fmt: skip
        return Step(stance, after, None, params.ds_frames, 0, stance.zmp, stance.midpoint)
    swing = stance.next_swing
    frame = compose(stance.frame, step_move(command, swing, params))
    landing = compose(frame, (0.0, side(swing) * params.foot_spacing, 0.0))
    support = stance.foot(other(swing))
    left, right = (landing, support) if swing == "left" else (support, landing)
    after = Stance(left, right, frame, other(swing), command, support[:2])
    ds = params.start_frames if first else params.ds_frames
    # A walk from standing first waits, so the preview sees the ZMP's move coming.
    hold = params.start_frames // 2 if first else 0
    return Step(stance, after, swing, ds, params.step_frames - params.ds_frames, stance.zmp,
                support[:2], hold)  # fmt: skip


def first_swing(wanted: Velocity) -> Foot:
    """The foot that leads: toward the side of a sideways move or a turn."""
    vy, w = wanted[1], wanted[2]
    lead = vy if abs(vy) > 1e-9 else w
    return "right" if lead < 0 else "left"


def plan(stance: Stance, want: Want, params: WalkParams, frames: int, first: bool) -> list[Step]:
    """Steps from ``stance`` until they cover ``frames`` frames or the walk has stopped."""
    steps: list[Step] = []
    covered = 0
    while covered < frames:
        step = next_step(stance, want(stance), params, first and not steps)
        steps.append(step)
        covered += step.frames
        stance = step.after
        if step.swing is None:
            break
    return steps
