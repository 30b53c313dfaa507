"""Edits of a playbook's round-trip YAML document, in place.

The editor changes the ruamel document rather than regenerating YAML from the model, so a
hand-written file keeps its comments, key order and flow style. Each function takes the
document (a ``CommentedMap`` as ``playbook.io.load_document`` returns it) and changes it, or
raises ``EditError`` without touching it when the edit makes no sense (an unknown name, a
sub-role of another position type). Whether the result is a *valid* playbook is for
``playbook.io`` to say afterwards; these functions only keep the document well-formed.

Numbers are written rounded to millimetres: positions are drawn with a mouse, and ten digits
of float noise in a hand-edited file would be noise to its readers.
"""

from __future__ import annotations

from collections.abc import Iterator, MutableMapping, MutableSequence
from typing import Any

from ruamel.yaml.comments import CommentedMap, CommentedSeq

from playbook.field import FIELDS, FieldGeometry, Rect
from playbook.model import is_name
from playbook.positions import BallOffset
from web.editor import team_refs

Point = tuple[float, float]

KINDS: tuple[str, ...] = ("strategy", "formation", "role", "sub_role")
TABLES: dict[str, str] = {
    "strategy": "strategies",
    "formation": "formations",
    "role": "roles",
    "sub_role": "sub_roles",
}
DECIMALS = 3


class EditError(ValueError):
    """An edit refused; the document is unchanged."""


def num(v: float) -> float:
    # + 0.0 turns -0.0 into 0.0, which reads better in a file.
    return round(float(v), DECIMALS) + 0.0


def flow_pair(p: Point) -> CommentedSeq:
    seq = CommentedSeq([num(p[0]), num(p[1])])
    seq.fa.set_flow_style()
    return seq


def flow_map(**items: Any) -> CommentedMap:
    m = CommentedMap(items)
    m.fa.set_flow_style()
    return m


def _set_pair(mapping: MutableMapping, key: str, p: Point) -> None:
    """Writes into the existing two-item list when there is one, keeping its style and any
    comment attached to it."""
    old = mapping.get(key)
    if isinstance(old, MutableSequence) and len(old) == 2:
        old[0], old[1] = num(p[0]), num(p[1])
    else:
        mapping[key] = flow_pair(p)


def pair(value: Any) -> Point:
    return (float(value[0]), float(value[1]))


def field_of(doc: MutableMapping) -> FieldGeometry:
    name = doc.get("field")
    if name not in FIELDS:
        raise EditError(f"field {name!r} is not a named field ({', '.join(FIELDS)})")
    return FIELDS[name]


def clamp_to(rect: Rect, p: Point) -> Point:
    return (min(max(p[0], rect.x_min), rect.x_max), min(max(p[1], rect.y_min), rect.y_max))


def table(doc: MutableMapping, kind: str) -> CommentedMap:
    if kind not in TABLES:
        raise EditError(f"unknown kind {kind!r}; known: {', '.join(KINDS)}")
    t = doc.get(TABLES[kind])
    if not isinstance(t, MutableMapping):
        t = CommentedMap()
        doc[TABLES[kind]] = t
    return t  # type: ignore[return-value]


def names(doc: MutableMapping, kind: str) -> list[str]:
    t = doc.get(TABLES[kind])
    return [str(k) for k in t] if isinstance(t, MutableMapping) else []


# --- position models -------------------------------------------------------------------------


def position(doc: MutableMapping, sub_role: str, kind: str | None = None) -> CommentedMap:
    """The ``position`` mapping of a sub-role, checked to be of ``kind`` when given."""
    sr = table(doc, "sub_role").get(sub_role)
    if not isinstance(sr, MutableMapping):
        raise EditError(f"unknown sub-role {sub_role!r}")
    pos = sr.get("position")
    if not isinstance(pos, MutableMapping):
        raise EditError(f"sub-role {sub_role} has no position mapping")
    if kind is not None and pos.get("type") != kind:
        raise EditError(f"sub-role {sub_role} is a {pos.get('type')} position, not {kind}")
    return pos  # type: ignore[return-value]


def set_point(doc: MutableMapping, sub_role: str, at: Point) -> None:
    pos = position(doc, sub_role, "point")
    _set_pair(pos, "at", clamp_to(field_of(doc).bounds, at))


