"""Hostile input fails fast with a clear, located error. Bounded time comes from the design
(size checked first, anchors refused before anything is expanded, depth and node count capped
while composing), so these tests only feed adversarial input and check the error."""

from pathlib import Path

import pytest

from playbook.io import PlaybookError, load, loads, yamlsafe

GOOD = Path(__file__).parent / "good" / "nao2008.yaml"


def problems(data, filename="t.yaml"):
    with pytest.raises(PlaybookError) as info:
        loads(data, filename)
    return info.value.problems


def first(data):
    p = problems(data)[0]
    return p.line, p.column, p.message


def good_text() -> str:
    return GOOD.read_text(encoding="utf-8")


def edited(old: str, new: str) -> str:
    text = good_text()
    assert text.count(old) == 1, old
    return text.replace(old, new)


def test_a_file_over_the_size_limit_is_refused_at_1_1(tmp_path):
    big = tmp_path / "big.yaml"
    big.write_bytes(b"# padding\n" * (5 * 1024 * 1024 // 10))
    with pytest.raises(PlaybookError) as info:
        load(big)
    (p,) = info.value.problems
    assert (p.line, p.column) == (1, 1)
    assert "file too large" in p.message


def test_text_over_the_size_limit_is_refused():
    line, col, msg = first("a: b\n" * (yamlsafe.MAX_BYTES // 5 + 1))
    assert (line, col) == (1, 1) and "file too large" in msg


def test_a_billion_laughs_is_refused_at_its_first_anchor():
    lines = ['a: &a ["lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol"]']
    for i in range(1, 9):
        prev, cur = chr(96 + i), chr(97 + i)
        lines.append(f"{cur}: &{cur} [" + ", ".join([f"*{prev}"] * 9) + "]")
    ps = problems("\n".join(lines) + "\n")
    assert (ps[0].line, ps[0].column) == (1, 4)
    assert "anchor &a is not allowed" in ps[0].message
    assert any("alias *h is not allowed" in p.message for p in ps)


@pytest.mark.parametrize(
    "text",
    [
        "[" * 10_000,
        "a: " + "[" * 10_000 + "]" * 10_000,
        "{a: " * 10_000,
        "- " * 10_000 + "x\n",
        "".join(" " * i + f"k{i}:\n" for i in range(200)),
    ],
    ids=["flow-open", "flow-balanced", "flow-maps", "block-seq", "block-maps"],
)
def test_deep_nesting_is_refused(text):
    assert "nested deeper than 32 levels" in first(text)[2]


def test_brackets_inside_quotes_and_comments_do_not_count_as_nesting():
    deep = "[" * 40
    text = edited("name: Northern Bites 2008 (test)", f"name: '{deep}'  # {deep}")
    assert loads(text).name == deep


def test_too_many_values_are_refused(monkeypatch):
    monkeypatch.setattr(yamlsafe, "MAX_NODES", 100)
    line, col, msg = first("a: [" + ", ".join(["1"] * 200) + "]\n")
    assert "more than 100 values" in msg and line == 1


def test_every_duplicate_key_is_reported_with_the_first_place():
    text = edited("team_size: 4\n", "team_size: 4\nteam_size: 4\nname: X\nteam_size: 5\n")
    dups = [p for p in problems(text) if "duplicate key" in p.message]
    assert [(p.line, p.message) for p in dups] == [
        (9, "duplicate key 'team_size' (first at 8:1)"),
        (10, "duplicate key 'name' (first at 3:1)"),
        (11, "duplicate key 'team_size' (first at 8:1)"),
    ]


def test_non_utf8_is_located_at_the_bad_byte_counting_characters():
    data = "a: b\nname: ÄÖ".encode() + b"\xff" + b" x\n"
    assert first(data) == (2, 9, "not UTF-8: byte 0xff cannot be decoded; save the file as UTF-8")


def test_a_utf8_byte_order_mark_is_accepted():
    assert loads(b"\xef\xbb\xbf" + good_text().encode()).name == "Northern Bites 2008 (test)"


@pytest.mark.parametrize("char", ["\x00", "\x07", "\x1b", "\ufffe"])
def test_control_characters_are_located(char):
    line, col, msg = first(f"a: b\nc: d{char}\n")
    assert (line, col) == (2, 5) and "is not allowed in YAML" in msg


@pytest.mark.parametrize(
    "value",
    [
        "!!python/object/apply:os.system ['true']",
        "!!python/name:os.system",
        "!!binary aGVsbG8=",
        "!!set {a, b}",
        "!custom x",
        "! x",
        "!<tag:yaml.org,2002:str> x",
        "!!str x",
    ],
)
def test_every_explicit_tag_is_refused_at_its_place(value):
    line, col, msg = first(edited("name: Northern Bites 2008 (test)", f"name: {value}"))
    assert (line, col) == (3, 7) and "is not allowed: a playbook is plain data" in msg


@pytest.mark.parametrize("value", [".nan", ".NaN", ".inf", "-.inf", "+.INF"])
@pytest.mark.parametrize(
    "old, new",
    [
        ("hold: 10 ", "hold: VALUE "),
        ("at: [1.5, 0]", "at: [VALUE, 0]"),
        ("speed: 0.25", "speed: VALUE"),
        ("angle: 0}", "angle: VALUE}"),
        ("{ball_lost_for: 5}", "{ball_lost_for: VALUE}"),
        ("margin: 0.3", "margin: VALUE"),
    ],
)
def test_non_finite_numbers_are_refused(value, old, new):
    (p,) = problems(edited(old, new.replace("VALUE", value)))
    assert "expected a finite number" in p.message


@pytest.mark.parametrize(
    "old, new, message",
    [
        ("team_size: 4", "team_size: true", "expected a whole number, got true"),
        ("hold: 10 ", "hold: false ", "expected a number, got false"),
        ("at: [1.5, 0]", "at: [yes, 0]", "expected a number, got the text 'yes'"),
        ("closed: false", "closed: no", "expected true or false, got the text 'no'"),
        ("team_size: 4", "team_size: 4.0", "expected a whole number, got the number 4.0"),
    ],
)
def test_booleans_and_numbers_do_not_stand_in_for_each_other(old, new, message):
    (p,) = problems(edited(old, new))
    assert message in p.message


@pytest.mark.parametrize(
    "old, new, path",
    [
        ("at: [1.5, 0]", "at: [3.01, 0]", "sub_roles.ATTACKER_NORMAL.position.at[0]"),
        ("at: [1.5, 0]", "at: [0, -2.5]", "sub_roles.ATTACKER_NORMAL.position.at[1]"),
        ("- [1, 1.5]", "- [1, 2.1]", "sub_roles.ROAM.position.waypoints[2][1]"),
        (
            "{ball: [0, 1], at",
            "{ball: [-4, 1], at",
            "sub_roles.DEFENDER_NORMAL.position.samples[0].ball[0]",
        ),
        ("max: [3, 2]}", "max: [3.5, 2]}", "sub_roles.CHASE_NORMAL.position.max[0]"),
        (
            "min: [-3, -2], max: [0, 2]",
            "min: [-3, -2], max: [0, 4]",
            "strategies.sSurvive.formations[0].when.any[2].ball_in_rect.max[1]",
        ),
    ],
)
def test_points_off_the_field_are_refused_at_the_coordinate(old, new, path):
    (p,) = problems(edited(old, new))
    assert p.path == path and "is off the nao2008 field" in p.message


@pytest.mark.parametrize(
    "old, new, path",
    [
        ("      - sub_role: GOALIE_NORMAL\n", "      []\n", "roles.GOALIE.sub_roles"),
        ("      1: [CHASER]\n", "      1: []\n", "formations.KickoffPlay.roles_by_players.1"),
        ("flags: [avoid_own_goal_box]", "flags: []", "sub_roles.CHASE_AROUND_BOX.flags"),
        (
            "{game_state: [READY, SET]}",
            "{game_state: []}",
            "strategies.sSurvive.formations[0].when.any[3].game_state",
        ),
        (
            "{all: [{ball_side: left}, {always: true}]}",
            "{all: []}",
            "strategies.sSurvive.formations[0].when.any[4].all",
        ),
    ],
)
def test_empty_lists_are_refused(old, new, path):
    ps = problems(edited(old, new))
    assert any(p.path == path and p.message == "the list must not be empty" for p in ps), ps


def test_unknown_keys_are_reported_at_the_key_with_a_suggestion():
    text = edited(
        "    heading: {type: face_opponent_goal}",
        "    heading: {type: face_opponent_goal}\n    flag: []",
    )
    (p,) = problems(text)
    assert (p.line, p.column, p.path) == (121, 5, "sub_roles.ATTACKER_NORMAL.flag")
    assert p.message == "unknown key 'flag' (did you mean 'flags'?)"


def test_all_problems_of_a_file_come_at_once_in_file_order():
    text = edited("team_size: 4", "team_size: 0")
    text = text.replace("- ATTACKER\n  KickoffPlay", "- ATTACKR\n  KickoffPlay")
    text = text.replace("speed: 0.25", "speed: -1")
    ps = problems(text, "strategies/win.yaml")
    assert [str(p) for p in ps] == [
        "strategies/win.yaml:8:12: team_size: must be from 1 to 11, got 0",
        "strategies/win.yaml:44:9: formations.Normal.roles[2]: unknown role 'ATTACKR' (did you mean 'ATTACKER'?)",
        "strategies/win.yaml:124:14: sub_roles.ROAM.position.speed: must be at least 0, got -1",
    ]


def test_a_flood_of_problems_is_cut_short():
    text = edited("team_size: 4\n", "team_size: 4\n" + "".join(f"junk{i}: 1\n" for i in range(500)))
    ps = problems(text)
    assert len(ps) == 200
    assert ps[-1].message == "... and 301 more problems"
