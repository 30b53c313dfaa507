"""Whole-team samples in headless Chromium, with real mouse actions: the ball and a robot are
dragged on the canvas, *Record team sample* is clicked, and the table's row is picked, a cell
typed, the row moved up and deleted, undone and saved from the panel.

Expected places are derived by hand from tests/playbook/io/good/team_samples.yaml: the ball
at (1, -1) is outside the hull of the sample balls (0, 0), (2, 0), (0, 1.5), (-2, 0); its
nearest hull point is (1, 0), halfway along the edge (0, 0)-(2, 0), so each robot stands
halfway between its places for those two samples: STRIKER (1.25, 0.25), LEFT_WING (0, 1.25),
RIGHT_WING (-0.5, -1).
"""

from __future__ import annotations

import math
import shutil
from pathlib import Path

import pytest
from browser_kit import (
    WAIT_MS,
    open_folder,
    open_tab,
    pick_option,
    scene_has,
    screenshot,
    synced,
    tap,
    wait_for,
)
from test_browser import (
    _upload,
    canvas_box,
    mouse_drag,
    reach_px,
    row,
    show_editor,
    show_tab,
    to_screen,
)
from test_browser_panels import choose, exact_row, type_in

from playbook.io import load

# The table test carries on from the recording test (its fifth sample, the open folder), so
# the two share one xdist worker, in file order.
pytestmark = [pytest.mark.browser, pytest.mark.xdist_group("team_samples")]

TEAM = Path(__file__).resolve().parents[1] / "playbook" / "io" / "good" / "team_samples.yaml"
EXAMPLE = Path(__file__).resolve().parents[2] / "strategies" / "helios" / "five-a-side.json"


