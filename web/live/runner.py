"""A match played in real time (or faster) for the live view, without any drawing.

``LiveRunner`` owns one ``coordination.sim.match.Match`` and a thread that steps it at wall
clock pace times ``speed``, and calls ``on_frame`` at most ``display_hz`` times a second with
what to draw. Between two decision frames poses are interpolated, so at 1x speed the view
still moves smoothly and sends more updates than the simulator's 30 decisions a second. The
network knobs are applied between steps, under the same lock, so a step never sees half a
change.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field

from coordination.sim.match import Match
from coordination.sim.replay import Snapshot
from coordination.sim.scenario import Scenario
from playbook.runtime import wrap_angle

DISPLAY_HZ = 40.0
MAX_STEPS_PER_TICK = 40  # past this the simulator cannot keep up and falls behind the clock
MESSAGE_SHOW_S = 0.3  # how long (wall time) a delivered message stays drawn


@dataclass(frozen=True)
class Frame:
    """What the view draws: the newest snapshot, poses blended toward it from the one before
    (``alpha`` of the way), and the messages delivered in the last ``MESSAGE_SHOW_S``."""

    snapshot: Snapshot
    poses: tuple[tuple[float, float, float], ...]
    ball: tuple[float, float]
    messages: tuple[tuple[int, int, int], ...]  # (team, sender, receiver)
    playing: bool
    speed: float
    # Agents on their own vision: each one's last belief by robot index (world frame).
    beliefs: dict = field(default_factory=dict)


def _lerp_angle(a: float, b: float, t: float) -> float:
    return a + wrap_angle(b - a) * t


def blend(
    prev: Snapshot | None, cur: Snapshot, alpha: float
) -> tuple[tuple[tuple[float, float, float], ...], tuple[float, float]]:
    """Poses and ball ``alpha`` of the way from ``prev`` to ``cur`` (robots matched by
    position in the tuple, which a match keeps fixed)."""
    if prev is None or len(prev.robots) != len(cur.robots) or alpha >= 1.0:
        return tuple(r.pose for r in cur.robots), cur.ball
    a = max(0.0, alpha)
    poses = tuple(
        (p.pose[0] + (c.pose[0] - p.pose[0]) * a, p.pose[1] + (c.pose[1] - p.pose[1]) * a,
         _lerp_angle(p.pose[2], c.pose[2], a))
        for p, c in zip(prev.robots, cur.robots, strict=True)
    )  # fmt: skip
    ball = (
        prev.ball[0] + (cur.ball[0] - prev.ball[0]) * a,
        prev.ball[1] + (cur.ball[1] - prev.ball[1]) * a,
    )
    return poses, ball


class LiveRunner:
    def __init__(
        self,
        scenario: Scenario,
        on_frame: Callable[[Frame], None],
        *,
        seed: int | None = None,
        display_hz: float = DISPLAY_HZ,
        clock: Callable[[], float] = time.perf_counter,
        threaded: bool = True,
    ) -> None:
        """``clock`` gives seconds (wall time by default). With ``threaded=False`` no thread
        paces the match: the caller calls ``tick`` itself (a test with a fake clock)."""
        self.on_frame = on_frame
        self._clock = clock
        self.display_hz = display_hz
        self._lock = threading.RLock()
        self._stop = threading.Event()
        self._wake = threading.Event()
        self.playing = False
        self.speed = 1.0
        self.frames_drawn = 0
        self.agents = False  # the home robots as agent processes
        self.perception = "model"  # theirs: the world's perception model, or "vision"
        self.match = None
        self._messages: list[tuple[float, tuple[int, int, int]]] = []
        self.load(scenario, seed)
        self._thread: threading.Thread | None = None
        if threaded:
            self._thread = threading.Thread(target=self._run, name="web-live", daemon=True)
            self._thread.start()

    # --- control -----------------------------------------------------------------------------

    def load(self, scenario: Scenario, seed: int | None = None) -> None:
        with self._lock:
            self.scenario = scenario
            self._close_match()
            if self.agents:
                from coordination.sim.process_match import ProcessMatch, ProcessMatchConfig

                self.match = ProcessMatch(scenario, ProcessMatchConfig(perception=self.perception))
            else:
                self.match = Match(scenario)
            self._prev: Snapshot | None = None
            self._cur = self.match.reset(seed)
            self._owed = 0.0
            self._messages = []
            self.loss = scenario.home.network.loss
            self.breakdown = False
            self.deaf: set[int] = set()
            self.mute: set[int] = set()
        self.redraw()

    def reset(self, seed: int | None = None) -> None:
        self.load(self.scenario, seed)

    def set_agents(self, on: bool) -> None:
        """Play the home robots as agent processes (or in process again), from the start."""
        self.agents = bool(on)
        self.load(self.scenario)

    def set_perception(self, perception: str) -> None:
        """The agents' perception ("model" or "vision": their own cameras, vision and Monte
        Carlo localization, with their beliefs drawn), from the start."""
        self.perception = perception
        self.load(self.scenario)

    def _close_match(self) -> None:
        close = getattr(self.match, "close", None)
        if close is not None:
            close()

    def play(self) -> None:
        with self._lock:
            self.playing = True
            self._last = self._clock()
        self._wake.set()

    def pause(self) -> None:
        with self._lock:
            self.playing = False
        self.redraw()

    def step(self, frames: int = 1) -> None:
        """``frames`` decision frames, paused."""
        with self._lock:
            self.playing = False
            self._advance(frames)
            self._owed = 0.0
        self.redraw()

    def set_speed(self, speed: float) -> None:
        with self._lock:
            self.speed = max(0.05, float(speed))

    def set_loss(self, p: float) -> None:
        with self._lock:
            self.loss = min(max(float(p), 0.0), 1.0)
            self.match.set_loss(self.loss)

    def set_breakdown(self, on: bool) -> None:
        with self._lock:
            self.breakdown = bool(on)
            self.match.set_breakdown(self.breakdown)

    def set_deaf(self, player: int, on: bool) -> None:
        with self._lock:
            (self.deaf.add if on else self.deaf.discard)(player)
            self.match.set_deaf(player, on)

    def set_mute(self, player: int, on: bool) -> None:
        with self._lock:
            (self.mute.add if on else self.mute.discard)(player)
            self.match.set_mute(player, on)

    def report(self) -> dict:
        with self._lock:
            return self.match.report()

    def stop(self) -> None:
        self._stop.set()
        self._wake.set()
        if self._thread is not None:
            self._thread.join(timeout=2.0)
        with self._lock:
            self._close_match()

    # --- the loop ----------------------------------------------------------------------------

    def _advance(self, n: int) -> None:
        for _ in range(n):
            if self.match.done:
                self.playing = False
                break
            self.match.step()
            self._prev, self._cur = self._cur, self.match.snapshot()
            now = self._clock()
            for d in self._cur.delivered:
                self._messages.append((now, d))

    def frame(self) -> Frame:
        with self._lock:
            now = self._clock()
            self._messages = [(t, d) for t, d in self._messages if now - t <= MESSAGE_SHOW_S]
            alpha = min(self._owed, 1.0) if self.playing else 1.0
            poses, ball = blend(self._prev, self._cur, alpha)
            beliefs = getattr(self.match, "beliefs", None)
            return Frame(
                self._cur,
                poses,
                ball,
                tuple(d for _, d in self._messages),
                self.playing,
                self.speed,
                beliefs() if beliefs is not None else {},
            )

    def redraw(self) -> None:
        self._emit(self.frame())

    def _emit(self, frame: Frame) -> None:
        try:
            self.on_frame(frame)
        finally:
            self.frames_drawn += 1

    def tick(self) -> None:
        """While playing: advance the match by the clock time since the last tick times
        ``speed`` (at most ``MAX_STEPS_PER_TICK`` decision frames), then draw."""
        with self._lock:
            if not self.playing:
                return
            now = self._clock()
            hz = self.scenario.match.decision_hz
            self._owed += (now - self._last) * self.speed * hz
            self._last = now
            # One frame is kept in hand: poses blend from the previous frame toward the
            # newest by the fraction of the next one already due.
            due = int(self._owed)
            if due > MAX_STEPS_PER_TICK:
                self._owed -= due - MAX_STEPS_PER_TICK
                due = MAX_STEPS_PER_TICK
            self._advance(due)
            self._owed -= due
        self._emit(self.frame())

    def _run(self) -> None:
        period = 1.0 / self.display_hz
        self._last = self._clock()
        next_tick = self._last
        while not self._stop.is_set():
            if not self.playing:
                self._wake.wait(0.25)
                self._wake.clear()
                next_tick = self._clock()
                continue
            self.tick()
            next_tick += period
            delay = next_tick - self._clock()
            if delay > 0:
                self._stop.wait(delay)
            else:
                next_tick = self._clock()
