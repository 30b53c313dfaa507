"""Issue #15's new editor features in headless Chromium, with real mouse and keyboard on the
canvas and the panel: snapping a drag to the grid and to the field's symmetry, a typed field
for every handle, the choices' conditions, the formation's slots, a sub-role's heading,
flags and roles (a HELIOS import put into a role), captions that do not stack, the Live
tab taking over the field and a Step that moves the match on. Screenshots go to
test-artifacts/web/."""

from __future__ import annotations

import itertools
import math
import re
from pathlib import Path

import pytest
from browser_kit import (
    WAIT_MS,
    open_folder,
    pick_option,
    scene_has,
    screenshot,
    synced,
    tap,
    wait_for,
)
from PIL import Image
from test_browser import _upload, mouse_drag, reach_px, select, show_editor, show_tab, to_screen

from web.captions import caption_box
from web.editor import structure as st
from web.editor.state import Selection
from web.markers import OPPONENTS, ROBOT_RADIUS, TEAM
from web.typed import show_pair

pytestmark = pytest.mark.browser
HELIOS = Path(__file__).resolve().parents[1] / "playbook" / "data" / "helios" / "v2-three.conf"


def exact_row(page, label: str):
    """The panel row whose label is exactly ``label``."""
    exact = page.locator("label", has_text=re.compile(rf"^\s*{re.escape(label)}\s*$"))
    return page.locator(".mantine-Flex-root").filter(has=exact).last


def button(page, name: str):
    return page.get_by_role("button", name=name, exact=True)


def type_in(page, label: str, text: str, handle) -> None:
    """Types ``text`` key by key into the box of row ``label`` and waits until the server
    holds it all (the box sends keystrokes; nothing is read until Set)."""
    box = exact_row(page, label).locator("input").last
    tap(page, box)
    box.press("Control+a")
    box.press_sequentially(text, delay=10)
    wait_for(lambda: handle.value == text, what=f"{label} to reach the server")


def choose(page, label: str, option: str, handle) -> None:
    pick_option(page, exact_row(page, label).locator("input").first, option)
    wait_for(lambda: handle.value == option, what=f"{label}: {option}")


def box_shows(page, label: str, text: str) -> None:
    """Waits until the page's box of row ``label`` shows ``text``: the server's rewrite of
    the box has arrived, so what is typed next is not overwritten."""
    box = exact_row(page, label).locator("input").last
    wait_for(lambda: box.input_value() == text, what=f"{label} to show {text!r}")


def pick_handle(page, fields, label: str) -> str:
    """Picks a handle in the typed field's dropdown and waits until its box shows the
    handle's place (the pick is applied on the server after the dropdown's value arrives);
    returns that text."""
    choose(page, "Which handle", label, fields.handle)
    entry = wait_for(
        lambda: (e := fields._entry()) is not None and e.label == label and e,
        what=f"{label} to be picked",
    )
    shown = show_pair(entry.value)
    box_shows(page, "Handle at (m)", shown)
    return shown


def drag_handle(app, page, key: str, goal, done) -> None:
    node = wait_for(lambda: app.model_view.handles.node(key), what=f"the {key} handle")
    start = (float(node.position[0]), float(node.position[1]))
    scene_has(page, node)  # the handle is drawn before the mouse goes for it
    look = app.model_view.handles._looks[key]
    reach = reach_px(app, page, look.size * (0.8 if look.shape == "square" else 1.0))
    mouse_drag(
        page, to_screen(app, page, start), to_screen(app, page, goal), done, app.dragger, reach
    )
    wait_for(done, what=f"the drag of {key}")
    app.dragger.idle()


