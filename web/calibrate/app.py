"""The ``playbook calibrate`` page: the frame as an image in a top-down scene, clicked to
label regions, with the colour, threshold, distance limit, view, frames and table files in
the panel. Serves on 127.0.0.1 unless told otherwise."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import viser

from agent.vision.colors import Color
from web.calibrate.session import VIEWS, CalibrationSession

SCALE = 100.0  # pixels per scene unit


class CalibrateApp:
    def __init__(self, session: CalibrationSession, *, host: str = "127.0.0.1", port: int = 8090):
        self.session = session
        self.server = viser.ViserServer(
            host=host, port=port, label="playbook calibrate", verbose=False
        )
        self.clicks = 0
        server, gui = self.server, self.server.gui
        server.scene.world_axes.visible = False
        server.scene.configure_environment_map(None)
        # The frame must show its own colours: no scene light may shade it.
        server.scene.configure_default_lights(enabled=False)
        gui.configure_theme(control_width="large", show_logo=False, show_share_button=False)
        gui.set_panel_label("playbook calibrate")
        w, h = session.size
        cam = server.initial_camera
        cam.up = (0.0, 1.0, 0.0)
        cam.fov = 0.8
        cam.look_at = (0.0, 0.0, 0.0)
        cam.position = (0.0, 0.0, 1.25 * (h / SCALE) / (2 * np.tan(0.4)))

        # Rect-select is registered only to keep left-drag from orbiting the camera.
        @server.scene.on_rect_select()
        def _(event: viser.SceneRectSelectEvent) -> None:
            pass

        self.status = gui.add_markdown("")
        self._panel(gui)
        self.refresh()

    @property
    def url(self) -> str:
        return f"http://{self.server.get_host()}:{self.server.get_port()}"

    def _panel(self, gui) -> None:
        s = self.session.settings
        names = [c.name for c in Color]
        self.colour = gui.add_dropdown("Colour", names, initial_value=s.colour.name)
        self.threshold = gui.add_slider("Threshold", 1, 80, 1, s.threshold)
        self.limit = gui.add_slider("Distance limit", 1, 30, 1, int(s.limit))
        self.view = gui.add_dropdown("View", VIEWS, initial_value=s.view)
        self.undo = gui.add_button("Undo")
        with gui.add_folder("Frame"):
            self.seed = gui.add_number("Seed", 1, step=1)
            self.render_btn = gui.add_button("Render frame")
            self.frame_path = gui.add_text("Frame file", "frame.npz")
            self.load_frame_btn = gui.add_button("Load frame")
            self.save_frame_btn = gui.add_button("Save frame")
        with gui.add_folder("Table"):
            self.table_path = gui.add_text("Table file", "colour-table.npz")
            self.save_btn = gui.add_button("Save table")
            self.load_btn = gui.add_button("Load table")

        self.colour.on_update(lambda _e: self._set(colour=Color[self.colour.value]))
        self.threshold.on_update(lambda _e: self._set(threshold=int(self.threshold.value)))
        self.limit.on_update(lambda _e: self._set(limit=float(self.limit.value)))
        self.view.on_update(lambda _e: self._set(view=self.view.value))
        self.undo.on_click(lambda _e: self._do(self.session.undo))
        self.render_btn.on_click(
            lambda _e: self._do(self.session.render_frame, int(self.seed.value))
        )
        self.load_frame_btn.on_click(
            lambda _e: self._do(self.session.load_frame, self._path(self.frame_path))
        )
        self.save_frame_btn.on_click(
            lambda _e: self._do(self.session.save_frame, self._path(self.frame_path))
        )
        self.save_btn.on_click(
            lambda _e: self._do(self.session.save_table, self._path(self.table_path))
        )
        self.load_btn.on_click(
            lambda _e: self._do(self.session.load_table, self._path(self.table_path))
        )

    @staticmethod
    def _path(widget) -> Path:
        return Path(widget.value).expanduser()

    def _set(self, **kw) -> None:
        for k, v in kw.items():
            setattr(self.session.settings, k, v)
        self.refresh()

    def _do(self, fn, *args) -> None:
        try:
            fn(*args)
        except (ValueError, OSError) as err:
            self.session.status = f"**error:** {err}"
        self.refresh()

    def refresh(self) -> None:
        img = self.session.image()
        h, w, _ = img.shape
        # viser lays an image's first row at -y; the frame's top belongs at the screen's top.
        handle = self.server.scene.add_image(
            "/frame",
            np.ascontiguousarray(img[::-1]),
            w / SCALE,
            h / SCALE,
            format="png",
            cast_shadow=False,
            receive_shadow=False,
        )
        handle.on_click(self._on_click)
        self.status.content = self.session.status

    def _on_click(self, event) -> None:
        pixel = self.pixel_of(event.ray_origin, event.ray_direction)
        if pixel is None:
            return
        self._do(self.session.click, *pixel)
        self.clicks += 1  # after the click is handled, so a waiter sees its result

    def pixel_of(self, origin, direction) -> tuple[int, int] | None:
        """The frame pixel (col, row) a click ray meets; the image lies in the plane z = 0,
        centred on the origin, its top toward +y."""
        o, d = np.asarray(origin, dtype=float), np.asarray(direction, dtype=float)
        if abs(d[2]) < 1e-9:
            return None
        t = -o[2] / d[2]
        x, y = o[0] + t * d[0], o[1] + t * d[1]
        w, h = self.session.size
        col = int(np.floor(x * SCALE + w / 2.0))
        row = int(np.floor(h / 2.0 - y * SCALE))
        if not (0 <= col < w and 0 <= row < h):
            return None
        return col, row

    def stop(self) -> None:
        self.server.stop()
