"""A typed field for every handle of the selected sub-role.

The field shows one handle at a time: the one picked in the *Handle* dropdown, or the one
last taken hold of on the field. Its box takes ``x, y`` in metres, read as strictly as every
typed number (``web.typed``): one plain number each, inside the field (an offset: within a
field's length and width of the ball), and a box corner not past the other corner. The
edit is the one a drag of that handle makes, so it is one undo step like a drag.
"""

from __future__ import annotations

import threading
from collections.abc import Callable, MutableMapping
from dataclasses import dataclass
from typing import Any

import viser

from web.editor import document as docs
from web.editor.notes import take
from web.editor.state import EditorState
from web.typed import Bound, PairBox

Point = tuple[float, float]


@dataclass(frozen=True)
class HandleEntry:
    key: str  # the handle's key on the field (web.editor.model_view)
    label: str
    value: Point  # what the box shows: a place on the field, or the offset from the ball


def entries(doc: MutableMapping, name: str) -> list[HandleEntry]:
    """The handles of sub-role ``name``'s position, as the field draws them."""
    pos = docs.position(doc, name)
    kind = pos.get("type")
    if kind == "point":
        return [HandleEntry("point", "point", docs.pair(pos["at"]))]
    if kind == "ball_offset":
        lo, hi = docs.limits(doc, name)
        out = [HandleEntry("offset", "offset from the ball", docs.pair(pos.get("offset", (0, 0))))]
        if lo == hi:
            return out + [HandleEntry("min", "min = max (the point it is kept to)", lo)]
        line = lo[0] == hi[0] or lo[1] == hi[1]
        word = "end" if line else "corner"
        return out + [HandleEntry("min", f"min {word}", lo), HandleEntry("max", f"max {word}", hi)]
    if kind == "samples":
        out = []
        for i, (ball, at) in enumerate(docs.samples(doc, name)):
            out.append(HandleEntry(f"sample{i}", f"sample {i}: where it stands", at))
            out.append(HandleEntry(f"ball{i}", f"sample {i}: ball", ball))
        return out
    if kind == "path":
        wps = pos.get("waypoints") or []
        return [HandleEntry(f"wp{i}", f"waypoint {i}", docs.pair(w)) for i, w in enumerate(wps)]
    return []


def _check_corner(doc: MutableMapping, name: str, which: str, p: Point) -> None:
    """A typed corner past the other one is refused (a drag stops there instead)."""
    lo, hi = docs.limits(doc, name)
    other = hi if which == "min" else lo
    for axis, label in ((0, "x"), (1, "y")):
        if lo[axis] == hi[axis]:
            continue  # a line's fixed coordinate: both ends move together
        past = p[axis] > other[axis] if which == "min" else p[axis] < other[axis]
        if past:
            side = "max" if which == "min" else "min"
            raise docs.EditError(
                f"{which} {label} {p[axis]:g} is past {side} {label} {other[axis]:g}"
            )


def apply(doc: MutableMapping, name: str, key: str, p: Point) -> None:
    """Puts handle ``key`` of sub-role ``name`` at ``p`` (an offset for ``offset``)."""
    if key == "point":
        docs.set_point(doc, name, p)
    elif key == "offset":
        docs.set_offset(doc, name, p)
    elif key in ("min", "max"):
        _check_corner(doc, name, key, p)
        docs.set_limit(doc, name, key, p)
    elif key.startswith("sample"):
        docs.move_sample(doc, name, int(key[6:]), p)
    elif key.startswith("ball"):
        i = int(key[4:])
        docs.replace_sample(doc, name, i, p, docs.samples(doc, name)[i][1])
    elif key.startswith("wp"):
        docs.move_waypoint(doc, name, int(key[2:]), p)
    else:
        raise docs.EditError(f"no handle {key!r}")


class HandleFields:
    def __init__(self, gui: viser.GuiApi, state: EditorState) -> None:
        self.state = state
        self._lock = threading.Lock()
        self._entries: list[HandleEntry] = []
        self.picked: str | None = None  # the key of the handle shown
        self.handle = gui.add_dropdown("Which handle", ("",), initial_value="")
        self.handle.on_update(lambda e: e.client is not None and self._picked_label())
        self.box = PairBox(gui, "Handle at (m)", self._bounds, self._typed)
        self.refresh()

    def _picked_label(self) -> None:
        key = next((e.key for e in self._entries if e.label == self.handle.value), None)
        self.pick(key)

    def pick(self, key: str | None) -> None:
        """Shows handle ``key`` (a drag takes hold of it, or the dropdown picks it)."""
        with self._lock:
            self.picked = key
        self.refresh()

    def _entry(self) -> HandleEntry | None:
        return next((e for e in self._entries if e.key == self.picked), None)

    def _bounds(self) -> tuple[Bound, Bound]:
        f = self.state.playbook.field
        e = self._entry()
        if e is not None and e.key == "offset":
            return Bound(-f.length, f.length), Bound(-f.width, f.width)
        b = f.bounds
        return Bound(b.x_min, b.x_max), Bound(b.y_min, b.y_max)

    def _typed(self, p: Point) -> None:
        name, e = self.state.selection.sub_role, self._entry()
        if name is None or e is None:
            raise ValueError("no handle is picked")
        change: Callable[[Any], None] = lambda d: apply(d, name, e.key, p)  # noqa: E731
        if not self.state.edit(f"{name}: {e.label}", change, place="position"):
            raise ValueError(take(self.state, "position").splitlines()[0])

    def refresh(self) -> None:
        with self.state.lock:
            name = self.state.selection.sub_role
            try:
                found = entries(self.state.document, name) if name is not None else []
            except (docs.EditError, KeyError, TypeError, ValueError, IndexError):
                found = []  # a half-edited document: nothing to type into yet
        with self._lock:
            self._entries = found
            if found and self.picked not in [e.key for e in found]:
                self.picked = found[0].key
            e = self._entry()
        labels = tuple(x.label for x in found) or ("",)
        if tuple(self.handle.options) != labels:
            self.handle.options = labels
        self.handle.value = e.label if e is not None else ""
        if e is not None:
            self.box.show(e.value)
        # After the value: a box that appears on the page already holds it (messages arrive
        # in order), so what is typed into it is never overwritten.
        self.handle.visible = self.box.visible = bool(found)
