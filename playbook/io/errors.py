"""Problems found in a playbook file, as values: each names the file, the 1-based line and
column, the path inside the document and what is wrong, so an editor or a terminal can jump
straight to it."""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

# A 1 MiB file of typos could otherwise print hundreds of thousands of lines.
MAX_PROBLEMS = 200


@dataclass(frozen=True)
class Problem:
    file: str
    line: int
    column: int
    path: str  # e.g. 'formations.Goalbox.roles[1]'; '' for the file as a whole
    message: str

    def __str__(self) -> str:
        where = f"{self.file}:{self.line}:{self.column}:"
        if self.path:
            return f"{where} {self.path}: {self.message}"
        return f"{where} {self.message}"


class PlaybookError(Exception):
    """A playbook file that cannot be used, with every problem found in it, in file order."""

    def __init__(self, problems: Iterable[Problem]) -> None:
        ordered = sorted(problems, key=lambda p: (p.line, p.column))
        if len(ordered) > MAX_PROBLEMS:
            last = ordered[MAX_PROBLEMS - 1]
            rest = len(ordered) - MAX_PROBLEMS + 1
            ordered = ordered[: MAX_PROBLEMS - 1] + [
                Problem(last.file, last.line, last.column, "", f"... and {rest} more problems")
            ]
        self.problems: tuple[Problem, ...] = tuple(ordered)
        super().__init__("\n".join(str(p) for p in self.problems))
