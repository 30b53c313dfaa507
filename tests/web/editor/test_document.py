"""Edits of the round-trip document (web.editor.document), checked by reading the result back with
playbook.io: each edit must change exactly what it says and keep the rest of the file."""

from pathlib import Path

import pytest

from playbook.io import dumps_document, load_document, loads
from playbook.positions import BallOffset, FixedPoint, Samples
from web.editor import document as docs

DATA = Path(__file__).resolve().parents[1] / "data" / "edit_me.yaml"


@pytest.fixture
def doc():
    return load_document(DATA).document


def reread(doc):
    text = dumps_document(doc)
    return text, loads(text, "edited.yaml")


def test_untouched_document_round_trips_byte_for_byte(doc):
    assert dumps_document(doc) == DATA.read_text()


def test_set_point_writes_millimetres_and_keeps_the_comment(doc):
    docs.set_point(doc, "WAIT", (0.123456, -0.75))
    text, pb = reread(doc)
    assert pb.sub_roles["WAIT"].position == FixedPoint((0.123, -0.75))
    # ruamel re-spaces a comment after an edited flow collection; the comment itself stays.
    assert "position: {type: point, at: [0.123, -0.75]} # near the centre spot" in text
    assert "# A small playbook for the editor's tests" in text


def test_set_point_keeps_the_point_on_the_field(doc):
    docs.set_point(doc, "WAIT", (10.0, -10.0))
    assert reread(doc)[1].sub_roles["WAIT"].position == FixedPoint((3.0, -2.0))


def test_set_point_on_another_type_is_refused_and_changes_nothing(doc):
    before = dumps_document(doc)
    with pytest.raises(docs.EditError, match="samples position, not point"):
        docs.set_point(doc, "DEFEND", (0.0, 0.0))
    assert dumps_document(doc) == before


def test_set_offset(doc):
    docs.set_offset(doc, "CHASE", (0.5, -0.25))
    pos = reread(doc)[1].sub_roles["CHASE"].position
    assert pos.offset == (0.5, -0.25)
    # Absent limits stay absent (the field).
    assert "min" not in doc["sub_roles"]["CHASE"]["position"]


@pytest.mark.parametrize(
    ("which", "to", "lo", "hi"),
    [
        ("min", (-1.0, -1.0), (-1.0, -1.0), (2.0, 0.0)),
        ("max", (2.5, 1.0), (-0.5, -1.5), (2.5, 1.0)),
        # A corner stops at the other one instead of crossing it.
        ("min", (2.8, 0.5), (2.0, 0.0), (2.0, 0.0)),
    ],
)
def test_box_corner(doc, which, to, lo, hi):
    docs.set_limit(doc, "SUPPORT", which, to)
    pos = reread(doc)[1].sub_roles["SUPPORT"].position
    assert (pos.minimum, pos.maximum) == (lo, hi)


def test_y_line_end_moves_the_line_and_one_end(doc):
    # RIGHT_BACK is a y-line: min y == max y == -1.8.
    docs.set_limit(doc, "RIGHT_BACK", "max", (-2.0, -1.5))
    pos = reread(doc)[1].sub_roles["RIGHT_BACK"].position
    assert pos.minimum == (-2.8, -1.5) and pos.maximum == (-2.0, -1.5)
    assert pos.variant == "y_line"


def test_corner_of_absent_limits_starts_from_the_field(doc):
    docs.set_limit(doc, "CHASE", "max", (1.0, 1.0))
    pos = reread(doc)[1].sub_roles["CHASE"].position
    assert pos.minimum == (-3.0, -2.0) and pos.maximum == (1.0, 1.0)


@pytest.mark.parametrize(
    ("variant", "fixed"), [("x_line", "x"), ("y_line", "y"), ("point", "xy"), ("box", "")]
)
def test_variants(doc, variant, fixed):
    docs.set_variant(doc, "SUPPORT", variant)
    pos = reread(doc)[1].sub_roles["SUPPORT"].position
    assert isinstance(pos, BallOffset) and pos.variant == variant
    assert (pos.minimum[0] == pos.maximum[0]) == ("x" in fixed)
    assert (pos.minimum[1] == pos.maximum[1]) == ("y" in fixed)


def test_record_sample_appends_then_replaces_the_same_ball(doc):
    assert docs.record_sample(doc, "DEFEND", (1.0, -1.0), (-1.2, -0.4)) == 4
    assert docs.record_sample(doc, "DEFEND", (1.0, -1.0), (-1.3, -0.5)) == 4
    pos = reread(doc)[1].sub_roles["DEFEND"].position
    assert isinstance(pos, Samples) and len(pos.samples) == 5
    assert pos.samples[4].ball == (1.0, -1.0) and pos.samples[4].target == (-1.3, -0.5)


def test_replace_and_delete_sample(doc):
    docs.replace_sample(doc, "DEFEND", 1, (2.5, 1.5), (-0.8, 0.7))
    docs.delete_sample(doc, "DEFEND", 0)
    pos = reread(doc)[1].sub_roles["DEFEND"].position
    assert [s.ball for s in pos.samples] == [(2.5, 1.5), (-2.0, 1.0), (0.0, -1.5)]
    assert pos.samples[0].target == (-0.8, 0.7)


