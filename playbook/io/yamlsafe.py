"""YAML text to a located tree of plain values, safe against hostile input.

A playbook is plain data, so anything beyond mappings, lists and scalars is refused before
a single Python object is built: explicit tags (``!!python/...``, ``!custom``), anchors and
aliases (a playbook needs none, and they are what alias bombs are made of), merge keys,
complex keys and duplicate keys. Size, nesting depth and the number of values are capped,
so time and memory stay bounded whatever the file holds:

- the size is checked before anything is decoded (``MAX_BYTES``);
- UTF-8 is decoded strictly, and the first bad byte is reported at its line and column;
- one cheap pass over the text refuses lines of deeply nested brackets, which would make
  the YAML scanner slow (it looks ahead up to 1024 characters for every open bracket);
- the composer is replaced by one that checks every node before composing it, so depth and
  node count are enforced while parsing, in one pass.

Marks are 1-based lines and columns of characters, as editors count them.

The round-trip document (comments and key order kept) is built from the same checked
nodes by ``round_trip_document``, only when asked for.
"""

from __future__ import annotations

import codecs
import os
import re
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from ruamel.yaml import YAML
from ruamel.yaml.composer import Composer
from ruamel.yaml.error import MarkedYAMLError, YAMLError
from ruamel.yaml.events import AliasEvent, StreamEndEvent
from ruamel.yaml.nodes import MappingNode, ScalarNode, SequenceNode
from ruamel.yaml.reader import ReaderError

from playbook.io.errors import PlaybookError, Problem

MAX_BYTES = 1 << 20  # a large hand-written playbook is some tens of KiB
MAX_DEPTH = 32  # the deepest construct of the format (nested conditions) needs under 16
MAX_NODES = 100_000

# The line breaks ruamel counts, so our marks agree with its marks.
_BREAK = re.compile(r"\r\n|[\n\r\x85\u2028\u2029]")

_STR = "tag:yaml.org,2002:str"
_NULL = "tag:yaml.org,2002:null"
_BOOL = "tag:yaml.org,2002:bool"
_INT = "tag:yaml.org,2002:int"
_FLOAT = "tag:yaml.org,2002:float"
_MERGE = "tag:yaml.org,2002:merge"

ScalarValue = str | int | float | bool | None


@dataclass(frozen=True)
class Scalar:
    value: ScalarValue
    line: int
    column: int


@dataclass(frozen=True)
class Seq:
    items: tuple[Node, ...]
    line: int
    column: int


@dataclass(frozen=True)
class Map:
    """Entries in file order; keys are scalars and never repeat."""

    entries: tuple[tuple[Scalar, Node], ...]
    line: int
    column: int


Node = Scalar | Seq | Map


@dataclass(frozen=True)
class Parsed:
    """A checked file: the located tree (None for an empty document), the problems that did
    not stop parsing (duplicate or complex keys, dropped from the tree), and what is needed
    to build the round-trip document."""

    file: str
    tree: Node | None
    problems: tuple[Problem, ...]
    raw: Any  # the ruamel node tree
    yaml: YAML


def round_trip_yaml() -> YAML:
    """The ruamel instance for reading and writing playbooks: round-trip mode, in the
    layout of docs/playbook-format.md, and wide enough never to re-wrap a hand-made line."""
    yaml = YAML(typ="rt", pure=True)
    yaml.Composer = _CheckingComposer
    yaml.preserve_quotes = True
    yaml.width = 4096
    yaml.brace_single_entry_mapping_in_flow_sequence = True  # [{a: 1}], not [a: 1]
    yaml.indent(mapping=2, sequence=4, offset=2)
    return yaml


def line_col(text: str, index: int) -> tuple[int, int]:
    """1-based line and column of the character at ``index``."""
    line, start = 1, 0
    for m in _BREAK.finditer(text, 0, index):
        line, start = line + 1, m.end()
    return line, index - start + 1


def read_limited(path: str) -> bytes:
    """A file's bytes, refusing one larger than MAX_BYTES without reading it all (a FIFO or
    a device is read no further than that). OSError when it cannot be read."""
    with open(path, "rb") as f:
        size = os.fstat(f.fileno()).st_size
        if size > MAX_BYTES:
            raise _too_large(path, f"{size} bytes")
        data = f.read(MAX_BYTES + 1)
    if len(data) > MAX_BYTES:
        raise _too_large(path, f"more than {MAX_BYTES} bytes")
    return data


def decode(data: bytes | str, file: str) -> str:
    """The text of a file, refusing oversized and non-UTF-8 input. A UTF-8 byte order mark
    is dropped."""
    if len(data) > MAX_BYTES:
        unit = "characters" if isinstance(data, str) else "bytes"
        raise _too_large(file, f"{len(data)} {unit}")
    if isinstance(data, str):
        return data.removeprefix("\ufeff")
    data = data.removeprefix(codecs.BOM_UTF8)
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        prefix = data[: exc.start].decode("utf-8")
        line, col = line_col(prefix, len(prefix))
        raise _fatal(
            file, line, col,
            f"not UTF-8: byte 0x{data[exc.start]:02x} cannot be decoded; save the file as UTF-8",
        ) from None  # fmt: skip


