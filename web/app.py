"""The ``playbook edit`` page: a viser server with the field, the editor and the live view.

One ``EditorState`` and one scene serve every tab: viser's server-level scene and panel are
broadcast to all clients, so two tabs on one file see the same document and each other's
edits as they happen. Only the camera is per tab.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import viser

from web.editor.drag import Dragger
from web.editor.extras import EditorExtras
from web.editor.files import FilesPanel
from web.editor.model_view import ModelView
from web.editor.notes import Notes
from web.editor.preview import PreviewSettings, PreviewView
from web.editor.state import Change, EditorState, Selection
from web.editor.team_samples import TeamSamplesPanel
from web.editor.tree import TreePanel
from web.editor.watch import FileWatcher
from web.field_view import FieldView
from web.guard import Guard, guarding, new_token, tokened_url
from web.panel_tabs import PanelTabs
from web.uploads import MAX_MESSAGE_BYTES, limit_uploads

VIEWS = ("Editor", "Live simulator")
TABS = ("Edit", "Preview", "Live")


@dataclass
class _Seen:
    selection: Selection = field(default_factory=Selection)
    field_name: str = ""


class EditorApp:
    def __init__(
        self,
        path: str | Path,
        *,
        host: str = "127.0.0.1",
        port: int = 8080,
        live: bool = True,
        state: EditorState | None = None,
        backups: int | None = None,
    ) -> None:
        self.state = state or EditorState.open(path)
        if backups is not None:
            self.state.backups = backups
        self.guard = Guard(host, new_token(), max_message=MAX_MESSAGE_BYTES)
        with guarding(self.guard):
            self.server = viser.ViserServer(
                host=host, port=port, label="playbook edit", verbose=False
            )
        limit_uploads(self.server.gui, lambda text: self.state.say(text, "upload"))
        self.dragger = Dragger()
        pb = self.state.playbook
        self._seen = _Seen(field_name=pb.field.name)
        server, gui = self.server, self.server.gui
        gui.configure_theme(control_width="large", show_logo=False, show_share_button=False)
        # Docked beside the field rather than floating over it, so no robot hides under it.
        gui.main_panel.dock_right()
        gui.main_panel.set_width(430)
        gui.set_panel_label(f"playbook edit: {Path(path).name}")
        self.field = FieldView(server, pb.field)

        # Choosing the Live tab shows the match on the field; Edit and Preview the editor.
        self.tabs = tabs = PanelTabs(
            gui, TABS if live else TABS[:2], lambda tab: self.show(VIEWS[tab == TABS[2]])
        )
        with tabs.add_tab("Edit", viser.Icon.PENCIL):
            self.notes = Notes(self.state)
            self.files = FilesPanel(gui, self.state, self.notes)
            self.files.settle = self.dragger.idle
            with gui.add_folder("Tree"):
                self.tree = TreePanel(gui, self.state, self.notes)
                tree_box = gui.add_folder("Choices and slots", expand_by_default=False)
            with gui.add_folder("Sub-role"):
                # The model view needs the preview's ball, the preview sits in its own tab.
                model_box = gui.add_folder("Position", expand_by_default=True)
                sub_role_box = gui.add_folder("Heading, flags and roles", expand_by_default=False)
            team_box = gui.add_folder("Team samples", expand_by_default=False)
        with tabs.add_tab("Preview", viser.Icon.PLAYER_PLAY):
            self.preview = PreviewView(server, gui, self.dragger, lambda: self.state.playbook)
        with model_box:
            self.model_view = ModelView(
                server, gui, self.state, self.preview, self.dragger, self.notes
            )
        with team_box:
            self.team = TeamSamplesPanel(
                server, gui, self.state, self.preview, self.dragger, self.notes
            )
        self.extras = EditorExtras(self, tree_box, model_box, sub_role_box)
        self.live: Any = None
        if live:
            with tabs.add_tab("Live", viser.Icon.BALL_FOOTBALL):
                self.live = _make_live(
                    server, gui, self.state, self.field, lambda: self.show(VIEWS[1])
                )
        self.mode = "Editor"
        self.preview.listeners.append(lambda _s: self.model_view.refresh())
        self.preview.listeners.append(lambda _s: self.mode == "Editor" and self.team.refresh())
        self.preview.on_pick = lambda strategy, formation, t: self.state.select(
            Selection(strategy, formation, t.role, t.sub_role)
        )
        self.state.subscribe(self._on_change)
        self.watcher = FileWatcher(self.state.path, self.state.check_disk)
        self._on_change(Change(self.state.version, model=True, selection=True))

    @property
    def url(self) -> str:
        """The page's address with the token that opens it (``web.guard``)."""
        return tokened_url(self.server.get_host(), self.server.get_port(), self.guard.token)

    def _on_change(self, change: Change) -> None:
        pb = self.state.playbook
        if change.model and pb.field.name != self._seen.field_name:
            self._seen.field_name = pb.field.name
            self.field.draw(pb.field)
        sel = self.state.selection
        if change.selection or change.model:
            self.tree.refresh()
            seen = self._seen.selection
            self._seen.selection = sel
            self.preview.highlight = sel.sub_role
            if (sel.strategy, sel.formation) != (
                seen.strategy,
                seen.formation,
            ) and change.selection:
                # Walking the tree to a formation shows that formation in the preview.
                self.preview.update(strategy=sel.strategy, formation=sel.formation)
            elif self.mode == "Editor":
                self.preview.refresh()
            if self.mode == "Editor":
                self.model_view.refresh()
                self.team.refresh()
        self.files.refresh()
        self.notes.refresh()

    def show(self, view: str) -> None:
        """Switches the field between the editor (preview and handles) and the live match."""
        if view not in VIEWS or view == self.mode:
            return
        self.mode = view
        live_tab = self.tabs.chosen == TABS[2]
        if live_tab != (view == VIEWS[1]) and TABS[2] in self.tabs.labels:
            # Shown from elsewhere (Play, a script): the panel follows the field.
            self.tabs.choose(TABS[2] if view == VIEWS[1] else TABS[0])
        if view == "Editor":
            if self.live is not None:
                self.live.hide()
            self.preview.refresh()
            self.model_view.refresh()
            self.team.show()
        else:
            self.preview.hide()
            self.model_view.clear()
            self.team.clear()
            if self.live is not None:
                self.live.show()

    def preview_settings(self) -> PreviewSettings:
        return self.preview.settings

    def stop(self) -> None:
        if self.live is not None:
            self.live.stop()
        self.watcher.stop()
        self.dragger.stop()
        self.server.stop()


def _make_live(
    server: viser.ViserServer,
    gui: viser.GuiApi,
    state: EditorState,
    field_view: FieldView,
    on_play: Callable[[], None],
) -> Any:
    # Imported here: the simulator (pymunk) loads only when the live view is wanted.
    from web.live.view import LiveView

    return LiveView(server, gui, state, field_view, on_play=on_play)