def set_offset(doc: MutableMapping, sub_role: str, offset: Point) -> None:
    f = field_of(doc)
    pos = position(doc, sub_role, "ball_offset")
    span = Rect(-f.length, -f.width, f.length, f.width)
    _set_pair(pos, "offset", clamp_to(span, offset))


def limits(doc: MutableMapping, sub_role: str) -> tuple[Point, Point]:
    """min and max of a ball_offset; absent ones are the field's outer lines."""
    lo, hi = BallOffset.default_limits(field_of(doc))
    pos = position(doc, sub_role, "ball_offset")
    return (pair(pos["min"]) if "min" in pos else lo), (pair(pos["max"]) if "max" in pos else hi)


def _write_limits(doc: MutableMapping, sub_role: str, lo: Point, hi: Point) -> None:
    pos = position(doc, sub_role, "ball_offset")
    _set_pair(pos, "min", lo)
    _set_pair(pos, "max", hi)


def set_limit(doc: MutableMapping, sub_role: str, which: str, p: Point) -> None:
    """Moves one corner of a ball_offset box. The corner stops at the other one rather than
    crossing it, so the handle being dragged stays the same corner. An x-line (min x == max x)
    or a y-line keeps its fixed coordinate shared by both ends, and a point moves as one."""
    if which not in ("min", "max"):
        raise EditError(f"limit must be 'min' or 'max', not {which!r}")
    lo, hi = limits(doc, sub_role)
    p = clamp_to(field_of(doc).bounds, p)
    fixed_x, fixed_y = lo[0] == hi[0], lo[1] == hi[1]
    if which == "min":
        x = p[0] if fixed_x else min(p[0], hi[0])
        y = p[1] if fixed_y else min(p[1], hi[1])
        lo = (x, y)
        hi = (x if fixed_x else hi[0], y if fixed_y else hi[1])
    else:
        x = p[0] if fixed_x else max(p[0], lo[0])
        y = p[1] if fixed_y else max(p[1], lo[1])
        hi = (x, y)
        lo = (x if fixed_x else lo[0], y if fixed_y else lo[1])
    _write_limits(doc, sub_role, lo, hi)


BALL_OFFSET_VARIANTS = BallOffset.VARIANTS


def set_variant(doc: MutableMapping, sub_role: str, variant: str) -> None:
    """Turns a ball_offset into a box, an x-line, a y-line or a point: a collapsed coordinate
    takes the middle of its old range; one opened up takes half a metre either side."""
    if variant not in BALL_OFFSET_VARIANTS:
        raise EditError(f"variant must be one of {', '.join(BALL_OFFSET_VARIANTS)}")
    lo, hi = limits(doc, sub_role)
    b = field_of(doc).bounds
    out_lo, out_hi = list(lo), list(hi)
    for axis, fixed in ((0, variant in ("x_line", "point")), (1, variant in ("y_line", "point"))):
        mid = (lo[axis] + hi[axis]) / 2.0
        if fixed:
            out_lo[axis] = out_hi[axis] = mid
        elif lo[axis] == hi[axis]:
            edge = (b.x_min, b.x_max) if axis == 0 else (b.y_min, b.y_max)
            out_lo[axis] = max(edge[0], mid - 0.5)
            out_hi[axis] = min(edge[1], mid + 0.5)
    _write_limits(doc, sub_role, (out_lo[0], out_lo[1]), (out_hi[0], out_hi[1]))


def _samples(doc: MutableMapping, sub_role: str) -> CommentedSeq:
    pos = position(doc, sub_role, "samples")
    seq = pos.get("samples")
    if not isinstance(seq, MutableSequence):
        seq = CommentedSeq()
        pos["samples"] = seq
    return seq  # type: ignore[return-value]


def samples(doc: MutableMapping, sub_role: str) -> list[tuple[Point, Point]]:
    """(ball, at) of every sample as written (mirror images not included)."""
    return [(pair(s["ball"]), pair(s["at"])) for s in _samples(doc, sub_role)]


def _same(a: Point, b: Point) -> bool:
    return num(a[0]) == num(b[0]) and num(a[1]) == num(b[1])


