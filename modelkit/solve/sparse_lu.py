"""Sparse LU factors from SuperLU, solved by compiled triangular solves inside the time loop.

scipy factors P_r A P_c = L U (`splu`), i.e. A = P_r^T L U P_c^T, so A x = b is solved as
y[perm_r[i]] = b[i], L w = y, U v = w, x[i] = v[perm_c[i]] (scipy.sparse.linalg.SuperLU docs).

Runs of consecutive columns of L that do not couple to one another (L[J, J] diagonal) and share
most of their rows are kept as dense blocks L[P, J], and so are the rows of U that do not couple
to one another, U[J, Q]: the modes of a flexible body are such a run once the couplings among
modal coordinates are left out of the iteration matrix (the integrator's sparsified matrix),
each coupled to the few dozen rigid-body unknowns at its interface nodes. A dense block is
applied as dot products (L) or axpys (U) over contiguous memory, which the compiler vectorises;
a sparse column costs an indexed load and store per entry. The elastic ride's solve at full
torque (36k entries of L + U, 27k of them in three blocks of L and three of U, 45k values with
their zeros): 54 -> 22 us.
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
    """CSC arrays of L and U with the diagonal first (L) and last (U) in each column, the perms,
    and the dense blocks of L and of U^T (`dense_blocks`), whose entries the CSC arrays then no
    longer hold."""

    l_ptr: np.ndarray
    l_idx: np.ndarray
    l_val: np.ndarray
    u_ptr: np.ndarray
    u_idx: np.ndarray
    u_val: np.ndarray
    perm_r: np.ndarray
    perm_c: np.ndarray
    l_blocks: tuple
    u_blocks: tuple

    @property
    def entries(self) -> int:
        return stored_entries(self.arrays())

    def arrays(self) -> tuple:
        """The arrays `solve` takes, in its order."""
        return (self.l_ptr, self.l_idx, self.l_val, self.u_ptr, self.u_idx, self.u_val, self.perm_r, self.perm_c,
                *self.l_blocks, *self.u_blocks)


def stored_entries(lu: tuple) -> int:
    """Values of L + U that a solve with the arrays `lu` (Factors.arrays) reads: the CSC arrays
    and the dense blocks, with their zeros."""
    return sum(lu[k].size for k in (2, 5, 12, 17))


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
    by elements stays force-free, and with it the momentum balance of each Newton update.
    Entries that are zero stay in the pattern: an unloaded bearing's stiffness is zero at rest,
    and an ordering chosen then must still serve when it is not."""
    m = _sorted_csr(matrix)
    rows = np.repeat(np.arange(m.shape[0]), np.diff(m.indptr))
    diagonal = m.indices == rows
    extra = np.bincount(rows[dropped], weights=m.data[dropped], minlength=m.shape[0])
    m.data[diagonal] += extra[rows[diagonal]]
    keep = ~dropped
    indptr = np.concatenate([[0], np.cumsum(np.bincount(rows[keep], minlength=m.shape[0]))])
    return sp.csr_matrix((m.data[keep], m.indices[keep], indptr), shape=m.shape)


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


# A run of independent columns becomes a dense block when it has MIN_BLOCK_COLUMNS columns or more
# and at least BLOCK_DENSITY of its block L[P, J] are entries (a dense entry costs about a fifth of
# a sparse one).
MIN_BLOCK_COLUMNS = 8
BLOCK_DENSITY = 0.5


