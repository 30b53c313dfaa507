"""Numbers typed into the panel, read strictly, with the refusal shown next to the box.

The browser's own number boxes read "0.3.4" as 0.34 and blank "abc", and a slider's box
accepts any value past its ends; so every typed value comes to the server as text (or is
checked there) and is refused unless it is one plain decimal number inside its range. After
a refusal the box shows the value still in use, and the note under it says why.

>>> parse_number("0.25", -1.0, 1.0, "x")
0.25
>>> parse_number("0.3.4", -1.0, 1.0, "x")
Traceback (most recent call last):
...
ValueError: x: '0.3.4' is not a number
>>> parse_pair("1.5, -2", Bound(-3, 3), Bound(-2, 2), "point")
(1.5, -2.0)
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable
from dataclasses import dataclass
from typing import Generic, TypeVar

import viser

from web.markup import plain

# One decimal number: digits with at most one point, an optional exponent. No "nan", "inf",
# hex, underscores or a second point, which float() would take or the browser would merge.
NUMBER = re.compile(r"[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?\Z")
WARN = "\u26a0"
V = TypeVar("V")


@dataclass(frozen=True)
class Bound:
    lo: float
    hi: float


def parse_number(text: str, lo: float, hi: float, what: str) -> float:
    t = str(text).strip()
    if not NUMBER.match(t):
        raise ValueError(f"{what}: {t!r} is not a number")
    value = float(t)
    if not math.isfinite(value) or not lo <= value <= hi:
        raise ValueError(f"{what}: {t} is outside {lo:g} .. {hi:g}")
    return value


def parse_pair(text: str, bx: Bound, by: Bound, what: str) -> tuple[float, float]:
    """Two numbers "x, y" (a comma, spaces or both between them)."""
    parts = [p for p in re.split(r"[,\s]+", str(text).strip()) if p]
    if len(parts) != 2:
        raise ValueError(f"{what}: expected two numbers 'x, y', got {str(text).strip()!r}")
    return (
        parse_number(parts[0], bx.lo, bx.hi, f"{what} x"),
        parse_number(parts[1], by.lo, by.hi, f"{what} y"),
    )


def show_pair(p: tuple[float, float]) -> str:
    return f"{p[0]:.3f}, {p[1]:.3f}"


def refusal(message: str, in_use: str) -> str:
    return f"{WARN} {plain(message)}; still {plain(in_use)}"


def checked_slider(
    handle: viser.GuiSliderHandle,
    note: viser.GuiMarkdownHandle,
    in_use: Callable[[], float],
    apply: Callable[[float], None],
) -> None:
    """Wires a slider so that a value typed past its ends (its box takes any) is refused
    with a note, and the slider shows the value in use."""

    def on_update(event: viser.GuiEvent) -> None:
        if event.client is None:
            return
        value = handle.value
        lo, hi = handle.min, handle.max
        if not isinstance(value, int | float):
            value = math.nan
        if not (math.isfinite(value) and lo <= value <= hi):
            # The box is put back before the note is shown: messages reach the page in order,
            # so once the note shows, so does the value in use (and typing on is safe).
            shown = in_use()
            handle.value = shown
            note.content = refusal(
                f"{handle.label}: {value:g} is outside {lo:g} .. {hi:g}", f"{shown:g}"
            )
            return
        note.content = ""
        apply(float(value))

    handle.on_update(on_update)


class _TypedBox(Generic[V]):
    """A text box, a Set button and a note under them. The box sends every keystroke, so
    nothing is read until Set. ``parse`` reads the text (or raises ValueError with what to
    say), ``apply`` takes the value (or raises ValueError). The box is rewritten only when
    the value in use changes, so an edit elsewhere does not wipe what is being typed."""

    def __init__(
        self,
        gui: viser.GuiApi,
        label: str,
        parse: Callable[[str], V],
        apply: Callable[[V], None],
        show: Callable[[V], str],
        zero: V,
        hint: str,
    ) -> None:
        self.label = label
        self._parse = parse
        self._apply = apply
        self._show = show
        self._zero = zero
        self.in_use: V | None = None
        self.text = gui.add_text(label, initial_value=show(zero), hint=hint)
        self.set = gui.add_button(f"Set {label.split(' (')[0].lower()}")
        self.set.on_click(lambda e: e.client is not None and self.typed(self.text.value))
        self.note = gui.add_markdown("")

    @property
    def visible(self) -> bool:
        return self.text.visible

    @visible.setter
    def visible(self, on: bool) -> None:
        self.text.visible = self.set.visible = self.note.visible = on

    def typed(self, text: str) -> bool:
        in_use = self._show(self.in_use if self.in_use is not None else self._zero)
        try:
            self._apply(self._parse(text))
        except ValueError as err:
            self.text.value = in_use  # before the note, as in checked_slider
            self.note.content = refusal(str(err), in_use)
            return False
        self.note.content = ""
        return True

    def _written(self, value: V) -> None:
        """The value in use (after an edit, a drag, an undo), written into the box if it
        changed."""
        if value != self.in_use:
            self.in_use = value
            self.text.value = self._show(value)


class PairBox(_TypedBox[tuple[float, float]]):
    """A box for "x, y"; ``bounds`` gives the ranges when Set is pressed, since they follow
    the field."""

    def __init__(
        self,
        gui: viser.GuiApi,
        label: str,
        bounds: Callable[[], tuple[Bound, Bound]],
        apply: Callable[[tuple[float, float]], None],
        *,
        hint: str = "x, y in metres; press Set",
    ) -> None:
        super().__init__(
            gui, label, lambda t: parse_pair(t, *bounds(), label), apply, show_pair, (0.0, 0.0),
            hint,
        )  # fmt: skip

    def show(self, p: tuple[float, float]) -> None:
        self._written((float(p[0]), float(p[1])))


class NumberBox(_TypedBox[float]):
    """A box for one number inside ``bound()``."""

    def __init__(
        self,
        gui: viser.GuiApi,
        label: str,
        bound: Callable[[], Bound],
        apply: Callable[[float], None],
        *,
        hint: str = "a number; press Set",
    ) -> None:
        def parse(text: str) -> float:
            b = bound()
            return parse_number(text, b.lo, b.hi, label)

        super().__init__(gui, label, parse, apply, lambda v: f"{v:g}", 0.0, hint)

    def show(self, value: float) -> None:
        self._written(float(value))
