"""Position and heading models of a sub-role: where to stand as a function of the ball.

Each model is a frozen dataclass registered by its YAML ``type``; ``model_type(name)`` raises
on names it does not know. Positions are computed by ``playbook.runtime`` so the exported
module gives the same numbers.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from functools import cached_property, lru_cache
from typing import ClassVar, Protocol

from playbook import runtime
from playbook.field import FieldGeometry

Point = tuple[float, float]


@dataclass(frozen=True)
class PositionContext:
    """What a position model may look at besides the ball."""

    field: FieldGeometry
    game_time: float
    # Resolves another sub-role's position model by name (for ``mirror``).
    resolve: Callable[[str], PositionModel]


class PositionModel(Protocol):
    kind: ClassVar[str]

    def position(self, ball: Point, ctx: PositionContext) -> Point: ...


@dataclass(frozen=True)
class FixedPoint:
    at: Point
    kind: ClassVar[str] = "point"

    def position(self, ball: Point, ctx: PositionContext) -> Point:
        return self.at


BALL_OFFSET_VARIANTS = ("point", "x_line", "y_line", "box")


@dataclass(frozen=True)
class BallOffset:
    """clip(ball + offset, min, max). The 2008 editor's variants are degenerate boxes:
    ``x_line`` keeps x fixed (min x == max x) and follows the ball in y, ``y_line`` keeps y
    fixed, ``point`` fixes both, ``box`` clips both."""

    offset: Point
    minimum: Point
    maximum: Point
    kind: ClassVar[str] = "ball_offset"
    VARIANTS: ClassVar[tuple[str, ...]] = ("box", "x_line", "y_line", "point")

    @staticmethod
    def default_limits(field: FieldGeometry) -> tuple[Point, Point]:
        """(min, max) where a file gives none: the field's outer lines."""
        b = field.bounds
        return (b.x_min, b.y_min), (b.x_max, b.y_max)

    @property
    def variant(self) -> str:
        fixed_x = self.minimum[0] == self.maximum[0]
        fixed_y = self.minimum[1] == self.maximum[1]
        if fixed_x and fixed_y:
            return "point"
        if fixed_x:
            return "x_line"
        if fixed_y:
            return "y_line"
        return "box"

    def position(self, ball: Point, ctx: PositionContext) -> Point:
        return runtime.ball_offset(
            ball[0], ball[1], self.offset[0], self.offset[1],
            self.minimum[0], self.minimum[1], self.maximum[0], self.maximum[1],
        )  # fmt: skip


@dataclass(frozen=True)
class Sample:
    """The position drawn for one ball position."""

    ball: Point
    target: Point


@dataclass(frozen=True)
class Samples:
    """Positions drawn for sample ball positions, blended linearly over a Delaunay
    triangulation of those ball positions (HELIOS fedit2 style). Outside the hull of the
    samples the nearest point of the hull is used. ``mirror_y`` adds every sample reflected in
    the x axis (a sub-role symmetric in itself)."""

    samples: tuple[Sample, ...]
    mirror_y: bool = False
    kind: ClassVar[str] = "samples"

    @cached_property
    def effective(self) -> tuple[Sample, ...]:
        """The samples with their mirror images, without repeating a ball position."""
        out = list(self.samples)
        if self.mirror_y:
            seen = {s.ball for s in out}
            for s in self.samples:
                m = Sample(runtime.mirror_y(*s.ball), runtime.mirror_y(*s.target))
                if m.ball not in seen:
                    seen.add(m.ball)
                    out.append(m)
        return tuple(out)

    @cached_property
    def triangulation(self) -> Triangulation:
        return triangulate(tuple(s.ball for s in self.effective))

    @cached_property
    def _tables(self) -> tuple[tuple[Point, ...], tuple[Point, ...], Triangulation]:
        """What ``interpolate`` reads, built once (the samples are frozen)."""
        eff = self.effective
        return tuple(s.ball for s in eff), tuple(s.target for s in eff), self.triangulation

    def position(self, ball: Point, ctx: PositionContext) -> Point:
        balls, targets, tri = self._tables
        return runtime.interpolate(
            ball[0], ball[1], balls, targets, tri.triangles, tri.edges
        )  # fmt: skip


@dataclass(frozen=True)
class TeamSamples(Samples):
    """A sub-role's share of its formation's whole-team samples (fedit2's model): each of the
    formation's samples places the ball and every robot, and this sub-role stands where the
    samples put it. The formation is named so the file says where the numbers live; the
    loader copies this sub-role's column of them into ``samples``. Every sub-role of one
    formation has the same ball positions, so they share one triangulation."""

    formation: str = ""
    kind: ClassVar[str] = "team_samples"

    @cached_property
    def triangulation(self) -> Triangulation:
        return _shared_triangulation(tuple(s.ball for s in self.samples))


