"""Chase time off the axes and at its boundaries, worked out by hand.

Seed 4.2.5: the chase time is computed "primarily around odometry" and lowered for a robot
"lined up behind the ball going towards the opponent's goal". Walk time is distance / 0.3 m/s,
turn time the short-way angle / turn speed, the lined-up bonus 1 s unless a case says otherwise.
"""

from __future__ import annotations

import math

import pytest

from coordination.chase_time import ChaseTimeParams, RobotConfig, chase_time, is_lined_up
from playbook.runtime import wrap_angle

GOAL = (4.5, 0.0)
WALK_1M = 1.0 / 0.3


def t(pose, ball, *, goal=GOAL, fallen=False, frames=10, config=None, params=None):
    return chase_time(
        pose, ball, goal, fallen=fallen, ball_frames_seen=frames,
        config=config or RobotConfig(), params=params or ChaseTimeParams(),
    )  # fmt: skip


def test_off_the_axes_walk_and_turn():
    # robot (1, 0) facing +x, ball (2, 1): sqrt(2) m at 45 degrees; ball -> goal points at
    # atan2(-1, 2.5) = -21.8 degrees, 66.8 from the walk: not lined up
    assert t((1.0, 0.0, 0.0), (2.0, 1.0)) == pytest.approx(math.sqrt(2) / 0.3 + math.pi / 4)


def test_turn_time_uses_the_turn_speed():
    # a quarter turn at 0.5 rad/s takes pi s; 1 m to walk; the ball is not in front of the goal
    slow = RobotConfig(turn_speed_radps=0.5)
    assert t((0.0, 0.0, 0.0), (0.0, 1.0), config=slow) == pytest.approx(WALK_1M + math.pi)


def test_standing_on_the_ball_there_is_nothing_to_turn_toward():
    assert t((1.0, 1.0, 1.0), (1.0, 1.0)) == 0.0


def test_standing_on_the_ball_earns_no_lined_up_bonus():
    # fallen on the ball while facing the goal: just the 3 s get-up, no bonus (the direction
    # from a robot to the ball it stands on is undefined)
    assert t((1.0, 0.0, 0.0), (1.0, 0.0), fallen=True) == pytest.approx(3.0)


def test_lined_up_exactly_one_metre_behind():
    # robot (0, 0) facing +x, ball 1 m ahead on the line to the goal: 1 m walk minus 1 s
    assert t((0.0, 0.0, 0.0), (1.0, 0.0)) == pytest.approx(WALK_1M - 1.0)


def test_lined_up_off_the_axes():
    # ball (4, 0.5): toward the goal (4.5, 0) is -45 degrees. The robot stands 1 m behind the
    # ball on that line, facing along it: 1 m walk, no turn, the bonus.
    d = math.sqrt(0.5)
    pose = (4.0 - d, 0.5 + d, -math.pi / 4)
    assert t(pose, (4.0, 0.5)) == pytest.approx(WALK_1M - 1.0)
    # the same, from (1, 0) behind a ball at (2, 0) but with the goal at (2, 3): 90 degrees off
    assert t((1.0, 0.0, 0.0), (2.0, 0.0), goal=(2.0, 3.0)) == pytest.approx(WALK_1M)


def test_a_ball_on_the_goal_centre_has_no_direction_to_the_goal():
    # no bonus: 1 m walk only
    assert t((3.5, 0.0, 0.0), GOAL) == pytest.approx(WALK_1M)


def test_a_ball_level_with_the_goal_in_x_is_still_judged():
    # ball (4.5, 1), goal (4.5, 0): toward the goal is -90 degrees; the robot at (4.5, 2)
    # facing -y walks 1 m straight through the ball toward the goal: the bonus
    assert t((4.5, 2.0, -math.pi / 2), (4.5, 1.0)) == pytest.approx(WALK_1M - 1.0)


def test_zero_tolerance_still_counts_an_exact_line():
    # "largest angle ... that still counts as lined up": an angle of exactly 0 counts at 0
    params = ChaseTimeParams(alignment_tolerance_rad=0.0)
    assert t((0.0, 0.0, 0.0), (0.6, 0.0), params=params) == pytest.approx(2.0 - 1.0)
    assert is_lined_up((0.0, 0.0), (0.6, 0.0), GOAL, 0.0) is True


