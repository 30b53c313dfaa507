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
from agent.vision.colors import SOFT, Color, lut, member, scan_classes
from agent.vision.geometry import point_on_plane
from agent.vision.objects import GOAL_HEIGHT
from agent.vision.params import VisionParams
from agent.vision.scan import Scan, classify_box, classify_points, label, nonzero, runs
from agent.vision.table import ColorTable

GOAL_CLASS = {"yellow": Color.YELLOW, "blue": Color.BLUE, "white": Color.WHITE}
_SOFT = lut(set(SOFT))
_MEMBER = {name: lut(scan_classes(c)) for name, c in GOAL_CLASS.items()}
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
    axis: tuple[float, float] | None = None  # centre column = a * row + b, when fitted


def _last_good(frame, table, member, rows, cols, bad_limit: int) -> int:
    """Index of the last ``member`` pixel of the path (rows, cols) before ``bad_limit`` pixels
    of the wrong colour were seen (-1 if none). The path is classified piece by piece, and
    only as far as the scan goes (a piece holds most posts: each costs a few calls)."""
    last, bad_before, start, size = -1, 0, 0, 128
    while start < len(rows):
        stop = min(len(rows), start + size)
        good = member[classify_points(frame, table, rows[start:stop], cols[start:stop])]
        bad = np.cumsum(~good) + bad_before
        k = int(np.searchsorted(bad, bad_limit))  # first index where the limit is reached
        idx = np.flatnonzero(good[:k])
        if len(idx):
            last = start + int(idx[-1])
        if k < len(good):
            break
        bad_before, start, size = int(bad[-1]), stop, 2 * size
    return last


def vertical_scan(frame, table, member, x: int, y: int, step: int, bad_limit: int) -> int:
    """Row of the last ``member`` pixel scanning from (x, y) up (step -1) or down (+1) until
    ``bad_limit`` pixels of the wrong colour were counted."""
    h = frame.shape[0]
    rows = np.arange(y, -1, -1) if step < 0 else np.arange(y, h)
    k = _last_good(frame, table, member, rows, np.full(len(rows), x), bad_limit)
    return int(rows[max(k, 0)])


def horizontal_scan(frame, table, member, x: int, y: int, step: int, bad_limit: int) -> int:
    """Column of the last ``member`` pixel scanning from (x, y) left (-1) or right (+1)."""
    w = frame.shape[1]
    cols = np.arange(x, -1, -1) if step < 0 else np.arange(x, w)
    k = _last_good(frame, table, member, np.full(len(cols), y), cols, bad_limit)
    return int(cols[max(k, 0)])


def find_posts(frame, camera: Camera, table: ColorTable, scan: Scan, p: VisionParams):
    out: list[PostPercept] = []
    for colour in dict.fromkeys(p.goals.values()):
        out += _posts_of(frame, camera, table, scan, p, colour)
    return tuple(out)


