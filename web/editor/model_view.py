"""The selected sub-role's position model, drawn on the field with handles to drag.

- ``point``: one handle, the point.
- ``ball_offset``: a handle at ball + offset (drag it to set the offset), the clipping box with
  a handle on its min and max corners; an x-line or y-line is drawn as a line with a handle
  on each end, a point as one handle. A ring marks the clipped target.
- ``samples``: every sample's ball (orange) joined to where the sub-role stands for it
  (a handle: drag to move it), the Delaunay triangulation of the ball positions (violet
  dashes, unlike any field line; mirror images fainter), and a robot handle at the position for the preview ball: drag it where it
  belongs and Record stores the sample.
- ``path``: the waypoints as handles and the path through them.
- ``mirror``: the target only; the original is where to edit it.

Handle drags become editor edits, one undo step per drag.
"""

from __future__ import annotations

import threading
from collections.abc import Callable, MutableMapping
from typing import Any

import numpy as np
import viser

from playbook.evaluate import target_for
from playbook.model import Playbook, Slot
from playbook.positions import POSITION_TYPES, Sample, Samples, triangulate
from web.editor import document as docs
from web.editor.drag import Dragger, MoveHandler
from web.editor.handles import HandleSet
from web.editor.notes import Notes
from web.editor.preview import PreviewView
from web.editor.quick import patch_position
from web.editor.state import EditorState
from web.markup import plain
from web.typed import Bound, PairBox

Point = tuple[float, float]
EDIT = (225, 30, 200)  # magenta: what a drag changes
CORNER = (0, 190, 230)
SAMPLE_BALL = (255, 150, 30)
# Violet and dashed: the field's own lines are white and solid, a guide must not pass for one.
TRIANGULATION = (175, 120, 255)
DASH, DASH_GAP = 0.08, 0.06  # m
Z_GUIDE = 0.012
TYPES = tuple(POSITION_TYPES)  # the library's table, in its order


def _segments(pairs: list[tuple[Point, Point]], z: float = Z_GUIDE) -> np.ndarray:
    return np.array(
        [[(a[0], a[1], z), (b[0], b[1], z)] for a, b in pairs], dtype=np.float32
    ).reshape(-1, 2, 3)


def box_outline(lo: Point, hi: Point) -> list[tuple[Point, Point]]:
    (x0, y0), (x1, y1) = lo, hi
    if x0 == x1 and y0 == y1:
        return []
    if x0 == x1 or y0 == y1:
        return [(lo, hi)]
    return [((x0, y0), (x1, y0)), ((x1, y0), (x1, y1)), ((x1, y1), (x0, y1)), ((x0, y1), (x0, y0))]


def dashed(
    pairs: list[tuple[Point, Point]], dash: float = DASH, gap: float = DASH_GAP
) -> list[tuple[Point, Point]]:
    """Each segment cut into dashes ``dash`` long with ``gap`` between them."""
    out = []
    for a, b in pairs:
        length = float(np.hypot(b[0] - a[0], b[1] - a[1]))
        if length <= dash:
            out.append((a, b))
            continue
        ux, uy = (b[0] - a[0]) / length, (b[1] - a[1]) / length
        s = 0.0
        while s < length:
            e = min(s + dash, length)
            out.append(((a[0] + ux * s, a[1] + uy * s), (a[0] + ux * e, a[1] + uy * e)))
            s = e + gap
    return out


def triangulation_edges(balls: list[Point]) -> list[tuple[Point, Point]]:
    """Every edge of the Delaunay triangles of the ball positions (or of the chain, when
    they are collinear), each once."""
    if len(balls) < 2:
        return []
    tri = triangulate(tuple(balls))
    edges: set[tuple[int, int]] = set(tri.edges)
    for a, b, c in tri.triangles:
        edges |= {tuple(sorted(e)) for e in ((a, b), (b, c), (a, c))}  # type: ignore[misc]
    return [(balls[i], balls[j]) for i, j in sorted(edges)]


def team_samples_hint(name: str, plan: Any) -> str:
    """What to do instead of making one sub-role team_samples: its places are a formation's
    whole-team samples, made all robots at once in the Team samples folder."""
    formation = f"formation {plan.formation}" if plan is not None else "the previewed formation"
    return (
        f"{name}: team_samples places come from a formation's whole-team samples, every robot "
        f"at once: open Edit > Team samples (under Sub-role) and press Start team samples from "
        f"the preview, which makes each field robot of {formation} team_samples where it "
        "stands (if it has team samples already, drag the magenta robots and Record team "
        "sample there)"
    )


