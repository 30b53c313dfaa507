"""The JSON Schema: committed file up to date, a valid 2020-12 schema, accepting every good
and shipped playbook, rejecting the malformed files it can express (those whose second line
is ``# schema: reject``), and generated from the loader's tables so it cannot drift."""

import json
from pathlib import Path

import jsonschema
import pytest
from ruamel.yaml import YAML

from playbook import schema as schema_module
from playbook.commands import schema as schema_command
from playbook.schema import SCHEMA_FILE, schema, schema_text

ROOT = Path(__file__).parents[2]
IO = Path(__file__).parent / "io"
GOOD = sorted((IO / "good").glob("*.yaml"))
SHIPPED = sorted((ROOT / "strategies").glob("*.yaml"))
MALFORMED = sorted((IO / "malformed").glob("*.yaml"))
REJECTED = [p for p in MALFORMED if p.read_bytes().split(b"\n")[1] == b"# schema: reject"]


def as_json(path: Path):
    """The file as JSON data, as an editor's YAML language server sees it (keys as text).
    Only files without anchors are read this way: the safe loader would expand them."""
    data = YAML(typ="safe", pure=True).load(path.read_bytes())

    def plain(x):
        if isinstance(x, dict):
            return {str(k): plain(v) for k, v in x.items()}
        if isinstance(x, list):
            return [plain(i) for i in x]
        return x

    return plain(data)


@pytest.fixture(scope="module")
def validator():
    return jsonschema.Draft202012Validator(schema())


def test_the_committed_schema_file_is_up_to_date():
    assert SCHEMA_FILE.read_text(encoding="utf-8") == schema_text(), (
        "run: playbook schema -o playbook/playbook.schema.json"
    )


def test_it_is_a_valid_draft_2020_12_schema():
    s = schema()
    assert s["$schema"] == "https://json-schema.org/draft/2020-12/schema"
    jsonschema.Draft202012Validator.check_schema(s)


@pytest.mark.parametrize("path", GOOD + SHIPPED, ids=lambda p: p.stem)
def test_it_accepts_good_and_shipped_playbooks(path, validator):
    errors = [e.message for e in validator.iter_errors(as_json(path))]
    assert errors == []


def test_shipped_playbooks_name_the_schema():
    for path in SHIPPED:
        first = path.read_text(encoding="utf-8").splitlines()[0]
        assert first == "# yaml-language-server: $schema=../playbook/playbook.schema.json", path


def test_enough_malformed_files_are_marked_for_the_schema():
    assert len(REJECTED) >= 20


@pytest.mark.parametrize("path", REJECTED, ids=lambda p: p.stem)
def test_it_rejects_the_malformed_files_it_can_express(path, validator):
    assert not validator.is_valid(as_json(path))


def test_the_command_prints_the_schema(capsys):
    assert schema_command.main([]) == 0
    out = capsys.readouterr().out
    assert out == schema_text()
    assert json.loads(out)["title"] == "Playbook"


def test_the_command_writes_a_file(tmp_path):
    target = tmp_path / "s.json"
    assert schema_command.main(["-o", str(target)]) == 0
    assert target.read_text(encoding="utf-8") == schema_text()


def test_the_command_reports_an_unwritable_file(tmp_path, capsys):
    assert schema_command.main(["-o", str(tmp_path / "no" / "s.json")]) == 1
    assert "cannot write" in capsys.readouterr().err


def test_a_loader_key_the_schema_does_not_describe_fails_generation(monkeypatch):
    monkeypatch.setattr(
        schema_module, "SUB_ROLE_KEYS", {**schema_module.SUB_ROLE_KEYS, "speed": False}
    )
    with pytest.raises(ValueError, match="out of step"):
        schema()


def test_enumerations_come_from_the_loader_tables():
    from playbook.conditions import CONDITION_TYPES
    from playbook.field import REGION_NAMES
    from playbook.positions import FLAGS, POSITION_TYPES

    s = schema()
    defs = s["$defs"]
    assert list(defs["condition"]["properties"]) == list(CONDITION_TYPES)
    assert defs["position"]["properties"]["type"]["enum"] == list(POSITION_TYPES)
    assert defs["sub_role"]["properties"]["flags"]["items"]["enum"] == list(FLAGS)
    assert defs["condition"]["properties"]["ball_in"]["anyOf"][0]["enum"] == list(REGION_NAMES)


def test_the_command_leaves_the_old_file_when_writing_fails(tmp_path, monkeypatch, capsys):
    target = tmp_path / "s.json"
    target.write_text("previous")

    def crash(*args, **kwargs):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr("os.replace", crash)
    assert schema_command.main(["-o", str(target)]) == 1
    assert "No space left on device" in capsys.readouterr().err
    assert target.read_text() == "previous"
    assert [p.name for p in tmp_path.iterdir()] == ["s.json"]
