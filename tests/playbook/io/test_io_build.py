"""What a valid file builds: the model, its defaults, and the tables that keep the loader,
the schema and the model's registries in step."""

import math
from pathlib import Path

import pytest

from playbook.conditions import (
    ALWAYS,
    CONDITION_TYPES,
    All,
    Any,
    BallIn,
    BallInRect,
    BallLostFor,
    BallSide,
    FieldPlayers,
    GameStateIs,
    GoalieActive,
    Not,
    SinceKickoffBelow,
)
from playbook.field import NAO2008, SPL
from playbook.io import PlaybookError, dumps_playbook, load, loads
from playbook.io.build import CONDITION_BUILDERS, HEADING_KEYS, POSITION_BUILDERS, POSITION_KEYS
from playbook.model import Slot
from playbook.positions import (
    HEADING_TYPES,
    POSITION_TYPES,
    BallOffset,
    FaceBall,
    FaceOpponentGoal,
    FixedHeading,
    FixedPoint,
    Mirror,
    Sample,
    Samples,
)
from playbook.positions import Path as PathModel

HERE = Path(__file__).parent
GOOD = sorted((HERE / "good").glob("*.yaml"))
STRATEGIES = sorted((HERE.parents[2] / "strategies").glob("*.yaml"))


@pytest.fixture(scope="module")
def pb():
    return load(HERE / "good" / "nao2008.yaml")


def test_the_loader_knows_exactly_the_registered_types():
    assert set(CONDITION_BUILDERS) == set(CONDITION_TYPES)
    assert set(POSITION_KEYS) == set(POSITION_TYPES) == set(POSITION_BUILDERS)
    assert set(HEADING_KEYS) == set(HEADING_TYPES)


def test_top_level(pb):
    assert pb.name == "Northern Bites 2008 (test)"
    assert pb.field is NAO2008
    assert (pb.team_size, pb.goalie_number, pb.max_field_players) == (4, 1, 3)
    assert pb.goalie == Slot("GOALIE")
    assert pb.default_strategy == "sWin"
    assert dict(pb.strategy_by_players) == {1: "sSurvive", 2: "sWin"}
    assert pb.description.startswith("A goalie and three field players")
    assert list(pb.sub_roles)[:3] == ["GOALIE_NORMAL", "CHASE_NORMAL", "CHASE_AROUND_BOX"]


def test_formations_and_their_defaults(pb):
    kick = pb.formations["KickoffPlay"]
    assert (kick.assign, kick.hold) == ("min_distance", 10.0)
    assert kick.roles[1] == Slot("DEFENDER", "LEFT_DEEP_BACK")
    assert kick.slots_for(1) == (Slot("CHASER"),)
    assert kick.slots_for(2) == (Slot("CHASER"), Slot("DEFENDER"))
    search = pb.formations["Search"]
    assert (search.assign, search.hold, search.goalie) == ("min_distance", 0.0, None)
    assert pb.formations["Goalbox"].goalie == Slot("GOALIE", "GOALIE_NORMAL")


def test_conditions(pb):
    win = pb.strategies["sWin"].formations
    assert win[0].when == All((SinceKickoffBelow(10.0), GameStateIs(("PLAYING",))))
    assert win[1].when == BallIn("own_goal_box", 0.3)
    assert win[2].when == BallLostFor(5.0)
    assert win[3].when is ALWAYS
    survive = pb.strategies["sSurvive"].formations[0].when
    assert survive == Any(
        (
            FieldPlayers(1, 2),
            Not(GoalieActive(True)),
            BallInRect(-3.0, -2.0, 0.0, 2.0),
            GameStateIs(("READY", "SET")),
            All((BallSide("left"), ALWAYS)),
        )
    )
    assert pb.roles["CHASER"].sub_roles[0].when == BallIn("own_goal_box", 0.0)


def test_positions_and_headings(pb):
    s = pb.sub_roles
    assert s["GOALIE_NORMAL"].position == BallOffset((0.0, 0.0), (-2.9, -0.7), (-2.9, 0.7))
    # min and max default to the field
    assert s["CHASE_AROUND_BOX"].position == BallOffset((0.0, 0.0), (-3.0, -2.0), (3.0, 2.0))
    assert s["CHASE_AROUND_BOX"].flags == frozenset({"avoid_own_goal_box"})
    assert s["LEFT_DEEP_BACK"].position == Mirror("RIGHT_DEEP_BACK")
    samples = s["DEFENDER_NORMAL"].position
    assert isinstance(samples, Samples) and samples.mirror_y
    assert samples.samples[0] == Sample((0.0, 1.0), (-1.5, 0.5))
    assert s["ATTACKER_NORMAL"].position == FixedPoint((1.5, 0.0))
    assert s["ROAM"].position == PathModel(((-1.0, -1.5), (1.0, -1.5), (1.0, 1.5)), 0.25, False)
    assert s["CHASE_NORMAL"].heading == FaceBall()
    assert s["DEFENDER_NORMAL"].heading == FixedHeading(0.0)
    assert s["ATTACKER_NORMAL"].heading == FaceOpponentGoal()


