"""Compiled copies of the team play's per-frame work (issue #16), for the simulator's fast path.

Each function here mirrors a reference function of ``coordination`` (same name, the reference's
arguments flattened to numbers and arrays) and is held to it by tests on random and recorded
inputs; the reference stays the source of truth that the agent runs. ``jit`` compiles with
numba, caching the machine code on disk; with ``NBPLAYBOOK_NO_JIT=1`` every function runs as
plain Python (for debugging, and to show that the compiled code is the source below it).
"""

from __future__ import annotations

import os
from collections.abc import Callable
from typing import Any, TypeVar

F = TypeVar("F", bound=Callable[..., Any])

JIT_ENABLED = os.environ.get("NBPLAYBOOK_NO_JIT", "") != "1"


def jit(fn: F) -> F:
    """``numba.njit(cache=True)`` unless the JIT is switched off."""
    if not JIT_ENABLED:
        return fn
    import numba

    from coordination.fast.cache import install

    install()  # the cache keyed on the kernel's imports too (coordination.fast.cache)
    return numba.njit(cache=True, nogil=True)(fn)  # type: ignore[return-value]
