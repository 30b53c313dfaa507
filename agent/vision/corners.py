"""Corners (section 2.6.7 - 2.6.9): lines intersected into L (inner or outer) and T corners,
about 90 degrees on the ground, on the screen, not surrounded by green; the centre-circle
checks; and identification of each ``VisualCorner`` against the field's ``ConcreteCorner``s
by the distances from the corner to the visible goal posts."""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from functools import lru_cache

import numpy as np

from agent.vision.colors import Color, lut, scan_classes
from agent.vision.goals import Certainty, PostPercept
from agent.vision.lines import VisualLine
from agent.vision.objects import CornerShape, seen_as_inner
from agent.vision.params import VisionParams
from agent.vision.scan import classify_box
from playbook.field import ConcreteCorner, FieldGeometry

_GREEN = lut(scan_classes(Color.GREEN))


@dataclass(frozen=True)
class VisualCorner:
    """A corner as it appears on the screen."""

    pixel: tuple[float, float]
    shape: CornerShape
    inner: bool | None  # L only: seen from inside its angle
    position: tuple[float, float]  # robot ground frame
    lines: tuple[int, int]  # indices into the frame's lines (for a T, the stem first)
    candidates: tuple[str, ...] = ()  # names of the ConcreteCorners it may be

    @property
    def distance(self) -> float:
        return math.hypot(*self.position)

    @property
    def bearing(self) -> float:
        return math.atan2(self.position[1], self.position[0])


def _intersection(a: VisualLine, b: VisualLine):
    (ax, ay), (adx, ady) = a.centre, a.direction
    (bx, by), (bdx, bdy) = b.centre, b.direction
    den = adx * bdy - ady * bdx
    if abs(den) < 1e-6:
        return None
    s = ((bx - ax) * bdy - (by - ay) * bdx) / den
    return ax + s * adx, ay + s * ady


def _where(line: VisualLine, x: float, y: float, end_tol: float, reach: float) -> str | None:
    """ "end" or "middle" of ``line`` for the point (x, y) on it, None if beyond its end."""
    t = float(line.along(x, y))
    tol = max(end_tol, 0.15 * line.length)
    if t < line.t0 - reach or t > line.t1 + reach:
        return None
    if t <= line.t0 + tol or t >= line.t1 - tol:
        return "end"
    return "middle"


def _far_end(line: VisualLine, x: float, y: float) -> tuple[float, float] | None:
    """The ground point of the end of ``line`` away from (x, y)."""
    if line.ground is None:
        return None
    t = float(line.along(x, y))
    return line.ground[1] if abs(t - line.t0) < abs(t - line.t1) else line.ground[0]


def intersect_lines(frame, table, camera, lines, p: VisionParams) -> list[VisualCorner]:
    h, w, _ = frame.shape
    end_tol = p.scaled(w, 8)
    reach = p.scaled(w, 20)
    out = []
    for i in range(len(lines)):
        for j in range(i + 1, len(lines)):
            a, b = lines[i], lines[j]
            x = _intersection(a, b)
            if x is None or not (0 <= x[0] < w and 0 <= x[1] < h):
                continue
            wa, wb = _where(a, *x, end_tol, reach), _where(b, *x, end_tol, reach)
            if wa is None or wb is None or (wa, wb) == ("middle", "middle"):
                continue
            gx, gy = camera.ground_point(np.array([x[0]]), np.array([x[1]]))
            if not np.isfinite(gx[0]):
                continue
            c = (float(gx[0]), float(gy[0]))
            fa, fb = _far_end(a, *x), _far_end(b, *x)
            if fa is None or fb is None:
                continue
            da = np.subtract(fa, c)
            db = np.subtract(fb, c)
            ang = math.acos(
                np.clip(abs(da @ db) / (np.linalg.norm(da) * np.linalg.norm(db) + 1e-12), 0, 1)
            )
            if abs(ang - math.pi / 2) > p.corner_angle_tolerance:
                continue
            if _surrounded_by_green(frame, table, x, p.scaled(w, 3)):
                continue
            if (wa, wb) == ("end", "end"):
                shape, inner, order = CornerShape.L, _inner(c, da, db), (i, j)
            else:
                shape, inner = CornerShape.T, None
                order = (i, j) if wa == "end" else (j, i)
            out.append(VisualCorner(x, shape, inner, c, order))
    return out


def _inner(c, da, db) -> bool:
    """Whether the robot (origin of its ground frame) sees the L from inside its angle."""
    v = -np.asarray(c)
    cross = da[0] * db[1] - da[1] * db[0]
    return bool(
        (da[0] * v[1] - da[1] * v[0]) * cross > 0 and (v[0] * db[1] - v[1] * db[0]) * cross > 0
    )


