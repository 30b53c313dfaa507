"""Edits of what the field cannot show: conditions, headings, flags, slots, sub-role lists.

Like ``web.editor.document``, each function changes the round-trip document in place or
raises ``EditError`` and leaves it alone. They cover what was YAML-only before: the ``when``
of a strategy's formation choices and of a role's sub-role choices, and their order; a
sub-role's heading and flags; a formation's slot order, ``assign``, ``hold`` and
``roles_by_players``; putting a sub-role into a role's list and taking it out.

A typed value reaches the document only through ``strictly``: the edited document is
checked with the loader ``playbook validate`` uses, and an edit that adds a problem is
refused with the loader's located message, so the panel never leaves a playbook broken by
what was typed into it.
"""

from __future__ import annotations

import math
from collections.abc import Callable, MutableMapping, MutableSequence
from dataclasses import dataclass
from typing import Any

from ruamel.yaml.comments import CommentedMap, CommentedSeq

from playbook.io.yamlsafe import parse as parse_yaml
from playbook.io.yamlsafe import round_trip_document
from playbook.model import ASSIGNMENTS, is_name
from playbook.positions import FLAGS, HEADING_TYPES
from web.editor import document as docs
from web.editor import storage
from web.editor.document import EditError

Document = MutableMapping[str, Any]

# Whose choices carry a ``when``: a strategy lists formations, a role lists sub-roles.
CHOICES = {"strategy": ("formations", "formation"), "role": ("sub_roles", "sub_role")}
HEADINGS = tuple(HEADING_TYPES)
ASSIGNS = tuple(ASSIGNMENTS)
# A choice put into a role goes before the role's fallback with this condition, so the
# role's answers stay as they were until the user gives it a condition of its own.
NEVER: dict[str, Any] = {"not": {"always": True}}
MAX_HOLD_S = 600.0  # a whole half; longer would keep roles past any use


# --- checked edits ---------------------------------------------------------------------------


def strictly(change: Callable[[Document], Any], filename: str) -> Callable[[Document], Any]:
    """``change``, refused (EditError with the loader's located problems) when the document
    it leaves has a problem the document before it did not have."""

    def checked(doc: Document) -> Any:
        before = {(p.path, p.message) for p in _problems(doc, filename)}
        result = change(doc)
        new = [str(p) for p in _problems(doc, filename) if (p.path, p.message) not in before]
        if new:
            raise EditError("\n".join(new))
        return result

    return checked


def _problems(doc: Document, filename: str) -> tuple[Any, ...]:
    try:
        storage.parse(doc, filename)
    except storage.PlaybookError as err:
        return err.problems
    return ()


def _flow(value: Any) -> Any:
    """``value`` with every mapping and list in flow style: one line in the file."""
    if isinstance(value, MutableMapping):
        m = CommentedMap((k, _flow(v)) for k, v in value.items())
        m.fa.set_flow_style()
        return m
    if isinstance(value, list | tuple | MutableSequence):
        s = CommentedSeq(_flow(v) for v in value)
        s.fa.set_flow_style()
        return s
    return value


def parse_condition(text: str) -> Any:
    """A condition typed as YAML (``{ball_side: left}``, or ``ball_side: left``), read as
    safely as a playbook file; blank text is ``None`` (always). What it means is for the
    loader to say once it is in the document."""
    t = str(text).strip()
    if not t:
        return None
    try:
        value = round_trip_document(parse_yaml(t, "when"))
    except storage.PlaybookError as err:
        raise EditError("\n".join(str(p) for p in err.problems)) from None
    if not isinstance(value, MutableMapping) or not value:
        raise EditError(f"when: expected a condition such as {{ball_side: left}}, got {t!r}")
    return _flow(value)


