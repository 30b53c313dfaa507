"""``playbook.runtime``'s helpers that the team brain calls per frame, compiled: the
reference's own functions (``playbook.runtime`` is written to compile as it is), not copies.

Kernels:

- ``push_out_of_rect(x, y, x_min, y_min, x_max, y_max, margin) -> (x, y)``
- ``wrap_angle(a) -> float``
"""

from __future__ import annotations

from coordination.fast import jit
from playbook import runtime

push_out_of_rect = jit(runtime.push_out_of_rect)
wrap_angle = jit(runtime.wrap_angle)
