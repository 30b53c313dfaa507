"""The primitives of checking a located tree (``playbook.io.yamlsafe``): read a mapping with
known keys, a list, text, a boolean, a number in bounds, a choice among names, and record
each problem at the node it is about, so every validator of the project's YAML files
(playbooks, scenarios, sweeps) reports the same mistake in the same words.

Each reader returns the value, or None after recording why; a subclass walks its own
document with them and collects every problem of the file before giving up.
"""

from __future__ import annotations

import difflib
import math
from collections.abc import Iterable, Mapping

from playbook.io.errors import Problem
from playbook.io.yamlsafe import Map, Node, Scalar, Seq


def describe(node: Node | None) -> str:
    """A node as a message names it: 'a list', 'the text 'x'', 'the number 3'."""
    if isinstance(node, Map):
        return "a mapping"
    if isinstance(node, Seq):
        return "a list"
    v = node.value if node is not None else None
    if v is None:
        return "nothing"
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int | float):
        return f"the number {v}"
    shown = v if len(v) <= 40 else v[:37] + "..."
    return f"the text {shown!r}"


def did_you_mean(word: object, options: Iterable[str]) -> str | None:
    """The option closest to a misspelt word, if one is close enough."""
    if not isinstance(word, str):
        return None
    close = difflib.get_close_matches(word, list(options), n=1)
    return close[0] if close else None


def unknown(kind: str, word: object, options: Iterable[str]) -> str:
    """'unknown role 'DEFENDR' (did you mean 'DEFENDER'?)', else the known names.

    >>> unknown("side", "lfet", ["left", "right"])
    "unknown side 'lfet' (did you mean 'left'?)"
    >>> unknown("", "up", ["left", "right"])
    "unknown 'up'; known: left, right"
    """
    options = list(options)
    msg = f"unknown {kind} {word!r}" if kind else f"unknown {word!r}"
    close = did_you_mean(word, options)
    if close is not None:
        return f"{msg} (did you mean {close!r}?)"
    if not options:
        return f"{msg}; none are defined"
    shown = ", ".join(options[:12]) + (", ..." if len(options) > 12 else "")
    return f"{msg}; known: {shown}"


def join(path: str, key: object) -> str:
    """The path of an entry: 'a.b' inside 'a', 'b' at the top."""
    return f"{path}.{key}" if path else str(key)


def span(lo: float, hi: float, lo_open: bool = False) -> str:
    """Bounds as '>= 0 and <= 1' (or '> 0', for an open lower bound without an upper one)."""
    low = f"> {lo}" if lo_open else f">= {lo}"
    return f"{low} and <= {hi}" if math.isfinite(hi) else low


