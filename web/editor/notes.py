"""Messages shown where the action was taken.

A refusal or notice belongs to the part of the panel whose button or box caused it (the
file row, the tree, the position, the upload); each part has its own note, so a message is
on screen next to what the user just touched rather than at the top of a long panel. The
state keeps one message at a time and clears it when the next action succeeds or the
selection changes, so a note never outlives what it was about.
"""

from __future__ import annotations

import viser

from web.editor.state import EditorState
from web.markup import plain

PLACES = (
    "file",
    "tree",
    "position",
    "upload",
    "team",
    "conditions",
    "sub_role",
    "formation",
)


def note_markdown(state: EditorState, place: str) -> str:
    if not state.message or state.message_place != place:
        return ""
    return "\n".join(f"> {plain(line)}" for line in state.message.splitlines())


class Notes:
    def __init__(self, state: EditorState) -> None:
        self.state = state
        self._boxes: dict[str, viser.GuiMarkdownHandle] = {}

    def add(self, gui: viser.GuiApi, place: str) -> viser.GuiMarkdownHandle:
        if place not in PLACES:
            raise ValueError(f"unknown place {place!r}")
        box = self._boxes[place] = gui.add_markdown("")
        return box

    def refresh(self) -> None:
        for place, box in self._boxes.items():
            text = note_markdown(self.state, place)
            if box.content != text:
                box.content = text

    def shown(self, place: str) -> str:
        box = self._boxes.get(place)
        return box.content if box is not None else ""


def take(state: EditorState, place: str) -> str:
    """The message just said in ``place``, taken from there: a typed box shows it under
    itself instead, so it is not said twice."""
    text = state.message
    if text and state.message_place == place:
        state.say("", place)
    return text
