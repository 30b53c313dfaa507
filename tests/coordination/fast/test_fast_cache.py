"""``coordination.fast.cache``: a cached kernel is keyed on its file and every project module
it imports, so an edit to a callee's or a constant's file compiles it afresh."""

import importlib.util
import sys

import pytest

from coordination.fast import JIT_ENABLED
from coordination.fast import teammates as f_mates
from coordination.fast.cache import ROOT, _imports, closure_stamp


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
