"""Chase time: the estimated time for one robot to reach the ball (seed section 4.2.5).

The seed computes it "primarily around odometry", assuming an unobstructed path, and lowers it
for a robot "lined up behind the ball going towards the opponent's goal" so that the robot best
placed to score tends to become CHASER even when it is not the closest.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from coordination.checks import check_nonnegative
from playbook.runtime import wrap_angle

Point = tuple[float, float]
Pose = tuple[float, float, float]


@dataclass(frozen=True)
class RobotConfig:
    """How fast one robot moves. Defaults are a modern Nao walk (DESIGN.md reference numbers).

    forward_speed_mps: walking speed straight ahead, m/s.
    turn_speed_radps: turning speed on the spot, rad/s.
    get_up_time_s: time from lying on the ground to walking again, s.
    """

    forward_speed_mps: float = 0.3
    turn_speed_radps: float = 1.0
    get_up_time_s: float = 3.0

    def __post_init__(self) -> None:
        if not (self.forward_speed_mps > 0 and math.isfinite(self.forward_speed_mps)):
            raise ValueError(f"forward_speed_mps must be positive, got {self.forward_speed_mps}")
        if not (self.turn_speed_radps > 0 and math.isfinite(self.turn_speed_radps)):
            raise ValueError(f"turn_speed_radps must be positive, got {self.turn_speed_radps}")
        if not (0 <= self.get_up_time_s < math.inf):
            raise ValueError(f"get_up_time_s must be >= 0, got {self.get_up_time_s}")


@dataclass(frozen=True)
class ChaseTimeParams:
    """Bonuses and penalties on top of the travel time. To be tuned; defaults are a start.

    lined_up_bonus_s: subtracted when the robot is lined up behind the ball toward the
        opponent goal, s.
    alignment_tolerance_rad: largest angle between robot->ball and ball->goal that still counts
        as lined up, rad.
    few_frames_penalty_s: added when the robot saw the ball in fewer than
        ``min_ball_frames`` recent frames (its own estimate is then unreliable), s.
    min_ball_frames: how many recent frames with the ball make the estimate trustworthy.
    """

    lined_up_bonus_s: float = 1.0
    alignment_tolerance_rad: float = math.radians(20.0)
    few_frames_penalty_s: float = 2.0
    min_ball_frames: int = 3

    def __post_init__(self) -> None:
        check_nonnegative(self, "lined_up_bonus_s", "few_frames_penalty_s")
        if not (0 <= self.alignment_tolerance_rad <= math.pi):
            raise ValueError(
                f"alignment_tolerance_rad must be in [0, pi], got {self.alignment_tolerance_rad}"
            )
        if self.min_ball_frames < 0:
            raise ValueError(f"min_ball_frames must be >= 0, got {self.min_ball_frames}")


def is_lined_up(robot_xy: Point, ball: Point, opponent_goal: Point, tolerance_rad: float) -> bool:
    """True when the robot stands behind the ball on the line from the ball to the goal, i.e.
    walking straight through the ball would push it toward the goal. Field frame."""
    if math.dist(robot_xy, ball) == 0.0 or math.dist(ball, opponent_goal) == 0.0:
        # A direction to a point one stands on is undefined; no bonus rather than a guess.
        return False
    to_ball = math.atan2(ball[1] - robot_xy[1], ball[0] - robot_xy[0])
    to_goal = math.atan2(opponent_goal[1] - ball[1], opponent_goal[0] - ball[0])
    return abs(wrap_angle(to_ball - to_goal)) <= tolerance_rad


def chase_time(
    robot_pose: Pose,
    ball: Point,
    opponent_goal: Point,
    *,
    fallen: bool,
    ball_frames_seen: int,
    config: RobotConfig,
    params: ChaseTimeParams,
) -> float:
    """Estimated seconds for the robot to reach the ball, never negative.

    Walk time (distance / forward speed) plus the time to turn toward the ball, plus the get-up
    time when fallen and a penalty when the ball was seen in too few recent frames, minus the
    lined-up bonus. ``robot_pose`` is (x m, y m, heading rad) and ``ball`` / ``opponent_goal``
    are (x, y) in m, all in the field frame.

    >>> chase_time((0.0, 0.0, 0.0), (0.6, 0.0), (4.5, 0.0), fallen=False, ball_frames_seen=10,
    ...            config=RobotConfig(), params=ChaseTimeParams(lined_up_bonus_s=0.5))
    1.5
    """
    if ball_frames_seen < 0:
        raise ValueError(f"ball_frames_seen must be >= 0, got {ball_frames_seen}")
    x, y, theta = robot_pose
    bx, by = ball
    gx, gy = opponent_goal
    # A NaN would otherwise vanish in the final max() and report a time of zero: the robot
    # would claim the ball on garbage.
    isfinite = math.isfinite
    # A finite sum has finite terms (one test, the common case); a sum that overflowed asks
    # term by term.
    if not isfinite(x + y + theta + bx + by + gx + gy) and not (
        isfinite(x) and isfinite(y) and isfinite(theta) and isfinite(bx) and isfinite(by)
        and isfinite(gx) and isfinite(gy)
    ):  # fmt: skip
        raise ValueError("chase_time needs finite pose, ball and goal coordinates")
    distance = math.hypot(bx - x, by - y)  # math.dist's arithmetic, without the tuple
    walk = distance / config.forward_speed_mps
    # Standing on the ball there is nothing to turn toward.
    bearing = math.atan2(by - y, bx - x) if distance > 0.0 else theta
    turn = abs(wrap_angle(bearing - theta)) / config.turn_speed_radps
    total = walk + turn
    if fallen:
        total += config.get_up_time_s
    if ball_frames_seen < params.min_ball_frames:
        total += params.few_frames_penalty_s
    # is_lined_up, with the distance and bearing already at hand (the same arithmetic).
    if distance != 0.0 and not (bx == gx and by == gy):
        to_goal = math.atan2(gy - by, gx - bx)
        if abs(wrap_angle(bearing - to_goal)) <= params.alignment_tolerance_rad:
            total -= params.lined_up_bonus_s
    return max(0.0, total)
