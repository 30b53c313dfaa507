"""How a robot brain's team decisions become play on the ball: the skills it is given.

The brain decides whether to play the ball and then asks its ``BallSkills`` where to walk and
whether to kick; the body it runs in supplies them (the simulator's model in
``coordination.sim.skills``, a real robot's motion), so the brain itself knows no body.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from coordination.brain.frame import Point, Pose


@dataclass(frozen=True)
class BallSkills:
    """approach(pose, ball, goal): where to walk to play the ball toward ``goal``;
    ready_to_kick(pose, ball, goal): whether to kick now; search_turn(pose): the walk target
    that turns on the spot to look for a lost ball. Everything in the team frame."""

    approach: Callable[[Pose, Point, Point], Pose]
    ready_to_kick: Callable[[Pose, Point, Point], bool]
    search_turn: Callable[[Pose], Pose]
