"""The JSON form of HELIOS formations (helios-base since 2022), read with located errors.

::

    {
      "method" : "DelaunayTriangulation",
      "role" : [ { "number" : 1, "name" : "Goalie", "type" : "G", "side" : "C", "pair" : 0 },
                 ... ],
      "data" : [ { "index" : 0, "ball" : { "x" : 0.0, "y" : 0.0 },
                   "1" : { "x" : -50.0, "y" : 0.0 }, "2" : { ... }, ... },
                 ... ]
    }

The numbers are those of the CSV form (the 2D simulator's frame, ``playbook.io.helios``). The
players of a sample are the ``role`` entries (numbered 1, 2, ... in order), or 11 when the file
lists none; each sample has the ball and every player, and ``index`` (when given) counts 0,
1, 2, ... Keys the import does not need (a role's type, side and pair, a file's version) are
ignored.

The values are read by the standard ``json`` module, which also places syntax errors; a
problem in a well-formed file is placed at its value through the located tree of
``playbook.io.yamlsafe`` (JSON is YAML's flow style), found by its path.
"""

from __future__ import annotations

import json
import math
from typing import Any

from playbook.io.errors import PlaybookError, Problem
from playbook.io.yamlsafe import Map, Node, Seq, parse

DEFAULT_PLAYERS = 11  # as the CSV form: a file that lists no roles holds 11 players


class _Bad(Exception):
    def __init__(self, path: tuple[Any, ...], message: str) -> None:
        super().__init__(message)
        self.path = path
        self.message = message


def looks_like_json(text: str) -> bool:
    return text.lstrip().startswith(("{", "["))


def parse_json(text: str, source: str) -> tuple[str, tuple[str, ...], list[tuple[Any, ...]]]:
    """(method, role names, samples) of a JSON formation: each sample (ball, players, line).
    PlaybookError (file:line:col problems) for anything else."""
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        problem = Problem(source, exc.lineno, exc.colno, "", f"invalid JSON: {exc.msg}")
        raise PlaybookError([problem]) from None
    except RecursionError:
        raise PlaybookError(
            [Problem(source, 1, 1, "", "invalid JSON: nested too deeply")]
        ) from None
    try:
        method, names, samples = _read(data)
    except _Bad as bad:
        node = _node(text, bad.path)
        line, column = (1, 1) if node is None else (node.line, node.column)
        where = "".join(f"[{p}]" if isinstance(p, int) else f".{p}" for p in bad.path)
        raise PlaybookError(
            [Problem(source, line, column, where.lstrip("."), bad.message)]
        ) from None
    rows = _node(text, ("data",))
    if isinstance(rows, Seq) and len(rows.items) == len(samples):
        samples = [(*s[:2], item.line) for s, item in zip(samples, rows.items, strict=True)]
    return method, names, samples


def _read(data: Any) -> tuple[str, tuple[str, ...], list[tuple[Any, ...]]]:
    if not isinstance(data, dict):
        raise _Bad((), 'expected a HELIOS formation object {"method", "role", "data"}')
    for key in ("method", "data"):
        if key not in data:
            raise _Bad((), f"missing key {key!r} (a HELIOS formation has method, role, data)")
    method = data["method"]
    if not isinstance(method, str) or not method:
        raise _Bad(("method",), 'expected the method\'s name, e.g. "DelaunayTriangulation"')
    names = _roles(data.get("role", []))
    players = len(names) or DEFAULT_PLAYERS
    rows = data["data"]
    if not isinstance(rows, list) or not rows:
        raise _Bad(("data",), "expected a non-empty list of samples")
    samples = [_sample(row, i, players) for i, row in enumerate(rows)]
    return method, names, samples


def _roles(roles: Any) -> tuple[str, ...]:
    if not isinstance(roles, list):
        raise _Bad(("role",), 'expected a list of roles {"number", "name", ...}')
    names: list[str] = []
    for i, role in enumerate(roles):
        if not isinstance(role, dict):
            raise _Bad(("role", i), 'expected a role {"number", "name", ...}')
        number = role.get("number")
        if number != i + 1 or isinstance(number, bool):
            raise _Bad(("role", i, "number") if "number" in role else ("role", i),
                       f"role number: expected {i + 1}, got {number!r}")  # fmt: skip
        name = role.get("name")
        if not isinstance(name, str) or not name:
            raise _Bad(("role", i, "name") if "name" in role else ("role", i),
                       "expected the role's name")  # fmt: skip
        names.append(name)
    return tuple(names)


def _sample(row: Any, i: int, players: int) -> tuple[Any, ...]:
    path: tuple[Any, ...] = ("data", i)
    if not isinstance(row, dict):
        raise _Bad(path, 'expected a sample {"index", "ball", "1", "2", ...}')
    if "index" in row and (row["index"] != i or isinstance(row["index"], bool)):
        raise _Bad((*path, "index"), f"sample index {row['index']!r} out of order, expected {i}")
    if "ball" not in row:
        raise _Bad(path, "missing key 'ball'")
    ball = _xy(row["ball"], (*path, "ball"), "ball")
    for key in row:
        if key.isdigit() and not 1 <= int(key) <= players:
            raise _Bad((*path, key), f"player {key}: the formation has players 1 to {players}")
    out = []
    for unum in range(1, players + 1):
        if str(unum) not in row:
            raise _Bad(path, f'missing player {unum} ("{unum}": {{"x": ..., "y": ...}})')
        out.append(_xy(row[str(unum)], (*path, str(unum)), f"player {unum}"))
    return ball, tuple(out), 0


def _xy(value: Any, path: tuple[Any, ...], what: str) -> tuple[float, float]:
    if not isinstance(value, dict) or "x" not in value or "y" not in value:
        raise _Bad(path, f'{what}: expected {{"x": number, "y": number}}')
    out = []
    for axis in ("x", "y"):
        v = value[axis]
        if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v):
            raise _Bad((*path, axis), f"{what} {axis}: expected a finite number, got {v!r}")
        out.append(float(v))
    return (out[0], out[1])


def _node(text: str, path: tuple[Any, ...]) -> Node | None:
    """The located node at ``path``, or the deepest one found on the way (None when the text
    is not YAML too, which well-formed JSON nearly always is)."""
    try:
        tree = parse(text.replace("\t", " "), "<json>").tree
    except PlaybookError:
        return None
    node = tree
    for step in path:
        if isinstance(node, Map) and not isinstance(step, int):
            nxt = next((v for k, v in node.entries if k.value == step), None)
        elif isinstance(node, Seq) and isinstance(step, int) and step < len(node.items):
            nxt = node.items[step]
        else:
            nxt = None
        if nxt is None:
            break
        node = nxt
    return node
