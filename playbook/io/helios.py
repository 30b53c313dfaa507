"""Import HELIOS formations (librcsc / fedit2 ``.conf`` files) as ``samples`` sub-roles.

A HELIOS formation gives, for each of a set of sample ball positions, where every one of the
team's players stands. That is exactly a ``samples`` position model per player, so a formation
drawn for the 2D simulation league can seed an SPL playbook: ``parse`` reads the file,
``to_sub_roles`` scales the chosen players' samples to an SPL field.

Formats read
------------
Comment lines (``#`` or ``//`` first) and blank lines are skipped everywhere.

The CSV form (librcsc 2021 and later)::

    Method,DelaunayTriangulation
    RoleNumber,1,2,...,11          \\
    RoleName,Goalie,CenterBack,...  |  header records, each "Key,values..."; optional here,
    RoleType,G,DF,...               |  and RoleName / RoleNumber, when given, say how many
    SymmetryNumber,0,-1,2,...       |  players a sample holds (other keys are ignored)
    Marker,... / SetplayMarker,... /
    SampleData                      the line that starts the samples (``Begin SampleData``
    Size,68                         is accepted too); ``Size,N`` is optional, and when given
    idx,ballX,ballY,1X,1Y,...       exactly N rows must follow; the ``idx,...`` column header
    0,-0.03,0,-50,0,-11.69,...      is optional. Each row: an optional integer index (0, 1,
    ...                             2, ... in order), ball x, ball y, then x, y of player
                                    1..n. The samples end at the end of the file or at a line
                                    ``End`` / ``End SampleData``.

A static formation in the CSV form (``Method,Static``) has, after RoleName, one line
``Position,x1,y1,...,x11,y11`` instead of the samples: one sample, the ball on the centre spot.

The JSON form (helios-base since 2022; ``playbook.io.helios_json``): ``{"method", "role":
[...], "data": [{"index", "ball": {"x", "y"}, "1": {"x", "y"}, ...}]}``, the same numbers as
the CSV form.

The static form (``Formation Static``, a formation that ignores the ball)::

    Formation Static
    1 Goalie -50 0                  number, name, x, y: players 1..11 in order
    ...

The older block form (versions 2 and 3 of ``Formation <method> <version>``)::

    Formation DelaunayTriangulation 2
    Begin Roles
    1 Goalie 0                      version 2: number, name, paired number
    1 G Goalie 0 x x                version 3: number, type, name, paired number, markers
    ...
    End Roles
    Begin Samples 2 87              sample-format version, number of samples
    ----- 0 -----
    Ball 5 0
    1 -36.07 0.23                   player number, x, y; players 1..n in order
    ...
    End Samples
    End                             optional

n, the number of players in a sample, is the number of roles the file declares (11 in every
file fedit2 writes), or 11 when a CSV file declares none.

Frames
------
HELIOS data is for the left team of the 2D simulator: metres on a 105 x 68 m pitch, origin at
the centre, +x toward the opponent goal, and +y *downward* on the monitor, which is to the
right of a player facing +x. Our field frame has +y to the left, so y changes sign; x and y are
then scaled by ``field.length / 105`` and ``field.width / 68`` and clipped to the field's outer
lines (fedit2 lets the ball stand a little beyond them), and rounded to millimetres. Samples
whose ball positions coincide after that keep the first.
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

from playbook.field import FieldGeometry
from playbook.io.errors import PlaybookError, Problem
from playbook.io.helios_json import looks_like_json, parse_json
from playbook.model import SubRole, TeamSample, is_name
from playbook.positions import Sample, Samples, TeamSamples

Point = tuple[float, float]

# The 2D simulation league's pitch (rcssserver), metres.
PITCH_LENGTH = 105.0
PITCH_WIDTH = 68.0
# Players in a sample when the file does not say.
DEFAULT_PLAYERS = 11


class HeliosError(PlaybookError):
    """A file that is not a formation this module can read; ``problems`` (playbook.io
    Problems, printed ``file:line:col: message``) say why and where."""


@dataclass(frozen=True)
class HeliosSample:
    """One sample in the 2D simulator's frame: the ball and each player's position, player 1
    first. ``line`` is where the sample starts in the file."""

    ball: Point
    players: tuple[Point, ...]
    line: int = 0


@dataclass(frozen=True)
class HeliosFormation:
    method: str  # e.g. DelaunayTriangulation
    form: str  # "csv", "v2" or "v3"
    role_names: tuple[str, ...]  # by player number - 1; empty when the file names none
    samples: tuple[HeliosSample, ...]
    source: str = "<text>"

    @property
    def players(self) -> int:
        return len(self.samples[0].players) if self.samples else len(self.role_names)


# --------------------------------------------------------------------------------- reading


@dataclass(frozen=True)
class _Line:
    number: int  # 1-based
    text: str  # without the line end


class _Reader:
    """Significant lines of a file, one at a time, with located errors."""

    def __init__(self, text: str, source: str) -> None:
        self.source = source
        self.lines = [
            _Line(i + 1, t)
            for i, t in enumerate(text.splitlines())
            if t.strip() and not t.lstrip().startswith(("#", "//"))
        ]
        self.pos = 0
        self.last_line = len(text.splitlines()) or 1

    def peek(self) -> _Line | None:
        return self.lines[self.pos] if self.pos < len(self.lines) else None

    def next(self) -> _Line | None:
        line = self.peek()
        if line is not None:
            self.pos += 1
        return line

    def error(self, line: _Line | None, column: int, message: str) -> HeliosError:
        if line is None:
            return HeliosError([Problem(self.source, self.last_line, 1, "", message)])
        return HeliosError([Problem(self.source, line.number, column, "", message)])

    def expect(self, what: str) -> _Line:
        line = self.next()
        if line is None:
            raise self.error(None, 1, f"unexpected end of file, expected {what}")
        return line


def _fields(line: _Line, sep: str | None) -> list[tuple[str, int]]:
    """The line split at ``sep`` (None: whitespace), each piece stripped with its 1-based
    column."""
    out: list[tuple[str, int]] = []
    text = line.text
    if sep is None:
        for m in re.finditer(r"\S+", text):
            out.append((m.group(), m.start() + 1))
        return out
    start = 0
    for piece in text.split(sep):
        lead = len(piece) - len(piece.lstrip())
        out.append((piece.strip(), start + lead + 1))
        start += len(piece) + len(sep)
    return out


def _number(reader: _Reader, line: _Line, value: str, column: int, what: str) -> float:
    try:
        v = float(value)
    except ValueError:
        raise reader.error(line, column, f"{what}: expected a number, got {value!r}") from None
    if not math.isfinite(v):
        raise reader.error(line, column, f"{what}: expected a finite number, got {value!r}")
    return v


def _integer(reader: _Reader, line: _Line, value: str, column: int, what: str) -> int:
    try:
        return int(value)
    except ValueError:
        raise reader.error(line, column, f"{what}: expected an integer, got {value!r}") from None


def parse(source: str | Path, *, name: str | None = None) -> HeliosFormation:
    """Read a HELIOS formation from a path, or from the text itself when ``source`` is a
    string holding a newline. Raises HeliosError (with file:line:col problems) on anything it
    cannot read, OSError when the file cannot be opened."""
    if isinstance(source, Path) or "\n" not in source:
        path = Path(source)
        text = path.read_text(encoding="utf-8-sig", errors="replace")
        label = name or str(source)
    else:
        text = source
        label = name or "<text>"
    text = text.removeprefix("\ufeff")
    if looks_like_json(text):
        try:
            method, names, rows = parse_json(text, label)
        except PlaybookError as err:
            raise HeliosError(err.problems) from None
        samples = tuple(HeliosSample(ball, players, line) for ball, players, line in rows)
        return HeliosFormation(method, "json", names, samples, label)
    reader = _Reader(text, label)
    first = reader.peek()
    if first is None:
        raise reader.error(None, 1, "empty file: expected a HELIOS formation")
    head = first.text.strip()
    if "," in head or head in ("SampleData", "Begin SampleData"):
        return _parse_csv(reader)
    if head.split() == ["Formation", "Static"]:
        return _parse_static(reader)
    if head.split()[0] == "Formation":
        return _parse_blocks(reader)
    raise reader.error(
        first, 1,
        "expected a HELIOS formation: 'Method,<name>' (CSV form), "
        "'Formation <method> <version>', 'Formation Static' or a JSON object",
    )  # fmt: skip


def _csv_header(reader: _Reader) -> tuple[str, tuple[str, ...], int]:
    """The header records up to 'SampleData': (method, role names, number of players)."""
    method = ""
    role_names: tuple[str, ...] = ()
    declared: int | None = None  # players declared by RoleNumber / RoleName
    declared_at: _Line | None = None
    while True:
        line = reader.expect("'SampleData'")
        head = line.text.strip()
        if head in ("SampleData", "Begin SampleData"):
            break
        fields = _fields(line, ",")
        key = fields[0][0]
        if key == "Position":  # a static formation's one line of places, read by _parse_csv
            reader.pos -= 1
            break
        values = [f for f in fields[1:]]
        if key == "Method":
            if len(values) != 1 or not values[0][0]:
                raise reader.error(line, 1, "Method: expected 'Method,<name>'")
            method = values[0][0]
        elif key in ("RoleNumber", "RoleName"):
            if not values or any(not v for v, _ in values):
                raise reader.error(line, 1, f"{key}: expected one value per player")
            if declared is not None and len(values) != declared:
                raise reader.error(
                    line, 1,
                    f"{key}: {len(values)} players, but line {declared_at.number} "  # type: ignore[union-attr]
                    f"declares {declared}",
                )  # fmt: skip
            declared, declared_at = len(values), line
            if key == "RoleNumber":
                for i, (v, col) in enumerate(values):
                    if _integer(reader, line, v, col, "RoleNumber") != i + 1:
                        raise reader.error(line, col, f"RoleNumber: expected {i + 1}, got {v}")
            else:
                role_names = tuple(v for v, _ in values)
        elif not is_name(key):
            raise reader.error(line, 1, f"expected a header record 'Key,values...', got {head!r}")
        # Other keys (RoleType, SymmetryNumber, Marker, SetplayMarker, ...) are not needed.
    return method, role_names, declared or DEFAULT_PLAYERS


def _parse_csv(reader: _Reader) -> HeliosFormation:
    method, role_names, players = _csv_header(reader)
    first = reader.peek()
    if first is not None and _fields(first, ",")[0][0] == "Position":
        samples = [_csv_static(reader, players)]
        if (end := reader.peek()) is not None and end.text.strip() == "End":
            reader.next()
    else:
        samples = _csv_samples(reader, players)
    rest = reader.next()
    if rest is not None:
        raise reader.error(rest, 1, "text after the end of the samples")
    if not samples:
        raise reader.error(None, 1, "no samples: a formation needs at least one sample row")
    return HeliosFormation(method or "unknown", "csv", role_names, tuple(samples), reader.source)


def _csv_static(reader: _Reader, players: int) -> HeliosSample:
    """'Position,x1,y1,...': where each player of a static formation (Method,Static) stands,
    wherever the ball is; read as one sample with the ball on the centre spot."""
    line = reader.expect("'Position,<x1>,<y1>,...'")
    values = _fields(line, ",")[1:]
    if len(values) != 2 * players:
        raise reader.error(
            line, 1, f"Position: {len(values)} values, expected {2 * players} (x and y of "
            f"{players} players)",
        )  # fmt: skip
    nums = [
        _number(reader, line, v, col, f"player {i // 2 + 1}") for i, (v, col) in enumerate(values)
    ]
    places = tuple((nums[i], nums[i + 1]) for i in range(0, len(nums), 2))
    return HeliosSample((0.0, 0.0), places, line.number)


def _csv_samples(reader: _Reader, players: int) -> list[HeliosSample]:
    """The sample rows up to 'End' (or the end of the file), checked against 'Size'."""
    size: int | None = None
    size_at: _Line | None = None
    has_index: bool | None = None
    samples: list[HeliosSample] = []
    while True:
        line = reader.next()
        if line is None:
            break
        head = line.text.strip()
        if head in ("End", "End SampleData"):
            break
        fields = _fields(line, ",")
        key = fields[0][0]
        if key == "Size" and size is None and not samples:
            if len(fields) != 2:
                raise reader.error(line, 1, "Size: expected 'Size,<number of samples>'")
            size = _integer(reader, line, fields[1][0], fields[1][1], "Size")
            size_at = line
            if size <= 0:
                raise reader.error(line, fields[1][1], "Size: expected a positive number")
            continue
        if key == "idx" and has_index is None and not samples:
            want = 3 + 2 * players
            if len(fields) != want:
                raise reader.error(
                    line, 1,
                    f"column header: {len(fields)} columns, expected {want} "
                    f"(idx, ballX, ballY, then x and y of {players} players)",
                )  # fmt: skip
            has_index = True
            continue
        n = len(fields)
        if has_index is None:
            if n == 3 + 2 * players:
                has_index = True
            elif n == 2 + 2 * players:
                has_index = False
        want = (3 if has_index else 2) + 2 * players
        if n != want:
            raise reader.error(
                line, 1,
                f"sample row: {n} values, expected {want} "
                f"({'index, ' if has_index else ''}ball x, ball y, then x and y of "
                f"{players} players)",
            )  # fmt: skip
        values = fields
        if has_index:
            idx = _integer(reader, line, fields[0][0], fields[0][1], "sample index")
            if idx != len(samples):
                raise reader.error(
                    line, fields[0][1], f"sample index {idx} out of order, expected {len(samples)}"
                )
            values = fields[1:]
        nums = [
            _number(reader, line, v, col, "ball" if i < 2 else f"player {(i - 2) // 2 + 1}")
            for i, (v, col) in enumerate(values)
        ]
        samples.append(
            HeliosSample(
                (nums[0], nums[1]),
                tuple((nums[i], nums[i + 1]) for i in range(2, len(nums), 2)),
                line.number,
            )
        )
        if size is not None and len(samples) > size:
            raise reader.error(
                line,
                1,
                f"more sample rows than 'Size,{size}' on line {size_at.number}",  # type: ignore[union-attr]
            )
    if size is not None and len(samples) != size:
        raise reader.error(
            None, 1,
            f"'Size,{size}' on line {size_at.number} but {len(samples)} sample row(s) follow",  # type: ignore[union-attr]
        )  # fmt: skip
    return samples


def _parse_blocks(reader: _Reader) -> HeliosFormation:
    line = reader.expect("'Formation <method> <version>'")
    fields = _fields(line, None)
    if len(fields) != 3:
        raise reader.error(line, 1, "expected 'Formation <method> <version>'")
    method = fields[1][0]
    version = _integer(reader, line, fields[2][0], fields[2][1], "format version")
    if version not in (2, 3):
        raise reader.error(
            line, fields[2][1],
            f"format version {version} is not supported (versions 2 and 3, or the CSV form)",
        )  # fmt: skip

    role_names = _block_roles(reader, version)
    players = len(role_names)

    line = reader.expect("'Begin Samples <version> <count>'")
    fields = _fields(line, None)
    if [f for f, _ in fields[:2]] != ["Begin", "Samples"] or len(fields) != 4:
        raise reader.error(line, 1, "expected 'Begin Samples <version> <count>'")
    _integer(reader, line, fields[2][0], fields[2][1], "sample format version")
    count = _integer(reader, line, fields[3][0], fields[3][1], "number of samples")
    if count <= 0:
        raise reader.error(line, fields[3][1], "number of samples: expected a positive number")
    begin = line

    samples: list[HeliosSample] = []
    while True:
        line = reader.expect("'End Samples'")
        text = line.text.strip()
        if text == "End Samples":
            break
        samples.append(_block_sample(reader, line, len(samples), players))
    if len(samples) != count:
        raise reader.error(
            line,
            1,
            f"'Begin Samples' on line {begin.number} announces {count} samples, found {len(samples)}",
        )
    rest = reader.next()
    if rest is not None and rest.text.strip() == "End":
        rest = reader.next()
    if rest is not None:
        raise reader.error(rest, 1, "text after the end of the formation")
    return HeliosFormation(method, f"v{version}", tuple(role_names), tuple(samples), reader.source)


def _parse_static(reader: _Reader) -> HeliosFormation:
    """'Formation Static', then one line 'number name x y' per player, 1..11 in order: every
    player stands where it is put, wherever the ball is. Read as one sample, ball at the
    centre spot, which a samples model answers the same for every ball."""
    reader.expect("'Formation Static'")
    names: list[str] = []
    places: list[Point] = []
    while (line := reader.next()) is not None and line.text.strip() != "End":
        fields = _fields(line, None)
        unum = len(names) + 1
        if len(fields) != 4:
            raise reader.error(line, 1, f"expected '{unum} <name> <x> <y>' (player {unum})")
        got = _integer(reader, line, fields[0][0], fields[0][1], "player number")
        if got != unum:
            raise reader.error(line, fields[0][1], f"player {got} out of order, expected {unum}")
        names.append(fields[1][0])
        places.append(
            (
                _number(reader, line, fields[2][0], fields[2][1], f"player {unum} x"),
                _number(reader, line, fields[3][0], fields[3][1], f"player {unum} y"),
            )
        )
    if line is not None and (rest := reader.next()) is not None:
        raise reader.error(rest, 1, "text after the end of the formation")
    if len(names) != DEFAULT_PLAYERS:
        raise reader.error(
            None, 1, f"a static formation places {DEFAULT_PLAYERS} players, found {len(names)}"
        )
    sample = HeliosSample((0.0, 0.0), tuple(places), 2)
    return HeliosFormation("Static", "static", tuple(names), (sample,), reader.source)


def _block_roles(reader: _Reader, version: int) -> list[str]:
    """The role names between 'Begin Roles' and 'End Roles', in player order."""
    line = reader.expect("'Begin Roles'")
    if line.text.strip() != "Begin Roles":
        raise reader.error(line, 1, f"expected 'Begin Roles', got {line.text.strip()!r}")
    role_names: list[str] = []
    name_field = 1 if version == 2 else 2
    min_fields = 3 if version == 2 else 4
    while True:
        line = reader.expect("'End Roles'")
        if line.text.strip() == "End Roles":
            break
        fields = _fields(line, None)
        if len(fields) < min_fields:
            layout = "number name paired" if version == 2 else "number type name paired ..."
            raise reader.error(line, 1, f"role: expected '{layout}'")
        number = _integer(reader, line, fields[0][0], fields[0][1], "role number")
        if number != len(role_names) + 1:
            raise reader.error(
                line,
                fields[0][1],
                f"role number {number} out of order, expected {len(role_names) + 1}",
            )
        role_names.append(fields[name_field][0])
    if not role_names:
        raise reader.error(line, 1, "no roles between 'Begin Roles' and 'End Roles'")
    return role_names


def _block_sample(reader: _Reader, line: _Line, expected: int, players: int) -> HeliosSample:
    """Sample number ``expected`` from its '----- N -----' ``line``: the ball line, then one
    line per player."""
    m = re.fullmatch(r"-+\s*(\S+)\s*-+", line.text.strip())
    if m is None:
        raise reader.error(line, 1, f"expected '----- {expected} -----' or 'End Samples'")
    index = _integer(reader, line, m.group(1), line.text.index(m.group(1)) + 1, "sample index")
    if index != expected:
        raise reader.error(line, 1, f"sample index {index} out of order, expected {expected}")
    start = line
    line = reader.expect("'Ball <x> <y>'")
    fields = _fields(line, None)
    if len(fields) != 3 or fields[0][0] != "Ball":
        raise reader.error(line, 1, "expected 'Ball <x> <y>'")
    ball = (
        _number(reader, line, fields[1][0], fields[1][1], "ball x"),
        _number(reader, line, fields[2][0], fields[2][1], "ball y"),
    )
    positions: list[Point] = []
    for unum in range(1, players + 1):
        line = reader.expect(f"'{unum} <x> <y>' (player {unum} of sample {index})")
        fields = _fields(line, None)
        if len(fields) != 3:
            raise reader.error(
                line, 1, f"expected '{unum} <x> <y>' (player {unum} of sample {index})"
            )
        got = _integer(reader, line, fields[0][0], fields[0][1], "player number")
        if got != unum:
            raise reader.error(line, fields[0][1], f"player {got} out of order, expected {unum}")
        positions.append(
            (
                _number(reader, line, fields[1][0], fields[1][1], f"player {unum} x"),
                _number(reader, line, fields[2][0], fields[2][1], f"player {unum} y"),
            )
        )
    return HeliosSample(ball, tuple(positions), start.number)


# ------------------------------------------------------------------------------ converting


def to_field(point: Point, field: FieldGeometry) -> Point:
    """A 2D-simulator point (y downward) in ``field``'s frame (y to the left): y negated,
    both axes scaled from the 105 x 68 m pitch, clipped to the outer lines, rounded to mm.

    >>> from playbook.field import SPL
    >>> to_field((52.5, 0.0), SPL), to_field((0.0, 34.0), SPL), to_field((-70.0, -10.2), SPL)
    ((4.5, 0.0), (0.0, -3.0), (-4.5, 0.9))
    """
    x = point[0] * field.length / PITCH_LENGTH
    y = -point[1] * field.width / PITCH_WIDTH
    x = min(max(x, -field.half_length), field.half_length)
    y = min(max(y, -field.half_width), field.half_width)
    return (round(x, 3) + 0.0, round(y, 3) + 0.0)  # + 0.0 turns -0.0 into 0.0


def default_name(player: int) -> str:
    return f"HELIOS_P{player}"


def check_selection(
    formation: HeliosFormation, players: Sequence[int], names: Sequence[str] | None
) -> list[str]:
    """What is wrong with a choice of players and names, as messages (empty: fine)."""
    problems: list[str] = []
    if not players:
        problems.append("choose at least one player")
    for p in players:
        if not 1 <= p <= formation.players:
            problems.append(f"player {p} is not in the formation (players 1..{formation.players})")
    if dup := repeated(players):
        problems.append(f"players chosen twice: {', '.join(map(str, dup))}")
    if names is not None:
        if len(names) != len(players):
            problems.append(f"{len(names)} names for {len(players)} players")
        for n in names:
            if not is_name(n):
                problems.append(
                    f"{n!r} is not a name (a letter or '_', then letters, digits or '_', "
                    "at most 64 characters)"
                )
        if dup_n := repeated(names):
            problems.append(f"names given twice: {', '.join(dup_n)}")
    return problems


def repeated(items: Sequence) -> list:
    """The items that occur more than once, sorted."""
    return sorted({i for i in items if list(items).count(i) > 1})


def samples_for(formation: HeliosFormation, player: int, field: FieldGeometry) -> Samples:
    """Player ``player``'s positions as a ``samples`` model on ``field``. Ball positions that
    coincide after scaling keep the first sample."""
    seen: set[Point] = set()
    out: list[Sample] = []
    for s in formation.samples:
        ball = to_field(s.ball, field)
        if ball in seen:
            continue
        seen.add(ball)
        out.append(Sample(ball, to_field(s.players[player - 1], field)))
    return Samples(tuple(out))


def to_sub_roles(
    formation: HeliosFormation,
    field: FieldGeometry,
    players: Iterable[int],
    names: Sequence[str] | None = None,
) -> dict[str, SubRole]:
    """One sub-role per chosen player (1-based numbers of the file), in the order given, with
    its samples scaled to ``field``; named ``names`` or HELIOS_P<n>. ValueError for players
    the file lacks, repeated choices or bad names."""
    chosen = list(players)
    problems = check_selection(formation, chosen, names)
    if problems:
        raise ValueError("; ".join(problems))
    labels = list(names) if names is not None else [default_name(p) for p in chosen]
    return {
        label: SubRole(label, samples_for(formation, p, field))
        for label, p in zip(labels, chosen, strict=True)
    }


def to_team(
    formation: HeliosFormation,
    field: FieldGeometry,
    players: Iterable[int],
    names: Sequence[str] | None = None,
    formation_name: str = "Helios",
) -> tuple[dict[str, SubRole], tuple[TeamSample, ...]]:
    """The chosen players as whole-team samples of formation ``formation_name`` (HELIOS's own
    model: one sample, every player): the samples scaled to ``field``, ball positions that
    coincide after scaling keeping the first, and one ``team_samples`` sub-role per player,
    named as ``to_sub_roles`` names them."""
    chosen = list(players)
    problems = check_selection(formation, chosen, names)
    if not is_name(formation_name):
        problems.append(f"{formation_name!r} is not a name for a formation")
    if problems:
        raise ValueError("; ".join(problems))
    labels = list(names) if names is not None else [default_name(p) for p in chosen]
    seen: set[Point] = set()
    samples: list[TeamSample] = []
    for s in formation.samples:
        ball = to_field(s.ball, field)
        if ball not in seen:
            seen.add(ball)
            places = {
                n: to_field(s.players[p - 1], field) for n, p in zip(labels, chosen, strict=True)
            }
            samples.append(TeamSample(ball, places))
    subs = {
        n: SubRole(
            n,
            TeamSamples(
                tuple(Sample(s.ball, s.positions[n]) for s in samples), formation=formation_name
            ),
        )
        for n in labels
    }
    return subs, tuple(samples)
