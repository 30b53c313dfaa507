"""Goal posts (section 2.4, as adapted to the Nao in 2.7): the longest run of a goal colour
seeds a post; ``vertical_scan`` / ``horizontal_scan`` build the rectangle, which is shrunk to
its solidly coloured core; the filters; which post it is (left or right, by the methods of
section 2.4.2, with two certainty slots); the second post; and the distance, from the post's
foot on the ground when it is seen, else from its top (the crossbar's known height), else
from its width."""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass

import numpy as np

from agent.vision.camera import Camera
from agent.vision.colors import SOFT, Color, lut, scan_classes
from agent.vision.geometry import point_on_plane
from agent.vision.objects import GOAL_HEIGHT
from agent.vision.params import VisionParams
from agent.vision.scan import Scan, classify_box, classify_points, runs
from agent.vision.table import ColorTable

GOAL_CLASS = {"yellow": Color.YELLOW, "blue": Color.BLUE, "white": Color.WHITE}
_SOFT = lut(set(SOFT))
_GROUND = lut({Color.GREEN, Color.WHITE, Color.BLUE_GREEN, Color.YELLOW_WHITE})


class Certainty(enum.IntEnum):
    NONE = 0
    UNSURE = 1  # a guess (preponderance of colour)
    LIKELY = 2
    SURE = 3


@dataclass(frozen=True)
class PostPercept:
    colour: str  # "yellow", "blue" or "white"
    side: str  # "left", "right" or "unknown", as seen facing the goal
    id_certainty: Certainty  # how sure which post it is
    certainty: Certainty  # how sure it is a post at all
    distance: float  # m, robot ground frame origin to the post's centre
    bearing: float  # rad
    position: tuple[float, float]  # robot ground frame
    rect: tuple[int, int, int, int]  # left, top, right, bottom (px, inclusive)
    distance_from: str  # "foot", "top" or "width"


def _last_good(good: np.ndarray, bad_limit: int) -> int:
    """Index of the last good element before ``bad_limit`` bad ones were seen (-1 if none)."""
    bad = np.cumsum(~good)
    stop = np.searchsorted(bad, bad_limit)  # first index where the limit is reached
    idx = np.flatnonzero(good[:stop])
    return int(idx[-1]) if len(idx) else -1


def vertical_scan(frame, table, member, x: int, y: int, step: int, bad_limit: int) -> int:
    """Row of the last ``member`` pixel scanning from (x, y) up (step -1) or down (+1) until
    ``bad_limit`` pixels of the wrong colour were counted."""
    h = frame.shape[0]
    rows = np.arange(y, -1, -1) if step < 0 else np.arange(y, h)
    good = member[classify_points(frame, table, rows, np.full(len(rows), x))]
    k = _last_good(good, bad_limit)
    return int(rows[max(k, 0)])


def horizontal_scan(frame, table, member, x: int, y: int, step: int, bad_limit: int) -> int:
    """Column of the last ``member`` pixel scanning from (x, y) left (-1) or right (+1)."""
    w = frame.shape[1]
    cols = np.arange(x, -1, -1) if step < 0 else np.arange(x, w)
    good = member[classify_points(frame, table, np.full(len(cols), y), cols)]
    k = _last_good(good, bad_limit)
    return int(cols[max(k, 0)])


def find_posts(frame, camera: Camera, table: ColorTable, scan: Scan, p: VisionParams):
    out: list[PostPercept] = []
    for colour in dict.fromkeys(p.goals.values()):
        out += _posts_of(frame, camera, table, scan, p, colour)
    return tuple(out)


