"""The panel's tabs, as a row of buttons over one folder per tab.

viser's own tab group is switched in the browser alone: the server never learns which tab
is open, so it could not make the field follow. Here a tab is a folder and the row of
buttons shows one folder and hides the others, and the app is told which was chosen: the
Live tab takes over the field with the match, Edit and Preview give it back to the editor.
Like the field, the chosen tab is the server's: every browser tab on the editor shows it.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import contextmanager

import viser


class PanelTabs:
    def __init__(
        self,
        gui: viser.GuiApi,
        labels: tuple[str, ...],
        on_choose: Callable[[str], None] | None = None,
    ) -> None:
        self._gui = gui
        self.labels = labels
        self.on_choose = on_choose
        self.folders: dict[str, viser.GuiFolderHandle] = {}
        self.chosen = labels[0]
        self.row = gui.add_button_group("Panel", labels)
        self.row.on_click(lambda e: e.client is not None and self.choose(e.target.value))

    @contextmanager
    def add_tab(self, label: str, icon: viser.Icon | None = None) -> Iterator[None]:
        """``with tabs.add_tab("Edit"):`` adds what follows to that tab (as viser's does)."""
        if label not in self.labels:
            raise ValueError(f"no tab {label!r}; the tabs are {', '.join(self.labels)}")
        folder = self._gui.add_folder(label, visible=label == self.chosen)
        self.folders[label] = folder
        with folder:
            yield

    def choose(self, label: str) -> None:
        if label not in self.folders:
            return
        self.chosen = label
        for name, folder in self.folders.items():
            folder.visible = name == label
        if self.on_choose is not None:
            self.on_choose(label)
