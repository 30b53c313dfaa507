"""The numeric core every position and condition is computed with.

Standard library only, and free of imports from this project: the exporter copies this
module's source verbatim into the generated robot module, so the library and the robots run
the very same arithmetic and the very same choice of strategy, formation and sub-role, and
agree to the last bit. Keep it that way: plain functions over floats, tuples and dicts, no
classes, no module state.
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


# The question asked of a playbook. The same source answers it in the library
# (playbook.evaluate, over tables built once per Playbook) and on the robots (the exported
# module, over tables written as literals). The tables:
#   strategies: strategy name -> chooser(*question) -> formation name
#   formations: formation name -> (slots(field_players) -> ((role, sub_role or None), ...),
#               first slot chases (chase_time), goalie (role, sub_role or None) or None)
#   roles:      role name -> chooser(*question) -> sub-role name
#   sub_roles:  sub-role name -> (position(bx, by, game_time) -> (x, y),
#               heading(x, y, bx, by, angle, half_length) -> rad, angle, avoid_own_goal_box)
# ``question`` is the tuple of arguments every chooser is called with.


def check_situation(
    ball_x, ball_y, game_state, field_players, since_kickoff, ball_lost_for, game_time, states
):
    """ValueError for a situation no playbook can answer; ``states`` are the game states."""
    isfinite = math.isfinite
    if not (isfinite(ball_x) and isfinite(ball_y) and isfinite(game_time)):
        # The slow path names the first bad one; every situation asked is checked.
        for name, value in (("ball_x", ball_x), ("ball_y", ball_y), ("game_time", game_time)):
            if not isfinite(value):
                raise ValueError(f"{name} must be a finite number of metres or seconds")
    if game_state not in states:
        raise ValueError(f"game_state must be one of {', '.join(states)}")
    if field_players < 0:
        raise ValueError("field_players must be >= 0")
    if math.isnan(since_kickoff) or since_kickoff < 0:
        raise ValueError("since_kickoff must be >= 0 seconds")
    if math.isnan(ball_lost_for) or ball_lost_for < 0:
        raise ValueError("ball_lost_for must be >= 0 seconds")


def heading_face_ball(x, y, bx, by, angle, half_length):
    """Face the ball; standing on it (the chaser), face where it should go."""
    toward_goal = heading_to(x, y, half_length, 0.0, 0.0)
    return heading_to(x, y, bx, by, toward_goal)


def heading_fixed(x, y, bx, by, angle, half_length):
    return angle


def heading_face_opponent_goal(x, y, bx, by, angle, half_length):
    return heading_to(x, y, half_length, 0.0, 0.0)


def choose_strategy(strategy_by_players, default_strategy, field_players):
    return strategy_by_players.get(field_players, default_strategy)


def choose_formation(strategies, strategy, question):
    return strategies[strategy](*question)


def slot_sub_role(roles, role, sub_role, question):
    """A slot's sub-role: the pinned one, else the one its role's conditions choose."""
    if sub_role is None:
        return roles[role](*question)
    return sub_role


def slot_target(sub_roles, role, sub_role, bx, by, game_time, on_ball, box, clearance, length):
    """(role, sub_role, x, y, heading) of one slot; ``on_ball``: its target is the ball.
    ``box`` is the own goal box (x_min, y_min, x_max, y_max), ``length`` the half length."""
    position, heading, angle, avoid_own_goal_box = sub_roles[sub_role]
    if on_ball:
        x, y = bx, by
    else:
        x, y = position(bx, by, game_time)
    if avoid_own_goal_box:
        x, y = push_out_of_rect(x, y, box[0], box[1], box[2], box[3], clearance)
    h = heading(x, y, bx, by, angle, length)
    return (role, sub_role, float(x), float(y), float(h))


def plan_targets(tables, formation, field_players, goalie_active, question, bx, by, game_time):
    """Every slot's target of ``formation``: the field slots in priority order, then the
    goalie if active. ``tables`` is (formations, roles, sub_roles, box, clearance, length)."""
    formations, roles, sub_roles, box, clearance, length = tables
    slots, chase_time, goalie = formations[formation]
    targets = []
    for i, (role, sub_role) in enumerate(slots(field_players)):
        sub_role = slot_sub_role(roles, role, sub_role, question)
        chases = on_ball(i, chase_time)
        targets.append(
            slot_target(
                sub_roles, role, sub_role, bx, by, game_time, chases, box, clearance, length
            )
        )
    if goalie is not None and goalie_active:
        role, sub_role = goalie
        sub_role = slot_sub_role(roles, role, sub_role, question)
        targets.append(
            slot_target(sub_roles, role, sub_role, bx, by, game_time, False, box, clearance, length)
        )
    return targets
