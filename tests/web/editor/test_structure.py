"""What was YAML-only, edited through the document: conditions, choice and slot order,
headings, flags, assign, hold, roles_by_players, sub-roles put into roles and taken out.
Each edit is checked by the playbook's own loader (the result read back from the saved
file), undone through the editor's history, and refused with a located message."""

import shutil

import pytest

from playbook.conditions import BallSide, Not
from playbook.evaluate import evaluate
from playbook.io import load
from playbook.positions import FaceOpponentGoal, FixedHeading
from playbook.situation import Situation
from web.commands.edit import default_playbook
from web.editor import structure as st
from web.editor.state import EditorState


@pytest.fixture
def state(tmp_path):
    path = tmp_path / "nb.yaml"
    shutil.copy(default_playbook(), path)
    return EditorState.open(path)


def saved(state):
    assert state.save().ok
    return load(state.path)


def edit(state, label, change):
    return state.edit(label, st.strictly(change, state.path.name))


def test_set_when_reaches_the_loaded_playbook_and_undoes(state):
    when = st.parse_condition("{ball_side: left}")
    assert edit(state, "when", lambda d: st.set_when(d, "strategy", "sWin", 3, when))
    pb = saved(state)
    choice = pb.strategies["sWin"].formations[3]
    assert choice.formation == "KickoffPlay" and choice.when == BallSide("left")
    # The file holds it as one would write it.
    assert "- formation: KickoffPlay\n        when: {ball_side: left}" in state.path.read_text()
    state.undo()
    assert "since_kickoff_below" in st.choice_views(state.document, "strategy", "sWin")[3].when


def test_a_bad_condition_is_refused_with_the_loaders_located_message(state):
    before = state.yaml_text()
    when = st.parse_condition("{ball_in: {region: own_hlaf}}")
    assert not edit(state, "when", lambda d: st.set_when(d, "strategy", "sWin", 1, when))
    assert state.yaml_text() == before
    # file:line:column: path: what was expected
    assert "nb.yaml:" in state.message and "own_hlaf" in state.message
    assert "strategies.sWin.formations[1].when.ball_in" in state.message


@pytest.mark.parametrize("text", ["ball_side: [", "[1, 2]", "7", "{}"])
def test_condition_text_that_is_no_mapping_is_refused(text):
    with pytest.raises(st.EditError):
        st.parse_condition(text)


def test_blank_condition_means_always_and_removes_when(state):
    assert edit(state, "always", lambda d: st.set_when(d, "strategy", "sWin", 1, None))
    assert st.choice_views(state.document, "strategy", "sWin")[1].when == ""
    pb = saved(state)
    # Finder now always holds, so a ball seen a moment ago still picks Finder.
    assert evaluate(pb, Situation(1.0, 0.0)).formation == "Finder"


def test_choice_order_decides_which_wins(state):
    # Goalbox (index 2) before Finder (index 1): a lost ball in our box is Goalbox.
    assert edit(state, "up", lambda d: st.move_choice(d, "strategy", "sWin", 2, -1))
    pb = saved(state)
    names = [c.formation for c in pb.strategies["sWin"].formations]
    assert names[:3] == ["Kickoff", "Goalbox", "Finder"]
    lost = Situation(-2.8, 0.0, ball_lost_for=10.0)
    assert evaluate(pb, lost).formation == "Goalbox"
    with pytest.raises(st.EditError, match="already first"):
        st.move_choice(state.document, "strategy", "sWin", 0, -1)


def test_heading_and_flags(state):
    assert edit(state, "h", lambda d: st.set_heading(d, "CHASE_NORMAL", "fixed", 1.25))
    assert edit(state, "f", lambda d: st.set_flag(d, "CHASE_NORMAL", "avoid_own_goal_box", True))
    pb = saved(state)
    assert pb.sub_roles["CHASE_NORMAL"].heading == FixedHeading(1.25)
    assert "avoid_own_goal_box" in pb.sub_roles["CHASE_NORMAL"].flags
    assert edit(state, "h", lambda d: st.set_heading(d, "CHASE_NORMAL", "face_opponent_goal"))
    assert edit(state, "f", lambda d: st.set_flag(d, "CHASE_NORMAL", "avoid_own_goal_box", False))
    pb = saved(state)
    assert pb.sub_roles["CHASE_NORMAL"].heading == FaceOpponentGoal()
    assert not pb.sub_roles["CHASE_NORMAL"].flags
    with pytest.raises(st.EditError, match="outside -pi .. pi"):
        st.set_heading(state.document, "CHASE_NORMAL", "fixed", 4.0)
    with pytest.raises(st.EditError, match="unknown flag"):
        st.set_flag(state.document, "CHASE_NORMAL", "fly", True)


def test_assign_and_hold(state):
    assert edit(state, "a", lambda d: st.set_assign(d, "Normal", "min_distance"))
    assert edit(state, "h", lambda d: st.set_hold(d, "Normal", 2.5))
    pb = saved(state)
    assert pb.formations["Normal"].assign == "min_distance"
    assert pb.formations["Normal"].hold == 2.5
    with pytest.raises(st.EditError):
        st.set_hold(state.document, "Normal", -1.0)
    with pytest.raises(st.EditError):
        st.set_assign(state.document, "Normal", "random")