def test_snap_to_grid_and_to_symmetry(app, page):
    show_editor(app, page)
    show_tab(page, "Edit")
    select(app, page, Selection("sWin", "Goalbox", "ATTACKER", "MIDFIELD_WAIT"))
    snap = app.extras.snap
    open_folder(page, "Snap", "Snap to grid")
    tap(page, exact_row(page, "Snap to grid").locator("input").first)
    wait_for(lambda: snap.settings.grid_on, what="the grid on")

    def at():
        return app.state.playbook.sub_roles["MIDFIELD_WAIT"].position.at

    goal = (-0.913, 0.638)
    drag_handle(app, page, "point", goal, lambda: math.dist(at(), goal) < 0.06)
    x, y = at()
    for v in (x, y):
        assert abs(v * 20 - round(v * 20)) < 1e-9, at()  # on the 5 cm grid
    screenshot(page, "15_snap_grid")
    # A 25 cm grid, typed.
    type_in(page, "Grid (m)", "0.25", snap.grid)
    tap(page, button(page, "Set grid"))
    wait_for(lambda: snap.settings.grid == 0.25, what="the typed grid")
    type_in(page, "Grid (m)", "5", snap.grid)
    tap(page, button(page, "Set grid"))
    page.get_by_text("Grid (m): 5 is outside 0.01 .. 1; still 0.25").first.wait_for()
    tap(page, exact_row(page, "Snap to grid").locator("input").first)
    tap(page, exact_row(page, "Snap to symmetry").locator("input").first)
    wait_for(lambda: snap.settings.symmetry_on and not snap.settings.grid_on, what="symmetry")
    # The right deep back stands at (-2.4, -1.8) for this ball: dropped 4 cm from its mirror
    # image, the point lands on the image exactly.
    right = next(t for t in app.preview.plan.targets if t.sub_role == "RIGHT_DEEP_BACK")
    image = (right.x, -right.y)
    near = (image[0] + 0.03, image[1] - 0.03)
    drag_handle(app, page, "point", near, lambda: math.dist(at(), image) < 0.06)
    assert at() == pytest.approx(image, abs=1e-9)
    screenshot(page, "15_snap_symmetry")
    tap(page, exact_row(page, "Snap to symmetry").locator("input").first)
    wait_for(lambda: not snap.settings.symmetry_on, what="symmetry off")
    app.state.undo()
    app.state.undo()


def test_a_typed_field_for_box_corners_and_a_dragged_handle_is_picked(app, page):
    show_editor(app, page)
    show_tab(page, "Edit")
    select(app, page, Selection("sWin", "Goalbox", "GOALIE", "GOALIE_CHASE"))
    fields = app.extras.handle_fields
    wait_for(lambda: "max corner" in fields.handle.options, what="the box's handles")
    pick_handle(page, fields, "max corner")
    type_in(page, "Handle at (m)", "-2.5, 1.2", fields.box.text)
    tap(page, button(page, "Set handle at"))

    def maximum():
        return app.state.playbook.sub_roles["GOALIE_CHASE"].position.maximum

    wait_for(lambda: maximum() == (-2.5, 1.2), what="the typed corner")
    # Past the other corner: refused next to the box, which shows the corner in use.
    type_in(page, "Handle at (m)", "-2.5, -1.6", fields.box.text)
    tap(page, button(page, "Set handle at"))
    page.get_by_text("max y -1.6 is past min y -1.55").first.wait_for(timeout=WAIT_MS)
    assert maximum() == (-2.5, 1.2)
    wait_for(lambda: fields.box.text.value == "-2.500, 1.200", what="the corner in use")
    screenshot(page, "15_typed_handle_refused")
    # Taking hold of the min corner on the field shows it in the field.
    lo = app.state.playbook.sub_roles["GOALIE_CHASE"].position.minimum
    goal = (lo[0] + 0.2, lo[1] + 0.3)
    drag_handle(app, page, "min", goal, lambda: fields.picked == "min")
    wait_for(lambda: fields.handle.value == "min corner", what="the picked handle")
    app.state.undo()
    app.state.undo()