def show_condition(value: Any) -> str:
    """A ``when`` as one line of YAML, as the box shows it."""
    if value is None:
        return ""
    if isinstance(value, MutableMapping):
        return "{" + ", ".join(f"{k}: {show_condition(v)}" for k, v in value.items()) + "}"
    if isinstance(value, list | tuple | MutableSequence):
        return "[" + ", ".join(show_condition(v) for v in value) + "]"
    if isinstance(value, bool):
        return "true" if value else "false"
    return str(value)


# --- choices and their conditions ------------------------------------------------------------


def choices(doc: Document, owner_kind: str, owner: str) -> MutableSequence:
    """A strategy's formation choices or a role's sub-role choices."""
    if owner_kind not in CHOICES:
        raise EditError(f"only a strategy or a role has choices, not a {owner_kind}")
    key, _ = CHOICES[owner_kind]
    body = docs.table(doc, owner_kind).get(owner)
    seq = body.get(key) if isinstance(body, MutableMapping) else None
    if not isinstance(seq, MutableSequence):
        raise EditError(f"unknown {owner_kind.replace('_', '-')} {owner!r}")
    return seq


@dataclass(frozen=True)
class ChoiceView:
    index: int
    name: str
    when: str  # as the box shows it; "" is always


def choice_views(doc: Document, owner_kind: str, owner: str) -> list[ChoiceView]:
    _, name_key = CHOICES[owner_kind]
    out = []
    for i, c in enumerate(choices(doc, owner_kind, owner)):
        if isinstance(c, MutableMapping):
            out.append(ChoiceView(i, str(c.get(name_key)), show_condition(c.get("when"))))
    return out


def _choice(doc: Document, owner_kind: str, owner: str, index: int) -> MutableMapping:
    seq = choices(doc, owner_kind, owner)
    if not 0 <= index < len(seq) or not isinstance(seq[index], MutableMapping):
        raise EditError(f"{owner} has no choice {index}")
    return seq[index]


def set_when(doc: Document, owner_kind: str, owner: str, index: int, when: Any) -> None:
    """Sets (``when`` a mapping) or removes (None: always) the condition of a choice."""
    c = _choice(doc, owner_kind, owner, index)
    if when is None:
        if "when" in c:
            del c["when"]
    else:
        c["when"] = _flow(when)


def move(seq: MutableSequence, index: int, delta: int) -> int:
    """Moves item ``index`` by ``delta`` places (-1 up, +1 down); returns where it is now."""
    to = index + delta
    if not 0 <= index < len(seq):
        raise EditError(f"there is no item {index} to move")
    if not 0 <= to < len(seq):
        raise EditError("already " + ("first" if delta < 0 else "last"))
    item = seq.pop(index)
    seq.insert(to, item)
    return to


def move_choice(doc: Document, owner_kind: str, owner: str, index: int, delta: int) -> int:
    return move(choices(doc, owner_kind, owner), index, delta)


# --- sub-roles in roles ----------------------------------------------------------------------


def roles_of(doc: Document, sub_role: str) -> list[str]:
    """The roles whose choices list ``sub_role``."""
    out = []
    for role, body in docs.table(doc, "role").items():
        seq = body.get("sub_roles") if isinstance(body, MutableMapping) else None
        if isinstance(seq, MutableSequence) and any(
            isinstance(c, MutableMapping) and c.get("sub_role") == sub_role for c in seq
        ):
            out.append(str(role))
    return out


def put_into_role(doc: Document, role: str, sub_role: str) -> int:
    """Lists ``sub_role`` in ``role``'s choices, just before the fallback (the last choice),
    with a condition that never holds: the role answers as before until the condition is
    edited. Returns the new choice's index."""
    if sub_role not in docs.table(doc, "sub_role"):
        raise EditError(f"unknown sub-role {sub_role!r}")
    seq = choices(doc, "role", role)
    if sub_role in [c.get("sub_role") for c in seq if isinstance(c, MutableMapping)]:
        raise EditError(f"{role} already lists {sub_role}")
    at = max(len(seq) - 1, 0)
    seq.insert(at, docs.flow_map(sub_role=sub_role, when=_flow(NEVER)))
    return at


