"""EditorState without a browser: edits, undo and redo, drags as one step, saving only
valid playbooks, conflicts with the file on disk, uploads, and one state shared by views."""

import shutil
from pathlib import Path

import pytest

from playbook.io import load
from playbook.positions import FixedPoint
from web.editor import document as docs
from web.editor.quick import patch_position
from web.editor.state import EditorState, Selection

DATA = Path(__file__).resolve().parents[1] / "data" / "edit_me.yaml"


@pytest.fixture
def path(tmp_path):
    p = tmp_path / "pb.yaml"
    shutil.copy(DATA, p)
    return p


@pytest.fixture
def state(path):
    return EditorState.open(path)


def at(state, name):
    return state.playbook.sub_roles[name].position.at


def test_opens_with_the_midfield_selection(state):
    assert state.selection == Selection("sMain", "Normal", "CHASER", "CHASE")
    assert state.valid and not state.dirty and state.problems == ()


def test_edit_rebuilds_the_playbook_and_marks_dirty(state):
    assert state.edit("move", lambda d: docs.set_point(d, "WAIT", (0.5, 0.5)))
    assert at(state, "WAIT") == (0.5, 0.5)
    assert state.dirty


def test_refused_edit_changes_nothing_and_says_why(state):
    before = state.yaml_text()
    assert not state.edit("bad", lambda d: docs.set_point(d, "DEFEND", (0.0, 0.0)))
    assert state.yaml_text() == before
    assert "not point" in state.message
    assert state.undo_label is None


def test_undo_redo(state):
    state.edit("one", lambda d: docs.set_point(d, "WAIT", (1.0, 0.0)))
    state.edit("two", lambda d: docs.set_point(d, "WAIT", (2.0, 0.0)))
    assert state.undo_label == "two"
    state.undo()
    assert at(state, "WAIT") == (1.0, 0.0)
    state.undo()
    assert at(state, "WAIT") == (-0.2, 0.0)
    assert not state.undo()
    state.redo()
    state.redo()
    assert at(state, "WAIT") == (2.0, 0.0)
    assert not state.redo()


def test_a_new_edit_clears_redo(state):
    state.edit("one", lambda d: docs.set_point(d, "WAIT", (1.0, 0.0)))
    state.undo()
    state.edit("other", lambda d: docs.set_point(d, "WAIT", (0.0, 1.0)))
    assert state.redo_label is None


def test_a_drag_is_one_undo_step_and_is_checked_at_its_end(state):
    quick = lambda pb, d: patch_position(pb, d, "WAIT")  # noqa: E731
    for x in (0.1, 0.2, 0.3):
        state.edit(
            "drag", lambda d, x=x: docs.set_point(d, "WAIT", (x, 0.0)), gesture="g1", quick=quick
        )
        assert at(state, "WAIT") == (x, 0.0)
    state.end_gesture()
    assert at(state, "WAIT") == (0.3, 0.0)
    state.undo()
    assert at(state, "WAIT") == (-0.2, 0.0)


def test_quick_patch_equals_the_full_rebuild(state, path):
    for name, change in [
        ("WAIT", lambda d: docs.set_point(d, "WAIT", (0.4, -0.3))),
        ("SUPPORT", lambda d: docs.set_limit(d, "SUPPORT", "min", (-1.0, -1.2))),
        ("CHASE", lambda d: docs.set_offset(d, "CHASE", (0.2, 0.1))),
        ("DEFEND", lambda d: docs.move_sample(d, "DEFEND", 1, (-0.9, 0.4))),
        ("KEEP", lambda d: docs.move_waypoint(d, "KEEP", 0, (-2.7, -0.4))),
    ]:
        state.edit("g", change, gesture=name, quick=lambda pb, d, n=name: patch_position(pb, d, n))
        patched = state.playbook
        state.end_gesture()
        assert patched.sub_roles[name] == state.playbook.sub_roles[name]


def test_save_writes_the_edit_and_keeps_comments(state, path):
    state.edit("move", lambda d: docs.set_point(d, "WAIT", (0.25, 0.0)))
    assert state.save().ok
    assert not state.dirty
    assert load(path).sub_roles["WAIT"].position == FixedPoint((0.25, 0.0))
    assert "# near the centre spot" in path.read_text()


def test_save_refuses_an_invalid_playbook_and_names_the_location(state, path):
    before = path.read_bytes()
    # A formation no strategy's choice can name is fine; one pointing at nothing is not.
    state.edit(
        "break",
        lambda d: d["strategies"]["sSpare"]["formations"][0].__setitem__("formation", "Nope"),
    )
    assert not state.valid
    assert any("pb.yaml:" in p and "Nope" in p for p in state.problems)
    result = state.save()
    assert not result.ok and result.problems
    assert path.read_bytes() == before
    # The preview keeps the last valid playbook meanwhile.
    assert "sSpare" in state.playbook.strategies