def _posts_of(frame, camera, table, scan, p, colour):
    mask = member(scan.classes, _MEMBER[colour])
    if colour == "white":  # white posts stand above the field; white below it is lines
        rows = np.arange(scan.height)[:, None]
        mask &= rows < scan.field_edge[None, :]
    if not mask.any():
        return []
    r = runs(mask, min_length=max(3, int(p.post_min_height) // 2))
    if len(r) == 0:
        return []
    blobs, _ = label(mask)
    ctx = _Colour(colour, _MEMBER[colour], mask, blobs, r)
    first = _post_from_runs(frame, camera, table, scan, p, ctx, None)
    if first is None:
        return []
    second = _post_from_runs(frame, camera, table, scan, p, ctx, first)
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


@dataclass(frozen=True, eq=False)
class _Colour:
    """One goal colour's scanline evidence: its mask, 8-connected blobs of it and its runs."""

    name: str
    member: np.ndarray
    mask: np.ndarray
    blobs: np.ndarray
    runs: object


def _post_from_runs(frame, camera, table, scan, p, ctx: _Colour, first):
    """The post seeded by the longest run left (for the second post: runs beside the first,
    on the side its identification allows)."""
    r = ctx.runs
    xs = scan.cols[r.col]
    allowed = np.ones(len(r), dtype=bool)
    if first is not None:
        l0, _, r0, _ = first.rect
        margin = max(2, (r0 - l0 + 1))
        allowed &= (xs < l0 - margin) | (xs > r0 + margin)
        if first.side == "left":
            allowed &= xs > r0
        elif first.side == "right":
            allowed &= xs < l0
    idx = np.flatnonzero(allowed)
    order = idx[np.argsort(-r.length[idx], kind="stable")]
    for k in order[:4]:
        x = int(xs[k])
        y = int((r.top[k] + r.bottom[k]) // 2)
        blob = int(ctx.blobs[y, r.col[k]])
        post = _build(frame, camera, table, scan, p, ctx, x, y, blob, first)
        if post is not None and (first is None or not _same_post(first, post)):
            return post
    return None


def _same_post(a: PostPercept, b: PostPercept) -> bool:
    """Whether b's rectangle is another core of (leaning) post a rather than the goal's other
    post: a's axis, carried to b's middle row, runs through b."""
    wa, wb = a.rect[2] - a.rect[0] + 1, b.rect[2] - b.rect[0] + 1
    mid_b = (b.rect[1] + b.rect[3]) / 2.0
    if a.axis is not None:
        ca = a.axis[0] * mid_b + a.axis[1]
    else:
        ca = (a.rect[0] + a.rect[2]) / 2.0
    cb = (b.rect[0] + b.rect[2]) / 2.0
    return abs(ca - cb) < 1.5 * max(wa, wb)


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


def _build(frame, camera, table, scan, p, ctx: _Colour, x, y, blob, first):
    h, w, _ = frame.shape
    member = ctx.member
    rect = _rectangle(frame, table, member, x, y, p.post_bad_pixels, p.post_core_fraction)
    if rect is None:
        return None
    left, top, right, bottom, cls = rect
    width, height = right - left + 1, bottom - top + 1
    cut_top, cut_bottom = top <= 3, bottom >= h - 2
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
    side, id_cert, axis = _identify(scan, ctx, blob, (left, top, right, bottom), cut_top)
    small = height < 3 * p.scaled(w, p.post_min_height)
    if id_cert == Certainty.NONE and small and first is None:
        return None  # the seed throws small unidentified posts away
    pos, how = _distance(frame, camera, table, p, left, top, right, bottom, cut_top)
    if pos is None:
        return None
    cert = Certainty.SURE if not (cut_top or cut_bottom) else Certainty.LIKELY
    return PostPercept(
        ctx.name, side, id_cert, cert, math.hypot(*pos), math.atan2(pos[1], pos[0]), pos,
        (left, top, right, bottom), how, axis,
    )  # fmt: skip


def _identify(scan: Scan, ctx: _Colour, blob: int, rect, cut_top: bool):
    """(side, certainty) of a post by the methods of section 2.4.2, most reliable first.

    The post's blob of colour on the scanlines shows the crossbar: the blob reaching out from
    the top of the post to one side only. The post's own edges are fitted down its lower part,
    since a post that stands upright in the world leans in a pitched and turned camera's image.
    """
    left, top, right, bottom = rect
    pw = right - left + 1
    step = int(scan.cols[1] - scan.cols[0]) if len(scan.cols) > 1 else 1
    comp = ctx.blobs == blob if blob > 0 else ctx.mask
    axis = post_axis(comp, scan.cols, rect, pw, step)
    ext = None if axis is None else _reach_beyond_post(comp, scan.cols, rect, axis)
    centre = None
    if axis is not None:
        centre = (float(axis[0][0] + axis[1][0]) / 2.0, float(axis[0][1] + axis[1][1]) / 2.0)
    span = (left - pw, right + pw)
    _, cols = nonzero(comp)
    if len(cols):
        span = (int(scan.cols[cols].min()) - pw, int(scan.cols[cols].max()) + pw)
    if ext is not None and not cut_top:
        ext_l, ext_r, edge_l, edge_r = ext
        # A crossbar running out of the image counts however much of it shows.
        need_l = 2 * step if edge_l else max(3 * pw, 3 * step)
        need_r = 2 * step if edge_r else max(3 * pw, 3 * step)
        if ext_r >= need_r and ext_l <= 1.5 * step:
            return "left", Certainty.SURE, centre
        if ext_l >= need_l and ext_r <= 1.5 * step:
            return "right", Certainty.SURE, centre
    # 1. A run on one side big enough to be another post?
    r = ctx.runs
    xr = scan.cols[r.col]
    tall = r.length >= 0.5 * (bottom - top + 1)
    on_left = bool(np.any(tall & (xr < span[0])))
    on_right = bool(np.any(tall & (xr > span[1])))
    if on_left != on_right:
        return ("left" if on_right else "right"), Certainty.LIKELY, centre
    # 2. Can we scan out significantly farther on one side than the other (at the top)?
    if ext is not None and not cut_top:
        ext_l, ext_r = ext[:2]
        if max(ext_l, ext_r) >= 2 * max(pw, step) and max(ext_l, ext_r) >= 3 * max(
            step, min(ext_l, ext_r)
        ):
            return ("left" if ext_r > ext_l else "right"), Certainty.LIKELY, centre
    # 3. A preponderance of colour on one side or the other?
    # Enough colour to be part of the goal: a quarter of what the post itself shows.
    cl = int(ctx.mask[:, scan.cols < span[0]].sum())
    cr = int(ctx.mask[:, scan.cols > span[1]].sum())
    own = (bottom - top + 1) * max(1, pw // step)
    if max(cl, cr) >= 3 * max(1, min(cl, cr)) and max(cl, cr) >= max(20, own // 4):
        return ("left" if cr > cl else "right"), Certainty.UNSURE, centre
    return "unknown", Certainty.NONE, centre


def _segments_at(comp: np.ndarray, rows, cols: np.ndarray, lo, hi):
    """For each of ``rows`` of ``comp`` (scanline classes) and its span [lo, hi] of pixel
    columns: the (left, right) pixel columns of the run of True that overlaps the span most
    (the leftmost of equals; a gap of up to 4 px counts as touching). Returns (found, left,
    right) arrays, one entry per row."""
    rows = np.asarray(rows)
    lo, hi = np.asarray(lo, dtype=float), np.asarray(hi, dtype=float)
    m = np.zeros((len(rows), comp.shape[1] + 2), dtype=np.int8)
    m[:, 1:-1] = comp[rows]
    d = np.diff(m, axis=1)
    k, s0 = nonzero(d == 1)
    _, e0 = nonzero(d == -1)
    a, b = cols[s0], cols[e0 - 1]
    overlap = np.minimum(b, hi[k]) - np.maximum(a, lo[k])
    ok = overlap >= -4
    k, a, b, overlap = k[ok], a[ok], b[ok], overlap[ok]
    best = np.lexsort((a, -overlap, k))  # by row, then most overlap, then leftmost
    first = best[np.r_[True, k[best][1:] != k[best][:-1]]] if len(best) else best
    found = np.zeros(len(rows), dtype=bool)
    left, right = np.zeros(len(rows), dtype=int), np.zeros(len(rows), dtype=int)
    found[k[first]], left[k[first]], right[k[first]] = True, a[first], b[first]
    return found, left, right


def _line_fit(x: np.ndarray, y: np.ndarray) -> tuple[float, float]:
    """(slope, intercept) of the least-squares line y = slope * x + intercept; level at the
    mean when every x is the same (a post a few rows tall in a small frame)."""
    mx, my = float(x.mean()), float(y.mean())
    dx = x - mx
    sxx = float(dx @ dx)
    slope = float(dx @ (y - my)) / sxx if sxx > 0 else 0.0
    return slope, my - slope * mx


def scan_width(scan: Scan) -> int:
    return int(scan.cols[-1]) + int(scan.cols[0]) + 1


def post_axis(comp: np.ndarray, cols: np.ndarray, rect, pw: int, step: int):
    """Fits of the post's left and right edge columns against the row, from rows of the lower
    part of the post ((slope, intercept) of column against row), or None."""
    left, top, right, bottom = rect
    height = bottom - top + 1
    fit_rows = np.linspace(top + 0.45 * height, bottom - 1, 8).astype(int)
    centre = (left + right) / 2.0
    n = len(fit_rows)
    found, segl, segr = _segments_at(comp, fit_rows, cols, [centre - pw] * n, [centre + pw] * n)
    keep = found & (segr - segl <= 3 * pw + 2 * step)
    if keep.sum() < 3:
        return None
    r = fit_rows[keep].astype(float)
    return _line_fit(r, segl[keep].astype(float)), _line_fit(r, segr[keep].astype(float))


def _reach_beyond_post(comp: np.ndarray, cols: np.ndarray, rect, axis):
    """How far the post's blob reaches left and right of the post's own edges near its top,
    and whether that reach runs out of the image on each side."""
    left, top, right, bottom = rect
    pw = right - left + 1
    a_l, a_r = axis
    ext_l = ext_r = 0.0
    edge_l = edge_r = False
    last = min(bottom, top + max(4, 2 * pw))
    rows = np.unique(np.linspace(top, last, min(12, last - top + 1)).astype(int))
    lo, hi = a_l[0] * rows + a_l[1], a_r[0] * rows + a_r[1]
    found, segl, segr = _segments_at(comp, rows, cols, lo, hi)
    for k in np.flatnonzero(found).tolist():
        if lo[k] - segl[k] > ext_l:
            ext_l, edge_l = float(lo[k] - segl[k]), bool(segl[k] <= cols[0])
        if segr[k] - hi[k] > ext_r:
            ext_r, edge_r = float(segr[k] - hi[k]), bool(segr[k] >= cols[-1])
    return ext_l, ext_r, edge_l, edge_r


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
