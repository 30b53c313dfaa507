"""Compiled copies of the simulator's per-frame work (issue #16): perception, walk, referee
checks, network delivery and metrics, held to ``coordination.sim`` by frame-by-frame tests.
Compiled with ``coordination.fast.jit``.

``ENABLED``: whether a match reset from now on plays its frames on the fast path
(``coordination.sim.fast.frame.FastFrame``); ``coordination.sim.reference.reference_path``
turns it off. Off without the JIT (``NBPLAYBOOK_NO_JIT=1``): uncompiled, the kernels are
slower than the reference (set it to play them as plain Python)."""

from coordination.fast import JIT_ENABLED

ENABLED = JIT_ENABLED
