"""Sparse LU factors from SuperLU, solved by compiled triangular solves inside the time loop.

scipy factors P_r A P_c = L U (`splu`), i.e. A = P_r^T L U P_c^T, so A x = b is solved as
y[perm_r[i]] = b[i], L w = y, U v = w, x[i] = v[perm_c[i]] (scipy.sparse.linalg.SuperLU docs).
"""

from __future__ import annotations

from dataclasses import dataclass

import numba as nb
import numpy as np
import scipy.sparse as sp
from scipy.sparse.linalg import splu

from modelkit.mbs.rotations import JIT


@dataclass
class Factors:
    """CSC arrays of L and U with the diagonal first (L) and last (U) in each column, and perms."""

    l_ptr: np.ndarray
    l_idx: np.ndarray
    l_val: np.ndarray
    u_ptr: np.ndarray
    u_idx: np.ndarray
    u_val: np.ndarray
    perm_r: np.ndarray
    perm_c: np.ndarray

    def arrays(self) -> tuple:
        return (self.l_ptr, self.l_idx, self.l_val, self.u_ptr, self.u_idx, self.u_val, self.perm_r, self.perm_c)


def _diagonal_ordered(m: sp.csc_matrix, diagonal_first: bool) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    m = m.tocsc()
    m.sort_indices()
    ptr, idx, val = m.indptr.astype(np.int64), m.indices.astype(np.int64), m.data.copy()
    column = np.repeat(np.arange(m.shape[1]), np.diff(ptr))
    diagonal = np.flatnonzero(idx == column)  # one per column, in column order
    target = ptr[:-1] if diagonal_first else ptr[1:] - 1
    # swap each column's diagonal entry with its first (last) one; the pairs are disjoint
    idx[diagonal], idx[target] = idx[target], idx[diagonal]
    val[diagonal], val[target] = val[target], val[diagonal]
    return ptr, idx, val


# Column orderings to choose from; the sparsest factors win. A flexible body makes a
# dense modal block coupled to every body at its interface nodes, and which ordering keeps the
# fill of such blocks low depends on the model (e.g. 84k vs 70k entries of L + U for the bundled
# ride with the elastic frame, 191k vs 154k with the housings elastic too). A factorisation costs
# milliseconds; the factors serve thousands of solves, and one pattern serves a whole run.
ORDERINGS = ("COLAMD", "MMD_AT_PLUS_A", "MMD_ATA")


def sparsest_ordering(matrix: sp.spmatrix) -> str:
    """The ordering of ORDERINGS that gives the fewest entries of L + U for this matrix (the
    integrator asks once per run: its iteration matrices keep their sparsity pattern)."""
    a = sp.csc_matrix(matrix)
    return min(ORDERINGS, key=lambda spec: (lambda f: f.L.nnz + f.U.nnz)(splu(a, permc_spec=spec)))


def _sorted_csr(matrix: sp.spmatrix) -> sp.csr_matrix:
    m = sp.csr_matrix(matrix, copy=True)
    m.sum_duplicates()
    m.sort_indices()
    return m


def smallest_entries(matrix: sp.spmatrix, tolerance: float, eligible: np.ndarray | None = None) -> np.ndarray:
    """Mask over the data of the sorted CSR form of `matrix`: in each row the smallest off-diagonal
    entries whose magnitudes sum to at most tolerance |a_ii|, to be dropped by `lumped`; with
    `eligible` (a bool per row and column) only among the entries whose row and column are both
    eligible. Matrices of one pattern (the integrator's iteration matrices) share it, so it need
    not be redone for each.

    For modified Newton the factors need only approximate the iteration matrix: with the dropped
    part dA bounded row-wise by tolerance |a_ii|, the contraction per iteration changes by about
    `tolerance`, while the factors of a flexible body's dense modal block (element couplings
    Phi^T K Phi that are weak against the modal mass) lose most of their fill."""
    m = _sorted_csr(matrix)
    dropped = np.zeros(m.nnz, dtype=np.bool_)
    if eligible is None:
        eligible = np.ones(m.shape[0], dtype=np.bool_)
    _mark_smallest(m.indptr.astype(np.int64), m.indices.astype(np.int64), m.data, tolerance,
                   np.asarray(eligible, dtype=np.bool_), dropped)
    return dropped


def lumped(matrix: sp.spmatrix, dropped: np.ndarray) -> sp.csr_matrix:
    """The matrix without the entries `dropped` (a mask over its sorted CSR data), which are added
    to the diagonal, as in modified ILU: then A 1 is kept, so a rigid translation of bodies joined
    by elements stays force-free, and with it the momentum balance of each Newton update."""
    m = _sorted_csr(matrix)
    rows = np.repeat(np.arange(m.shape[0]), np.diff(m.indptr))
    diagonal = m.indices == rows
    extra = np.bincount(rows[dropped], weights=m.data[dropped], minlength=m.shape[0])
    m.data[dropped] = 0.0
    m.data[diagonal] += extra[rows[diagonal]]
    m.eliminate_zeros()
    return m