def record_sample(doc: MutableMapping, sub_role: str, ball: Point, at: Point) -> int:
    """Records where the sub-role stands for this ball: replaces the sample of the same ball
    position if there is one, else appends. Returns the sample's index."""
    bounds = field_of(doc).bounds
    ball, at = clamp_to(bounds, ball), clamp_to(bounds, at)
    seq = _samples(doc, sub_role)
    for i, s in enumerate(seq):
        if _same(pair(s["ball"]), ball):
            _set_pair(s, "at", at)
            return i
    seq.append(flow_map(ball=flow_pair(ball), at=flow_pair(at)))
    return len(seq) - 1


def _sample_at(doc: MutableMapping, sub_role: str, index: int) -> CommentedMap:
    seq = _samples(doc, sub_role)
    if not 0 <= index < len(seq):
        raise EditError(f"sub-role {sub_role} has no sample {index}")
    return seq[index]


def replace_sample(doc: MutableMapping, sub_role: str, index: int, ball: Point, at: Point) -> None:
    bounds = field_of(doc).bounds
    ball, at = clamp_to(bounds, ball), clamp_to(bounds, at)
    for i, (b, _) in enumerate(samples(doc, sub_role)):
        if i != index and _same(b, ball):
            raise EditError(f"sample {i} of {sub_role} already has the ball at {b}")
    s = _sample_at(doc, sub_role, index)
    _set_pair(s, "ball", ball)
    _set_pair(s, "at", at)


def move_sample(doc: MutableMapping, sub_role: str, index: int, at: Point) -> None:
    """Moves where the sub-role stands for an existing sample (its ball stays)."""
    _set_pair(_sample_at(doc, sub_role, index), "at", clamp_to(field_of(doc).bounds, at))


def delete_sample(doc: MutableMapping, sub_role: str, index: int) -> None:
    seq = _samples(doc, sub_role)
    _sample_at(doc, sub_role, index)
    del seq[index]


def set_mirror_y(doc: MutableMapping, sub_role: str, on: bool) -> None:
    pos = position(doc, sub_role, "samples")
    if on:
        pos["mirror_y"] = True
    elif "mirror_y" in pos:
        del pos["mirror_y"]


def move_waypoint(doc: MutableMapping, sub_role: str, index: int, p: Point) -> None:
    pos = position(doc, sub_role, "path")
    wps = pos.get("waypoints")
    if not isinstance(wps, MutableSequence) or not 0 <= index < len(wps):
        raise EditError(f"sub-role {sub_role} has no waypoint {index}")
    p = clamp_to(field_of(doc).bounds, p)
    if isinstance(wps[index], MutableSequence) and len(wps[index]) == 2:
        wps[index][0], wps[index][1] = num(p[0]), num(p[1])
    else:
        wps[index] = flow_pair(p)


NEW_POSITION_TYPES = ("point", "ball_offset", "samples")


def new_position(kind: str, at: Point) -> CommentedMap:
    """A fresh position mapping of ``kind`` giving ``at`` for a ball at the centre spot."""
    if kind == "point":
        return flow_map(type="point", at=flow_pair(at))
    if kind == "ball_offset":
        return flow_map(type="ball_offset", offset=flow_pair(at))
    if kind == "samples":
        pos = CommentedMap(type="samples")
        pos["samples"] = CommentedSeq([flow_map(ball=flow_pair((0.0, 0.0)), at=flow_pair(at))])
        return pos
    raise EditError(f"a new position must be one of {', '.join(NEW_POSITION_TYPES)}")


def set_position_type(doc: MutableMapping, sub_role: str, kind: str, at: Point) -> None:
    """Replaces a sub-role's position model by a fresh one of another type."""
    sr = table(doc, "sub_role").get(sub_role)
    if not isinstance(sr, MutableMapping):
        raise EditError(f"unknown sub-role {sub_role!r}")
    sr["position"] = new_position(kind, clamp_to(field_of(doc).bounds, at))


# --- the tree: create, rename, delete ---------------------------------------------------------


def _check_new_name(doc: MutableMapping, kind: str, name: str) -> None:
    if not is_name(name):
        raise EditError(
            f"{name!r} is not a name: a letter or _, then letters, digits or _ (at most 64)"
        )
    if name in table(doc, kind):
        raise EditError(f"there is already a {kind.replace('_', '-')} {name}")


def _first(doc: MutableMapping, kind: str) -> str:
    existing = names(doc, kind)
    if not existing:
        raise EditError(f"create a {kind.replace('_', '-')} first")
    return existing[0]