@nb.njit(**JIT)
def dense_blocks(ptr: np.ndarray, idx: np.ndarray, val: np.ndarray, min_columns: int,
                 min_density: float) -> tuple:
    """Dense blocks of a lower-triangular CSC matrix T (diagonal first in each column): greedy
    runs J = [j0, j1) of columns none of which has an entry in a row of the run (T[J, J]
    diagonal) whose rows below, P (sorted), fill at least min_density of T[P, J]. Returns
    (cols (k, 2): j0, j1; row_ptr (k + 1,); rows: the P of each block; val_ptr (k + 1,);
    val: each T[P, J] row-major) and a mask over the CSC entries that the blocks hold."""
    # Plain loops over arrays sized in advance (no lists, no slice or fancy assignment): numba
    # compiles those with formatted shape-mismatch errors, seconds of compile time.
    n, nnz = ptr.shape[0] - 1, idx.shape[0]
    mark = np.full(n, -1, dtype=np.int64)  # mark[r] = j0 of the candidate run that reaches row r
    position = np.empty(n, dtype=np.int64)
    in_block = np.zeros(nnz, dtype=np.bool_)
    cols = np.empty((n // max(min_columns, 1) + 1, 2), dtype=np.int64)
    row_ptr, val_ptr = np.zeros(cols.shape[0] + 1, dtype=np.int64), np.zeros(cols.shape[0] + 1, dtype=np.int64)
    rows = np.empty(nnz, dtype=np.int64)  # each row of a block's P holds at least one entry
    values = np.zeros(int(nnz / min_density) + 1)  # a block holds min_density of its |P| x |J| or more
    k = 0
    j0 = 0
    while j0 < n:
        entries = ptr[j0 + 1] - ptr[j0] - 1
        union = 0
        for e in range(ptr[j0] + 1, ptr[j0 + 1]):
            mark[idx[e]] = j0
            union += 1
        j1 = j0 + 1
        while j1 < n and mark[j1] != j0:  # column j1 is independent of the run so far
            new = 0
            for e in range(ptr[j1] + 1, ptr[j1 + 1]):
                if mark[idx[e]] != j0:
                    new += 1
            count = ptr[j1 + 1] - ptr[j1] - 1
            if entries + count < min_density * (union + new) * (j1 + 1 - j0):
                break
            for e in range(ptr[j1] + 1, ptr[j1 + 1]):
                mark[idx[e]] = j0
            entries += count
            union += new
            j1 += 1
        if j1 - j0 < min_columns or union == 0:
            j0 += 1
            continue
        r0, v0, m = row_ptr[k], val_ptr[k], j1 - j0
        at = 0
        for r in range(j1, n):  # the rows of a block lie below its columns
            if mark[r] == j0:
                rows[r0 + at] = r
                position[r] = at
                at += 1
        for j in range(j0, j1):
            for e in range(ptr[j] + 1, ptr[j + 1]):
                values[v0 + position[idx[e]] * m + j - j0] = val[e]
                in_block[e] = True
        cols[k, 0], cols[k, 1] = j0, j1
        row_ptr[k + 1], val_ptr[k + 1] = r0 + union, v0 + union * m
        k += 1
        j0 = j1
    return (cols[:k].copy(), row_ptr[:k + 1].copy(), rows[:row_ptr[k]].copy(), val_ptr[:k + 1].copy(),
            values[:val_ptr[k]].copy()), in_block


def _without(ptr: np.ndarray, idx: np.ndarray, val: np.ndarray, drop: np.ndarray) -> tuple:
    """The CSC arrays without the entries `drop` (a mask over them)."""
    keep = ~drop
    column = np.repeat(np.arange(ptr.size - 1), np.diff(ptr))
    counts = np.bincount(column[keep], minlength=ptr.size - 1)
    return np.concatenate([[0], np.cumsum(counts)]).astype(np.int64), idx[keep], val[keep]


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
    l_blocks, in_block = dense_blocks(l_ptr, l_idx, l_val, MIN_BLOCK_COLUMNS, BLOCK_DENSITY)
    l_ptr, l_idx, l_val = _without(l_ptr, l_idx, l_val, in_block)
    # the rows of U that do not couple to one another are the columns of U^T (lower, diagonal first)
    t_ptr, t_idx, t_val = _diagonal_ordered(lu.U.T, True)
    u_blocks, _ = dense_blocks(t_ptr, t_idx, t_val, MIN_BLOCK_COLUMNS, BLOCK_DENSITY)
    u_ptr, u_idx, u_val = _diagonal_ordered(lu.U, False)
    held = np.zeros(lu.U.shape[0], dtype=np.bool_)  # rows of U in a block: their entries right of the diagonal are
    for j0, j1 in u_blocks[0]:
        held[j0:j1] = True
    column = np.repeat(np.arange(lu.U.shape[1]), np.diff(u_ptr))
    u_ptr, u_idx, u_val = _without(u_ptr, u_idx, u_val, held[u_idx] & (u_idx != column))
    return Factors(l_ptr, l_idx, l_val, u_ptr, u_idx, u_val, lu.perm_r.astype(np.int64), perm_c, l_blocks, u_blocks)


@nb.njit(**JIT)
def solve_columns(lu: tuple, b: np.ndarray, x: np.ndarray) -> None:
    """x[:, j] = A^-1 b[:, j] for every column of b (n, k) with the factors of A (Factors.arrays)."""
    n, k = b.shape
    col, out, tmp = np.empty(n), np.empty(n), np.empty(n)
    for j in range(k):
        for i in range(n):
            col[i] = b[i, j]
        solve(lu, col, out, tmp)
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
def _subtract_products(block: np.ndarray, rows: np.ndarray, x: np.ndarray, out: np.ndarray) -> None:
    """out[rows] -= B x for the row-major dense block B (rows.size, x.size): dot products."""
    m = x.shape[0]
    for p in range(rows.shape[0]):
        total = 0.0
        row = block[p * m:(p + 1) * m]
        for i in range(m):
            total += row[i] * x[i]
        out[rows[p]] -= total


@nb.njit(**JIT)
def _subtract_transposed_products(block: np.ndarray, rows: np.ndarray, x: np.ndarray, out: np.ndarray) -> None:
    """out -= B^T x[rows] for the row-major dense block B (rows.size, out.size): axpys."""
    m = out.shape[0]
    for q in range(rows.shape[0]):
        v = x[rows[q]]
        row = block[q * m:(q + 1) * m]
        for i in range(m):
            out[i] -= row[i] * v


@nb.njit(**JIT)
def solve(lu: tuple, b: np.ndarray, x: np.ndarray, tmp: np.ndarray) -> None:
    """x = A^-1 b with the factors of A (Factors.arrays); tmp is scratch of the same length."""
    (l_ptr, l_idx, l_val, u_ptr, u_idx, u_val, perm_r, perm_c,
     lb_cols, lb_row_ptr, lb_rows, lb_val_ptr, lb_val, ub_cols, ub_row_ptr, ub_rows, ub_val_ptr, ub_val) = lu
    n = b.shape[0]
    for i in range(n):
        tmp[perm_r[i]] = b[i]
    block = 0
    j = 0
    while j < n:  # L w = y, column by column
        if block < lb_cols.shape[0] and j == lb_cols[block, 0]:
            j1 = lb_cols[block, 1]
            for i in range(j, j1):
                tmp[i] /= l_val[l_ptr[i]]
            _subtract_products(lb_val[lb_val_ptr[block]:lb_val_ptr[block + 1]],
                               lb_rows[lb_row_ptr[block]:lb_row_ptr[block + 1]], tmp[j:j1], tmp)
            block += 1
            j = j1
            continue
        tmp[j] /= l_val[l_ptr[j]]
        v = tmp[j]
        for k in range(l_ptr[j] + 1, l_ptr[j + 1]):
            tmp[l_idx[k]] -= l_val[k] * v
        j += 1
    block = ub_cols.shape[0] - 1
    j = n - 1
    while j >= 0:  # U v = w, column by column from the last
        if block >= 0 and j == ub_cols[block, 1] - 1:
            j0 = ub_cols[block, 0]
            _subtract_transposed_products(ub_val[ub_val_ptr[block]:ub_val_ptr[block + 1]],
                                          ub_rows[ub_row_ptr[block]:ub_row_ptr[block + 1]], tmp, tmp[j0:j + 1])
            for i in range(j, j0 - 1, -1):
                tmp[i] /= u_val[u_ptr[i + 1] - 1]
                v = tmp[i]
                for k in range(u_ptr[i], u_ptr[i + 1] - 1):
                    tmp[u_idx[k]] -= u_val[k] * v
            block -= 1
            j = j0 - 1
            continue
        tmp[j] /= u_val[u_ptr[j + 1] - 1]
        v = tmp[j]
        for k in range(u_ptr[j], u_ptr[j + 1] - 1):
            tmp[u_idx[k]] -= u_val[k] * v
        j -= 1
    for i in range(n):
        x[i] = tmp[perm_c[i]]
