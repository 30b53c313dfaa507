"""The editor in headless Chromium: the page draws the field, a drag and Save change the YAML
file, the preview agrees with `playbook show`, the export download is `playbook export`'s
output, two tabs share edits, the live view plays a scenario and shows roles, and uploads of
a YAML playbook and of a HELIOS file reach the editor.

Drags are real mouse drags on the canvas: the camera is held straight above the field, so a
field point's place on the screen follows from the camera the tab reports.
"""

from __future__ import annotations

import io
import json
import math
import re
from collections.abc import Callable
from contextlib import redirect_stdout

import pytest
from browser_kit import (
    WAIT_MS,
    drawn,
    open_tab,
    pick_option,
    scene_has,
    screenshot,
    synced,
    tap,
    wait_for,
)
from PIL import Image

from playbook.cli import main as playbook
from playbook.io import load
from web.editor.preview import AUTO
from web.editor.state import Selection
from web.field_view import CARPET, LINE

pytestmark = pytest.mark.browser


def cli(*args: str) -> str:
    out = io.StringIO()
    with redirect_stdout(out):
        assert playbook(list(args)) == 0
    return out.getvalue()


def canvas_box(page) -> dict:
    return page.locator("canvas").first.bounding_box()


def to_screen(app, page, xy: tuple[float, float], z: float = 0.07) -> tuple[float, float]:
    """Where the field point (x, y) at height z appears in the page."""
    cam = app.server.get_clients()[page.client_id].camera
    box = canvas_box(page)
    px, py, pz = (float(v) for v in cam.position)
    metres_high = 2.0 * (pz - z) * math.tan(cam.fov / 2.0)
    ppm = box["height"] / metres_high
    return (
        box["x"] + box["width"] / 2.0 + (xy[0] - px) * ppm,
        box["y"] + box["height"] / 2.0 - (xy[1] - py) * ppm,
    )


def reach_px(app, page, radius: float, z: float = 0.07) -> float:
    """How far from a node's middle, in page pixels, a press still lands on a node of
    ``radius`` metres at height z."""
    a, b = to_screen(app, page, (0.0, 0.0), z), to_screen(app, page, (1.0, 0.0), z)
    return 0.8 * radius * (b[0] - a[0])


# The first of the node's middle and spots around it (within ``reach`` pixels) where the
# canvas itself is under the pointer: a robot's number or caption label (HTML over the
# canvas) sits on the middle of a handle where the robot stands on it (a point, the ball
# under the chaser), and a press on the label moves the camera instead of the node.
_FREE_SPOT = """([x, y, reach]) => {
    const spots = [[0, 0]];
    for (const f of [0.5, 1.0]) for (let k = 0; k < 8; k++) {
        const a = k * Math.PI / 4;
        spots.push([f * reach * Math.cos(a), f * reach * Math.sin(a)]);
    }
    const free = ([dx, dy]) => document.elementFromPoint(x + dx, y + dy)?.tagName === "CANVAS";
    return spots.find(free) ?? null;
}"""


def mouse_drag(
    page,
    start: tuple[float, float],
    end: tuple[float, float],
    settled: Callable[[], object],
    dragger=None,
    reach: float = 0.0,
) -> None:
    """A left drag from start to end. ``settled`` says when the server has seen the pointer
    at the end: the button is released only then, so no throttled update is cut off. With
    the editor's ``dragger`` (a drag of a node), it returns once the release is applied
    too, so what the test does next cannot overtake the drag's last edit. With ``reach``
    (``reach_px``) the press goes where no label covers the node, start and end shifted
    alike (the node keeps its offset from the pointer)."""
    if reach > 0:
        shift = page.evaluate(_FREE_SPOT, [start[0], start[1], reach])
        if shift is None:
            raise AssertionError(f"labels cover the node at {start} all round")
        start = (start[0] + shift[0], start[1] + shift[1])
        end = (end[0] + shift[0], end[1] + shift[1])
    started = dragger.started if dragger is not None else 0
    ended = dragger.ended if dragger is not None else 0
    page.mouse.move(*start)
    page.mouse.down()
    # Few steps: each pointer move waits for the software renderer. The first passes the
    # drag threshold, the last lands on the goal.
    page.mouse.move(
        start[0] + (end[0] - start[0]) * 0.25, start[1] + (end[1] - start[1]) * 0.25, steps=2
    )
    page.mouse.move(*end, steps=2)
    try:
        wait_for(settled, what="the drag to reach the server")
    except AssertionError as err:
        if dragger is not None:
            took = dragger.started > started
            raise AssertionError(
                f"{err} (the press {'took' if took else 'missed'} the node)"
            ) from None
        raise
    finally:
        page.mouse.up()
    if dragger is not None:
        wait_for(lambda: dragger.ended > ended, what="the drag's release to be applied")


