"""Convergence orders of the three discretizations (fitted log-log slopes) and the solver."""

import numpy as np
import pytest

from theory.eigen import (
    DISCRETIZATIONS,
    EigenProblem,
    Operator,
    free_beam_wavenumbers,
    solve,
    stretching_problem,
)
from theory.eigen.benchmark import compare_methods, eigenvalues_at, error_table


def _slope(rows):
    n = np.array([r.n for r in rows], dtype=float)
    e = np.array([r.error for r in rows])
    return -np.polyfit(np.log(n), np.log(e), 1)[0]


def test_fd_order_two():
    rows = error_table("fd", [32, 64, 128, 256])
    assert _slope(rows) == pytest.approx(2.0, abs=0.1)  # second-order stencils


def test_fem_order_four():
    rows = error_table("fem", [8, 16, 32, 64])
    assert _slope(rows) == pytest.approx(4.0, abs=0.3)  # cubic Hermite: O(h^4) eigenvalues


def test_galerkin_spectral_and_stable():
    rows = error_table("galerkin", [12, 16, 20, 24, 48, 100, 200])
    errors = [r.error for r in rows]
    assert errors[0] > 1e-5 and errors[2] < 1e-9  # geometric: 1e-4 -> 5e-11 in 8 modes
    assert max(errors[3:]) < 1e-13  # and stays at round-off up to N = 200


@pytest.mark.parametrize("method", sorted(DISCRETIZATIONS))
def test_every_registered_discretization_free_beam(method):
    # W'''' = Lambda W, free ends: Lambda_n = (k_n / pi)^4 [thesis eq. A.28]
    exact = (free_beam_wavenumbers(3) / np.pi) ** 4
    lam = eigenvalues_at(stretching_problem(0.0), method, 200, 3, shift=40.0)
    tol = {"galerkin": 1e-12, "fem": 5e-8, "fd": 1e-3}[method]  # spectral / h^4 / h^2
    np.testing.assert_allclose(lam, exact, rtol=tol)


def test_generic_problem_with_variable_bending():
    # ((1 + s) u'')'' = lam u on [0, 1]: galerkin and fem agree (independent assembly)
    p = EigenProblem(Operator(bending=lambda s: 1.0 + s), Operator(mass=1.0), (0.0, 1.0),
                     hermitian=True, degree=1, scale=500.0)
    gal, fem = solve(p, 3, "galerkin"), solve(p, 3, "fem", rtol=1e-7)
    np.testing.assert_allclose(fem.eigenvalues, gal.eigenvalues, rtol=1e-6)
    fd = solve(p, 3, "fd", resolution=400)
    np.testing.assert_allclose(fd.eigenvalues, gal.eigenvalues, rtol=1e-4)  # h^2 ~ 6e-6 C


def test_benchmark_targets():
    out = compare_methods(repeats=3, fd_resolutions=(128, 256, 512),
                          fem_resolutions=(16, 32), galerkin_resolutions=(24,))
    assert out.galerkin.error < 1e-10
    assert out.galerkin.time < 0.05  # target 20 ms; slack for a loaded CI machine
    assert out.speedup_vs_fd_extrapolated > 100


def test_solver_validation():
    p = stretching_problem(1.0)
    with pytest.raises(ValueError, match="resolution"):
        solve(p, 2, resolution=2)
    with pytest.raises(ValueError, match="drift_tol"):
        solve(p, 2, drift_tol=-1.0)
    res = solve(p, 2)
    with pytest.raises(ValueError, match="mode index"):
        res.mode(5, 0.0)
    with pytest.raises(ValueError, match="derivative"):
        res.mode(0, 0.0, derivative=5)