def _field_players(doc: MutableMapping) -> int:
    size = int(doc.get("team_size", 1))
    return max(1, size - (1 if doc.get("goalie") is not None else 0))


def create(doc: MutableMapping, kind: str, name: str, parent: str | None = None) -> None:
    """Adds a new strategy, formation, role or sub-role with a minimal valid body. With
    ``parent`` (a strategy for a formation, a formation for a role, a role for a sub-role) it
    is also listed there, so it shows under its parent in the tree."""
    _check_new_name(doc, kind, name)
    if kind == "strategy":
        body = CommentedMap(formations=CommentedSeq([flow_map(formation=_first(doc, "formation"))]))
    elif kind == "formation":
        role = _first(doc, "role")
        body = CommentedMap(roles=flow_seq([role] * _field_players(doc)))
    elif kind == "role":
        body = CommentedMap(sub_roles=CommentedSeq([flow_map(sub_role=_first(doc, "sub_role"))]))
    elif kind == "sub_role":
        body = CommentedMap(position=new_position("point", (0.0, 0.0)))
    else:
        raise EditError(f"unknown kind {kind!r}")
    parent_list = _parent_list(doc, kind, parent) if parent is not None else None
    table(doc, kind)[name] = body
    if parent_list is not None:
        entry: Any
        if kind == "formation":
            entry = flow_map(formation=name)
        elif kind == "sub_role":
            entry = flow_map(sub_role=name)
        else:
            entry = name
        parent_list.append(entry)


def flow_seq(items: list) -> CommentedSeq:
    seq = CommentedSeq(items)
    seq.fa.set_flow_style()
    return seq


def _parent_list(doc: MutableMapping, kind: str, parent: str) -> MutableSequence:
    parent_kind = {"formation": "strategy", "role": "formation", "sub_role": "role"}.get(kind)
    if parent_kind is None:
        raise EditError(f"a {kind} has no parent")
    body = table(doc, parent_kind).get(parent)
    key = {"strategy": "formations", "formation": "roles", "role": "sub_roles"}[parent_kind]
    if not isinstance(body, MutableMapping) or not isinstance(body.get(key), MutableSequence):
        raise EditError(f"unknown {parent_kind.replace('_', '-')} {parent!r}")
    return body[key]


def _slot_lists(doc: MutableMapping) -> Iterator[MutableSequence]:
    for f in table(doc, "formation").values():
        if not isinstance(f, MutableMapping):
            continue
        if isinstance(f.get("roles"), MutableSequence):
            yield f["roles"]
        rbp = f.get("roles_by_players")
        if isinstance(rbp, MutableMapping):
            for slots in rbp.values():
                if isinstance(slots, MutableSequence):
                    yield slots


def _goalie_slots(doc: MutableMapping) -> Iterator[MutableMapping]:
    if isinstance(doc.get("goalie"), MutableMapping):
        yield doc["goalie"]
    for f in table(doc, "formation").values():
        if isinstance(f, MutableMapping) and isinstance(f.get("goalie"), MutableMapping):
            yield f["goalie"]


def _choice_lists(doc: MutableMapping, kind: str) -> Iterator[MutableSequence]:
    """The lists of ``{formation: ...}`` choices (kind formation) or ``{sub_role: ...}``
    choices (kind sub_role)."""
    owner, key = ("strategy", "formations") if kind == "formation" else ("role", "sub_roles")
    for body in table(doc, owner).values():
        if isinstance(body, MutableMapping) and isinstance(body.get(key), MutableSequence):
            yield body[key]


def _rename_key(m: CommentedMap, old: str, new: str) -> None:
    index = list(m).index(old)
    value = m.pop(old)
    m.insert(index, new, value)
    # The comment after a key is stored against the key's name.
    if old in m.ca.items:
        m.ca.items[new] = m.ca.items.pop(old)


