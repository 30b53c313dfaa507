"""The editor's panels beyond the tree and the position: snapping, a typed field for every
handle, the choices' conditions, the formation's slots, the sub-role's heading, flags and
roles. Built into folders the app made for them and wired to the handles and the preview,
so the app needs only a few lines for all of them.
"""

from __future__ import annotations

from collections.abc import MutableMapping
from dataclasses import replace
from typing import TYPE_CHECKING

import viser

from web.editor import document as docs
from web.editor import structure as st
from web.editor.conditions import ConditionsPanel
from web.editor.formation_panel import FormationPanel
from web.editor.handle_fields import HandleFields
from web.editor.handles import HandleSet
from web.editor.snapping import SnapPanel
from web.editor.state import Change, Selection
from web.editor.sub_role_panel import SubRolePanel

if TYPE_CHECKING:
    from web.app import EditorApp

Point = tuple[float, float]
TEAM_ROBOT = "robot/"  # web.editor.team_samples keys its robots' handles robot/SUB_ROLE


class EditorExtras:
    def __init__(
        self,
        app: EditorApp,
        tree_box: viser.GuiFolderHandle,
        position_box: viser.GuiFolderHandle,
        sub_role_box: viser.GuiFolderHandle,
    ) -> None:
        gui, state, notes = app.server.gui, app.state, app.notes
        self.app = app
        with tree_box:
            with gui.add_folder("Conditions (when)", expand_by_default=False):
                self.conditions = ConditionsPanel(gui, state, notes)
            with gui.add_folder("Formation slots", expand_by_default=False):
                self.formation = FormationPanel(gui, state, notes)
        with position_box:
            self.handle_fields = HandleFields(gui, state)
            with gui.add_folder("Snap", expand_by_default=False):
                self.snap = SnapPanel(gui)
        with sub_role_box:
            self.sub_role = SubRolePanel(gui, state, notes, on_put=self._put)
        handles = app.model_view.handles
        handles.on_grab = self.handle_fields.pick
        handles.snap = lambda key, xy: self.snap.apply(xy, self.partners(handles, key))
        app.preview.snap = lambda xy: self.snap.apply(xy, self.partners(handles, None))
        team = getattr(app, "team", None)  # the whole-team samples' robots snap the same way
        if team is not None:
            team_handles = team.handles
            team_handles.snap = lambda key, xy: self.snap.apply(
                xy, self.partners(team_handles, key)
            )
        state.subscribe(self._on_change)

    def partners(self, handles: HandleSet, key: str | None) -> list[Point]:
        """What handle ``key`` of ``handles`` (None: the ball) may be the mirror image of:
        the other handles and the preview robots other than the selected sub-role's."""
        out = [p for k, p in handles.where().items() if k != key]
        plan = self.app.preview.plan
        if plan is not None:
            edited = self.app.state.selection.sub_role if key is not None else None
            if key is not None and key.startswith(TEAM_ROBOT):
                edited = key[len(TEAM_ROBOT) :]  # a team-sample robot stands for its sub-role
            out += [(t.x, t.y) for t in plan.targets if t.sub_role != edited]
        return out

    def _put(self, role: str, index: int) -> None:
        """After a sub-role is put into a role: that role selected, its new choice shown
        under Conditions, to be given a condition."""
        state = self.app.state
        state.select(replace(state.selection, role=role))
        self.conditions.pick("role", role, index)

    def _on_change(self, change: Change) -> None:
        if change.selection or (change.model and not self.app.state.needs_check):
            self.refresh()
        elif change.model:
            # A drag under way moves handles only: the rest follows at its end.
            self.handle_fields.refresh()

    def refresh(self) -> None:
        self.handle_fields.refresh()
        self.conditions.refresh()
        self.formation.refresh()
        self.sub_role.refresh()


def imported_notice(doc: MutableMapping, filename: str, names: list[str]) -> str:
    """What a HELIOS import brought, and what to do with sub-roles that no role lists."""
    table = docs.table(doc, "sub_role")
    parts = []
    for n in names:
        pos = table.get(n, {}).get("position", {})
        parts.append(f"{n} ({len(pos.get('samples') or [])} samples)")
    unlisted = [n for n in names if not st.roles_of(doc, n)]
    text = f"imported from {filename}: {', '.join(parts)}"
    if unlisted:
        text += (
            f"\n{', '.join(unlisted)} in no role yet, so no plan uses them; {unlisted[0]} is "
            "selected: Sub-role, Heading, flags and roles, pick a role, Put into role"
        )
    return text


def select_imported(app_state, names: list[str]) -> None:
    """Selects the first imported sub-role under the current strategy, formation and role."""
    if names:
        sel = app_state.selection
        app_state.select(Selection(sel.strategy, sel.formation, sel.role, names[0]))
