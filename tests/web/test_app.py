"""The editor app without a browser: handle drags as the drag callbacks post them, the samples
workflow (put the ball, drag the robot, record; replace, delete, mirror), box corners, the
preview following edits, undo through the panel and the view switch."""

import shutil
from pathlib import Path

import pytest

from playbook.positions import Samples
from web.app import EditorApp
from web.editor import document as docs
from web.editor.state import Selection

DATA = Path(__file__).parent / "data" / "edit_me.yaml"


@pytest.fixture
def app(tmp_path):
    path = tmp_path / "pb.yaml"
    shutil.copy(DATA, path)
    a = EditorApp(str(path), port=0, live=False)
    yield a
    a.stop()


def drag(app, key: str, *points: tuple[float, float]) -> None:
    """A drag of handle ``key`` through ``points``, posted as viser's drag callback posts it."""
    handler = app.model_view.handles._dispatch(key)
    name = f"/edit/handles/{key}"
    app.dragger.post(name, "start", points[0], handler)
    for p in points[1:]:
        app.dragger.post(name, "update", p, handler)
    app.dragger.post(name, "end", points[-1], handler)
    assert app.dragger.idle(5.0)


def select(app, formation: str, role: str, sub_role: str) -> None:
    app.state.select(Selection("sMain", formation, role, sub_role))


def test_point_drag_is_one_undo_step_and_moves_the_preview_robot(app):
    select(app, "Normal", "ATTACKER", "WAIT")
    app.preview.update(ball=(0.0, -1.0))  # ATTACKER takes WAIT for a ball on the right
    drag(app, "point", (-0.2, 0.0), (-0.5, 0.5), (-1.0, 1.0))
    assert app.state.playbook.sub_roles["WAIT"].position.at == (-1.0, 1.0)
    assert not app.state.needs_check and app.state.valid
    assert any(t.sub_role == "WAIT" and (t.x, t.y) == (-1.0, 1.0) for t in app.preview.plan.targets)
    app.state.undo()
    assert app.state.playbook.sub_roles["WAIT"].position.at == (-0.2, 0.0)


def test_ball_offset_handles(app):
    select(app, "Normal", "ATTACKER", "SUPPORT")
    app.preview.update(ball=(0.5, 0.5))
    # The offset handle sits at ball + offset.
    node = app.model_view.handles.node("offset")
    assert (float(node.position[0]), float(node.position[1])) == (1.5, -0.5)
    drag(app, "offset", (1.5, -0.5), (1.0, 0.0))
    assert app.state.playbook.sub_roles["SUPPORT"].position.offset == (0.5, -0.5)
    drag(app, "max", (2.0, 0.0), (2.5, 0.8))
    drag(app, "min", (-0.5, -1.5), (-1.0, -1.8))
    pos = app.state.playbook.sub_roles["SUPPORT"].position
    assert pos.minimum == (-1.0, -1.8) and pos.maximum == (2.5, 0.8)
    # The clipped target is what the ring marks.
    ring = app.model_view._guides["target"]
    assert (float(ring.position[0]), float(ring.position[1])) == (1.0, 0.0)


def test_samples_workflow(app):
    select(app, "Normal", "DEFENDER", "DEFEND")
    mv = app.model_view
    app.preview.update(ball=(1.0, -1.0))
    # Drag the robot where it belongs for this ball; nothing is written until Record.
    drag(app, "robot", (-1.4, -0.3), (-1.2, -0.7))
    assert mv.pending == ("DEFEND", (1.0, -1.0), (-1.2, -0.7))
    assert len(app.state.playbook.sub_roles["DEFEND"].position.samples) == 4
    mv._sample_action("Record")
    pos = app.state.playbook.sub_roles["DEFEND"].position
    assert isinstance(pos, Samples) and pos.samples[-1].ball == (1.0, -1.0)
    assert pos.samples[-1].target == (-1.2, -0.7)
    # The triangulation is drawn over the five balls.
    assert "triangulation" in mv._guides
    # Replace sample 0 with the robot's place for another ball, then delete sample 1.
    app.preview.update(ball=(0.5, 0.0))
    mv.sample.value = mv.sample.options[0]
    drag(app, "robot", (-1.5, 0.0), (-1.6, 0.1))
    mv._sample_action("Replace")
    mv.sample.value = mv.sample.options[1]
    mv._sample_action("Delete")
    pos = app.state.playbook.sub_roles["DEFEND"].position
    assert [s.ball for s in pos.samples] == [(0.5, 0.0), (-2.0, 1.0), (0.0, -1.5), (1.0, -1.0)]
    # Mirror in y doubles the samples off the axis.
    mv.mirror.value = True
    mv._toggle_mirror()
    assert app.state.playbook.sub_roles["DEFEND"].position.mirror_y
    # Go to puts the preview ball on a sample's ball.
    mv.sample.value = mv.sample.options[1]
    mv._sample_action("Go to")
    assert app.preview.settings.ball == (-2.0, 1.0)
    # A recorded sample handle can be dragged too.
    drag(app, "sample1", (-2.2, 0.6), (-2.3, 0.5))
    assert app.state.playbook.sub_roles["DEFEND"].position.samples[1].target == (-2.3, 0.5)


