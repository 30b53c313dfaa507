"""Issue #15 in headless Chromium: numbers typed into the panel are read strictly, refused
next to the box they were typed in, and the box then shows the value in use."""

from __future__ import annotations

import math
import re

import pytest
from browser_kit import WAIT_MS, scene_has, screenshot, tap, wait_for
from test_browser import row, select, show_editor, show_tab

from web.editor.state import Selection

pytestmark = pytest.mark.browser


def type_into(page, label: str, text: str, set_button: str | None = None, handle=None) -> None:
    """Types ``text`` key by key into the box of row ``label``; then presses Enter, or waits
    for the server to hold the whole text (``handle``) and clicks ``set_button``."""
    box = row(page, label).locator("input").last
    tap(page, box)
    box.press("Control+a")
    box.press_sequentially(text, delay=10)
    if set_button is None:
        # Not blurred: a slider's box clamps its number into range when it loses focus and
        # sends that, which would overtake the server's refusal of what was typed.
        box.press("Enter")
        return
    if handle is not None:
        wait_for(lambda: handle.value == text, what=f"{label} to reach the server")
    tap(page, page.get_by_role("button", name=set_button, exact=True))


def box_value(page, label: str) -> str:
    return row(page, label).locator("input").last.input_value()


def test_typed_point_is_refused_unless_one_number_in_range(app, page):
    show_editor(app, page)
    show_tab(page, "Edit")
    select(app, page, Selection("sWin", "Goalbox", "ATTACKER", "MIDFIELD_WAIT"))

    def at():
        return app.state.playbook.sub_roles["MIDFIELD_WAIT"].position.at

    wait_for(lambda: box_value(page, "Point / offset") == "-0.200, 0.000", what="the box")
    box = app.model_view.value.text
    for text, why in [
        ("0.3.4, 0", "is not a number"),
        ("abc, 1", "is not a number"),
        ("nan, 0", "is not a number"),
        ("1e9, 0", "is outside"),
        ("-100, 0", "is outside"),
    ]:
        type_into(page, "Point / offset", text, "Set point / offset", box)
        note = page.get_by_text(why).first
        note.wait_for(timeout=WAIT_MS)
        assert "still -0.200, 0.000" in note.inner_text()
        wait_for(lambda: box_value(page, "Point / offset") == "-0.200, 0.000", what="in use")
        assert at() == (-0.2, 0.0)
    screenshot(page, "15_typed_value_refused")
    type_into(page, "Point / offset", "0.5, 0.25", "Set point / offset", box)
    wait_for(lambda: at() == (0.5, 0.25), what="the typed point")
    page.get_by_text("is outside").first.wait_for(state="detached", timeout=WAIT_MS)
    assert box_value(page, "Point / offset") == "0.500, 0.250"
    app.state.undo()


def test_typed_ball_off_the_carpet_is_refused(app, page):
    show_editor(app, page)
    show_tab(page, "Preview")
    before = app.preview.settings.ball
    type_into(page, "Ball (m)", "999, 0", "Set ball", app.preview.ball_input.text)
    page.get_by_text("Ball (m) x: 999 is outside -3.675 .. 3.675").first.wait_for(timeout=WAIT_MS)
    assert app.preview.settings.ball == before
    type_into(page, "Ball (m)", "1.5, -0.5", "Set ball", app.preview.ball_input.text)
    wait_for(lambda: app.preview.settings.ball == (1.5, -0.5), what="the typed ball")
    screenshot(page, "15_typed_ball")