def show_tab(page, name: str) -> None:
    """Chooses a tab of the panel (web.panel_tabs: a row of buttons)."""
    tap(page, page.get_by_role("button", name=name, exact=True))


def show_editor(app, page) -> None:
    """The editor on the field: the Edit tab unless Edit or Preview is open already."""
    if app.mode != "Editor":
        show_tab(page, "Edit")
    wait_for(lambda: app.mode == "Editor", what="the editor view")


def select(app, page, selection: Selection) -> None:
    """Selects from the server, as a script would, and waits until the page has what that
    sent (the panel's rows change), so the next click goes where the rows now are."""
    app.state.select(selection)
    synced(app, page)


def row(page, label: str):
    """A labelled row of viser's panel."""
    return page.locator(".mantine-Flex-root").filter(has=page.locator("label", has_text=label)).last


def _field_colours(shot, box) -> tuple[float, float, float]:
    """Shares of carpet green, line white and robot red in the canvas part of a screenshot."""
    img = Image.open(shot).convert("RGB")
    crop = img.crop(
        (int(box["x"]), int(box["y"]), int(box["x"] + box["width"]), int(box["y"] + box["height"]))
    )
    pixels = list(crop.resize((200, 170)).get_flattened_data())

    def near(c, ref, tol=40):
        return all(abs(a - b) <= tol for a, b in zip(c, ref, strict=True))

    green = sum(near(p, CARPET) for p in pixels) / len(pixels)
    white = sum(near(p, LINE, 25) for p in pixels) / len(pixels)
    red = sum(p[0] > 180 and p[1] < 80 and p[2] < 80 for p in pixels) / len(pixels)
    return green, white, red


def test_page_loads_and_draws_the_field_from_above(app, page):
    show_editor(app, page)
    show_tab(page, "Edit")
    text = page.locator("body").inner_text()
    for name in ("sWin", "Normal", "Kickoff", "Goalbox", "CHASER", "nbites2008.yaml"):
        assert name in text
    # Held top-down: looking straight down, +y up the screen.
    cam = app.server.get_clients()[page.client_id].camera
    view = [float(a - b) for a, b in zip(cam.look_at, cam.position, strict=True)]
    assert view[2] < 0 and math.hypot(view[0], view[1]) < 1e-3 * abs(view[2])
    assert [round(float(v), 6) for v in cam.up_direction] == [0.0, 1.0, 0.0]
    # A left drag on empty field must not tilt it. It is a rect-select (which is what keeps it
    # from orbiting); the field view's handler ignores the event, this one also records it,
    # so the test knows when the whole drag has reached the server.
    seen: list[object] = []
    app.server.scene.on_rect_select()(seen.append)
    synced(app, page)
    box = canvas_box(page)
    mouse_drag(
        page,
        (box["x"] + 60, box["y"] + box["height"] - 60),
        (box["x"] + 260, box["y"] + box["height"] - 160),
        settled=lambda: drawn(page) or True,
    )
    wait_for(lambda: seen, what="the drag's rect-select to reach the server")
    view = [float(a - b) for a, b in zip(cam.look_at, cam.position, strict=True)]
    assert math.hypot(view[0], view[1]) < 1e-3 * abs(view[2])

    # The picture: mostly carpet, with line work and the red robots on it. A loaded machine
    # may still be drawing the scene: look again until it is all there, or time out.
    def field_drawn() -> bool:
        green, white, red = _field_colours(screenshot(page, "01_field"), box)
        return green > 0.5 and white > 0.01 and red > 0.002

    wait_for(field_drawn, what="carpet, lines and robots in test-artifacts/web/01_field.png")


def test_dragging_a_point_and_saving_changes_the_yaml(app, page, playbook_file):
    show_editor(app, page)
    show_tab(page, "Edit")
    select(app, page, Selection("sWin", "Goalbox", "ATTACKER", "MIDFIELD_WAIT"))
    handle = wait_for(lambda: app.model_view.handles.node("point"), what="the point handle")
    start_xy = (float(handle.position[0]), float(handle.position[1]))
    assert start_xy == (-0.2, 0.0)
    goal = (-0.9, 0.7)

    def moved():
        at = app.state.playbook.sub_roles["MIDFIELD_WAIT"].position.at
        return at if math.dist(at, goal) < 0.03 else None

    scene_has(page, handle)  # the handle is drawn before the mouse goes for it
    a, b = to_screen(app, page, start_xy), to_screen(app, page, goal)
    mouse_drag(page, a, b, moved, app.dragger, reach_px(app, page, 0.09))
    at = wait_for(moved, what="the drag to reach the model")
    assert app.dragger.idle()
    tap(page, page.get_by_role("button", name="Save", exact=True))
    wait_for(
        lambda: "saved" in page.locator("body").inner_text() and not app.state.dirty,
        what="the save",
    )
    saved = load(playbook_file).sub_roles["MIDFIELD_WAIT"].position.at
    assert saved == at
    text = playbook_file.read_text()
    assert f"MIDFIELD_WAIT:\n    position: {{type: point, at: [{at[0]:g}, {at[1]:g}]}}" in text
    assert "# Quoted phrases are from the report" in text  # the file's comments survive
    synced(app, page)
    screenshot(page, "02_drag_point_saved")


