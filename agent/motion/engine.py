"""The motion engine: one entry, ``MotionEngine.step(sensors, request, head)``, called once
per platform cycle, returns the cycle's ``JointCommand`` (25 positions and stiffnesses in
LoLA's order) and keeps the walk's odometry.

The engine is in one of the states of ``agent.motion.keyframes`` (unknown at boot, standing,
walking, sitting, lying on the front or back). A request that the state does not allow is
reached through the states that do: a kick asked for while walking first stops the walk, a
walk asked for while sitting first stands up. A keyframe motion, once started, runs to its
end; a body lifted off the ground (no FSR contact for 0.3 s) only stands; a fall (``sensors.fallen``) interrupts anything but a stand-up, and leaves the body limp
until a ``STAND_UP`` request. Every command is clamped to the joint limits at the end, the
last line of defence behind the kinematics' and keyframes' own limits.

Odometry: ``odometry`` is the torso's pose in the engine's odometry frame (where it booted),
``last_odometry`` its motion during the last step in the robot frame of the step's start;
a platform reports ``last_odometry`` as ``SensorFrame.odometry`` of its next frame.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

from agent.motion import joints, keyframes, nao
from agent.motion.footsteps import WalkParams, compose, relative
from agent.motion.keyframes import (
    ARMS_DOWN,
    LYING_BACK,
    LYING_FRONT,
    MOTIONS,
    SITTING,
    STAND_UP_MOTIONS,
    STANDING,
    UNKNOWN,
    WALK_STARTS_FROM,
    WALKING,
    KeyframePlayer,
)
from agent.motion.walk import WalkGenerator, WalkSample, controller_for
from agent.platform.base import (
    HeadRequest,
    JointCommand,
    MotionKind,
    MotionRequest,
    Pose2D,
    SensorFrame,
)
from agent.platform.sensing import FootContact

#: Stiffness by joint group while standing or walking; a fallen body goes limp.
STIFFNESS = {"legs": 1.0, "arms": 0.6, "head": 0.8, "hands": 0.0}
LIMP = 0.0
#: How far (rad) an arm swings per metre its opposite foot is ahead.
ARM_SWING = 2.0
MAX_HEAD_SPEED = 8.0  # rad/s, whatever a request asks
LIFTED_AFTER_S = 0.3


def _group(name: str) -> str:
    if name.startswith("Head"):
        return "head"
    if name.endswith("Hand"):
        return "hands"
    if any(part in name for part in ("Hip", "Knee", "Ankle")):
        return "legs"
    return "arms"


def head_toward(
    yaw: float, pitch: float, head: HeadRequest | None, dt: float
) -> tuple[float, float]:
    """The head joints (HeadYaw, HeadPitch, rad) after ``dt`` s moving from (``yaw``,
    ``pitch``) toward ``head`` at its speed (at most ``MAX_HEAD_SPEED``), within the joints'
    limits; where they were for no request.

    >>> head_toward(0.0, 0.0, HeadRequest(1.0, -0.1, speed=2.0), 0.1)
    (0.2, -0.1)
    """
    if head is None:
        return yaw, pitch
    speed = head.speed if math.isfinite(head.speed) else 0.0
    reach = min(max(speed, 0.0), MAX_HEAD_SPEED) * dt
    want_yaw = nao.clamp_joint("HeadYaw", head.yaw)
    want_pitch = nao.clamp_joint("HeadPitch", head.pitch)
    yaw += min(max(want_yaw - yaw, -reach), reach)
    pitch += min(max(want_pitch - pitch, -reach), reach)
    return yaw, pitch


class MotionEngine:
    """Turns motion and head requests into joint commands, one platform cycle at a time."""

    def __init__(self, cycle_s: float = 0.012, walk_params: WalkParams | None = None) -> None:
        if not cycle_s > 0:
            raise ValueError("cycle_s must be positive")
        self.cycle_s = cycle_s
        self.walk_params = walk_params or WalkParams()
        self.state = UNKNOWN
        self.posture: dict[str, float] | None = None
        self.player: KeyframePlayer | None = None
        self.walk: WalkGenerator | None = None
        self.odometry: Pose2D = (0.0, 0.0, 0.0)
        self.last_odometry: Pose2D = (0.0, 0.0, 0.0)
        self.last_walk: WalkSample | None = None
        self.ik_failures = 0
        self._walk_origin: Pose2D = (0.0, 0.0, 0.0)  # odometry pose of the walk's world origin
        self._time: float | None = None
        self.contact = FootContact()
        self._ground_seen = False  # a body without FSRs never reads as lifted
        self._off_ground_s = 0.0
        p = self.walk_params
        controller_for(p.dt, p.preview_frames, p.com_height)  # solved now, not mid-cycle

    @property
    def motion(self) -> str | None:
        """The keyframe motion playing, if any."""
        return self.player.motion.name if self.player else None

    def step(
        self, sensors: SensorFrame, request: MotionRequest, head: HeadRequest | None = None
    ) -> JointCommand:
        """This cycle's command for ``request`` (and ``head``, ignored while a keyframe
        motion moves the head) given what the body measured."""
        if self.posture is None:
            start = joints.from_lola(sensors.joints) if sensors.joints else keyframes.STAND
            self.posture = joints.clamp(start)
        self.last_odometry = (0.0, 0.0, 0.0)
        dt = self._elapsed(sensors.time_s)
        lying = sensors.fallen or self.state in (LYING_FRONT, LYING_BACK)
        if self._lifted(sensors.fsr, dt) and not lying:  # picked up: no walking in the air
            request = MotionRequest(MotionKind.STAND)
        if sensors.fallen and self.motion not in STAND_UP_MOTIONS:
            getting_up = self.state in (LYING_FRONT, LYING_BACK) and (
                request.kind is MotionKind.STAND_UP
            )
            if not getting_up:
                return self._lying(sensors)
        if self.player is None:
            self._decide(request)
        if self.player is not None:
            playing = self.player
            posture = playing.sample(dt)
            if playing.done:
                self.state = playing.motion.ends_in
                self.player = None
        elif self.walk is not None:
            posture = self._walk_posture(self.walk.sample(dt))
        elif self.state in (LYING_FRONT, LYING_BACK):  # and not asked to stand up
            return self._lying(sensors)
        else:  # sitting: hold the posture
            posture = {}
        head_free = self.player is None or not self.player.motion.moves_head
        if head_free:  # the head stays where the head request has it
            posture = {k: v for k, v in posture.items() if not k.startswith("Head")}
        self.posture = {**self.posture, **posture}
        if head_free:
            self._move_head(head, dt)
        return self._command(self._stiffness_normal())

    @property
    def lifted(self) -> bool:
        """No foot has touched the ground for ``LIFTED_AFTER_S`` (the robot was picked up)."""
        return self._ground_seen and self._off_ground_s >= LIFTED_AFTER_S

    def _lifted(self, fsr: tuple[float, float], dt: float) -> bool:
        if any(self.contact.update(fsr)):
            self._ground_seen, self._off_ground_s = True, 0.0
        elif self._ground_seen:
            self._off_ground_s += dt
        return self.lifted

    def _elapsed(self, now: float) -> float:
        """Seconds since the previous step by the body's clock (cycles the caller missed
        included, so the walk keeps real time); one cycle when the clock says nothing."""
        last, self._time = self._time, now
        if last is None or not 0.0 < now - last <= 10 * self.cycle_s:
            return self.cycle_s
        return now - last

    # --- what to do ------------------------------------------------------------------------

    def _decide(self, request: MotionRequest) -> None:
        kind = request.kind
        if self.state in (LYING_FRONT, LYING_BACK):
            if kind is MotionKind.STAND_UP:
                self._start("stand_up_front" if self.state == LYING_FRONT else "stand_up_back")
            return
        if self.state == WALKING:
            self._walking(request)
            return
        if kind in (MotionKind.WALK, MotionKind.WALK_TO) and self.state in WALK_STARTS_FROM:
            self._ensure_walk()
            self.state = WALKING
            self._walking(request)
        elif kind is MotionKind.SIT:
            if self.state != SITTING:
                self._start("sit")
        elif kind is MotionKind.KICK and self.state == STANDING:
            self._start(f"kick_{request.foot}")
        elif self.state != STANDING:  # stand first: for STAND, and on the way to the rest
            self._start("stand")
        else:
            self._ensure_walk()  # standing: the walk generator holds the stance

    def _walking(self, request: MotionRequest) -> None:
        walk = self.walk
        assert walk is not None
        if request.kind is MotionKind.WALK:
            walk.set_velocity(request.velocity)
        elif request.kind is MotionKind.WALK_TO:
            assert request.target is not None
            walk.walk_to(request.target)
        else:  # anything else first stops the walk
            walk.stop()
            if walk.standing:
                self.state = STANDING

    def _start(self, motion: str) -> None:
        if not keyframes.may_start(motion, self.state):
            raise RuntimeError(f"{motion} may not start from {self.state}")  # a routing bug
        assert self.posture is not None
        self.player = KeyframePlayer(MOTIONS[motion], self.posture)
        self.walk = None
        self.state = motion

    def _ensure_walk(self) -> None:
        if self.walk is None:
            self.walk = WalkGenerator(self.walk_params)
            self._walk_origin, self.last_walk = self.odometry, None

    # --- postures --------------------------------------------------------------------------

    def _walk_posture(self, sample: WalkSample) -> dict[str, float]:
        if self.last_walk is not None:
            self.last_odometry = relative(self.last_walk.torso, sample.torso)
        self.last_walk = sample
        self.odometry = compose(self._walk_origin, sample.torso)
        if not sample.ik_ok:
            self.ik_failures += 1
        posture = joints.with_chain(dict(ARMS_DOWN), "left_leg", sample.left_leg)
        posture = joints.with_chain(posture, "right_leg", sample.right_leg)
        # Arms swing against the opposite foot, as people's do.
        for arm, foot in (("LShoulderPitch", sample.right), ("RShoulderPitch", sample.left)):
            ahead = relative(sample.torso, (foot[0], foot[1], foot[3]))[0]
            posture[arm] = ARMS_DOWN[arm] - ARM_SWING * ahead
        return posture

    def _lying(self, sensors: SensorFrame) -> JointCommand:
        """Fallen: limp where the body is, and remember which side it lies on."""
        self.player, self.walk, self.last_walk = None, None, None
        self.state = LYING_FRONT if sensors.inertial.accelerometer[0] > 0 else LYING_BACK
        if sensors.joints:
            self.posture = joints.clamp(joints.from_lola(sensors.joints))
        return self._command({name: LIMP for name in joints.NAMES})

    def _move_head(self, head: HeadRequest | None, dt: float) -> None:
        assert self.posture is not None
        yaw, pitch = self.posture.get("HeadYaw", 0.0), self.posture.get("HeadPitch", 0.0)
        self.posture["HeadYaw"], self.posture["HeadPitch"] = head_toward(yaw, pitch, head, dt)

    def _stiffness_normal(self) -> dict[str, float]:
        if self.player is not None:
            body = self.player.motion.stiffness
            return {n: 0.0 if _group(n) == "hands" else body for n in joints.NAMES}
        return {n: STIFFNESS[_group(n)] for n in joints.NAMES}

    def _command(self, stiffness: Mapping[str, float]) -> JointCommand:
        assert self.posture is not None
        self.posture = joints.clamp(self.posture)
        return JointCommand(
            positions=joints.to_lola(self.posture), stiffness=joints.to_lola(stiffness)
        )
