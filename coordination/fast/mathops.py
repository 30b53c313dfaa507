"""CPython's float arithmetic where numba's differs, for bit-identical compiled copies.

``math.hypot`` and ``math.dist`` in CPython 3.11 do not call the C library's ``hypot``: they
scale by a power of two, square and sum in double-length arithmetic and correct the square
root once (``vector_norm`` in Modules/mathmodule.c; below the normal range it divides by the larger
value instead), which is nearer the true value than
glibc's ``hypot`` and differs from it in the last bit for about one input in 170. numba's
``math.hypot`` is glibc's, so the compiled copies call ``hypot`` / ``dist2`` here instead.
``pymin`` / ``pymax`` are Python's two-argument ``min`` / ``max`` (the first argument unless
the second is strictly less / greater: what a NaN or a signed zero then gives).

Kernels:

- ``hypot(x, y) -> float``: ``math.hypot(x, y)``.
- ``dist2(ax, ay, bx, by) -> float``: ``math.dist((ax, ay), (bx, by))``.
- ``wrap_angle(a) -> float``: ``playbook.runtime.wrap_angle`` itself, compiled.
- ``pymin(a, b)``, ``pymax(a, b)``: ``min(a, b)``, ``max(a, b)``.
- ``pypow(x, y) -> float``: ``x ** y`` for floats: the C library's ``pow``, as CPython calls
  it (``x ** 2`` is not ``x * x``: glibc's ``pow`` is off by an ulp from the correctly
  rounded square for about one input in a thousand, and LLVM would rewrite a ``pow(x, 2.0)``
  it recognised into ``x * x``, so it is called by its other name, ``powf64``).
"""

from __future__ import annotations

import math

from coordination.fast import JIT_ENABLED, jit, jit_inline
from coordination.fast.runtime import wrap_angle

__all__ = ["dist2", "hypot", "pymax", "pymin", "pypow", "wrap_angle"]

if JIT_ENABLED:
    from llvmlite import ir
    from numba import types
    from numba.core import cgutils
    from numba.extending import intrinsic

    @intrinsic
    def _fma(typingctx, a, b, c):  # type: ignore[no-untyped-def]
        """x * y + z rounded once (LLVM's fma: the hardware's, else libm's, always exact)."""
        sig = types.float64(types.float64, types.float64, types.float64)

        def codegen(context, builder, signature, args):  # type: ignore[no-untyped-def]
            d = ir.DoubleType()
            fnty = ir.FunctionType(d, [d, d, d])
            fn = builder.module.declare_intrinsic("llvm.fma", [d], fnty)
            return builder.call(fn, args)

        return sig, codegen

    @intrinsic
    def _libm_pow(typingctx, x, y):  # type: ignore[no-untyped-def]
        """glibc's ``pow`` under its alias ``powf64``, which LLVM does not rewrite."""
        sig = types.float64(types.float64, types.float64)

        def codegen(context, builder, signature, args):  # type: ignore[no-untyped-def]
            d = ir.DoubleType()
            fnty = ir.FunctionType(d, [d, d])
            fn = cgutils.get_or_insert_function(builder.module, fnty, "powf64")
            return builder.call(fn, args)

        return sig, codegen

    @intrinsic
    def _bits(typingctx, x):  # type: ignore[no-untyped-def]
        """The IEEE 754 bits of float ``x`` as an int64."""
        sig = types.int64(types.float64)

        def codegen(context, builder, signature, args):  # type: ignore[no-untyped-def]
            return builder.bitcast(args[0], ir.IntType(64))

        return sig, codegen

    @intrinsic
    def _float(typingctx, i):  # type: ignore[no-untyped-def]
        """The float whose IEEE 754 bits are int64 ``i``."""
        sig = types.float64(types.int64)

        def codegen(context, builder, signature, args):  # type: ignore[no-untyped-def]
            return builder.bitcast(args[0], ir.DoubleType())

        return sig, codegen

    @jit
    def pypow(x: float, y: float) -> float:
        """``x ** y`` on floats (finite results; CPython raises where this gives inf/NaN)."""
        return _libm_pow(x, y)

    @jit
    def _add(csum: float, frac1: float, frac2: float, hi: float, lo: float):  # type: ignore[no-untyped-def]
        """One step of ``vector_norm``: ``hi + lo`` (a square, exactly) into the sum
        ``csum`` (lossless) and its two error terms (lossy)."""
        s = csum + hi
        return s, frac1 + lo, frac2 + (hi - (s - csum))

    @jit_inline
    def _norm2(a: float, b: float, top: float) -> float:
        """CPython 3.11's ``vector_norm`` of two absolute values, ``top`` the larger."""
        e = (_bits(top) >> 52) & 0x7FF
        if 1 <= e <= 2044:
            # top normal, below 2 ** 1022: ldexp(1.0, -frexp(top)[1]) is 2 ** (1022 - e),
            # made from its bits (the same number; frexp and ldexp are calls into libm), and
            # dividing by it is multiplying by 2 ** (e - 1022): one rounding of the same value.
            return _scaled_norm2(a, b, _float((2045 - e) << 52)) * _float((e + 1) << 52)
        _, top_e = math.frexp(top)
        if top_e < -1023:
            # ldexp(1.0, -top_e) would overflow: CPython 3.11 divides by the largest instead.
            csum, frac = 1.0, 0.0
            for v in (a, b):
                x = v / top
                x = x * x
                old = csum
                csum += x
                frac += (old - csum) + x
            return top * math.sqrt(csum - 1.0 + frac)
        scale = math.ldexp(1.0, -top_e)
        return _scaled_norm2(a, b, scale) / scale

    @jit
    def _scaled_norm2(a: float, b: float, scale: float) -> float:
        """``vector_norm``'s corrected square root of the sum of the squares of ``a`` and ``b``
        times ``scale`` (a power of two), still scaled."""
        csum, frac1, frac2 = 1.0, 0.0, 0.0
        for v in (a, b):
            x = v * scale
            hi = x * x
            csum, frac1, frac2 = _add(csum, frac1, frac2, hi, _fma(x, x, -hi))
        h = math.sqrt(csum - 1.0 + (frac1 + frac2))
        hi = -h * h
        csum, frac1, frac2 = _add(csum, frac1, frac2, hi, _fma(-h, h, -hi))
        x = csum - 1.0 + (frac1 + frac2)
        h += x / (2.0 * h)
        return h

    @jit
    def hypot(x: float, y: float) -> float:
        """``math.hypot(x, y)``, bit for bit."""
        a = abs(x)
        b = abs(y)
        top = 0.0
        if a > top:
            top = a
        if b > top:
            top = b
        if math.isinf(top):
            return top
        if math.isnan(a) or math.isnan(b):
            return math.nan
        if top == 0.0:
            return top
        return _norm2(a, b, top)

else:
    hypot = math.hypot  # the reference itself: plain Python has no fma to mirror it with

    def pypow(x: float, y: float) -> float:
        return x**y


@jit
def dist2(ax: float, ay: float, bx: float, by: float) -> float:
    """``math.dist((ax, ay), (bx, by))``, bit for bit."""
    return hypot(ax - bx, ay - by)


@jit
def pymin(a: float, b: float) -> float:
    """Python's ``min(a, b)``."""
    return b if b < a else a


@jit
def pymax(a: float, b: float) -> float:
    """Python's ``max(a, b)``."""
    return b if b > a else a
