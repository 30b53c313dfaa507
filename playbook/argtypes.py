"""argparse ``type=`` functions shared by every subcommand, so a bad option value gets the same
kind of message everywhere: what was expected and what was given (exit status 2).

>>> whole(1, what="field players")("3")
3
>>> real(0.0, 1.0, what="a loss rate")("0.25")
0.25
"""

from __future__ import annotations

import argparse
import math
from collections.abc import Callable


def _bounds(lo: float | None, hi: float | None) -> str:
    if lo is not None and hi is not None:
        return f"from {lo} to {hi}"
    if lo is not None:
        return f"at least {lo}"
    return f"at most {hi}"


def whole(
    lo: int | None = None, hi: int | None = None, *, what: str = "a whole number"
) -> Callable[[str], int]:
    """A whole number within [lo, hi] (either bound may be open-ended)."""

    def parse(text: str) -> int:
        try:
            n = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected a whole number, got {text!r}") from None
        if (lo is not None and n < lo) or (hi is not None and n > hi):
            raise argparse.ArgumentTypeError(f"{what} must be {_bounds(lo, hi)}, got {text}")
        return n

    return parse


def real(
    lo: float | None = None,
    hi: float | None = None,
    *,
    what: str = "a number",
    finite: bool = True,
    lo_open: bool = False,
) -> Callable[[str], float]:
    """A number within [lo, hi] (``lo_open``: (lo, hi]); NaN never, infinity only when
    ``finite`` is False."""

    def parse(text: str) -> float:
        try:
            v = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected {what}, got {text!r}") from None
        if math.isnan(v) or (finite and math.isinf(v)):
            raise argparse.ArgumentTypeError(f"{what} must be a finite number, got {text!r}")
        low = lo is not None and (v <= lo if lo_open else v < lo)
        if low or (hi is not None and v > hi):
            bound = _bounds(lo, hi)
            if lo_open and lo is not None:
                bound = f"> {lo}" + (f" and <= {hi}" if hi is not None else "")
            raise argparse.ArgumentTypeError(f"{what} must be {bound}, got {text}")
        return v

    return parse


def host_port(text: str) -> tuple[str, int]:
    """``HOST:PORT`` as (host, port), the port in 1..65535."""
    host, sep, port = text.rpartition(":")
    if not sep or not host:
        raise argparse.ArgumentTypeError(f"expected HOST:PORT, got {text!r}")
    return host, whole(1, 65535, what="port")(port)


def reals(count: int, *, what: str = "numbers") -> Callable[[str], tuple[float, ...]]:
    """``count`` finite numbers separated by commas, e.g. ``0.2,0,0.5``.

    >>> reals(3, what="a velocity")("0.2,0,-0.5")
    (0.2, 0.0, -0.5)
    """

    def parse(text: str) -> tuple[float, ...]:
        parts = text.split(",")
        try:
            values = tuple(float(p) for p in parts)
        except ValueError:
            values = ()
        if len(values) != count or not all(math.isfinite(v) for v in values):
            raise argparse.ArgumentTypeError(
                f"{what} must be {count} finite numbers separated by commas, got {text!r}"
            )
        return values

    return parse
