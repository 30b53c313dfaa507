"""Strategies -> formations -> roles -> sub-roles, in the panel.

The playbook keeps these in four flat tables that refer to one another by name; the tree is
that web of references read top down: a strategy's formation choices, a formation's roles
(slots, per-player-count slots and the goalie), a role's sub-role choices plus the sub-roles
the formation pins it to. The tree is read from the *document*, not the last valid playbook,
so a half-finished edit (a new role nothing uses yet) is still there to select.

Names no parent lists are offered too, after the listed ones, so nothing is out of reach.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, MutableMapping
from dataclasses import dataclass, replace
from typing import Any

import viser

from web.editor import document as docs
from web.editor.notes import Notes
from web.editor.state import EditorState, Selection

UNLISTED = " (not listed here)"
IN_NO_ROLE = " (in no role)"  # no role lists it and no slot pins it: no plan uses it
LABELS = {"strategy": "Strategy", "formation": "Formation", "role": "Role", "sub_role": "Sub-role"}
PARENT = {"formation": "strategy", "role": "formation", "sub_role": "role"}


def _table(doc: Mapping, kind: str) -> Mapping:
    t = doc.get(docs.TABLES[kind])
    return t if isinstance(t, Mapping) else {}


def _unique(items: list[Any]) -> list[str]:
    seen: dict[str, None] = {}
    for i in items:
        if isinstance(i, str) and i not in seen:
            seen[i] = None
    return list(seen)


def _slot_names(slot: Any) -> tuple[Any, Any]:
    if isinstance(slot, Mapping):
        return slot.get("role"), slot.get("sub_role")
    return slot, None


def _slots(doc: Mapping, formation: str) -> list[Any]:
    f = _table(doc, "formation").get(formation)
    if not isinstance(f, Mapping):
        return []
    out = list(f.get("roles") or [])
    rbp = f.get("roles_by_players")
    if isinstance(rbp, Mapping):
        for slots in rbp.values():
            out += list(slots or [])
    goalie = f.get("goalie") or doc.get("goalie")
    if goalie is not None:
        out.append(goalie)
    return out


def children(
    doc: Mapping, kind: str, parent: str | None, formation: str | None = None
) -> list[str]:
    """Names of ``kind`` listed under ``parent``, in the parent's order. For sub-roles,
    ``formation`` adds those the formation pins the role to."""
    if parent is None:
        return []
    if kind == "formation":
        s = _table(doc, "strategy").get(parent)
        choices = s.get("formations") if isinstance(s, Mapping) else None
        return _unique([c.get("formation") for c in choices or [] if isinstance(c, Mapping)])
    if kind == "role":
        return _unique([_slot_names(s)[0] for s in _slots(doc, parent)])
    if kind == "sub_role":
        r = _table(doc, "role").get(parent)
        choices = r.get("sub_roles") if isinstance(r, Mapping) else None
        listed = [c.get("sub_role") for c in choices or [] if isinstance(c, Mapping)]
        if formation is not None:
            listed += [
                sr for role, sr in map(_slot_names, _slots(doc, formation)) if role == parent
            ]
        return _unique(listed)
    raise ValueError(f"{kind} has no parent")


def options(doc: Mapping, kind: str, sel: Selection) -> tuple[list[str], list[str]]:
    """(listed under the selected parent, the rest) for one of the tree's dropdowns."""
    every = [str(n) for n in _table(doc, kind)]
    if kind == "strategy":
        return every, []
    parent = getattr(sel, PARENT[kind])
    listed = [n for n in children(doc, kind, parent, sel.formation) if n in every]
    return listed, [n for n in every if n not in listed]


@dataclass(frozen=True)
class Node:
    """One line of the outline: a strategy, formation, role or sub-role, how deep it sits,
    whether it is on the selected path, and what clicking it selects."""

    depth: int
    kind: str
    name: str
    on_path: bool
    selection: Selection


def tree_nodes(doc: Mapping, sel: Selection) -> list[Node]:
    """The tree as the outline shows it: every strategy and formation, the roles of the
    selected formation and the sub-roles of the selected role."""
    nodes: list[Node] = []
    for s in _table(doc, "strategy"):
        nodes.append(Node(0, "strategy", s, s == sel.strategy, Selection(s)))
        for f in children(doc, "formation", s):
            here = s == sel.strategy and f == sel.formation
            nodes.append(Node(1, "formation", f, here, Selection(s, f)))
            if not here:
                continue
            for r in children(doc, "role", f):
                on = r == sel.role
                nodes.append(Node(2, "role", r, on, Selection(s, f, r)))
                if on:
                    for sr in children(doc, "sub_role", r, f):
                        nodes.append(Node(3, "sub_role", sr, sr == sel.sub_role,
                                          Selection(s, f, r, sr)))  # fmt: skip
    return nodes


INDENT = "\u2003\u2003"  # em spaces: a button's label keeps them


def node_label(node: Node) -> str:
    return f"{INDENT * node.depth}{LABELS[node.kind]}: {node.name}"


def _label(name: str, listed: bool, unused: bool = False) -> str:
    return name if listed else name + (IN_NO_ROLE if unused else UNLISTED)