class ModelView:
    def __init__(
        self,
        server: viser.ViserServer,
        gui: viser.GuiApi,
        state: EditorState,
        preview: PreviewView,
        dragger: Dragger,
        notes: Notes | None = None,
    ) -> None:
        self._server = server
        self._scene = server.scene
        self.state = state
        self.preview = preview
        self._lock = threading.RLock()
        self.handles = HandleSet(server.scene, dragger, "/edit/handles")
        self.pending: tuple[str, Point, Point] | None = None  # (sub-role, ball, where) not recorded
        self._drags = 0
        self._guides: dict[str, viser.SceneNodeHandle] = {}

        self.summary = gui.add_markdown("")
        self.kind = gui.add_dropdown("Position type", TYPES, initial_value="point")
        self.kind.on_update(lambda e: e.client is not None and self._change_type())
        self.variant = gui.add_dropdown(
            "Box variant", docs.BALL_OFFSET_VARIANTS, initial_value="box"
        )
        self.variant.on_update(lambda e: e.client is not None and self._change_variant())
        self.value = PairBox(gui, "Point / offset (m)", self._value_bounds, self._typed_value)
        self.sample = gui.add_dropdown("Sample", ("",), initial_value="")
        self.sample_actions = gui.add_button_group(
            "Samples", ("Record", "Replace", "Delete", "Go to")
        )
        self.sample_actions.on_click(lambda e: self._sample_action(e.target.value))
        self.mirror = gui.add_checkbox("Mirror in y", initial_value=False)
        self.mirror.on_update(lambda e: e.client is not None and self._toggle_mirror())
        if notes is not None:
            notes.add(gui, "position")
        self.refresh()

    def _edit(self, label: str, change: Callable[[Any], Any], **how: Any) -> bool:
        """An edit whose refusal is shown under this part of the panel."""
        return self.state.edit(label, change, place="position", **how)

    # --- the model being edited ------------------------------------------------------------

    @property
    def sub_role(self) -> str | None:
        return self.state.selection.sub_role

    def _position(self) -> MutableMapping | None:
        name = self.sub_role
        if name is None:
            return None
        try:
            return docs.position(self.state.document, name)
        except docs.EditError:
            return None

    def _ball(self) -> Point:
        return self.preview.settings.ball

    def _target(self, pb: Playbook, name: str) -> Point | None:
        """Where the sub-role stands for the preview ball, as ``evaluate`` computes it (a
        slot pinned to the sub-role; the role's name does not enter the position)."""
        if name not in pb.sub_roles:
            return None
        t = target_for(
            pb, Slot(self.state.selection.role or "", name), self.preview.settings.situation()
        )
        return (t.x, t.y)

    # --- edits from handles ----------------------------------------------------------------

    def _drag(self, name: str, label: str, apply: Callable[[Any, Point], None]) -> MoveHandler:
        def on_move(phase: str, xy: Point) -> None:
            with self._lock:
                if phase == "start":
                    self._drags += 1
                gesture = f"drag#{self._drags}"
            self._edit(
                label, lambda d: apply(d, xy), gesture=gesture,
                quick=lambda pb, d: patch_position(pb, d, name),
            )  # fmt: skip
            if phase == "end":
                self.state.end_gesture()

        return on_move

    def _pending_move(self, name: str) -> MoveHandler:
        def on_move(phase: str, xy: Point) -> None:
            with self._lock:
                self.pending = (name, self._ball(), (round(xy[0], 3), round(xy[1], 3)))
            self.refresh()

        return on_move

    def _change_type(self) -> None:
        name, kind = self.sub_role, self.kind.value
        if name is not None and kind == "team_samples":
            self.state.say(team_samples_hint(name, self.preview.plan), "position")
            self.refresh()
            return
        if name is None or kind not in docs.NEW_POSITION_TYPES:
            self.state.say(
                f"a sub-role can be made a {', '.join(docs.NEW_POSITION_TYPES)} here", "position"
            )
            self.refresh()
            return
        at = self._target(self.state.playbook, name) or (0.0, 0.0)
        if kind == "ball_offset":
            ball = self._ball()
            at = (at[0] - ball[0], at[1] - ball[1])
        self._edit(f"{name}: make {kind}", lambda d: docs.set_position_type(d, name, kind, at))

    def _change_variant(self) -> None:
        name, variant = self.sub_role, self.variant.value
        if name is not None:
            self._edit(f"{name}: make {variant}", lambda d: docs.set_variant(d, name, variant))

    def _value_bounds(self) -> tuple[Bound, Bound]:
        """A point stays on the field; an offset reaches at most a field's length or width
        from the ball (as far as a drag takes it)."""
        f = self.state.playbook.field
        pos = self._position()
        if pos is not None and pos.get("type") == "ball_offset":
            return Bound(-f.length, f.length), Bound(-f.width, f.width)
        b = f.bounds
        return Bound(b.x_min, b.x_max), Bound(b.y_min, b.y_max)

    def _typed_value(self, xy: Point) -> None:
        name, pos = self.sub_role, self._position()
        if name is None or pos is None:
            raise ValueError("no point or offset is selected")
        if pos.get("type") == "point":
            done = self._edit(f"{name}: move", lambda d: docs.set_point(d, name, xy))
        elif pos.get("type") == "ball_offset":
            done = self._edit(f"{name}: offset", lambda d: docs.set_offset(d, name, xy))
        else:
            raise ValueError(f"{name} is a {pos.get('type')} position: drag its handles")
        if not done:
            raise ValueError(self.state.message)

    def _toggle_mirror(self) -> None:
        name, on = self.sub_role, bool(self.mirror.value)
        if name is not None:
            self._edit(
                f"{name}: mirror {'on' if on else 'off'}", lambda d: docs.set_mirror_y(d, name, on)
            )

    def _selected_sample(self) -> int | None:
        text = self.sample.value
        return int(text.split(":", 1)[0]) if text and text[0].isdigit() else None

    def _sample_action(self, action: str) -> None:
        name = self.sub_role
        if name is None:
            return
        ball = self._ball()
        pb = self.state.playbook
        with self._lock:
            pending = self.pending
        if pending is not None and pending[0] == name and pending[1] == ball:
            where = pending[2]
        else:
            where = self._target(pb, name) or ball
        index = self._selected_sample()
        if action == "Record":
            ok = self._edit(
                f"{name}: record sample", lambda d: docs.record_sample(d, name, ball, where)
            )
        elif index is None:
            self.state.say("pick a sample first", "position")
            return
        elif action == "Replace":
            ok = self._edit(
                f"{name}: replace sample {index}",
                lambda d: docs.replace_sample(d, name, index, ball, where),
            )
        elif action == "Delete":
            ok = self._edit(
                f"{name}: delete sample {index}", lambda d: docs.delete_sample(d, name, index)
            )
        else:  # Go to: put the preview ball on the sample's ball
            sample_ball = docs.samples(self.state.document, name)[index][0]
            self.preview.update(ball=sample_ball)
            return
        if ok:
            with self._lock:
                self.pending = None
            self.refresh()

    # --- drawing ---------------------------------------------------------------------------

    def _lines(
        self,
        key: str,
        pairs: list[tuple[Point, Point]],
        colour: tuple[int, int, int],
        thickness: float = 0.02,
    ) -> None:
        old = self._guides.pop(key, None)
        if not pairs:
            if old is not None:
                old.remove()
            return
        self._guides[key] = self._scene.add_line_segments(
            f"/edit/guides/{key}", _segments(pairs), colour, thickness=thickness
        )

    def _ring(self, key: str, xy: Point | None, colour: tuple[int, int, int]) -> None:
        old = self._guides.get(key)
        if xy is None:
            if old is not None:
                self._guides.pop(key).remove()
            return
        if old is None:
            t = np.linspace(0.0, 2.0 * np.pi, 33)
            pts = np.stack([0.2 * np.cos(t), 0.2 * np.sin(t), np.full(33, Z_GUIDE)], axis=1)
            segs = np.stack([pts[:-1], pts[1:]], axis=1).astype(np.float32)
            old = self._scene.add_line_segments(
                f"/edit/guides/{key}", segs, colour, thickness=0.025
            )
            self._guides[key] = old
        old.position = (xy[0], xy[1], 0.0)

    def clear(self) -> None:
        with self._lock:
            self.handles.clear()
            for key in list(self._guides):
                self._guides.pop(key).remove()

    def refresh(self) -> None:
        with self.state.lock, self._lock, self._server.atomic():
            self.handles.begin()
            drawn: set[str] = set()
            name = self.sub_role
            pos = self._position()
            pb = self.state.playbook
            kind = pos.get("type") if pos is not None else None
            target = self._target(pb, name) if name is not None else None
            try:
                if name is not None and pos is not None:
                    drawn = self._draw(name, pos, kind)
            except (docs.EditError, KeyError, TypeError, ValueError, IndexError):
                drawn = set()  # a half-edited document: draw what we can next time
            self.handles.end()
            for key in [k for k in self._guides if k not in drawn and k != "target"]:
                self._guides.pop(key).remove()
            self._ring("target", target, (255, 255, 0))
            self._sync_controls(name, pos, kind)

    def _draw(self, name: str, pos: MutableMapping, kind: Any) -> set[str]:
        """The handles and guides of sub-role ``name``'s position, by its type; returns the
        guides drawn."""
        drawer = _DRAWERS.get(kind)
        return set() if drawer is None else drawer(self, name, pos, self._ball())

    def _draw_point(self, name: str, pos: MutableMapping, ball: Point) -> set[str]:
        """A fixed point: one handle."""
        drawn: set[str] = set()
        at = docs.pair(pos["at"])
        self.handles.put(
            "point",
            at,
            self._drag(name, f"{name}: move", lambda d, xy: docs.set_point(d, name, xy)),
            colour=EDIT,
        )
        return drawn

    def _draw_ball_offset(self, name: str, pos: MutableMapping, ball: Point) -> set[str]:
        """A ball offset: its handle, and the box it is kept in with its corners."""
        doc = self.state.document
        drawn: set[str] = set()
        off = docs.pair(pos.get("offset", (0.0, 0.0)))
        handle = (ball[0] + off[0], ball[1] + off[1])
        self.handles.put(
            "offset", handle,
            self._drag(name, f"{name}: offset", lambda d, xy: docs.set_offset(d, name, (xy[0] - ball[0], xy[1] - ball[1]))),
            colour=EDIT,
        )  # fmt: skip
        self._lines("offset", [(ball, handle)], EDIT, 0.015)
        lo, hi = docs.limits(doc, name)
        self._lines("box", box_outline(lo, hi), CORNER)
        drawn |= {"offset", "box"}
        self.handles.put(
            "min",
            lo,
            self._drag(
                name, f"{name}: min corner", lambda d, xy: docs.set_limit(d, name, "min", xy)
            ),
            colour=CORNER,
            shape="square",
            size=0.06,
        )
        if lo != hi:
            self.handles.put(
                "max",
                hi,
                self._drag(
                    name,
                    f"{name}: max corner",
                    lambda d, xy: docs.set_limit(d, name, "max", xy),
                ),
                colour=CORNER,
                shape="square",
                size=0.06,
            )
        return drawn

    def _draw_samples(self, name: str, pos: MutableMapping, ball: Point) -> set[str]:
        """Samples: a handle per sample, the triangulation, the robot to place."""
        doc = self.state.document
        drawn: set[str] = set()
        written = docs.samples(doc, name)
        for i, (b, at) in enumerate(written):
            self.handles.put(
                f"sample{i}", at,
                self._drag(name, f"{name}: move sample {i}", lambda d, xy, i=i: docs.move_sample(d, name, i, xy)),
                colour=EDIT, size=0.06,
            )  # fmt: skip
            # Sample balls are shown, not dragged: move the preview ball and Replace.
            self.handles.put(f"ball{i}", b, None, colour=SAMPLE_BALL, size=0.045)
        model = Samples(tuple(Sample(b, a) for b, a in written), bool(pos.get("mirror_y", False)))
        balls = [s.ball for s in model.effective]
        mirrored = [(s.ball, s.target) for s in model.effective[len(written) :]]
        self._lines("triangulation", dashed(triangulation_edges(balls)), TRIANGULATION, 0.012)
        self._lines("samples", [(b, a) for b, a in written], SAMPLE_BALL, 0.012)
        self._lines("mirrored", [(b, a) for b, a in mirrored], (150, 150, 150), 0.008)
        drawn |= {"triangulation", "samples", "mirrored"}
        with self._lock:
            pending = self.pending
        target = self._target(self.state.playbook, name)
        if pending is not None and pending[0] == name and pending[1] == ball:
            robot = pending[2]
        else:
            robot = target or ball
        self.handles.put("robot", robot, self._pending_move(name), colour=(220, 40, 40), size=0.14)
        return drawn

    def _draw_path(self, name: str, pos: MutableMapping, ball: Point) -> set[str]:
        """A path: a handle per waypoint and the lines between them."""
        drawn: set[str] = set()
        wps = [docs.pair(w) for w in pos.get("waypoints", [])]
        for i, w in enumerate(wps):
            self.handles.put(
                f"wp{i}", w,
                self._drag(name, f"{name}: move waypoint {i}", lambda d, xy, i=i: docs.move_waypoint(d, name, i, xy)),
                colour=EDIT, size=0.07,
            )  # fmt: skip
        closed = bool(pos.get("closed", True))
        pairs = list(zip(wps, wps[1:], strict=False)) + (
            [(wps[-1], wps[0])] if closed and len(wps) > 2 else []
        )
        self._lines("path", pairs, EDIT, 0.015)
        drawn.add("path")
        return drawn

    def _sync_controls(self, name: str | None, pos: MutableMapping | None, kind: Any) -> None:
        self.summary.content = _summary(name, pos)
        has = pos is not None
        if has and kind in TYPES:
            self.kind.value = kind
        self.kind.visible = has
        self.variant.visible = kind == "ball_offset"
        sampled = kind == "samples"
        self.sample.visible = self.sample_actions.visible = self.mirror.visible = sampled
        if not has:
            self.value.visible = False
            return
        if kind == "ball_offset" and name is not None:
            lo, hi = docs.limits(self.state.document, name)
            fixed_x, fixed_y = lo[0] == hi[0], lo[1] == hi[1]
            self.variant.value = {
                (True, True): "point",
                (True, False): "x_line",
                (False, True): "y_line",
            }.get((fixed_x, fixed_y), "box")
        if kind in ("point", "ball_offset"):
            value = docs.pair(pos["at"] if kind == "point" else pos.get("offset", (0.0, 0.0)))
            self.value.show(value)
        # Shown after its value is written: messages reach the page in order, so a box that
        # appears already holds its value, and typing into it is never overwritten.
        self.value.visible = kind in ("point", "ball_offset")
        if sampled and name is not None:
            labels = tuple(
                f"{i}: ball ({b[0]:.2f}, {b[1]:.2f}) -> ({a[0]:.2f}, {a[1]:.2f})"
                for i, (b, a) in enumerate(docs.samples(self.state.document, name))
            ) or ("",)
            if tuple(self.sample.options) != labels:
                current = self._selected_sample()
                self.sample.options = labels
                if current is not None and current < len(labels) and labels[0]:
                    self.sample.value = labels[current]
            self.mirror.value = bool(pos.get("mirror_y", False))


