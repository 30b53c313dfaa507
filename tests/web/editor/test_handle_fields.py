"""A typed field for every handle: box corners, line ends, samples (where and ball),
waypoints, points and offsets; typed corners past the other corner are refused."""

import shutil
from pathlib import Path

import pytest

from web.editor import document as docs
from web.editor.handle_fields import apply, entries
from web.editor.state import EditorState

DATA = Path(__file__).resolve().parents[1] / "data" / "edit_me.yaml"


@pytest.fixture
def state(tmp_path):
    p = tmp_path / "pb.yaml"
    shutil.copy(DATA, p)
    return EditorState.open(p)


def kinds(state):
    out = {}
    for name, sr in state.document["sub_roles"].items():
        out.setdefault(sr["position"]["type"], name)
    return out


def test_every_handle_of_each_position_type_has_an_entry(state):
    k = kinds(state)
    doc = state.document
    assert [e.key for e in entries(doc, k["point"])] == ["point"]
    assert [e.key for e in entries(doc, k["ball_offset"])][:1] == ["offset"]
    lo, hi = docs.limits(doc, k["ball_offset"])
    keys = [e.key for e in entries(doc, k["ball_offset"])]
    assert keys == (["offset", "min"] if lo == hi else ["offset", "min", "max"])
    n = len(docs.samples(doc, k["samples"]))
    assert [e.key for e in entries(doc, k["samples"])] == [
        key for i in range(n) for key in (f"sample{i}", f"ball{i}")
    ]


def test_typed_corner_moves_the_box_and_past_the_other_is_refused(state):
    name = kinds(state)["ball_offset"]
    state.edit("box", lambda d: docs.set_variant(d, name, "box"))
    lo, hi = docs.limits(state.document, name)
    assert state.edit("min", lambda d: apply(d, name, "min", (lo[0] + 0.1, lo[1] + 0.1)))
    assert state.playbook.sub_roles[name].position.minimum == pytest.approx(
        (lo[0] + 0.1, lo[1] + 0.1)
    )
    assert not state.edit("min", lambda d: apply(d, name, "min", (hi[0] + 0.5, lo[1])))
    assert "past max x" in state.message
    assert not state.edit("max", lambda d: apply(d, name, "max", (hi[0], lo[1] - 0.5)))
    assert "past min y" in state.message


def test_typed_line_ends(state):
    name = kinds(state)["ball_offset"]
    state.edit("x", lambda d: docs.set_variant(d, name, "x_line"))
    labels = [e.label for e in entries(state.document, name)]
    assert labels[1:] == ["min end", "max end"]
    lo, hi = docs.limits(state.document, name)
    assert state.edit("end", lambda d: apply(d, name, "max", (-1.0, hi[1])))
    # An x-line keeps one x for both ends.
    assert docs.limits(state.document, name) == ((-1.0, lo[1]), (-1.0, hi[1]))


def test_typed_sample_place_and_ball(state):
    name = kinds(state)["samples"]
    (b0, a0) = docs.samples(state.document, name)[0]
    assert state.edit("at", lambda d: apply(d, name, "sample0", (0.4, -0.3)))
    assert docs.samples(state.document, name)[0] == (b0, (0.4, -0.3))
    assert state.edit("ball", lambda d: apply(d, name, "ball0", (1.1, 0.9)))
    assert docs.samples(state.document, name)[0] == ((1.1, 0.9), (0.4, -0.3))
    if len(docs.samples(state.document, name)) > 1:
        other = docs.samples(state.document, name)[1][0]
        assert not state.edit("dup", lambda d: apply(d, name, "ball0", other))
        assert "already has the ball" in state.message


def test_typed_waypoint_and_point(tmp_path):
    from web.commands.edit import default_playbook

    p = tmp_path / "nb.yaml"
    shutil.copy(default_playbook(), p)
    state = EditorState.open(p)
    path = next(
        n for n, sr in state.document["sub_roles"].items() if sr["position"]["type"] == "path"
    )
    keys = [e.key for e in entries(state.document, path)]
    assert keys == [
        f"wp{i}" for i in range(len(state.document["sub_roles"][path]["position"]["waypoints"]))
    ]
    assert state.edit("wp", lambda d: apply(d, path, "wp2", (1.5, -1.0)))
    assert state.playbook.sub_roles[path].position.waypoints[2] == (1.5, -1.0)
    assert state.edit("pt", lambda d: apply(d, "MIDFIELD_WAIT", "point", (-0.5, 0.25)))
    assert state.playbook.sub_roles["MIDFIELD_WAIT"].position.at == (-0.5, 0.25)
    state.undo()
    state.undo()
    assert state.playbook.sub_roles["MIDFIELD_WAIT"].position.at == (-0.2, 0.0)
