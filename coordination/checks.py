"""Checks the frozen settings of team play share."""

from __future__ import annotations

import math


def check_nonnegative(obj: object, *names: str) -> None:
    """ValueError unless every named attribute of ``obj`` is finite and >= 0 (NaN fails).

    >>> from types import SimpleNamespace
    >>> check_nonnegative(SimpleNamespace(a=0.0, b=2.5), "a", "b")
    >>> check_nonnegative(SimpleNamespace(a=-1.0), "a")
    Traceback (most recent call last):
    ...
    ValueError: a must be finite and >= 0, got -1.0
    """
    for name in names:
        value = getattr(obj, name)
        if not 0.0 <= value < math.inf:
            raise ValueError(f"{name} must be finite and >= 0, got {value}")
