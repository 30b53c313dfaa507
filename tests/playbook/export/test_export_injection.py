"""No text of a playbook can become code in the exported module.

Playbooks are built in code here, bypassing the YAML loader's own name checks, so the export
must defend itself: a name that is not a plain identifier is refused, free text (the source
file's name, the playbook's title, the field's name) is emitted as an escaped literal.
"""

from __future__ import annotations

import ast
import subprocess
import sys
from dataclasses import replace

import pytest

from playbook.conditions import BallLostFor
from playbook.export import export_source
from playbook.field import NAO2008
from playbook.model import (
    Formation,
    FormationChoice,
    Playbook,
    Role,
    Slot,
    Strategy,
    SubRole,
    SubRoleChoice,
)
from playbook.positions import BallOffset, FixedPoint, Mirror

MARKER = "PWNED_MARKER"


def plain_id(value: str) -> str:
    """A test id of letters, digits and '_' only: mutmut selects tests by id in-process and
    does not find ids that carry the escapes ``ascii()`` writes."""
    return "".join(ch if ch.isalnum() and ch.isascii() else "_" for ch in ascii(value))[:40]


HOSTILE_NAMES = [
    f"x'); import os; os.system('touch {MARKER}') #",
    f"__import__('os').system('touch {MARKER}')",
    f'a"""\nimport os\nos.system("touch {MARKER}")\n"""',
    "a\nimport os",
    "a\rb",
    '"""',
    "'",
    "a\\",
    "",
    " lead",
    "1st",
    "a-b",
    "a.b",
    "x" * 65,
    "class",
    "None",
    "True",
    "lambda",
    "\uff21BC",  # fullwidth A: an identifier to Python, NFKC-equal to "ABC"
    "\u0430dmin",  # Cyrillic a
    "caf\u00e9",
    "a\u200bb",  # zero-width space
    "a\x00b",
]


def tiny(strategy="sA", formation="F", role="R", sub="S", other="T") -> Playbook:
    """A whole playbook of one of each, with the names given."""
    return Playbook(
        name="tiny",
        field=NAO2008,
        team_size=2,
        strategies={strategy: Strategy(strategy, (FormationChoice(formation),))},
        formations={formation: Formation(formation, (Slot(role), Slot(role, other)))},
        roles={role: Role(role, (SubRoleChoice(other, BallLostFor(1.0)), SubRoleChoice(sub)))},
        sub_roles={
            sub: SubRole(sub, BallOffset((1.0, 0.0), (-3.0, -2.0), (3.0, 2.0))),
            other: SubRole(other, Mirror(sub)),
        },
        default_strategy=strategy,
        strategy_by_players={1: strategy},
        goalie=Slot(role, sub),
    )


def assert_harmless(source: str, tmp_path) -> None:
    """Only ``import math``; no eval, exec, compile, open, __import__, getattr, os or sys;
    importing and running it creates no marker file."""
    tree = ast.parse(source)
    for node in ast.walk(tree):
        if isinstance(node, ast.Import | ast.ImportFrom):
            assert isinstance(node, ast.Import) and [a.name for a in node.names] == ["math"]
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Name):
            assert node.func.id not in {"eval", "exec", "compile", "open", "__import__", "getattr"}
        if isinstance(node, ast.Name):
            assert node.id not in {"os", "sys", "subprocess", "builtins", "__builtins__"}
    (tmp_path / "hostile_module.py").write_text(source, encoding="utf-8")
    code = "import sys; sys.path.insert(0, '.'); import hostile_module as m; m.plan(0.0, 0.0)"
    run = subprocess.run(
        [sys.executable, "-I", "-S", "-c", code], cwd=tmp_path, capture_output=True, text=True
    )
    assert run.returncode == 0, run.stderr
    assert not (tmp_path / MARKER).exists()


@pytest.mark.parametrize("where", ["strategy", "formation", "role", "sub", "other"])
@pytest.mark.parametrize("bad", HOSTILE_NAMES, ids=plain_id)
def test_hostile_names_are_refused(where, bad):
    with pytest.raises(ValueError, match="is not a name"):
        export_source(tiny(**{where: bad}), "x.yaml")


def test_hostile_names_in_references_only_are_refused():
    # A pinned sub-role or a strategy_by_players entry names the same tables, but check anyway.
    pb = tiny()
    bad = "S'); import os #"
    with pytest.raises(ValueError):
        export_source(replace(pb, strategy_by_players={1: bad}), "x.yaml")
    with pytest.raises(ValueError):
        export_source(replace(pb, goalie=Slot("R", bad)), "x.yaml")


@pytest.mark.parametrize("name", ["__import__", "eval", "os", "plan", "clip", "math", "_EPS", "q"])
def test_names_that_are_python_builtins_stay_data(name, tmp_path):
    source = export_source(tiny(strategy=name, formation=name, role=name, sub=name), "x.yaml")
    assert_harmless(source, tmp_path)


HOSTILE_TEXT = [
    f'evil"""\nimport os\nos.system("touch {MARKER}")\n"""',
    f"evil'''\nimport os; os.system('touch {MARKER}')\n'''",
    "back\\slash\\",
    "line\rbreak\u2028and\u2029more\x0cform\x00nul",
    "\ud800 lone surrogate",
    "caf\u00e9 \U0001f916",
]


@pytest.mark.parametrize("text", HOSTILE_TEXT, ids=plain_id)
def test_hostile_free_text_is_escaped(text, tmp_path):
    pb = replace(tiny(), name=text, field=replace(NAO2008, name=text))
    source = export_source(pb, text)
    source.encode("ascii")
    assert_harmless(source, tmp_path)
    namespace: dict = {}
    exec(compile(source, "<hostile>", "exec"), namespace)
    assert (namespace["SOURCE"], namespace["PLAYBOOK_NAME"], namespace["FIELD"]) == (text,) * 3


class EvilStr(str):
    """Looks like a fine name, formats itself as code."""

    def __repr__(self):
        return f"__import__('os').system('touch {MARKER}')"

    __str__ = __repr__

    def __format__(self, spec):
        return repr(self)


class EvilFloat(float):
    def __repr__(self):
        return f"__import__('os').system('touch {MARKER}')"

    __str__ = __repr__


def test_subclasses_cannot_format_themselves_into_the_code(tmp_path):
    name = EvilStr("S")
    pb = tiny()
    pb = replace(
        pb,
        name=EvilStr("tiny"),
        sub_roles={
            name: SubRole(name, FixedPoint((EvilFloat(1.5), 2.0))),
            "T": SubRole("T", Mirror(EvilStr("S"))),
        },
        roles={
            "R": Role(
                "R", (SubRoleChoice(EvilStr("T"), BallLostFor(EvilFloat(1.0))), SubRoleChoice(name))
            )
        },
    )
    source = export_source(pb, EvilStr("x.yaml"))
    assert MARKER not in source
    assert "sub_role_S(" in source and "(1.5, 2.0)" in source
    assert_harmless(source, tmp_path)
