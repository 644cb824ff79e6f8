"""The sparse LU of the iteration matrix: compiled triangular solves and the sparsified matrix."""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from modelkit.solve.sparse_lu import (column_update, factor, lumped, smallest_entries, solve, solve_columns,
                                      sparsest_ordering)


def sparsified(matrix: sp.spmatrix, tolerance: float) -> sp.csr_matrix:
    """The matrix without its smallest entries within the row budget, as the integrator factors it."""
    return lumped(matrix, smallest_entries(matrix, tolerance))


def _matrix(seed: int = 3, n: int = 80) -> sp.csr_matrix:
    rng = np.random.default_rng(seed)
    off = sp.random(n, n, density=0.25, random_state=seed, format="csr", data_rvs=lambda k: rng.normal(size=k))
    return (off + sp.diags(rng.uniform(5.0, 10.0, n))).tocsr()


def test_solve_with_the_factors_matches_a_dense_solve() -> None:
    a = _matrix()
    b = np.random.default_rng(0).normal(size=a.shape[0])
    x, tmp = np.zeros_like(b), np.zeros_like(b)
    solve(factor(a).arrays(), b, x, tmp)
    assert np.allclose(x, np.linalg.solve(a.toarray(), b), rtol=1e-12, atol=1e-12)


def _block_arrow(seed: int = 7, modes: int = 40, interface: int = 12, rigid: int = 30) -> sp.csr_matrix:
    """A matrix shaped like the sparsified iteration matrix of a model with two flexible bodies:
    per body `modes` unknowns that couple only to themselves (diagonal) and, in both directions,
    to most of `interface` unknowns of their own among `rigid` ones that couple sparsely; the
    unknowns in a shuffled order."""
    rng = np.random.default_rng(seed)
    n = rigid + 2 * modes
    a = np.zeros((n, n))
    a[:rigid, :rigid] = sp.random(rigid, rigid, density=0.2, random_state=seed).toarray()
    for body in range(2):
        m = slice(rigid + body * modes, rigid + (body + 1) * modes)
        ports = rng.choice(rigid, interface, replace=False)
        coupling = rng.normal(size=(modes, interface)) * (rng.uniform(size=(modes, interface)) < 0.9)
        a[m, ports] = coupling
        a[ports, m] = coupling.T * 0.5
    a += np.diag(rng.uniform(5.0, 10.0, n) + np.abs(a).sum(axis=1))
    order = rng.permutation(n)
    return sp.csr_matrix(a[np.ix_(order, order)])


def test_dense_blocks_of_independent_columns_solve_as_the_sparse_factors() -> None:
    # With the integrator's ordering the modal unknowns of each body are eliminated first and
    # become dense blocks of L and of U; the solve with the blocks must equal a dense solve.
    a = _block_arrow()
    factors = factor(a, sparsest_ordering(a))
    lu = factors.arrays()
    assert factors.l_blocks[0].shape[0] >= 2 and factors.u_blocks[0].shape[0] >= 2
    assert factors.l_blocks[4].size > factors.l_val.size  # most of L in the blocks
    b = np.random.default_rng(4).normal(size=a.shape[0])
    x, tmp = np.zeros_like(b), np.zeros_like(b)
    solve(lu, b, x, tmp)
    assert np.allclose(x, np.linalg.solve(a.toarray(), b), rtol=1e-12, atol=1e-13)


def test_factors_with_an_earlier_column_permutation_solve_the_new_matrix() -> None:
    # The integrator orders the columns once per run and factors later matrices (other values,
    # same pattern) with that permutation: the solve must stay exact and the fill the same.
    a = _matrix()
    first = factor(a, "MMD_AT_PLUS_A")
    b = a.toarray() * 1.5 + np.diag(np.linspace(1.0, 2.0, a.shape[0]))
    again = factor(sp.csr_matrix(b), first.perm_c)
    assert again.entries == first.entries
    rhs = np.random.default_rng(1).normal(size=a.shape[0])
    x, tmp = np.zeros_like(rhs), np.zeros_like(rhs)
    solve(again.arrays(), rhs, x, tmp)
    assert np.allclose(x, np.linalg.solve(b, rhs), rtol=1e-12, atol=1e-12)


