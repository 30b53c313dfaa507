"""The data folders installed with the distribution (``strategies/``, ``scenarios/``,
``sweeps/``): YAML files, no code. Each is installed as a namespace package, so its files are
found through the package's search locations; ``importlib.resources`` refuses the non-folder
entry an editable install adds to a namespace package's path.

>>> shipped_file("strategies", "nbites2008").name
'nbites2008.yaml'
>>> shipped_file("strategies", "../etc/passwd") is None
True
"""

from __future__ import annotations

import importlib.util
from pathlib import Path


def _folders(package: str) -> list[Path]:
    try:
        spec = importlib.util.find_spec(package)
    except (ImportError, ValueError):
        return []
    if spec is None or spec.submodule_search_locations is None:
        return []
    return [Path(f) for f in spec.submodule_search_locations]


def shipped_file(package: str, name: str) -> Path | None:
    """``PACKAGE/NAME.yaml`` if it is shipped; None otherwise, and for a name that is not a
    plain file stem (a path cannot reach outside the folder)."""
    if not name or name.startswith(".") or "/" in name or "\\" in name:
        return None
    for folder in _folders(package):
        candidate = folder / f"{name}.yaml"
        if candidate.is_file():
            return candidate
    return None


def file_or_shipped(ref: str, base: Path, package: str) -> Path | None:
    """What a file names by ``ref``: the file ``base/ref`` if there is one, else the shipped
    ``PACKAGE/REF.yaml`` (a plain name only); None when neither exists."""
    candidate = base / ref
    if candidate.is_file():
        return candidate
    return shipped_file(package, ref)


def shipped_files(package: str) -> list[Path]:
    """Every ``PACKAGE/*.yaml``, by file name; the first location wins a name."""
    seen: dict[str, Path] = {}
    for folder in _folders(package):
        for p in sorted(folder.glob("*.yaml")):
            seen.setdefault(p.name, p)
    return list(seen.values())
