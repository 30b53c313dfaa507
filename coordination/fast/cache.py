"""numba's on-disk cache, keyed on everything a kernel's code is made of.

numba keys a cached kernel on its own source file only. A kernel's machine code also holds
the kernels it calls (compiled into it) and the module constants it reads (frozen into it),
both often from other files: after an edit there, numba would load the old code, and a
caller loaded from the cache even hands its old copy of a callee to that callee's own
dispatcher. So the kernels of this project's packages are keyed on the content of their
file and of every project module it imports, directly or not (found by reading the
``import`` statements, so the key is the same in every process); any edit there compiles
them afresh. Kernels of other packages keep numba's own key.
"""

from __future__ import annotations

import functools
import hashlib
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
PACKAGES = ("coordination", "playbook")


def _module_file(name: str) -> Path | None:
    """The source file of project module ``name``, or None (another package, or a name
    imported from a module rather than a module)."""
    if name.split(".")[0] not in PACKAGES:
        return None
    base = ROOT.joinpath(*name.split("."))
    for path in (base.with_suffix(".py"), base / "__init__.py"):
        if path.is_file():
            return path
    return None


# An import statement at the start of a line (in a function too): ``from M import a, (b as
# c, ...)`` or ``import M as x, N``. Read by a pattern, not by parsing: parsing the closures'
# files took about 0.25 s in every process that loads kernels (each sweep worker). A line in
# a docstring that reads like an import only adds a file to the key, never loses one;
# ``tests/coordination/fast/test_fast_cache.py`` holds the pattern to the parser on every file.
_IMPORT = re.compile(
    r"^[ \t]*(?:from[ \t]+([\w.]+)[ \t]+import[ \t]+(\([^)]*\)|[^\n]*)|import[ \t]+([^\n]*))",
    re.MULTILINE,
)


def _names(text: str) -> list[str]:
    """The module names of ``a as b, c`` (one import's list, comments and parentheses gone)."""
    out = []
    for part in re.sub(r"#[^\n]*", "", text).strip("() \t\n").split(","):
        words = part.split()
        if words:
            out.append(words[0])
    return out


@functools.cache
def _imports(path: Path) -> tuple[Path, ...]:
    """The project modules ``path`` imports (anywhere in it)."""
    names: list[str] = []
    # Joined continuation lines, and one statement a line.
    text = path.read_text(encoding="utf-8").replace("\\\n", " ").replace(";", "\n")
    for m in _IMPORT.finditer(text):
        module, what, plain = m.groups()
        if module is not None:
            names += [module, *(f"{module}.{a}" for a in _names(what))]
        else:
            names += _names(plain)
    found = {_module_file(n) for n in names} - {None}
    return tuple(sorted(found))  # type: ignore[arg-type]


@functools.cache
def closure_stamp(py_file: str) -> bytes:
    """A digest of ``py_file`` and of every project module it imports, directly or not."""
    seen: set[Path] = set()
    todo = [Path(py_file).resolve()]
    while todo:
        path = todo.pop()
        if path not in seen:
            seen.add(path)
            todo += _imports(path)
    digest = hashlib.sha256()
    for path in sorted(seen):
        digest.update(path.relative_to(ROOT).as_posix().encode() + b"\0" + path.read_bytes())
    return digest.digest()


def _ours(py_file: str) -> bool:
    path = Path(py_file).resolve()
    return path.is_relative_to(ROOT) and path.relative_to(ROOT).parts[0] in PACKAGES


_installed = False


def install() -> None:
    """Key this project's cached kernels on their import closure (once per process)."""
    global _installed
    if _installed:
        return
    from numba.core import caching

    class _ClosureStamped:
        def get_source_stamp(self):  # type: ignore[no-untyped-def]
            return (super().get_source_stamp(), closure_stamp(self._py_file))  # type: ignore[misc]

        @classmethod
        def from_function(cls, py_func, py_file):  # type: ignore[no-untyped-def]
            if not _ours(py_file):
                return None
            return super().from_function(py_func, py_file)  # type: ignore[misc]

    class UserDirLocator(_ClosureStamped, caching.UserProvidedCacheLocator):
        pass

    class InTreeLocator(_ClosureStamped, caching.InTreeCacheLocator):
        pass

    caching.CacheImpl._locator_classes[:0] = [UserDirLocator, InTreeLocator]
    _installed = True