def test_typed_sample_and_waypoint_fields(app, page):
    # DEFEND_NORMAL's sample 2 is {ball: [0, 0], at: [-1.6, 0]} and sample 3's ball is (0, 2)
    # (strategies/nbites2008.yaml); SEARCH_ROAM's waypoint 2 is (2.2, -1.3).
    show_editor(app, page)
    show_tab(page, "Edit")
    select(app, page, Selection("sWin", "Normal", "DEFENDER", "DEFEND_NORMAL"))
    fields = app.extras.handle_fields

    def sample(i):
        s = app.state.playbook.sub_roles["DEFEND_NORMAL"].position.samples[i]
        return s.ball, s.target

    wait_for(lambda: "sample 2: ball" in fields.handle.options, what="the samples' handles")
    assert pick_handle(page, fields, "sample 2: where it stands") == "-1.600, 0.000"
    type_in(page, "Handle at (m)", "-1.7, 0.1", fields.box.text)
    tap(page, button(page, "Set handle at"))
    wait_for(lambda: sample(2) == ((0.0, 0.0), (-1.7, 0.1)), what="the typed place")
    assert pick_handle(page, fields, "sample 2: ball") == "0.000, 0.000"
    type_in(page, "Handle at (m)", "0, 2", fields.box.text)  # sample 3's ball: refused
    tap(page, button(page, "Set handle at"))
    page.get_by_text("already has the ball").first.wait_for(timeout=WAIT_MS)
    box_shows(page, "Handle at (m)", "0.000, 0.000")  # the ball in use
    assert sample(2) == ((0.0, 0.0), (-1.7, 0.1))
    type_in(page, "Handle at (m)", "0.5, 0.2", fields.box.text)
    tap(page, button(page, "Set handle at"))
    wait_for(lambda: sample(2) == ((0.5, 0.2), (-1.7, 0.1)), what="the typed ball")
    screenshot(page, "15_typed_sample_ball")

    select(app, page, Selection("sWin", "Finder", "SEARCHER", "SEARCH_ROAM"))
    wait_for(lambda: "waypoint 2" in fields.handle.options, what="the path's waypoints")

    def waypoint():
        return app.state.playbook.sub_roles["SEARCH_ROAM"].position.waypoints[2]

    synced(app, page)  # the page has the path's handles in its dropdown before it is opened
    assert pick_handle(page, fields, "waypoint 2") == "2.200, -1.300"
    type_in(page, "Handle at (m)", "9, 0", fields.box.text)  # off the field: refused
    tap(page, button(page, "Set handle at"))
    page.get_by_text("is outside").first.wait_for(timeout=WAIT_MS)
    box_shows(page, "Handle at (m)", "2.200, -1.300")  # the waypoint in use
    assert waypoint() == (2.2, -1.3)
    type_in(page, "Handle at (m)", "1.5, -1", fields.box.text)
    tap(page, button(page, "Set handle at"))
    wait_for(lambda: waypoint() == (1.5, -1.0), what="the typed waypoint")
    synced(app, page)
    screenshot(page, "15_typed_waypoint")
    for _ in range(3):  # each typed handle was one undo step
        tap(page, page.get_by_role("button", name="Undo"))
    wait_for(lambda: sample(2) == ((0.0, 0.0), (-1.6, 0.0)), what="the three undone")
    assert waypoint() == (2.2, -1.3)


def test_position_type_team_samples_points_to_the_team_samples_panel(app, page):
    show_editor(app, page)
    show_tab(page, "Edit")
    select(app, page, Selection("sWin", "Goalbox", "ATTACKER", "MIDFIELD_WAIT"))
    kind = app.model_view.kind
    wait_for(lambda: kind.value == "point", what="the position type")
    pick_option(page, exact_row(page, "Position type").locator("input").first, "team_samples")
    page.get_by_text("open Edit > Team samples").first.wait_for(timeout=WAIT_MS)
    page.get_by_text("Start team samples from the preview, which makes").first.wait_for()
    wait_for(lambda: kind.value == "point", what="the type in use back in the box")
    assert app.state.playbook.sub_roles["MIDFIELD_WAIT"].position.kind == "point"
    screenshot(page, "15_team_samples_type_hint")
    # Where the note points: the folder holds the button it names.
    open_folder(page, "Team samples", "Start team samples from the preview")
    tap(page, page.get_by_text("Team samples", exact=True).first)  # closed again


def test_conditions_typed_refused_and_reordered(app, page):
    show_editor(app, page)
    show_tab(page, "Edit")
    select(app, page, Selection("sWin", "Normal", "ATTACKER", "ATTACK_RIGHT_WING"))
    panel = app.extras.conditions
    open_folder(page, "Choices and slots", "Conditions (when)")
    open_folder(page, "Conditions (when)", "When")
    choose(page, "Choices of", "strategy sWin: formations", panel.lists)
    # The list's value arrives before the server has refilled the choices from it.
    kickoff_play = wait_for(
        lambda: next((o for o in panel.choice.options if "KickoffPlay" in o), None),
        what="the formations' choices",
    )
    choose(page, "Choice", kickoff_play, panel.choice)
    # The server then shows the choice's condition in the box: typing starts once the page
    # has it, or the rewrite would land in the middle of the typing.
    shown = st.choice_views(app.state.document, "strategy", "sWin")[3].when
    wait_for(lambda: (panel._index, panel._shown) == (3, shown), what="KickoffPlay's when")
    box_shows(page, "When", shown)
    type_in(page, "When", "{since_kickoff_below: 15}", panel.when)
    tap(page, button(page, "Set when"))

    def kickoff_play():
        return app.state.playbook.strategies["sWin"].formations[3]

    wait_for(lambda: getattr(kickoff_play().when, "seconds", None) == 15, what="the new when")
    type_in(page, "When", "{game_state: PLAYIN}", panel.when)
    tap(page, button(page, "Set when"))
    note = page.get_by_text(re.compile(r"nbites2008\.yaml:\d+:\d+: .*PLAYIN")).first
    note.wait_for(timeout=WAIT_MS)
    assert "still {since_kickoff_below: 15}" in note.inner_text()
    screenshot(page, "15_condition_refused")
    tap(page, button(page, "Choice up"))
    wait_for(
        lambda: app.state.playbook.strategies["sWin"].formations[2].formation == "KickoffPlay",
        what="KickoffPlay moved up",
    )
    screenshot(page, "15_conditions")
    app.state.undo()
    app.state.undo()


