"""The results file: one CSV row per finished point, appended and flushed as each point
finishes, so that a sweep killed at any moment loses at most the points still running.

On resume the rows already there are read back and their points are not run again. A kill
in the middle of a write leaves a last line without its newline (or with too few fields):
that line is dropped and cut off the file before anything is appended.

Every value is written with ``repr``-exact text (Python's float repr round-trips), so the
file of a sweep does not depend on the backend that computed it; ``wall_seconds``, the one
timing column, is last and is not a result.
"""

from __future__ import annotations

import csv
import io
import os
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import IO

from coordination.sim.sweep.adapter import METRICS, Outcome
from coordination.sim.sweep.points import Point, describe
from coordination.sim.sweep.spec import PARAMETERS, Value

RESULTS = "results.csv"
FAILURES = "failures.csv"
KEY_COLUMNS = ("point_id", "scenario", "replicate", "seed", "minutes")
COLUMNS = (*KEY_COLUMNS, *PARAMETERS, *METRICS, "wall_seconds")
FAILURE_COLUMNS = ("point_id", "scenario", "replicate", "seed", "params", "attempts", "error")
INT_COLUMNS = frozenset(("replicate", "seed"))
TEXT_COLUMNS = frozenset(("point_id", "scenario", "decider", "pacing", "fail_safe"))


class StoreError(Exception):
    """The results file cannot be resumed (written with other columns, or damaged), or the
    output folder cannot be used."""


FRESH_HINT = "start afresh with --fresh or choose another --out"


def _text(value: object) -> str:
    if value is None:
        return ""
    if isinstance(value, float):
        return repr(value)
    return str(value)


def _parse(column: str, text: str) -> Value:
    """Back from CSV text: numbers as numbers, '' as None, names as text."""
    if column in TEXT_COLUMNS:
        return text
    if text == "":
        return None
    if column in INT_COLUMNS:
        return int(text)
    try:
        return int(text) if text.lstrip("-").isdigit() else float(text)
    except ValueError:
        return text


def _check(column: str, text: str) -> str | None:
    """Why ``text`` cannot be the value of ``column`` as this module writes it, or None."""
    if column in TEXT_COLUMNS or text == "":
        return None
    try:
        int(text) if column in INT_COLUMNS else float(text)
    except ValueError:
        kind = "a whole number" if column in INT_COLUMNS else "a number"
        return f"{column}={text!r} is not {kind}"
    return None


def row_for(point: Point, outcome: Outcome) -> dict[str, str]:
    """The CSV row of a finished point, as text: the parameters as played (the point's own
    and the scenario's for the rest) and the metrics."""
    row = dict.fromkeys(COLUMNS, "")
    row.update(
        point_id=point.point_id, scenario=point.scenario, replicate=str(point.replicate),
        seed=str(point.seed), minutes=_text(point.minutes),
    )  # fmt: skip
    for k, v in (*outcome.effective, *outcome.metrics):
        row[k] = _text(v)
    row["wall_seconds"] = _text(outcome.wall_seconds)
    return row


def typed(row: Mapping[str, str]) -> dict[str, Value]:
    """A row read from the file, with numbers as numbers."""
    return {k: _parse(k, v) for k, v in row.items()}


def _line(values: Sequence[str]) -> str:
    buf = io.StringIO()
    csv.writer(buf, lineterminator="\n").writerow(values)
    return buf.getvalue()


def read_rows(path: Path, columns: Sequence[str] = COLUMNS) -> tuple[list[dict[str, str]], int]:
    """The complete rows of a results file and the byte length they take; a torn last row
    is not counted. Raises StoreError when the header is not ``columns`` or a complete row
    is damaged (not UTF-8, a value that is not a number), naming the line."""
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise StoreError(f"{path}: cannot read: {exc.strerror or exc}") from exc
    end = data.rfind(b"\n") + 1  # everything after the last newline is a torn write
    try:
        text = data[:end].decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data[: exc.start].count(b"\n") + 1
        raise StoreError(f"{path}:{line}: not UTF-8 text (damaged?); {FRESH_HINT}") from exc
    lines = text.split("\n")[:-1]  # each complete line, without its newline
    if not lines:
        return [], 0
    header = next(csv.reader([lines[0]]), [])
    if tuple(header) != tuple(columns):
        raise StoreError(
            f"{path}: written with other columns than this version writes; {FRESH_HINT}"
        )
    rows: list[dict[str, str]] = []
    good = len(lines[0].encode("utf-8")) + 1
    for number, line in enumerate(lines[1:], 2):
        fields = next(csv.reader([line]), [])
        if len(fields) != len(columns):
            break  # a torn row (a kill between two partial writes): it and what follows go
        row = dict(zip(columns, fields, strict=True))
        for column, value in row.items():
            if (why := _check(column, value)) is not None:
                raise StoreError(f"{path}:{number}: {why} (damaged?); {FRESH_HINT}")
        rows.append(row)
        good += len(line.encode("utf-8")) + 1
    return rows, good


