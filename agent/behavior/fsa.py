"""The abstract finite state automaton of the seed's section 4.1.

A behaviour is an ``FSA`` subclass (its helpers and switch conditions) plus one or more
states modules: every public function defined in such a module is a state, taking the FSA
and returning one of its transitions::

    def spinLeft(player):
        if player.firstFrame():
            player.brain.walk(0.0, 0.0, 0.5)
        elif player.shouldWalkForward():
            return player.goLater("walkForward")
        return player.stay()

Transitions (the seed's names):

- ``goNow(name)``: switch and run the new state in this same frame;
- ``goLater(name)``: switch; the new state runs from the next frame;
- ``stay()``: run the current state again next frame;
- ``switchTo(name)``: the switch from outside the FSA (another FSA, the Brain); the new
  state runs at the next ``run()``.

The FSA keeps a timer (``stateTime``, on the clock it is given, so the simulator's time
serves as well as a robot's) and a frame counter (``counter``) for the current state, the
state run last (``lastState``) and the last state run that differs from the current one
(``lastDiffState``), and a bounded trace of transitions for the live view and the tests.
``reload_states()`` re-imports the states modules, so states can change without a restart.
"""

from __future__ import annotations

import importlib
import inspect
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass
from types import ModuleType

#: goNow chains longer than this in one frame are a loop between states, not a behaviour.
MAX_GO_NOW_PER_FRAME = 32
TRACE_LENGTH = 256


class FSAError(RuntimeError):
    """A behaviour asked for a state that does not exist, or its states loop or return
    nothing."""


@dataclass(frozen=True)
class Transition:
    """One change of state: at ``frame`` (the FSA's run count) and ``time`` (s), from
    ``source`` to ``target`` by ``how`` ('goNow', 'goLater', 'switchTo' or 'start')."""

    frame: int
    time: float
    source: str
    target: str
    how: str


class _Go:
    """What a state returns: the sentinel of one transition."""

    __slots__ = ("kind", "target")

    def __init__(self, kind: str, target: str | None) -> None:
        self.kind = kind
        self.target = target


_STAY = _Go("stay", None)


class FSA:
    """Runs one state per ``run()``. ``clock`` returns the current time in seconds."""

    def __init__(self, name: str, clock: Callable[[], float]) -> None:
        self.name = name
        self._clock = clock
        self.states: dict[str, Callable[[FSA], object]] = {}
        self._modules: list[ModuleType] = []
        self.currentState = ""
        self.lastState = ""
        self.lastDiffState = ""
        self.counter = 0  # frames the current state has run
        self._entered_at = 0.0
        self._pending: tuple[str, str] | None = None  # (state, how) to enter at the next run
        self.frames = 0
        self.trace: deque[Transition] = deque(maxlen=TRACE_LENGTH)

    # -- states ---------------------------------------------------------------------------------

    def addStates(self, module: ModuleType) -> None:
        """Register every public function ``module`` defines (not those it imports), as the
        seed's ``addStates()`` did with ``dir()``."""
        if module not in self._modules:
            self._modules.append(module)
        for attr in dir(module):
            fn = getattr(module, attr)
            if _is_state(module, attr, fn):
                self.states[attr] = fn

    def reload_states(self) -> None:
        """Re-import every states module and register its states afresh; the current state
        carries on by name (an FSAError if the new module no longer has it)."""
        modules, self._modules = self._modules, []
        self.states = {}
        for m in modules:
            # reload() runs the new source over the old namespace: a state deleted from the
            # file would survive it unless removed first.
            for attr in [a for a, v in vars(m).items() if _is_state(m, a, v)]:
                delattr(m, attr)
            self.addStates(importlib.reload(m))
        for name in (self.currentState, self._pending[0] if self._pending else ""):
            if name and name not in self.states:
                raise FSAError(f"{self.name}: state {name!r} is gone after reloading")

    def start(self, state: str) -> None:
        """Begin in ``state`` (it runs at the next ``run()``)."""
        self._check(state)
        self._pending = (state, "start")

    # -- the seed's transitions -------------------------------------------------------------------

    def goNow(self, state: str) -> _Go:
        self._check(state)
        return _Go("goNow", state)

    def goLater(self, state: str) -> _Go:
        self._check(state)
        return _Go("goLater", state)

    def stay(self) -> _Go:
        return _STAY

    def switchTo(self, state: str) -> None:
        """Switch from outside: the new state runs at the next ``run()``. Switching to the
        state already current (and not about to be left) does nothing, so that a controller
        can say what it wants every frame without restarting the state's timer."""
        self._check(state)
        if state == self.currentState and self._pending is None:
            return
        self._pending = (state, "switchTo")

    # -- helpers for states -----------------------------------------------------------------------

    def firstFrame(self) -> bool:
        """True during the first frame of the current state."""
        return self.counter == 0

    @property
    def stateTime(self) -> float:
        """Seconds since the current state was entered."""
        return self._clock() - self._entered_at

    # -- running ----------------------------------------------------------------------------------

    def run(self) -> str:
        """Run the current state once (and any goNow chain it starts); returns the state
        that ran last."""
        if self._pending is not None:
            state, how = self._pending
            self._pending = None
            self._enter(state, how)
        if not self.currentState:
            raise FSAError(f"{self.name}: no state to run; call start() first")
        for _ in range(MAX_GO_NOW_PER_FRAME):
            ran = self.currentState
            result = self.states[ran](self)
            self.counter += 1
            self._ran(ran)
            if not isinstance(result, _Go):
                raise FSAError(
                    f"{self.name}: state {ran!r} returned {result!r}; a state returns "
                    "stay(), goNow(name) or goLater(name)"
                )
            if result.kind == "stay":
                break
            assert result.target is not None
            if result.kind == "goLater":
                self._pending = (result.target, "goLater")
                break
            self._enter(result.target, "goNow")
        else:
            raise FSAError(f"{self.name}: more than {MAX_GO_NOW_PER_FRAME} goNow in one frame")
        self.frames += 1
        return self.lastState

    def _ran(self, state: str) -> None:
        self.lastState = state

    def _enter(self, state: str, how: str) -> None:
        if state != self.currentState and self.currentState:
            self.lastDiffState = self.currentState
        self.trace.append(Transition(self.frames, self._clock(), self.currentState, state, how))
        self.currentState = state
        self.counter = 0
        self._entered_at = self._clock()

    def _check(self, state: str) -> None:
        if state not in self.states:
            raise FSAError(
                f"{self.name}: no state {state!r}; known: {', '.join(sorted(self.states))}"
            )


def _is_state(module: ModuleType, attr: str, value: object) -> bool:
    return (
        not attr.startswith("_")
        and inspect.isfunction(value)
        and value.__module__ == module.__name__
    )
