"""HELIOS today: the JSON form (helios-base since 2022) and 'Formation Static' read with
located errors, and `playbook export-helios` writing CSV and JSON that import back to the same
numbers.

Hand derivations: on nao2008 (6 x 4 m) a field point (x, y) is (x * 105/6, -y * 68/4) =
(17.5 x, -17 y) on the 2D pitch; on spl (9 x 6 m) it is (x * 105/9, -y * 68/6).
"""

import json
from pathlib import Path

import pytest

from playbook.commands import export_helios, import_helios
from playbook.field import SPL
from playbook.io import load, loads
from playbook.io.helios import HeliosError, parse, to_sub_roles
from playbook.positions import FixedPoint, Samples

DATA = Path(__file__).resolve().parents[1] / "data" / "helios"
GOOD = Path(__file__).resolve().parent / "good"
TEAM = GOOD / "team_samples.yaml"
EXAMPLE = Path(__file__).resolve().parents[3] / "strategies" / "helios" / "five-a-side.json"
EXAMPLE_SOURCE = EXAMPLE.with_suffix(".yaml")


def run(main, argv, capsys):
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


# ---------------------------------------------------------------------------- the JSON form


def test_json_holds_the_same_numbers_as_the_block_form():
    js, v2 = parse(DATA / "json-three.json"), parse(DATA / "v2-three.conf")
    assert js.form == "json" and js.method == "DelaunayTriangulation"
    assert js.role_names == v2.role_names == ("Goalie", "LeftBack", "RightBack")
    assert [(s.ball, s.players) for s in js.samples] == [(s.ball, s.players) for s in v2.samples]
    assert [s.line for s in js.samples] == [9, 11]


BASE = {
    "method": "DelaunayTriangulation",
    "role": [{"number": 1, "name": "G"}, {"number": 2, "name": "B"}],
    "data": [
        {"index": 0, "ball": {"x": 0, "y": 0}, "1": {"x": -50, "y": 0}, "2": {"x": 1, "y": 2}}
    ],
}


def _text(**changes) -> str:
    """BASE with changes, one key a line, so the expected places are easy to count."""
    data = json.loads(json.dumps(BASE))
    for path, value in changes.items():
        *head, last = path.split("__")
        node = data
        for step in head:
            node = node[int(step)] if step.isdigit() and isinstance(node, list) else node[step]
        if value is None:
            del node[last]
        else:
            node[int(last) if isinstance(node, list) else last] = value
    return json.dumps(data, indent=1)


@pytest.mark.parametrize(
    "text, line, column, message",
    [
        ('{"method": "DT",\n "data": [}', 2, 11, "invalid JSON: Expecting value"),
        ("[1, 2]", 1, 1, "expected a HELIOS formation object"),
        (_text(data=None), 1, 1, "missing key 'data'"),
        (_text(method=""), 2, 12, "expected the method's name"),
        (_text(role__1__number=3), 9, 14, "role number: expected 2, got 3"),
        (_text(data__0__index=4), 15, 13, "sample index 4 out of order, expected 0"),
        (_text(data__0__2=None), 14, 3, "missing player 2"),
        (_text(data__0__1__y="up"), 22, 10, "player 1 y: expected a finite number, got 'up'"),
        (_text(data__0__3={"x": 0, "y": 0}), 28, 9, "player 3: the formation has players 1 to 2"),
        (_text(data=[]), 13, 10, "expected a non-empty list of samples"),
    ],
)
def test_malformed_json_is_located(text, line, column, message):
    with pytest.raises(HeliosError) as info:
        parse(text + "\n", name="f.json")
    (problem,) = info.value.problems
    assert message in problem.message, problem
    assert (problem.line, problem.column) == (line, column), (problem, text)
    assert str(problem).startswith(f"f.json:{line}:{column}: ")


def test_json_command_errors_exit_1_with_the_place(tmp_path, capsys):
    bad = tmp_path / "bad.json"
    bad.write_text(_text(data__0__1__y="up"))
    code, out, err = run(import_helios.main, [bad, "--players", "1"], capsys)
    assert (code, out) == (1, "")
    assert err.startswith(f"{bad}:22:10: data[0].1.y: player 1 y:") and "Traceback" not in err


# --------------------------------------------------------------------------- Formation Static


