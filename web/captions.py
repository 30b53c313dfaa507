"""Where each robot's caption goes, so captions of robots standing close do not stack.

A caption is drawn at a height fixed in field units (``CAPTION_HEIGHT``), so its extent on
the field is known: about ``CHAR_WIDTH`` a character across. Captions are placed one robot
at a time (the ringed robot first, then in order): under the robot if that spot is free of
the captions placed so far and of every robot's disc, else above, to the right, to the left.
If no spot is free the caption is shortened to its last part (the sub-role) and tried again;
if that does not fit either it is left out (faded): the table in the panel still lists every
robot. A robot keeps the spot it had while it stays free, so captions do not jump about as
robots move.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

Point = tuple[float, float]

CAPTION_HEIGHT = 0.085  # m: about 11 px on a 6 m field across a laptop screen
CHAR_WIDTH = 0.62 * CAPTION_HEIGHT  # m: a capital of the panel's sans-serif font, a little over
GAP = 0.03  # m between a disc and its caption
SPOTS = ("below", "above", "right", "left")
ANCHORS = {
    "below": "top-center",
    "above": "bottom-center",
    "right": "center-left",
    "left": "center-right",
}
SEPARATOR = " · "


@dataclass(frozen=True)
class Placement:
    text: str  # "" when the caption is left out
    spot: str  # one of SPOTS
    offset: Point  # of the label's anchor from the robot's centre
    anchor: str


@dataclass(frozen=True)
class Box:
    x0: float
    y0: float
    x1: float
    y1: float

    def overlaps(self, o: Box) -> bool:
        return self.x0 < o.x1 and o.x0 < self.x1 and self.y0 < o.y1 and o.y0 < self.y1

    def holds(self, o: Box) -> bool:
        return self.x0 <= o.x0 and o.x1 <= self.x1 and self.y0 <= o.y0 and o.y1 <= self.y1


def offset(spot: str, radius: float) -> Point:
    d = radius + GAP
    return {"below": (0.0, -d), "above": (0.0, d), "right": (d, 0.0), "left": (-d, 0.0)}[spot]


def caption_box(centre: Point, text: str, spot: str, radius: float) -> Box:
    w, h = len(text) * CHAR_WIDTH, CAPTION_HEIGHT
    ox, oy = offset(spot, radius)
    x, y = centre[0] + ox, centre[1] + oy
    if spot == "below":
        return Box(x - w / 2, y - h, x + w / 2, y)
    if spot == "above":
        return Box(x - w / 2, y, x + w / 2, y + h)
    if spot == "right":
        return Box(x, y - h / 2, x + w, y + h / 2)
    return Box(x - w, y - h / 2, x, y + h / 2)


def _disc(centre: Point, radius: float) -> Box:
    return Box(centre[0] - radius, centre[1] - radius, centre[0] + radius, centre[1] + radius)


def short(text: str) -> str:
    return text.rsplit(SEPARATOR, 1)[-1]


def place(
    centres: Sequence[Point],
    texts: Sequence[str],
    radius: float,
    *,
    first: int | None = None,
    previous: Sequence[str | None] = (),
    area: Box | None = None,
) -> list[Placement]:
    """A placement for each robot's caption. ``first``: the robot placed before the others
    (the one being edited); ``previous``: each robot's spot last time, tried first;
    ``area``: where captions must stay (the carpet: past it a caption leaves the picture)."""
    n = len(centres)
    discs = [_disc(c, radius) for c in centres]
    order = sorted(range(n), key=lambda i: (i != first, i))
    taken: list[Box] = []
    out: list[Placement | None] = [None] * n
    for i in order:
        out[i] = _place_one(i, centres, texts[i], radius, discs, taken, previous, area)
    return [p for p in out if p is not None]


def _place_one(
    i: int,
    centres: Sequence[Point],
    text: str,
    radius: float,
    discs: list[Box],
    taken: list[Box],
    previous: Sequence[str | None],
    area: Box | None,
) -> Placement:
    last = previous[i] if i < len(previous) else None
    spots = ([last] if last in SPOTS else []) + [s for s in SPOTS if s != last]
    others = [d for j, d in enumerate(discs) if j != i]
    for candidate in dict.fromkeys([text, short(text)]):
        if not candidate:
            break
        for spot in spots:
            box = caption_box(centres[i], candidate, spot, radius)
            if area is not None and not area.holds(box):
                continue
            if not any(box.overlaps(o) for o in taken + others):
                taken.append(box)
                return Placement(candidate, spot, offset(spot, radius), ANCHORS[spot])
    return Placement("", "below", offset("below", radius), ANCHORS["below"])
