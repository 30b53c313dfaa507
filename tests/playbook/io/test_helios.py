"""HELIOS formation import: parsing, scaling to SPL fields, the import-helios command.

The expected numbers are worked out by hand from the files in data/helios/: x scales by
length / 105, y by -width / 68 (HELIOS y points down, ours left), then clipped to the field.
On spl that is x * 9/105 and -y * 6/68; on nao2008 x * 6/105 and -y * 4/68.
"""

from pathlib import Path

import pytest
from ruamel.yaml import YAML

from playbook.commands import import_helios
from playbook.field import NAO2008, SPL
from playbook.io.helios import HeliosError, parse, to_field, to_sub_roles
from playbook.positions import PositionContext, Sample, Samples

DATA = Path(__file__).resolve().parents[1] / "data" / "helios"


def approx_pair(p):
    return pytest.approx(p, abs=1e-9)


# ------------------------------------------------------------------------------- scaling


@pytest.mark.parametrize(
    "point, field, expected",
    [
        ((52.5, 0.0), SPL, (4.5, 0.0)),  # the opponent goal line's centre
        ((-52.5, 0.0), SPL, (-4.5, 0.0)),
        ((0.0, 34.0), SPL, (0.0, -3.0)),  # HELIOS +y (down, a player's right) is our -y
        ((0.0, -34.0), SPL, (0.0, 3.0)),
        ((-26.25, 17.0), SPL, (-2.25, -1.5)),
        ((10.5, -6.8), SPL, (0.9, 0.6)),
        ((52.5, -34.0), NAO2008, (3.0, 2.0)),
        ((10.5, -6.8), NAO2008, (0.6, 0.4)),
        ((-26.25, 17.0), NAO2008, (-1.5, -1.0)),
        ((-54.5, -36.0), SPL, (-4.5, 3.0)),  # beyond the lines: clipped to the corner
        ((60.0, 40.0), NAO2008, (3.0, -2.0)),
    ],
)
def test_to_field_scales_flips_y_and_clips(point, field, expected):
    assert to_field(point, field) == approx_pair(expected)


def test_to_field_rounds_to_millimetres():
    # -15 * 9/105 = -1.2857..., -8.5 * -6/68 = 0.75
    assert to_field((-15.0, -8.5), SPL) == (-1.286, 0.75)


# ------------------------------------------------------------------------------- parsing


def test_parse_csv_form():
    f = parse(DATA / "csv-dt.conf")
    assert (f.method, f.form, f.players) == ("DelaunayTriangulation", "csv", 11)
    assert f.role_names[:4] == ("Goalie", "CenterBack", "CenterBack", "SideBack")
    assert len(f.samples) == 5
    s = f.samples[2]
    assert s.ball == (-26.25, 17.0)
    assert s.players[0] == (-50.0, 3.4)
    assert s.players[10] == (5.25, 6.8)
    assert s.line == 14


def test_parse_csv_rows_without_index_or_method():
    f = parse(DATA / "csv-rows-only.conf")
    assert f.players == 3
    assert [s.ball for s in f.samples] == [(0.0, 0.0), (-26.25, 17.0)]
    assert f.samples[1].players == ((-50.0, 3.4), (-36.75, 0.0), (-31.5, 17.0))


def test_parse_v2_and_v3_block_forms():
    v2 = parse(DATA / "v2-three.conf")
    assert (v2.form, v2.players, v2.role_names) == ("v2", 3, ("Goalie", "LeftBack", "RightBack"))
    assert [s.ball for s in v2.samples] == [(0.0, 0.0), (-52.5, 34.0)]
    assert v2.samples[1].players[2] == (-42.0, 30.6)
    v3 = parse(DATA / "v3-three.conf")
    assert (v3.form, v3.role_names) == ("v3", ("Goalie", "LeftBack", "RightBack"))
    assert v3.samples[0].ball == (10.5, -6.8)


def test_parse_accepts_text():
    text = "Method,DelaunayTriangulation\nRoleNumber,1\nSampleData\n0,1,2,3,4\n"
    f = parse(text)
    assert f.samples[0].ball == (1.0, 2.0) and f.samples[0].players == ((3.0, 4.0),)
    assert f.source == "<text>"


@pytest.mark.parametrize(
    "name, line, column, message",
    [
        ("bad-number.conf", 5, 17, "player 2: expected a number, got 'oops'"),
        ("bad-columns.conf", 5, 1, "sample row: 8 values, expected 9"),
        ("bad-index.conf", 6, 1, "sample index 2 out of order, expected 1"),
        ("bad-size.conf", 5, 1, "'Size,3' on line 4 but 1 sample row(s) follow"),
        ("no-samples.conf", 3, 1, "no samples"),
        ("unterminated-roles.conf", 4, 1, "unexpected end of file, expected 'End Roles'"),
        ("bad-player-order.conf", 10, 1, "player 3 out of order, expected 2"),
        ("old-version.conf", 1, 18, "format version 1 is not supported"),
        ("not-a-formation.conf", 1, 1, "expected a HELIOS formation"),
        ("empty.conf", 1, 1, "empty file"),
    ],
)
def test_malformed_files_are_located(name, line, column, message):
    with pytest.raises(HeliosError) as info:
        parse(DATA / name)
    (problem,) = info.value.problems
    assert (problem.line, problem.column) == (line, column)
    assert message in problem.message
    assert str(problem).startswith(f"{DATA / name}:{line}:{column}: ")