@dataclass
class ResultsFile:
    """results.csv, open for appending. ``rows`` holds what the file had when opened plus
    everything appended since, keyed by point id (a later row for an id wins)."""

    path: Path
    rows: dict[str, dict[str, str]]
    _fh: IO[str]

    @classmethod
    def open(cls, folder: Path, *, fresh: bool = False) -> ResultsFile:
        """Raises StoreError when the folder cannot be used or the file cannot be resumed."""
        path = folder / RESULTS
        rows: list[dict[str, str]] = []
        try:
            folder.mkdir(parents=True, exist_ok=True)
            if path.exists() and not fresh:
                rows, good = read_rows(path)
                if good == 0:
                    path.write_text(_line(COLUMNS), encoding="utf-8")
                elif good < path.stat().st_size:
                    with path.open("r+b") as fh:
                        fh.truncate(good)
            else:
                path.write_text(_line(COLUMNS), encoding="utf-8")
            fh = path.open("a", encoding="utf-8", newline="")
        except OSError as exc:
            detail = exc.strerror or str(exc)
            if exc.filename is not None and Path(exc.filename) != folder:
                detail = f"{exc.filename}: {detail}"
            raise StoreError(f"{folder}: cannot use as output folder: {detail}") from exc
        return cls(path, {r["point_id"]: r for r in rows}, fh)

    def done(self) -> set[str]:
        return set(self.rows)

    def append(self, row: Mapping[str, str]) -> None:
        """Write one row and push it to the disk before returning: a row written is a point
        that is never computed again."""
        self._fh.write(_line([row[c] for c in COLUMNS]))
        self._fh.flush()
        os.fsync(self._fh.fileno())
        self.rows[row["point_id"]] = dict(row)

    def compact(self, order: Sequence[str]) -> None:
        """Rewrite the file with one row per point, points of ``order`` first in that order,
        then any others (from an earlier version of the sweep file) as they were; atomic by
        rename, so a finished sweep's file is the same whatever order points finished in."""
        self._fh.close()
        known = set(order)
        ordered = [self.rows[i] for i in order if i in self.rows]
        ordered += [r for i, r in self.rows.items() if i not in known]
        tmp = self.path.with_suffix(".csv.tmp")
        with tmp.open("w", encoding="utf-8", newline="") as fh:
            fh.write(_line(COLUMNS))
            for r in ordered:
                fh.write(_line([r[c] for c in COLUMNS]))
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, self.path)
        self._fh = self.path.open("a", encoding="utf-8", newline="")

    def close(self) -> None:
        self._fh.close()

    def __enter__(self) -> ResultsFile:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


@dataclass(frozen=True)
class Failure:
    """A point given up after its retries, with the last error."""

    point: Point
    attempts: int
    error: str


def write_failures(folder: Path, failures: Iterable[Failure]) -> Path:
    """failures.csv of this run (header only when nothing failed), replaced atomically."""
    path = folder / FAILURES
    tmp = path.with_suffix(".csv.tmp")
    with tmp.open("w", encoding="utf-8", newline="") as fh:
        fh.write(_line(FAILURE_COLUMNS))
        for f in failures:
            p = f.point
            fh.write(_line([p.point_id, p.scenario, str(p.replicate), str(p.seed),
                            describe(p.params), str(f.attempts), f.error]))  # fmt: skip
        fh.flush()
        os.fsync(fh.fileno())
    os.replace(tmp, path)
    return path
