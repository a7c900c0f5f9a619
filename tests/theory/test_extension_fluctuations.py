"""Tests for the thermal fluctuations of a stretched filament in theory.extension
[thesis 2.6.1, appendix A]: biharmonic modes, the closed-form variance at sigma_tilde = 0."""

import functools

import mpmath as mp
import numpy as np
import pytest
import sympy as sp

from theory import extension as ext

X = np.linspace(-0.5, 0.5, 21)


@functools.cache
def sympy_green_diagonal():
    """G(y, y) of d^4 G/dx^4 = delta(x - y) - 1 - 12 x y, free ends, G orthogonal to 1, x.

    Solved piecewise (x < y, x > y) with continuity of G, G', G'' and unit jump of G''' at y.
    """
    x, y = sp.symbols("x y", real=True)
    h = sp.Rational(1, 2)
    particular = -x**4 / 24 - y * x**5 / 10
    left_c, right_c = sp.symbols("l0:4"), sp.symbols("r0:4")
    left = particular + sum(c * x**i for i, c in enumerate(left_c))
    right = particular + sum(c * x**i for i, c in enumerate(right_c))
    eqs = [left.diff(x, 2).subs(x, -h), left.diff(x, 3).subs(x, -h),
           right.diff(x, 2).subs(x, h), right.diff(x, 3).subs(x, h)]
    eqs += [(right - left).diff(x, d).subs(x, y) for d in range(3)]
    eqs.append((right - left).diff(x, 3).subs(x, y) - 1)
    for weight in (1, x):
        eqs.append(sp.integrate(weight * left, (x, -h, y)) + sp.integrate(weight * right,
                                                                            (x, y, h)))
    sol = sp.solve(eqs, list(left_c) + list(right_c), dict=True)[0]
    return sp.lambdify(y, sp.expand(left.subs(sol).subs(x, y)), "mpmath")


def test_biharmonic_variance_is_the_green_function_diagonal():
    # Reference: the sympy Green's function above (exact rationals), evaluated in mpmath.
    ref = sympy_green_diagonal()
    expected = [float(ref(mp.mpf(float(xi)))) for xi in X]
    np.testing.assert_allclose(ext.biharmonic_variance(X), expected, rtol=1e-14, atol=0)
    assert ext.biharmonic_variance(0.5) == pytest.approx(1 / 105, rel=1e-15)


def test_biharmonic_modes_are_normalized_free_free_eigenfunctions():
    # Reference: mpmath quadrature (30 digits) of W^2 and exact derivatives of the
    # closed form; rtol 1e-12 (float evaluation of cos/cosh ratios).
    for n in (1, 2, 3, 8, 41):
        norm = mp.quad(lambda t, n=n: mp.mpf(float(ext.biharmonic_mode(n, float(t))))**2,
                       np.linspace(-0.5, 0.5, 2 * n + 3).tolist())
        assert float(norm) == pytest.approx(1.0, rel=1e-10)
        assert ext.biharmonic_mode(n, 0.5) == pytest.approx(2.0, rel=1e-12)
        assert ext.biharmonic_mode(n, -0.5) == pytest.approx(2.0 * (-1) ** (n + 1), rel=1e-12)
    # Orthogonality of two modes of the same parity.
    ortho = mp.quad(lambda t: ext.biharmonic_mode(1, float(t)) * ext.biharmonic_mode(3, float(t)),
                    [-0.5, 0, 0.5])
    assert abs(float(ortho)) < 1e-12


def test_biharmonic_modes_at_large_n_do_not_overflow():
    w = ext.biharmonic_mode(5000, X)
    assert np.all(np.isfinite(w)) and np.max(np.abs(w)) <= 2.0 + 1e-9


def test_biharmonic_eigenvalues_grow_like_n_plus_half_to_the_fourth():
    # Reference: thesis A.3, Lambda_n ~ (n + 1/2)^4; k_1 = 4.7300407448627 (A.28).
    assert ext.biharmonic_eigenvalue(1) == pytest.approx((4.730040744862704 / np.pi) ** 4,
                                                         rel=1e-14)
    n = np.array([10, 100, 1000])
    np.testing.assert_allclose(ext.biharmonic_eigenvalue(n), (n + 0.5) ** 4, rtol=1e-12)


def test_mode_sum_converges_to_the_closed_form():
    # The thesis's 1000-term sum, pi^-4 sum W_n^2 / Lambda_n, against G(x, x): the tail
    # is O(n^-3), so 1000 terms agree to ~1e-9 relative.
    n = np.arange(1, 1001)
    W = ext.biharmonic_mode(n[:, None], X[None, :])
    total = np.sum(W**2 / ext.biharmonic_eigenvalue(n)[:, None], axis=0) / np.pi**4
    np.testing.assert_allclose(total, ext.biharmonic_variance(X), rtol=1e-8)


@pytest.mark.parametrize("call, name", [
    (lambda: ext.biharmonic_mode(0, 0.0), "n"),
    (lambda: ext.biharmonic_mode(1, 0.7), "x"),
    (lambda: ext.biharmonic_variance(np.nan), "x"),
    (lambda: ext.biharmonic_eigenvalue(1.5), "n"),
])
def test_bad_input_names_the_parameter(call, name):
    with pytest.raises(ValueError, match=name):
        call()