def test_formation_slots_assign_hold_and_players(app, page):
    show_editor(app, page)
    show_tab(page, "Edit")
    select(app, page, Selection("sWin", "Normal", "CHASER", "CHASE_NORMAL"))
    panel = app.extras.formation
    open_folder(page, "Choices and slots", "Conditions (when)")
    open_folder(page, "Formation slots", "Slots")
    before = [s.role for s in app.state.playbook.formations["Normal"].roles]
    choose(page, "Slot", f"1: {before[1]}", panel.slot)
    # Slot down acts on the slot the server holds as picked, set after the value arrives.
    wait_for(lambda: panel._index == 1, what="slot 1 to be picked")
    tap(page, button(page, "Slot down"))
    wait_for(
        lambda: (
            [s.role for s in app.state.playbook.formations["Normal"].roles]
            == [before[0], before[2], before[1]]
        ),
        what="the slot moved down",
    )
    choose(page, "Assign", "min_distance", panel.assign)
    wait_for(
        lambda: app.state.playbook.formations["Normal"].assign == "min_distance", what="assign"
    )
    type_in(page, "Hold (s)", "3.5", panel.hold.text)
    tap(page, button(page, "Set hold"))
    wait_for(lambda: app.state.playbook.formations["Normal"].hold == 3.5, what="the hold")
    type_in(page, "Field players", "2", panel.count)
    tap(page, button(page, "Add list"))
    wait_for(lambda: 2 in app.state.playbook.formations["Normal"].roles_by_players, what="rbp")
    # The panel then shows the new list's slots in the box: typing starts once the page has
    # them, or the rewrite would land in the middle of the typing.
    shown = wait_for(lambda: panel.players == 2 and panel._shown, what="the new list shown")
    box_shows(page, "Slots", shown)
    type_in(page, "Slots", "CHASER, NOBODY", panel.slots)
    tap(page, button(page, "Set slots"))
    page.get_by_text("slot 2: 'NOBODY' is not a role of this playbook").first.wait_for()
    screenshot(page, "15_formation_slots")
    for _ in range(4):
        app.state.undo()
    assert [s.role for s in app.state.playbook.formations["Normal"].roles] == before


def test_heading_flags_and_a_helios_import_put_into_a_role(browser, fresh_app):
    from browser_kit import open_tab

    app = fresh_app
    page = open_tab(browser, app)
    try:
        _upload(page, HELIOS)
        wait_for(lambda: "HELIOS_P2" in app.state.playbook.sub_roles, what="the import")
        page.get_by_text(re.compile(r"imported from v2-three\.conf: HELIOS_P2 \(\d+ samples\)"))\
            .first.wait_for(timeout=WAIT_MS)  # fmt: skip
        assert app.state.selection.sub_role == "HELIOS_P2"
        wait_for(lambda: app.tree.dropdowns["sub_role"].value == "HELIOS_P2 (in no role)",
                 what="the tree to say it is in no role")  # fmt: skip
        panel = app.extras.sub_role
        open_folder(page, "Heading, flags and roles", "Heading")
        page.get_by_text("HELIOS_P2 is in no role").first.wait_for(timeout=WAIT_MS)
        choose(page, "Its role", "ATTACKER", panel.role)
        tap(page, button(page, "Put into role"))
        wait_for(
            lambda: (
                "HELIOS_P2" in [c.sub_role for c in app.state.playbook.roles["ATTACKER"].sub_roles]
            ),
            what="HELIOS_P2 in ATTACKER",
        )
        page.get_by_text("HELIOS_P2 is a choice of ATTACKER").first.wait_for(timeout=WAIT_MS)
        # Its new choice is the one the conditions show, ready for a when.
        assert app.extras.conditions.lists.value == "role ATTACKER: sub-roles"
        assert "HELIOS_P2" in app.extras.conditions.choice.value
        choose(page, "Heading", "a fixed angle", panel.heading)
        type_in(page, "Angle (rad)", "1.5", panel.angle.text)
        tap(page, button(page, "Set angle"))
        wait_for(
            lambda: (
                getattr(app.state.playbook.sub_roles["HELIOS_P2"].heading, "angle", None) == 1.5
            ),
            what="the fixed heading",
        )
        tap(page, exact_row(page, "avoid_own_goal_box").locator("input").first)
        wait_for(
            lambda: "avoid_own_goal_box" in app.state.playbook.sub_roles["HELIOS_P2"].flags,
            what="the flag",
        )
        page.get_by_text("HELIOS_P2 is a choice of ATTACKER").first.scroll_into_view_if_needed()
        screenshot(page, "15_heading_flags_roles")
        assert app.state.save().ok
        text = app.state.path.read_text()
        assert (
            "heading: {type: fixed, angle: 1.5}" in text and "flags: [avoid_own_goal_box]" in text
        )
        # Take out (Its role still ATTACKER): ATTACKER lists it no more, and the panel says
        # it is in no role again.
        assert panel.role.value == "ATTACKER"
        tap(page, button(page, "Take out"))
        wait_for(
            lambda: (
                "HELIOS_P2"
                not in [c.sub_role for c in app.state.playbook.roles["ATTACKER"].sub_roles]
            ),
            what="HELIOS_P2 out of ATTACKER",
        )
        page.get_by_text("HELIOS_P2 is in no role").first.wait_for(timeout=WAIT_MS)
        screenshot(page, "15_take_out_of_role")
    finally:
        page.close()


