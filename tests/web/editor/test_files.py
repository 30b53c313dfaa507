"""Uploads and the status line: HELIOS formations become samples sub-roles; text that is not
one is refused without touching the document."""

import json
import shutil
from pathlib import Path

import pytest

from playbook.positions import Samples
from web.editor import document as docs
from web.editor.files import import_helios, import_helios_team, status_markdown, team_notice
from web.editor.state import EditorState

DATA = Path(__file__).resolve().parents[1] / "data" / "edit_me.yaml"

HELIOS = """\
Formation DelaunayTriangulation 2
Begin Roles
1 Goalie 0
2 LeftBack -1
3 RightBack 2
End Roles
Begin Samples 2 3
----- 0 -----
Ball 0 0
1 -50 0
2 -21 -13.6
3 -21 13.6
----- 1 -----
Ball -52.5 34
1 -50 3.4
2 -42 6.8
3 -42 30.6
----- 2 -----
Ball 30 -20
1 -48 -2
2 -10 -20
3 -10 5
End Samples
End
"""


@pytest.fixture
def state(tmp_path):
    p = tmp_path / "pb.yaml"
    shutil.copy(DATA, p)
    return EditorState.open(p)


def test_helios_players_become_samples_sub_roles(state):
    assert state.edit("import", lambda d: import_helios(d, HELIOS, "three.conf", None))
    assert state.valid
    for name in ("HELIOS_P2", "HELIOS_P3"):
        pos = state.playbook.sub_roles[name].position
        assert isinstance(pos, Samples) and len(pos.samples) == 3
    # HELIOS y points to the right of the attack; ours to the left: the left back is at +y.
    assert state.playbook.sub_roles["HELIOS_P2"].position.samples[0].target[1] > 0


def test_a_helios_json_upload_on_one_line(state):
    # helios-base's JSON form, as a one-line file: the same numbers as the block form above.
    rows = [
        ((0, 0), ((-50, 0), (-21, -13.6), (-21, 13.6))),
        ((-52.5, 34), ((-50, 3.4), (-42, 6.8), (-42, 30.6))),
        ((30, -20), ((-48, -2), (-10, -20), (-10, 5))),
    ]
    data = [
        {"index": i, "ball": {"x": b[0], "y": b[1]}}
        | {str(k + 1): {"x": p[0], "y": p[1]} for k, p in enumerate(ps)}
        for i, (b, ps) in enumerate(rows)
    ]
    roles = [{"number": i + 1, "name": n} for i, n in enumerate(("Goalie", "LB", "RB"))]
    text = json.dumps({"method": "DelaunayTriangulation", "role": roles, "data": data})
    assert "\n" not in text
    assert state.edit("import", lambda d: import_helios(d, text, "three.json", None))
    from_json = state.playbook.sub_roles["HELIOS_P2"].position
    state.undo()
    assert state.edit("import", lambda d: import_helios(d, HELIOS, "three.conf", None))
    assert from_json == state.playbook.sub_roles["HELIOS_P2"].position


def test_chosen_players_only(state):
    state.edit("import", lambda d: import_helios(d, HELIOS, "three.conf", [3]))
    assert "HELIOS_P3" in state.playbook.sub_roles and "HELIOS_P2" not in state.playbook.sub_roles


@pytest.mark.parametrize(
    ("text", "message"),
    # A one-line upload is text too, never a path to open.
    [("not a formation\n", "three.conf:1:"), ("/etc/passwd", "three.conf:1:1: expected a HELIOS")],
)
def test_not_a_formation_is_refused(state, text, message):
    before = state.yaml_text()
    assert not state.edit("import", lambda d: import_helios(d, text, "three.conf", None))
    assert message in state.message
    assert state.yaml_text() == before


def test_status_shows_problems_with_locations(state):
    state.edit("break", lambda d: docs.set_position_type(d, "WAIT", "point", (0.0, 0.0)))
    state.edit("break", lambda d: d["sub_roles"]["WAIT"]["position"].__setitem__("at", [9, 9]))
    text = status_markdown(state)
    assert "not valid, cannot be saved" in text
    assert "pb.yaml:" in text and "sub_roles.WAIT.position.at" in text


def test_helios_players_as_whole_team_samples(state):
    # HELIOS above on edit_me's nao2008 (x * 6/105, -y * 4/68): sample 0, player 1 (-50, 0)
    # -> (-2.857, 0), player 2 (-21, -13.6) -> (-1.2, 0.8), player 3 (-21, 13.6) -> (-1.2, -0.8).
    made = []
    names = ["HELIOS_P1", "HELIOS_P2", "HELIOS_P3"]
    assert state.edit("team", lambda d: made.append(import_helios_team(d, HELIOS, "f.conf", None)))
    assert made == [("Helios", names[1:])]  # all but the goalie, as for samples sub-roles
    state.undo()
    assert state.edit("team", lambda d: made.append(import_helios_team(d, HELIOS, "f", [1, 2, 3])))
    assert state.valid and made[-1] == ("Helios", names)
    helios = state.playbook.formations["Helios"]
    assert [slot.role for slot in helios.roles] == names
    assert len(helios.samples) == 3
    assert dict(helios.samples[0].positions) == dict(
        zip(names, [(-2.857, 0.0), (-1.2, 0.8), (-1.2, -0.8)], strict=True)
    )
    assert state.playbook.sub_roles["HELIOS_P2"].position.kind == "team_samples"
    notice = team_notice(state.document, "f", "Helios", names)
    assert "formation Helios (3 samples of HELIOS_P1, HELIOS_P2, HELIOS_P3)" in notice
    # Roles of those names exist now: refused, the document unchanged.
    assert not state.edit("again", lambda d: import_helios_team(d, HELIOS, "f", [2]))
    assert "roles already has HELIOS_P2" in state.message
    assert list(state.playbook.formations) == ["Normal", "Back", "Helios"]