def take_out_of_role(doc: Document, role: str, sub_role: str) -> None:
    seq = choices(doc, "role", role)
    where = [
        i
        for i, c in enumerate(seq)
        if isinstance(c, MutableMapping) and c.get("sub_role") == sub_role
    ]
    if not where:
        raise EditError(f"{role} does not list {sub_role}")
    if len(seq) == 1:
        raise EditError(f"{sub_role} is {role}'s only sub-role; put another in first")
    for i in reversed(where):
        del seq[i]


# --- headings and flags ----------------------------------------------------------------------


def _sub_role(doc: Document, name: str) -> MutableMapping:
    sr = docs.table(doc, "sub_role").get(name)
    if not isinstance(sr, MutableMapping):
        raise EditError(f"unknown sub-role {name!r}")
    return sr


def heading(doc: Document, name: str) -> tuple[str, float]:
    """(type, angle) of a sub-role's heading; face_ball when it gives none."""
    h = _sub_role(doc, name).get("heading")
    if not isinstance(h, MutableMapping):
        return "face_ball", 0.0
    return str(h.get("type", "face_ball")), float(h.get("angle", 0.0) or 0.0)


def set_heading(doc: Document, name: str, kind: str, angle: float = 0.0) -> None:
    if kind not in HEADINGS:
        raise EditError(f"heading must be one of {', '.join(HEADINGS)}")
    if not (math.isfinite(angle) and -math.pi <= angle <= math.pi):
        raise EditError(f"angle {angle:g} is outside -pi .. pi")
    sr = _sub_role(doc, name)
    if kind == "face_ball":
        if "heading" in sr:
            del sr["heading"]  # the default, as the format's reference writes it
        return
    sr["heading"] = (
        docs.flow_map(type=kind, angle=docs.num(angle))
        if kind == "fixed"
        else docs.flow_map(type=kind)
    )


def flags(doc: Document, name: str) -> list[str]:
    f = _sub_role(doc, name).get("flags")
    return [str(x) for x in f] if isinstance(f, MutableSequence) else []


def set_flag(doc: Document, name: str, flag: str, on: bool) -> None:
    if flag not in FLAGS:
        raise EditError(f"unknown flag {flag!r}; known: {', '.join(FLAGS)}")
    sr = _sub_role(doc, name)
    have = flags(doc, name)
    if on and flag not in have:
        if isinstance(sr.get("flags"), MutableSequence):
            sr["flags"].append(flag)
        else:
            sr["flags"] = docs.flow_seq([flag])
    elif not on and flag in have:
        sr["flags"].remove(flag)
        if not sr["flags"]:
            del sr["flags"]


# --- formations: slots, assign, hold ---------------------------------------------------------


def _formation(doc: Document, name: str) -> MutableMapping:
    f = docs.table(doc, "formation").get(name)
    if not isinstance(f, MutableMapping):
        raise EditError(f"unknown formation {name!r}")
    return f


def set_assign(doc: Document, formation: str, assign: str) -> None:
    if assign not in ASSIGNS:
        raise EditError(f"assign must be one of {', '.join(ASSIGNS)}")
    _formation(doc, formation)["assign"] = assign


def set_hold(doc: Document, formation: str, seconds: float) -> None:
    if not (math.isfinite(seconds) and 0.0 <= seconds <= MAX_HOLD_S):
        raise EditError(f"hold {seconds:g} is outside 0 .. {MAX_HOLD_S:g} s")
    f = _formation(doc, formation)
    if seconds == 0.0:
        if "hold" in f:
            del f["hold"]  # the default
        return
    f["hold"] = docs.num(seconds)


