"""Field lines (section 2.6.2 - 2.6.6): line points between an uphill and a downhill Y edge
on vertical and horizontal scanlines, lines made from them greedily with a regression
(``VisualLine``), segments joined, unused points fitted, and, for the goalie, lines extended.

The regression is total least squares (the principal axis of the points), so lines that are
upright in the image fit as well as flat ones.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from agent.vision.camera import Camera
from agent.vision.colors import Color, lut, scan_classes
from agent.vision.params import VisionParams
from agent.vision.scan import Scan, classify_points, nonzero
from agent.vision.table import ColorTable

_GREEN = lut(scan_classes(Color.GREEN))
_WHITE = lut(scan_classes(Color.WHITE))
_MAX_WIDTH_M = 0.3  # ground length of a line crossing a scanline, at most (oblique lines)


@dataclass(frozen=True, eq=False)
class VisualLine:
    """A field line as it appears on the screen: its points and their regression."""

    xs: np.ndarray
    ys: np.ndarray
    centre: tuple[float, float]
    direction: tuple[float, float]  # unit, pixels
    t0: float  # extent of the points along ``direction`` from ``centre``
    t1: float
    ground: tuple[tuple[float, float], tuple[float, float]] | None  # endpoints, robot ground frame
    candidates: tuple[str, ...] = ()  # ConcreteLine names it may be (from its corners)

    @property
    def ends(self) -> tuple[tuple[float, float], tuple[float, float]]:
        (cx, cy), (dx, dy) = self.centre, self.direction
        return (cx + self.t0 * dx, cy + self.t0 * dy), (cx + self.t1 * dx, cy + self.t1 * dy)

    @property
    def length(self) -> float:
        return self.t1 - self.t0

    def distance(self, x, y):
        """Perpendicular pixel distance of points from the line."""
        (cx, cy), (dx, dy) = self.centre, self.direction
        return np.abs((np.asarray(x) - cx) * dy - (np.asarray(y) - cy) * dx)

    def along(self, x, y):
        (cx, cy), (dx, dy) = self.centre, self.direction
        return (np.asarray(x) - cx) * dx + (np.asarray(y) - cy) * dy


def make_line(xs, ys, camera: Camera | None = None) -> VisualLine:
    xs = np.asarray(xs, dtype=np.float64)
    ys = np.asarray(ys, dtype=np.float64)
    cx, cy = float(xs.mean()), float(ys.mean())
    x, y = xs - cx, ys - cy
    dx, dy = _principal_axis(float(x @ x), float(x @ y), float(y @ y))
    if dx < 0 or (abs(dx) < 1e-12 and dy < 0):
        dx, dy = -dx, -dy
    t = x * dx + y * dy
    t0, t1 = float(t.min()), float(t.max())
    ground = None
    if camera is not None:
        u = np.array([cx + t0 * dx, cx + t1 * dx])
        v = np.array([cy + t0 * dy, cy + t1 * dy])
        gx, gy = camera.ground_point(u, v)
        if np.all(np.isfinite(gx)):
            ground = ((float(gx[0]), float(gy[0])), (float(gx[1]), float(gy[1])))
    return VisualLine(xs, ys, (cx, cy), (float(dx), float(dy)), t0, t1, ground)


def _principal_axis(sxx: float, sxy: float, syy: float) -> tuple[float, float]:
    """Unit direction of largest spread of points with second central moments sxx, sxy, syy
    (any common scale): the 2x2 covariance's leading eigenvector in closed form; along x
    for a single point."""
    theta = 0.5 * math.atan2(2.0 * sxy, sxx - syy)
    return math.cos(theta), math.sin(theta)


# -- line points ---------------------------------------------------------------------------


def pairs(dd: np.ndarray, limit: np.ndarray, threshold: int, max_len: int):
    """Line crossings on many scanlines at once. ``dd[i, k]`` is the luma step from position k
    to k+1 of scanline i, in scan order; positions from ``limit[i]`` on are not looked at.

    Returns (scanline, s, e): the first white position after an uphill edge and the last one
    before the downhill edge that follows. Of a few downhill edges close together the last is
    taken, so a soft edge of two or three pixels does not shorten the line (section 2.6.2);
    of several uphill edges before one downhill edge, the first.
    """
    n, length = dd.shape
    up, down = dd > threshold, dd < -threshold
    if (limit - 1 < length).any():  # some scanlines end early (at the field's edge)
        valid = np.arange(length)[None, :] < (limit[:, None] - 1)
        up &= valid
        down &= valid
    ui, uk = nonzero(up)
    di, dk = nonzero(down)
    if len(ui) == 0 or len(di) == 0:
        empty = np.zeros(0, dtype=np.int64)
        return empty, empty, empty
    span = length + 8
    up_key = ui * span + uk + 1  # first white position
    down_key = di * span + dk  # last white position
    # Runs of downhill edges at most two apart on one scanline; each run ends at its last.
    new_run = np.r_[True, (np.diff(down_key) > 2)]
    run_id = np.cumsum(new_run) - 1
    run_last = down_key[np.r_[np.flatnonzero(new_run)[1:] - 1, len(down_key) - 1]]
    nxt = np.searchsorted(down_key, up_key, side="left")
    ok = nxt < len(down_key)
    up_key, nxt = up_key[ok], nxt[ok]
    same_line = (down_key[nxt] // span) == (up_key // span)
    up_key, nxt = up_key[same_line], nxt[same_line]
    if len(up_key) == 0:
        empty = np.zeros(0, dtype=np.int64)
        return empty, empty, empty
    runs = run_id[nxt]
    first = np.r_[True, runs[1:] != runs[:-1]]  # ups are sorted: keep the first per run
    up_key, runs = up_key[first], runs[first]
    end = run_last[runs]
    keep = (end - up_key) <= max_len
    line = up_key[keep] // span
    return line, up_key[keep] - line * span, end[keep] - line * span


def _spans(start: np.ndarray, n: np.ndarray) -> np.ndarray:
    """Positions start[i] .. start[i] + n[i] - 1 of every span i, one after another."""
    first = np.cumsum(n) - n
    return np.arange(int(n.sum())) - np.repeat(first - start, n)


def _checked(classes: np.ndarray, line, s, e) -> np.ndarray:
    """Mask of crossings (scanline, s, e) that are mostly white inside with green beyond both
    ends; ``classes[i, k]``: class at position k of scanline i in scan order."""
    length = classes.shape[1]
    ok = (s - 3 >= 0) & (e + 3 < length)
    line, s, e = line[ok], s[ok], e[ok]
    if len(line) == 0:
        return np.zeros(len(ok), dtype=bool)
    n = e - s + 1  # white counted over each crossing's own pixels only
    first = np.cumsum(n) - n
    white = _WHITE[classes[np.repeat(line, n), _spans(s, n)]].astype(np.int32)
    frac = np.add.reduceat(white, first) / n
    before = _GREEN[classes[line, s - 2]] | _GREEN[classes[line, s - 3]]
    after = _GREEN[classes[line, e + 2]] | _GREEN[classes[line, e + 3]]
    good = np.zeros(len(ok), dtype=bool)
    good[np.flatnonzero(ok)] = (frac >= 0.6) & before & after
    return good


def _vertical_points(scan: Scan, p: VisionParams, max_len: int):
    step = max(1, p.line_column_step // p.column_step)
    luma = scan.luma[::-1, ::step].T  # scanline i = column, position k = row h-1-k
    classes = scan.classes[::-1, ::step].T
    cols = scan.cols[::step]
    h = luma.shape[1]
    limit = h - scan.field_edge[::step]
    line, s, e = pairs(luma[:, 1:] - luma[:, :-1], limit, p.edge_threshold, max_len)
    good = _checked(classes, line, s, e)
    line, s, e = line[good], s[good], e[good]
    return cols[line] + 0.5, (h - 1) - (s + e) / 2.0 + 0.5


def _horizontal_points(frame, table, scan: Scan, p: VisionParams, max_len: int):
    h, w, _ = frame.shape
    top = int(max(scan.field_edge.min(), 0))
    rows = np.arange(h - 1 - p.line_row_step // 2, top, -p.line_row_step)
    if len(rows) == 0:
        return np.zeros(0), np.zeros(0)
    luma = frame[rows, :, 0].astype(np.int16)
    line, s, e = pairs(luma[:, 1:] - luma[:, :-1], np.full(len(rows), w), p.edge_threshold, max_len)
    if len(line) == 0:
        return np.zeros(0), np.zeros(0)
    # Only the pixels the checks look at are classified: each crossing and 3 px beyond it.
    lo, hi = np.maximum(s - 3, 0), np.minimum(e + 3, w - 1)
    n = hi - lo + 1
    at, col = np.repeat(line, n), _spans(lo, n)
    classes = np.zeros((len(rows), w), dtype=np.uint8)
    classes[at, col] = classify_points(frame, table, rows[at], col)
    good = _checked(classes, line, s, e)
    line, s, e = line[good], s[good], e[good]
    return (s + e) / 2.0 + 0.5, rows[line] + 0.5


def line_points(frame, camera: Camera, table: ColorTable, scan: Scan, p: VisionParams):
    """(xs, ys) of points in the middle of white tape on green, both scan directions."""
    max_len = int(p.scaled(frame.shape[1], 60))
    vx, vy = _vertical_points(scan, p, max_len)
    hx, hy = _horizontal_points(frame, table, scan, p, max_len)
    xs = np.r_[vx, hx].astype(np.float64)
    ys = np.r_[vy, hy].astype(np.float64)
    if len(xs) == 0:
        return xs, ys
    order = np.lexsort((ys, xs))  # by x, then y (section 2.6.3)
    return xs[order], ys[order]


# -- lines ---------------------------------------------------------------------------------


class _Fit:
    """Running sums for a total-least-squares line through points."""

    def __init__(self, x: float, y: float):
        self.n, self.sx, self.sy = 1, x, y
        self.sxx, self.syy, self.sxy = x * x, y * y, x * y
        self._line: tuple[float, float, float, float] | None = None  # centre and direction

    def add(self, x: float, y: float) -> None:
        self._line = None
        self.n += 1
        self.sx += x
        self.sy += y
        self.sxx += x * x
        self.syy += y * y
        self.sxy += x * y

    def distance(self, x: float, y: float) -> float:
        if self._line is None:
            n = self.n
            mx, my = self.sx / n, self.sy / n
            a = self.sxx / n - mx * mx
            b = self.sxy / n - mx * my
            c = self.syy / n - my * my
            self._line = (mx, my, *_principal_axis(a, b, c))
        mx, my, dx, dy = self._line
        return abs((x - mx) * dy - (y - my) * dx)


def create_lines(xs, ys, p: VisionParams, width: int):
    """Greedy line building (section 2.6.3). Returns (lists of point indices, unused mask)."""
    n = len(xs)
    used = [False] * n
    gap = p.scaled(width, 3 * max(p.line_column_step, p.line_row_step))
    tol = p.scaled(width, p.line_fit_px)
    groups = []
    xs, ys = np.asarray(xs, dtype=float).tolist(), np.asarray(ys, dtype=float).tolist()  # floats
    for i in range(n):
        if used[i]:
            continue
        members = [i]
        fit = _Fit(xs[i], ys[i])
        last = i
        for j in range(i + 1, n):
            if used[j]:
                continue
            if xs[j] - xs[last] > gap:
                break
            if math.hypot(xs[j] - xs[last], ys[j] - ys[last]) > gap:
                continue
            if fit.n >= 2 and fit.distance(xs[j], ys[j]) > tol:
                continue
            members.append(j)
            fit.add(xs[j], ys[j])
            last = j
        if len(members) >= p.line_min_points:
            for j in members:
                used[j] = True
            groups.append(members)
    return groups, ~np.array(used, dtype=bool)


def join_lines(lines: list[VisualLine], p: VisionParams, width: int, camera) -> list[VisualLine]:
    """Merge segments that lie on one line (section 2.6.4)."""
    tol = 2 * p.scaled(width, p.line_fit_px)
    merged = True
    while merged:
        merged = False
        for a in range(len(lines)):
            for b in range(a + 1, len(lines)):
                la, lb = lines[a], lines[b]
                cos = abs(la.direction[0] * lb.direction[0] + la.direction[1] * lb.direction[1])
                if cos < math.cos(math.radians(6)):
                    continue
                ea, eb = np.array(la.ends), np.array(lb.ends)
                if la.distance(eb[:, 0], eb[:, 1]).max() > tol:
                    continue
                if lb.distance(ea[:, 0], ea[:, 1]).max() > tol:
                    continue
                new = make_line(np.r_[la.xs, lb.xs], np.r_[la.ys, lb.ys], camera)
                lines = [ln for k, ln in enumerate(lines) if k not in (a, b)] + [new]
                merged = True
                break
            if merged:
                break
    return lines


def fit_unused(lines, xs, ys, unused, p: VisionParams, width: int, camera):
    """Add points no line took to the line they lie on, if any (section 2.6.5)."""
    tol = p.scaled(width, p.line_fit_px)
    gap = p.scaled(width, 3 * max(p.line_column_step, p.line_row_step))
    idx = np.flatnonzero(unused)
    for k, line in enumerate(lines):
        if len(idx) == 0:
            break
        d = line.distance(xs[idx], ys[idx])
        t = line.along(xs[idx], ys[idx])
        take = (d <= tol) & (t >= line.t0 - gap) & (t <= line.t1 + gap)
        if take.any():
            lines[k] = make_line(
                np.r_[line.xs, xs[idx[take]]], np.r_[line.ys, ys[idx[take]]], camera
            )
            idx = idx[~take]
    return lines


def extend_lines(frame, table, lines, p: VisionParams, camera):
    """For the goalie: trace somewhat upright lines beyond their ends while the line's pixel
    is white with green on one side, adding those points (section 2.6.6)."""
    out = []
    for line in lines:
        if abs(line.direction[1]) < 0.7:
            out.append(line)
            continue
        ends = [_trace(frame, table, line, sign, p) for sign in (-1, 1)]
        new_x = np.concatenate([x for x, _ in ends])
        new_y = np.concatenate([y for _, y in ends])
        out.append(
            make_line(np.r_[line.xs, new_x], np.r_[line.ys, new_y], camera) if len(new_x) else line
        )
    return out


def _trace(frame, table, line: VisualLine, sign: int, p: VisionParams):
    """Points beyond one end of ``line`` (sign -1: before t0, +1: after t1), every 4 px, for
    as long as the line's pixel is white with green on one side and all are in the frame."""
    h, w, _ = frame.shape
    step, side = p.scaled(w, 4), p.scaled(w, 5)
    (cx, cy), (dx, dy) = line.centre, line.direction
    t = (line.t0 if sign < 0 else line.t1) + sign * step * np.arange(
        1, int(p.scaled(w, 120) / step) + 1
    )
    x, y = cx + t * dx, cy + t * dy
    cols = np.stack([x, x - side * dy, x + side * dy]).astype(int)  # the line's pixel, its sides
    rows = np.stack([y, y + side * dx, y - side * dx]).astype(int)
    inside = ((cols >= 0) & (cols < w) & (rows >= 0) & (rows < h)).all(axis=0)
    n = int(np.argmin(inside)) if not inside.all() else len(t)
    c = classify_points(frame, table, rows[:, :n], cols[:, :n])
    ok = _WHITE[c[0]] & (_GREEN[c[1]] | _GREEN[c[2]])
    n = int(np.argmin(ok)) if not ok.all() else n
    return x[:n], y[:n]


def find_lines(frame, camera: Camera, table: ColorTable, scan: Scan, p: VisionParams):
    """(VisualLines, line points xs, ys) of one frame."""
    w = frame.shape[1]
    xs, ys = line_points(frame, camera, table, scan, p)
    if len(xs) < p.line_min_points:
        return [], xs, ys
    groups, unused = create_lines(xs, ys, p, w)
    lines = [make_line(xs[g], ys[g], camera) for g in groups]
    lines = join_lines(lines, p, w, camera)
    lines = fit_unused(lines, xs, ys, unused, p, w, camera)
    if p.goalie:
        lines = extend_lines(frame, table, lines, p, camera)
    return lines, xs, ys
