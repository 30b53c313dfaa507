"""CPython's own float arithmetic where numba's differs, so that compiled copies agree with
the reference to the last bit.

``math.hypot`` and ``math.dist`` in CPython 3.11 do not call the C library's ``hypot``: they
scale by a power of two, square without loss (Dekker) and correct the square root once
(``vector_norm`` in Modules/mathmodule.c); the C library's answer (numba's) differs in the last
bit for about one input in two hundred. ``hypot`` here is that algorithm for two coordinates.
"""

from __future__ import annotations

import math

from coordination.fast import jit

_SPLIT = 134217729.0  # 2**27 + 1, Veltkamp's constant
_DBL_MIN = 2.2250738585072014e-308


@jit
def _mul(x: float, y: float) -> tuple[float, float]:
    """x * y as hi + lo exactly (Dekker's product)."""
    t = x * _SPLIT
    xh = t - (t - x)
    xl = x - xh
    t = y * _SPLIT
    yh = t - (t - y)
    yl = y - yh
    p = xh * yh
    q = xh * yl + xl * yh
    z = p + q
    zz = p - z + q + xl * yl
    return z, zz


@jit
def _norm(a: float, b: float, mx: float) -> float:
    """``vector_norm`` for two finite magnitudes ``a``, ``b`` with ``mx = max(a, b) > 0``."""
    _, e = math.frexp(mx)
    if e < -1023:
        return _DBL_MIN * _norm(a / _DBL_MIN, b / _DBL_MIN, mx / _DBL_MIN)
    scale = math.ldexp(1.0, -e)
    csum = 1.0
    frac1 = 0.0
    frac2 = 0.0
    for x in (a * scale, b * scale):
        hi, lo = _mul(x, x)
        s = csum + hi
        frac2 += (csum - s) + hi
        csum = s
        frac1 += lo
    h = math.sqrt(csum - 1.0 + (frac1 + frac2))
    hi, lo = _mul(-h, h)
    s = csum + hi
    frac2 += (csum - s) + hi
    csum = s
    frac1 += lo
    x = csum - 1.0 + (frac1 + frac2)
    h += x / (2.0 * h)
    return h / scale


@jit
def hypot(x: float, y: float) -> float:
    """CPython's ``math.hypot(x, y)``, bit for bit."""
    a = abs(x)
    b = abs(y)
    if math.isinf(a) or math.isinf(b):
        return math.inf
    if math.isnan(a) or math.isnan(b):
        return math.nan
    mx = a if a > b else b
    if mx == 0.0:
        return mx
    return _norm(a, b, mx)


@jit
def wrap_angle(a: float) -> float:
    """``playbook.runtime.wrap_angle``: the same angle in [-pi, pi) (Python's float %)."""
    return (a + math.pi) % (2.0 * math.pi) - math.pi
