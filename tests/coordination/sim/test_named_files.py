"""A path named in YAML (a scenario's ``playbook:``, a sweep's ``scenarios:``) that is not a
YAML file is refused at the loader's first error, and no word of its content is shown."""

from __future__ import annotations

import pytest

from coordination.sim import scenario as scenarios
from coordination.sim.sweep import spec as sweeps
from playbook.io.errors import PlaybookError
from playbook.io.named import load_named_playbook

SECRET = "hunter2-SECRET"
NOT_YAML = {
    "passwd": f"root:x:0:0:{SECRET}:/root:/bin/bash\ndaemon:x:1:1::/usr/sbin\n",
    "key": f"-----BEGIN OPENSSH PRIVATE KEY-----\n{SECRET}\n-----END OPENSSH PRIVATE KEY-----\n",
    "broken": f"a: [{SECRET}\n",  # a YAML syntax error
    "list": f"- {SECRET}\n",  # YAML, but not a mapping
}
SCENARIO = """\
format: 1
name: t
teams:
  home: {{playbook: {path}, players: 3}}
  away: {{policy: simple, players: 3}}
"""


def _refused(load) -> list[str]:
    with pytest.raises(PlaybookError) as err:
        load()
    texts = [str(p) for p in err.value.problems]
    assert not any(SECRET in t for t in texts), texts
    return texts


@pytest.mark.parametrize("kind", sorted(NOT_YAML))
def test_a_scenario_naming_a_non_yaml_file_shows_none_of_it(tmp_path, kind):
    named = tmp_path / kind
    named.write_text(NOT_YAML[kind])
    texts = _refused(lambda: scenarios.loads(SCENARIO.format(path=named), "s.yaml"))
    assert any(t.startswith(f"{named}:") and "not a YAML playbook file" in t for t in texts)
    assert any(t.startswith("s.yaml:4:") and "is not valid" in t for t in texts)


def test_a_binary_file_is_refused_too(tmp_path):
    named = tmp_path / "blob"
    named.write_bytes(b"\xff\xfe" + SECRET.encode() + b"\x00")
    _refused(lambda: load_named_playbook(named))


def test_a_sweep_naming_a_non_yaml_scenario_shows_none_of_it(tmp_path):
    named = tmp_path / "passwd"
    named.write_text(NOT_YAML["passwd"])
    text = f"format: 1\nscenarios: [{named}]\n"
    texts = _refused(lambda: sweeps.loads(text, "w.yaml", base=tmp_path))
    assert any("not a YAML scenario file" in t for t in texts)
    assert any(t.startswith("w.yaml:2:") for t in texts)


def test_an_unreadable_named_file_is_a_located_problem(tmp_path):
    named = tmp_path / "fifo"
    named.mkdir()  # is_file() is false: "no playbook", not a traceback
    texts = _refused(lambda: scenarios.loads(SCENARIO.format(path=named), "s.yaml"))
    assert any("no playbook" in t for t in texts)
