"""The export's refusals name where the problem is, in full (table, key, field), and the
guard against generated names replacing a runtime function."""

from __future__ import annotations

import re
from dataclasses import replace

import pytest
from export_fixture_playbooks import rich_playbook

from playbook.export import codegen, export_source
from playbook.model import Formation, Role, Slot, Strategy, SubRole
from playbook.positions import FixedPoint


def _with(table: str, key: str, entry) -> object:
    pb = rich_playbook()
    return replace(pb, **{table: {**getattr(pb, table), key: entry}})


REFUSED = [
    (lambda: _with("strategies", "sAll", Strategy("sAll", ())),
     "strategies.sAll: at least one formation is needed"),
    (lambda: _with("roles", "GOALIE", Role("GOALIE", ())),
     "roles.GOALIE: at least one sub-role is needed"),
    (lambda: _with("formations", "Short", Formation("Short", (Slot("CHASER"),), "random")),
     "formations.Short.assign: unknown assignment 'random'"),
    (lambda: _with("formations", "Short", Formation("Long", ())),
     "formations.Short: entry is named 'Long'"),
    (lambda: _with("formations", "Short",
                   Formation("Short", (Slot("CHASER"),), roles_by_players={"2": (Slot("CHASER"),)})),
     "formations.Short.roles_by_players: expected a number, got str"),
    (lambda: _with("formations", "Short", Formation("Short", (Slot("CHASER"),), hold="1")),
     "formations.Short.hold: expected a number, got str"),
    (lambda: _with("sub_roles", "if", SubRole("if", FixedPoint((0.0, 0.0)))),
     "sub_roles key: 'if' is not a name (a letter or '_', then letters, digits or '_', "
     "at most 64 characters, ASCII, not a Python keyword)"),
    (lambda: _with("sub_roles", "KEEPER",
                   SubRole("KEEPER", FixedPoint((0.0, 0.0)), flags=frozenset({"fly"}))),
     "sub_roles.KEEPER.flags: unknown flag 'fly'"),
]  # fmt: skip


@pytest.mark.parametrize(("build", "message"), REFUSED, ids=[m for _, m in REFUSED])
def test_refusals_are_located_in_full(build, message):
    with pytest.raises(ValueError, match="^" + re.escape(message) + "$"):
        export_source(build(), "x.yaml")


def test_a_generated_name_that_replaces_a_runtime_function_is_refused():
    # No playbook name can reach this with the shipped runtime (its functions carry none of
    # the generated prefixes), so the guard is checked on two small texts.
    runtime = "import math\n\n\ndef clip(v, lo, hi):\n    return v\n\n\nLIMIT = 1\n"
    generated = "def clip(bx):\n    return bx\n\n\nLIMIT = 2\nOTHER = 3\n"
    with pytest.raises(ValueError, match="^generated names clash with the runtime: LIMIT, clip$"):
        codegen._check_no_shadowing(runtime, generated)
    codegen._check_no_shadowing(runtime, "OTHER = 3\n\n\ndef plan():\n    pass\n")


class _Package:
    """Stands in for ``importlib.resources.files("playbook")`` with a runtime of given text."""

    def __init__(self, text: str) -> None:
        self.text = text

    def joinpath(self, name: str) -> _Package:
        assert name == "runtime.py"
        return self

    def read_text(self, encoding: str) -> str:
        return self.text


@pytest.mark.parametrize(
    "text",
    ["import os\n", "import math, os\n", "from math import pi\n", "def f():\n    import sys\n"],
)
def test_a_runtime_that_imports_more_than_math_is_refused(monkeypatch, text):
    monkeypatch.setattr(codegen, "files", lambda package: _Package(text))
    with pytest.raises(
        ValueError, match="^playbook/runtime.py must import only math to be exported$"
    ):
        codegen.runtime_source()


def test_a_runtime_that_imports_only_math_is_taken_verbatim(monkeypatch):
    text = "import math\n\n\ndef f():\n    return math.pi\n"
    monkeypatch.setattr(codegen, "files", lambda package: _Package(text))
    assert codegen.runtime_source() == text


def test_a_source_name_that_is_not_text_is_located():
    with pytest.raises(ValueError, match="^source file: expected text, got int$"):
        export_source(rich_playbook(), 3)


def _field(**changes) -> dict:
    return {"field": replace(rich_playbook().field, **changes)}


@pytest.mark.parametrize(
    ("changes", "message"),
    [
        ({"format_version": "1"}, "format: expected a number, got str"),
        ({"name": 3}, "name: expected text, got int"),
        (_field(name=3), "field: expected text, got int"),
        (_field(length="x"), "field.length: expected a number, got str"),
        (_field(width="x"), "field.width: expected a number, got str"),
        ({"goalie_number": "1"}, "goalie_number: expected a number, got str"),
        ({"team_size": "5"}, "team_size: expected a number, got str"),
        (
            {"strategy_by_players": {"2": "sMain"}},
            "strategy_by_players: expected a number, got str",
        ),
    ],
    ids=lambda v: v if isinstance(v, str) else None,
)
def test_a_playbook_constant_that_is_not_a_value_is_located(changes, message):
    with pytest.raises(ValueError, match="^" + re.escape(message) + "$"):
        export_source(replace(rich_playbook(), **changes), "x.yaml")


def test_every_broken_reference_is_named_in_one_message():
    pb = replace(rich_playbook(), default_strategy="sNone", strategy_by_players={2: "sGone"})
    message = "default_strategy: unknown strategy 'sNone'; strategy_by_players.2: unknown strategy 'sGone'"
    with pytest.raises(ValueError, match="^" + re.escape(message) + "$"):
        export_source(pb, "x.yaml")
