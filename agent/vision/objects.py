"""What the vision knows of the world it looks at, in the field frame (DESIGN.md): the field's
lines (``ConcreteLine``) and the corners where they meet (``ConcreteCorner``), derived from
``playbook.field`` geometry, the goals' colours and height, and the robots' shape and markings.

The renderer draws from these same facts, so the scene and the detector cannot disagree.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass
from functools import lru_cache

from playbook.field import FieldGeometry

#: Height of the goals' crossbar (top of the posts), metres: 0.8 m on the 2008 and today's
#: SPL fields alike.
GOAL_HEIGHT = 0.8
#: A Nao as the vision models it: an upright cylinder, with the team marking as a waist band.
ROBOT_RADIUS = 0.13
ROBOT_HEIGHT = 0.58
ROBOT_BAND = (0.24, 0.34)  # bottom and top of the marking band, metres above the ground


class CornerShape(enum.Enum):
    L = "L"
    T = "T"


@dataclass(frozen=True)
class ConcreteLine:
    """A straight field line, centre line of the tape, from ``a`` to ``b`` (field frame)."""

    name: str
    a: tuple[float, float]
    b: tuple[float, float]

    @property
    def length(self) -> float:
        return math.dist(self.a, self.b)


@dataclass(frozen=True)
class ConcreteCorner:
    """Where two field lines meet. ``arms`` are unit directions along both lines away from
    the corner; for a T, the stem's line and arm come first."""

    name: str
    shape: CornerShape
    position: tuple[float, float]
    lines: tuple[str, str]
    arms: tuple[tuple[float, float], tuple[float, float]]


def goal_colours(own: str = "blue", opponent: str = "yellow") -> dict[int, str]:
    """Goal colour by side (-1 own goal at x < 0, +1 the other)."""
    return {-1: own, 1: opponent}


@lru_cache(maxsize=16)
def concrete_lines(field: FieldGeometry) -> tuple[ConcreteLine, ...]:
    """The straight lines of ``field`` (the centre circle is not straight and not listed)."""
    hl, hw = field.half_length, field.half_width
    lines = [
        ConcreteLine("side_left", (-hl, hw), (hl, hw)),
        ConcreteLine("side_right", (-hl, -hw), (hl, -hw)),
        ConcreteLine("goal_line_own", (-hl, -hw), (-hl, hw)),
        ConcreteLine("goal_line_opp", (hl, -hw), (hl, hw)),
        ConcreteLine("halfway", (0.0, -hw), (0.0, hw)),
    ]
    boxes = [("box", field.goal_area_depth, field.goal_area_width)]
    if (field.penalty_area_depth, field.penalty_area_width) != boxes[0][1:]:
        boxes.append(("penalty", field.penalty_area_depth, field.penalty_area_width))
    for side, tag in ((-1, "own"), (1, "opp")):
        for name, depth, width in boxes:
            x0, x1 = side * hl, side * (hl - depth)
            w = width / 2.0
            lines += [
                ConcreteLine(f"{name}_front_{tag}", (x1, -w), (x1, w)),
                ConcreteLine(f"{name}_left_{tag}", (x0, w), (x1, w)),
                ConcreteLine(f"{name}_right_{tag}", (x0, -w), (x1, -w)),
            ]
    return tuple(lines)


def _unit(p, q) -> tuple[float, float]:
    d = math.dist(p, q)
    return ((q[0] - p[0]) / d, (q[1] - p[1]) / d)


def _meeting(a: ConcreteLine, b: ConcreteLine, tol: float = 1e-6):
    """(point, a's arm directions, b's arm directions) where a and b meet, or None."""
    (x1, y1), (x2, y2) = a.a, a.b
    (x3, y3), (x4, y4) = b.a, b.b
    den = (x1 - x2) * (y3 - y4) - (y1 - y2) * (x3 - x4)
    if abs(den) < tol:
        return None
    t = ((x1 - x3) * (y3 - y4) - (y1 - y3) * (x3 - x4)) / den
    s = ((x1 - x3) * (y1 - y2) - (y1 - y3) * (x1 - x2)) / den
    if not (-tol <= t <= 1 + tol and -tol <= s <= 1 + tol):
        return None
    p = (x1 + t * (x2 - x1), y1 + t * (y2 - y1))

    def arms(line, f):
        out = []
        if f > tol:
            out.append(_unit(p, line.a))
        if f < 1 - tol:
            out.append(_unit(p, line.b))
        return out

    return p, arms(a, t), arms(b, s)


@lru_cache(maxsize=16)
def concrete_corners(field: FieldGeometry) -> tuple[ConcreteCorner, ...]:
    """Every L and T where two straight lines of ``field`` meet, named after the two lines.

    >>> from playbook.field import NAO2008
    >>> shapes = [c.shape.value for c in concrete_corners(NAO2008)]
    >>> shapes.count("L"), shapes.count("T")
    (8, 6)
    """
    lines = concrete_lines(field)
    out = []
    for i, a in enumerate(lines):
        for b in lines[i + 1 :]:
            met = _meeting(a, b)
            if met is None:
                continue
            p, arms_a, arms_b = met
            if len(arms_a) == 1 and len(arms_b) == 1:
                shape, arms = CornerShape.L, (arms_a[0], arms_b[0])
            elif len(arms_a) + len(arms_b) == 3:
                stem_a = len(arms_a) == 1
                stem, bar = (arms_a[0], arms_b[0]) if stem_a else (arms_b[0], arms_a[0])
                shape, arms = CornerShape.T, (stem, bar)
            else:
                continue  # a crossing: none on a field's straight lines
            names = (a.name, b.name) if shape is CornerShape.L or stem_a else (b.name, a.name)
            pos = (round(p[0], 9) + 0.0, round(p[1], 9) + 0.0)
            out.append(ConcreteCorner(f"{names[0]}/{names[1]}", shape, pos, names, arms))
    return tuple(out)


def seen_as_inner(corner: ConcreteCorner, viewer: tuple[float, float]) -> bool:
    """Whether a viewer at ``viewer`` sees L ``corner`` from inside its angle (the seed's
    inner L: the goalie in its box sees the box's corners as inner)."""
    (ax, ay), (bx, by) = corner.arms
    vx, vy = viewer[0] - corner.position[0], viewer[1] - corner.position[1]
    cross_ab = ax * by - ay * bx
    return (ax * vy - ay * vx) * cross_ab > 0 and (vx * by - vy * bx) * cross_ab > 0