@pytest.mark.parametrize(
    ("robot", "ball", "goal", "expected"),
    [
        ((2.5, 0.0), (3.5, 0.0), GOAL, True),  # the ball 1 m from the goal
        ((1.0, 1.0), (2.0, 1.0), (4.5, 1.0), True),  # a line at y = 1
        ((1.0, 0.0), (1.0, 2.0), (1.0, 4.5), True),  # a vertical line at x = 1
        ((2.0, 1.0), (1.0, 1.0), (4.5, 1.0), False),  # in front of the ball
        ((1.0, 1.0), (2.0, 1.0), (2.0, 1.0), False),  # ball on the goal: undefined
    ],
)
def test_is_lined_up_off_the_axes(robot, ball, goal, expected):
    assert is_lined_up(robot, ball, goal, math.radians(20.0)) is expected


@pytest.mark.parametrize(
    ("a", "want"),
    [
        (0.25, 0.25),
        (math.pi, -math.pi),  # [-pi, pi): pi wraps to -pi
        (-math.pi, -math.pi),
        (2.0 * math.pi, 0.0),
        (1.5 * math.pi, -0.5 * math.pi),
        (-1.5 * math.pi, 0.5 * math.pi),
        (4.0 * math.pi + 0.25, 0.25),
    ],
)
def test_wrap_angle(a, want):
    assert wrap_angle(a) == pytest.approx(want, abs=1e-12)


def test_parameters_accept_their_boundaries():
    ChaseTimeParams(lined_up_bonus_s=0.0, few_frames_penalty_s=0.0, min_ball_frames=0,
                    alignment_tolerance_rad=0.0)  # fmt: skip
    ChaseTimeParams(lined_up_bonus_s=0.5, few_frames_penalty_s=0.5, alignment_tolerance_rad=0.5)
    ChaseTimeParams(alignment_tolerance_rad=math.pi)
    RobotConfig(forward_speed_mps=0.5, turn_speed_radps=0.5, get_up_time_s=0.0)
    RobotConfig(get_up_time_s=0.5)


@pytest.mark.parametrize(
    ("make", "message"),
    [
        (lambda: ChaseTimeParams(lined_up_bonus_s=math.inf), "lined_up_bonus_s must be finite and >= 0, got inf"),
        (lambda: ChaseTimeParams(few_frames_penalty_s=-1.0), "few_frames_penalty_s must be finite and >= 0, got -1.0"),
        (lambda: ChaseTimeParams(alignment_tolerance_rad=4.0), r"alignment_tolerance_rad must be in \[0, pi\], got 4.0"),
        (lambda: ChaseTimeParams(min_ball_frames=-1), "min_ball_frames must be >= 0, got -1"),
        (lambda: RobotConfig(forward_speed_mps=0.0), "forward_speed_mps must be positive, got 0.0"),
        (lambda: RobotConfig(turn_speed_radps=0.0), "turn_speed_radps must be positive, got 0.0"),
        (lambda: RobotConfig(get_up_time_s=math.inf), "get_up_time_s must be >= 0, got inf"),
    ],
)  # fmt: skip
def test_bad_parameters_say_what_is_wrong(make, message):
    with pytest.raises(ValueError, match=f"^{message}$"):
        make()


def test_bad_inputs_say_what_is_wrong():
    with pytest.raises(ValueError, match="^ball_frames_seen must be >= 0, got -1$"):
        t((0.0, 0.0, 0.0), (1.0, 0.0), frames=-1)
    with pytest.raises(
        ValueError, match="^chase_time needs finite pose, ball and goal coordinates$"
    ):
        t((0.0, 0.0, math.nan), (1.0, 0.0))


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
@pytest.mark.parametrize("where", range(7), ids=["x", "y", "theta", "bx", "by", "gx", "gy"])
def test_each_coordinate_is_checked(where, bad):
    values = [0.0, 0.0, 0.0, 1.0, 0.0, 4.5, 0.0]
    values[where] = bad
    x, y, th, bx, by, gx, gy = values
    with pytest.raises(ValueError, match="^chase_time needs finite pose, ball and goal"):
        t((x, y, th), (bx, by), goal=(gx, gy))


def test_huge_finite_coordinates_are_not_refused():
    # Their sum overflows to inf, but every coordinate is finite: the walk alone is then
    # beyond any float, so the time is inf, not an error.
    assert t((1e308, 1e308, 0.0), (-1e308, 0.0), goal=(1e308, 0.0)) == math.inf