def test_csv_static_formation_is_one_sample():
    f = parse(DATA / "csv-static.conf")
    assert (f.form, f.method, f.role_names) == ("csv", "Static", ("Goalie", "Back", "Forward"))
    (s,) = f.samples
    assert s.ball == (0.0, 0.0) and s.players == ((-50.0, 0.0), (-30.0, -10.2), (20.0, 3.4))
    with pytest.raises(HeliosError) as info:
        parse("Method,Static\nRoleNumber,1,2\nPosition,1,2,3\n")
    assert "Position: 3 values, expected 4" in str(info.value)


def test_static_formation_stands_still():
    f = parse(DATA / "static.conf")
    assert (f.form, f.method, f.players) == ("static", "Static", 11)
    assert f.role_names[10] == "CenterForward"
    (sub,) = to_sub_roles(f, SPL, [11]).values()
    # 15 * 9/105 = 1.286 (to the mm); y 0 stays 0, for any ball.
    for ball in [(0.0, 0.0), (4.0, -2.5), (-3.0, 1.0)]:
        assert sub.position.position(ball, None) == (1.286, 0.0)
    assert isinstance(sub.position, Samples) and not isinstance(sub.position, FixedPoint)


@pytest.mark.parametrize(
    "text, line, message",
    [
        ("Formation Static\n1 G -50 0\n3 B 0 0\n", 3, "player 3 out of order, expected 2"),
        ("Formation Static\n1 G -50\n", 2, "expected '1 <name> <x> <y>'"),
        ("Formation Static\n1 G -50 zero\n", 2, "player 1 y: expected a number"),
        ("Formation Static\n1 G -50 0\n", 2, "places 11 players, found 1"),
    ],
)
def test_malformed_static_is_located(text, line, message):
    with pytest.raises(HeliosError) as info:
        parse(text)
    (problem,) = info.value.problems
    assert problem.line == line and message in problem.message


# ------------------------------------------------------------------------------ export-helios

# team_samples.yaml's formation Spread by hand, (17.5 x, -17 y): ball (2, 0) -> (35, 0);
# STRIKER (2, 0.5) -> (35, -8.5), LEFT_WING (1, 1.5) -> (17.5, -25.5), RIGHT_WING (0, -1) ->
# (0, 17); ball (0, 1.5) -> (0, -25.5), STRIKER (0.3, 1.2) -> (5.25, -20.4), ... HELIOS
# formations hold 11 players: spares 4..11 stand at (-50, 5 (n - 6)), -10 to 25.
SPARES = ",-50,-10,-50,-5,-50,0,-50,5,-50,10,-50,15,-50,20,-50,25"
GOLDEN_CSV = f"""\
Method,DelaunayTriangulation
RoleNumber,1,2,3,4,5,6,7,8,9,10,11
RoleName,STRIKER,LEFT_WING,RIGHT_WING,Spare4,Spare5,Spare6,Spare7,Spare8,Spare9,Spare10,Spare11
RoleType,MF,MF,MF,MF,MF,MF,MF,MF,MF,MF,MF
SymmetryNumber,0,0,0,0,0,0,0,0,0,0,0
Marker,0,0,0,0,0,0,0,0,0,0,0
SetplayMarker,0,0,0,0,0,0,0,0,0,0,0
SampleData
Size,4
idx,ballX,ballY,1X,1Y,2X,2Y,3X,3Y,4X,4Y,5X,5Y,6X,6Y,7X,7Y,8X,8Y,9X,9Y,10X,10Y,11X,11Y
0,0,0,8.75,0,-17.5,-17,-17.5,17{SPARES}
1,35,0,35,-8.5,17.5,-25.5,0,17{SPARES}
2,0,-25.5,5.25,-20.4,-8.75,-30.6,-26.25,0{SPARES}
3,-35,0,-26.25,0,-35,-17,-35,17{SPARES}
End
"""


def test_export_csv_golden(capsys):
    code, out, err = run(export_helios.main, [TEAM, "--formation", "Spread"], capsys)
    assert (code, err) == (0, "")
    assert out == GOLDEN_CSV