def test_save_refuses_when_the_file_changed_on_disk(state, path):
    state.edit("move", lambda d: docs.set_point(d, "WAIT", (0.25, 0.0)))
    path.write_text(path.read_text().replace("name: editor test", "name: changed elsewhere"))
    result = state.save()
    assert not result.ok and result.conflict and state.conflict
    assert "changed on disk" in state.message
    assert "changed elsewhere" in path.read_text()
    assert state.save(force=True).ok and not state.conflict
    assert load(path).sub_roles["WAIT"].position == FixedPoint((0.25, 0.0))


def test_reload_drops_unsaved_edits(state):
    state.edit("move", lambda d: docs.set_point(d, "WAIT", (0.25, 0.0)))
    assert state.reload()
    assert at(state, "WAIT") == (-0.2, 0.0) and not state.dirty


def test_upload_replaces_the_document_undoably(state):
    text = DATA.read_text().replace("name: editor test", "name: uploaded")
    assert state.replace_text(text, "up.yaml")
    assert state.playbook.name == "uploaded"
    state.undo()
    assert state.playbook.name == "editor test"


def test_upload_of_an_invalid_playbook_is_refused_with_locations(state):
    assert not state.replace_text("format: 1\nname: x\n", "bad.yaml")
    assert "bad.yaml:" in state.message
    assert state.playbook.name == "editor test"


def test_rename_follows_the_selection(state):
    state.select(Selection("sMain", "Back", "DEFENDER", "RIGHT_BACK"))
    state.edit("rename", lambda d: docs.rename(d, "sub_role", "RIGHT_BACK", "RB"))
    assert state.selection.sub_role is None  # the old name is gone; the tree picks anew
    state.edit("delete", lambda d: docs.delete(d, "sub_role", "LEFT_BACK"))
    assert state.valid and "LEFT_BACK" not in state.playbook.sub_roles
    assert state.playbook.formations["Back"].roles[0].sub_role is None


def test_every_subscriber_sees_every_change(state):
    """Two tabs are two subscribers of the one state: an edit from either reaches both."""
    seen_a, seen_b = [], []
    state.subscribe(seen_a.append)
    unsubscribe = state.subscribe(seen_b.append)
    state.edit("move", lambda d: docs.set_point(d, "WAIT", (0.25, 0.0)))
    assert seen_a and seen_a == seen_b and seen_a[-1].model
    unsubscribe()
    state.undo()
    assert len(seen_a) == len(seen_b) + 1


def test_undoing_an_upload_of_another_playbook_selects_a_whole_path(state):
    # The upload (a shipped playbook with other strategy and formation names) moves the
    # selection there; undo brings back the first document, and with it a selection the tree
    # can show, not a role under no formation.
    from web.editor.state import default_selection

    shipped = Path(__file__).resolve().parents[3] / "strategies" / "spl7.yaml"
    before = state.playbook
    assert state.replace_text(shipped.read_text(encoding="utf-8"), "spl7.yaml")
    state.undo()
    assert state.playbook.name == before.name
    assert state.selection == default_selection(before)
    assert None not in (state.selection.strategy, state.selection.formation)


def test_undo_after_two_edits_of_the_shipped_playbook_keeps_it_valid(tmp_path):
    # deepcopy of a ruamel document misplaced the comments: the undone document then dumped
    # as "formations:   -" and no longer parsed.
    from web.commands.edit import default_playbook

    p = tmp_path / "shipped.yaml"
    shutil.copy(default_playbook(), p)
    state = EditorState.open(p)
    original = state.yaml_text()
    name = next(
        n for n, s in state.document["sub_roles"].items() if s["position"]["type"] == "point"
    )
    assert state.edit("one", lambda d: docs.set_point(d, name, (0.5, 0.5)))
    assert state.edit("two", lambda d: docs.set_point(d, name, (1.0, 0.5)))
    assert state.edit("three", lambda d: docs.set_point(d, name, (1.5, 0.5)))
    for _ in range(3):
        assert state.undo()
        assert state.valid, state.problems
    assert state.yaml_text() == original
    for _ in range(3):
        assert state.redo()
        assert state.valid, state.problems
    assert at(state, name) == (1.5, 0.5)


def test_a_message_belongs_where_it_was_caused_and_a_selection_clears_it(state):
    assert not state.edit("bad", lambda d: docs.set_point(d, "DEFEND", (0.0, 0.0)), place="tree")
    assert state.message_place == "tree" and "not point" in state.message
    state.select(Selection("sMain", "Normal", "ATTACKER", "WAIT"))
    assert state.message == ""
    state.say("nothing to undo")
    assert state.message_place == "file"
