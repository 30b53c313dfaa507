"""The head-tracking FSA (seed 4.1.2): all movements of the head. ``trackBall`` keeps the
ball in view, ``scanBall`` pans for a ball not seen, ``lookAround`` sweeps wide and high for
landmarks to localise from. The player switches it; it also falls back to scanning by itself
when the ball it tracks is lost."""

from __future__ import annotations

from collections.abc import Callable

from agent.behavior import tracking_states
from agent.behavior.fsa import FSA
from agent.platform.base import HeadRequest

BALL_LOST_S = 1.0  # tracking gives way to scanning after this long without the ball


class Tracking(FSA):
    def __init__(self, clock: Callable[[], float]):
        super().__init__("tracking", clock)
        self.ball_relative: tuple[float, float] | None = None  # robot frame, this frame
        self.ball_age = float("inf")
        self.request = HeadRequest()
        self.addStates(tracking_states)
        self.start("lookStraight")

    def see(self, ball_relative: tuple[float, float] | None, ball_age: float) -> None:
        """This frame's ball, robot frame (None: no estimate at all)."""
        self.ball_relative = ball_relative
        self.ball_age = ball_age

    def ballLost(self) -> bool:
        return self.ball_relative is None or self.ball_age > BALL_LOST_S