def test_numbers_are_floats_in_the_model(pb):
    at = pb.sub_roles["ATTACKER_NORMAL"].position.at
    assert all(type(v) is float for v in at)


@pytest.mark.parametrize("path", GOOD, ids=lambda p: p.stem)
def test_good_files_load(path):
    assert load(path).check_references() == []


@pytest.mark.skipif(not STRATEGIES, reason="no shipped playbooks in strategies/ yet")
@pytest.mark.parametrize("path", STRATEGIES, ids=lambda p: p.stem)
def test_shipped_playbooks_load(path):
    assert load(path).check_references() == []


@pytest.mark.parametrize("path", GOOD + STRATEGIES, ids=lambda p: p.stem)
def test_dumps_playbook_loads_back_equal(path):
    pb = load(path)
    assert loads(dumps_playbook(pb)) == pb


def test_dumps_playbook_names_the_schema_when_asked():
    pb = load(HERE / "good" / "minimal.yaml")
    text = dumps_playbook(pb, schema="../playbook/playbook.schema.json")
    assert text.startswith("# yaml-language-server: $schema=../playbook/playbook.schema.json\n")
    assert "format: 1\nname: Minimal\nfield: spl\n" in text
    assert pb.field is SPL


def test_dumps_playbook_writes_the_documented_layout():
    text = dumps_playbook(load(HERE / "good" / "nao2008.yaml"))
    for line in [
        "goalie: {role: GOALIE}",
        "      - formation: KickoffPlay",
        "        when: {since_kickoff_below: 10, game_state: PLAYING}",
        "      - {role: DEFENDER, sub_role: LEFT_DEEP_BACK}",
        "      2: [CHASER, DEFENDER]",
        "    position: {type: mirror, of: RIGHT_DEEP_BACK}",
        "        - {ball: [0, 0], at: [-2, -0.5]}",
        "    flags: [avoid_own_goal_box]",
    ]:
        assert line + "\n" in text


@pytest.mark.parametrize(
    "name, ok",
    [
        ("CHASER", True),
        ("_x9", True),
        ("a" * 64, True),
        ("a" * 65, False),
        ("9lives", False),
        ("left-back", False),
        ("Ünicode", False),
        ("", False),
        ("with space", False),
    ],
)
def test_names_are_identifiers(name, ok):
    text = (HERE / "good" / "minimal.yaml").read_text().replace("CHASE:", f"{name!r}:")
    text = text.replace("sub_role: CHASE", f"sub_role: {name!r}")
    if ok:
        assert name in loads(text).sub_roles
    else:
        with pytest.raises(PlaybookError, match="is not a name"):
            loads(text)


def test_problem_text_is_file_line_col_path_message():
    with pytest.raises(PlaybookError) as info:
        loads("format: 1\n", "strategies/win.yaml")
    assert str(info.value.problems[0]) == "strategies/win.yaml:1:1: missing key 'name'"
    assert str(info.value).splitlines()[0] == "strategies/win.yaml:1:1: missing key 'name'"


def test_team_size_one_with_a_goalie_needs_no_field_slots():
    text = (HERE / "good" / "minimal.yaml").read_text()
    text = text.replace("team_size: 1\n", "team_size: 1\ngoalie: {role: CHASER}\n")
    pb = loads(text)
    assert pb.max_field_players == 0 and math.isclose(pb.team_size, 1)


def test_a_position_from_plain_data_is_read_by_the_file_reader():
    from playbook.field import SPL
    from playbook.io.build import read_position
    from playbook.positions import BallOffset, FixedPoint

    assert read_position({"type": "point", "at": [1, -0.5]}, SPL) == FixedPoint((1.0, -0.5))
    off = read_position({"type": "ball_offset", "offset": [-0.5, 0], "max": [0, 3]}, SPL)
    assert off == BallOffset((-0.5, 0.0), (-SPL.bounds.x_max, -SPL.bounds.y_max), (0.0, 3.0))
    assert read_position({"type": "point", "at": [99, 0]}, SPL) is None  # off the field
    assert (
        read_position({"type": "ball_offset", "offset": [0, 0], "min": [1, 1], "max": [0, 0]}, SPL)
        is None
    )
    assert read_position({"type": "mirror", "of": "X"}, SPL) is None  # needs the playbook
    assert read_position({"type": "warp"}, SPL) is None
