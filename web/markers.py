"""Robots and the ball as scene nodes that only send what changed.

A robot is a disc in its colour with a white tick for its heading, its player number on it
and a caption (role and sub-role) beside it, placed so that captions of robots standing
close do not stack (``web.captions``). Updates compare with what was last sent, so a view
can call ``set`` every frame and the browser receives only the moves.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import viser

from playbook.field import FieldGeometry
from web.captions import CAPTION_HEIGHT, Box, Placement, place

Colour = tuple[int, int, int]

TEAM = (220, 40, 40)  # our team: red, the 2008 Northern Bites' own colour
OPPONENTS = (40, 90, 220)
BALL = (255, 140, 0)
ROBOT_RADIUS = 0.16  # about a Nao's shoulder width across
Z_ROBOT = 0.03
Z_BALL = 0.05


@dataclass(frozen=True)
class RobotLook:
    x: float
    y: float
    heading: float
    number: int
    caption: str
    colour: Colour
    ring: Colour | None = None  # a highlight around the disc (the chaser), or none
    visible: bool = True


def _yaw(theta: float) -> tuple[float, float, float, float]:
    return (math.cos(theta / 2.0), 0.0, 0.0, math.sin(theta / 2.0))


class RobotMarker:
    def __init__(
        self,
        scene: viser.SceneApi,
        name: str,
        colour: Colour = TEAM,
        on_click: Callable[[], None] | None = None,
    ) -> None:
        self.name = name
        self._scene = scene
        self._look: RobotLook | None = None
        self.frame = scene.add_frame(name, show_axes=False)
        self.disc = scene.add_cylinder(
            f"{name}/disc", radius=ROBOT_RADIUS, height=0.04, color=colour,
            wxyz=_yaw(0.0), position=(0.0, 0.0, Z_ROBOT), cast_shadow=False,
        )  # fmt: skip
        if on_click is not None:
            self.disc.on_click(lambda _e: on_click())
        self.tick = scene.add_box(
            f"{name}/disc/tick", color=(255, 255, 255), dimensions=(ROBOT_RADIUS, 0.035, 0.01),
            position=(ROBOT_RADIUS / 2.0, 0.0, 0.025), cast_shadow=False,
        )  # fmt: skip
        self.ring = scene.add_mesh_simple(
            f"{name}/ring", *_ring(ROBOT_RADIUS + 0.03, ROBOT_RADIUS + 0.075),
            color=(255, 255, 0), side="double", visible=False, cast_shadow=False,
        )  # fmt: skip
        self.number = scene.add_label(
            f"{name}/number", "", position=(0.0, 0.0, 0.08), anchor="center-center",
            font_screen_scale=1.1,
        )  # fmt: skip
        # Sized in field units, so how much of the field a caption covers is known.
        self.caption = scene.add_label(
            f"{name}/caption", "", position=(0.0, -ROBOT_RADIUS - 0.04, 0.08),
            anchor="top-center", font_size_mode="scene", font_scene_height=CAPTION_HEIGHT,
        )  # fmt: skip
        self.placement: Placement | None = None

    def set(self, look: RobotLook) -> None:
        old = self._look
        if old == look:
            return
        if old is None or old.visible != look.visible:
            self.frame.visible = look.visible
        if old is None or (old.x, old.y) != (look.x, look.y):
            self.frame.position = (look.x, look.y, 0.0)
        if old is None or old.heading != look.heading:
            self.disc.wxyz = _yaw(look.heading)
        if old is None or old.colour != look.colour:
            self.disc.color = look.colour
        if old is None or old.ring != look.ring:
            self.ring.visible = look.ring is not None
            if look.ring is not None:
                self.ring.color = look.ring
        if old is None or old.number != look.number:
            self.number.text = str(look.number)
        self._look = look

    def place_caption(self, p: Placement) -> None:
        old = self.placement
        if old == p:
            return
        if old is None or old.text != p.text:
            self.caption.text = p.text
            self.caption.visible = bool(p.text)
        if old is None or old.offset != p.offset:
            self.caption.position = (p.offset[0], p.offset[1], 0.08)
        if old is None or old.anchor != p.anchor:
            self.caption.anchor = p.anchor  # type: ignore[assignment]
        self.placement = p

    def hide(self) -> None:
        if self._look is not None and self._look.visible:
            self.frame.visible = False
            self._look = RobotLook(**{**self._look.__dict__, "visible": False})

    def remove(self) -> None:
        self.frame.remove()


def _ring(r_in: float, r_out: float, n: int = 40) -> tuple[np.ndarray, np.ndarray]:
    t = np.linspace(0.0, 2.0 * math.pi, n, endpoint=False)
    inner = np.stack([r_in * np.cos(t), r_in * np.sin(t), np.full(n, Z_ROBOT)], axis=1)
    outer = np.stack([r_out * np.cos(t), r_out * np.sin(t), np.full(n, Z_ROBOT)], axis=1)
    faces = []
    for i in range(n):
        j = (i + 1) % n
        faces += [(i, n + i, n + j), (i, n + j, j)]
    return np.concatenate([inner, outer]).astype(np.float32), np.array(faces, dtype=np.uint32)


def carpet_box(field: FieldGeometry) -> Box:
    c = field.carpet
    return Box(c.x_min, c.y_min, c.x_max, c.y_max)


class RobotPool:
    """As many markers as there are robots to draw, made on demand and hidden when unused."""

    def __init__(
        self,
        scene: viser.SceneApi,
        prefix: str,
        on_click: Callable[[int], None] | None = None,
    ) -> None:
        self._scene = scene
        self._prefix = prefix
        self._on_click = on_click  # told which robot (its place in ``show``'s list) was clicked
        self.markers: list[RobotMarker] = []
        self.area: Box | None = None  # where captions must stay (the views set the carpet)

    def show(self, looks: list[RobotLook]) -> None:
        while len(self.markers) < len(looks):
            i = len(self.markers)
            click = None if self._on_click is None else (lambda i=i: self._on_click(i))
            self.markers.append(RobotMarker(self._scene, f"{self._prefix}/r{i}", on_click=click))
        for marker, look in zip(self.markers, looks, strict=False):
            marker.set(look)
        shown = [(m, look) for m, look in zip(self.markers, looks, strict=False) if look.visible]
        ringed = next((k for k, (_, look) in enumerate(shown) if look.ring is not None), None)
        placements = place(
            [(look.x, look.y) for _, look in shown],
            [look.caption for _, look in shown],
            ROBOT_RADIUS,
            first=ringed,
            previous=[m.placement.spot if m.placement else None for m, _ in shown],
            area=self.area,
        )
        for (marker, _), p in zip(shown, placements, strict=True):
            marker.place_caption(p)
        for marker in self.markers[len(looks) :]:
            marker.hide()

    def hide(self) -> None:
        for marker in self.markers:
            marker.hide()


class BallMarker:
    def __init__(self, scene: viser.SceneApi, name: str, diameter: float) -> None:
        self.handle = scene.add_icosphere(
            name, radius=max(diameter / 2.0, 0.08), color=BALL, position=(0.0, 0.0, Z_BALL),
            subdivisions=2, cast_shadow=False,
        )  # fmt: skip
        self._xy: tuple[float, float] | None = None
        self._visible = True

    def set(self, x: float, y: float) -> None:
        if not self._visible:
            self.handle.visible = True
            self._visible = True
        if self._xy != (x, y):
            self.handle.position = (x, y, Z_BALL)
            self._xy = (x, y)

    def hide(self) -> None:
        if self._visible:
            self.handle.visible = False
            self._visible = False