def test_speed_and_loss_past_their_sliders_are_refused(app, page):
    show_tab(page, "Live")
    page.get_by_text("Speed (x real time)").first.wait_for(timeout=WAIT_MS)
    speed = app.live.runner.speed
    type_into(page, "Speed (x real time)", "100")
    # The box sends keystrokes as they come: "10" may be refused (and the box put back)
    # before the last "0" arrives.
    refused = re.compile(r"Speed \(x real time\): 10+ is outside 0\.25 \.\. 8; still 1")
    page.get_by_text(refused).first.wait_for(timeout=WAIT_MS)
    # Each keystroke's refusal runs on its own: the note of "10" can show while "100" still
    # waits to be refused. Done when the server's slider and the box hold the speed in use.
    wait_for(lambda: app.live.speed.value == speed, what="the slider back at the speed in use")
    wait_for(lambda: box_value(page, "Speed (x real time)") == f"{speed:g}", what="speed in use")
    assert app.live.runner.speed == speed
    assert "at 100x" not in page.locator("body").inner_text()
    if not row(page, "Packet loss").is_visible():
        tap(page, page.get_by_text("Network", exact=True).first)
    loss = app.live.runner.loss
    type_into(page, "Packet loss", "5")
    page.get_by_text("5 is outside 0 .. 1").first.wait_for(timeout=WAIT_MS)
    assert app.live.runner.loss == loss
    wait_for(lambda: box_value(page, "Packet loss") == f"{loss:g}", what="loss in use")
    type_into(page, "Packet loss", "0.3")
    wait_for(lambda: app.live.runner.loss == 0.3, what="the typed loss")
    screenshot(page, "15_typed_live_knobs")


def test_a_refusal_shows_where_it_was_caused_and_goes_when_done(app, page):
    show_editor(app, page)
    show_tab(page, "Edit")
    create = page.get_by_role("button", name="Create", exact=True)
    if not create.is_visible():
        tap(page, page.get_by_text("Create, rename, delete"))
    type_into(page, "New name", "9 bad name")
    wait_for(lambda: app.tree.name.value == "9 bad name", what="the name to reach the server")
    tap(page, create)
    wait_for(lambda: app.state.message, what="the refusal")
    first_line = app.state.message.splitlines()[0]
    note = page.get_by_text(first_line[:40]).first
    note.wait_for(timeout=WAIT_MS)
    # Under the button that was pressed, not at the top of the panel.
    button_y = create.bounding_box()["y"]
    note_y = note.bounding_box()["y"]
    assert 0 < note_y - button_y < 200, (button_y, note_y)
    status = page.get_by_text("nbites2008.yaml").first
    assert first_line[:40] not in status.inner_text()
    screenshot(page, "15_message_where_taken")
    # The next action that succeeds takes the note away.
    type_into(page, "New name", "GOOD_NAME")
    wait_for(lambda: app.tree.name.value == "GOOD_NAME", what="the name to reach the server")
    tap(page, create)
    wait_for(lambda: "GOOD_NAME" in app.state.playbook.sub_roles, what="the create")
    note.wait_for(state="detached", timeout=WAIT_MS)
    app.state.undo()


def test_clicking_a_robot_selects_its_sub_role(app, page):
    from test_browser import to_screen

    from web.markers import ROBOT_RADIUS, Z_ROBOT

    show_editor(app, page)
    show_tab(page, "Edit")
    select(app, page, Selection("sWin", "Goalbox", "ATTACKER", "MIDFIELD_WAIT"))
    wait_for(lambda: app.state.selection.sub_role == "MIDFIELD_WAIT", what="the selection")
    plan = app.preview.plan
    other = next(t for t in plan.targets if t.sub_role != "MIDFIELD_WAIT" and t.role != "ATTACKER")
    # Off the middle, where the number label sits over the disc.
    spot = (other.x + ROBOT_RADIUS * 0.6, other.y - ROBOT_RADIUS * 0.3)
    x, y = to_screen(app, page, spot, Z_ROBOT)
    # The selection may have shown another formation: the click goes in once the page has
    # drawn the robot where it now stands.
    marker = min(
        (m for m in app.preview.robots.markers if m._look is not None and m._look.visible),
        key=lambda m: math.dist((m._look.x, m._look.y), (other.x, other.y)),
    )
    scene_has(page, marker.frame)
    page.mouse.click(x, y)
    wait_for(
        lambda: (
            (app.state.selection.role, app.state.selection.sub_role) == (other.role, other.sub_role)
        ),
        what="the click to select the robot's sub-role",
    )
    assert (app.state.selection.strategy, app.state.selection.formation) == (
        plan.strategy,
        plan.formation,
    )
    # The tree and the handles follow.
    page.get_by_text(other.sub_role).first.wait_for(timeout=WAIT_MS)
    screenshot(page, "15_click_robot_selects")


