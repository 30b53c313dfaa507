"""The omnidirectional ZMP preview-control walk (Kajita's cart-table), sampled at the
platform's cycle.

Every ``params.dt`` (0.02 s) the planned footsteps give the ZMP reference of the next
``preview_frames`` periods, and the preview controller moves the CoM; between those periods
the CoM is the cart-table's exact (constant-jerk) motion and the feet follow their step
trajectories, so a platform sampling every 12 ms gets a smooth walk whatever its cycle. The
torso is upright at the CoM (the cart-table's CoM is taken at the torso origin), facing the
mean of the feet's headings; the legs' joints come from ``kinematics.inverse_legs``.

Steps are planned one step ahead of the preview horizon and replanned at each step boundary
from the then-current request, so a new command acts within one step. Odometry is the torso's
motion in the walk's world frame.

>>> walk = WalkGenerator()
>>> walk.set_velocity((0.2, 0.0, 0.0))
>>> for _ in range(500):
...     sample = walk.sample(0.012)
>>> 0.9 < sample.torso[0] < 1.3 and sample.ik_ok
True
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from agent.motion import footsteps as fs
from agent.motion.footsteps import FootPose, Stance, Step, WalkParams
from agent.motion.kinematics import inverse_legs
from agent.motion.preview import GRAVITY, CartTable, PreviewController
from agent.platform.base import Pose2D, Velocity
from coordination.sim.walk import walk_command
from playbook.runtime import wrap_angle


@dataclass(frozen=True)
class WalkSample:
    """The walk at one platform sample. World (odometry) frame unless named otherwise."""

    time: float
    torso: Pose2D
    com: tuple[float, float]
    zmp: tuple[float, float]  # the cart-table's ZMP
    zmp_reference: tuple[float, float]
    left: FootPose
    right: FootPose
    support: str  # "both", "left" or "right"
    left_leg: tuple[float, ...]
    right_leg: tuple[float, ...]
    ik_ok: bool
    command: Velocity  # the command the current step walks at
    standing: bool


class WalkGenerator:
    """The walk's state. ``set_velocity``, ``walk_to`` and ``stop`` say what is wanted;
    ``sample(dt)`` advances the walk by ``dt`` seconds and returns where everything is."""

    def __init__(self, params: WalkParams | None = None, start: Pose2D = (0.0, 0.0, 0.0)):
        self.params = params or WalkParams()
        p = self.params
        self.controller = controller_for(p.dt, p.preview_frames, p.com_height)
        self.stance = Stance.standing(start, p.foot_spacing)
        self.cart = CartTable(self.controller, self.stance.midpoint)
        self.frame = 0  # the cart's state is the end of period ``frame``
        self.time = 0.0  # platform time of the last sample
        self.steps: list[Step] = []  # the current step (``steps[0]``) and the planned ones
        self.step_start = 0  # frame at which steps[0] began
        self._previous: tuple[Step, int] | None = None  # the step before, and its start
        self._reference = np.empty((0, 2))
        self._wanted: Velocity | None = None
        self._target: Pose2D | None = None  # world frame, for walk_to
        self._last_torso: Pose2D | None = None
        self._replan()

    # --- what is wanted --------------------------------------------------------------------

    def set_velocity(self, velocity: Velocity) -> None:
        """Walk at ``velocity`` (vx m/s, vy m/s, omega rad/s, robot frame), within the limits."""
        self._target = None
        self._set_wanted(tuple(float(v) for v in velocity))

    def walk_to(self, target: Pose2D) -> None:
        """Walk to ``target``, given in the robot frame of the current torso."""
        torso = self._torso_now()
        self._target = fs.compose(torso, target)
        self._set_wanted(walk_command(torso, self._target, self.params.limits))

    def stop(self) -> None:
        """Finish the step, close the feet, and stand."""
        self._target = None
        self._set_wanted(None)

    def _set_wanted(self, wanted: Velocity | None) -> None:
        starting = not self.steps and wanted is not None and any(wanted)
        self._wanted = wanted
        if starting:
            self.stance = Stance(
                self.stance.left, self.stance.right, self.stance.frame,
                fs.first_swing(wanted), self.stance.command, self.stance.zmp,
            )  # fmt: skip
            self.step_start = self.frame
            self._replan(first=True)

    def _want(self, stance: Stance) -> Velocity | None:
        if self._target is not None:
            return walk_command(stance.frame, self._target, self.params.limits)
        return self._wanted

    @property
    def standing(self) -> bool:
        return not self.steps

    # --- planning and the controller --------------------------------------------------------

    def _replan(self, first: bool = False) -> None:
        """At a step boundary: keep the step about to start (planned a step ago, so the
        preview has seen it coming) and plan the rest from where it ends with the current
        want, far enough to fill the preview. Standing (no steps) when nothing is wanted."""
        p = self.params
        need = p.preview_frames + 1 + p.step_frames
        wanted = self._want(self.stance)
        if not first and not self.steps and not (wanted and any(wanted)):
            self.steps, self._reference = [], np.tile(self.stance.midpoint, (need, 1))
            return
        first = first or not self.steps
        kept = [] if first else self.steps[1:2]
        start = kept[0].after if kept and kept[0].swing is not None else self.stance
        if kept and kept[0].swing is None:
            planned = kept
        else:
            planned = kept + fs.plan(start, self._want, p, need - len(kept) * p.step_frames,
                                     first)  # fmt: skip
        self.steps = planned
        ref = np.concatenate([s.zmp_reference for s in planned])
        need += planned[0].frames  # the preview reaches beyond the current step's end
        if len(ref) < need:  # the walk ends: the ZMP rests where the last phase takes it
            ref = np.concatenate([ref, np.tile(planned[-1].zmp_to, (need - len(ref), 1))])
        self._reference = ref

    def _tick(self) -> None:
        """One controller period: the CoM moves, and a finished step gives way to the next."""
        offset = self.frame - self.step_start
        self.cart.step(self._reference[offset : offset + self.params.preview_frames + 1])
        self.frame += 1
        if not self.steps:
            self.step_start = self.frame
        elif self.frame - self.step_start >= self.steps[0].frames:
            done = self.steps[0]
            self._previous = (done, self.step_start)
            self.stance = done.after
            self.step_start = self.frame
            if done.swing is None:  # the walk has come to a stand
                self.steps = []
            self._replan()

    # --- sampling ---------------------------------------------------------------------------

    def sample(self, dt: float, *, legs: bool = True) -> WalkSample:
        """Advance ``dt`` seconds (the platform's cycle) and return the walk there; without
        ``legs`` the joint angles are left out (empty), for users that need only the motion
        (a simulator's walk model)."""
        if not dt >= 0:
            raise ValueError("dt must be non-negative")
        self.time += dt
        p = self.params
        while self.frame * p.dt < self.time - 1e-12:
            self._tick()
        return self._sample_at(self.time, legs)

    def _step_at(self, frame: float) -> tuple[Step | None, float]:
        if self.steps and frame >= self.step_start:
            return self.steps[0], frame - self.step_start
        if self._previous is not None and frame >= self._previous[1]:
            return self._previous[0], frame - self._previous[1]
        return None, 0.0

    def _feet(self, frame: float) -> tuple[FootPose, FootPose, str, Velocity]:
        step, into = self._step_at(frame)
        if step is None or (step.swing is None and into >= step.frames):
            st = self.stance
            return ((*st.left[:2], 0.0, st.left[2]), (*st.right[:2], 0.0, st.right[2]), "both",
                    st.command)  # fmt: skip
        left, right = step.feet(into, self.params.step_height)
        return left, right, step.support(into), step.after.command

    def _torso_now(self) -> Pose2D:
        return self._last_torso or self.stance.frame

    def _sample_at(self, t: float, legs: bool = True) -> WalkSample:
        p = self.params
        offset = t - self.frame * p.dt  # in [-dt, 0]
        com = self.cart.position_at(offset)
        acc = self.cart.state[2] + self.cart.jerk * offset
        zmp = com - p.com_height / GRAVITY * acc
        frame = t / p.dt
        left, right, support, command = self._feet(frame)
        yaw = wrap_angle(right[3] + 0.5 * wrap_angle(left[3] - right[3]))
        torso = (float(com[0]), float(com[1]), yaw)
        left_leg, right_leg, ok = (
            inverse_legs(
                _in_torso(torso, p.com_height, left), _in_torso(torso, p.com_height, right)
            )
            if legs
            else ((), (), True)
        )
        self._last_torso = torso
        step, into = self._step_at(frame)
        ref = step.zmp_reference[min(int(into), step.frames - 1)] if step else self.stance.midpoint
        return WalkSample(
            time=t, torso=torso, com=(float(com[0]), float(com[1])),
            zmp=(float(zmp[0]), float(zmp[1])), zmp_reference=(float(ref[0]), float(ref[1])),
            left=left, right=right, support=support, left_leg=left_leg, right_leg=right_leg,
            ik_ok=ok, command=command, standing=self.standing,
        )  # fmt: skip


@lru_cache(maxsize=8)
def controller_for(dt: float, frames: int, com_height: float) -> PreviewController:
    """The preview gains for these settings, solved once (the Riccati solve takes tens of ms,
    too long for a 12 ms cycle when a walk restarts)."""
    return PreviewController(dt, frames, com_height)


def _in_torso(torso: Pose2D, height: float, foot: FootPose) -> np.ndarray:
    """The foot's 4x4 pose in the torso frame of an upright torso at ``torso``, ``height``
    above the ground."""
    dx, dy = foot[0] - torso[0], foot[1] - torso[1]
    c, s = math.cos(torso[2]), math.sin(torso[2])
    yaw = foot[3] - torso[2]
    cy, sy = math.cos(yaw), math.sin(yaw)
    return np.array(
        [
            [cy, -sy, 0.0, c * dx + s * dy],
            [sy, cy, 0.0, -s * dx + c * dy],
            [0.0, 0.0, 1.0, foot[2] - height],
            [0.0, 0.0, 0.0, 1.0],
        ]
    )