def parse(data: bytes | str, file: str) -> Parsed:
    """Check and compose one playbook file. Raises PlaybookError for anything that stops
    parsing; duplicate and complex keys are returned as ``Parsed.problems``."""
    text = decode(data, file)
    deep = _deep_flow_line(text)
    if deep is not None:
        raise _fatal(file, *deep, f"nested deeper than {MAX_DEPTH} levels")
    yaml = round_trip_yaml()
    fatal: list[Problem] = []
    raw = None
    try:
        raw = yaml.compose(text)
    except _Stop as stop:
        fatal.append(Problem(file, stop.line, stop.column, "", stop.message))
    except ReaderError as exc:
        line, col = line_col(text, exc.position)
        char = exc.character if isinstance(exc.character, int) else 0
        fatal.append(Problem(file, line, col, "", f"character U+{char:04X} is not allowed in YAML"))
    except MarkedYAMLError as exc:
        fatal.append(_syntax_problem(file, exc))
    except YAMLError as exc:  # unmarked errors are not expected from text input
        fatal.append(Problem(file, 1, 1, "", f"invalid YAML: {exc}"))
    composer = yaml.composer
    fatal[:0] = [Problem(file, ln, col, "", msg) for ln, col, msg in composer.refused]
    if fatal:
        raise PlaybookError(fatal)
    problems: list[Problem] = []
    tree = None if raw is None else _locate(raw, yaml, file, problems)
    return Parsed(file, tree, tuple(problems), raw, yaml)


def round_trip_document(parsed: Parsed) -> Any:
    """The ruamel round-trip document (CommentedMap) of a checked file."""
    if parsed.problems:
        raise PlaybookError(parsed.problems)
    if parsed.raw is None:
        return None
    return parsed.yaml.constructor.construct_document(parsed.raw)


def located(value: Any, line: int = 1, column: int = 1) -> Node:
    """Plain (or round-trip) data as a located tree, every node at ``line``:``column``: so
    that data not read from a file (an editor's document) is checked by the same readers."""
    if isinstance(value, Mapping):
        return Map(
            tuple((Scalar(k, line, column), located(v, line, column)) for k, v in value.items()),
            line, column,
        )  # fmt: skip
    if isinstance(value, list | tuple):
        return Seq(tuple(located(v, line, column) for v in value), line, column)
    return Scalar(value, line, column)


def plain(node: Node | None) -> Any:
    """The tree as plain dicts, lists and scalars."""
    if isinstance(node, Map):
        return {k.value: plain(v) for k, v in node.entries}
    if isinstance(node, Seq):
        return [plain(i) for i in node.items]
    return None if node is None else node.value


def _too_large(file: str, size: str) -> PlaybookError:
    return _fatal(
        file, 1, 1, f"file too large: {size}; a playbook may have at most {MAX_BYTES} bytes (1 MiB)"
    )


def _fatal(file: str, line: int, column: int, message: str) -> PlaybookError:
    return PlaybookError([Problem(file, line, column, "", message)])


def _syntax_problem(file: str, exc: MarkedYAMLError) -> Problem:
    mark = exc.problem_mark or exc.context_mark
    line, col = (mark.line + 1, mark.column + 1) if mark is not None else (1, 1)
    message = f"invalid YAML: {exc.problem or exc.context}"
    if exc.context and exc.problem:
        cm = exc.context_mark
        where = f" at {cm.line + 1}:{cm.column + 1}" if cm is not None else ""
        message += f" ({exc.context}{where})"
    return Problem(file, line, col, "", message)


_QUOTE_AFTER = " \t[{,:-?"


def _deep_flow_line(text: str) -> tuple[int, int] | None:
    """Where a line opens more than MAX_DEPTH brackets without closing them, if anywhere.
    Brackets inside quotes and comments do not count. Only lines with that many brackets at
    all are looked at character by character."""
    for lineno, line in enumerate(_BREAK.split(text), 1):
        if line.count("[") + line.count("{") <= MAX_DEPTH:
            continue
        depth, quote, prev, i = 0, "", " ", 0
        while i < len(line):
            ch = line[i]
            if quote:
                if quote == '"' and ch == "\\":
                    i += 1
                elif ch == quote:
                    if quote == "'" and line[i + 1 : i + 2] == "'":
                        i += 1  # '' is an escaped quote
                    else:
                        quote = ""
            elif ch == "#" and prev in " \t":
                break
            elif ch in "\"'" and prev in _QUOTE_AFTER:
                quote = ch
            elif ch in "[{":
                depth += 1
                if depth > MAX_DEPTH:
                    return lineno, i + 1
            elif ch in "]}":
                depth = max(0, depth - 1)
            prev = ch
            i += 1
    return None


class _Stop(Exception):
    def __init__(self, mark: Any, message: str) -> None:
        super().__init__(message)
        self.line, self.column, self.message = mark.line + 1, mark.column + 1, message


