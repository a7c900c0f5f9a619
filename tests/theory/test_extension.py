"""Tests for theory.extension: straight filament on the extensional axis [thesis 2.6.1]."""

import functools
import math

import mpmath as mp
import numpy as np
import pytest
import sympy as sp

from theory import extension as ext

EPSILONS = [1e-300, 1e-8, 0.01, 0.17, 0.49]


@functools.cache
def sympy_stretched_tension():
    """Solve eq. 2.37, mu u0 = -2(c-1) T_s x_s with x = (s - 1/2, 0), T(0) = 0; T(1) = 0 holds."""
    s, mu, c = sp.symbols("s mu c", positive=True)
    x = sp.Matrix([s - sp.Rational(1, 2), 0])
    u0 = sp.Matrix([x[0], -x[1]])
    T = sp.Function("T")
    # Tangential component of the force balance (x_s = (1, 0)).
    balance = sp.Eq(mu * u0.dot(x.diff(s)), -2 * (c - 1) * T(s).diff(s))
    sol = sp.dsolve(balance, T(s), ics={T(0): 0}).rhs
    assert sp.simplify(sol.subs(s, 1)) == 0   # the second boundary condition is satisfied
    return sp.lambdify((s, mu, c), sol, "mpmath")


@pytest.mark.parametrize("epsilon", EPSILONS)
def test_stretched_tension_solves_force_balance(epsilon):
    # Reference: sympy solution of eq. 2.37 evaluated in mpmath; rtol 1e-14 (a few roundings).
    ref = sympy_stretched_tension()
    s = np.array([0.0, 1e-12, 0.25, 0.5, 0.9, 1.0])
    c = -2 * mp.log(mp.mpf(epsilon))
    for mu_bar in (1e-8, 1.0, 1e6):
        expected = [float(ref(mp.mpf(si), mu_bar, c)) for si in s]
        np.testing.assert_allclose(ext.stretched_tension(s, mu_bar, epsilon), expected,
                                   rtol=1e-14, atol=0)


def mp_dimensional_tension(x, mu, rate, L, epsilon):
    """Eq. 2.39 as printed, at 40 digits."""
    with mp.workdps(40):
        x, mu, rate, L, eps = (mp.mpf(v) for v in (x, mu, rate, L, epsilon))
        return 2 * mp.pi * mu * rate / mp.log(1 / (eps**2 * mp.e)) * (L**2 / 4 - x**2)


@pytest.mark.parametrize("epsilon", [1e-300, 0.01, 0.3])
def test_dimensional_tension_matches_printed_form(epsilon):
    # Reference: eq. 2.39 in mpmath. (L/2 - x)(L/2 + x) keeps full relative accuracy even
    # next to the ends (x = L/2 - 1e-12 L), hence rtol 1e-13.
    L, mu, rate = 2.5e-5, 1e-3, 3.0
    x = np.array([-L / 2, -L / 2 * (1 - 1e-12), -1e-6, 0.0, 7e-6, L / 2])
    expected = [float(mp_dimensional_tension(xi, mu, rate, L, epsilon)) for xi in x]
    got = ext.stretched_tension_dimensional(x, mu, rate, L, epsilon)
    np.testing.assert_allclose(got, expected, rtol=1e-13, atol=0)
    assert got[0] == 0.0 and got[-1] == 0.0


def test_dimensional_tension_is_dimensionless_tension_times_kappa_over_L2(rng):
    # Identity of eq. 2.38 and 2.39 with mu_bar = 8 pi mu gdot L^4 / kappa, x = L (s - 1/2):
    # both are a handful of roundings from the same number, rtol 1e-13.
    mu, rate, L, kappa = 1e-3, 0.7, 1.6e-5, 7e-26
    eps = rng.uniform(1e-4, 0.4, size=8)
    s = rng.uniform(0, 1, size=8)
    mu_bar = 8 * math.pi * mu * rate * L**4 / kappa
    dimensionless = ext.stretched_tension(s, mu_bar, eps) * kappa / L**2
    dimensional = ext.stretched_tension_dimensional(L * (s - 0.5), mu, rate, L, eps)
    np.testing.assert_allclose(dimensional, dimensionless, rtol=1e-13)


@pytest.mark.parametrize("epsilon", EPSILONS)
def test_sigma_tilde_matches_printed_form(epsilon):
    # Reference: Sigma~ = mu_bar / (4 pi^4 ln(1/(eps^2 e))) [eq. 2.40] at 40 digits.
    for mu_bar in (1e-6, 1.0, 4e5):
        with mp.workdps(40):
            ref = mu_bar / (4 * mp.pi**4 * mp.log(1 / (mp.mpf(epsilon) ** 2 * mp.e)))
        assert ext.sigma_tilde(mu_bar, epsilon) == pytest.approx(float(ref), rel=1e-14)


