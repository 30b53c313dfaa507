"""Upload limits, checked as the transfer starts and as each part comes, before it is kept.

viser's upload protocol announces a file (name, declared size, number of parts) and then
sends its parts; viser keeps every part until the count is complete and caps only the size
of one websocket message. So a client could declare a hundred 50 MB parts and have the
server hold them all. Here every upload, of any kind (YAML playbook or HELIOS formation),
is refused at its announcement when it declares more than ``MAX_UPLOAD_BYTES`` (the limit
the playbook loader has for a file) or more parts than that size needs, and dropped as soon
as its parts add up to more than it declared. A client may have ``MAX_TRANSFERS`` uploads in
flight at once; a websocket message may be at most ``MAX_MESSAGE_BYTES`` (``web.guard``
passes it to the server), so no frame larger than a part is even read.

The hook reaches into viser 1.1.1 (its GuiApi's transfer handlers); pyproject pins it.
"""

from __future__ import annotations

import asyncio
import math
from collections.abc import Callable
from typing import Any

from viser import _messages

from playbook.io.yamlsafe import MAX_BYTES
from web.markup import shorten

MAX_UPLOAD_BYTES = MAX_BYTES
PART_BYTES = 512 * 1024  # what viser's client sends per part
MAX_PARTS = math.ceil(MAX_UPLOAD_BYTES / PART_BYTES)
MAX_TRANSFERS = 2
# A part and its framing; the editor's other messages (camera, clicks, text) are far smaller.
MAX_MESSAGE_BYTES = PART_BYTES + 64 * 1024


def too_large(size: int) -> str:
    return f"too large ({size} bytes); an upload may have at most {MAX_UPLOAD_BYTES} (1 MiB)"


def refusal(message: Any, in_flight: int) -> str | None:
    """Why an announced upload (``FileTransferStartUpload``) is refused, or None."""
    size, parts = message.size_bytes, message.part_count
    if not (isinstance(size, int) and isinstance(parts, int)) or size < 0 or parts < 0:
        return "a malformed upload"
    if size > MAX_UPLOAD_BYTES:
        return too_large(size)
    if parts > MAX_PARTS or parts > size or (size > 0 and parts == 0):
        return f"a malformed upload ({parts} parts for {size} bytes)"
    if in_flight >= MAX_TRANSFERS:
        return f"refused: {MAX_TRANSFERS} uploads already under way"
    return None


def limit_uploads(gui: Any, say: Callable[[str], None]) -> None:
    """Puts the checks in front of ``gui``'s (a server ``viser.GuiApi``) upload handlers;
    ``say`` tells the user of a refusal (called on a worker thread, never the event loop,
    which must not wait for the editor's lock)."""
    interface = gui._websock_interface
    transfers: dict[str, dict] = gui._current_file_upload_states
    start, part = gui._handle_file_transfer_start, gui._handle_file_transfer_part
    interface.unregister_handler(_messages.FileTransferStartUpload, start)
    interface.unregister_handler(_messages.FileTransferPart, part)

    def tell(text: str) -> None:
        asyncio.get_running_loop().run_in_executor(None, say, text)

    def checked_start(client_id: int, message: Any) -> None:
        mine = sum(1 for t in transfers.values() if t["client_id"] == client_id)
        reason = refusal(message, mine)
        if reason is not None:
            tell(f"{shorten(str(message.filename))}: {reason}")
            return
        start(client_id, message)

    def checked_part(client_id: int, message: Any) -> None:
        transfer = transfers.get(message.transfer_uuid)
        if transfer is None or transfer["client_id"] != client_id:
            return  # not this client's upload
        size = len(message.content)
        if size > PART_BYTES or transfer["transferred_bytes"] + size > transfer["total_bytes"]:
            transfers.pop(message.transfer_uuid, None)
            tell(f"{shorten(transfer['filename'])}: dropped, more bytes than it declared")
            return
        part(client_id, message)

    interface.register_handler(_messages.FileTransferStartUpload, checked_start)
    interface.register_handler(_messages.FileTransferPart, checked_part)


__all__ = ["MAX_MESSAGE_BYTES", "MAX_UPLOAD_BYTES", "limit_uploads", "refusal", "too_large"]
