"""Tests for solvers.filament.krylov.gmres (left-preconditioned restarted GMRES)."""

import numpy as np
import pytest

from solvers.errors import SolverError
from solvers.filament.krylov import gmres


def well_conditioned(rng, n=60):
    """Diagonal in [1, 2] plus a random perturbation of norm ~0.6: cond(A) ~ 10."""
    return np.diag(rng.uniform(1.0, 2.0, n)) + 0.3 * rng.standard_normal((n, n)) / np.sqrt(n)


def test_gmres_jacobi_preconditioned_matches_numpy_solve(rng):
    # Reference: numpy.linalg.solve (LAPACK gesv, backward stable). rtol = 1e-12 on the
    # preconditioned residual and cond ~ 10 give a forward error <~ 1e-11: atol 1e-10.
    A = well_conditioned(rng)
    b = rng.standard_normal(60)
    d = np.diag(A).copy()
    x = gmres(lambda v: A @ v, lambda r: r / d, b, np.zeros(60), 1e-12, "test")
    np.testing.assert_allclose(x, np.linalg.solve(A, b), rtol=0, atol=1e-10)


def test_gmres_exact_preconditioner_and_guess(rng):
    # With M = A (exact inverse) GMRES converges in one iteration; a nonzero initial guess
    # must not change the answer. Reference: numpy.linalg.solve, atol 1e-10.
    A = well_conditioned(rng, 40)
    b = rng.standard_normal(40)
    Ainv = np.linalg.inv(A)
    calls = []

    def apply(v):
        calls.append(1)
        return A @ v

    x = gmres(apply, lambda r: Ainv @ r, b, rng.standard_normal(40), 1e-12, "test")
    np.testing.assert_allclose(x, np.linalg.solve(A, b), rtol=0, atol=1e-10)
    # initial residual, <= 2 Arnoldi steps, the final residual: a handful of products.
    assert len(calls) <= 5


def test_gmres_nonsymmetric_with_restarts(rng):
    # A nonsymmetric system that needs several restarts of length 5 (unpreconditioned).
    # Reference: numpy.linalg.solve, atol 1e-9 (cond ~ 10, rtol 1e-12).
    A = well_conditioned(rng, 50) + np.triu(0.05 * rng.standard_normal((50, 50)), 1)
    b = rng.standard_normal(50)
    x = gmres(lambda v: A @ v, lambda r: r, b, np.zeros(50), 1e-12, "test", restart=5,
              max_restarts=200)
    np.testing.assert_allclose(x, np.linalg.solve(A, b), rtol=0, atol=1e-9)


def test_gmres_residual_meets_rtol(rng):
    # The documented stopping rule: ||M^-1 (b - A x)|| <= rtol ||M^-1 b|| (checked directly).
    A = well_conditioned(rng)
    b = rng.standard_normal(60)
    d = np.diag(A).copy()
    for rtol in (1e-4, 1e-8):
        x = gmres(lambda v: A @ v, lambda r: r / d, b, np.zeros(60), rtol, "test")
        assert np.linalg.norm((b - A @ x) / d) <= rtol * np.linalg.norm(b / d)


def test_gmres_raises_solver_error_when_it_cannot_converge(rng):
    # A random Gaussian matrix (eigenvalues fill a disc around 0) is hard for GMRES(1):
    # one restart of one iteration cannot reach rtol 1e-12, nor the sqrt(rtol) floor.
    A = rng.standard_normal((60, 60))
    b = rng.standard_normal(60)
    with pytest.raises(SolverError) as info:
        gmres(lambda v: A @ v, lambda r: r, b, np.zeros(60), 1e-12, "hard system",
              restart=1, max_restarts=1)
    assert info.value.diagnostic == "hard system"
    assert "did not converge in the hard system" in str(info.value)


def test_gmres_zero_rhs_returns_zeros(rng):
    # b = 0 from a zero guess: the solution is x = 0 exactly (no iteration needed).
    A = well_conditioned(rng, 20)
    x = gmres(lambda v: A @ v, lambda r: r, np.zeros(20), np.zeros(20), 1e-10, "test")
    np.testing.assert_array_equal(x, np.zeros(20))


def test_gmres_zero_rhs_from_nonzero_guess_returns_zeros(rng):
    A = well_conditioned(rng, 20)
    x = gmres(lambda v: A @ v, lambda r: r, np.zeros(20), np.ones(20), 1e-10, "test")
    # The exact solution is 0; anything at rounding level of the guess is acceptable.
    assert np.max(np.abs(x)) <= 1e-10
