"""The numeric core every position and condition is computed with.

Standard library only, and free of imports from this project: the exporter copies this
module's source verbatim into the generated robot module, so the library and the robots run
the very same arithmetic and agree to the last bit. Keep it that way: plain functions over
floats and tuples, no classes, no module state.
"""

import math

_EPS = 1e-12


def wrap_angle(a):
    """The same angle in [-pi, pi): the one angle wrap of the project."""
    return (a + math.pi) % (2.0 * math.pi) - math.pi


def on_ball(index, chase_time):
    """Whether slot ``index`` of a formation plays the ball (its target is the ball): the
    first slot of a chase_time formation, and no other."""
    return chase_time and index == 0


def clip(v, lo, hi):
    """v limited to [lo, hi]."""
    if v < lo:
        return lo
    if v > hi:
        return hi
    return v


def ball_offset(bx, by, dx, dy, x_min, y_min, x_max, y_max):
    """The 2008 editor's primitive: clip(ball + offset, min, max), per axis."""
    return (clip(bx + dx, x_min, x_max), clip(by + dy, y_min, y_max))


def in_rect(x, y, x_min, y_min, x_max, y_max, margin):
    """True when (x, y) lies in the rectangle grown by margin (negative shrinks)."""
    return x_min - margin <= x <= x_max + margin and y_min - margin <= y <= y_max + margin


def push_out_of_rect(x, y, x_min, y_min, x_max, y_max, margin):
    """(x, y) moved to the nearest point outside the rectangle grown by margin, through its
    +x, +y or -y side; points already outside stay. The -x side is never used: for the own
    goal box it is the goal line, and beyond it is off the field. Ties between sides go to
    the side toward +x (away from the own goal line), then +y, then -y."""
    gx0, gy0, gx1, gy1 = x_min - margin, y_min - margin, x_max + margin, y_max + margin
    if not (gx0 < x < gx1 and gy0 < y < gy1):
        return (x, y)
    moves = (
        (gx1 - x, (gx1, y)),
        (gy1 - y, (x, gy1)),
        (y - gy0, (x, gy0)),
    )
    best = moves[0]
    for m in moves[1:]:
        if m[0] < best[0]:
            best = m
    return best[1]


def heading_to(fx, fy, tx, ty, fallback):
    """Heading from (fx, fy) toward (tx, ty); fallback when the two points coincide."""
    dx, dy = tx - fx, ty - fy
    if abs(dx) < 1e-9 and abs(dy) < 1e-9:
        return fallback
    return math.atan2(dy, dx)


def mirror_y(x, y):
    return (x, -y)


def nearest_on_segment(px, py, ax, ay, bx, by):
    """(t, distance squared) of the point of segment a-b nearest to p, t in [0, 1]."""
    ex, ey = bx - ax, by - ay
    ll = ex * ex + ey * ey
    if ll <= _EPS:
        t = 0.0
    else:
        t = clip(((px - ax) * ex + (py - ay) * ey) / ll, 0.0, 1.0)
    qx, qy = ax + t * ex, ay + t * ey
    return (t, (px - qx) ** 2 + (py - qy) ** 2)


def interpolate(px, py, balls, targets, triangles, edges):
    """Linear interpolation of sample targets over a triangulation of their ball positions.

    balls[i] is a sample's ball position and targets[i] the position drawn for it; triangles
    are index triples of a Delaunay triangulation of balls, edges the index pairs of the
    boundary of their hull (for samples on one line: the segments of that line). Inside a
    triangle the result is the barycentric blend of its corners; outside the hull it is the
    value at the nearest point of the hull boundary; with a single sample it is that sample.
    """
    for i, j, k in triangles:
        ax, ay = balls[i]
        bx, by = balls[j]
        cx, cy = balls[k]
        det = (by - cy) * (ax - cx) + (cx - bx) * (ay - cy)
        if abs(det) <= _EPS:
            continue
        w1 = ((by - cy) * (px - cx) + (cx - bx) * (py - cy)) / det
        w2 = ((cy - ay) * (px - cx) + (ax - cx) * (py - cy)) / det
        w3 = 1.0 - w1 - w2
        if w1 >= -1e-12 and w2 >= -1e-12 and w3 >= -1e-12:
            tx = w1 * targets[i][0] + w2 * targets[j][0] + w3 * targets[k][0]
            ty = w1 * targets[i][1] + w2 * targets[j][1] + w3 * targets[k][1]
            return (tx, ty)
    if not edges:
        return (targets[0][0], targets[0][1])
    best_t, best_d, best_e = 0.0, math.inf, edges[0]
    for e in edges:
        a, b = balls[e[0]], balls[e[1]]
        t, d = nearest_on_segment(px, py, a[0], a[1], b[0], b[1])
        if d < best_d - 1e-15:
            best_t, best_d, best_e = t, d, e
    ta, tb = targets[best_e[0]], targets[best_e[1]]
    return (ta[0] + best_t * (tb[0] - ta[0]), ta[1] + best_t * (tb[1] - ta[1]))


def path_point(waypoints, closed, speed, time):
    """Where a robot walking the waypoints at speed is after time seconds: a closed path
    loops, an open one is walked there and back."""
    n = len(waypoints)
    if n == 1 or speed <= 0.0:
        return (waypoints[0][0], waypoints[0][1])
    legs = [(waypoints[i], waypoints[i + 1]) for i in range(n - 1)]
    if closed:
        legs.append((waypoints[-1], waypoints[0]))
    lengths = [math.hypot(b[0] - a[0], b[1] - a[1]) for a, b in legs]
    total = sum(lengths)
    if total <= _EPS:
        return (waypoints[0][0], waypoints[0][1])
    s = (max(time, 0.0) * speed) % (total if closed else 2.0 * total)
    if s > total:
        s = 2.0 * total - s
    for i in range(len(legs)):
        a, b = legs[i]
        length = lengths[i]
        if s <= length:
            t = 0.0 if length <= _EPS else s / length
            return (a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]))
        s -= length
    last = legs[-1][1]
    return (last[0], last[1])