def click_node(page, app, label: str, done) -> None:
    """Clicks the outline's button ``label`` once the outline is drawn and still; the
    outline is remade after each selection, so a click may land on a button on its way
    out, and is then given again."""
    shown = [None]

    def still():
        now = app.tree._shown
        same, shown[0] = now is shown[0], now
        return same

    for _ in range(3):
        wait_for(still, what="the outline to settle")
        tap(page, page.get_by_role("button", name=label, exact=True))
        try:
            wait_for(done, timeout=4, what=f"the click on {label.strip()}")
            return
        except AssertionError:
            continue
    raise AssertionError(f"clicking {label.strip()} did not select it")


def test_clicking_a_node_of_the_tree_selects_it(app, page):
    from web.editor.tree import INDENT

    show_editor(app, page)
    show_tab(page, "Edit")
    select(app, page, Selection("sWin", "Goalbox", "ATTACKER", "MIDFIELD_WAIT"))
    click_node(
        page, app, f"{INDENT}Formation: Normal", lambda: app.state.selection.formation == "Normal"
    )
    assert app.state.selection.strategy == "sWin" and app.state.selection.role is not None
    role = next(
        r
        for r in app.state.playbook.formations["Normal"].roles
        if r.role != app.state.selection.role
    ).role
    click_node(page, app, f"{INDENT * 2}Role: {role}", lambda: app.state.selection.role == role)
    sub = app.state.selection.sub_role
    page.get_by_role("button", name=f"{INDENT * 3}Sub-role: {sub}", exact=True).wait_for(
        timeout=WAIT_MS
    )
    screenshot(page, "15_click_tree_selects")


def test_samples_flow_with_the_mouse(app, page):
    """The walkthrough's samples flow: ball typed, robot dragged on the canvas, Record."""
    from test_browser import mouse_drag, reach_px, to_screen

    show_editor(app, page)
    select(app, page, Selection("sWin", "Normal", "DEFENDER", "DEFEND_NORMAL"))
    show_tab(page, "Preview")
    type_into(page, "Ball (m)", "1.2, -0.8", "Set ball", app.preview.ball_input.text)
    wait_for(lambda: app.preview.settings.ball == (1.2, -0.8), what="the typed ball")
    show_tab(page, "Edit")
    robot = wait_for(lambda: app.model_view.handles.node("robot"), what="the robot to place")
    start = (float(robot.position[0]), float(robot.position[1]))
    goal = (start[0] - 0.4, start[1] + 0.3)

    def placed():
        pending = app.model_view.pending
        return pending is not None and abs(pending[2][0] - goal[0]) < 0.05

    scene_has(page, robot)  # the handle is drawn before the mouse goes for it
    a, b = to_screen(app, page, start), to_screen(app, page, goal)
    mouse_drag(page, a, b, placed, app.dragger, reach_px(app, page, 0.14))
    wait_for(placed, what="the robot to be placed")
    count = len(app.state.playbook.sub_roles["DEFEND_NORMAL"].position.samples)
    tap(page, page.get_by_role("button", name="Record", exact=True))
    wait_for(
        lambda: len(app.state.playbook.sub_roles["DEFEND_NORMAL"].position.samples) == count + 1,
        what="the recorded sample",
    )
    last = app.state.playbook.sub_roles["DEFEND_NORMAL"].position.samples[-1]
    assert last.ball == (1.2, -0.8) and abs(last.target[0] - goal[0]) < 0.05
    screenshot(page, "15_samples_recorded")
    app.state.undo()