def _posts_of(frame, camera, table, scan, p, colour):
    target = GOAL_CLASS[colour]
    member = lut(scan_classes(target))
    mask = member[scan.classes]
    if colour == "white":  # white posts stand above the field; white below it is lines
        rows = np.arange(scan.height)[:, None]
        mask &= rows < scan.field_edge[None, :]
    r = runs(mask, min_length=max(3, int(p.post_min_height) // 2))
    if len(r) == 0:
        return []
    first = _post_from_runs(frame, camera, table, scan, p, colour, member, r, None)
    if first is None:
        return []
    second = _post_from_runs(frame, camera, table, scan, p, colour, member, r, first)
    if second is None:
        return [first]
    return _pair(first, second)


def _pair(a: PostPercept, b: PostPercept) -> list[PostPercept]:
    """Two posts of one goal: the one further left in the image is the left post."""
    left, right = (a, b) if a.rect[0] < b.rect[0] else (b, a)
    sure = max(a.id_certainty, b.id_certainty, Certainty.LIKELY)
    return [
        _replace(left, side="left", id_certainty=sure),
        _replace(right, side="right", id_certainty=sure),
    ]


def _replace(post: PostPercept, **kw) -> PostPercept:
    from dataclasses import replace

    return replace(post, **kw)


def _post_from_runs(frame, camera, table, scan, p, colour, member, r, first):
    """The post seeded by the longest run left (for the second post: runs beside the first,
    on the side its identification allows)."""
    order = np.argsort(-r.length, kind="stable")
    xs = scan.cols[r.col]
    for k in order[:4]:
        x = int(xs[k])
        if first is not None:
            l0, _, r0, _ = first.rect
            margin = max(2, (r0 - l0 + 1))
            if l0 - margin <= x <= r0 + margin:
                continue
            if first.side == "left" and x < l0 or first.side == "right" and x > r0:
                continue
        y = int((r.top[k] + r.bottom[k]) // 2)
        post = _build(frame, camera, table, scan, p, colour, member, x, y, r, first)
        if post is not None:
            return post
    return None


def _rectangle(frame, table, member, x, y, bad, core):
    """verticalScan / horizontalScan from (x, y), then the solid core."""
    h, w, _ = frame.shape
    top = vertical_scan(frame, table, member, x, y, -1, bad)
    bottom = vertical_scan(frame, table, member, x, y, +1, bad)
    mid = (top + bottom) // 2
    left = horizontal_scan(frame, table, member, x, mid, -1, bad)
    right = horizontal_scan(frame, table, member, x, mid, +1, bad)
    cls, c0 = classify_box(frame, table, top, bottom + 1, left, right + 1)
    good = member[cls]
    colfrac = good.mean(axis=0)
    keep = np.flatnonzero(colfrac >= core)
    if len(keep) == 0:
        return None
    left, right = c0 + int(keep[0]), c0 + int(keep[-1])
    x = (left + right) // 2
    top = vertical_scan(frame, table, member, x, y, -1, bad)
    bottom = vertical_scan(frame, table, member, x, y, +1, bad)
    cls, c0 = classify_box(frame, table, top, bottom + 1, left, right + 1)
    rowfrac = member[cls].mean(axis=1)
    keep = np.flatnonzero(rowfrac >= core)
    if len(keep) == 0:
        return None
    return left, top + int(keep[0]), right, top + int(keep[-1]), cls


def _build(frame, camera, table, scan, p, colour, member, x, y, r, first):
    h, w, _ = frame.shape
    rect = _rectangle(frame, table, member, x, y, p.post_bad_pixels, p.post_core_fraction)
    if rect is None:
        return None
    left, top, right, bottom, cls = rect
    width, height = right - left + 1, bottom - top + 1
    cut_top, cut_bottom = top <= 1, bottom >= h - 2
    horizon = float(camera.horizon_rows(np.array([(left + right) / 2.0]))[0])
    soft = float(_SOFT[cls].mean())
    # Filters: big enough, tall and thin, standing on the field and reaching above the horizon.
    if height < p.scaled(w, p.post_min_height) or width < 2:
        return None
    if height < 1.5 * width and not (cut_top or cut_bottom):
        return None
    if soft > p.post_max_soft:
        return None
    if not cut_bottom and bottom < horizon - 2:
        return None
    if not cut_top and top > horizon + 2:
        return None
    if first is not None and not (0.25 <= height / (first.rect[3] - first.rect[1] + 1) <= 4.0):
        return None
    side, id_cert = _identify(frame, table, scan, member, left, top, right, bottom, r, cut_top)
    small = height < 3 * p.scaled(w, p.post_min_height)
    if id_cert == Certainty.NONE and small and first is None:
        return None  # the seed throws small unidentified posts away
    pos, how = _distance(frame, camera, table, p, left, top, right, bottom, cut_top)
    if pos is None:
        return None
    cert = Certainty.SURE if not (cut_top or cut_bottom) else Certainty.LIKELY
    return PostPercept(
        colour, side, id_cert, cert, math.hypot(*pos), math.atan2(pos[1], pos[0]), pos,
        (left, top, right, bottom), how,
    )  # fmt: skip


def _identify(frame, table, scan, member, left, top, right, bottom, r, cut_top):
    """(side, certainty) of a post by the methods of section 2.4.2, most reliable first."""
    h, w, _ = frame.shape
    pw = right - left + 1
    # The crossbar: colour in a box beside the top of the post.
    if not cut_top:
        band = (top, min(h, top + max(3, pw)))
        reach = max(3 * pw, 6)
        lbox = _fraction(frame, table, member, band, (max(0, left - reach), left))
        rbox = _fraction(frame, table, member, band, (right + 1, min(w, right + 1 + reach)))
        if rbox >= 0.5 and lbox < 0.2:
            return "left", Certainty.SURE
        if lbox >= 0.5 and rbox < 0.2:
            return "right", Certainty.SURE
    # 1. A run on one side big enough to be another post?
    xs = scan.cols[r.col]
    tall = r.length >= 0.5 * (bottom - top + 1)
    on_left = bool(np.any(tall & (xs < left - pw)))
    on_right = bool(np.any(tall & (xs > right + pw)))
    if on_left != on_right:
        return ("left" if on_right else "right"), Certainty.LIKELY
    # 2. Can we scan out significantly farther on one side than the other (under the top)?
    row = min(h - 1, top + max(1, pw // 2))
    far_l = left - horizontal_scan(frame, table, member, left, row, -1, 3)
    far_r = horizontal_scan(frame, table, member, right, row, +1, 3) - right
    if max(far_l, far_r) >= 2 * pw and max(far_l, far_r) >= 3 * max(1, min(far_l, far_r)):
        return ("left" if far_r > far_l else "right"), Certainty.LIKELY
    # 3. A preponderance of colour on one side or the other?
    colour = member[scan.classes]
    cl = int(colour[:, scan.cols < left].sum())
    cr = int(colour[:, scan.cols > right].sum())
    if max(cl, cr) >= 2 * max(1, min(cl, cr)) and max(cl, cr) >= 10:
        return ("left" if cr > cl else "right"), Certainty.UNSURE
    return "unknown", Certainty.NONE


def _fraction(frame, table, member, rows, cols) -> float:
    if cols[1] <= cols[0] or rows[1] <= rows[0]:
        return 0.0
    cls, c0 = classify_box(frame, table, rows[0], rows[1], cols[0], cols[1])
    return float(member[cls].mean())


def _distance(frame, camera, table, p, left, top, right, bottom, cut_top):
    """Post centre in the robot ground frame, and which evidence gave it."""
    h, w, _ = frame.shape
    u = (left + right + 1) / 2.0
    radius = p.field.goal_post_diameter / 2.0
    foot_seen = bottom < h - 3
    if foot_seen:
        below = classify_points(
            frame,
            table,
            np.arange(bottom + 2, min(h, bottom + 6)),
            np.full(min(h, bottom + 6) - bottom - 2, int(u)),
        )
        foot_seen = len(below) > 0 and float(_GROUND[below].mean()) >= 0.5
    if foot_seen:
        at = point_on_plane(camera, u, bottom + 1.0, 0.0)
        how = "foot"
    elif not cut_top:
        at = point_on_plane(camera, u, float(top), GOAL_HEIGHT)
        how = "top"
    else:
        f = camera.intrinsics.fx
        rng = p.field.goal_post_diameter * f / (right - left + 1)
        d = camera.rays(np.array([u]), np.array([(top + bottom) / 2.0]))[0]
        d = d / np.linalg.norm(d)
        at = (float(camera.position[0] + rng * d[0]), float(camera.position[1] + rng * d[1]))
        how = "width"
    if at is None:
        return None, how
    dist = math.hypot(*at)
    if how != "width" and dist > 1e-6:  # the ray met the post's near face: step to its centre
        at = (at[0] * (dist + radius) / dist, at[1] * (dist + radius) / dist)
    return at, how
