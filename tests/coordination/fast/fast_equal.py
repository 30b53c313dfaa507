"""What "the same answer" means for the compiled copies: floats equal with ``==`` (NaN equal
to NaN, and the sign of a zero counts), tuples element by element, and an error in the
reference an error of the same class in the copy."""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np


def same(a: Any, b: Any) -> bool:
    a, b = _plain(a), _plain(b)
    if isinstance(a, tuple | list):
        return isinstance(b, tuple | list) and len(a) == len(b) and all(map(same, a, b))
    if isinstance(a, float) or isinstance(b, float):
        a, b = float(a), float(b)
        if math.isnan(a) or math.isnan(b):
            return math.isnan(a) and math.isnan(b)
        return a == b and math.copysign(1.0, a) == math.copysign(1.0, b)
    if isinstance(a, bool) or isinstance(b, bool):
        return type(a) is type(b) and a == b
    return a == b


def _plain(v: Any) -> Any:
    """numpy's scalars as Python's (``NBPLAYBOOK_NO_JIT=1`` runs the kernels on numpy)."""
    return v.item() if isinstance(v, np.generic) else v


def outcome(fn: Callable[[], Any]) -> Any:
    """The value, or the class of the error it raised."""
    try:
        return fn()
    except (ValueError, KeyError, ZeroDivisionError) as e:
        return type(e)


def check(ref: Callable[[], Any], fast: Callable[[], Any], what: object) -> None:
    r, f = outcome(ref), outcome(fast)
    if isinstance(r, type) or isinstance(f, type):
        assert r is f, f"{what}: reference {r!r}, fast {f!r}"
    else:
        assert same(r, f), f"{what}: reference {r!r}, fast {f!r}"
