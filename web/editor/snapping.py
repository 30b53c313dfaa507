"""Snapping a dragged handle to a grid and to the field's symmetry.

A formation is usually symmetric about the field's long axis (the x axis): a left back has a
right back at (x, -y). With symmetry on, a handle dragged near the x axis lands on it, near
the centre line lands on it, and near the mirror image of another handle or preview robot
lands exactly on that image, so a pair drawn by mouse is symmetric to the millimetre. With
the grid on, a handle lands on the nearest grid point (5 cm by default). Symmetry wins where
it pulls, since it is the more specific intent.

The panel's grid step is typed and read strictly (``web.typed``), like every number.
"""

from __future__ import annotations

import math
import threading
from collections.abc import Callable, Iterable
from dataclasses import dataclass, replace

import viser

from web.typed import parse_number, refusal

Point = tuple[float, float]
GRID_MIN, GRID_MAX = 0.01, 1.0  # m: finer is no snap at all, coarser no use on a 6 m field


@dataclass(frozen=True)
class SnapSettings:
    grid_on: bool = False
    grid: float = 0.05  # metres between grid points
    symmetry_on: bool = False
    reach: float = 0.08  # metres within which a line of symmetry or a mirror image pulls


def mirror_images(partners: Iterable[Point]) -> list[Point]:
    """The partners reflected in the x axis (the field's long axis)."""
    return [(p[0], -p[1]) for p in partners]


def _on_grid(v: float, step: float) -> float:
    return round(round(v / step) * step, 6) + 0.0


def snap(p: Point, s: SnapSettings, partners: Iterable[Point] = ()) -> Point:
    """Where a handle dragged to ``p`` lands. ``partners``: the other handles and robots,
    whose mirror images attract it."""
    x, y = float(p[0]), float(p[1])
    if s.symmetry_on:
        images = [q for q in mirror_images(partners) if math.dist(q, (x, y)) <= s.reach]
        if images:
            return min(images, key=lambda q: math.dist(q, (x, y)))
    if s.grid_on and s.grid > 0:
        x, y = _on_grid(x, s.grid), _on_grid(y, s.grid)
    if s.symmetry_on:
        if abs(p[1]) <= s.reach:
            y = 0.0
        if abs(p[0]) <= s.reach:
            x = 0.0
    return (x, y)


class SnapPanel:
    """The panel's snap controls. ``apply(p, partners)`` is what drags call."""

    def __init__(self, gui: viser.GuiApi) -> None:
        self._lock = threading.Lock()
        self.settings = SnapSettings()
        self.grid_on = gui.add_checkbox("Snap to grid", initial_value=False)
        self.grid = gui.add_text("Grid (m)", initial_value=f"{self.settings.grid:g}",
                                 hint=f"{GRID_MIN:g} .. {GRID_MAX:g} m; press Set grid")  # fmt: skip
        self.set_grid = gui.add_button("Set grid")
        self.note = gui.add_markdown("")
        self.symmetry_on = gui.add_checkbox(
            "Snap to symmetry", initial_value=False,
            hint="the x axis, the centre line and mirror images (x, -y) of the others",
        )  # fmt: skip
        self.grid_on.on_update(lambda e: e.client is not None and self._toggled())
        self.symmetry_on.on_update(lambda e: e.client is not None and self._toggled())
        self.set_grid.on_click(lambda e: e.client is not None and self.typed(self.grid.value))
        self.listeners: list[Callable[[SnapSettings], None]] = []

    def _update(self, **changes: object) -> None:
        with self._lock:
            self.settings = replace(self.settings, **changes)  # type: ignore[arg-type]
        for listener in list(self.listeners):
            listener(self.settings)

    def _toggled(self) -> None:
        self._update(grid_on=bool(self.grid_on.value), symmetry_on=bool(self.symmetry_on.value))

    def typed(self, text: str) -> bool:
        """The grid step typed into the box; refused with a note unless in range."""
        try:
            step = parse_number(text, GRID_MIN, GRID_MAX, "Grid (m)")
        except ValueError as err:
            self.note.content = refusal(str(err), f"{self.settings.grid:g}")
            self.grid.value = f"{self.settings.grid:g}"
            return False
        self.note.content = ""
        self._update(grid=step)
        self.grid.value = f"{step:g}"
        return True

    def apply(self, p: Point, partners: Iterable[Point] = ()) -> Point:
        with self._lock:
            s = self.settings
        return snap(p, s, partners)
