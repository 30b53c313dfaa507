"""Two Saves in the editor keep the original file (rotated backups, count configurable)."""

import shutil

from web.commands import edit
from web.commands.edit import default_playbook
from web.editor.state import EditorState


def test_two_saves_keep_the_original(tmp_path):
    path = tmp_path / "pb.yaml"
    shutil.copy(default_playbook(), path)
    original = path.read_text()
    state = EditorState.open(path)
    for name in ("First", "Second"):
        state.edit("rename", lambda d, n=name: d.__setitem__("name", n))
        assert state.save().ok
    assert (tmp_path / "pb.yaml.bak.1").read_text() == original
    assert "name: First" in (tmp_path / "pb.yaml.bak").read_text()


def test_the_count_comes_from_the_command_line(tmp_path):
    assert edit.parser().parse_args(["--backups", "7"]).backups == 7
    path = tmp_path / "pb.yaml"
    shutil.copy(default_playbook(), path)
    state = EditorState.open(path)
    state.backups = 1
    for name in ("First", "Second"):
        state.edit("rename", lambda d, n=name: d.__setitem__("name", n))
        assert state.save().ok
    assert sorted(p.name for p in tmp_path.iterdir()) == ["pb.yaml", "pb.yaml.bak"]
