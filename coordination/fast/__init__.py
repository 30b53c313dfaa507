"""Compiled copies of the team play's per-frame work (issue #16), for the simulator's fast path.

Each function here mirrors a reference function of ``coordination`` (same name, the reference's
arguments flattened to numbers and arrays) and is held to it by tests on random and recorded
inputs; the reference stays the source of truth that the agent runs. ``jit`` compiles with
numba, caching the machine code on disk; with ``NBPLAYBOOK_NO_JIT=1`` every function runs as
plain Python (for debugging, and to show that the compiled code is the source below it).
"""

from __future__ import annotations

import hashlib
import os
import shutil
from collections.abc import Callable
from functools import cache
from pathlib import Path
from typing import Any, TypeVar

F = TypeVar("F", bound=Callable[..., Any])

JIT_ENABLED = os.environ.get("NBPLAYBOOK_NO_JIT", "") != "1"
_ROOT = Path(__file__).resolve().parents[2]


def source_digest(root: Path = _ROOT) -> str:
    """A digest of every source compiled code may be built from: ``coordination`` (its
    kernels, the constants they read) and ``playbook/runtime.py`` (compiled as it is)."""
    h = hashlib.sha256()
    files = sorted((root / "coordination").rglob("*.py")) + [root / "playbook" / "runtime.py"]
    for path in files:
        h.update(path.relative_to(root).as_posix().encode())
        h.update(b"\0")
        h.update(path.read_bytes())
    return h.hexdigest()[:16]


@cache
def cache_dir() -> str:
    """Where the machine code is cached: a directory named by the sources' digest, under
    ``NUMBA_CACHE_DIR`` when set, else in this package's ``__pycache__``. numba checks only
    the stamp of a function's own file, so a kernel calling one of another file (or reading
    another module's constant) would keep running the old code after that file changed."""
    base = os.environ.get("NUMBA_CACHE_DIR") or str(Path(__file__).parent / "__pycache__")
    return os.path.join(base, f"numba-{source_digest()}")


def prune_caches(base: str | None = None) -> list[str]:
    """Delete the machine code cached for sources that are gone: every ``numba-<digest>``
    directory beside ``cache_dir()`` but its own (each edit under ``coordination`` leaves one
    of some 14 MB behind). Returns the paths deleted."""
    here = cache_dir()
    base = base if base is not None else os.path.dirname(here)
    keep = os.path.basename(here)
    gone = []
    for entry in sorted(Path(base).glob("numba-*")):
        if entry.is_dir() and entry.name != keep and len(entry.name) == len(keep):
            shutil.rmtree(entry, ignore_errors=True)
            gone.append(str(entry))
    return gone


def jit(fn: F) -> F:
    """``numba.njit(cache=True)`` unless the JIT is switched off; cached in ``cache_dir()``."""
    if not JIT_ENABLED:
        return fn
    import numba

    from coordination.fast.cache import install

    numba.config.CACHE_DIR = cache_dir()
    install()  # the cache keyed on the kernel's imports too (coordination.fast.cache)
    return numba.njit(cache=True, nogil=True)(fn)  # type: ignore[return-value]


def jit_inline(fn: F) -> F:
    """``jit`` with numba's own inlining (``inline="always"``), for small helpers called
    from large kernels: numba leaves two reference counts per array argument in every
    compiled function that still calls another one after LLVM's inlining (each an atomic
    operation), so a helper LLVM would not inline is inlined before."""
    if not JIT_ENABLED:
        return fn
    import numba

    from coordination.fast.cache import install

    numba.config.CACHE_DIR = cache_dir()
    install()
    return numba.njit(cache=True, nogil=True, inline="always")(fn)  # type: ignore[return-value]


if JIT_ENABLED:
    from numba import types as _types
    from numba.core import cgutils as _cgutils
    from numba.extending import intrinsic as _intrinsic

    @_intrinsic
    def borrowed(typingctx, a):  # type: ignore[no-untyped-def]
        """Array ``a`` without its memory's owner (numba's meminfo): the same data, shape and
        strides, but every reference count numba makes of it (two per array a compiled
        function holds, each an atomic operation on the owner) is then a no-op. Only for an
        array that outlives every use of the result (a kernel's argument, within the call)."""
        if not isinstance(a, _types.Array):
            return None

        def codegen(context, builder, signature, args):  # type: ignore[no-untyped-def]
            src = context.make_array(a)(context, builder, value=args[0])
            dst = context.make_array(a)(context, builder)
            for name in ("nitems", "itemsize", "data", "shape", "strides", "parent"):
                setattr(dst, name, getattr(src, name))
            dst.meminfo = _cgutils.get_null_value(dst.meminfo.type)
            return dst._getvalue()

        return a(a), codegen

else:

    def borrowed(a):  # type: ignore[no-untyped-def]
        return a
