"""The reference path: the simulator with every speed-up turned off, so that the fast path
can be checked against it frame by frame (tests/coordination/sim/test_reference_equality.py)
and timed against it in the same process (benchmarks/sim_realtime.py).

The speed-ups it turns off, each of which gives the same answers by construction:

- teammates predicted part by part when first read (``coordination.brain.mates.Predicted``);
  the reference predicts each whole by ``coordination.teammates.predict`` every frame;
- the quick ``__init__`` of the records made every frame (``playbook.records.quick``); the
  reference makes them with the dataclass's own;
- the simulator's frames on the fast path (``coordination.sim.fast.frame.FastFrame``:
  compiled phases over arrays); the reference plays ``Match``'s own methods.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager

import coordination.sim.fast as sim_fast
import coordination.sim.match  # noqa: F401  (every record the simulator makes is defined)
from coordination.brain import mates
from coordination.sim.fast import brains as fast_brains
from playbook.records import QUICKENED


def _fast_paths() -> list[tuple[object, str, object]]:
    """(owner, attribute, the reference's value) for every speed-up."""
    out: list[tuple[object, str, object]] = [
        (mates.Heard, "predicted", mates.predicted_by_reference),
        (fast_brains, "ENABLED", False),
    ]
    out += [(cls, "__init__", own) for cls, (own, _) in QUICKENED.items()]
    out.append((sim_fast, "ENABLED", False))
    return out


@contextmanager
def reference_path() -> Iterator[None]:
    """Within the block the simulator runs its reference path. It swaps class attributes:
    not for use while another thread plays a match."""
    swaps = _fast_paths()
    saved = [(owner, name, owner.__dict__[name]) for owner, name, _ in swaps]
    try:
        for owner, name, ref in swaps:
            setattr(owner, name, ref)
        yield
    finally:
        for owner, name, fast in saved:
            setattr(owner, name, fast)
