"""The real walk as a simulator's walk model: motion requests in, the walk's own odometry
out, so a simulated robot moves as fast (and as slowly to start, stop and turn) as this walk
really does.

A simulator body calls ``advance(request, dt)`` (or, with the simulator's own walk commands,
``advance_velocity(velocity, dt)``) once per simulation frame and moves its robot by the
returned pose change (robot frame of the frame's start), adding the scenario's noise.
The walk is sampled once per call without the leg IK: the walk's motion does not depend on
the sampling rate (``tests/agent/motion/test_walk.py``), so the simulator's frame rate does
not change it.

>>> from agent.platform.base import MotionKind, MotionRequest
>>> odo = WalkOdometer()
>>> walk = MotionRequest(MotionKind.WALK, velocity=(0.2, 0.0, 0.0))
>>> x = sum(odo.advance(walk, 0.1)[0] for _ in range(50))
>>> 0.7 < x < 1.0
True
"""

from __future__ import annotations

from agent.motion.footsteps import WalkParams, relative
from agent.motion.walk import WalkGenerator
from agent.platform.base import MotionKind, MotionRequest, Pose2D, Velocity


class WalkOdometer:
    """One robot's walk, driven by requests, reporting how far it moved."""

    def __init__(self, params: WalkParams | None = None) -> None:
        self.walk = WalkGenerator(params)
        self._torso: Pose2D = self.walk.stance.frame

    @property
    def command(self) -> Velocity:
        """The speed the walk's current step moves at (robot frame)."""
        return self.walk.stance.command

    @property
    def standing(self) -> bool:
        return self.walk.standing

    def advance(self, request: MotionRequest, dt: float) -> Pose2D:
        """Carry out ``request`` for ``dt`` s; the torso's motion in the robot frame of its
        pose ``dt`` ago. Anything but WALK / WALK_TO stops the walk (kicks and the other
        keyframe motions do not travel)."""
        if request.kind is MotionKind.WALK:
            self.walk.set_velocity(request.velocity)
        elif request.kind is MotionKind.WALK_TO:
            assert request.target is not None
            self.walk.walk_to(request.target)
        else:
            self.walk.stop()
        return self._moved(dt)

    def advance_velocity(self, velocity: Velocity, dt: float) -> Pose2D:
        """As ``advance`` for the simulator's own walk commands (vx, vy, omega, robot
        frame): walk at ``velocity``, or stop at zero."""
        if any(velocity):
            self.walk.set_velocity(velocity)
        else:
            self.walk.stop()
        return self._moved(dt)

    def _moved(self, dt: float) -> Pose2D:
        sample = self.walk.sample(dt, legs=False)
        delta = relative(self._torso, sample.torso)
        self._torso = sample.torso
        return delta