def test_slot_order_and_typed_slots(state):
    before = [s.role for s in load(state.path).formations["Normal"].roles]
    assert edit(state, "down", lambda d: st.move_slot(d, "Normal", None, 1, 1))
    pb = saved(state)
    after = [s.role for s in pb.formations["Normal"].roles]
    assert after == [before[0], before[2], before[1]]
    slots = st.parse_slots("CHASER, DEFENDER/KICKOFF_SWEEPER", state.document)
    assert edit(state, "two", lambda d: st.set_slots(d, "Kickoff", 2, slots))
    pb = saved(state)
    two = pb.formations["Kickoff"].roles_by_players[2]
    assert [(s.role, s.sub_role) for s in two] == [
        ("CHASER", None),
        ("DEFENDER", "KICKOFF_SWEEPER"),
    ]
    with pytest.raises(st.EditError, match="not a role"):
        st.parse_slots("CHASER, NOBODY", state.document)
    with pytest.raises(st.EditError, match="not a sub-role"):
        st.parse_slots("CHASER/NOTHING", state.document)


def test_typed_slots_too_short_for_the_team_are_refused(state):
    slots = st.parse_slots("CHASER", state.document)
    assert not edit(state, "short", lambda d: st.set_slots(d, "Normal", None, slots))
    assert "formations.Normal.roles" in state.message and "field players" in state.message


def test_roles_by_players_added_and_removed(state):
    assert edit(state, "add", lambda d: st.add_players_slots(d, "Normal", 2))
    pb = saved(state)
    normal = pb.formations["Normal"]
    assert [s.role for s in normal.roles_by_players[2]] == [s.role for s in normal.roles[:2]]
    assert edit(state, "rm", lambda d: st.remove_players_slots(d, "Normal", 2))
    assert 2 not in saved(state).formations["Normal"].roles_by_players
    with pytest.raises(st.EditError, match="already has"):
        st.add_players_slots(state.document, "Kickoff", 1)


def test_put_into_role_keeps_the_plans_until_the_condition_is_edited(state):
    from web.editor import document as docs

    assert state.edit("new", lambda d: docs.create(d, "sub_role", "KICKOFF_WING2"))
    pb0 = saved(state)
    ball = Situation(1.0, 1.0)
    assert st.roles_of(state.document, "KICKOFF_WING2") == []
    assert edit(state, "put", lambda d: st.put_into_role(d, "ATTACKER", "KICKOFF_WING2"))
    pb = saved(state)
    choices = pb.roles["ATTACKER"].sub_roles
    assert choices[-2].sub_role == "KICKOFF_WING2" and isinstance(choices[-2].when, Not)
    assert evaluate(pb, ball) == evaluate(pb0, ball)
    assert st.roles_of(state.document, "KICKOFF_WING2") == ["ATTACKER"]
    with pytest.raises(st.EditError, match="already lists"):
        st.put_into_role(state.document, "ATTACKER", "KICKOFF_WING2")
    # Given a condition, it answers: the wing sub-role for a ball on the left.
    index = len(choices) - 2
    left = st.parse_condition("{ball_side: left}")
    assert edit(state, "w", lambda d: st.set_when(d, "role", "ATTACKER", index, left))
    assert edit(state, "out", lambda d: st.take_out_of_role(d, "ATTACKER", "KICKOFF_WING2"))
    assert st.roles_of(state.document, "KICKOFF_WING2") == []
    only = pb.roles["GOALIE"].sub_roles
    if len(only) == 1:
        with pytest.raises(st.EditError, match="only sub-role"):
            st.take_out_of_role(state.document, "GOALIE", only[0].sub_role)


def test_every_condition_template_loads(state):
    from playbook.conditions import CONDITION_TYPES
    from web.editor.conditions import TEMPLATES

    for key, text in TEMPLATES.items():
        when = st.parse_condition(text)
        assert edit(state, key, lambda d, w=when: st.set_when(d, "strategy", "sWin", 3, w)), key
        loaded = saved(state).strategies["sWin"].formations[3].when
        assert isinstance(loaded, CONDITION_TYPES[key]), (key, loaded)


def test_the_tree_says_a_sub_role_is_in_no_role_until_put_into_one(state):
    from web.editor import document as docs
    from web.editor.tree import unused_sub_roles

    assert state.edit("new", lambda d: docs.create(d, "sub_role", "LONELY"))
    assert unused_sub_roles(state.document) == {"LONELY"}
    # KICKOFF_WING is pinned by Kickoff's slots and listed by ATTACKER: used.
    assert "KICKOFF_WING" not in unused_sub_roles(state.document)
    assert edit(state, "put", lambda d: st.put_into_role(d, "ATTACKER", "LONELY"))
    assert unused_sub_roles(state.document) == set()
