"""The selected formation's slots, how they are assigned, and how long roles are held.

*Slots for* picks the list to edit: the formation's ``roles`` (for every number of field
players it is long enough for) or one of its ``roles_by_players`` lists. *Slots* shows the
list as ``CHASER, DEFENDER/LEFT_DEEP_BACK`` (a role, or a role pinned to a sub-role), typed
and checked like the file; *Slot* with *Up* / *Down* reorders it (the first slots are the
ones filled when robots are missing). *Assign* and *Hold (s)* are the formation's
``assign`` and ``hold``. A ``roles_by_players`` list is added for a number of field players
(as the first slots of ``roles``) or removed.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import viser

from playbook.io.build import DEFAULT_ASSIGN
from web.editor import document as docs
from web.editor import structure as st
from web.editor.notes import Notes, take
from web.editor.state import EditorState
from web.typed import Bound, NumberBox, parse_number, refusal

ALL = "roles (any number of players)"


def list_label(players: int | None) -> str:
    return ALL if players is None else f"roles_by_players {players}"


def slot_label(i: int, slot: Any) -> str:
    return f"{i}: {st.show_slot(slot)}"


class FormationPanel:
    def __init__(self, gui: viser.GuiApi, state: EditorState, notes: Notes | None = None) -> None:
        self.state = state
        self.players: int | None = None  # the list edited: None is ``roles``
        self._index = 0
        self._shown: str | None = None
        self.assign = gui.add_dropdown("Assign", st.ASSIGNS, initial_value=st.ASSIGNS[0])
        self.assign.on_update(lambda e: e.client is not None and self._assign())
        self.hold = NumberBox(
            gui, "Hold (s)", lambda: Bound(0.0, st.MAX_HOLD_S), self._hold,
            hint="seconds the roles are kept once taken; press Set",
        )  # fmt: skip
        self.lists = gui.add_dropdown("Slots for", (ALL,), initial_value=ALL)
        self.lists.on_update(lambda e: e.client is not None and self._picked_list())
        self.slots = gui.add_text("Slots", initial_value="", hint="ROLE or ROLE/SUB_ROLE, ...")
        self.set_slots = gui.add_button("Set slots")
        self.set_slots.on_click(lambda e: e.client is not None and self.typed(self.slots.value))
        self.slots_note = gui.add_markdown("")
        self.slot = gui.add_dropdown("Slot", ("",), initial_value="")
        self.slot.on_update(lambda e: e.client is not None and self._picked_slot())
        self.order = gui.add_button_group("Slot order", ("Slot up", "Slot down"))
        self.order.on_click(lambda e: e.client is not None and self._move(e.target.value))
        self.count = gui.add_text("Field players", initial_value="1", hint="for roles_by_players")
        self.by_players = gui.add_button_group("Slots by players", ("Add list", "Remove list"))
        self.by_players.on_click(
            lambda e: e.client is not None and self._by_players(e.target.value)
        )
        if notes is not None:
            notes.add(gui, "formation")
        self.refresh()

    @property
    def name(self) -> str | None:
        return self.state.selection.formation

    def _edit(self, label: str, change: Callable[[Any], Any]) -> bool:
        return self.state.edit(label, st.strictly(change, self.state.path.name), place="formation")

    def _assign(self) -> None:
        name, value = self.name, self.assign.value
        if name is not None:
            self._edit(f"{name}: assign {value}", lambda d: st.set_assign(d, name, value))

    def _hold(self, seconds: float) -> None:
        name = self.name
        if name is None:
            raise ValueError("no formation is selected")
        if not self._edit(f"{name}: hold {seconds:g}", lambda d: st.set_hold(d, name, seconds)):
            raise ValueError(take(self.state, "formation").splitlines()[0])

    def _picked_list(self) -> None:
        v = self.lists.value
        self.players = None if v == ALL else int(v.rsplit(" ", 1)[1])
        self._index, self._shown = 0, None
        self.refresh()

    def _picked_slot(self) -> None:
        v = self.slot.value
        if v and v[0].isdigit():
            self._index = int(v.split(":", 1)[0])

    def typed(self, text: str) -> bool:
        name, players = self.name, self.players
        if name is None:
            return False
        try:
            slots = st.parse_slots(text, self.state.document)
        except st.EditError as err:
            self._refused(str(err))
            return False
        if not self._edit(f"{name}: slots", lambda d: st.set_slots(d, name, players, slots)):
            self._refused(take(self.state, "formation"))
            return False
        self.slots_note.content = ""
        return True

    def _refused(self, message: str) -> None:
        self.slots.value = self._shown or ""  # before the note, as in web.typed
        self.slots_note.content = "\n\n".join(
            refusal(line, self._shown or "") for line in message.splitlines()
        )

    def _move(self, action: str) -> None:
        name, players, index = self.name, self.players, self._index
        if name is None:
            return
        delta = -1 if action == "Slot up" else 1
        if self._edit(
            f"{name}: move slot {index} {'up' if delta < 0 else 'down'}",
            lambda d: st.move_slot(d, name, players, index, delta),
        ):
            self._index = index + delta
            self.refresh()

    def _by_players(self, action: str) -> None:
        name = self.name
        if name is None:
            return
        try:
            n = int(parse_number(self.count.value, 1, 11, "Field players"))
        except ValueError as err:
            self.state.say(str(err), "formation")
            return
        if action == "Add list":
            if self._edit(f"{name}: slots for {n}", lambda d: st.add_players_slots(d, name, n)):
                self.players, self._index, self._shown = n, 0, None
                self.refresh()
        elif self._edit(f"{name}: no slots for {n}", lambda d: st.remove_players_slots(d, name, n)):
            self.players, self._shown = None, None
            self.refresh()

    def refresh(self) -> None:
        with self.state.lock:
            name = self.name
            doc = self.state.document
            try:
                f = docs.table(doc, "formation").get(name) if name else None
                counts = st.slot_counts(doc, name) if f is not None else []
                if self.players not in counts:
                    self.players = None
                seq = list(st.slot_list(doc, name, self.players)) if f is not None else []
            except st.EditError:
                f, counts, seq = None, [], []
        has = f is not None
        for h in (self.assign, self.lists, self.slots, self.set_slots, self.slot, self.order,
                  self.count, self.by_players):  # fmt: skip
            h.visible = has
        self.hold.visible = has
        if f is None:
            return
        self.assign.value = str(f.get("assign", DEFAULT_ASSIGN))
        self.hold.show(float(f.get("hold", 0.0) or 0.0))
        labels = tuple(list_label(p) for p in [None, *counts])
        if tuple(self.lists.options) != labels:
            self.lists.options = labels
        self.lists.value = list_label(self.players)
        slot_labels = tuple(slot_label(i, s) for i, s in enumerate(seq)) or ("",)
        if tuple(self.slot.options) != slot_labels:
            self.slot.options = slot_labels
        self._index = min(self._index, max(len(seq) - 1, 0))
        self.slot.value = slot_labels[self._index] if seq else ""
        text = st.show_slots(seq)
        if text != self._shown:
            self._shown = text
            self.slots.value = text
