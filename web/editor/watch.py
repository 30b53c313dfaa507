"""Notices at once when the file being edited changes on disk (a text editor, git, another
editor's Save), instead of at the next Save.

A thread looks at the file's modification time and size twice a second, which costs a
``stat`` call; only when they change is the content hashed (``EditorState.check_disk``), so
a touch that leaves the bytes as they were says nothing.
"""

from __future__ import annotations

import os
import threading
from collections.abc import Callable
from pathlib import Path

INTERVAL_S = 0.5


def _stamp(path: Path) -> tuple[int, int] | None:
    try:
        st = os.stat(path)
    except OSError:
        return None
    return (st.st_mtime_ns, st.st_size)


class FileWatcher:
    def __init__(
        self, path: Path, on_change: Callable[[], object], interval: float = INTERVAL_S
    ) -> None:
        self.path = path
        self._on_change = on_change
        self._interval = interval
        self._stop = threading.Event()
        self._stamp = _stamp(path)
        self._thread = threading.Thread(target=self._run, name="web-watch", daemon=True)
        self._thread.start()

    def _run(self) -> None:
        while not self._stop.wait(self._interval):
            stamp = _stamp(self.path)
            if stamp != self._stamp:
                self._stamp = stamp
                self._on_change()

    def stop(self) -> None:
        self._stop.set()
        self._thread.join(timeout=2.0)
