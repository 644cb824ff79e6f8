"""x^(1/9) in arithmetic only, for the line-contact law of the roller slices.

A sliced roller contact carries q = k delta^(10/9) = k delta delta^(1/9) (Palmgren, ISO/TS 16281),
and a tapered roller bearing of the bundled drive unit has 400-520 slices: with the library's
`pow` (a call per slice, 8 ns) the bearing kernel took 34 us per evaluation of the ride's
forces, half of it. Without a call the slice loop vectorises: 15 us.

The exponent is split off by bit arithmetic: x = m 2^(E - 1023) with the biased exponent E and
m in [1, 2); with E = 9 k + r (r in 0..8), E - 1023 = 9 (k - 113) + (r - 6), so
x^(1/9) = z^(1/9) 2^(k - 113) for z = m 2^(r - 6). w ~ z^(-1/9) starts from a quartic in m
(least squares on [1, 2), relative error 1.9e-5) times 2^(-(r - 6)/9) and takes two
division-free Newton steps on w^-9 = z, w <- w (10 - z w^9) / 9, whose error falls as 5 e^2 (to
2e-9, then below round-off); z^(1/9) = z w^8. Within 4e-15 of the exact root
(tests/test_ninth_root.py; `x ** (1.0 / 9.0)` is within 5e-15, its exponent being rounded).
"""

from __future__ import annotations

import numba as nb
import numpy as np
from llvmlite import ir
from numba.core import types
from numba.extending import intrinsic

from modelkit.mbs.rotations import JIT

_MANTISSA = 0x000FFFFFFFFFFFFF
_ONE = 0x3FF0000000000000  # the bits of 1.0
_C0, _C1, _C2, _C3, _C4 = 0.95594886, -0.07075289, 0.02616207, -0.0133587, 0.00712599
_SEED_SCALE = np.array([2.0 ** (-(r - 6) / 9.0) for r in range(9)])  # z^(-1/9) / m^(-1/9)


@intrinsic
def _bits(typingctx, x):
    """The IEEE 754 bits of a float64 as an int64."""
    def codegen(context, builder, signature, args):
        return builder.bitcast(args[0], ir.IntType(64))
    return types.int64(types.float64), codegen


@intrinsic
def _from_bits(typingctx, i):
    """The float64 whose IEEE 754 bits are the int64 i."""
    def codegen(context, builder, signature, args):
        return builder.bitcast(args[0], ir.DoubleType())
    return types.float64(types.int64), codegen


@nb.njit(inline="always", **JIT)
def ninth_root(x: float) -> float:
    """x^(1/9) for a positive normal float x (not zero, subnormal, infinite or NaN: the caller
    keeps those out, as the bearing kernel keeps out slices without contact)."""
    bits = _bits(x)
    biased = bits >> 52
    k = (biased * 7282) >> 16  # biased // 9 for biased < 2^11 (7282 / 2^16 = 1/9 + 3.4e-6)
    r = biased - 9 * k
    m_bits = (bits & _MANTISSA) | _ONE
    m = _from_bits(m_bits)
    z = _from_bits(m_bits + ((r - 6) << 52))  # m 2^(r - 6), exact
    v = m - 1.5
    w = (_C0 + v * (_C1 + v * (_C2 + v * (_C3 + v * _C4)))) * _SEED_SCALE[r]
    for _ in range(2):
        w2 = w * w
        w4 = w2 * w2
        w = w * (10.0 - z * (w4 * w4 * w)) * (1.0 / 9.0)
    w2 = w * w
    w4 = w2 * w2
    return z * (w4 * w4) * _from_bits((k - 113 + 1023) << 52)