def test_fluctuation_variance_at_zero_strain_is_the_closed_form():
    # Reference: the sympy Green's function (biharmonic_variance); the Galerkin kernel
    # converges as N^-3 and is Richardson-extrapolated: 3e-11 absolute at N = 256.
    x = np.linspace(-0.5, 0.5, 41)
    out = ext.fluctuation_variance(x, 0.0, 10.0, full_output=True)
    exact = ext.biharmonic_variance(x) / 10.0
    np.testing.assert_allclose(out.variance, exact, rtol=1e-7)
    assert np.all(np.abs(out.variance - exact) <= out.error + 1e-12 * exact)
    assert ext.end_variance(0.0, 1.0) == pytest.approx(1 / 105, rel=1e-10)


@pytest.mark.parametrize("n_modes", [10, 100, pytest.param(1000, marks=pytest.mark.slow)])
def test_truncated_mode_sum_and_its_error_estimate(n_modes):
    # The thesis's truncated sum (1000 terms) against the closed form: the estimate
    # (truncation + discretization) must bound the actual error.
    x = np.linspace(-0.5, 0.5, 21)
    out = ext.fluctuation_variance(x, 0.0, 1.0, n_modes=n_modes,
                                   resolution=max(256, 2 * n_modes), full_output=True)
    exact = ext.biharmonic_variance(x)
    assert np.all(np.abs(out.variance - exact) <= 1.01 * out.error + 1e-13)
    assert np.max(np.abs(out.variance - exact)) < 0.3 * n_modes ** -3.0


@pytest.mark.parametrize("sigma_tilde", [1.0, 100.0])
def test_fluctuation_variance_matches_an_fem_mode_sum(sigma_tilde):
    # Independent reference: the first 20 Hermite-FEM modes of eq. 2.40 (theory.eigen,
    # method "fem", eigenvalues to 1e-6), summed as in eq. 2.43, against the Galerkin sum
    # truncated at the same 20 modes; rtol 1e-5 (FEM eigenfunction error).
    from theory.eigen import stretched_modes

    x = np.linspace(-0.5, 0.5, 11)
    modes = stretched_modes(sigma_tilde, 20, method="fem", rtol=1e-6)
    W = np.real(modes.modes(np.pi * x))
    fem_sum = np.sum(W**2 / np.real(modes.eigenvalues), axis=1) / np.pi**4
    np.testing.assert_allclose(ext.fluctuation_variance(x, sigma_tilde, 1.0, n_modes=20),
                               fem_sum, rtol=1e-5)


def test_stretching_suppresses_the_end_fluctuations():
    # Thesis fig. 2.13: V_e falls monotonically with sigma_tilde and is nearly the
    # sigma_tilde = 0 value for sigma_tilde << 1.
    sig = np.array([0.0, 1e-3, 0.1, 1.0, 10.0, 100.0, 1e4])
    Ve = ext.end_variance(sig, 1.0)
    assert np.all(np.diff(Ve) < 0)
    assert Ve[1] == pytest.approx(1 / 105, rel=1e-2)
    assert Ve[-1] < 1e-3 * Ve[0]


def test_biharmonic_eigenvalue_at_a_huge_index_is_computed_alone():
    # n = 10^7 built all 10^7 wavenumbers (5 s). Reference: k_n = (n + 1/2) pi + delta_n
    # with |delta_n| ~ 2 exp(-(n + 1/2) pi) (thesis A.28), far below 1e-300, so
    # Lambda_n = (n + 1/2)^4 to rounding (rtol 1e-15).
    import time

    start = time.perf_counter()
    lam = ext.biharmonic_eigenvalue([10**7, 10**15])
    assert time.perf_counter() - start < 0.5        # measured 0.3 ms
    np.testing.assert_allclose(lam, (np.array([1e7, 1e15]) + 0.5) ** 4, rtol=1e-15)
    # small n: the same value as the array of roots (theory.eigen, checked against mpmath
    # in tests/theory/eigen/test_free_beam.py), rtol 1e-15
    from theory.eigen import free_beam_wavenumbers

    n = np.arange(1, 13)
    np.testing.assert_allclose(ext.biharmonic_eigenvalue(n),
                               (free_beam_wavenumbers(12) / np.pi) ** 4, rtol=1e-15)


def test_end_variance_accepts_the_whole_documented_range():
    # sigma_tilde = 1e6 passed end_variance's closed bound and then failed the eigenproblem's
    # open one; now both are [0, 1e6]. The variance falls with stretching (thesis fig. 2.12).
    top = ext.end_variance(1e6, 1.0)
    assert np.isfinite(top) and 0 < top < ext.end_variance(1e3, 1.0)
    for call in (lambda: ext.end_variance(1e6 * (1 + 1e-15), 1.0),
                 lambda: ext.fluctuation_variance(0.5, 2e6, 1.0)):
        with pytest.raises(ValueError, match=r"^sigma_tilde = .*\[0, 1e\+06\]"):
            call()
