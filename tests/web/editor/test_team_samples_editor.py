"""Whole-team samples edited in the document: start, record, edit a cell, reorder, delete;
each one undo step, and what is saved loads as the library reads it."""

import shutil
from pathlib import Path

import pytest

from playbook.io import load
from playbook.positions import TeamSamples
from web.editor import document as docs
from web.editor import team_samples as team
from web.editor.state import EditorState

ROOT = Path(__file__).resolve().parents[3]
TEAM = ROOT / "tests" / "playbook" / "io" / "good" / "team_samples.yaml"
EDIT_ME = Path(__file__).resolve().parents[1] / "data" / "edit_me.yaml"


@pytest.fixture
def state(tmp_path):
    p = tmp_path / "team.yaml"
    shutil.copy(TEAM, p)
    return EditorState.open(p)


def balls(state):
    return [s.ball for s in state.playbook.formations["Spread"].samples]


def test_record_appends_the_ball_and_every_robot(state):
    places = {"STRIKER": (1.5, -0.8), "LEFT_WING": (0.2, 0.9), "RIGHT_WING": (-0.5, -1.6)}
    assert state.edit("rec", lambda d: team.record(d, "Spread", (1.0, -1.0), places))
    assert state.valid
    assert balls(state)[-1] == (1.0, -1.0)
    striker = state.playbook.sub_roles["STRIKER"].position
    assert isinstance(striker, TeamSamples)
    # At a sample's own ball the blend is that sample.
    assert striker.position((1.0, -1.0), None) == (1.5, -0.8)
    state.undo()
    assert len(balls(state)) == 4


@pytest.mark.parametrize(
    "change, message",
    [
        (lambda d: team.record(d, "Spread", (2.0, 0.0), {"STRIKER": (0, 0), "LEFT_WING": (0, 0),
                                                         "RIGHT_WING": (0, 0)}),
         "sample 1 has the ball at (2.000, 0.000) already"),
        (lambda d: team.record(d, "Spread", (1.0, 1.0), {"STRIKER": (0, 0)}),
         "a team sample places every robot: STRIKER, LEFT_WING, RIGHT_WING"),
        (lambda d: team.delete(d, "Spread", 9), "no team sample 9"),
        (lambda d: team.move(d, "Spread", 0, -1), "team sample 0 cannot move to -1"),
        (lambda d: team.set_value(d, "Spread", 0, "KEEPER", (0, 0)), "sample 0 places no KEEPER"),
        (lambda d: team.start(d, "Spread", (0, 0), {"STRIKER": (0, 0)}), "has team samples already"),
        (lambda d: team.record(d, "Nope", (0, 0), {}), "unknown formation 'Nope'"),
        (lambda d: team.start(d, "Other", (0, 0), {"STRIKER": (0, 0)}),
         "STRIKER stands where formation Spread's team samples put it"),
    ],
)  # fmt: skip
def test_refusals_leave_the_document_alone(state, change, message):
    state.document["formations"]["Other"] = {"roles": ["FORWARD"]}
    before = state.yaml_text()
    assert not state.edit("x", change, place=team.PLACE)
    assert message in state.message and state.message_place == team.PLACE
    assert state.yaml_text() == before


def test_a_cell_edit_reorder_and_delete_are_undoable(state):
    assert state.edit("cell", lambda d: team.set_value(d, "Spread", 2, "LEFT_WING", (0.5, 1.2)))
    assert state.playbook.formations["Spread"].samples[2].positions["LEFT_WING"] == (0.5, 1.2)
    assert state.edit("ball", lambda d: team.set_value(d, "Spread", 2, team.BALL, (0.1, 1.4)))
    assert balls(state)[2] == (0.1, 1.4)
    assert state.edit("up", lambda d: team.move(d, "Spread", 2, 1))
    assert balls(state) == [(0, 0), (0.1, 1.4), (2, 0), (-2, 0)]
    assert state.edit("del", lambda d: team.delete(d, "Spread", 0))
    assert balls(state) == [(0.1, 1.4), (2, 0), (-2, 0)]
    for _ in range(4):
        assert state.undo()
    assert balls(state) == [(0, 0), (2, 0), (0, 1.5), (-2, 0)]
    assert state.valid


def test_the_last_sample_is_kept(state):
    for _ in range(3):
        assert state.edit("del", lambda d: team.delete(d, "Spread", 0))
    assert not state.edit("del", lambda d: team.delete(d, "Spread", 0))
    assert "the last team sample" in state.message


def test_start_turns_robots_into_team_samples_and_save_writes_them(tmp_path):
    p = tmp_path / "edit_me.yaml"
    shutil.copy(EDIT_ME, p)
    state = EditorState.open(p)
    places = {"LEFT_BACK": (-2.5, 1.0), "RIGHT_BACK": (-2.5, -1.0), "SUPPORT": (0.5, 0.5)}
    assert state.edit("start", lambda d: team.start(d, "Back", (-1.0, 0.0), places))
    assert state.valid, state.problems
    assert team.robots(state.document, "Back") == list(places)
    assert state.edit("rec", lambda d: team.record(d, "Back", (1.0, 0.5), places))
    assert state.save().ok
    pb = load(p)
    assert [s.ball for s in pb.formations["Back"].samples] == [(-1.0, 0.0), (1.0, 0.5)]
    assert pb.sub_roles["SUPPORT"].position == TeamSamples(
        tuple(pb.sub_roles["SUPPORT"].position.samples), formation="Back"
    )
    assert "{ball: [-1.0, 0.0], positions: {LEFT_BACK: [-2.5, 1.0]" in p.read_text()
    assert docs.names(state.document, "formation") == ["Normal", "Back"]


def test_table_markdown_lists_every_row():
    table = [((0.0, 0.0), {"A": (1.0, 2.0)}), ((1.0, -1.0), {"A": (0.5, 0.25)})]
    md = team.table_markdown("F", table)
    assert "| # | ball | A |" in md
    assert "| 1 | 1.000, -1.000 | 0.500, 0.250 |" in md


def test_renames_follow_team_samples(state):
    assert state.edit("r", lambda d: docs.rename(d, "formation", "Spread", "Wide"))
    assert state.edit("r", lambda d: docs.rename(d, "sub_role", "LEFT_WING", "LW"))
    assert state.valid, state.problems
    pb = state.playbook
    assert pb.sub_roles["LW"].position.formation == "Wide"
    assert list(pb.formations["Wide"].samples[0].positions) == ["STRIKER", "LW", "RIGHT_WING"]


def test_deletes_keep_team_samples_whole(tmp_path):
    p = tmp_path / "edit_me.yaml"
    shutil.copy(EDIT_ME, p)
    state = EditorState.open(p)
    places = {"LEFT_BACK": (-2.5, 1.0), "RIGHT_BACK": (-2.5, -1.0)}
    assert state.edit("start", lambda d: team.start(d, "Back", (-1.0, 0.0), places))
    assert not state.edit("del", lambda d: docs.delete(d, "formation", "Back"))
    assert "RIGHT_BACK, LEFT_BACK stand where Back's team samples put them" in state.message
    assert state.edit("del", lambda d: docs.delete(d, "sub_role", "LEFT_BACK"))
    assert state.valid, state.problems
    assert team.robots(state.document, "Back") == ["RIGHT_BACK"]
    assert state.edit("del", lambda d: docs.delete(d, "sub_role", "RIGHT_BACK"))
    assert state.valid, state.problems
    assert "samples" not in state.document["formations"]["Back"]