@dataclass(frozen=True)
class Triangulation:
    triangles: tuple[tuple[int, int, int], ...]
    edges: tuple[tuple[int, int], ...]


def triangulate(points: tuple[Point, ...]) -> Triangulation:
    """Delaunay triangles and hull boundary edges of distinct points. Points all on one line
    give no triangles and the segments joining them in order along the line; a single point
    gives neither."""
    if len(points) < 2:
        return Triangulation((), ())
    import numpy as np

    pts = np.asarray(points, dtype=float)
    centred = pts - pts.mean(axis=0)
    # Collinear (or nearly so) sets have no 2D triangulation; qhull would reject them.
    sv = np.linalg.svd(centred, compute_uv=False)
    if len(points) < 3 or sv[1] <= 1e-9 * max(sv[0], 1.0):
        direction = np.linalg.svd(centred)[2][0]
        # SVD leaves the sign open; fix it so the same points always give the same order.
        if direction[0] < -1e-12 or (abs(direction[0]) <= 1e-12 and direction[1] < 0):
            direction = -direction
        order = sorted(range(len(points)), key=lambda i: (float(centred[i] @ direction), i))
        return Triangulation((), tuple((order[i], order[i + 1]) for i in range(len(order) - 1)))
    from scipy.spatial import Delaunay

    d = Delaunay(pts)
    triangles = tuple(sorted(tuple(int(v) for v in simplex) for simplex in d.simplices))
    edges = tuple(sorted(tuple(sorted(int(v) for v in e)) for e in d.convex_hull))
    return Triangulation(triangles, edges)  # type: ignore[arg-type]


@lru_cache(maxsize=64)
def _shared_triangulation(points: tuple[Point, ...]) -> Triangulation:
    """One Delaunay for the sub-roles of a formation's team samples, whose balls are the
    same points."""
    return triangulate(points)


@dataclass(frozen=True)
class Path:
    """Waypoints walked at ``speed`` m/s by a roaming searcher, from game time 0: a closed
    path loops, an open one is walked back and forth."""

    waypoints: tuple[Point, ...]
    speed: float = 0.2
    closed: bool = True
    kind: ClassVar[str] = "path"

    def position(self, ball: Point, ctx: PositionContext) -> Point:
        return runtime.path_point(self.waypoints, self.closed, self.speed, ctx.game_time)


@dataclass(frozen=True)
class Mirror:
    """The position of another sub-role for the ball reflected in the x axis, reflected back:
    LEFT_DEEP_BACK as the mirror of RIGHT_DEEP_BACK."""

    of: str
    kind: ClassVar[str] = "mirror"

    def position(self, ball: Point, ctx: PositionContext) -> Point:
        x, y = ctx.resolve(self.of).position(runtime.mirror_y(*ball), ctx)
        return runtime.mirror_y(x, y)


POSITION_TYPES: dict[str, type] = {
    m.kind: m for m in (FixedPoint, BallOffset, Samples, TeamSamples, Path, Mirror)
}


def model_type(name: str) -> type:
    try:
        return POSITION_TYPES[name]
    except KeyError:
        raise KeyError(
            f"unknown position type {name!r}; known: {', '.join(POSITION_TYPES)}"
        ) from None


class HeadingModel(Protocol):
    kind: ClassVar[str]

    def heading(self, target: Point, ball: Point, field: FieldGeometry) -> float: ...


@dataclass(frozen=True)
class FaceBall:
    kind: ClassVar[str] = "face_ball"

    def heading(self, target: Point, ball: Point, field: FieldGeometry) -> float:
        return runtime.heading_face_ball(*target, *ball, 0.0, field.half_length)


@dataclass(frozen=True)
class FixedHeading:
    angle: float = 0.0
    kind: ClassVar[str] = "fixed"

    def heading(self, target: Point, ball: Point, field: FieldGeometry) -> float:
        return runtime.heading_fixed(*target, *ball, self.angle, field.half_length)


@dataclass(frozen=True)
class FaceOpponentGoal:
    kind: ClassVar[str] = "face_opponent_goal"

    def heading(self, target: Point, ball: Point, field: FieldGeometry) -> float:
        return runtime.heading_face_opponent_goal(*target, *ball, 0.0, field.half_length)


HEADING_TYPES: dict[str, type] = {h.kind: h for h in (FaceBall, FixedHeading, FaceOpponentGoal)}

# Sub-role flags the evaluator understands. Loading rejects any other name.
FLAGS: dict[str, str] = {
    "avoid_own_goal_box": "keep the target out of the own goal box (illegal defender)",
}

# How far outside the own goal box a flagged target is kept (m).
GOAL_BOX_CLEARANCE = 0.05


def normalise_angle(a: float) -> float:
    """a wrapped into (-pi, pi]."""
    a = math.fmod(a, 2.0 * math.pi)
    if a <= -math.pi:
        a += 2.0 * math.pi
    elif a > math.pi:
        a -= 2.0 * math.pi
    return a
