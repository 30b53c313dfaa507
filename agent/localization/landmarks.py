"""Candidate field positions for what vision reports, from ``playbook.field`` (the one home of
the field's numbers): a post of a goal, seen as its left or right post or as either, and a
corner of a kind with the names of the ConcreteCorners vision could not rule out."""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np

from agent.localization.observations import Point
from playbook.field import FieldGeometry


def post_candidates(field: FieldGeometry, goal: int, side: str | None) -> tuple[Point, ...]:
    """The post of the goal at ``goal`` (-1 own, +1 opponent) that is ``side`` ("left" or
    "right", as seen by a robot facing that goal from the field), or both posts for None.

    >>> from playbook.field import NAO2008
    >>> post_candidates(NAO2008, 1, "left"), post_candidates(NAO2008, -1, "left")
    (((3.0, 0.75),), ((-3.0, -0.75),))
    """
    if side not in ("left", "right", None):
        raise ValueError(f"post side must be 'left', 'right' or None, got {side!r}")
    posts = [(p.x, p.y) for p in field.goal_posts if p.side == goal]
    if not posts:
        raise ValueError(f"goal must be -1 (own) or +1 (opponent), got {goal!r}")
    if side is None:
        return tuple(posts)
    return (field.goal_post_seen(goal, side),)


def corner_candidates(
    field: FieldGeometry, kind: str, names: Iterable[str] | None = None
) -> tuple[Point, ...]:
    """Positions of the ConcreteCorners of ``kind`` ("L" or "T"), only those in ``names`` when
    given. An empty list of names means vision ruled every corner out; the seed then hands
    the corner on with all its possibilities back, and so does this."""
    of_kind = [c for c in field.concrete_corners if c.kind == kind]
    if not of_kind:
        raise ValueError(f"no concrete corner of kind {kind!r} on field {field.name!r}")
    if names is not None:
        wanted = set(names)
        unknown = wanted - {c.name for c in field.concrete_corners}
        if unknown:
            raise ValueError(f"unknown concrete corners: {sorted(unknown)}")
        chosen = [c for c in of_kind if c.name in wanted]
        of_kind = chosen or of_kind
    return tuple((c.x, c.y) for c in of_kind)


def goal_post_array(field: FieldGeometry, goal: int) -> np.ndarray:
    """The posts of one goal as a (2, 2) array, for negative information."""
    return np.array(post_candidates(field, goal, None), dtype=float)