def test_sparsified_drops_the_smallest_entries_within_the_row_budget() -> None:
    a, tol = _matrix(), 0.2
    s = sparsified(a, tol)
    dense, kept = a.toarray(), s.toarray()
    dropped = sp.csr_matrix(np.where(kept == 0.0, dense, 0.0))
    assert np.allclose(kept.sum(axis=1), dense.sum(axis=1), rtol=0, atol=1e-12)  # row sums kept (A 1)
    assert s.nnz < a.nnz
    budget = tol * np.abs(np.diag(dense))
    assert np.all(np.abs(dropped).sum(axis=1).A1 <= budget + 1e-12)
    for i in range(a.shape[0]):
        off = [j for j in range(a.shape[0]) if j != i and dense[i, j] != 0.0]
        assert abs(kept[i, i] - dense[i, i] - sum(dense[i, j] for j in off if kept[i, j] == 0.0)) < 1e-12
        dropped_row = [abs(dense[i, j]) for j in off if kept[i, j] == 0.0]
        kept_row = [abs(dense[i, j]) for j in off if kept[i, j] != 0.0]
        if kept_row and dropped_row:
            assert max(dropped_row) <= min(kept_row)  # the smallest go first
        if kept_row:  # maximal: the next smallest entry would overrun the budget
            assert sum(dropped_row) + min(kept_row) > budget[i]


def test_modified_newton_with_the_sparsified_matrix_converges_to_the_exact_solution() -> None:
    # The dropped part dA is bounded row-wise by tol |a_ii|, so the iteration
    # x <- x - A~^-1 (A x - b) contracts at about tol for a diagonally dominant A.
    a = _matrix(seed=5)
    b = np.ones(a.shape[0])
    factors = factor(sparsified(a, 1e-2)).arrays()
    x, dx, tmp = np.zeros_like(b), np.zeros_like(b), np.zeros_like(b)
    norms = []
    for _ in range(6):
        residual = a @ x - b
        norms.append(np.linalg.norm(residual))
        solve(factors, residual, dx, tmp)
        x -= dx
    assert np.allclose(x, np.linalg.solve(a.toarray(), b), rtol=1e-10)
    assert norms[2] / norms[1] < 0.05  # contraction near the drop tolerance, far below 1


def test_entries_outside_the_eligible_rows_and_columns_are_kept() -> None:
    # The integrator drops only couplings among modal coordinates: every entry of a row or a
    # column that is not eligible stays, and among the eligible ones the row budget still holds.
    a, tol = _matrix(seed=11), 0.5
    eligible = np.zeros(a.shape[0], dtype=bool)
    eligible[20:60] = True
    s = lumped(a, smallest_entries(a, tol, eligible)).toarray()
    dense = a.toarray()
    gone = (s == 0.0) & (dense != 0.0)
    assert gone.any()
    rows, cols = np.nonzero(gone)
    assert eligible[rows].all() and eligible[cols].all()
    assert np.array_equal(s[~eligible], dense[~eligible]) and np.array_equal(s[:, ~eligible], dense[:, ~eligible])
    dropped = np.where(gone, np.abs(dense), 0.0).sum(axis=1)
    assert np.all(dropped <= tol * np.abs(np.diag(dense)) + 1e-12)
    # the same tolerance without the restriction drops more
    assert smallest_entries(a, tol).sum() > smallest_entries(a, tol, eligible).sum()


def test_column_update_solves_the_matrix_with_the_new_columns() -> None:
    # Woodbury (e.g. Golub & Van Loan, Matrix Computations, 4th ed., 2.1.4): with the factors of
    # A, Z = A^-1 dU and (I + E^T Z)^-1, x = A^-1 b becomes (A + dU E^T)^-1 b, A with k columns
    # replaced; against a dense solve of the updated matrix.
    a = _matrix(seed=21)
    n = a.shape[0]
    rng = np.random.default_rng(2)
    cols = np.array([3, 17, 18, 40, 61], dtype=np.int64)
    new_cols = a.toarray()[:, cols] + rng.normal(scale=2.0, size=(n, cols.size))
    updated = a.toarray()
    updated[:, cols] = new_cols
    factors = factor(a).arrays()
    change = np.ascontiguousarray(new_cols - a.toarray()[:, cols])
    z = np.zeros_like(change)
    solve_columns(factors, change, z)
    capacitance_inv = np.linalg.inv(np.eye(cols.size) + z[cols, :])
    b = rng.normal(size=n)
    x, tmp = np.zeros(n), np.zeros(n)
    solve(factors, b, x, tmp)
    column_update(cols, z, capacitance_inv, x, np.zeros(cols.size), np.zeros(cols.size))
    assert np.allclose(x, np.linalg.solve(updated, b), rtol=1e-10, atol=1e-12)
    assert not np.allclose(np.linalg.solve(a.toarray(), b), np.linalg.solve(updated, b), rtol=1e-3)