@pytest.fixture(scope="module")
def team_file(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("team") / "team.yaml"
    shutil.copy(TEAM, path)
    return path


@pytest.fixture(scope="module")
def team_app(team_file):
    from web.app import EditorApp

    a = EditorApp(str(team_file), host="127.0.0.1", port=0)
    yield a
    a.stop()


@pytest.fixture(scope="module")
def team_page(browser, team_app):
    p = open_tab(browser, team_app)
    yield p
    p.close()


def samples(app):
    return app.state.playbook.formations["Spread"].samples


def near(a, b, tol=0.03):
    return math.dist(a, b) < tol


def _in_canvas(page, xy: tuple[float, float]) -> bool:
    box = canvas_box(page)
    return (
        box["x"] < xy[0] < box["x"] + box["width"] and box["y"] < xy[1] < box["y"] + box["height"]
    )


def drag_to(app, page, node, goal, arrived, z=0.07, radius=0.1):
    start = (float(node.position[0]), float(node.position[1]))
    scene_has(page, node, start)  # the node is drawn before the mouse goes for it
    # The camera the server knows of is the page's only once the page has reported it: until
    # then a node may project outside the canvas (seen once: 97 px above it).
    wait_for(lambda: _in_canvas(page, to_screen(app, page, start, z)), what="the camera's view")
    a, b = to_screen(app, page, start, z), to_screen(app, page, goal, z)
    mouse_drag(page, a, b, arrived, app.dragger, reach_px(app, page, radius, z))
    wait_for(arrived, what=f"the drag to {goal}")
    assert app.dragger.idle()


def test_drag_the_robots_and_record_a_team_sample(team_app, team_page):
    app, page = team_app, team_page
    show_editor(app, page)
    show_tab(page, "Edit")
    open_folder(page, "Team samples", "Record team sample")
    record = page.get_by_role("button", name="Record team sample")
    record.wait_for(timeout=WAIT_MS)

    ball = (1.0, -1.0)
    drag_to(
        app, page, app.preview.ball.handle, ball,
        lambda: near(app.preview.settings.ball, ball, 0.05), z=0.13, radius=0.08,
    )  # fmt: skip
    ball = app.preview.settings.ball  # where the mouse left it, to the millimetre
    striker = wait_for(lambda: app.team.handles.node("robot/STRIKER"), what="the robot handle")
    goal = (1.6, -0.4)
    drag_to(
        app, page, striker, goal,
        lambda: near(app.team.pending.places.get("STRIKER", (9, 9)), goal),
    )  # fmt: skip
    dragged = app.team.pending.places["STRIKER"]
    assert len(samples(app)) == 4  # a drag is not an edit until recorded
    tap(page, record)
    wait_for(lambda: len(samples(app)) == 5, what="the recorded sample")
    new = samples(app)[4]
    assert new.ball == ball and new.positions["STRIKER"] == dragged
    # The others stand where the playbook put them for this ball (by hand, see above; the
    # ball is within 5 cm of (1, -1), which moves them by at most 2.5 cm).
    assert near(new.positions["LEFT_WING"], (0.0, 1.25))
    assert near(new.positions["RIGHT_WING"], (-0.5, -1.0))
    # The new row is in the table and picked, its values in the row's boxes.
    page.get_by_text(f"{ball[0]:.3f}, {ball[1]:.3f}").first.wait_for(timeout=WAIT_MS)
    sample_ball = row(page, "Sample ball (m)").locator("input").first
    wait_for(
        lambda: sample_ball.input_value() == f"{ball[0]:.3f}, {ball[1]:.3f}",
        what="the recorded row in the boxes",
    )
    synced(app, page)
    screenshot(page, "15_team_sample_recorded")


def test_the_table_edits_reorders_deletes_and_saves(team_app, team_page, team_file):
    app, page = team_app, team_page
    pick_option(page, row(page, "Table row").locator("input").first, "2: ball (0.000, 1.500)")
    wait_for(lambda: app.team.row.value.startswith("2:"), what="row 2 to be picked")
    box = row(page, "LEFT_WING (m)").locator("input").first
    wait_for(lambda: box.input_value() == "-0.500, 1.800", what="row 2's values in the boxes")
    box.fill("0.5, 1.2")
    tap(page, page.get_by_role("button", name="Set left_wing"))
    wait_for(lambda: samples(app)[2].positions["LEFT_WING"] == (0.5, 1.2), what="the typed cell")
    box.fill("0.5, 9")  # off the field: refused next to the box, the value in use shown
    tap(page, page.get_by_role("button", name="Set left_wing"))
    page.get_by_text("is outside -2 .. 2").wait_for(timeout=WAIT_MS)
    assert samples(app)[2].positions["LEFT_WING"] == (0.5, 1.2)

    actions = row(page, "Row action")
    tap(page, actions.get_by_role("button", name="Up"))
    wait_for(lambda: samples(app)[1].ball == (0.0, 1.5), what="the row to move up")
    assert [s.ball for s in samples(app)][:3] == [(0.0, 0.0), (0.0, 1.5), (2.0, 0.0)]
    wait_for(lambda: app.team.row.value.startswith("1:"), what="the moved row to stay picked")
    tap(page, actions.get_by_role("button", name="Delete"))
    wait_for(lambda: len(samples(app)) == 4, what="the row to be deleted")
    assert (0.0, 1.5) not in [s.ball for s in samples(app)]
    tap(page, page.get_by_role("button", name="Undo"))
    wait_for(lambda: len(samples(app)) == 5, what="undo to bring the row back")
    page.get_by_text("Team samples of").first.scroll_into_view_if_needed(timeout=WAIT_MS)
    synced(app, page)
    screenshot(page, "15_team_samples_table")

    tap(page, page.get_by_role("button", name="Save", exact=True))
    wait_for(lambda: not app.state.dirty, what="the save")
    saved = load(team_file).formations["Spread"].samples
    assert [s.ball for s in saved] == [s.ball for s in samples(app)]
    assert saved[1].positions["LEFT_WING"] == (0.5, 1.2)
    assert "positions: {STRIKER:" in team_file.read_text()


def test_upload_the_shipped_helios_json_example(team_app, team_page):
    app, page = team_app, team_page
    _upload(page, EXAMPLE)
    wait_for(lambda: "HELIOS_P5" in app.state.playbook.sub_roles, what="the JSON's sub-roles")
    forward = app.state.playbook.sub_roles["HELIOS_P5"].position
    assert forward.kind == "samples" and len(forward.samples) == 9
    # Sample 6 of the file: ball (50, 0), the forward at (44, 0); on nao2008 x * 6/105.
    assert ((2.857, 0.0), (2.514, 0.0)) in [(s.ball, s.target) for s in forward.samples]
    synced(app, page)
    screenshot(page, "15_upload_helios_json")


def edit_me_editor(browser, tmp_path):
    """An editor of its own on a copy of tests/web/data/edit_me.yaml, and its open tab."""
    from web.app import EditorApp

    path = tmp_path / "edit_me.yaml"
    shutil.copy(Path(__file__).resolve().parent / "data" / "edit_me.yaml", path)
    app = EditorApp(str(path), host="127.0.0.1", port=0)
    return app, open_tab(browser, app)


def test_upload_helios_as_whole_team_samples(browser, tmp_path):
    # The upload's choice, as `import-helios --team`: players 2, 3, 4 of the shipped example
    # become one new formation's samples. Its sample 0 by hand on nao2008 (x * 6/105,
    # -y * 4/68): player 2 (-29.995, -12.002) -> (-1.714, 0.706), player 4 (-9.9983, 0)
    # -> (-0.571, 0).
    app, page = edit_me_editor(browser, tmp_path)
    try:
        show_tab(page, "Edit")
        tap(page, page.get_by_text("Upload", exact=True).first)
        exact_row(page, "HELIOS import as").wait_for(timeout=WAIT_MS)
        type_in(page, "HELIOS players", "2,3,4", app.files.helios_players)
        choose(page, "HELIOS import as", "whole-team samples", app.files.helios_as)
        _upload(page, EXAMPLE)
        wait_for(lambda: "Helios" in app.state.playbook.formations, what="the team formation")
        pb = app.state.playbook
        helios = pb.formations["Helios"]
        assert [slot.role for slot in helios.roles] == ["HELIOS_P2", "HELIOS_P3", "HELIOS_P4"]
        assert len(helios.samples) == 9
        assert dict(helios.samples[0].positions) == {
            "HELIOS_P2": (-1.714, 0.706), "HELIOS_P3": (-1.714, -0.706), "HELIOS_P4": (-0.571, 0.0)
        }  # fmt: skip
        assert pb.sub_roles["HELIOS_P3"].position.kind == "team_samples"
        page.get_by_text("as whole-team samples: formation Helios (9 samples").first.wait_for(
            timeout=WAIT_MS
        )
        synced(app, page)
        screenshot(page, "15_upload_helios_team")
        # Once more: the roles exist, so it is refused with what to do, and nothing changes.
        _upload(page, EXAMPLE)
        page.get_by_text("roles already has HELIOS_P2").first.wait_for(timeout=WAIT_MS)
        assert list(app.state.playbook.formations) == ["Normal", "Back", "Helios"]
        tap(page, page.get_by_role("button", name="Undo"))
        wait_for(lambda: "Helios" not in app.state.playbook.formations, what="undo of the import")
    finally:
        page.close()
        app.stop()


def test_start_team_samples_from_the_preview(browser, tmp_path):
    app, page = edit_me_editor(browser, tmp_path)
    try:
        show_tab(page, "Edit")
        open_folder(page, "Team samples", "Start team samples from the preview")
        start = page.get_by_role("button", name="Start team samples from the preview")
        tap(page, start)
        wait_for(lambda: app.state.playbook.formations["Normal"].samples, what="the first sample")
        formation = app.state.playbook.formations["Normal"]
        (first,) = formation.samples
        # The ball at the centre spot; the robots where the preview showed them (DEFEND's own
        # sample for this ball is (-1.5, 0)), but the chaser, whose target is the ball anyway.
        shown = {t.sub_role: (round(t.x, 3), round(t.y, 3)) for t in app.preview.plan.targets}
        assert first.ball == (0.0, 0.0)
        assert list(first.positions) == ["DEFEND", "SUPPORT"]
        assert dict(first.positions) == {n: shown[n] for n in first.positions}
        assert first.positions["DEFEND"] == (-1.5, 0.0)
        assert app.state.playbook.sub_roles["DEFEND"].position.kind == "team_samples"
        page.get_by_role("button", name="Record team sample").wait_for(timeout=WAIT_MS)
        synced(app, page)
        screenshot(page, "15_team_samples_started")
    finally:
        page.close()
        app.stop()
