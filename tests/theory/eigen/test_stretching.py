"""stretched_modes [thesis eq. 2.40, A.7, A.16]: free-beam limit, rigid modes, extremes."""

import mpmath
import numpy as np
import pytest
from scipy.special import roots_legendre

from theory.eigen import free_beam_wavenumbers, stretched_modes

XI, WXI = roots_legendre(200)
XI, WXI = XI * np.pi / 2, WXI * np.pi / 2


@pytest.mark.parametrize("method,rtol", [("galerkin", 1e-12), ("fem", 1e-5)])
def test_free_beam_limit(method, rtol):
    # Lambda_n = (k_n / pi)^4 at sigma_tilde = 0 [thesis eq. A.25-A.28];
    # galerkin: spectral, 1e-12; fem: drift target 1e-6 (its round-off floor is ~1e-7).
    res = stretched_modes(0.0, 5, method, rtol=1e-12 if method == "galerkin" else 1e-6)
    exact = (free_beam_wavenumbers(5) / np.pi) ** 4
    np.testing.assert_allclose(res.eigenvalues, exact, rtol=rtol)
    np.testing.assert_allclose(res.rigid_eigenvalues, [0.0, 0.0], atol=1e-6)


def test_galerkin_does_not_degrade_up_to_N_200():
    exact = (free_beam_wavenumbers(4) / np.pi) ** 4
    for n in (40, 100, 200):
        res = stretched_modes(0.0, 4, resolution=n)
        # 1e-12: well-conditioned basis; round-off must not grow with N
        np.testing.assert_allclose(res.eigenvalues, exact, rtol=1e-12)


def _series_det(lam, sigma, n_terms=400):
    """Even solution of W'''' = sigma[(pi^2/4 - xi^2) W']' + Lambda W by Taylor series at
    30 digits; returns the free-end determinant at xi = pi/2 (mpmath shooting)."""
    half = mpmath.pi / 2
    cols = []
    for start in ((1, 0, 0, 0), (0, 0, 1, 0)):
        a = [mpmath.mpf(0)] * (n_terms + 4)
        a[0], a[2] = mpmath.mpf(start[0]), mpmath.mpf(start[2]) / 2
        for k in range(n_terms):
            rhs = sigma * ((mpmath.pi**2 / 4) * (k + 2) * (k + 1) * a[k + 2]
                           - k * (k - 1) * a[k] - 2 * k * a[k]) + lam * a[k]
            a[k + 4] = rhs / ((k + 4) * (k + 3) * (k + 2) * (k + 1))
        d2 = sum(k * (k - 1) * a[k] * half ** (k - 2) for k in range(2, n_terms + 4))
        d3 = sum(k * (k - 1) * (k - 2) * a[k] * half ** (k - 3) for k in range(3, n_terms + 4))
        cols.append((d2, d3))
    return cols[0][0] * cols[1][1] - cols[0][1] * cols[1][0]


def test_first_eigenvalue_sigma_one_against_mpmath_shooting():
    with mpmath.workdps(30):
        ref = mpmath.findroot(lambda lam: _series_det(lam, mpmath.mpf(1)), 11.23)
    res = stretched_modes(1.0, 1)
    # 1e-12: Galerkin converged to drift < 1e-10 (reported errors ~1e-14)
    assert res.eigenvalues[0] == pytest.approx(float(ref), rel=1e-12)


@pytest.mark.parametrize("sigma", [0.0, 1e-8, 1.0, 100.0, 1e4])
def test_extremes_galerkin_matches_fem(sigma):
    gal = stretched_modes(sigma, 4)
    fem = stretched_modes(sigma, 4, "fem", rtol=1e-7)
    assert gal.converged and fem.converged
    # 2e-6: fem drift tolerance 1e-7 times the O(h^4) error constant of the first levels
    np.testing.assert_allclose(gal.eigenvalues, fem.eigenvalues, rtol=2e-6)
    expected_rigid = [0.0, 2 * sigma] if sigma > 0 else [0.0, 0.0]
    # rigid: W = 1 (0) and W = xi (2 sigma) exactly
    np.testing.assert_allclose(np.sort(gal.rigid_eigenvalues), expected_rigid,
                               rtol=1e-10, atol=1e-10)
    assert np.all(np.diff(gal.eigenvalues) > 0)


def test_large_tension_legendre_limit():
    sig = 1e4
    res = stretched_modes(sig, 4)
    n = np.arange(1, 5)
    ratio = res.eigenvalues / (sig * (n + 1) * (n + 2))
    # Lambda_n ~ sigma (n+1)(n+2) [Legendre operator]; the bending correction grows like
    # n^4 / (sigma n^2): measured 1.2e-4 (n=1) ... 5e-3 (n=4) at sigma = 1e4
    assert ratio[0] == pytest.approx(1.0, rel=3e-4)
    np.testing.assert_allclose(ratio, 1.0, rtol=1e-2)
    assert np.all(np.diff(ratio) > 0)
    smaller = stretched_modes(1e3, 1).eigenvalues[0] / 6e3
    assert smaller - 1 > ratio[0] - 1 > 0


def test_normalization_orthogonality_and_boundary_conditions():
    res = stretched_modes(100.0, 4)
    W = res.modes(XI)
    gram = (W * WXI[:, None]).T @ W / np.pi
    # (1/pi) int W_m W_n = delta_mn [thesis eq. A.16]; quadrature exact to round-off
    np.testing.assert_allclose(gram, np.eye(4), atol=1e-10)
    ends = np.array([-np.pi / 2, np.pi / 2])
    for d in (2, 3):
        scale = np.abs(res.modes(XI, d)).max()
        # natural BCs are satisfied only as N -> infinity; spectrally small here
        assert np.abs(res.modes(ends, d)).max() < 1e-6 * scale


def test_validation():
    with pytest.raises(ValueError, match="sigma_tilde"):
        stretched_modes(-1.0, 3)
    with pytest.raises(ValueError, match="n_modes"):
        stretched_modes(1.0, 0)
    with pytest.raises(ValueError, match="method"):
        stretched_modes(1.0, 3, method="spectral")