class _CheckingComposer(Composer):
    """Refuses, at its place, every node a playbook cannot hold, before it is composed."""

    def __init__(self, loader: Any = None) -> None:
        super().__init__(loader)
        self.warn_double_anchors = False  # every anchor is refused already, warnings are noise
        self.refused: list[tuple[int, int, str]] = []
        self.count = 0

    def _refuse(self, mark: Any, message: str) -> None:
        self.refused.append((mark.line + 1, mark.column + 1, message))

    def get_single_node(self) -> Any:
        self.parser.get_event()  # stream start
        document = None
        if not self.parser.check_event(StreamEndEvent):
            document = self.compose_document()
        if not self.parser.check_event(StreamEndEvent):
            raise _Stop(
                self.parser.peek_event().start_mark,
                "a playbook file holds one YAML document; another one starts here",
            )
        self.parser.get_event()
        return document

    def compose_node(self, parent: Any, index: Any) -> Any:
        event = self.parser.peek_event()
        self.count += 1
        if self.count > MAX_NODES:
            raise _Stop(event.start_mark, f"more than {MAX_NODES} values in one file")
        if isinstance(event, AliasEvent):
            self.parser.get_event()
            self._refuse(
                event.start_mark,
                f"alias *{event.anchor} is not allowed: playbooks use no anchors or aliases",
            )
            # Stands in for the alias so parsing can go on and report the rest.
            return ScalarNode(_NULL, "", event.start_mark, event.end_mark)
        if event.anchor is not None:
            self._refuse(
                event.start_mark,
                f"anchor &{event.anchor} is not allowed: playbooks use no anchors or aliases",
            )
        tag = getattr(event, "ctag", None)
        if tag is not None:
            written = f"{tag.handle or ''}{tag.suffix or ''}" or str(tag)
            self._refuse(
                event.start_mark, f"tag {written} is not allowed: a playbook is plain data"
            )
        if self.depth >= MAX_DEPTH:
            raise _Stop(event.start_mark, f"nested deeper than {MAX_DEPTH} levels")
        return super().compose_node(parent, index)


_KIND = {MappingNode: "a mapping", SequenceNode: "a list"}


def _locate(node: Any, yaml: YAML, file: str, problems: list[Problem]) -> Node:
    line, col = node.start_mark.line + 1, node.start_mark.column + 1
    if isinstance(node, ScalarNode):
        return Scalar(_scalar_value(node, yaml, file, problems), line, col)
    if isinstance(node, SequenceNode):
        return Seq(tuple(_locate(i, yaml, file, problems) for i in node.value), line, col)
    entries: list[tuple[Scalar, Node]] = []
    first: dict[tuple[type, ScalarValue], Scalar] = {}
    for key_node, value_node in node.value:
        kl, kc = key_node.start_mark.line + 1, key_node.start_mark.column + 1
        if not isinstance(key_node, ScalarNode):
            problems.append(
                Problem(
                    file,
                    kl,
                    kc,
                    "",
                    f"a key must be a name or a number, not {_KIND[type(key_node)]}",
                )
            )
            continue
        if key_node.tag == _MERGE:
            problems.append(Problem(file, kl, kc, "", "merge keys (<<) are not allowed"))
            continue
        key = _locate(key_node, yaml, file, problems)
        assert isinstance(key, Scalar)
        ident = (type(key.value), key.value)
        if ident in first:
            was = first[ident]
            problems.append(
                Problem(
                    file,
                    kl,
                    kc,
                    "",
                    f"duplicate key {key.value!r} (first at {was.line}:{was.column})",
                )  # fmt: skip
            )
            continue
        first[ident] = key
        value = _locate(value_node, yaml, file, problems)
        if _is_empty(value_node):
            # An empty value has no text of its own; ruamel marks it where the next token
            # starts, often the next line. The key is where the user looks.
            value = Scalar(None, key.line, key.column)
        entries.append((key, value))
    return Map(tuple(entries), line, col)


def _is_empty(node: Any) -> bool:
    return (
        isinstance(node, ScalarNode) and node.tag == _NULL and node.value == "" and not node.style
    )


def _scalar_value(node: ScalarNode, yaml: YAML, file: str, problems: list[Problem]) -> ScalarValue:
    tag = node.tag
    if tag == _STR:
        # Through the constructor: in round-trip mode the scanner leaves fold marks (\a) in
        # folded block scalars, which only the constructor takes out.
        return str(yaml.constructor.construct_object(node))
    if tag == _NULL:
        return None
    if tag in (_BOOL, _INT, _FLOAT):
        try:
            value = yaml.constructor.construct_object(node)
        except ValueError:  # e.g. an integer of more digits than Python converts
            line, col = node.start_mark.line + 1, node.start_mark.column + 1
            problems.append(
                Problem(file, line, col, "", f"number {node.value[:20]}... is too long")
            )
            return None
        if tag == _BOOL:
            return bool(value)
        return int(value) if tag == _INT else float(value)
    # Anything else the resolver recognises (a date, say) is text to a playbook.
    return str(node.value)
