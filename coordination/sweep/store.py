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

from coordination.sweep.adapter import METRICS, Outcome
from coordination.sweep.points import Point, describe
from coordination.sweep.spec import PARAMETERS, Value

RESULTS = "results.csv"
FAILURES = "failures.csv"
KEY_COLUMNS = ("point_id", "scenario", "replicate", "seed", "minutes")
COLUMNS = (*KEY_COLUMNS, *PARAMETERS, *METRICS, "wall_seconds")
FAILURE_COLUMNS = ("point_id", "scenario", "replicate", "seed", "params", "attempts", "error")
INT_COLUMNS = frozenset(("replicate", "seed"))
TEXT_COLUMNS = frozenset(("point_id", "scenario", "decider"))


class StoreError(Exception):
    """The results file cannot be resumed (it was written with other columns)."""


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
    is not counted. Raises StoreError when the header is not ``columns``."""
    data = path.read_bytes()
    end = data.rfind(b"\n") + 1  # everything after the last newline is a torn write
    text = data[:end].decode("utf-8")
    lines = text.splitlines(keepends=True)
    if not lines:
        return [], 0
    header = next(csv.reader([lines[0]]))
    if tuple(header) != tuple(columns):
        raise StoreError(
            f"{path}: written with other columns than this version writes; "
            "start afresh with --fresh or choose another --out"
        )
    rows: list[dict[str, str]] = []
    good = len(lines[0].encode("utf-8"))
    for line in lines[1:]:
        fields = next(csv.reader([line]), [])
        if len(fields) != len(columns):
            break  # a torn row (a kill between two partial writes): it and what follows go
        rows.append(dict(zip(columns, fields, strict=True)))
        good += len(line.encode("utf-8"))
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
        folder.mkdir(parents=True, exist_ok=True)
        path = folder / RESULTS
        rows: list[dict[str, str]] = []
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
    os.replace(tmp, path)
    return path
