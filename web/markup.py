"""Text from a file, a problem or a file name, made safe to put into the panel's markdown.

viser renders raw HTML inside markdown, scripts included, and every tab sees the panel: a
playbook whose unknown key is ``<iframe srcdoc=...>`` would otherwise run script in the
editor's page as soon as its problems are listed. ``plain`` makes any text show as itself.
"""

from __future__ import annotations

import html

# The HTML characters and the backtick become entities (which also read right inside
# <code>); of markdown's punctuation, a backslash escapes what would make a link, emphasis
# or a table cell of text (an underscore inside a word, as in names, emphasises nothing).
_MARKDOWN = frozenset("\\*[]|")
_ENTITIES = {"`": "&#96;"} | {c: html.escape(c) for c in "&<>\"'"}
NAME_LIMIT = 80


def plain(text: object) -> str:
    """``text`` as markdown that shows exactly that text: no markup, no HTML, no code spans.

    >>> plain('<iframe srcdoc="x">')
    '&lt;iframe srcdoc=&quot;x&quot;&gt;'
    >>> plain("`a`*b*|c")
    '&#96;a&#96;\\\\*b\\\\*\\\\|c'
    """
    out = []
    for ch in str(text):
        if ch in _ENTITIES:
            out.append(_ENTITIES[ch])
        elif ch in _MARKDOWN:
            out.append("\\" + ch)
        else:
            out.append(ch)
    return "".join(out)


def code(text: object) -> str:
    """``text`` in a monospace span, safely (a markdown code span cannot hold an entity)."""
    return f"<code>{plain(text)}</code>"


def shorten(text: str, limit: int = NAME_LIMIT) -> str:
    """At most ``limit`` characters, the cut marked, for names shown in the panel (a file
    name may be as long as its sender likes, and every tab is sent each message).

    >>> shorten("a" * 100, 10)
    'aaaaaaaaa…'
    """
    return text if len(text) <= limit else text[: limit - 1] + "…"


__all__ = ["NAME_LIMIT", "code", "plain", "shorten"]
