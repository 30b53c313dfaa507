"""The navigator: spin-walk-spin and omni to a pose, walk-forever, field and goal box kept."""

import math

from agent.behavior.navigator import Navigator
from agent.platform.base import MotionKind
from playbook.field import FIELDS

FIELD = FIELDS["nao2008"]


class Clock:
    t = 0.0

    def __call__(self):
        return self.t


def nav(mode):
    n = Navigator(Clock(), FIELD, mode)
    n.run()
    return n


def test_spin_walk_spin_turns_walks_then_turns():
    n = nav("spin-walk-spin")
    n.pose = (0.0, 0.0, 0.0)
    n.goTo((0.0, 1.0, math.pi))  # straight to the left, end facing -x
    n.run()
    assert n.currentState == "spin"
    assert n.request.kind is MotionKind.WALK_TO
    assert n.request.target[:2] == (0.0, 0.0)  # turn on the spot
    assert math.isclose(n.request.target[2], math.pi / 2)
    n.pose = (0.0, 0.0, math.pi / 2)
    n.run()
    assert n.currentState == "walkStraight"
    assert math.isclose(n.request.target[0], 1.0) and abs(n.request.target[1]) < 1e-9
    n.pose = (0.0, 0.98, math.pi / 2)
    n.run()
    assert n.currentState == "finalSpin"
    n.pose = (0.0, 0.98, math.pi)
    n.run()
    assert n.currentState == "atGoal" and n.request.kind is MotionKind.STAND
    assert [t.target for t in n.trace][-4:] == ["spin", "walkStraight", "finalSpin", "atGoal"]


def test_omni_walks_straight_to_the_pose():
    n = nav("omni")
    n.pose = (1.0, 0.0, math.pi / 2)
    n.goTo((2.0, 0.0, 0.0))
    n.run()
    assert n.currentState == "omniWalk"
    x, y, h = n.request.target  # robot frame: the goal is to the robot's right
    assert abs(x) < 1e-9 and math.isclose(y, -1.0) and math.isclose(h, -math.pi / 2)


def test_goals_stay_on_the_field_and_out_of_the_own_box_when_asked():
    n = nav("omni")
    assert n.legal((9.0, -7.0, 0.0), False)[:2] == (FIELD.half_length, -FIELD.half_width)
    box = FIELD.region("own_goal_box")
    x, y, _ = n.legal((-FIELD.half_length + 0.1, 0.0, 0.0), True)
    assert not box.contains(x, y)
    assert n.legal((-FIELD.half_length + 0.1, 0.0, 0.0), False)[0] == -FIELD.half_length + 0.1


def test_walk_forever_keeps_walking():
    n = nav("omni")
    n.walkForever(0.2)
    for _ in range(3):
        n.run()
        assert n.request.kind is MotionKind.WALK and n.request.velocity == (0.2, 0.0, 0.0)
    n.spinForever(0.5)
    n.run()
    assert n.currentState == "spinForever" and n.request.velocity == (0.0, 0.0, 0.5)