class Checker:
    """One file's worth of checking: readers for the values of a located tree, and the
    problems they found, in the order found."""

    # Wording that differs between the file formats (their messages are documented and tested).
    MISSING_KEY = "missing key {!r}"
    EMPTY_LIST = "the list must not be empty"

    def __init__(self, file: str) -> None:
        self.file = file
        self.problems: list[Problem] = []

    def bad(self, node: Node | tuple[int, int] | None, path: str, message: str) -> None:
        """Record a problem at a node, at (line, column), or (None) at the top of the file."""
        if node is None:
            line, col = 1, 1
        elif isinstance(node, tuple):
            line, col = node
        else:
            line, col = node.line, node.column
        self.problems.append(Problem(self.file, line, col, path, message))

    def span(self, lo: float, hi: float, lo_open: bool) -> str:
        """How a range is worded in 'must be ..., got v'."""
        return span(lo, hi, lo_open)

    def entries(
        self, node: Node | None, path: str, keys: Mapping[str, bool],
        retired: Mapping[str, str] | None = None,
    ) -> dict[str, tuple[Scalar, Node]] | None:  # fmt: skip
        """The (key, value) nodes of a mapping whose keys are among ``keys`` (name ->
        required); unknown keys, at the key, and missing required ones, at the mapping, are
        problems. A key of ``retired`` (old name -> new name) is a problem naming the new."""
        if not isinstance(node, Map):
            self.bad(node, path, f"expected a mapping with {', '.join(keys)}, got {describe(node)}")
            return None
        out: dict[str, tuple[Scalar, Node]] = {}
        for key, value in node.entries:
            k = key.value
            if retired and isinstance(k, str) and k in retired and k not in keys:
                self.bad(key, join(path, k), f"'{k}' is retired: it is now '{retired[k]}'")
            elif not isinstance(k, str) or k not in keys:
                self.bad(key, join(path, k), unknown("key", k, keys))
            else:
                out[k] = (key, value)
        for k, required in keys.items():
            if required and k not in out:
                self.bad(node, path, self.MISSING_KEY.format(k))
        return out

    def mapping(
        self, node: Node | None, path: str, keys: Mapping[str, bool],
        retired: Mapping[str, str] | None = None,
    ) -> dict[str, Node] | None:  # fmt: skip
        """The value nodes of ``entries``."""
        m = self.entries(node, path, keys, retired)
        return None if m is None else {k: v for k, (_, v) in m.items()}

    def seq(self, node: Node, path: str, *, non_empty: bool = True) -> tuple[Node, ...] | None:
        """The items of a list; an empty one is a problem unless ``non_empty`` is False."""
        if not isinstance(node, Seq):
            self.bad(node, path, f"expected a list, got {describe(node)}")
            return None
        if non_empty and not node.items:
            self.bad(node, path, self.EMPTY_LIST)
            return None
        return node.items

    def text(self, node: Node, path: str, *, non_empty: bool = False) -> str | None:
        if not isinstance(node, Scalar) or not isinstance(node.value, str):
            self.bad(node, path, f"expected text, got {describe(node)}")
            return None
        if non_empty and not node.value.strip():
            self.bad(node, path, "must not be empty")
            return None
        return node.value

    def boolean(self, node: Node, path: str) -> bool | None:
        if not isinstance(node, Scalar) or not isinstance(node.value, bool):
            self.bad(node, path, f"expected true or false, got {describe(node)}")
            return None
        return node.value

    def number(
        self, node: Node, path: str, lo: float = -math.inf, hi: float = math.inf, *,
        lo_open: bool = False, integer: bool = False, unit: str = "",
    ) -> float | None:  # fmt: skip
        """A finite number in [lo, hi] (lo excluded if ``lo_open``): an int if ``integer``,
        else a float. Booleans are not numbers. ``unit`` is named in the messages."""
        v = node.value if isinstance(node, Scalar) else None
        kind = "a whole number" if integer else "a number"
        ok_type = isinstance(v, int) if integer else isinstance(v, int | float)
        if isinstance(v, bool) or not ok_type:
            self.bad(
                node, path, f"expected {kind}{unit and ' (' + unit + ')'}, got {describe(node)}"
            )
            return None
        assert isinstance(v, int | float)
        if not math.isfinite(v):
            self.bad(node, path, f"expected a finite number, got {v}")
            return None
        if v < lo or v > hi or (lo_open and v == lo):
            self.bad(
                node, path, f"must be {self.span(lo, hi, lo_open)}{unit and ' ' + unit}, got {v}"
            )
            return None
        return v if integer else float(v)

    def integer(
        self, node: Node, path: str, lo: int, hi: int | None = None, *, unit: str = ""
    ) -> int | None:
        """A whole number from lo to hi (no upper bound if None)."""
        v = self.number(node, path, lo, math.inf if hi is None else hi, integer=True, unit=unit)
        return None if v is None else int(v)

    def choice(self, node: Node, path: str, options: Iterable[str], kind: str = "") -> str | None:
        """One of ``options``, a ``kind`` of thing ('' when the messages need not say)."""
        options = list(options)
        if not isinstance(node, Scalar) or not isinstance(node.value, str):
            what = f"a {kind} ({', '.join(options)})" if kind else f"one of {', '.join(options)}"
            self.bad(node, path, f"expected {what}, got {describe(node)}")
            return None
        if node.value not in options:
            self.bad(node, path, unknown(kind, node.value, options))
            return None
        return node.value
