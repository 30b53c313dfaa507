"""Undo and redo as snapshots of the document.

A snapshot is a whole document; the editor keeps its YAML text, comments included, and reads
it again on undo. Playbooks are small (a few hundred lines), so keeping whole documents is
simpler to get right than recording inverse edits, and it undoes every kind of edit the same
way. The stacks keep what they are given as it is, so a state must not change afterwards
(text cannot).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Generic, TypeVar

T = TypeVar("T")


@dataclass(frozen=True)
class Entry(Generic[T]):
    label: str  # what the edit did, for the Undo button's hint
    state: T


class History(Generic[T]):
    """Two stacks of states. ``record(label, before)`` is called before an edit with the state
    it is about to change; ``undo(current)`` and ``redo(current)`` swap states across."""

    def __init__(self, limit: int = 200) -> None:
        self._undo: list[Entry[T]] = []
        self._redo: list[Entry[T]] = []
        self._limit = limit

    def record(self, label: str, before: T) -> None:
        self._undo.append(Entry(label, before))
        del self._undo[: -self._limit]
        self._redo.clear()

    def undo(self, current: T) -> T | None:
        if not self._undo:
            return None
        entry = self._undo.pop()
        self._redo.append(Entry(entry.label, current))
        return entry.state

    def redo(self, current: T) -> T | None:
        if not self._redo:
            return None
        entry = self._redo.pop()
        self._undo.append(Entry(entry.label, current))
        return entry.state

    @property
    def undo_label(self) -> str | None:
        return self._undo[-1].label if self._undo else None

    @property
    def redo_label(self) -> str | None:
        return self._redo[-1].label if self._redo else None

    def clear(self) -> None:
        self._undo.clear()
        self._redo.clear()
