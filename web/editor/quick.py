"""A fast update of the playbook while a handle is being dragged.

Checking a whole document through ``playbook.io`` (write it out, parse it, build it) takes
about a tenth of a second, more than a drag may lag. During a drag only one sub-role's
position changes, and the edits that drag applies (``web.editor.document``) keep it on the field and
its box the right way round, so the playbook can be patched with just that model; the full
check runs when the drag ends. Anything unexpected in the mapping returns None and the caller
falls back to the full check.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import replace
from typing import Any

from playbook.field import FieldGeometry
from playbook.model import Playbook
from playbook.positions import BallOffset, FixedPoint, Path, PositionModel, Sample, Samples

Point = tuple[float, float]


def _pair(v: Any) -> Point | None:
    if (
        isinstance(v, list | tuple)
        and len(v) == 2
        and all(isinstance(c, int | float) and not isinstance(c, bool) for c in v)
    ):
        return (float(v[0]), float(v[1]))
    return None


def position_model(pos: Mapping, field: FieldGeometry) -> PositionModel | None:
    kind = pos.get("type")
    if kind == "point":
        at = _pair(pos.get("at"))
        return FixedPoint(at) if at else None
    if kind == "ball_offset":
        b = field.bounds
        offset = _pair(pos.get("offset"))
        lo = _pair(pos["min"]) if "min" in pos else (b.x_min, b.y_min)
        hi = _pair(pos["max"]) if "max" in pos else (b.x_max, b.y_max)
        if offset is None or lo is None or hi is None or lo[0] > hi[0] or lo[1] > hi[1]:
            return None
        return BallOffset(offset, lo, hi)
    if kind == "samples":
        items = pos.get("samples")
        if not isinstance(items, list) or not items:
            return None
        out = []
        for s in items:
            ball = _pair(s.get("ball")) if isinstance(s, Mapping) else None
            at = _pair(s.get("at")) if isinstance(s, Mapping) else None
            if ball is None or at is None:
                return None
            out.append(Sample(ball, at))
        if len({s.ball for s in out}) != len(out):
            return None
        return Samples(tuple(out), pos.get("mirror_y", False) is True)
    if kind == "path":
        wps = [_pair(w) for w in pos.get("waypoints") or []]
        if not wps or None in wps:
            return None
        speed = pos.get("speed", 0.2)
        closed = pos.get("closed", True)
        if not isinstance(speed, int | float) or not isinstance(closed, bool):
            return None
        return Path(tuple(wps), float(speed), closed)  # type: ignore[arg-type]
    return None


def patch_position(pb: Playbook, doc: Mapping, sub_role: str) -> Playbook | None:
    """``pb`` with ``sub_role``'s position read again from the document."""
    sub = pb.sub_roles.get(sub_role)
    body = (doc.get("sub_roles") or {}).get(sub_role)
    if (
        sub is None
        or not isinstance(body, Mapping)
        or not isinstance(body.get("position"), Mapping)
    ):
        return None
    model = position_model(body["position"], pb.field)
    if model is None:
        return None
    return replace(pb, sub_roles={**pb.sub_roles, sub_role: replace(sub, position=model)})
