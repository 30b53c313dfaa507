"""What the vision knows of the world it looks at beyond ``playbook.field`` (the one home of
the field's lines and corners, ``FieldGeometry.concrete_lines`` / ``concrete_corners``): the
goals' colours and height, the robots' shape and markings, and how a corner is seen.

The renderer draws from these same facts, so the scene and the detector cannot disagree.
"""

from __future__ import annotations

import enum

from playbook.field import ConcreteCorner

#: Height of the goals' crossbar (top of the posts), metres: 0.8 m on the 2008 and today's
#: SPL fields alike.
GOAL_HEIGHT = 0.8
#: A Nao as the vision models it: an upright cylinder, with the team marking as a waist band.
ROBOT_RADIUS = 0.13
ROBOT_HEIGHT = 0.58
ROBOT_BAND = (0.24, 0.34)  # bottom and top of the marking band, metres above the ground


class CornerShape(enum.Enum):
    """The shape of a corner seen; its value is the ``kind`` of the field's ConcreteCorner."""

    L = "L"
    T = "T"


def goal_colours(own: str = "blue", opponent: str = "yellow") -> dict[int, str]:
    """Goal colour by side (-1 own goal at x < 0, +1 the other)."""
    return {-1: own, 1: opponent}


def seen_as_inner(corner: ConcreteCorner, viewer: tuple[float, float]) -> bool:
    """Whether a viewer at ``viewer`` sees L ``corner`` from inside its angle (the seed's
    inner L: the goalie in its box sees the box's corners as inner)."""
    (ax, ay), (bx, by) = corner.arms
    vx, vy = viewer[0] - corner.position[0], viewer[1] - corner.position[1]
    cross_ab = ax * by - ay * bx
    return (ax * vy - ay * vx) * cross_ab > 0 and (vx * by - vy * bx) * cross_ab > 0
