"""The selected sub-role's heading, flags and the roles that list it.

*Heading* is the heading model (face the ball, a fixed angle, face the opponent goal); a
fixed angle is typed in radians, strictly. Each flag the evaluator knows is a checkbox.
*In roles* says which roles list the sub-role among their choices: one in no role (a HELIOS
import arrives so) is used by no plan until it is put into one, before the role's fallback
and with a condition that never holds, to be edited under *Conditions*.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import viser

from playbook.positions import FLAGS
from web.editor import document as docs
from web.editor import structure as st
from web.editor.notes import Notes, take
from web.editor.state import EditorState
from web.markup import plain
from web.typed import Bound, NumberBox

HEADING_LABELS = {
    "face_ball": "face the ball",
    "fixed": "a fixed angle",
    "face_opponent_goal": "face the opponent goal",
}


def membership_markdown(name: str, roles: list[str]) -> str:
    if not roles:
        return (
            f"**{plain(name)}** is in no role, so no plan uses it: pick *Its role* and press "
            "*Put into role*."
        )
    return f"**{plain(name)}** is a choice of " + ", ".join(f"**{plain(r)}**" for r in roles)


class SubRolePanel:
    def __init__(
        self,
        gui: viser.GuiApi,
        state: EditorState,
        notes: Notes | None = None,
        on_put: Callable[[str, int], None] | None = None,
    ) -> None:
        self.state = state
        self.on_put = on_put  # told (role, index of the new choice) after a put
        self.heading = gui.add_dropdown(
            "Heading", tuple(HEADING_LABELS.values()), initial_value=HEADING_LABELS["face_ball"]
        )
        self.heading.on_update(lambda e: e.client is not None and self._heading())
        self.angle = NumberBox(
            gui, "Angle (rad)", lambda: Bound(-math.pi, math.pi), self._angle,
            hint="-3.1416 .. 3.1416; 0 faces the opponent goal; press Set",
        )  # fmt: skip
        self.flags: dict[str, viser.GuiCheckboxHandle] = {}
        for flag, meaning in FLAGS.items():
            box = gui.add_checkbox(flag, initial_value=False, hint=meaning)
            box.on_update(lambda e, f=flag: e.client is not None and self._flag(f))
            self.flags[flag] = box
        self.membership = gui.add_markdown("")
        self.role = gui.add_dropdown("Its role", ("",), initial_value="")
        self.role_actions = gui.add_button_group("Sub-role in role", ("Put into role", "Take out"))
        self.role_actions.on_click(
            lambda e: e.client is not None and self._role_action(e.target.value)
        )
        if notes is not None:
            notes.add(gui, "sub_role")
        self.refresh()

    @property
    def name(self) -> str | None:
        return self.state.selection.sub_role

    def _edit(self, label: str, change: Callable[[Any], Any]) -> bool:
        return self.state.edit(label, st.strictly(change, self.state.path.name), place="sub_role")

    def _heading(self) -> None:
        name = self.name
        kind = next(k for k, v in HEADING_LABELS.items() if v == self.heading.value)
        if name is None:
            return
        _, angle = st.heading(self.state.document, name)
        self._edit(f"{name}: heading {kind}", lambda d: st.set_heading(d, name, kind, angle))

    def _angle(self, angle: float) -> None:
        name = self.name
        if name is None:
            raise ValueError("no sub-role is selected")
        if not self._edit(f"{name}: angle", lambda d: st.set_heading(d, name, "fixed", angle)):
            raise ValueError(take(self.state, "sub_role").splitlines()[0])

    def _flag(self, flag: str) -> None:
        name, on = self.name, bool(self.flags[flag].value)
        if name is not None:
            self._edit(
                f"{name}: {flag} {'on' if on else 'off'}", lambda d: st.set_flag(d, name, flag, on)
            )

    def _role_action(self, action: str) -> None:
        name, role = self.name, self.role.value
        if name is None or not role:
            self.state.say("select a sub-role and a role first", "sub_role")
            return
        if action == "Take out":
            self._edit(f"take {name} out of {role}", lambda d: st.take_out_of_role(d, role, name))
            return
        where: list[int] = []
        if self._edit(
            f"put {name} into {role}", lambda d: where.append(st.put_into_role(d, role, name))
        ):
            if self.on_put is not None and where:
                self.on_put(role, where[0])
            self.state.say(
                f"{name} is now a choice of {role}, before its fallback, with a condition that "
                "never holds: set its when under Conditions",
                "sub_role",
            )

    def refresh(self) -> None:
        with self.state.lock:
            name = self.name
            doc = self.state.document
            try:
                kind, angle = st.heading(doc, name) if name else ("face_ball", 0.0)
                flags = st.flags(doc, name) if name else []
                roles = st.roles_of(doc, name) if name else []
            except st.EditError:
                name = None
            all_roles = tuple(str(r) for r in docs.names(doc, "role"))
        has = name is not None
        for h in (
            self.heading,
            self.role,
            self.role_actions,
            self.membership,
            *self.flags.values(),
        ):
            h.visible = has
        if not has:
            self.angle.visible = False
            return
        self.heading.value = HEADING_LABELS.get(kind, HEADING_LABELS["face_ball"])
        self.angle.show(angle)
        self.angle.visible = kind == "fixed"  # after its value, as in handle_fields
        for flag, box in self.flags.items():
            box.value = flag in flags
        self.membership.content = membership_markdown(name, roles)
        options = all_roles or ("",)
        if tuple(self.role.options) != options:
            self.role.options = options
        sel_role = self.state.selection.role
        if self.role.value not in options:
            self.role.value = sel_role if sel_role in options else options[0]
