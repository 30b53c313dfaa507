"""The ``when`` of the choices, edited in the panel.

A strategy chooses the first of its formations whose ``when`` holds (the last if none does),
and a role its sub-role the same way. The panel lists the choices of the selected strategy
or role in that order; a picked choice's condition is typed as one line of YAML, as it would
be written in the file (``{ball_side: left}``), and checked by the playbook's loader before
it is kept: an unknown key, region or state is refused under the box with the loader's
message, and the box shows the condition still in use. *Up* and *Down* reorder the choices
(the order decides which wins when several hold); *Always* removes the condition.
"""

from __future__ import annotations

import threading
from collections.abc import Callable
from typing import Any

import viser

from playbook.conditions import CONDITION_TYPES
from web.editor import structure as st
from web.editor.notes import Notes, take
from web.editor.state import EditorState
from web.typed import refusal

# A valid start for each kind of condition, to edit from (every key the loader knows).
TEMPLATES: dict[str, str] = {
    "always": "{always: true}",
    "ball_in": "{ball_in: {region: own_half, margin: 0.0}}",
    "ball_in_rect": "{ball_in_rect: {min: [-1.0, -1.0], max: [1.0, 1.0]}}",
    "ball_side": "{ball_side: left}",
    "ball_lost_for": "{ball_lost_for: 5}",
    "since_kickoff_below": "{since_kickoff_below: 10}",
    "game_state": "{game_state: [READY, SET]}",
    "field_players": "{field_players: {min: 1, max: 2}}",
    "goalie_active": "{goalie_active: true}",
    "all": "{all: [{ball_side: left}, {ball_in: own_half}]}",
    "any": "{any: [{ball_side: left}, {ball_in: own_half}]}",
    "not": "{not: {ball_in: own_half}}",
}
if set(TEMPLATES) != set(CONDITION_TYPES):
    raise ValueError("condition templates out of step with the loader's conditions")
PICK = "(start from ...)"
ALWAYS_SHOWN = "(always)"


def list_label(kind: str, name: str) -> str:
    return f"{'strategy' if kind == 'strategy' else 'role'} {name}: " + (
        "formations" if kind == "strategy" else "sub-roles"
    )


def choice_label(c: st.ChoiceView) -> str:
    return f"{c.index}: {c.name} when {c.when or ALWAYS_SHOWN}"


class ConditionsPanel:
    def __init__(self, gui: viser.GuiApi, state: EditorState, notes: Notes | None = None) -> None:
        self.state = state
        self._lock = threading.Lock()
        self._owner: tuple[str, str] | None = None  # (strategy | role, name)
        self._index = 0
        self._shown: str | None = None
        self.lists = gui.add_dropdown("Choices of", ("",), initial_value="")
        self.lists.on_update(lambda e: e.client is not None and self._picked_list())
        self.choice = gui.add_dropdown("Choice", ("",), initial_value="")
        self.choice.on_update(lambda e: e.client is not None and self._picked_choice())
        self.when = gui.add_text("When", initial_value="", hint="YAML, e.g. {ball_side: left}")
        self.template = gui.add_dropdown("Condition kind", (PICK, *TEMPLATES), initial_value=PICK)
        self.template.on_update(lambda e: e.client is not None and self._template())
        self.set_when = gui.add_button("Set when")
        self.set_when.on_click(lambda e: e.client is not None and self.typed(self.when.value))
        self.actions = gui.add_button_group("Order", ("Choice up", "Choice down", "Always"))
        self.actions.on_click(lambda e: e.client is not None and self._act(e.target.value))
        self.note = gui.add_markdown("")
        if notes is not None:
            notes.add(gui, "conditions")
        self.refresh()

    def _edit(self, label: str, change: Callable[[Any], Any]) -> bool:
        return self.state.edit(label, st.strictly(change, self.state.path.name), place="conditions")

    def _owners(self) -> list[tuple[str, str]]:
        sel = self.state.selection
        out = []
        if sel.strategy is not None:
            out.append(("strategy", sel.strategy))
        if sel.role is not None:
            out.append(("role", sel.role))
        return out

    def _picked_list(self) -> None:
        owner = next((o for o in self._owners() if list_label(*o) == self.lists.value), None)
        with self._lock:
            self._owner, self._index, self._shown = owner, 0, None
        self.refresh()

    def _picked_choice(self) -> None:
        text = self.choice.value
        with self._lock:
            if text and text[0].isdigit():
                self._index = int(text.split(":", 1)[0])
            self._shown = None
        self.refresh()

    def _template(self) -> None:
        text = TEMPLATES.get(self.template.value)
        if text is not None:
            self.when.value = text
        self.template.value = PICK

    def pick(self, kind: str, name: str, index: int) -> None:
        """Shows choice ``index`` of strategy or role ``name`` (after a sub-role is put into a
        role, its new choice)."""
        with self._lock:
            self._owner, self._index, self._shown = (kind, name), index, None
        self.refresh()

    def typed(self, text: str) -> bool:
        if self._owner is None:
            return False
        kind, name = self._owner
        index = self._index
        try:
            when = st.parse_condition(text)
        except st.EditError as err:
            self._refused(str(err))
            return False
        done = self._edit(
            f"{name}: when of choice {index}", lambda d: st.set_when(d, kind, name, index, when)
        )
        if not done:
            self._refused(take(self.state, "conditions"))
            return False
        self.note.content = ""
        return True

    def _refused(self, message: str) -> None:
        in_use = self._shown or ALWAYS_SHOWN
        # The box first: once the page shows the note, it shows the condition in use too.
        self.when.value = self._shown or ""
        self.note.content = "\n\n".join(refusal(line, in_use) for line in message.splitlines())

    def _act(self, action: str) -> None:
        if self._owner is None:
            return
        kind, name = self._owner
        index = self._index
        if action == "Always":
            self._edit(
                f"{name}: choice {index} always", lambda d: st.set_when(d, kind, name, index, None)
            )
            return
        delta = -1 if action == "Choice up" else 1
        if self._edit(
            f"{name}: move choice {index} {'up' if delta < 0 else 'down'}",
            lambda d: st.move_choice(d, kind, name, index, delta),
        ):
            with self._lock:
                self._index = index + delta
            self.refresh()

    def refresh(self) -> None:
        with self.state.lock:
            owners = self._owners()
            with self._lock:
                if self._owner not in owners:
                    self._owner = owners[-1] if owners else None
                    self._index, self._shown = 0, None
                owner = self._owner
            try:
                views = st.choice_views(self.state.document, *owner) if owner else []
            except st.EditError:
                views = []
        labels = tuple(list_label(*o) for o in owners) or ("",)
        if tuple(self.lists.options) != labels:
            self.lists.options = labels
        self.lists.value = list_label(*owner) if owner else ""
        with self._lock:
            self._index = min(self._index, max(len(views) - 1, 0))
            index = self._index
        choice_labels = tuple(choice_label(c) for c in views) or ("",)
        if tuple(self.choice.options) != choice_labels:
            self.choice.options = choice_labels
        self.choice.value = choice_labels[index] if views else ""
        when = views[index].when if views else ""
        if when != self._shown:
            # Rewritten only when the condition in use changed: typing is not wiped.
            self._shown = when
            self.when.value = when
