"""Field geometry in the field frame (DESIGN.md): origin at the centre spot, +x toward the
opponent goal, +y to the left, metres. Own goal at x = -length / 2.

Two fields are named: ``spl`` (today's SPL field) and ``nao2008`` (the 6 x 4 m field of the
seed's era, which had a single box in front of each goal; there the goal box and the penalty
area are the same rectangle).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property, lru_cache
from types import MappingProxyType


@dataclass(frozen=True)
class Rect:
    """Axis-aligned rectangle in the field frame, ``x_min <= x <= x_max`` and likewise y."""

    x_min: float
    y_min: float
    x_max: float
    y_max: float

    def contains(self, x: float, y: float, margin: float = 0.0) -> bool:
        """True when (x, y) lies inside the rectangle grown by ``margin`` on every side
        (a negative margin shrinks it)."""
        return (
            self.x_min - margin <= x <= self.x_max + margin
            and self.y_min - margin <= y <= self.y_max + margin
        )

    def grown(self, margin: float) -> Rect:
        return Rect(
            self.x_min - margin, self.y_min - margin, self.x_max + margin, self.y_max + margin
        )


@dataclass(frozen=True)
class GoalPost:
    """One goal post centre. side: -1 own goal, +1 opponent goal."""

    name: str
    side: int
    x: float
    y: float


Direction = tuple[float, float]


@dataclass(frozen=True)
class ConcreteCorner:
    """A line intersection on the field. kind: "L" or "T". ``lines`` names the two
    ConcreteLines that meet there and ``arms`` holds a unit direction along each, away from
    the corner, in the same order; for a T the stem comes first (its one arm), then the bar
    (the arm toward the bar's first end)."""

    name: str
    kind: str
    x: float
    y: float
    lines: tuple[str, str]
    arms: tuple[Direction, Direction]

    @property
    def position(self) -> tuple[float, float]:
        return (self.x, self.y)


@dataclass(frozen=True)
class ConcreteLine:
    """A straight field line from (x1, y1) to (x2, y2), along its centre."""

    name: str
    x1: float
    y1: float
    x2: float
    y2: float


_END = {-1: "own", 1: "opponent"}
_SIDES = (("plus_y", 1.0), ("minus_y", -1.0))


@dataclass(frozen=True)
class FieldGeometry:
    """Dimensions of one SPL field, metres. ``length`` runs along x, ``width`` along y."""

    name: str
    length: float
    width: float
    goal_width: float  # inner width between the posts
    goal_depth: float
    goal_post_diameter: float
    goal_area_depth: float  # the "goal box" of the seed
    goal_area_width: float
    penalty_area_depth: float
    penalty_area_width: float
    penalty_mark_distance: float  # from the goal line
    centre_circle_diameter: float
    border_strip: float
    line_width: float
    ball_diameter: float

    # The field is frozen, so derived numbers are worked out once per instance (a simulated
    # match asks for them hundreds of thousands of times). ``cached_property`` writes the
    # instance dict directly; equality, hashing and repr still see only the fields.
    @cached_property
    def half_length(self) -> float:
        return self.length / 2.0

    @cached_property
    def half_width(self) -> float:
        return self.width / 2.0

    @property
    def own_goal(self) -> tuple[float, float]:
        return (-self.half_length, 0.0)

    @property
    def opponent_goal(self) -> tuple[float, float]:
        return (self.half_length, 0.0)

    @property
    def bounds(self) -> Rect:
        """The playing field inside the outer lines."""
        return Rect(-self.half_length, -self.half_width, self.half_length, self.half_width)

    @property
    def carpet(self) -> Rect:
        """The playing field plus the border strip: where robots and the ball can be."""
        return self.bounds.grown(self.border_strip)

    def goal_post_centres(self, side: int) -> tuple[tuple[float, float], tuple[float, float]]:
        """Centres of the two posts of the goal at ``side`` (-1 own, +1 opponent). The posts
        stand on the goal line, their inner edges ``goal_width`` apart."""
        x = side * self.half_length
        y = self.goal_width / 2.0 + self.goal_post_diameter / 2.0
        return ((x, y), (x, -y))

    def goal_post_seen(self, side: int, seen: str) -> tuple[float, float]:
        """Centre of the post of the goal at ``side`` that a robot on the field facing that
        goal has on its ``seen`` hand ("left" or "right"): facing +x left is +y, facing -x
        left is -y."""
        if seen not in ("left", "right"):
            raise ValueError(f"a post is seen 'left' or 'right', not {seen!r}")
        plus_y, minus_y = self.goal_post_centres(side)
        return plus_y if (seen == "left") == (side > 0) else minus_y

    @cached_property
    def goal_posts(self) -> tuple[GoalPost, ...]:
        """The four posts, own goal first; on each goal the +y post first."""
        return tuple(
            GoalPost(f"{_END[side]}_{'plus' if y > 0 else 'minus'}_y", side, x, y)
            for side in (-1, 1)
            for x, y in self.goal_post_centres(side)
        )

    @cached_property
    def concrete_corners(self) -> tuple[ConcreteCorner, ...]:
        """The line intersections localization can use (the seed's ConcreteCorners): an L at
        each field corner and at each front corner of a box, a T where a box meets the goal
        line and where the centre line meets the side lines. The centre circle is left out,
        as the seed's vision left it out."""
        return _corners(self)

    @cached_property
    def concrete_lines(self) -> tuple[ConcreteLine, ...]:
        """The straight field lines (the seed's ConcreteLines), centre circle excluded."""
        return _lines(self)

    def region(self, name: str) -> Rect:
        """A named region (see ``REGION_NAMES``); raises KeyError for an unknown name."""
        return self._region_table[name]

    @cached_property
    def _region_table(self) -> MappingProxyType[str, Rect]:
        return _regions(self)


def _box(field: FieldGeometry, side: int, depth: float, width: float) -> Rect:
    edge = side * field.half_length
    inner = edge - side * depth
    return Rect(min(edge, inner), -width / 2.0, max(edge, inner), width / 2.0)


# Conditions ask for regions on every evaluation; a simulated match asks hundreds of thousands
# of times, so the table is built once per field (fields are frozen, so hashable and fixed).
@lru_cache(maxsize=64)
def _regions(field: FieldGeometry) -> MappingProxyType[str, Rect]:
    hl, hw = field.half_length, field.half_width
    third = field.length / 3.0
    return MappingProxyType(
        {
            "field": field.bounds,
            "own_half": Rect(-hl, -hw, 0.0, hw),
            "opponent_half": Rect(0.0, -hw, hl, hw),
            "left_half": Rect(-hl, 0.0, hl, hw),
            "right_half": Rect(-hl, -hw, hl, 0.0),
            "back_third": Rect(-hl, -hw, -hl + third, hw),
            "middle_third": Rect(-hl + third, -hw, hl - third, hw),
            "front_third": Rect(hl - third, -hw, hl, hw),
            "own_goal_box": _box(field, -1, field.goal_area_depth, field.goal_area_width),
            "own_penalty_area": _box(field, -1, field.penalty_area_depth, field.penalty_area_width),
            "opponent_goal_box": _box(field, 1, field.goal_area_depth, field.goal_area_width),
            "opponent_penalty_area": _box(
                field, 1, field.penalty_area_depth, field.penalty_area_width
            ),
        }
    )


def _boxes(field: FieldGeometry) -> tuple[tuple[str, float, float], ...]:
    """(name, depth, width) of the boxes drawn in front of each goal; one when the goal area
    and the penalty area are the same rectangle (the 2008 field)."""
    boxes = [("goal_area", field.goal_area_depth, field.goal_area_width)]
    if (field.penalty_area_depth, field.penalty_area_width) != boxes[0][1:]:
        boxes.append(("penalty_area", field.penalty_area_depth, field.penalty_area_width))
    return tuple(boxes)


def _corners(field: FieldGeometry) -> tuple[ConcreteCorner, ...]:
    hl, hw = field.half_length, field.half_width
    places = []
    for side, end in _END.items():
        x = side * hl
        places += [(f"{end}_field_{s}", "L", x, k * hw) for s, k in _SIDES]
        for box, depth, width in _boxes(field):
            for s, k in _SIDES:
                y = k * width / 2.0
                places.append((f"{end}_{box}_goal_line_{s}", "T", x, y))
                places.append((f"{end}_{box}_front_{s}", "L", x - side * depth, y))
    places += [(f"centre_line_{s}", "T", 0.0, k * hw) for s, k in _SIDES]
    lines = _lines(field)
    return tuple(ConcreteCorner(n, k, x, y, *_meeting(lines, k, x, y)) for n, k, x, y in places)


def _meeting(lines: tuple[ConcreteLine, ...], kind: str, x: float, y: float):
    """(line names, arms) of the two lines through (x, y): each line's arms are the
    directions to its ends that are not the point itself."""
    through = []
    for line in lines:
        ends = ((line.x1, line.y1), (line.x2, line.y2))
        length = math.dist(*ends)
        if abs(math.dist(ends[0], (x, y)) + math.dist((x, y), ends[1]) - length) > 1e-9:
            continue
        arms = [
            ((ex - x) / d, (ey - y) / d)
            for ex, ey in ends
            if (d := math.hypot(ex - x, ey - y)) > 1e-9
        ]
        through.append((len(arms), line.name, arms[0]))
    if len(through) != 2 or sorted(n for n, _, _ in through) != ([1, 2] if kind == "T" else [1, 1]):
        raise AssertionError(f"no {kind} of two lines at ({x}, {y})")  # the tables disagree
    through.sort(key=lambda t: t[0])  # a T's stem (one arm) first; stable for an L
    (_, a, arm_a), (_, b, arm_b) = through
    return (a, b), (arm_a, arm_b)


def _lines(field: FieldGeometry) -> tuple[ConcreteLine, ...]:
    hl, hw = field.half_length, field.half_width
    out = [
        ConcreteLine("side_line_plus_y", -hl, hw, hl, hw),
        ConcreteLine("side_line_minus_y", -hl, -hw, hl, -hw),
        ConcreteLine("centre_line", 0.0, -hw, 0.0, hw),
    ]
    for side, end in _END.items():
        x = side * hl
        out.append(ConcreteLine(f"{end}_goal_line", x, -hw, x, hw))
        for box, depth, width in _boxes(field):
            front, w = x - side * depth, width / 2.0
            out.append(ConcreteLine(f"{end}_{box}_front", front, -w, front, w))
            for s, k in _SIDES:
                out.append(ConcreteLine(f"{end}_{box}_side_{s}", x, k * w, front, k * w))
    return tuple(out)


REGION_NAMES: tuple[str, ...] = (
    "field",
    "own_half",
    "opponent_half",
    "left_half",
    "right_half",
    "back_third",
    "middle_third",
    "front_third",
    "own_goal_box",
    "own_penalty_area",
    "opponent_goal_box",
    "opponent_penalty_area",
)

SPL = FieldGeometry(
    name="spl",
    length=9.0,
    width=6.0,
    goal_width=1.5,
    goal_depth=0.5,
    goal_post_diameter=0.1,
    goal_area_depth=0.6,
    goal_area_width=2.2,
    penalty_area_depth=1.65,
    penalty_area_width=4.0,
    penalty_mark_distance=1.3,
    centre_circle_diameter=1.5,
    border_strip=0.7,
    line_width=0.05,
    ball_diameter=0.1,
)

# The 2008 Nao field: 6 x 4 m, one box in front of each goal (the seed's "goal box").
NAO2008 = FieldGeometry(
    name="nao2008",
    length=6.0,
    width=4.0,
    goal_width=1.4,
    goal_depth=0.4,
    goal_post_diameter=0.1,
    goal_area_depth=0.6,
    goal_area_width=3.0,
    penalty_area_depth=0.6,
    penalty_area_width=3.0,
    penalty_mark_distance=1.8,
    centre_circle_diameter=1.2,
    border_strip=0.675,
    line_width=0.05,
    ball_diameter=0.08,
)

FIELDS: MappingProxyType[str, FieldGeometry] = MappingProxyType(
    {SPL.name: SPL, NAO2008.name: NAO2008}
)
