"""Compiled copies of the simulator's per-frame work (issue #16): perception, walk, referee
checks, network delivery and metrics, held to ``coordination.sim`` by frame-by-frame tests.
Compiled with ``coordination.fast.jit``."""
