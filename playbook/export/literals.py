"""Safe literals for generated code.

Every value of a playbook reaches the exported module only through these functions, so no
string in a YAML file can become code: names must be plain ASCII identifiers, free text is
emitted with ``ascii()`` (a one-line, pure-ASCII literal), numbers are rebuilt as exact
``int`` / ``float`` before ``repr()``. Subclasses are unwrapped first because a ``str`` or
``float`` subclass may override ``__repr__``.
"""

from __future__ import annotations

import keyword
import math
from collections.abc import Iterable

from playbook.model import is_name

# The format's rule for names (docs/playbook-format.md), ASCII only so that no two names can
# meet under Python's NFKC normalisation of identifiers.


def _plain_str(value: object, what: str) -> str:
    if not isinstance(value, str):
        raise ValueError(f"{what}: expected text, got {type(value).__name__}")
    # str.__str__ returns an exact str copy even for a subclass that overrides __str__.
    return str.__str__(value)


def name(value: object, what: str) -> str:
    """``value`` checked to be a playbook name: an ASCII identifier of at most 64
    characters that is not a Python keyword. Returned as an exact ``str``."""
    plain = _plain_str(value, what)
    if not is_name(plain) or keyword.iskeyword(plain):
        shown = ascii(plain[:80])
        raise ValueError(
            f"{what}: {shown} is not a name (a letter or '_', then letters, digits or '_', "
            "at most 64 characters, ASCII, not a Python keyword)"
        )
    return plain


def name_literal(value: object, what: str) -> str:
    """A checked name as a string literal."""
    return repr(name(value, what))


def text_literal(value: object, what: str) -> str:
    """Free text (a file name, a playbook's title) as a pure-ASCII string literal."""
    return ascii(_plain_str(value, what))


def safe_comment_text(value: object, what: str, limit: int = 120) -> str:
    """Free text reduced to characters that cannot end a docstring or a line, for the
    header only; the exact text goes into a constant through ``text_literal``."""
    plain = _plain_str(value, what)
    allowed = set("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789 ._-/:+,()")
    out = "".join(ch if ch in allowed else "_" for ch in plain[:limit])
    return out + ("..." if len(plain) > limit else "")


def number(value: object, what: str) -> str:
    """An int or float as a literal of the same type and value (``int`` stays ``int`` so
    the exported arithmetic matches the library's to the bit, signed zeros included)."""
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise ValueError(f"{what}: expected a number, got {type(value).__name__}")
    if isinstance(value, int):
        return repr(int.__int__(value))
    f = float.__float__(value)
    if math.isnan(f):
        return "math.nan"
    if math.isinf(f):
        return "math.inf" if f > 0 else "-math.inf"
    return repr(f)


def boolean(value: object, what: str) -> str:
    if not isinstance(value, bool):
        raise ValueError(f"{what}: expected true or false, got {type(value).__name__}")
    return "True" if value else "False"


def pair(value: object, what: str) -> tuple[str, str]:
    """The two coordinates of an (x, y) pair as literals."""
    try:
        x, y = value  # type: ignore[misc]
    except (TypeError, ValueError):
        raise ValueError(f"{what}: expected a point [x, y]") from None
    return number(x, what), number(y, what)


def point(value: object, what: str) -> str:
    """An (x, y) pair as a tuple literal."""
    x, y = pair(value, what)
    return f"({x}, {y})"


def tuple_literal(items: Iterable[str]) -> str:
    """Already rendered literals as a tuple literal (a 1-tuple keeps its comma)."""
    parts = list(items)
    if len(parts) == 1:
        return f"({parts[0]},)"
    return "(" + ", ".join(parts) + ")"


def tuple_block(items: Iterable[str], level: int = 0) -> str:
    """A tuple literal with one item per line, for data worth reading (samples, slots);
    ``level`` is the indentation level of the line it starts on."""
    parts = list(items)
    if not parts:
        return "()"
    inner, outer = "    " * (level + 1), "    " * level
    return "(\n" + "".join(f"{inner}{p},\n" for p in parts) + outer + ")"


def tuple_packed(items: Iterable[str], width: int = 92) -> str:
    """A tuple literal of short items, as many to a line as fit (triangle indices)."""
    parts = list(items)
    if not parts:
        return "()"
    lines, line = [], ""
    for p in parts:
        if line and len(line) + len(p) + 2 > width:
            lines.append(line)
            line = ""
        line += f"{p}, "
    lines.append(line)
    return "(\n" + "".join(f"    {ln.rstrip()}\n" for ln in lines) + ")"