def test_replace_sample_refuses_a_ball_another_sample_has(doc):
    with pytest.raises(docs.EditError, match="already has the ball"):
        docs.replace_sample(doc, "DEFEND", 1, (0.0, 0.0), (0.0, 0.0))


def test_delete_missing_sample(doc):
    with pytest.raises(docs.EditError, match="no sample 9"):
        docs.delete_sample(doc, "DEFEND", 9)


def test_move_sample_target(doc):
    docs.move_sample(doc, "DEFEND", 2, (-2.5, 0.9))
    assert reread(doc)[1].sub_roles["DEFEND"].position.samples[2].target == (-2.5, 0.9)


def test_mirror_in_y(doc):
    docs.set_mirror_y(doc, "DEFEND", True)
    pos = reread(doc)[1].sub_roles["DEFEND"].position
    assert pos.mirror_y and len(pos.effective) == 4 + 3  # the ball on y = 0 is its own mirror
    docs.set_mirror_y(doc, "DEFEND", False)
    assert "mirror_y" not in doc["sub_roles"]["DEFEND"]["position"]


def test_move_waypoint(doc):
    docs.move_waypoint(doc, "KEEP", 1, (-2.7, 0.6))
    assert reread(doc)[1].sub_roles["KEEP"].position.waypoints[1] == (-2.7, 0.6)


def test_change_position_type(doc):
    docs.set_position_type(doc, "WAIT", "samples", (-0.5, 0.5))
    pos = reread(doc)[1].sub_roles["WAIT"].position
    assert isinstance(pos, Samples) and pos.samples[0].target == (-0.5, 0.5)


# --- the tree -------------------------------------------------------------------------------


def test_create_under_parents(doc):
    docs.create(doc, "strategy", "sNew")
    docs.create(doc, "formation", "Wide", parent="sNew")
    docs.create(doc, "role", "WINGER", parent="Wide")
    docs.create(doc, "sub_role", "WING_LEFT", parent="WINGER")
    _, pb = reread(doc)
    assert [c.formation for c in pb.strategies["sNew"].formations] == ["Normal", "Wide"]
    assert [s.role for s in pb.formations["Wide"].roles][-1] == "WINGER"
    assert [c.sub_role for c in pb.roles["WINGER"].sub_roles] == ["CHASE", "WING_LEFT"]
    assert pb.sub_roles["WING_LEFT"].position == FixedPoint((0.0, 0.0))


@pytest.mark.parametrize(
    ("name", "message"), [("WAIT", "already"), ("2bad", "not a name"), ("", "not a name")]
)
def test_create_refuses_bad_names(doc, name, message):
    with pytest.raises(docs.EditError, match=message):
        docs.create(doc, "sub_role", name)


def test_rename_sub_role_updates_every_reference(doc):
    docs.rename(doc, "sub_role", "RIGHT_BACK", "RIGHT_DEEP")
    text, pb = reread(doc)
    assert "RIGHT_BACK" not in text
    assert pb.formations["Back"].roles[1].sub_role == "RIGHT_DEEP"
    assert pb.sub_roles["LEFT_BACK"].position.of == "RIGHT_DEEP"
    # Same place in the table.
    assert list(pb.sub_roles).index("RIGHT_DEEP") == 2


def test_rename_role_updates_slots_and_goalie(doc):
    docs.rename(doc, "role", "DEFENDER", "BACK")
    docs.rename(doc, "role", "GOALIE", "KEEPER")
    _, pb = reread(doc)
    assert [s.role for s in pb.formations["Normal"].roles] == ["CHASER", "BACK", "ATTACKER"]
    assert [s.role for s in pb.formations["Back"].roles] == ["BACK", "BACK", "ATTACKER"]
    assert pb.goalie.role == "KEEPER"


def test_rename_strategy_and_formation(doc):
    docs.rename(doc, "strategy", "sMain", "sWin")
    docs.rename(doc, "formation", "Normal", "Standard")
    text, pb = reread(doc)
    assert pb.default_strategy == "sWin"
    assert [c.formation for c in pb.strategies["sWin"].formations] == ["Back", "Standard"]
    assert "- formation: Standard" in text and "# the fallback" in text


def test_delete_removes_list_entries(doc):
    docs.delete(doc, "sub_role", "SUPPORT")
    docs.delete(doc, "formation", "Back")
    _, pb = reread(doc)
    assert "SUPPORT" not in pb.sub_roles
    assert [c.sub_role for c in pb.roles["ATTACKER"].sub_roles] == ["WAIT"]
    assert [c.formation for c in pb.strategies["sMain"].formations] == ["Normal"]


@pytest.mark.parametrize(
    ("kind", "name", "message"),
    [
        ("strategy", "sMain", "default strategy"),
        ("role", "GOALIE", "goalie's role"),
        ("sub_role", "RIGHT_BACK", "LEFT_BACK mirrors RIGHT_BACK"),
        ("sub_role", "CHASE", "only choice"),
        ("formation", "Normal", "only choice"),
        ("sub_role", "NOPE", "unknown"),
    ],
)
def test_delete_refusals_leave_the_document_alone(doc, kind, name, message):
    before = dumps_document(doc)
    with pytest.raises(docs.EditError, match=message):
        docs.delete(doc, kind, name)
    assert dumps_document(doc) == before