@pytest.mark.parametrize(
    "text, fragment",
    [
        ("Method,X\nRoleNumber,1,3\nSampleData\n", "RoleNumber: expected 2, got 3"),
        ("Method,X\nRoleNumber,1,2\nRoleName,a\nSampleData\n", "RoleName: 1 players"),
        ("Method,X\nRoleNumber,1\nSampleData\n0,0,nan,0,0\n", "expected a finite number"),
        ("Method,X\nRoleNumber,1\nSampleData\nSize,0\n", "Size: expected a positive number"),
        ("Method,X\nRoleNumber,1\nSampleData\n0,0,0,0,0\nEnd\nmore\n", "text after the end"),
        ("Method,X\nRoleNumber,1\n0,0,0,0,0\n", "expected a header record"),
        ("Formation DT 2\nBegin Roles\nEnd Roles\n", "no roles"),
        ("Formation DT 2\nBegin Roles\n1 G 0\nEnd Roles\nBegin Samples 2 2\n"
         "----- 0 -----\nBall 0 0\n1 0 0\nEnd Samples\n", "announces 2 samples, found 1"),
        ("Formation DT 2\nBegin Roles\n1 G 0\nEnd Roles\nBegin Samples 2 1\n"
         "----- 0 -----\nBall 0\n", "expected 'Ball <x> <y>'"),
    ],
)  # fmt: skip
def test_malformed_text(text, fragment):
    with pytest.raises(HeliosError) as info:
        parse(text)
    assert fragment in str(info.value)


# ----------------------------------------------------------------------------- sub-roles


def test_to_sub_roles_scales_and_drops_coinciding_balls():
    f = parse(DATA / "csv-dt.conf")
    subs = to_sub_roles(f, SPL, [4, 2])
    assert list(subs) == ["HELIOS_P4", "HELIOS_P2"]
    p4 = subs["HELIOS_P4"].position
    assert isinstance(p4, Samples) and not p4.mirror_y
    # sample 4's ball (54.5, 0) clips to (4.5, 0), sample 1's ball: the first is kept
    assert p4.samples == (
        Sample((0.0, 0.0), (-0.9, 1.8)),
        Sample((4.5, 0.0), (0.9, 1.8)),
        Sample((-2.25, -1.5), (-2.25, 1.2)),
        Sample((-2.25, 1.5), (-2.25, -1.2)),
    )
    # and the model answers with those targets at those balls, blending in between
    ctx = PositionContext(SPL, 0.0, lambda n: subs[n].position)
    assert p4.position((4.5, 0.0), ctx) == approx_pair((0.9, 1.8))
    assert p4.position((2.25, 0.0), ctx) == approx_pair((0.0, 1.8))


def test_to_sub_roles_names_and_nao_field():
    f = parse(DATA / "v2-three.conf")
    subs = to_sub_roles(f, NAO2008, [2, 3], ["LEFT_BACK", "RIGHT_BACK"])
    assert subs["LEFT_BACK"].name == "LEFT_BACK"
    assert subs["LEFT_BACK"].position.samples == (
        Sample((0.0, 0.0), (-1.2, 0.8)),
        Sample((-3.0, -2.0), (-2.4, -0.4)),
    )
    assert subs["RIGHT_BACK"].position.samples[1] == Sample((-3.0, -2.0), (-2.4, -1.8))


@pytest.mark.parametrize(
    "players, names, fragment",
    [
        ([4], None, "player 4 is not in the formation"),
        ([0], None, "player 0 is not in the formation"),
        ([2, 2], None, "players chosen twice: 2"),
        ([2, 3], ["A"], "1 names for 2 players"),
        ([2], ["9lives"], "'9lives' is not a name"),
        ([2, 3], ["A", "A"], "names given twice: A"),
        ([], None, "at least one player"),
    ],
)
def test_to_sub_roles_rejects_bad_choices(players, names, fragment):
    with pytest.raises(ValueError, match=fragment):
        to_sub_roles(parse(DATA / "v2-three.conf"), SPL, players, names)


# ------------------------------------------------------------------------------- command


def run(argv, capsys):
    code = import_helios.main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


