"""The field drawn to scale from a playbook's geometry, seen from straight above.

Markings are flat meshes as wide as the real lines (5 cm), not screen-space lines, so the
picture is to scale at any zoom. The camera is held top-down: its up direction is +y, so the
field frame reads as on paper (+x to the right, +y up the screen); a registered rect-select
keeps left-drag from orbiting, and a camera that was tilted anyway (keyboard, touch) is put
back. Pan (right-drag) and zoom (wheel) stay free.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import viser

from playbook.field import FieldGeometry, Rect

Segment = tuple[float, float, float, float]

CARPET = (38, 128, 54)
LINE = (245, 245, 245)
OWN_GOAL = (70, 130, 230)  # blue, as the 2008 field's goals were coloured
OPPONENT_GOAL = (235, 200, 40)  # yellow
Z_CARPET = 0.0
Z_LINES = 0.002


@dataclass(frozen=True)
class Markings:
    """The field's line work, in the field frame: straight lines as centre segments, circles
    as (x, y, radius), crosses (penalty and centre marks) as centre points."""

    segments: tuple[Segment, ...]
    circles: tuple[tuple[float, float, float], ...]
    marks: tuple[tuple[float, float], ...]


def _rect_sides(r: Rect, open_side: float | None = None) -> list[Segment]:
    """The sides of a rectangle, leaving out the one at x == open_side (a box's side on the
    goal line is the goal line itself)."""
    sides = [
        (r.x_min, r.y_min, r.x_max, r.y_min),
        (r.x_min, r.y_max, r.x_max, r.y_max),
        (r.x_min, r.y_min, r.x_min, r.y_max),
        (r.x_max, r.y_min, r.x_max, r.y_max),
    ]
    return [s for s in sides if not (s[0] == s[2] == open_side)]


def markings(field: FieldGeometry) -> Markings:
    hl, hw = field.half_length, field.half_width
    segs: list[Segment] = _rect_sides(field.bounds)
    segs.append((0.0, -hw, 0.0, hw))
    boxes = {"own_goal_box": -hl, "opponent_goal_box": hl}
    # The 2008 field's penalty area is its goal box; draw the same rectangle once.
    if field.region("own_penalty_area") != field.region("own_goal_box"):
        boxes |= {"own_penalty_area": -hl, "opponent_penalty_area": hl}
    for region, goal_line in boxes.items():
        segs += _rect_sides(field.region(region), open_side=goal_line)
    marks = (
        (0.0, 0.0),
        (-hl + field.penalty_mark_distance, 0.0),
        (hl - field.penalty_mark_distance, 0.0),
    )
    return Markings(tuple(segs), ((0.0, 0.0, field.centre_circle_diameter / 2.0),), marks)


def strip_mesh(
    segments: tuple[Segment, ...], width: float, z: float
) -> tuple[np.ndarray, np.ndarray]:
    """Each segment as a rectangle ``width`` wide, its ends extended by half the width so
    corners close."""
    verts, faces = [], []
    for x0, y0, x1, y1 in segments:
        d = np.array([x1 - x0, y1 - y0], dtype=float)
        d /= max(float(np.hypot(*d)), 1e-12)
        n = np.array([-d[1], d[0]]) * width / 2.0
        a = np.array([x0, y0]) - d * width / 2.0
        b = np.array([x1, y1]) + d * width / 2.0
        k = len(verts)
        verts += [(*(a - n), z), (*(b - n), z), (*(b + n), z), (*(a + n), z)]
        faces += [(k, k + 1, k + 2), (k, k + 2, k + 3)]
    return np.array(verts, dtype=np.float32).reshape(-1, 3), np.array(
        faces, dtype=np.uint32
    ).reshape(-1, 3)


def ring_mesh(
    cx: float, cy: float, radius: float, width: float, z: float, n: int = 96
) -> tuple[np.ndarray, np.ndarray]:
    t = np.linspace(0.0, 2.0 * math.pi, n, endpoint=False)
    r_in, r_out = radius - width / 2.0, radius + width / 2.0
    inner = np.stack([cx + r_in * np.cos(t), cy + r_in * np.sin(t), np.full(n, z)], axis=1)
    outer = np.stack([cx + r_out * np.cos(t), cy + r_out * np.sin(t), np.full(n, z)], axis=1)
    verts = np.concatenate([inner, outer]).astype(np.float32)
    faces = []
    for i in range(n):
        j = (i + 1) % n
        faces += [(i, n + i, n + j), (i, n + j, j)]
    return verts, np.array(faces, dtype=np.uint32)


def cross_segments(marks: tuple[tuple[float, float], ...], size: float) -> tuple[Segment, ...]:
    h = size / 2.0
    out: list[Segment] = []
    for x, y in marks:
        out += [(x - h, y, x + h, y), (x, y - h, x, y + h)]
    return tuple(out)


def _merge(*meshes: tuple[np.ndarray, np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    verts, faces, k = [], [], 0
    for v, f in meshes:
        verts.append(v)
        faces.append(f + k)
        k += len(v)
    return np.concatenate(verts), np.concatenate(faces)


def goal_segments(field: FieldGeometry, side: int) -> tuple[Segment, ...]:
    """The goal frame behind the goal line, seen from above: two side bars and the back."""
    x = side * field.half_length
    back = x + side * field.goal_depth
    y = field.goal_width / 2.0 + field.goal_post_diameter / 2.0
    return ((x, y, back, y), (x, -y, back, -y), (back, -y, back, y))


def flat_quad(r: Rect, z: float) -> tuple[np.ndarray, np.ndarray]:
    verts = np.array(
        [
            (r.x_min, r.y_min, z),
            (r.x_max, r.y_min, z),
            (r.x_max, r.y_max, z),
            (r.x_min, r.y_max, z),
        ],
        dtype=np.float32,
    )
    return verts, np.array([(0, 1, 2), (0, 2, 3)], dtype=np.uint32)


def fit_distance(field: FieldGeometry, fov: float, aspect: float, margin: float = 1.08) -> float:
    """Camera height at which the whole carpet fits a view of vertical ``fov`` and
    ``aspect`` (width / height)."""
    c = field.carpet
    need_h = max(c.y_max - c.y_min, (c.x_max - c.x_min) / max(aspect, 0.1)) * margin
    return need_h / (2.0 * math.tan(fov / 2.0))


class FieldView:
    """Draws the field under ``/field`` of a scene and keeps every client's camera above it."""

    FOV = math.radians(50.0)

    def __init__(self, server: viser.ViserServer, field: FieldGeometry) -> None:
        self.server = server
        self.field = field
        self._scene = server.scene
        server.scene.world_axes.visible = False
        # A top-down field under a light straight above shades evenly; the default
        # environment map paints reflections across it, so turn it off.
        server.scene.configure_environment_map(None)
        server.scene.configure_default_lights(enabled=True, cast_shadow=False)

        # Rect-select is registered only to keep left-drag from orbiting the camera.
        @server.scene.on_rect_select()
        def _(event: viser.SceneRectSelectEvent) -> None:
            pass

        self._fitted: set[int] = set()  # clients whose camera was fitted to their window
        self.draw(field)
        self._hold_initial_camera()
        server.on_client_connect(self._on_connect)

    def draw(self, field: FieldGeometry) -> None:
        self.field = field
        for client in self.server.get_clients().values():
            self.reset_camera(client)
        s = self._scene
        with self.server.atomic():
            v, f = flat_quad(field.carpet, Z_CARPET)
            s.add_mesh_simple("/field/carpet", v, f, color=CARPET, side="double",
                              cast_shadow=False, receive_shadow=False)  # fmt: skip
            m = markings(field)
            lw = field.line_width
            lines = _merge(
                strip_mesh(m.segments, lw, Z_LINES),
                strip_mesh(cross_segments(m.marks, 0.1), lw, Z_LINES),
                *(ring_mesh(x, y, r, lw, Z_LINES) for x, y, r in m.circles),
            )
            s.add_mesh_simple("/field/lines", *lines, color=LINE, side="double",
                              cast_shadow=False, receive_shadow=False)  # fmt: skip
            for side, colour, name in ((-1, OWN_GOAL, "own"), (1, OPPONENT_GOAL, "opponent")):
                v, f = strip_mesh(goal_segments(field, side), 0.06, Z_LINES * 2)
                s.add_mesh_simple(f"/field/goal_{name}", v, f, color=colour, side="double",
                                  cast_shadow=False, receive_shadow=False)  # fmt: skip
                for i, (px, py) in enumerate(field.goal_post_centres(side)):
                    s.add_cylinder(
                        f"/field/goal_{name}/post{i}", radius=field.goal_post_diameter / 2.0,
                        height=0.02, color=colour, wxyz=(1.0, 0.0, 0.0, 0.0),
                        position=(px, py, Z_LINES * 3), cast_shadow=False,
                    )  # fmt: skip
                s.add_label(
                    f"/field/goal_{name}/label",
                    "own goal" if side < 0 else "opponent goal",
                    position=(side * (field.half_length + field.goal_depth / 2.0),
                              field.goal_width / 2.0 + 0.35, 0.05),
                    anchor="center-center", font_screen_scale=0.8,
                )  # fmt: skip

    # --- camera ---------------------------------------------------------------------------

    def camera_pose(
        self, aspect: float
    ) -> tuple[tuple[float, float, float], tuple[float, float, float]]:
        h = fit_distance(self.field, self.FOV, aspect)
        return (0.0, 0.0, h), (0.0, 0.0, 0.0)

    def _hold_initial_camera(self) -> None:
        cam = self.server.initial_camera
        pos, look = self.camera_pose(1.6)
        cam.up = (0.0, 1.0, 0.0)
        cam.fov = self.FOV
        cam.look_at = look
        cam.position = pos

    def _on_connect(self, client: viser.ClientHandle) -> None:
        @client.camera.on_update
        def _(camera: viser.CameraHandle) -> None:
            self._keep_top_down(camera)

    def reset_camera(self, client: viser.ClientHandle) -> None:
        pos, look = self.camera_pose(client.camera.aspect or 1.6)
        with client.atomic():
            client.camera.look_at = look
            client.camera.position = pos

    def _keep_top_down(self, camera: viser.CameraHandle) -> None:
        up = np.asarray(camera.up_direction, dtype=float)
        if abs(up[1] - 1.0) > 1e-3:
            # The client reports its own default camera once before it applies the initial
            # one; that is not a tilt to undo.
            return
        pos = np.asarray(camera.position, dtype=float)
        look = np.asarray(camera.look_at, dtype=float)
        view = look - pos
        dist = float(np.linalg.norm(view))
        if dist < 1e-6:
            return
        client_id = camera.client.client_id
        if client_id not in self._fitted:
            # The initial camera assumed a window shape; fit the field to the real one.
            self._fitted.add(client_id)
            self.reset_camera(camera.client)
            return
        tilt = math.acos(min(1.0, max(-1.0, -view[2] / dist)))
        if tilt > math.radians(0.5):
            # Keep where the user panned to and how far they zoomed; undo only the tilt.
            with camera.client.atomic():
                camera.position = (float(look[0]), float(look[1]), dist)
                camera.look_at = (float(look[0]), float(look[1]), 0.0)