_READ_TABLE = """t => [...t.querySelectorAll('tbody tr')].map(r => [...r.cells].map(c => c.innerText.trim()))"""


def _rendered_plan(page) -> tuple[tuple[float, float], list[dict]]:
    """The ball and the table the page shows, as text read from the page."""
    text = page.locator("body").inner_text()
    m = re.search(r"ball \((-?[\d.]+), (-?[\d.]+)\): strategy", text)
    assert m, text
    table = page.locator("table").filter(has_text="sub-role").first
    rows = [
        {"role": c[1], "sub_role": c[2], "x": float(c[3]), "y": float(c[4]), "heading": float(c[5])}
        for c in table.evaluate(_READ_TABLE)
    ]
    return (float(m.group(1)), float(m.group(2))), rows


def test_moving_the_ball_in_preview_agrees_with_playbook_show(app, page, playbook_file):
    show_editor(app, page)
    show_tab(page, "Preview")
    page.get_by_text("ball (0.000, 0.000)").wait_for(timeout=WAIT_MS)
    # Walking the tree forced a formation on the preview; let the playbook choose again.
    pick_option(page, row(page, "Formation").locator("input").first, AUTO)
    wait_for(lambda: app.preview.settings.formation is None, what="the formation to be automatic")
    for k, goal in enumerate([(-2.2, 0.4), (1.3, -1.1)]):
        ball = app.preview.ball.handle
        start = (float(ball.position[0]), float(ball.position[1]))

        def arrived(g=goal):
            return math.dist(app.preview.settings.ball, g) < 0.05

        start_xy, goal_xy = to_screen(app, page, start, 0.13), to_screen(app, page, goal, 0.13)
        scene_has(page, ball, start)
        mouse_drag(page, start_xy, goal_xy, arrived, app.dragger, reach_px(app, page, 0.08, 0.13))
        wait_for(arrived, what="the ball to move")
        assert app.dragger.idle()
        want = f"ball ({app.preview.settings.ball[0]:.3f}, {app.preview.settings.ball[1]:.3f})"
        page.get_by_text(want).wait_for(timeout=WAIT_MS)
        ball_xy, rows = _rendered_plan(page)
        shown = json.loads(
            cli("show", str(playbook_file), f"--ball={ball_xy[0]},{ball_xy[1]}", "--json")
        )
        assert [(r["role"], r["sub_role"]) for r in rows] == [
            (s["role"], s["sub_role"]) for s in shown
        ]
        for r, s in zip(rows, shown, strict=True):
            for key in ("x", "y", "heading"):
                assert r[key] == pytest.approx(s[key], abs=5e-4)
        # The robots on the field stand where the table says.
        xy = sorted(
            (round(m._look.x, 3), round(m._look.y, 3))
            for m in app.preview.robots.markers
            if m._look.visible
        )
        assert xy == sorted((round(s["x"], 3), round(s["y"], 3)) for s in shown)
        synced(app, page)
        screenshot(page, f"03_preview_ball_{k}")


def test_export_download_equals_playbook_export(app, page, playbook_file):
    show_tab(page, "Edit")
    if app.state.dirty:
        app.state.save()
    with page.expect_download(timeout=WAIT_MS) as info:
        tap(page, page.get_by_role("button", name="Export Python module"))
    download = info.value
    path = download.path()
    assert download.suggested_filename == "nbites2008.py"
    assert path is not None
    got = open(path, "rb").read()
    assert got == cli("export", str(playbook_file)).encode("utf-8")
    # The generated code can be read in the page too.
    tap(page, page.get_by_text("Generated code"))
    tap(page, page.get_by_role("button", name="Show", exact=True))
    page.get_by_text("def plan(").first.wait_for(timeout=WAIT_MS)
    screenshot(page, "04_export_code")
    tap(page, page.get_by_role("button", name="Hide", exact=True))
    page.get_by_text("def plan(").first.wait_for(state="detached", timeout=WAIT_MS)


def test_two_tabs_see_each_others_edits(browser, fresh_app):
    a, b = open_tab(browser, fresh_app), open_tab(browser, fresh_app)
    try:
        tap(a, a.get_by_text("Create, rename, delete"))
        row(a, "New name").locator("input").fill("FROM_TAB_A")
        tap(a, a.get_by_role("button", name="Create", exact=True))
        b.get_by_text("FROM_TAB_A").first.wait_for(timeout=WAIT_MS)
        assert "unsaved changes" in b.locator("body").inner_text()
        assert fresh_app.state.selection.sub_role == "FROM_TAB_A"
        screenshot(b, "06_second_tab_sees_edit")
    finally:
        a.close()
        b.close()