def test_sigma_tilde_dimensional_equals_dimensionless(rng):
    # Eq. 2.41 must equal eq. 2.40 at mu_bar = 8 pi mu gdot L^4 / kappa (rtol 1e-13,
    # roundings only); also against eq. 2.41 evaluated in mpmath.
    mu, rate = 1e-3, rng.uniform(0.1, 10, size=5)
    L, kappa, eps = 2e-5, 7.3e-26, 0.01
    mu_bar = 8 * math.pi * mu * rate * L**4 / kappa
    np.testing.assert_allclose(ext.sigma_tilde_dimensional(mu, rate, L, kappa, eps),
                               ext.sigma_tilde(mu_bar, eps), rtol=1e-13)
    with mp.workdps(40):
        ref = (2 * mp.mpf(mu) * mp.mpf(rate[0]) * mp.mpf(L) ** 4
               / (mp.pi**3 * mp.mpf(kappa) * mp.log(1 / (mp.mpf(eps) ** 2 * mp.e))))
    assert ext.sigma_tilde_dimensional(mu, rate[0], L, kappa, eps) == pytest.approx(
        float(ref), rel=1e-14)


def test_sigma_tilde_small_epsilon_limit():
    # c = ln(1/eps^2) is 1381.55... at eps = 1e-300: Sigma~ -> mu_bar / (4 pi^4 (c - 1)),
    # finite and positive, computed without overflow (mpmath value, rtol 1e-14).
    with mp.workdps(40):
        ref = 1 / (4 * mp.pi**4 * (2 * mp.log(mp.mpf(10) ** 300) - 1))
    assert ext.sigma_tilde(1.0, 1e-300) == pytest.approx(float(ref), rel=1e-14)


def test_broadcasting():
    got = ext.stretched_tension(np.linspace(0, 1, 5)[:, None], np.array([1.0, 2.0]), 0.01)
    assert got.shape == (5, 2)
    got = ext.stretched_tension_dimensional(np.zeros((3, 1)), 1e-3, 1.0, np.array([1.0, 2.0]),
                                            0.01)
    assert got.shape == (3, 2)
    assert ext.sigma_tilde(np.ones((2, 3)), np.full(3, 0.01)).shape == (2, 3)


@pytest.mark.parametrize("call, name", [
    (lambda: ext.stretched_tension(-0.1, 1.0, 0.01), r"s = -0\.1 .*\[0, 1\]"),
    (lambda: ext.stretched_tension(0.5, -1.0, 0.01), "mu_bar"),
    (lambda: ext.stretched_tension(0.5, 1.0, 0.5), r"epsilon = 0\.5 .*\(0, 0\.5\)"),
    (lambda: ext.stretched_tension_dimensional(0.6, 1e-3, 1.0, 1.0, 0.01),
     r"x = 0\.6 .*\[-0\.5, 0\.5\]"),
    (lambda: ext.stretched_tension_dimensional([0.0, 2.0], 1e-3, 1.0, [1.0, 3.0], 0.01),
     r"x = 2\.0 .*\[-1\.5, 1\.5\]"),
    (lambda: ext.stretched_tension_dimensional(np.nan, 1e-3, 1.0, 1.0, 0.01), "x = nan"),
    (lambda: ext.stretched_tension_dimensional(0.0, 0.0, 1.0, 1.0, 0.01), "viscosity"),
    (lambda: ext.stretched_tension_dimensional(0.0, 1e-3, -1.0, 1.0, 0.01),
     "strain_rate = -1.0 .*extensional axis"),
    (lambda: ext.stretched_tension_dimensional(0.0, 1e-3, 1.0, np.inf, 0.01), "length"),
    (lambda: ext.sigma_tilde(1.0, np.nan), "epsilon"),
    (lambda: ext.sigma_tilde_dimensional(1e-3, 1.0, 1.0, 0.0, 0.01), "bending_modulus"),
])
def test_bad_input_names_the_parameter(call, name):
    with pytest.raises(ValueError, match=name):
        call()


def test_dimensional_groups_overflow_to_inf_not_to_an_error():
    # L^4 overflowed (FloatingPointError) for L = 1e100 although sigma_tilde is 1e100 here;
    # now the product is formed from mantissas and exponents (numpy.frexp/ldexp).
    # Reference: the printed eq. 2.41, 2 mu gdot L^4 / (pi^3 kappa ln(1/(eps^2 e))), in
    # mpmath at 30 digits (rtol 1e-14: a few roundings).
    with mp.workdps(30):
        c = 2 * mp.log(100)                                    # ln(1/eps^2), eps = 0.01
        ref = 2 * mp.mpf(10) ** 400 / (mp.pi**3 * mp.mpf(10) ** 300 * (c - 1))
    assert ext.sigma_tilde_dimensional(1.0, 1.0, 1e100, 1e300, 0.01) == pytest.approx(
        float(ref), rel=1e-14)
    assert ext.sigma_tilde_dimensional(1e300, 1e300, 1e300, 1e-300, 0.01) == np.inf
    assert ext.stretched_tension_dimensional(0.0, 1e300, 1e300, 1e300, 0.01) == np.inf
