"""The order in which the panel's boxes reach the page. Messages arrive in the order they
were sent, so a box rewritten before its note is shown, and a box filled before it is made
visible, can never be overwritten by the server while someone (or a test that waited for
the note or the box) is typing into it. The browser tests relied on this and failed now and
then when the note or the box came first."""

from __future__ import annotations

import pytest
import viser
from viser import _messages

from web.commands.edit import default_playbook
from web.editor.handle_fields import HandleFields
from web.editor.state import EditorState, Selection
from web.typed import Bound, PairBox


@pytest.fixture
def server():
    s = viser.ViserServer(host="127.0.0.1", port=0, verbose=False)
    yield s
    s.stop()


def recorded(server) -> list[tuple[str, str]]:
    """From now on, every property update the server sends, as (uuid, property)."""
    sent: list[tuple[str, str]] = []
    infra = server._websock_server
    queue = infra.queue_message

    def record(message) -> None:
        if isinstance(message, _messages.GuiUpdateMessage):
            sent.extend((message.uuid, key) for key in message.updates)
        queue(message)

    infra.queue_message = record
    return sent


def test_a_refused_box_is_put_back_before_its_note_shows(server):
    box = PairBox(server.gui, "Point (m)", lambda: (Bound(-1, 1), Bound(-1, 1)), lambda p: None)
    box.show((0.5, 0.5))
    box.text._impl.value = "9, 0"  # typed in the page: the server holds it, sends nothing
    sent = recorded(server)
    assert not box.typed("9, 0")
    assert box.text.value == "0.500, 0.500" and "is outside" in box.note.content
    assert sent.index((box.text._impl.uuid, "value")) < sent.index(
        (box.note._impl.uuid, "_markdown")
    )


def test_a_handle_box_holds_its_value_before_it_is_shown(server):
    state = EditorState.open(default_playbook())
    state.select(Selection("sWin", "Normal", "DEFENDER", "LEFT_DEEP_BACK"))  # a mirror: no box
    fields = HandleFields(server.gui, state)
    assert not fields.box.visible
    sent = recorded(server)
    state.select(Selection("sWin", "Goalbox", "ATTACKER", "MIDFIELD_WAIT"))  # a point
    fields.refresh()
    assert fields.box.visible and fields.box.text.value == "-0.200, 0.000"
    text = fields.box.text._impl.uuid
    assert sent.index((text, "value")) < sent.index((text, "visible"))
