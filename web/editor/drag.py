"""Dragging scene nodes across the field plane.

viser reports a node drag as the pointer projected onto a camera-aligned plane through the
grab point; with the camera held top-down that plane is level, so its x, y are field
coordinates. The offset between the grab point and the node's centre is kept for the whole
drag, so the node does not jump under the pointer.

The edits a drag causes rebuild the playbook, which takes milliseconds, and viser calls drag
callbacks on its event loop, which must not stall. So callbacks only note the newest position
and one worker thread applies them in order; a burst of updates that arrives while an edit is
still running collapses to the latest, so a slow edit never builds a queue behind the pointer.
"""

from __future__ import annotations

import threading
import time
import traceback
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass

import viser

Point = tuple[float, float]
MoveHandler = Callable[[str, Point], None]  # (phase: start | update | end, field x, y)


@dataclass(frozen=True)
class _Move:
    key: str
    phase: str
    xy: Point
    handler: MoveHandler
    received: float  # time.perf_counter() when viser delivered it


class Dragger:
    def __init__(self) -> None:
        self._queue: deque[_Move] = deque()
        self._cond = threading.Condition()
        self._stopped = False
        self.last_applied: dict[str, float] = {}  # key -> perf_counter() after its handler ran
        self.last_latency: float | None = None  # received -> applied, seconds, newest drag step
        # Drags whose start / end has been applied: a test tells by them that its press took
        # hold of a node and when its release is in the model.
        self.started = 0
        self.ended = 0
        self._thread = threading.Thread(target=self._run, name="web-drag", daemon=True)
        self._thread.start()

    def attach(self, handle: viser.SceneNodeHandle, key: str, on_move: MoveHandler) -> None:
        """Makes ``handle`` (a mesh, sphere, box ...) draggable with the left button."""
        grab: list[float] = [0.0, 0.0]

        @handle.on_drag("left")  # type: ignore[attr-defined]
        async def _(event: viser.SceneNodeDragEvent) -> None:
            # async, with no await inside: viser then runs the phases in order.
            if event.phase == "start":
                px, py = float(handle.position[0]), float(handle.position[1])
                grab[0] = event.start_position[0] - px
                grab[1] = event.start_position[1] - py
            x = event.end_position[0] - grab[0]
            y = event.end_position[1] - grab[1]
            self.post(key, event.phase, (x, y), on_move)

    def post(self, key: str, phase: str, xy: Point, on_move: MoveHandler) -> None:
        move = _Move(key, phase, xy, on_move, time.perf_counter())
        with self._cond:
            last = self._queue[-1] if self._queue else None
            if last is not None and last.key == key and last.phase == phase == "update":
                self._queue[-1] = move
            else:
                self._queue.append(move)
            self._cond.notify()

    def idle(self, timeout: float = 2.0) -> bool:
        """Waits until every posted move has been applied (tests, the benchmark)."""
        deadline = time.monotonic() + timeout
        with self._cond:
            while self._queue or self._busy:
                left = deadline - time.monotonic()
                if left <= 0:
                    return False
                self._cond.wait(left)
        return True

    _busy = False

    def _run(self) -> None:
        while True:
            with self._cond:
                while not self._queue and not self._stopped:
                    self._cond.wait()
                if self._stopped:
                    return
                move = self._queue.popleft()
                self._busy = True
            try:
                move.handler(move.phase, move.xy)
            except Exception:
                traceback.print_exc()
            finally:
                done = time.perf_counter()
                with self._cond:
                    self._busy = False
                    self.started += move.phase == "start"
                    self.ended += move.phase == "end"
                    self.last_applied[move.key] = done
                    self.last_latency = done - move.received
                    self._cond.notify_all()

    def stop(self) -> None:
        with self._cond:
            self._stopped = True
            self._cond.notify_all()
        self._thread.join(timeout=2.0)
