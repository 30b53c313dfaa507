"""The motion loop: sense, decide, act, once per platform cycle, until told to stop.

``run_motion_loop(platform, decide, ...)`` is what a robot process (``playbook agent
--platform lola``) or ``playbook motion-loop`` runs: ``decide(frame)`` returns this cycle's
``(MotionRequest, HeadRequest | None)``; the platform (``LolaPlatform``: its ``MotionEngine``
turns requests into joints) carries it out. The loop ends after ``seconds`` or ``cycles``,
when ``stop`` is set, or on a ``LolaError`` (reported, not raised, so the caller can print
it and exit cleanly).
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from dataclasses import dataclass

from agent.platform.base import HeadRequest, MotionRequest, Pose2D, SensorFrame
from agent.platform.lola import LolaPlatform
from agent.platform.lola_wire import LolaError

Decide = Callable[[SensorFrame], tuple[MotionRequest, HeadRequest | None]]


@dataclass(frozen=True)
class LoopReport:
    cycles: int
    seconds: float
    late: int
    skipped: int
    max_answer_ms: float
    odometry: Pose2D
    state: str
    ik_failures: int
    error: str | None

    def summary(self) -> str:
        x, y, th = self.odometry
        text = (
            f"{self.cycles} cycles in {self.seconds:.2f} s, {self.late} late answers, "
            f"{self.skipped} stale sensor maps, slowest answer {self.max_answer_ms:.2f} ms; "
            f"state {self.state}; odometry x {x:.3f} m, y {y:.3f} m, heading {th:.3f} rad"
        )
        return text + (f"; stopped: {self.error}" if self.error else "")


def run_motion_loop(
    platform: LolaPlatform,
    decide: Decide,
    *,
    seconds: float | None = None,
    cycles: int | None = None,
    stop: threading.Event | None = None,
) -> LoopReport:
    start = time.monotonic()
    error = None
    done = 0
    try:
        while (cycles is None or done < cycles) and not (stop is not None and stop.is_set()):
            if seconds is not None and time.monotonic() - start >= seconds:
                break
            frame = platform.sense()
            request, head = decide(frame)
            platform.act(request, head)
            done += 1
    except LolaError as exc:
        error = str(exc)
    engine = platform.engine
    stats = platform.stats
    return LoopReport(
        cycles=done,
        seconds=time.monotonic() - start,
        late=stats.late,
        skipped=stats.skipped,
        max_answer_ms=stats.max_answer_s * 1000.0,
        odometry=engine.odometry,
        state=engine.state,
        ik_failures=engine.ik_failures,
        error=error,
    )


def constant(request: MotionRequest, head: HeadRequest | None = None) -> Decide:
    """A ``decide`` that asks for the same thing every cycle."""
    return lambda frame: (request, head)