def _name(label: str) -> str:
    for suffix in (UNLISTED, IN_NO_ROLE):
        if label.endswith(suffix):
            return label[: -len(suffix)]
    return label


def unused_sub_roles(doc: Mapping) -> set[str]:
    """Sub-roles no role lists and no slot pins (a HELIOS import arrives so)."""
    used: set[Any] = set()
    for body in _table(doc, "role").values():
        choices = body.get("sub_roles") if isinstance(body, Mapping) else None
        used |= {c.get("sub_role") for c in choices or [] if isinstance(c, Mapping)}
    for f in _table(doc, "formation"):
        used |= {_slot_names(s)[1] for s in _slots(doc, str(f))}
    return {str(n) for n in _table(doc, "sub_role")} - used


class TreePanel:
    """The tree's outline, four dropdowns to walk it and the create / rename / delete row."""

    def __init__(self, gui: viser.GuiApi, state: EditorState, notes: Notes | None = None) -> None:
        self.state = state
        self._gui = gui
        # The outline is a column of buttons, one per node: click one to select it.
        self.outline = gui.add_folder("Outline (click to select)")
        self._shown: list[Node] = []
        self.buttons: list[viser.GuiButtonHandle] = []
        self.dropdowns: dict[str, viser.GuiDropdownHandle] = {}
        for kind in docs.KINDS:
            dd = gui.add_dropdown(LABELS[kind], ("",), initial_value="")
            dd.on_update(lambda e, k=kind: e.client is not None and self._picked(k))
            self.dropdowns[kind] = dd
        with gui.add_folder("Create, rename, delete", expand_by_default=False):
            self.kind = gui.add_dropdown(
                "Item", tuple(LABELS.values()), initial_value=LABELS["sub_role"]
            )
            self.name = gui.add_text("New name", initial_value="")
            row = gui.add_button_group("Action", ("Create", "Rename", "Delete"))
            row.on_click(lambda e: self._act(e.target.value))
            if notes is not None:
                notes.add(gui, "tree")
        self.refresh()

    def _edit(self, label: str, change: Callable[[Any], Any], **how: Any) -> bool:
        """An edit whose refusal is shown under this part of the panel."""
        return self.state.edit(label, change, place="tree", **how)

    def _picked(self, kind: str) -> None:
        self._pick(kind, _name(self.dropdowns[kind].value) or None, self.state.selection)

    def _pick(self, kind: str, value: str | None, sel: Selection) -> None:
        sel = replace(sel, **{kind: value})
        # Picking a parent picks its first child, so the field always shows something.
        order = docs.KINDS.index(kind)
        for child in docs.KINDS[order + 1 :]:
            listed, _ = options(self.state.document, child, sel)
            current = getattr(sel, child)
            sel = replace(
                sel, **{child: current if current in listed else (listed[0] if listed else None)}
            )
        self.state.select(sel)

    def _kind(self) -> str:
        return next(k for k, v in LABELS.items() if v == self.kind.value)

    def _act(self, action: str) -> None:
        kind = self._kind()
        label = LABELS[kind].lower()
        sel = self.state.selection
        current = getattr(sel, kind)
        new = self.name.value.strip()
        if action == "Create":
            parent = getattr(sel, PARENT[kind]) if kind in PARENT else None
            if self._edit(f"create {label} {new}", lambda d: docs.create(d, kind, new, parent)):
                self.state.select(replace(sel, **{kind: new}))
        elif current is None:
            self.state.say(f"select a {label} first", "tree")
        elif action == "Rename":
            if self._edit(
                f"rename {current} to {new}", lambda d: docs.rename(d, kind, current, new)
            ):
                self.state.select(replace(sel, **{kind: new}))
        elif action == "Delete":
            self._edit(f"delete {label} {current}", lambda d: docs.delete(d, kind, current))

    def _show_outline(self, nodes: list[Node]) -> None:
        """Remakes the buttons only when the outline changed (a selection, a rename), not on
        every drag."""
        if nodes == self._shown:
            return
        for b in self.buttons:
            b.remove()
        self.buttons = []
        with self.outline:
            for node in nodes:
                b = self._gui.add_button(
                    node_label(node), color="yellow" if node.on_path else "gray"
                )
                b.on_click(lambda e, n=node: e.client is not None and self._clicked(n))
                self.buttons.append(b)
        self._shown = nodes

    def _clicked(self, node: Node) -> None:
        self._pick(node.kind, node.name, node.selection)

    def refresh(self) -> None:
        with self.state.lock:
            self._refresh()

    def _refresh(self) -> None:
        doc: MutableMapping = self.state.document
        sel = self.state.selection
        self._show_outline(tree_nodes(doc, sel))
        for kind, dd in self.dropdowns.items():
            listed, rest = options(doc, kind, sel)
            unused = unused_sub_roles(doc) if kind == "sub_role" else set()
            labels = tuple(
                [_label(n, True) for n in listed] + [_label(n, False, n in unused) for n in rest]
            )
            current = getattr(sel, kind)
            value = "" if current is None else _label(current, current in listed, current in unused)
            if not labels:
                labels = ("",)
            if value not in labels:
                labels = (value, *labels)
            if tuple(dd.options) != labels:
                dd.options = labels
            dd.value = value