def _naive_overlaps(looks) -> bool:
    boxes = [caption_box((lk.x, lk.y), lk.caption, "below", ROBOT_RADIUS) for lk in looks]
    return any(a.overlaps(b) for a, b in itertools.combinations(boxes, 2))


def test_captions_of_bunched_robots_do_not_stack(app, page):
    show_editor(app, page)
    show_tab(page, "Edit")
    select(app, page, Selection("sWin", "Normal", "DEFENDER", "DEFEND_NORMAL"))
    ball = app.preview.ball.handle
    start = (float(ball.position[0]), float(ball.position[1]))
    goal = (-2.35, 0.25)

    def arrived():
        return math.dist(app.preview.settings.ball, goal) < 0.06

    scene_has(page, ball, start)
    start_xy, goal_xy = to_screen(app, page, start, 0.13), to_screen(app, page, goal, 0.13)
    mouse_drag(page, start_xy, goal_xy, arrived, app.dragger, reach_px(app, page, 0.08, 0.13))
    wait_for(arrived, what="the ball near our goal")
    synced(app, page)
    shown = [m for m in app.preview.robots.markers if m._look is not None and m._look.visible]
    looks = [m._look for m in shown]
    assert _naive_overlaps(looks), "the robots are bunched: captions all under would stack"
    boxes = [
        caption_box((m._look.x, m._look.y), m.placement.text, m.placement.spot, ROBOT_RADIUS)
        for m in shown
        if m.placement.text
    ]
    for a, b in itertools.combinations(boxes, 2):
        assert not a.overlaps(b)
    screenshot(page, "15_captions_bunched")
    app.preview.update(ball=(0.0, 0.0))


def _colour_share(shot, box, ref, tol=45) -> float:
    img = Image.open(shot).convert("RGB")
    crop = img.crop((int(box["x"]), int(box["y"]), int(box["x"] + box["width"]),
                     int(box["y"] + box["height"])))  # fmt: skip
    pixels = list(crop.resize((300, 200)).get_flattened_data())
    return sum(all(abs(a - b) <= tol for a, b in zip(p, ref, strict=True)) for p in pixels) / len(
        pixels
    )


def test_the_live_tab_takes_the_field_and_step_moves_the_match_on(app, page):
    from test_browser import canvas_box

    from web.live.view import STEP_SECONDS

    show_editor(app, page)
    show_tab(page, "Live")
    wait_for(lambda: app.mode == "Live simulator", what="the live view on the field")
    wait_for(lambda: app.model_view.handles.where() == {}, what="the handles off the field")
    frames = round(STEP_SECONDS * app.live.runner.scenario.match.decision_hz)
    assert frames == 15  # half a second at 30 decisions a second
    before = app.live.runner.frame().snapshot.frame
    tap(page, button(page, "Step"))
    wait_for(
        lambda: app.live.runner.frame().snapshot.frame >= before + frames,
        what="a step of half a second",
    )
    assert app.live.runner.frame().snapshot.frame == before + frames
    synced(app, page)
    shot = screenshot(page, "15_live_tab_step")
    box = canvas_box(page)
    # Plain team colours: home red and away blue discs on the field.
    assert _colour_share(shot, box, TEAM) > 0.0005
    assert _colour_share(shot, box, OPPONENTS) > 0.0005
    show_tab(page, "Edit")
    wait_for(lambda: app.mode == "Editor", what="the editor back on the field")