def test_command_prints_a_sub_roles_fragment(capsys):
    code, out, err = run([DATA / "csv-dt.conf", "--players", "4", "--names", "WIDE"], capsys)
    assert (code, err) == (0, "")
    doc = YAML(typ="safe").load(out)
    assert list(doc) == ["sub_roles"]
    pos = doc["sub_roles"]["WIDE"]["position"]
    assert pos["type"] == "samples"
    assert pos["samples"][0] == {"ball": [0.0, 0.0], "at": [-0.9, 1.8]}
    assert len(pos["samples"]) == 4


def test_command_writes_output_file(tmp_path, capsys):
    out_file = tmp_path / "out.yaml"
    code, out, _ = run(
        [DATA / "v3-three.conf", "--field", "nao2008", "--players", "2,3", "-o", out_file],
        capsys,
    )
    assert code == 0 and out == ""
    doc = YAML(typ="safe").load(out_file.read_text())
    assert doc["sub_roles"]["HELIOS_P2"]["position"]["samples"] == [
        {"ball": [0.6, 0.4], "at": [-1.2, 0.8]}
    ]


def test_command_merges_into_a_playbook(tmp_path, capsys):
    from playbook.io import load

    pb = tmp_path / "pb.yaml"
    shipped = Path(__file__).resolve().parents[3] / "strategies" / "nbites2008.yaml"
    pb.write_text(shipped.read_text(encoding="utf-8"), encoding="utf-8")
    before = load(pb)
    argv = [DATA / "v2-three.conf", "--field", "nao2008", "--players", "3", "--into", pb]
    code, out, _ = run([*argv, "-o", pb], capsys)
    assert (code, out) == (0, "")
    text = pb.read_text(encoding="utf-8")
    assert text.startswith("# yaml-language-server:")  # the file's comments are kept
    after = load(pb)
    assert list(after.sub_roles) == [*before.sub_roles, "HELIOS_P3"]
    assert after.formations == before.formations
    assert after.sub_roles["HELIOS_P3"].position.samples[0] == Sample((0.0, 0.0), (-1.2, -0.8))
    # a name the playbook already has is refused
    code, _, err = run([*argv, "--names", "CHASE_NORMAL"], capsys)
    assert code == 1 and "already has CHASE_NORMAL" in err
    # so is a playbook for another field
    code, _, err = run([*argv[:1], "--players", "2", "--into", pb], capsys)
    assert code == 1 and "not --field spl" in err


def test_command_full_playbook_answers_like_the_samples(tmp_path, capsys):
    out_file = tmp_path / "full.yaml"
    code, _, _ = run([DATA / "csv-dt.conf", "--players", "2,4,9", "--full", "-o", out_file], capsys)
    assert code == 0
    doc = YAML(typ="safe").load(out_file.read_text())
    assert doc["team_size"] == 3 and doc["field"] == "spl"
    assert doc["formations"]["Helios"]["roles"] == ["HELIOS_P2", "HELIOS_P4", "HELIOS_P9"]
    io = pytest.importorskip("playbook.io")
    from playbook.evaluate import evaluate
    from playbook.situation import Situation

    pb = io.load(out_file)
    plan = evaluate(pb, Situation(4.5, 0.0))
    # P9 at ball (52.5, 0): (31.5, -20.4) -> (2.7, 1.8)
    assert (plan.targets[2].sub_role, plan.targets[2].x, plan.targets[2].y) == (
        "HELIOS_P9",
        pytest.approx(2.7),
        pytest.approx(1.8),
    )


def test_command_reports_located_problems(capsys):
    code, out, err = run([DATA / "bad-number.conf", "--players", "2"], capsys)
    assert (code, out) == (1, "")
    assert (
        err.strip() == f"{DATA / 'bad-number.conf'}:5:17: player 2: expected a number, got 'oops'"
    )


@pytest.mark.parametrize(
    "argv, fragment",
    [
        (["missing.conf", "--players", "2"], "missing.conf: cannot read"),
        ([DATA / "v2-three.conf", "--players", "7"], "player 7 is not in the formation"),
        (
            [DATA / "v2-three.conf", "--players", "2", "--into", "nope.yaml"],
            "nope.yaml: cannot read",
        ),
    ],
)
def test_command_errors_exit_1_without_traceback(argv, fragment, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    code, _, err = run(argv, capsys)
    assert code == 1 and fragment in err and "Traceback" not in err


def test_command_rejects_a_bad_into_file(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    for text in ("a: [1,\n", "- 1\n", "format: 1\nname: x\n"):
        bad.write_text(text)
        code, out, err = run([DATA / "v2-three.conf", "--players", "2", "--into", bad], capsys)
        assert (code, out) == (1, "")
        assert err.startswith(f"{bad}:") and "Traceback" not in err


def test_command_usage_errors_exit_2(capsys):
    assert import_helios.main([str(DATA / "v2-three.conf"), "--players", "two"]) == 2
    assert "expected player numbers" in capsys.readouterr().err
