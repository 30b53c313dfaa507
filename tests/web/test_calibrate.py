"""The colour calibration page: the session's clicks, soft colours, undo, files and views;
the command's errors; and the page in headless Chromium, clicked on its frame."""

from __future__ import annotations

import numpy as np
import pytest
from browser_kit import WAIT_MS, screenshot, wait_for
from PIL import Image

from agent.vision.colors import Color
from agent.vision.table import ColorTable
from web.calibrate.app import CalibrateApp
from web.calibrate.session import VIEWS, CalibrationSession
from web.commands.calibrate import main as calibrate


@pytest.fixture
def session() -> CalibrationSession:
    s = CalibrationSession(ColorTable.empty())
    s.render_frame(4)
    return s


def test_click_labels_the_grown_region_and_undo_takes_it_back(session):
    session.settings.colour = Color.GREEN
    row, col = 470, 320  # the carpet at the bottom of the frame
    assert session.click(col, row) > 0
    region = session.last_region
    assert region[row, col] and 1 < region.sum() <= np.pi * 8**2 + 1  # within the distance limit
    classes = session.calibrator.classify(session.yuv)
    assert (classes[region] == Color.GREEN).all()
    assert session.undo()
    assert (session.calibrator.classify(session.yuv) == 0).all()
    assert not session.undo()


def test_a_conflicting_click_makes_the_soft_colour(session):
    session.settings.colour = Color.BLUE
    session.click(320, 470)
    session.settings.colour = Color.GREEN
    session.click(320, 470)
    classes = session.calibrator.classify(session.yuv)[session.last_region]
    assert (classes == Color.BLUE_GREEN).all()


def test_views_and_files(session, tmp_path):
    for view in VIEWS:
        session.settings.view = view
        img = session.image()
        assert img.shape == (480, 640, 3) and img.dtype == np.uint8
    session.settings.colour = Color.ORANGE
    session.click(320, 470)
    path = tmp_path / "table.npz"
    session.save_table(path)
    other = CalibrationSession(ColorTable.empty())
    other.load_table(path)
    assert np.array_equal(other.calibrator.table.data, session.calibrator.table.data)
    frame = tmp_path / "frame.npz"
    session.save_frame(frame)
    other.load_frame(frame)
    assert np.array_equal(other.frame, session.frame)


def test_page_reports_bad_files_instead_of_failing(session, tmp_path):
    app = CalibrateApp(session, port=0)
    try:
        assert app.server.get_host() == "127.0.0.1"
        app.frame_path.value = str(tmp_path / "missing.npz")
        app._do(session.load_frame, app._path(app.frame_path))
        assert "error" in app.status.content and "missing.npz" in app.status.content
        # The pixel under a click ray straight down at the image's centre, and its corners.
        assert app.pixel_of((0.0, 0.0, 5.0), (0.0, 0.0, -1.0)) == (320, 240)
        assert app.pixel_of((-3.199, 2.399, 5.0), (0.0, 0.0, -1.0)) == (0, 0)
        assert app.pixel_of((9.0, 0.0, 5.0), (0.0, 0.0, -1.0)) is None
    finally:
        app.stop()


def test_command_errors(tmp_path, capsys):
    (tmp_path / "bad.npz").write_bytes(b"x")
    assert calibrate(["--table", str(tmp_path / "bad.npz"), "--port", "0"]) == 1
    assert "bad.npz" in capsys.readouterr().err
    with pytest.raises(SystemExit) as e:
        calibrate(["--port", "70000"])
    assert e.value.code == 2


@pytest.mark.browser
def test_clicking_the_frame_in_the_browser_labels_it(browser):
    s = CalibrationSession(ColorTable.empty())
    s.render_frame(4)
    s.settings.colour = Color.GREEN
    app = CalibrateApp(s, port=0)
    page = browser.new_page()
    try:
        page.goto(app.url, timeout=WAIT_MS)
        page.get_by_text("Distance limit").wait_for(timeout=WAIT_MS)
        wait_for(lambda: app.server.get_clients(), what="the tab to connect")
        box = page.locator("canvas").first.bounding_box()
        # Below the centre of the view: the carpet near the frame's bottom.
        x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] * 0.85
        deadline_clicks = app.clicks

        def clicked():
            if app.clicks == deadline_clicks:
                page.mouse.click(x, y)
            return app.clicks > deadline_clicks

        wait_for(clicked, timeout=20, what="the click to reach the page's frame")
        assert "GREEN" in s.status
        col, row = (int(v) for v in s.status.split("at (")[1].split(")")[0].split(", "))
        assert abs(col - 320) < 40 and row > 300  # below the centre of the frame, in the middle
        assert (s.calibrator.classify(s.yuv)[row, col]) == Color.GREEN
        page.get_by_text("GREEN:").first.wait_for(timeout=WAIT_MS)
        page.mouse.move(2, 2)  # off the frame, which viser tints while hovered
        shot = Image.open(screenshot(page, "calibrate-after-click")).convert("RGB")
        # The frame is drawn the right way up: the carpet low in the view, not above it.
        r, g, b = shot.getpixel((int(x), int(y) - 60))  # beside the highlighted region
        assert g > r + 40 and g > b + 40
    finally:
        page.close()
        app.stop()


def test_a_saved_320x240_frame_is_clicked_in_its_own_pixels(tmp_path):
    from agent.commands.vision_frames import main as vision_frames

    assert vision_frames(["--out", str(tmp_path), "--frames", "1", "--size", "320x240"]) == 0
    s = CalibrationSession(ColorTable.empty())
    s.load_frame(tmp_path / "frame-00000.npz")
    app = CalibrateApp(s, port=0)
    try:
        assert s.size == (320, 240)
        assert app.pixel_of((0.0, 0.0, 5.0), (0.0, 0.0, -1.0)) == (160, 120)
        s.click(160, 230)
        assert s.last_region.shape == (240, 320)
    finally:
        app.stop()