def test_path_waypoints_drag(app):
    select(app, "Normal", "GOALIE", "KEEP")
    drag(app, "wp0", (-2.8, -0.5), (-2.6, -0.7))
    assert app.state.playbook.sub_roles["KEEP"].position.waypoints[0] == (-2.6, -0.7)


def test_type_change_from_the_panel(app):
    select(app, "Normal", "ATTACKER", "WAIT")
    mv = app.model_view
    mv.kind.value = "samples"
    mv._change_type()
    pos = app.state.playbook.sub_roles["WAIT"].position
    assert isinstance(pos, Samples) and pos.samples[0].target == (-0.2, 0.0)


def test_handles_follow_the_selection(app):
    select(app, "Normal", "ATTACKER", "WAIT")
    assert app.model_view.handles.node("point") is not None
    select(app, "Normal", "ATTACKER", "SUPPORT")
    assert app.model_view.handles.node("point") is None
    assert app.model_view.handles.node("offset") is not None


def test_live_switch_hides_the_editor(tmp_path):
    path = tmp_path / "pb.yaml"
    shutil.copy(DATA, path)
    a = EditorApp(str(path), port=0)
    try:
        a.show("Live simulator")
        assert a.mode == "Live simulator" and a.model_view.handles.node("offset") is None
        assert a.live.visible
        a.live.runner.step()
        assert a.live.robots.markers  # the live robots are drawn
        a.show("Editor")
        assert not a.live.visible and a.model_view.handles.node("offset") is not None
    finally:
        a.stop()


def test_live_scenario_of_the_playbook_being_edited_loads_and_plays_it(live_app):
    # The scenario checker looked for a file 'edited.yaml' before calling the injected loader.
    from web.live.view import EDITED

    a = live_app
    a.state.edit("move", lambda d: docs.set_point(d, "WAIT", (1.25, 0.5)))
    a.live.select(EDITED)
    assert "cannot load" not in a.live.status.content
    assert a.live.runner.scenario.home.playbook is a.state.playbook
    assert a.live.runner.scenario.home.playbook.sub_roles["WAIT"].position.at == (1.25, 0.5)


def test_play_after_a_scenario_that_failed_to_load_runs_nothing_and_keeps_the_error(live_app):
    from playbook.io import PlaybookError, Problem
    from web.live.view import ScenarioChoice

    a = live_app

    def broken():
        raise PlaybookError([Problem("bad.yaml", 3, 4, "teams", "no such team")])

    a.live.choices.append(ScenarioChoice("broken", broken))
    a.live.scenario.options = tuple(c.label for c in a.live.choices)
    before = a.live.runner.frame().snapshot.frame
    a.live.select("broken")
    assert "bad.yaml:3:4" in a.live.status.content
    a.live._control("Play")
    a.live._control("Step")
    assert not a.live.runner.playing
    assert a.live.runner.frame().snapshot.frame == before
    assert "bad.yaml:3:4" in a.live.status.content
    assert "no scenario is loaded" in a.live.status.content


def test_a_change_on_disk_is_said_at_once_not_at_save(app):
    from browser_kit import wait_for

    from web.editor.files import status_markdown

    assert "changed on disk" not in status_markdown(app.state)
    app.state.path.write_text(app.state.path.read_text() + "# edited elsewhere\n")
    # The flag is set before the views are told, so wait for what the user sees.
    wait_for(
        lambda: (
            "pb.yaml changed on disk** since it was read" in app.files.status.content
            and app.files.save_anyway.visible
        ),
        what="the watcher to tell the panel",
    )
    assert app.state.changed_on_disk
    assert app.state.reload()
    assert not app.state.changed_on_disk and not app.files.save_anyway.visible
    assert "changed on disk" not in app.files.status.content


def test_save_right_after_a_release_saves_the_drag_and_leaves_nothing_unsaved(app):
    """Save clicked while the drag thread still applies the release (a loaded machine): the
    save waits for it, so the file has the drag and the document is not left unsaved."""
    import threading

    from playbook.io import load

    select(app, "Normal", "ATTACKER", "WAIT")
    handler = app.model_view.handles._dispatch("point")
    released = threading.Event()

    def slow(phase: str, xy: tuple[float, float]) -> None:
        if phase == "end":
            released.wait(5.0)
        handler(phase, xy)

    name = "/edit/handles/point"
    for phase, xy in (("start", (-0.2, 0.0)), ("update", (-1.0, 1.0)), ("end", (-1.0, 1.0))):
        app.dragger.post(name, phase, xy, slow)
    threading.Timer(0.3, released.set).start()
    for click in app.files.save._impl.update_cb:  # as viser calls it, off the drag thread
        click(None)
    assert app.dragger.idle(5.0)
    assert not app.state.dirty
    assert load(app.state.path).sub_roles["WAIT"].position.at == (-1.0, 1.0)