@nb.njit(**JIT)
def _mark_smallest(indptr: np.ndarray, indices: np.ndarray, data: np.ndarray, tolerance: float,
                   eligible: np.ndarray, dropped: np.ndarray) -> None:
    for i in range(indptr.shape[0] - 1):
        lo, hi = indptr[i], indptr[i + 1]
        d = -1
        for k in range(lo, hi):
            if indices[k] == i:
                d = k
        if d < 0 or not eligible[i]:
            continue
        size = np.abs(data[lo:hi])
        size[d - lo] = np.inf
        for k in range(lo, hi):
            if not eligible[indices[k]]:
                size[k - lo] = np.inf
        limit = tolerance * abs(data[d])
        total = 0.0
        for k in np.argsort(size):
            total += size[k]
            if total > limit:
                break
            dropped[lo + k] = True


def factor(matrix: sp.spmatrix, ordering: str | np.ndarray = "COLAMD") -> Factors:
    """SuperLU factors of a square sparse matrix (raises RuntimeError when it is singular).

    ordering: one of SuperLU's column orderings, or the column permutation `perm_c` of earlier
    factors of a matrix with (about) the same pattern, which then serves again: the columns are
    permuted beforehand and factored in their natural order, which saves the ordering's cost
    (6 of 7.6 ms for the 496 unknowns of the elastic ride with MMD_AT_PLUS_A)."""
    a = sp.csc_matrix(matrix)
    if isinstance(ordering, str):
        lu = splu(a, permc_spec=ordering)
        perm_c = lu.perm_c.astype(np.int64)
    else:
        order = np.argsort(ordering)  # column order[k] of A is column k of the permuted matrix
        lu = splu(a[:, order], permc_spec="NATURAL")
        perm_c = np.empty_like(order)
        perm_c[order] = lu.perm_c
    l_ptr, l_idx, l_val = _diagonal_ordered(lu.L, True)
    u_ptr, u_idx, u_val = _diagonal_ordered(lu.U, False)
    return Factors(l_ptr, l_idx, l_val, u_ptr, u_idx, u_val, lu.perm_r.astype(np.int64), perm_c)


@nb.njit(**JIT)
def solve_columns(l_ptr: np.ndarray, l_idx: np.ndarray, l_val: np.ndarray, u_ptr: np.ndarray, u_idx: np.ndarray,
                  u_val: np.ndarray, perm_r: np.ndarray, perm_c: np.ndarray, b: np.ndarray, x: np.ndarray) -> None:
    """x[:, j] = A^-1 b[:, j] for every column of b (n, k) with the factors of A."""
    n, k = b.shape
    col, out, tmp = np.empty(n), np.empty(n), np.empty(n)
    for j in range(k):
        for i in range(n):
            col[i] = b[i, j]
        solve(l_ptr, l_idx, l_val, u_ptr, u_idx, u_val, perm_r, perm_c, col, out, tmp)
        for i in range(n):
            x[i, j] = out[i]


@nb.njit(**JIT)
def column_update(columns: np.ndarray, z: np.ndarray, capacitance_inv: np.ndarray, x: np.ndarray, y: np.ndarray,
                  s: np.ndarray) -> None:
    """x <- (A + dU E^T)^-1 b from x = A^-1 b, for new values dU (n, k) of the columns `columns` of
    A (E their unit vectors): Woodbury, (A + dU E^T)^-1 = A^-1 - Z (I + E^T Z)^-1 E^T A^-1 with
    Z = A^-1 dU and capacitance_inv = (I + E^T Z)^-1; y and s are scratch of length k."""
    k = columns.shape[0]
    for i in range(k):
        y[i] = x[columns[i]]
    for i in range(k):
        total = 0.0
        for j in range(k):
            total += capacitance_inv[i, j] * y[j]
        s[i] = total
    for r in range(x.shape[0]):
        total = 0.0
        for i in range(k):
            total += z[r, i] * s[i]
        x[r] -= total


@nb.njit(**JIT)
def solve(l_ptr: np.ndarray, l_idx: np.ndarray, l_val: np.ndarray, u_ptr: np.ndarray, u_idx: np.ndarray,
          u_val: np.ndarray, perm_r: np.ndarray, perm_c: np.ndarray, b: np.ndarray, x: np.ndarray,
          tmp: np.ndarray) -> None:
    """x = A^-1 b with the factors of A; tmp is scratch of the same length."""
    n = b.shape[0]
    for i in range(n):
        tmp[perm_r[i]] = b[i]
    for j in range(n):
        tmp[j] /= l_val[l_ptr[j]]
        v = tmp[j]
        for k in range(l_ptr[j] + 1, l_ptr[j + 1]):
            tmp[l_idx[k]] -= l_val[k] * v
    for j in range(n - 1, -1, -1):
        tmp[j] /= u_val[u_ptr[j + 1] - 1]
        v = tmp[j]
        for k in range(u_ptr[j], u_ptr[j + 1] - 1):
            tmp[u_idx[k]] -= u_val[k] * v
    for i in range(n):
        x[i] = tmp[perm_c[i]]