def _shown_time(page) -> float:
    m = re.search(r"PLAYING\*{0,2} t = ([\d.]+) s", page.locator("body").inner_text())
    return float(m.group(1)) if m else -1.0


def test_live_view_runs_a_scenario_and_shows_roles(app, page):
    show_tab(page, "Live")
    app.live.speed.value = 4.0  # past READY and SET sooner (the slider, set from the server)
    tap(page, page.get_by_role("button", name="Play", exact=True))
    page.get_by_text(re.compile(r"PLAYING t = \d")).wait_for(timeout=WAIT_MS)
    table = page.locator("table").filter(has_text="chasing").first
    wait_for(lambda: "yes" in table.inner_text(), timeout=15, what="a chaser in the roles table")
    text = table.inner_text()
    for role in ("GOALIE", "CHASER", "DEFENDER"):
        assert role in text
    snap = app.live.runner.frame().snapshot
    assert snap.state == "PLAYING" and any(r.chasing for r in snap.robots)
    # The page keeps up with the match: the clock it shows moves on.
    first = wait_for(lambda: _shown_time(page) > 0 and _shown_time(page), what="the match clock")
    wait_for(lambda: _shown_time(page) >= first + 2.0, timeout=5, what="the clock to advance")
    screenshot(page, "05_live_view")
    tap(page, page.get_by_role("button", name="Pause", exact=True))
    wait_for(lambda: not app.live.runner.playing, what="the pause")


def _upload(page, path) -> None:
    """Opens the Upload folder and hands the file to the upload button's file chooser."""
    show_tab(page, "Edit")
    button = page.get_by_role("button", name="Upload YAML playbook or HELIOS .conf")
    if not button.is_visible():
        tap(page, page.get_by_text("Upload", exact=True).first)
    with page.expect_file_chooser(timeout=WAIT_MS) as chooser:
        tap(page, button)
    # A path, or a payload dict (a name no file system would hold, made-up content).
    chooser.value.set_files(path if isinstance(path, dict) else str(path))


def test_upload_yaml_playbook_and_helios_file(browser, fresh_app):
    from pathlib import Path

    data = Path(__file__).resolve().parents[1] / "playbook"
    tab = open_tab(browser, fresh_app)
    try:
        # A YAML playbook replaces the document (undoably) and is not yet saved.
        _upload(tab, data / "io" / "good" / "minimal.yaml")
        wait_for(lambda: fresh_app.state.playbook.name == "Minimal", what="the uploaded playbook")
        tab.get_by_text("loaded minimal.yaml").first.wait_for(timeout=WAIT_MS)
        assert fresh_app.state.dirty
        fresh_app.state.undo()
        wait_for(
            lambda: fresh_app.state.playbook.name == "Northern Bites 2008",
            what="undo of the upload",
        )
        # A HELIOS file adds one samples sub-role per player.
        _upload(tab, data / "data" / "helios" / "v2-three.conf")
        wait_for(lambda: "HELIOS_P2" in fresh_app.state.playbook.sub_roles, what="HELIOS sub-roles")
        sub = fresh_app.state.playbook.sub_roles["HELIOS_P2"]
        assert sub.position.kind == "samples"
        assert len(sub.position.samples) == 2
        screenshot(tab, "07_upload_helios")
    finally:
        tab.close()


def test_file_text_in_problems_never_becomes_markup(browser, fresh_app):
    """An upload whose unknown key is an iframe with a script, under a file name that is an
    image with an onerror script: the problems quote both, as text, and nothing runs."""
    from web.commands.edit import default_playbook

    key = '<iframe srcdoc="&lt;script&gt;parent.__pwned=1&lt;/script&gt;">'
    name = '<img src=x onerror="parent.__pwned=2">.yaml'
    text = default_playbook().read_text() + f"{key}: 1\n"
    tab = open_tab(browser, fresh_app)
    try:
        _upload(tab, {"name": name, "mimeType": "application/yaml", "buffer": text.encode()})
        # The refusal names the key as the file has it, as text.
        tab.get_by_text(key, exact=False).first.wait_for(timeout=WAIT_MS)
        tab.get_by_text(name, exact=False).first.wait_for(timeout=WAIT_MS)
        assert tab.locator("iframe[srcdoc], img[src='x']").count() == 0
        assert tab.evaluate("window.__pwned === undefined")
        assert fresh_app.state.playbook.name == "Northern Bites 2008"  # refused, not loaded
    finally:
        tab.close()