def rename(doc: MutableMapping, kind: str, old: str, new: str) -> None:
    """Renames a definition and every reference to it."""
    t = table(doc, kind)
    if old not in t:
        raise EditError(f"unknown {kind.replace('_', '-')} {old!r}")
    if old == new:
        return
    _check_new_name(doc, kind, new)
    _rename_key(t, old, new)
    if kind == "strategy":
        if doc.get("default_strategy") == old:
            doc["default_strategy"] = new
        sbp = doc.get("strategy_by_players")
        if isinstance(sbp, MutableMapping):
            for n, s in sbp.items():
                if s == old:
                    sbp[n] = new
    elif kind in ("formation", "sub_role"):
        key = "formation" if kind == "formation" else "sub_role"
        for choices in _choice_lists(doc, kind):
            for c in choices:
                if isinstance(c, MutableMapping) and c.get(key) == old:
                    c[key] = new
    if kind in ("role", "sub_role"):
        key = "role" if kind == "role" else "sub_role"
        for slots in _slot_lists(doc):
            for i, s in enumerate(slots):
                if isinstance(s, MutableMapping):
                    if s.get(key) == old:
                        s[key] = new
                elif kind == "role" and s == old:
                    slots[i] = new
        for g in _goalie_slots(doc):
            if g.get(key) == old:
                g[key] = new
    if kind == "sub_role":
        for body in t.values():
            pos = body.get("position") if isinstance(body, MutableMapping) else None
            if isinstance(pos, MutableMapping) and pos.get("type") == "mirror":
                if pos.get("of") == old:
                    pos["of"] = new
    team_refs.rename(doc, kind, old, new)


def _slot_names(s: Any) -> tuple[Any, Any]:
    if isinstance(s, MutableMapping):
        return s.get("role"), s.get("sub_role")
    return s, None


def delete(doc: MutableMapping, kind: str, name: str) -> None:
    """Deletes a definition and the list entries that name it (a strategy's formation choice,
    a formation's slot, a role's sub-role choice); a slot pinned to a deleted sub-role loses
    the pin. Refuses when something that cannot simply be dropped still needs it: the default
    strategy, the goalie's role, a mirror's original, a list that would become empty."""
    t = table(doc, kind)
    if name not in t:
        raise EditError(f"unknown {kind.replace('_', '-')} {name!r}")
    label = kind.replace("_", "-")
    if len(t) == 1:
        raise EditError(f"{name} is the only {label}; a playbook needs at least one")
    if kind == "strategy" and doc.get("default_strategy") == name:
        raise EditError(f"{name} is the default strategy; make another one the default first")
    if kind == "role":
        for g in _goalie_slots(doc):
            if g.get("role") == name:
                raise EditError(f"{name} is the goalie's role; give the goalie another first")
    if kind == "sub_role":
        for other, body in t.items():
            pos = body.get("position") if isinstance(body, MutableMapping) else None
            if isinstance(pos, MutableMapping) and pos.get("of") == name and other != name:
                raise EditError(f"{other} mirrors {name}; change or delete {other} first")
    if kind in ("formation", "sub_role"):
        key = "formation" if kind == "formation" else "sub_role"
        for choices in _choice_lists(doc, kind):
            left = [
                c for c in choices if not (isinstance(c, MutableMapping) and c.get(key) == name)
            ]
            if not left:
                raise EditError(
                    f"{name} is the only choice of a list that needs one; add another first"
                )
    refused = team_refs.refusal(doc, kind, name)
    if refused:
        raise EditError(refused)
    # Every refusal is checked above, so the document changes only when the delete goes through.
    if kind == "strategy":
        sbp = doc.get("strategy_by_players")
        if isinstance(sbp, MutableMapping):
            for n in [n for n, s in sbp.items() if s == name]:
                del sbp[n]
    elif kind in ("formation", "sub_role"):
        key = "formation" if kind == "formation" else "sub_role"
        for choices in _choice_lists(doc, kind):
            for i in reversed(range(len(choices))):
                c = choices[i]
                if isinstance(c, MutableMapping) and c.get(key) == name:
                    del choices[i]
    if kind == "role":
        for slots in _slot_lists(doc):
            for i in reversed(range(len(slots))):
                if _slot_names(slots[i])[0] == name:
                    del slots[i]
    if kind == "sub_role":
        for slots in _slot_lists(doc):
            for i, s in enumerate(slots):
                if isinstance(s, MutableMapping) and s.get("sub_role") == name:
                    slots[i] = s.get("role")
        for g in _goalie_slots(doc):
            if g.get("sub_role") == name:
                del g["sub_role"]
    team_refs.delete(doc, kind, name)
    del t[name]
