"""buckling_thresholds [thesis eq. 2.46]: thesis values, parity, mpmath shooting, methods."""

import mpmath
import numpy as np
import pytest
from scipy.special import roots_legendre

from theory.eigen import buckling_modes, buckling_thresholds
from theory.eigen.benchmark import eigenvalues_at
from theory.eigen.buckling import buckling_problem
from theory.parameters import Slenderness


def _series_det(mu, epsilon, n_terms=300):
    """Even solution of lambda1 phi'''' = mu L[phi] by Taylor series about s = 0 (exact
    recurrence at 30 digits); free-end determinant at s = 1/2 (mpmath shooting)."""
    sl = Slenderness(epsilon)
    lam1, lam2 = mpmath.mpf(sl.lambda1), mpmath.mpf(sl.lambda2)
    r = lam1 / (lam1 + lam2)
    half = mpmath.mpf(1) / 2
    cols = []
    for start in ((1, 0), (0, 1)):
        a = [mpmath.mpf(0)] * (n_terms + 4)
        a[0], a[2] = mpmath.mpf(start[0]), mpmath.mpf(start[1]) / 2
        for k in range(n_terms):
            Lk = a[k] + k * a[k] + r / 2 * (k * (k - 1) * a[k] - (k + 2) * (k + 1) * a[k + 2] / 4)
            a[k + 4] = mu * Lk / (lam1 * (k + 4) * (k + 3) * (k + 2) * (k + 1))
        d2 = sum(k * (k - 1) * a[k] * half ** (k - 2) for k in range(2, n_terms + 4))
        d3 = sum(k * (k - 1) * (k - 2) * a[k] * half ** (k - 3) for k in range(3, n_terms + 4))
        cols.append((d2, d3))
    return cols[0][0] * cols[1][1] - cols[0][1] * cols[1][0]


def test_first_threshold_against_mpmath_shooting():
    with mpmath.workdps(30):
        ref = mpmath.findroot(lambda mu: _series_det(mu, 0.01), 1478)
    # 1e-12: Galerkin at rtol 1e-10 reports drift ~1e-14
    assert buckling_thresholds(0.01, 1)[0] == pytest.approx(float(ref), rel=1e-12)


def test_thesis_values():
    mu = buckling_thresholds(0.01)
    # Young & Shelley 2007 quoted in thesis sect. 2.6.2 / fig. 2.15: 1478, ~7000, ~17000
    assert mu[0] == pytest.approx(1478, rel=1e-3)
    np.testing.assert_allclose(mu[1:], [7000, 17000], rtol=1e-2)


def test_parity_normalization_and_rigid_modes():
    res = buckling_modes(0.01, 3)
    s, w = roots_legendre(100)
    s, w = s / 2, w / 2
    for n in range(3):
        phi = res.mode(n, s)
        assert np.sum(w * phi**2) == pytest.approx(1.0, rel=1e-12)  # int phi^2 ds = 1
        parity = 1 if n % 2 == 0 else -1  # C shape (even), S shape (odd), W shape (even)
        np.testing.assert_allclose(res.mode(n, -s), parity * phi, atol=1e-10)
    assert res.mode(0, 0.0) > 0 and res.mode(1, 0.0, derivative=1) > 0
    np.testing.assert_allclose(res.rigid_eigenvalues, [0.0, 0.0], atol=1e-9)


def test_cross_methods():
    gal = buckling_thresholds(0.01)
    fem = buckling_thresholds(0.01, method="fem", rtol=1e-7)
    # fem: drift 1e-7 (its round-off floor is ~1e-7) with O(h^4) convergence
    np.testing.assert_allclose(fem, gal, rtol=3e-7)
    problem = buckling_problem(0.01)
    fd1, fd2 = (eigenvalues_at(problem, "fd", n, 3, shift=8000.0) for n in (256, 512))
    # Richardson on O(h^2) FD: residual O(h^4) ~ 1e-7 at N = 512 (benchmark table)
    np.testing.assert_allclose((4 * fd2 - fd1) / 3, gal, rtol=3e-7)


@pytest.mark.parametrize("epsilon", [1e-6, 0.01, 0.1])
def test_epsilon_extremes(epsilon):
    res = buckling_modes(epsilon, 3)
    assert res.converged and np.all(res.errors < 1e-10)
    assert np.all(np.diff(res.eigenvalues) > 0) and res.eigenvalues[0] > 0
    fem = buckling_thresholds(epsilon, 3, method="fem", rtol=1e-7)
    np.testing.assert_allclose(fem, res.eigenvalues, rtol=3e-7)  # as in test_cross_methods


def test_validation():
    with pytest.raises(ValueError, match="epsilon"):
        buckling_thresholds(0.7)
    with pytest.raises(ValueError, match="rtol"):
        buckling_thresholds(0.01, rtol=0.0)
    with pytest.raises(ValueError, match="method"):
        buckling_thresholds(0.01, method="chebyshev")