def test_export_json_is_the_same_formation(tmp_path, capsys):
    out = tmp_path / "spread.json"
    assert run(export_helios.main, [TEAM, "--formation", "Spread", "-o", out], capsys)[0] == 0
    data = json.loads(out.read_text())
    assert data["method"] == "DelaunayTriangulation"
    assert [r["name"] for r in data["role"]][:4] == ["STRIKER", "LEFT_WING", "RIGHT_WING", "Spare4"]
    # What helios-base's reader asks of every role: number 1..11, name, type, side, pair.
    assert data["role"][10] == {
        "number": 11, "name": "Spare11", "type": "MF", "side": "C", "pair": 0
    }  # fmt: skip
    row = data["data"][1]
    assert {k: row[k] for k in ("index", "ball", "1", "2", "3", "11")} == {
        "index": 1, "ball": {"x": 35, "y": 0}, "1": {"x": 35, "y": -8.5},
        "2": {"x": 17.5, "y": -25.5}, "3": {"x": 0, "y": 17}, "11": {"x": -50, "y": 25},
    }  # fmt: skip
    assert len(row) == 2 + 11
    csv = parse(GOLDEN_CSV)
    assert [(s.ball, s.players) for s in parse(out).samples] == [
        (s.ball, s.players) for s in csv.samples
    ]


def _close(a, b):
    return abs(a[0] - b[0]) <= 1e-9 and abs(a[1] - b[1]) <= 1e-9


def _same_team(pb_a, fa, pb_b, fb):
    sa, sb = pb_a.formations[fa].samples, pb_b.formations[fb].samples
    assert len(sa) == len(sb)
    for x, y in zip(sa, sb, strict=True):
        assert _close(x.ball, y.ball)
        assert list(x.positions) == list(y.positions)
        assert all(_close(x.positions[n], y.positions[n]) for n in x.positions)


@pytest.mark.parametrize("form", ["csv", "json"])
def test_import_of_export_is_the_playbook(form, tmp_path, capsys):
    out = tmp_path / f"spread.{form}"
    assert run(export_helios.main, [TEAM, "--formation", "Spread", "-o", out], capsys)[0] == 0
    back = tmp_path / "back.yaml"
    # The file's role names are the sub-roles' names (player 1 STRIKER, ...).
    argv = [out, "--field", "nao2008", "--players", "1,2,3", "--team", "--full", "-o", back,
            "--role-names", "--formation-name", "Spread"]  # fmt: skip
    assert run(import_helios.main, argv, capsys)[0] == 0
    pb, again = load(TEAM), load(back)
    _same_team(pb, "Spread", again, "Spread")
    for n in ("STRIKER", "LEFT_WING", "RIGHT_WING"):
        for ball in [(0.4, 0.3), (-1.0, 1.9), (2.9, -1.9)]:
            assert _close(pb.sub_roles[n].position.position(ball, None),
                          again.sub_roles[n].position.position(ball, None))  # fmt: skip


def test_the_shipped_example_goes_both_ways(tmp_path, capsys):
    first = tmp_path / "first.yaml"
    argv = [EXAMPLE, "--players", "1,2,3,4,5", "--team", "--full", "-o", first]
    assert run(import_helios.main, argv, capsys)[0] == 0
    for form in ("csv", "json"):
        out = tmp_path / f"x.{form}"
        assert run(export_helios.main, [first, "--formation", "Helios", "-o", out], capsys)[0] == 0
        back = tmp_path / f"back-{form}.yaml"
        argv = [out, "--players", "1,2,3,4,5", "--team", "--full", "-o", back]
        assert run(import_helios.main, argv, capsys)[0] == 0
        _same_team(load(first), "Helios", load(back), "Helios")


def test_the_shipped_example_is_what_export_helios_writes_of_its_source(capsys):
    # helios-base and fedit2 read exactly 11 players: the example is the export of its
    # shipped source (the command is in the source's header), so it stays one they open.
    code, out, err = run(
        export_helios.main,
        [EXAMPLE_SOURCE, "--formation", "FiveASide", "--form", "json"],
        capsys,
    )
    assert (code, err) == (0, "")
    assert out == EXAMPLE.read_text()
    data = json.loads(out)
    assert [r["number"] for r in data["role"]] == list(range(1, 12))
    assert all(len(row) == 2 + 11 for row in data["data"]) and len(data["data"]) == 9
    assert "export-helios strategies/helios/five-a-side.yaml" in EXAMPLE_SOURCE.read_text()


