"""Tests for solvers.filament.banded: LAPACK band and tridiagonal LU factorizations."""

import numpy as np
import pytest
import scipy.linalg as sla

from solvers.errors import SolverError
from solvers.filament.banded import BandedLU, TridiagonalLU


def random_band(rng, n, kl, ku, dominance=2.0):
    """A dense diagonally dominant band matrix (|a_ii| >= dominance * off-diagonal row sum)."""
    A = np.zeros((n, n))
    for i in range(n):
        for j in range(max(0, i - kl), min(n, i + ku + 1)):
            A[i, j] = rng.uniform(-1.0, 1.0)
        off = np.abs(A[i]).sum() - abs(A[i, i])
        A[i, i] = np.sign(A[i, i] or 1.0) * (dominance * off + 1.0)
    return A


def lapack_band_storage(A, kl, ku):
    """General-band storage with kl workspace rows: A[i, j] at ab[kl + ku + i - j, j]."""
    n = A.shape[0]
    ab = np.zeros((2 * kl + ku + 1, n))
    for i in range(n):
        for j in range(max(0, i - kl), min(n, i + ku + 1)):
            ab[kl + ku + i - j, j] = A[i, j]
    return ab


@pytest.mark.parametrize("kl, ku", [(1, 1), (2, 3), (8, 8), (0, 2)])
def test_banded_lu_matches_scipy_and_numpy(rng, kl, ku):
    # References: scipy.linalg.solve_banded (its own storage, the bottom 2 kl + ku + 1 - kl
    # rows of ours) and numpy.linalg.solve on the dense matrix. Diagonally dominant:
    # cond <~ 3, so the three agree to ~1e-15; atol 1e-12.
    n = 30
    A = random_band(rng, n, kl, ku)
    b = rng.standard_normal(n)
    B = rng.standard_normal((n, 4))
    ab = lapack_band_storage(A, kl, ku)
    scipy_ab = ab[kl:].copy()
    lu = BandedLU(ab.copy(), kl, ku)
    np.testing.assert_allclose(lu.solve(b), np.linalg.solve(A, b), rtol=0, atol=1e-12)
    np.testing.assert_allclose(lu.solve(b), sla.solve_banded((kl, ku), scipy_ab, b), rtol=0,
                               atol=1e-12)
    # Several right-hand sides at once; and the factors are reusable (factor once).
    np.testing.assert_allclose(lu.solve(B), np.linalg.solve(A, B), rtol=0, atol=1e-12)
    np.testing.assert_allclose(lu.solve(2.0 * b), 2.0 * np.linalg.solve(A, b), rtol=0,
                               atol=1e-12)


def test_banded_lu_pivots_when_needed(rng):
    # Not diagonally dominant: a zero diagonal entry needs partial pivoting (dgbtrf uses the
    # kl workspace rows). Reference: numpy.linalg.solve, atol 1e-10 (cond ~ 1e2).
    n, kl, ku = 12, 2, 2
    A = random_band(rng, n, kl, ku, dominance=0.0)
    A[0, 0] = 0.0
    A[5, 5] = 0.0
    b = rng.standard_normal(n)
    lu = BandedLU(lapack_band_storage(A, kl, ku), kl, ku)
    np.testing.assert_allclose(lu.solve(b), np.linalg.solve(A, b), rtol=0,
                               atol=1e-10 * np.linalg.cond(A))


def test_banded_lu_singular_raises_solver_error():
    # A zero column is exactly singular: dgbtrf reports info > 0.
    n, kl, ku = 10, 2, 1
    A = random_band(np.random.default_rng(0), n, kl, ku)
    A[:, 4] = 0.0
    with pytest.raises(SolverError) as info:
        BandedLU(lapack_band_storage(A, kl, ku), kl, ku)
    assert info.value.diagnostic == "banded solve"


def test_tridiagonal_lu_matches_numpy(rng):
    # Reference: numpy.linalg.solve on the dense tridiagonal matrix; diagonally dominant,
    # atol 1e-12. Also a non-dominant (pivoting) case, atol 1e-10 * cond.
    n = 25
    lower, upper = rng.uniform(-1, 1, n - 1), rng.uniform(-1, 1, n - 1)
    for diag in (rng.uniform(2.5, 4.0, n), rng.uniform(-0.5, 0.5, n)):
        A = np.diag(diag) + np.diag(lower, -1) + np.diag(upper, 1)
        b = rng.standard_normal(n)
        lu = TridiagonalLU(lower.copy(), diag.copy(), upper.copy())
        np.testing.assert_allclose(lu.solve(b), np.linalg.solve(A, b), rtol=0,
                                   atol=1e-12 * np.linalg.cond(A))


def test_tridiagonal_lu_singular_raises_solver_error():
    # [[1, 1], [1, 1]] plus a decoupled 1: exactly singular, dgttrf info > 0.
    with pytest.raises(SolverError) as info:
        TridiagonalLU(np.array([1.0, 0.0]), np.array([1.0, 1.0, 1.0]), np.array([1.0, 0.0]))
    assert info.value.diagnostic == "tension equation"
    with pytest.raises(SolverError):
        TridiagonalLU(np.zeros(4), np.zeros(5), np.zeros(4))
