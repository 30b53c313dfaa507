"""A fast update of the playbook while a handle is being dragged.

Checking a whole document through ``playbook.io`` (write it out, parse it, build it) takes
about a tenth of a second, more than a drag may lag. During a drag only one sub-role's
position changes, and the edits that drag applies (``web.editor.document``) keep it on the field and
its box the right way round, so the playbook can be patched with just that model; the full
check runs when the drag ends. Anything unexpected in the mapping returns None and the caller
falls back to the full check. The position is read by the library's own reader
(``playbook.io.build.read_position``), so the format is read in one place.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import replace

from playbook.io.build import read_position
from playbook.model import Playbook


def patch_position(pb: Playbook, doc: Mapping, sub_role: str) -> Playbook | None:
    """``pb`` with ``sub_role``'s position read again from the document."""
    sub = pb.sub_roles.get(sub_role)
    body = (doc.get("sub_roles") or {}).get(sub_role)
    if (
        sub is None
        or not isinstance(body, Mapping)
        or not isinstance(body.get("position"), Mapping)
    ):
        return None
    model = read_position(body["position"], pb.field)
    if model is None:
        return None
    return replace(pb, sub_roles={**pb.sub_roles, sub_role: replace(sub, position=model)})
