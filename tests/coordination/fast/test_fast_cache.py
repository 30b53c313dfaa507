"""``coordination.fast.cache``: a cached kernel is keyed on its file and every project module
it imports, so an edit to a callee's or a constant's file compiles it afresh."""

import ast
import importlib.util
import sys

import pytest

from coordination.fast import JIT_ENABLED
from coordination.fast import teammates as f_mates
from coordination.fast.cache import PACKAGES, ROOT, _imports, _module_file, closure_stamp


def _closure(rel: str) -> set[str]:
    seen, todo = set(), [ROOT / rel]
    while todo:
        path = todo.pop()
        if path not in seen:
            seen.add(path)
            todo += _imports(path)
    return {p.relative_to(ROOT).as_posix() for p in seen}


def test_the_closure_holds_callees_and_constants_files():
    got = _closure("coordination/fast/teammates.py")
    assert {"coordination/fast/mathops.py", "coordination/fast/chase_time.py",
            "coordination/teammates.py", "coordination/messages.py",
            "playbook/runtime.py"} <= got  # fmt: skip
    assert not any(p.startswith(("numpy", "numba")) for p in got)
    assert closure_stamp(str(ROOT / "coordination/fast/teammates.py")) != closure_stamp(
        str(ROOT / "coordination/fast/mathops.py")
    )


@pytest.mark.skipif(not JIT_ENABLED, reason="plain Python has no cache")
def test_project_kernels_get_the_closure_key_and_others_numbas(tmp_path):
    locator = f_mates.predict._cache._impl.locator
    assert type(locator).__name__ in ("InTreeLocator", "UserDirLocator")
    assert locator.get_source_stamp()[1] == closure_stamp(f_mates.__file__)
    outside = tmp_path / "elsewhere.py"
    outside.write_text("import numba\n\n@numba.njit(cache=True)\ndef f(x):\n    return x + 1\n")
    spec = importlib.util.spec_from_file_location("elsewhere", outside)
    module = importlib.util.module_from_spec(spec)
    sys.modules["elsewhere"] = module
    try:
        spec.loader.exec_module(module)
        assert type(module.f._cache._impl.locator).__module__ == "numba.core.caching"
    finally:
        del sys.modules["elsewhere"]


def _parsed_imports(path) -> set:
    """What the parser says ``path`` imports (the project's modules): the pattern's oracle."""
    names: list[str] = []
    for node in ast.walk(ast.parse(path.read_bytes())):
        if isinstance(node, ast.Import):
            names += [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names += [node.module, *(f"{node.module}.{a.name}" for a in node.names)]
    return {_module_file(n) for n in names} - {None}


def test_the_import_pattern_finds_every_import_the_parser_finds():
    files = [p for pkg in PACKAGES for p in sorted((ROOT / pkg).rglob("*.py"))]
    assert len(files) > 100
    for path in files:
        missed = _parsed_imports(path) - set(_imports(path))
        assert not missed, f"{path}: the pattern misses {sorted(map(str, missed))}"


def test_the_import_pattern_reads_every_form(tmp_path):
    src = tmp_path / "m.py"
    src.write_text(
        "import coordination.roles as r, playbook.field\n"
        "from coordination import (\n    messages,  # a comment\n    brain as b,\n)\n"
        "def f():\n    from playbook.runtime import wrap_angle; import coordination.params\n"
        "x = 1  # import coordination.teammates is a comment, not an import\n"
        "from . import situational\n"
    )
    got = {p.relative_to(ROOT).as_posix() for p in _imports(src)}
    assert got == {
        "coordination/roles.py", "playbook/field.py", "coordination/__init__.py",
        "coordination/messages.py", "coordination/brain/__init__.py", "playbook/runtime.py",
        "coordination/params.py",
    }  # fmt: skip
