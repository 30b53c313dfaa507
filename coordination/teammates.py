"""The model of the teammates a robot has heard: their last message, its age, and where they
are now by prediction, between messages (issue #10).

Under today's SPL budget (1200 messages per team per game) a robot hears each teammate about
once every two or three seconds. Forgetting a teammate after two seconds makes every robot
believe it plays alone; trusting a two-second-old chase time as if it were fresh makes the
decisions flip when the message finally comes. So each teammate is kept with the age of its
last message and predicted forward from what that message said:

- position: from the reported pose toward the reported walk target at the reported walk speed,
  stopping at the target (a robot walking to its slot gets there and stands); the heading
  stays as reported (an omnidirectional walk need not face the way it goes, and a guessed
  heading would add a guessed turning time to the chase time);
- chase time: the reported chase time, changed by how much the sender's walk has changed its
  travel time to the ball it reported (to the predicting robot's ball when it reported
  none): from the reported pose against from the predicted pose. Every teammate predicts a
  robot from the same message the same way, so they still compare the same numbers (re-aiming
  every teammate's time at one's own ball estimate would not: robots would rank each other
  differently). The get-up time is used up as time passes;
- uncertainty: grows linearly with the age of the message.

A teammate drops out only when the GameController lists it as off the field (penalised) or
after a dead period without a message (Northern Bites used 4-5 s).

Everything here is a pure function of the message, its arrival time and the predicting
robot's own belief: the simulator and a real robot ask the same questions.
"""

from __future__ import annotations

import math
from collections.abc import Collection
from dataclasses import dataclass

from coordination.chase_time import ChaseTimeParams, RobotConfig, chase_time
from coordination.checks import check_nonnegative
from coordination.messages import TeamMessage

Point = tuple[float, float]
Pose = tuple[float, float, float]

# Northern Bites' later code treated a teammate as dead after 4-5 s without a packet.
DEAD_AFTER_S = 4.5
# Travel time alone: what is left of a reported chase time once this is taken off is the
# bonus and penalty part, carried over unchanged.
_TRAVEL_ONLY = ChaseTimeParams(lined_up_bonus_s=0.0, few_frames_penalty_s=0.0, min_ball_frames=0)


@dataclass(frozen=True)
class PredictionParams:
    """How fast the uncertainty of a prediction grows. chase_sigma0_s: the uncertainty of a
    fresh chase time (the sender's own noise), s; chase_sigma_growth: s of chase-time
    uncertainty per s of age; position_sigma0_m / position_sigma_growth_mps likewise for the
    position (m, m/s)."""

    chase_sigma0_s: float = 0.1
    chase_sigma_growth: float = 0.5
    position_sigma0_m: float = 0.05
    position_sigma_growth_mps: float = 0.15

    def __post_init__(self) -> None:
        check_nonnegative(self, "chase_sigma0_s", "chase_sigma_growth", "position_sigma0_m",
                          "position_sigma_growth_mps")  # fmt: skip


@dataclass(frozen=True)
class Prediction:
    """A teammate as predicted at some moment. pose: field frame (m, m, rad); chase_time_s
    may be ``math.inf`` (it cannot reach the ball, or the ball is unknown); the sigmas are
    one standard deviation of the chase time (s) and of the position (m)."""

    player_number: int
    age_s: float
    pose: Pose
    chase_time_s: float
    chase_sigma_s: float
    position_sigma_m: float
    calling: bool
    role: str
    lined_up: bool
    slot: int


def reported_ball(msg: TeamMessage) -> Point | None:
    """The ball the message reports, in the field frame, or None when it saw none."""
    if not msg.ball_seen:
        return None
    x, y, th = msg.pose_field
    bx, by = msg.ball_relative
    c, s = math.cos(th), math.sin(th)
    return (x + c * bx - s * by, y + s * bx + c * by)


def predicted_pose(msg: TeamMessage, age_s: float) -> Pose:
    """Where the sender is ``age_s`` seconds after it sent ``msg``: walked from its pose
    toward its target at its walk speed, stopping there; its heading as reported.

    >>> from coordination.messages import TeamMessage
    >>> m = TeamMessage(2, 0, (0.0, 0.0, 0.0), (0.0, 0.0), 0.0, False, 1.0, 4.5, "DEFENDER",
    ...                 False, False, target_field=(0.0, 1.0), walk_speed_mps=0.25)
    >>> tuple(round(v, 3) for v in predicted_pose(m, 2.0))
    (0.0, 0.5, 0.0)
    """
    if not age_s >= 0.0:
        raise ValueError(f"age_s must be >= 0, got {age_s}")
    x, y, th = msg.pose_field
    if msg.target_field is None or msg.fallen:
        return (x, y, th)  # a robot on the ground goes nowhere until it is up
    tx, ty = msg.target_field
    gap = math.hypot(tx - x, ty - y)
    step = min(gap, msg.walk_speed_mps * age_s)
    if step <= 0.0:
        return (x, y, th)
    return (x + (tx - x) * step / gap, y + (ty - y) * step / gap, th)


