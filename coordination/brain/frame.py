"""What a robot's team brain takes in and gives out each decision frame, in the robot's own
team frame (+x toward the goal it attacks): its own world model (``Perceived``), what the game
controller says (``GameInfo``) and what it decided (``Decision``)."""

from __future__ import annotations

import math
from dataclasses import dataclass

from playbook.records import quick

Pose = tuple[float, float, float]
Point = tuple[float, float]


@quick
@dataclass(frozen=True)
class Perceived:
    """The robot's own world model this frame, team frame: where it believes it is, its own
    ball estimate, how old that is (inf: never seen), in how many recent frames it had the
    ball, and whether it lies on the ground."""

    pose: Pose
    ball: Point
    ball_age: float
    ball_frames: int
    fallen: bool


@quick
@dataclass(frozen=True)
class GameInfo:
    """What the game controller tells every robot. ``active`` are the player numbers of the
    own team on the field (not penalised); ``unexpected``: the ball went out or a robot was
    penalised this frame (ends Kickoff Play)."""

    now: float
    state: str
    since_kickoff: float
    kickoff_ours: bool
    active: frozenset[int]
    unexpected: bool = False
    # The GameController's messageBudget and the game time in which messages still count.
    budget_left: float = math.inf
    seconds_left: float = math.inf


@quick
@dataclass(frozen=True)
class Decision:
    """What the robot does this frame. target: walk target, team frame. chasing: it plays
    the ball (and calls it). backup: it is in the communication fail-safe. ball: the ball it
    decided by; ball_lost_for: seconds since it or a teammate it heard saw the ball."""

    target: Pose
    role: str
    sub_role: str
    formation: str
    chasing: bool
    kick: bool
    backup: bool
    ball: Point
    ball_lost_for: float
    chase_time: float = math.inf
