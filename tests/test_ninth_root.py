"""The arithmetic ninth root of the roller slices' contact law (modelkit/mbs/ninth_root.py)
against the 80-bit extended-precision power of numpy (x87 long double: 64-bit mantissa, so its
x^(1/9) is exact to ~1e-19, far below the double result's round-off)."""

from __future__ import annotations

import numba as nb
import numpy as np
import pytest

from modelkit.mbs.ninth_root import ninth_root


@nb.njit(cache=True)
def _roots(x: np.ndarray) -> np.ndarray:
    out = np.empty_like(x)
    for i in range(x.shape[0]):
        out[i] = ninth_root(x[i])
    return out


def _exact(x: np.ndarray) -> np.ndarray:
    return np.power(x.astype(np.longdouble), np.longdouble(1) / np.longdouble(9))


@pytest.mark.skipif(np.finfo(np.longdouble).nmant < 63, reason="needs the x87 80-bit long double")
def test_ninth_root_within_4e_15_over_the_whole_normal_range() -> None:
    """Log-uniform over the normal doubles (1e-307 .. 1e307) and the approaches of a roller slice
    (1 nm .. 1 mm): relative error below 4e-15 (the library pow with the rounded exponent 1/9 is
    off by up to 4.5e-15 at the ends of the range, for comparison)."""
    rng = np.random.default_rng(7)
    for x in (10.0 ** rng.uniform(-307, 307, 200_000), 10.0 ** rng.uniform(-9, -3, 50_000)):
        err = np.abs((_roots(x).astype(np.longdouble) - _exact(x)) / _exact(x)).astype(float)
        assert err.max() < 4e-15


def test_ninth_root_exact_at_powers_of_two_to_the_ninth() -> None:
    """(2^(9 k))^(1/9) = 2^k exactly, across the exponent range."""
    k = np.arange(-113, 113)
    assert np.array_equal(_roots(np.ldexp(1.0, 9 * k)), np.ldexp(1.0, k))


@pytest.mark.skipif(np.finfo(np.longdouble).nmant < 63, reason="needs the x87 80-bit long double")
def test_ninth_root_at_every_residue_of_the_exponent_split() -> None:
    """Powers of two 2^-1000 .. 2^999, so every residue r of E = 9 k + r and both ends of the
    range: within 4e-15 of the exact root."""
    x = np.ldexp(1.0, np.arange(-1000, 1000))
    assert np.max(np.abs((_roots(x).astype(np.longdouble) - _exact(x)) / _exact(x)).astype(float)) < 4e-15