def test_samples_sub_roles_export_at_the_union_of_their_balls(tmp_path, capsys):
    # Per-sub-role samples of the shipped example, exported together: each player stands
    # where its own samples put it at every ball, so import gives the same samples back.
    frag = tmp_path / "subs.yaml"
    argv = [EXAMPLE, "--players", "2,3", "--full", "-o", frag]
    assert run(import_helios.main, argv, capsys)[0] == 0
    out = tmp_path / "two.csv"
    argv = [frag, "--sub-roles", "HELIOS_P2,HELIOS_P3", "-o", out]
    assert run(export_helios.main, argv, capsys)[0] == 0
    back = tmp_path / "back.yaml"
    argv = [out, "--players", "1,2", "--role-names", "--full", "-o", back]
    assert run(import_helios.main, argv, capsys)[0] == 0
    a, b = load(frag), load(back)
    for n in ("HELIOS_P2", "HELIOS_P3"):
        sa, sb = a.sub_roles[n].position.samples, b.sub_roles[n].position.samples
        assert len(sa) == len(sb) == 9
        assert all(
            _close(x.ball, y.ball) and _close(x.target, y.target)
            for x, y in zip(sa, sb, strict=True)
        )


@pytest.mark.parametrize(
    "argv, fragment",
    [
        (["--formation", "Nope"], "no formation 'Nope'"),
        (["--sub-roles", "KEEPER"], "sub-role KEEPER is a ball_offset"),
        (["--sub-roles", "STRIKER,STRIKER"], "sub-roles chosen twice: STRIKER"),
        (["--sub-roles", "GHOST"], "no sub-role 'GHOST'"),
        (["--sub-roles", ",".join(["STRIKER"] * 12)], "a HELIOS formation holds 11 players"),
    ],
)
def test_export_refusals_exit_1(argv, fragment, capsys):
    code, out, err = run(export_helios.main, [TEAM, *argv], capsys)
    assert (code, out) == (1, "")
    assert fragment in err and err.startswith(f"{TEAM}: ") and "Traceback" not in err


def test_export_a_formation_without_team_samples_and_bad_files(tmp_path, capsys):
    code, _, err = run(export_helios.main, [GOOD / "minimal.yaml", "--formation", "Alone"], capsys)
    assert code == 1 and "formation Alone has no whole-team samples" in err
    broken = tmp_path / "broken.yaml"
    broken.write_text("format: 1\nname: [\n")
    code, _, err = run(export_helios.main, [broken, "--formation", "X"], capsys)
    assert code == 1 and err.startswith(f"{broken}:") and "Traceback" not in err
    assert export_helios.main([str(TEAM)]) == 2  # --formation or --sub-roles is required


def test_exported_example_loads_as_yaml_too():
    # The dumper's text of an imported team formation is itself a valid playbook.
    from playbook.commands.import_helios import full_playbook
    from playbook.io import dumps_playbook
    from playbook.io.helios import to_team

    subs, samples = to_team(parse(EXAMPLE), SPL, [1, 2, 3, 4, 5])
    pb = full_playbook(subs, SPL, "x", samples)
    assert loads(dumps_playbook(pb)) == pb


def test_team_import_into_a_playbook_adds_formation_roles_and_sub_roles(tmp_path, capsys):
    target = tmp_path / "team.yaml"
    target.write_text(TEAM.read_text())
    argv = [DATA / "v2-three.conf", "--field", "nao2008", "--players", "1,2,3", "--team",
            "--into", target, "-o", target]  # fmt: skip
    code, out, err = run(import_helios.main, argv, capsys)
    assert (code, err) == (0, "")
    pb = load(target)
    helios = pb.formations["Helios"]
    assert [slot.role for slot in helios.roles] == ["HELIOS_P1", "HELIOS_P2", "HELIOS_P3"]
    # v2-three.conf's sample 1 by hand on nao2008 (x * 6/105, -y * 4/68): ball (-52.5, 34)
    # -> (-3, -2); player 3 (-42, 30.6) -> (-2.4, -1.8).
    assert helios.samples[1].ball == (-3.0, -2.0)
    assert helios.samples[1].positions["HELIOS_P3"] == (-2.4, -1.8)
    assert pb.formations["Spread"].samples == load(TEAM).formations["Spread"].samples
    code, _, err = run(import_helios.main, argv, capsys)
    assert code == 1 and "formations already has Helios" in err


def test_role_names_must_be_names(capsys):
    # json-three.json's roles are Goalie, LeftBack, RightBack: names; a player past them is not.
    code, out, err = run(import_helios.main, [DATA / "json-three.json", "--players", "2",
                                              "--role-names"], capsys)  # fmt: skip
    assert code == 0 and "LeftBack:" in out
    code, _, err = run(import_helios.main, [DATA / "csv-rows-only.conf", "--players", "1",
                                            "--role-names"], capsys)  # fmt: skip
    assert code == 1 and "names no roles" in err
