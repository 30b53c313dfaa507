"""Compiled copies of ``playbook.runtime``'s helpers that the team brain calls per frame.

Kernels:

- ``push_out_of_rect(x, y, x_min, y_min, x_max, y_max, margin) -> (x, y)``
- ``wrap_angle(a) -> float`` (from ``coordination.fast.mathops``)
"""

from __future__ import annotations

from coordination.fast import jit
from coordination.fast.mathops import wrap_angle

__all__ = ["push_out_of_rect", "wrap_angle"]


@jit
def push_out_of_rect(
    x: float, y: float, x_min: float, y_min: float, x_max: float, y_max: float, margin: float
) -> tuple[float, float]:
    """``playbook.runtime.push_out_of_rect``: ties to +x, then +y, then -y."""
    gx0, gy0, gx1, gy1 = x_min - margin, y_min - margin, x_max + margin, y_max + margin
    if not (gx0 < x < gx1 and gy0 < y < gy1):
        return (x, y)
    best = gx1 - x
    bx, by = gx1, y
    if gy1 - y < best:
        best = gy1 - y
        bx, by = x, gy1
    if y - gy0 < best:
        bx, by = x, gy0
    return (bx, by)
