"""load -> edit the ruamel document -> save keeps a hand-written file's comments, key order and
layout: only the edited values change."""

import shutil
from pathlib import Path

import pytest

from playbook.io import PlaybookError, load, load_document, save, save_document

GOOD = Path(__file__).parent / "good"


@pytest.fixture
def copy(tmp_path):
    def make(name: str) -> Path:
        target = tmp_path / name
        shutil.copy(GOOD / name, target)
        return target

    return make


def test_a_round_trip_without_edits_changes_nothing(copy):
    path = copy("nao2008.yaml")
    before = path.read_text()
    doc, _ = load_document(path)
    save_document(path, doc)
    assert path.read_text() == before


def test_an_edit_changes_only_the_edited_values(copy):
    path = copy("nao2008.yaml")
    before = path.read_text()
    doc, pb = load_document(path)
    assert pb.formations["KickoffPlay"].hold == 10
    doc["formations"]["KickoffPlay"]["hold"] = 8
    doc["sub_roles"]["ATTACKER_NORMAL"]["position"]["at"][0] = 1.25
    save_document(path, doc)
    expected = before.replace(
        "    hold: 10                   # keep the kick-off roles for ten seconds\n",
        "    hold: 8                    # keep the kick-off roles for ten seconds\n",
    ).replace("{type: point, at: [1.5, 0]}", "{type: point, at: [1.25, 0]}")
    assert expected != before
    assert path.read_text() == expected
    assert load(path).sub_roles["ATTACKER_NORMAL"].position.at == (1.25, 0.0)


def test_an_added_key_goes_where_it_is_put(copy):
    path = copy("minimal.yaml")
    doc, _ = load_document(path)
    doc.insert(2, "description", "added")
    save_document(path, doc)
    lines = path.read_text().splitlines()
    assert lines[:6] == [
        "# yaml-language-server: $schema=../../../../playbook/playbook.schema.json",
        "# The smallest useful playbook: one strategy, one formation, one role.",
        "format: 1",
        "name: Minimal",
        "description: added",
        "field: spl",
    ]


def test_an_invalid_document_is_refused_and_the_file_left_alone(copy):
    path = copy("nao2008.yaml")
    before = path.read_bytes()
    doc, _ = load_document(path)
    doc["formations"]["Normal"]["roles"][1] = "DEFENDR"
    with pytest.raises(PlaybookError) as info:
        save_document(path, doc)
    assert any("unknown role 'DEFENDR'" in p.message for p in info.value.problems)
    assert info.value.problems[0].file == str(path)
    assert path.read_bytes() == before
    assert not path.with_name(path.name + ".bak").exists()


def test_saving_keeps_the_previous_content_as_a_backup(copy):
    path = copy("nao2008.yaml")
    before = path.read_bytes()
    doc, _ = load_document(path)
    doc["team_size"] = 3
    doc["goalie"]["role"] = "GOALIE"
    save_document(path, doc)
    assert path.with_name("nao2008.yaml.bak").read_bytes() == before
    assert load(path).team_size == 3


def test_save_takes_a_playbook_or_a_document(copy, tmp_path):
    pb = load(GOOD / "nao2008.yaml")
    fresh = tmp_path / "fresh.yaml"
    save(fresh, pb, schema="../playbook/playbook.schema.json")
    assert load(fresh) == pb
    assert fresh.read_text().startswith("# yaml-language-server: $schema=")
    assert not fresh.with_name("fresh.yaml.bak").exists()
    doc, _ = load_document(copy("minimal.yaml"))
    save(fresh, doc)
    assert load(fresh).name == "Minimal"
    assert load(fresh.with_name("fresh.yaml.bak")) == pb


def test_loads_document_reads_text_and_checks_it_first():
    from playbook.io import loads_document

    text = (GOOD / "minimal.yaml").read_text()
    doc, pb = loads_document(text, "upload.yaml")
    assert doc["name"] == pb.name == "Minimal"
    with pytest.raises(PlaybookError) as info:
        loads_document(text.replace("field: spl\n", "field: spl\nfield: spl\n"), "upload.yaml")
    assert str(info.value.problems[0]) == "upload.yaml:6:1: duplicate key 'field' (first at 5:1)"


def test_folded_and_literal_text_loads_as_written():
    text = (GOOD / "minimal.yaml").read_text()
    folded = text.replace("name: Minimal\n", "name: Minimal\ndescription: >\n  one\n  two\n")
    assert load_text(folded).description == "one two\n"
    literal = text.replace("name: Minimal\n", 'name: Minimal\ndescription: "a\\tb"\n')
    assert load_text(literal).description == "a\tb"


def load_text(text):
    from playbook.io import loads

    return loads(text)