HELP = {
    "point": "drag the magenta handle.",
    "ball_offset": "drag the magenta handle for the offset from the ball, the blue corners "
    "for the box (an x-line or y-line has a handle at each end).",
    "samples": "move the ball, drag the red robot where it belongs and press **Record**; "
    "magenta handles move a recorded sample.",
    "path": "drag the waypoints.",
    "mirror": "the mirror image of another sub-role; edit that one.",
}


def _summary(name: str | None, pos: MutableMapping | None) -> str:
    if name is None:
        return "Select a sub-role to edit its position."
    if pos is None:
        return f"**{plain(name)}** has no position."
    kind = pos.get("type")
    extra = ""
    if kind == "samples":
        extra = f", {len(pos.get('samples') or [])} samples" + (
            ", mirrored in y" if pos.get("mirror_y") else ""
        )
    if kind == "mirror":
        extra = f" of {plain(pos.get('of'))}"
    return f"**{plain(name)}**: {plain(kind)}{extra}. {HELP.get(str(kind), '')}"


# One drawer per position type (the sub-role's ``type``).
_DRAWERS = {
    "point": ModelView._draw_point,
    "ball_offset": ModelView._draw_ball_offset,
    "samples": ModelView._draw_samples,
    "path": ModelView._draw_path,
}