def slot_list(doc: Document, formation: str, players: int | None) -> MutableSequence:
    """The formation's ``roles`` (players None) or its ``roles_by_players`` list for
    ``players`` field players."""
    f = _formation(doc, formation)
    if players is None:
        seq = f.get("roles")
    else:
        rbp = f.get("roles_by_players")
        seq = rbp.get(players) if isinstance(rbp, MutableMapping) else None
    if not isinstance(seq, MutableSequence):
        what = "no roles" if players is None else f"no slots for {players} field players"
        raise EditError(f"formation {formation} has {what}")
    return seq


def slot_counts(doc: Document, formation: str) -> list[int]:
    rbp = _formation(doc, formation).get("roles_by_players")
    return sorted(int(n) for n in rbp) if isinstance(rbp, MutableMapping) else []


def show_slot(slot: Any) -> str:
    if isinstance(slot, MutableMapping):
        sub = slot.get("sub_role")
        return f"{slot.get('role')}/{sub}" if sub else str(slot.get("role"))
    return str(slot)


def show_slots(seq: MutableSequence) -> str:
    return ", ".join(show_slot(s) for s in seq)


def parse_slots(text: str, doc: Document) -> list[Any]:
    """Slots typed as ``CHASER, DEFENDER/LEFT_DEEP_BACK``: a role, or a role pinned to a
    sub-role; every name must be defined."""
    roles, subs = docs.table(doc, "role"), docs.table(doc, "sub_role")
    out: list[Any] = []
    parts = [p.strip() for p in str(text).split(",")]
    if not any(parts):
        raise EditError("slots: give at least one role, e.g. CHASER, DEFENDER/LEFT_DEEP_BACK")
    for i, part in enumerate(parts):
        role, _, sub = (s.strip() for s in part.partition("/"))
        if not is_name(role) or role not in roles:
            raise EditError(f"slot {i + 1}: {role!r} is not a role of this playbook")
        if sub and sub not in subs:
            raise EditError(f"slot {i + 1}: {sub!r} is not a sub-role of this playbook")
        out.append(docs.flow_map(role=role, sub_role=sub) if sub else role)
    return out


def set_slots(doc: Document, formation: str, players: int | None, slots: list[Any]) -> None:
    f = _formation(doc, formation)
    if players is None:
        f["roles"] = _slot_seq(slots, f.get("roles"))
        return
    rbp = f.get("roles_by_players")
    if not isinstance(rbp, MutableMapping):
        rbp = f["roles_by_players"] = CommentedMap()
    rbp[players] = _slot_seq(slots, rbp.get(players))


def _slot_seq(slots: list[Any], old: Any) -> CommentedSeq:
    seq = CommentedSeq(slots)
    if not isinstance(old, CommentedSeq) or old.fa.flow_style():
        seq.fa.set_flow_style()
    return seq


def move_slot(doc: Document, formation: str, players: int | None, index: int, delta: int) -> int:
    return move(slot_list(doc, formation, players), index, delta)


def add_players_slots(doc: Document, formation: str, players: int) -> None:
    """A ``roles_by_players`` list for ``players`` field players, started as the first
    ``players`` of the formation's roles."""
    if players < 1:
        raise EditError("field players: at least 1")
    if players in slot_counts(doc, formation):
        raise EditError(f"{formation} already has slots for {players} field players")
    base = list(_formation(doc, formation).get("roles") or [])
    if len(base) < players:
        raise EditError(f"{formation} has {len(base)} roles; {players} slots need that many")
    set_slots(doc, formation, players, [_copy_slot(s) for s in base[:players]])


def _copy_slot(s: Any) -> Any:
    return docs.flow_map(**dict(s)) if isinstance(s, MutableMapping) else s


def remove_players_slots(doc: Document, formation: str, players: int) -> None:
    f = _formation(doc, formation)
    rbp = f.get("roles_by_players")
    if not isinstance(rbp, MutableMapping) or players not in rbp:
        raise EditError(f"{formation} has no slots for {players} field players")
    del rbp[players]
    if not rbp:
        del f["roles_by_players"]
