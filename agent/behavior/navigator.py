"""The navigator FSA (seed 4.1.3): moves the robot to any pose (x, y, h) of the field, so
that the behaviours above it say only when and where, never how.

Two ways to a pose: ``omni`` (one omnidirectional walk request straight to it, the walk of
today) or ``spin-walk-spin`` (turn to face it, walk straight, turn to the final heading; the
Aldebaran walk of 2008 went one direction at a time). Walk-forever states keep walking or
spinning until told otherwise. Every goal is kept inside the field and, when asked, out of the
own goal box.
"""

from __future__ import annotations

import math
from collections.abc import Callable

from agent.behavior import navigator_states
from agent.behavior.fsa import FSA
from agent.behavior.geometry import Pose, clamp_to_rect, wrap
from agent.behavior.navigator_states import ARRIVE_M, ARRIVE_RAD
from agent.platform.base import MotionKind, MotionRequest
from playbook.field import FieldGeometry
from playbook.positions import GOAL_BOX_CLEARANCE
from playbook.runtime import push_out_of_rect

MODES = ("omni", "spin-walk-spin")


class Navigator(FSA):
    def __init__(self, clock: Callable[[], float], field: FieldGeometry, mode: str = "omni"):
        super().__init__("navigator", clock)
        if mode not in MODES:
            raise ValueError(f"unknown navigator mode {mode!r}; known: {', '.join(MODES)}")
        self.mode = mode
        self.field = field
        self.pose: Pose = (0.0, 0.0, 0.0)  # the robot's own belief, team frame, this frame
        self.goal: Pose = (0.0, 0.0, 0.0)
        self.forever = (0.0, 0.0, 0.0)  # velocity of the walk-forever states
        self.request = MotionRequest(MotionKind.SIT)
        self.addStates(navigator_states)
        self.start("sit")

    # -- what the player asks -------------------------------------------------------------------

    def goTo(self, goal: Pose, *, avoid_own_box: bool = False) -> None:
        """Walk to ``goal`` (team frame), kept on the field and, if asked, out of the box."""
        self.goal = self.legal(goal, avoid_own_box)
        if self.currentState not in navigator_states.GOING or self._pending is not None:
            self.switchTo("omniWalk" if self.mode == "omni" else "spin")

    def walkForever(self, vx: float) -> None:
        self.forever = (vx, 0.0, 0.0)
        self.switchTo("walkStraightForever")

    def spinForever(self, omega: float) -> None:
        self.forever = (0.0, 0.0, omega)
        self.switchTo("spinForever")

    def legal(self, goal: Pose, avoid_own_box: bool) -> Pose:
        """``goal`` inside the field lines and, with ``avoid_own_box``, outside the own goal
        box by the playbook's clearance."""
        f = self.field.bounds
        x, y = clamp_to_rect(goal[0], goal[1], f.x_min, f.y_min, f.x_max, f.y_max)
        if avoid_own_box:
            b = self.field.region("own_goal_box")
            x, y = push_out_of_rect(x, y, b.x_min, b.y_min, b.x_max, b.y_max, GOAL_BOX_CLEARANCE)
        return (x, y, goal[2])

    # -- for the states ---------------------------------------------------------------------------

    def distance(self) -> float:
        return math.hypot(self.goal[0] - self.pose[0], self.goal[1] - self.pose[1])

    def arrived(self) -> bool:
        return self.distance() < ARRIVE_M and abs(wrap(self.goal[2] - self.pose[2])) < ARRIVE_RAD