def predicted_chase_time(
    msg: TeamMessage,
    age_s: float,
    pose: Pose,
    *,
    ball: Point | None,
    opponent_goal: Point,
    robot: RobotConfig,
) -> float:
    """The chase time of the sender of ``msg``, ``age_s`` seconds after it sent it, standing
    at ``pose`` (its ``predicted_pose``), against ``ball`` (None: unknown). Field frame."""
    if ball is None or not math.isfinite(msg.chase_time_s):
        return math.inf
    aim = reported_ball(msg) or ball
    walked = _travel_s(pose, aim, opponent_goal, robot) - _travel_s(
        msg.pose_field, aim, opponent_goal, robot
    )
    ct = msg.chase_time_s + walked
    if msg.fallen:
        ct -= min(age_s, robot.get_up_time_s)  # getting up, as time passes
    return max(0.0, ct)


def _travel_s(pose: Pose, aim: Point, opponent_goal: Point, robot: RobotConfig) -> float:
    """Travel time alone from ``pose`` to ``aim`` (the chase time without bonus or penalty)."""
    return chase_time(pose, aim, opponent_goal, fallen=False, ball_frames_seen=0, config=robot,
                      params=_TRAVEL_ONLY)  # fmt: skip


def chase_sigma(params: PredictionParams, age_s: float) -> float:
    """One standard deviation of a chase time predicted ``age_s`` seconds on (s)."""
    return params.chase_sigma0_s + params.chase_sigma_growth * age_s


def predict(
    msg: TeamMessage,
    heard_at: float,
    now: float,
    *,
    ball: Point | None,
    opponent_goal: Point,
    robot: RobotConfig,
    params: PredictionParams = PredictionParams(),
) -> Prediction:
    """The teammate who sent ``msg`` (heard at ``heard_at``), as predicted at ``now`` against
    ``ball``, the ball the predicting robot believes in (None: unknown). Field frame."""
    age = max(0.0, now - heard_at)
    pose = predicted_pose(msg, age)
    ct = predicted_chase_time(msg, age, pose, ball=ball, opponent_goal=opponent_goal, robot=robot)
    return Prediction(
        player_number=msg.player_number, age_s=age, pose=pose, chase_time_s=ct,
        chase_sigma_s=chase_sigma(params, age),
        position_sigma_m=params.position_sigma0_m + params.position_sigma_growth_mps * age,
        calling=msg.calling, role=msg.role, lined_up=msg.lined_up, slot=msg.slot,
    )  # fmt: skip


def dead_period_s(base_s: float, keep_alive_s: float) -> float:
    """How long a teammate may stay silent before it counts as gone: ``base_s`` (the 4-5 s
    of Northern Bites), or two of its keep-alive intervals when the budget spaces messages
    further apart than that (at 300 messages a game five robots are heard every 10 s: a
    fixed 4.5 s would make every robot believe it plays alone most of the time). A spent
    budget (``math.inf``) leaves ``base_s``: then nobody is heard again.

    >>> dead_period_s(4.5, 3.75), dead_period_s(4.5, 15.0), dead_period_s(4.5, math.inf)
    (7.5, 30.0, 4.5)
    """
    if not keep_alive_s < math.inf:
        return base_s
    return max(base_s, 2.0 * keep_alive_s)


def is_alive(
    player_number: int,
    heard_at: float,
    now: float,
    active: Collection[int],
    dead_after_s: float = DEAD_AFTER_S,
) -> bool:
    """A heard teammate still counts: the GameController lists it on the field (not
    penalised) and its last message is no older than ``dead_after_s``.

    >>> is_alive(3, heard_at=10.0, now=14.0, active={2, 3})
    True
    >>> is_alive(3, heard_at=10.0, now=14.0, active={2})  # penalised: gone at once
    False
    """
    if not dead_after_s >= 0.0:
        raise ValueError(f"dead_after_s must be >= 0, got {dead_after_s}")
    return player_number in active and now - heard_at <= dead_after_s
