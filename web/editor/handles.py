"""Draggable handles on the field, kept by key across redraws.

A redraw says which handles should exist and where (``begin``, ``put``..., ``end``); handles
are made once, moved when their position changes and removed when a redraw no longer puts
them, so a drag in progress keeps its node and the browser receives only moves.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import viser

from web.editor.drag import Dragger, MoveHandler

Point = tuple[float, float]
Colour = tuple[int, int, int]
Z_HANDLE = 0.06


@dataclass(frozen=True)
class _Look:
    shape: str
    colour: Colour
    size: float


class HandleSet:
    def __init__(self, scene: viser.SceneApi, dragger: Dragger, prefix: str) -> None:
        self._scene = scene
        self._dragger = dragger
        self._prefix = prefix
        self._nodes: dict[str, viser.SceneNodeHandle] = {}
        self._looks: dict[str, _Look] = {}
        self._where: dict[str, Point] = {}
        self._handlers: dict[str, MoveHandler] = {}
        self._put: set[str] = set()
        # Hooks for the snapping and the typed fields (web.editor.extras): where a drag to a
        # point lands, and which handle was just taken hold of.
        self.snap: Callable[[str, Point], Point] | None = None
        self.on_grab: Callable[[str], None] | None = None

    def begin(self) -> None:
        self._put = set()

    def put(
        self,
        key: str,
        xy: Point,
        on_move: MoveHandler | None,
        *,
        colour: Colour,
        shape: str = "disc",
        size: float = 0.09,
    ) -> None:
        look = _Look(shape, colour, size)
        if key in self._nodes and self._looks[key] != look:
            self._nodes.pop(key).remove()
        if key not in self._nodes:
            self._nodes[key] = self._make(key, xy, look)
            self._looks[key] = look
            self._where[key] = xy
            if on_move is not None:
                self._dragger.attach(self._nodes[key], f"{self._prefix}/{key}", self._dispatch(key))
        elif self._where[key] != xy:
            self._nodes[key].position = (xy[0], xy[1], Z_HANDLE)
            self._where[key] = xy
        if on_move is not None:
            self._handlers[key] = on_move
        self._put.add(key)

    def _dispatch(self, key: str) -> MoveHandler:
        # Looked up at call time: a redraw may have bound the key to a new edit since.
        def on_move(phase: str, xy: Point) -> None:
            handler = self._handlers.get(key)
            if handler is None:
                return
            if phase == "start" and self.on_grab is not None:
                self.on_grab(key)
            handler(phase, xy if self.snap is None else self.snap(key, xy))

        return on_move

    def _make(self, key: str, xy: Point, look: _Look) -> viser.SceneNodeHandle:
        name = f"{self._prefix}/{key}"
        pos = (xy[0], xy[1], Z_HANDLE)
        if look.shape == "square":
            return self._scene.add_box(
                name, color=look.colour, dimensions=(look.size * 1.6, look.size * 1.6, 0.02),
                position=pos, cast_shadow=False,
            )  # fmt: skip
        return self._scene.add_cylinder(
            name, radius=look.size, height=0.02, color=look.colour, position=pos,
            cast_shadow=False,
        )  # fmt: skip

    def end(self) -> None:
        for key in [k for k in self._nodes if k not in self._put]:
            self._nodes.pop(key).remove()
            self._looks.pop(key, None)
            self._where.pop(key, None)
            self._handlers.pop(key, None)

    def clear(self) -> None:
        self.begin()
        self.end()

    def where(self) -> dict[str, Point]:
        """Every handle's place, by key."""
        return dict(self._where)

    def node(self, key: str) -> viser.SceneNodeHandle | None:
        return self._nodes.get(key)
