"""References that whole-team samples add to a document, kept whole by renames and deletes:
a ``team_samples`` sub-role names its formation, and a formation's ``samples`` name their
sub-roles (``web.editor.document.rename`` / ``delete`` call these)."""

from __future__ import annotations

from collections.abc import Iterator, MutableMapping
from typing import Any


def _team_positions(doc: MutableMapping) -> Iterator[tuple[str, MutableMapping]]:
    """(sub-role, its position) for every ``team_samples`` sub-role."""
    subs = doc.get("sub_roles")
    for name, body in subs.items() if isinstance(subs, MutableMapping) else ():
        pos = body.get("position") if isinstance(body, MutableMapping) else None
        if isinstance(pos, MutableMapping) and pos.get("type") == "team_samples":
            yield str(name), pos


def _sample_positions(doc: MutableMapping) -> Iterator[tuple[MutableMapping, MutableMapping]]:
    """(formation, one sample's positions) for every whole-team sample."""
    forms = doc.get("formations")
    for f in forms.values() if isinstance(forms, MutableMapping) else ():
        samples = f.get("samples") if isinstance(f, MutableMapping) else None
        for s in samples if isinstance(samples, list) else ():
            places = s.get("positions") if isinstance(s, MutableMapping) else None
            if isinstance(places, MutableMapping):
                yield f, places


def _rename_key(m: Any, old: str, new: str) -> None:
    keys = list(m)
    value = m.pop(old)
    if hasattr(m, "insert"):
        m.insert(keys.index(old), new, value)  # where it was (a ruamel CommentedMap)
    else:
        m[new] = value


def rename(doc: MutableMapping, kind: str, old: str, new: str) -> None:
    if kind == "formation":
        for _, pos in _team_positions(doc):
            if pos.get("formation") == old:
                pos["formation"] = new
    elif kind == "sub_role":
        for _, places in _sample_positions(doc):
            if old in places:
                _rename_key(places, old, new)


def refusal(doc: MutableMapping, kind: str, name: str) -> str | None:
    """Why ``name`` cannot be deleted, or None."""
    if kind == "formation":
        users = [s for s, pos in _team_positions(doc) if pos.get("formation") == name]
        if users:
            return (
                f"{', '.join(users)} stand where {name}'s team samples put them; give them "
                "another position type first"
            )
    return None


def delete(doc: MutableMapping, kind: str, name: str) -> None:
    """A deleted sub-role leaves every team sample; a formation left placing no one loses
    its samples."""
    if kind != "sub_role":
        return
    emptied = []
    for f, places in _sample_positions(doc):
        if name in places:
            del places[name]
            if not places:
                emptied.append(f)
    for f in emptied:
        f.pop("samples", None)