def _surrounded_by_green(frame, table, x, radius) -> bool:
    h, w, _ = frame.shape
    r = max(2, int(radius))
    r0, r1 = max(0, int(x[1]) - r), min(h, int(x[1]) + r + 1)
    c0, c1 = max(0, int(x[0]) - r), min(w, int(x[0]) + r + 1)
    if r1 <= r0 or c1 <= c0:
        return True
    cls, _ = classify_box(frame, table, r0, r1, c0, c1)
    return float(_GREEN[cls].mean()) > 0.85


def at_centre_circle(lines: list[VisualLine], corners: list[VisualCorner]) -> bool:
    """The centre-circle checks (section 2.6.8). Before: straight field lines run in two
    directions only, so two or more lines on the ground in other directions than the longest
    line's grid are the circle's chords. After: the chords make corners close together,
    which the field's corners never are."""
    segs = []
    for line in lines:
        if line.ground is None:
            continue
        (x0, y0), (x1, y1) = line.ground
        length = math.hypot(x1 - x0, y1 - y0)
        if length >= 0.15:
            segs.append((length, math.atan2(y1 - y0, x1 - x0) % (math.pi / 2)))
    if len(segs) >= 3:
        ref = max(segs)[1]
        off = [min(abs(d - ref), math.pi / 2 - abs(d - ref)) for _, d in segs]
        if sum(o > 0.3 for o in off) >= 2:
            return True
    for i, a in enumerate(corners):
        for b in corners[i + 1 :]:
            if math.dist(a.position, b.position) < 0.4:
                return True
    return False


@lru_cache(maxsize=16)
def _inner_outer_possible(field: FieldGeometry) -> dict[str, tuple[bool, bool]]:
    """For each concrete L: can a robot on the field see it as inner, as outer? (Robots play
    inside the outer lines; seen from there the field's own corners are always inner.)"""
    c = field.bounds.grown(-0.01)  # inside the lines, not on them
    xs = np.linspace(c.x_min, c.x_max, 41)
    ys = np.linspace(c.y_min, c.y_max, 29)
    out = {}
    for corner in field.concrete_corners:
        if corner.kind != CornerShape.L.value:
            continue
        seen = {seen_as_inner(corner, (x, y)) for x in xs for y in ys}
        out[corner.name] = (True in seen, False in seen)
    return out


def _post_positions(field: FieldGeometry, goals: dict[int, str], post: PostPercept):
    """Field positions the post may stand at: one when its colour and side are known, both
    posts of its goal when the side is not (a goal colour at one end only)."""
    sides = [s for s, colour in goals.items() if colour == post.colour]
    if len(sides) != 1:
        return ()
    s = sides[0]
    if post.side not in ("left", "right") or post.id_certainty < Certainty.LIKELY:
        return field.goal_post_centres(s)
    return (field.goal_post_seen(s, post.side),)


def identify(corners: list[VisualCorner], posts, p: VisionParams) -> list[VisualCorner]:
    """Each VisualCorner with the ConcreteCorners it may be (section 2.6.9): those of its
    shape whose distance to every visible post is about the distance measured on the
    ground; all of its shape again when none is left."""
    field = p.field
    possible = _inner_outer_possible(field)
    known = [(post, _post_positions(field, p.goals, post)) for post in posts]
    known = [(post, at) for post, at in known if at]
    out = []
    for vc in corners:
        pool: list[ConcreteCorner] = [
            c for c in field.concrete_corners
            if c.kind == vc.shape.value
            and (vc.shape is CornerShape.T or possible[c.name][0 if vc.inner else 1])
        ]  # fmt: skip
        left = [c for c in pool if _fits_posts(vc, c, known, p)]
        out.append(replace(vc, candidates=tuple(c.name for c in (left or pool))))
    return out


def _fits_posts(vc: VisualCorner, c: ConcreteCorner, known, p: VisionParams) -> bool:
    for post, places in known:
        est = math.dist(vc.position, post.position)
        if not any(
            abs(est - math.dist(c.position, at))
            <= max(p.corner_post_tolerance, 0.25 * math.dist(c.position, at))
            for at in places
        ):
            return False
    return True


def line_candidates(lines: list[VisualLine], corners: list[VisualCorner], field: FieldGeometry):
    """ConcreteLine names each VisualLine may be, from the corners it makes (empty: any).
    A T's stem is the concrete T's stem; either line of an L may be either of its lines."""
    by_name = {c.name: c for c in field.concrete_corners}
    out = []
    for k, line in enumerate(lines):
        names: set[str] | None = None
        for vc in corners:
            if k not in vc.lines:
                continue
            role = vc.lines.index(k)
            these: set[str] = set()
            for name in vc.candidates:
                cc = by_name[name]
                these |= set(cc.lines) if vc.shape is CornerShape.L else {cc.lines[role]}
            names = these if names is None else names & these
        out.append(replace(line, candidates=tuple(sorted(names or ()))))
    return out
