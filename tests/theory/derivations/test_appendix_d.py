"""Tests for theory.derivations.appendix_d: S and P on Fourier modes at large wavenumber."""

import math

import mpmath as mp
import numpy as np
import pytest
import sympy as sp
from scipy.integrate import quad

import theory.derivations.appendix_d as appendix_d
from theory import operators
from theory.derivations import registry

from .pinned import assert_pinned, assert_registers, formulas_of

MODULE = "theory.derivations.appendix_d"
FORMULAS = formulas_of(MODULE)

EXPECTED = {
    "D.4: symbol of S on exp(i lambda k s) as an integral over xi (exact)": "confirmed",
    "D.4: symbol of S on exp(i lambda k s), large k": "confirmed",
    "D.1: large-k action of S on exp(i lambda k s)": "confirmed",
    "D.1: Euler's constant gamma (the constant of D.4)": "confirmed",
    "D.5: P on exp(i lambda k s) as an integral over xi (exact)": "confirmed",
    "D.5: P on exp(i lambda k s), large k": "confirmed",
    "D.2: large-k action of P on exp(i lambda k s)": "confirmed",
    "D.8: large-k S on [0, 1/2], s in the first half": "confirmed",
    "D.9: large-k P on [0, 1/2], s in the first half": "confirmed",
    "D.10: large-k S on [1/2, 1], s in the second half": "confirmed",
    "D.11: large-k P on [1/2, 1], s in the second half": "confirmed",
    "D.15: I_1: symbol of S on [0, 1/2] for s in the first half": "confirmed",
    "D.16: I_2: symbol of S on [1/2, 1] for s in the first half": "erratum",
    "D.17: P on [0, 1/2] over lambda k, s in the first half": "confirmed",
    "D.18: P on [1/2, 1] over lambda k, s in the first half": "confirmed",
    "D.19: averages of ln(s(1/2 - s)) and ln((s - 1/2)(1 - s)) over the halves": "confirmed",
    "D.19: s-averaged large-k symbol of S on a half filament (text after D.19)": "confirmed",
}


def test_the_module_registers_exactly_these_formulas():
    assert_registers(FORMULAS, EXPECTED)


@pytest.mark.parametrize("fid", sorted(EXPECTED))
def test_status_and_implementation(fid):
    assert_pinned(fid, EXPECTED[fid])


def _symbol_S_by_quadrature(kk, s, interval):
    r"""Exact :math:`\Lambda_I(k, s) = \int_{a-s}^{b-s} (e^{ikt} - 1)/|t|\,dt` by scipy
    adaptive quadrature (independent of sympy and theory.operators)."""
    lo, hi = interval[0] - s, interval[1] - s
    points = [0.0] if lo < 0 < hi else None
    opts = {"limit": 5000, "epsabs": 1e-12, "epsrel": 1e-12, "points": points}
    re = quad(lambda t: (math.cos(kk * t) - 1) / abs(t) if t else 0.0, lo, hi, **opts)[0]
    im = quad(lambda t: math.sin(kk * t) / abs(t) if t else 0.0, lo, hi, **opts)[0]
    return complex(re, im)


def _value(expr, **values):
    """``expr`` at the named symbols of appendix_d (``s``, ``k``, ``lam``), 20 digits."""
    return complex(sp.N(expr.subs({getattr(appendix_d, k): v for k, v in values.items()}), 20))


def test_D16_erratum_sign_against_quadrature():
    # I_2 for s = 0.2 at lambda k = 1e4: the exact symbol (quadrature) is within
    # O(1/(k (1/2 - s))) ~ 1e-3 of the derived ln((1/2 - s)/(1 - s)) = -0.98; the printed
    # ln((1 - s)/(1/2 - s)) = +0.98 is off by 2 ln(8/3) = 1.96.
    s, kk = 0.2, 1e4
    exact = _symbol_S_by_quadrature(kk, s, (0.5, 1.0))
    derived = _value(appendix_d.I2(), s=sp.Rational(1, 5))
    printed = _value(FORMULAS["D.16: I_2: symbol of S on [1/2, 1] for s in the first half"]
                     .printed(), s=sp.Rational(1, 5))
    assert derived.real == pytest.approx(math.log(0.3 / 0.8), rel=1e-15)
    assert abs(exact - derived) < 1e-3
    assert abs(exact - printed) > 1.9


@pytest.mark.parametrize("formula_fn, interval, s", [
    (appendix_d.symbol_S_large_k, (0.0, 1.0), 0.3),
    (appendix_d.I1, (0.0, 0.5), 0.2),
    (appendix_d.I2, (0.5, 1.0), 0.2),
])
def test_large_k_symbols_approach_the_exact_integral_like_1_over_k(formula_fn, interval, s):
    # error <~ 2/(k d_a) + 2/(k d_b) (the oscillating end contributions), d the distances
    d = min(abs(s - interval[0]), abs(interval[1] - s))
    errors = []
    for kk in (1e2, 1e3, 1e4):
        exact = _symbol_S_by_quadrature(kk, s, interval)
        asym = _value(formula_fn(), s=sp.nsimplify(s), k=sp.nsimplify(kk), lam=1)
        errors.append(abs(exact - asym))
        assert errors[-1] < 4 / (kk * d)
    assert errors[-1] < errors[0] / 10


def _p_integrand(x):
    r""":math:`(e^{i\xi} - 1 - i\xi e^{i\xi})/(\xi|\xi|)`; near 0 by its series
    :math:`\operatorname{sign}\xi\sum_{n\ge2} i^n (1 - n)\xi^{n-2}/n!` (no cancellation)."""
    if abs(x) < 0.5:
        return mp.sign(x) * mp.fsum((1j) ** n * (1 - n) * x ** (n - 2) / mp.factorial(n)
                                    for n in range(2, 40))
    return (mp.expj(x) - 1 - 1j * x * mp.expj(x)) / (x * abs(x))


def test_exact_symbols_D4_D5_match_theory_operators():
    # The registry compares D.4/D.5 (exact) symbolically but gives no implementation (a
    # 30-digit sympy quadrature is too slow); here the printed integrals by mpmath
    # quadrature (split at 0 and every pi/2) against fourier_symbol_S / fourier_symbol_P.
    kk, s = 40.0, 0.3
    lo, hi = -kk * s, kk * (1 - s)
    points = [lo] + [float(v) for v in np.arange(-12, 20) * (np.pi / 2) if lo < v < hi] + [hi]
    with mp.workdps(25):
        lam = mp.quad(lambda x: mp.expm1(1j * x) / abs(x), points)
        pi_ = kk * mp.quad(_p_integrand, points)
    # 1e-12: the float64 closed forms (Ci, Si by scipy) against 25-digit quadrature
    assert operators.fourier_symbol_S(kk, s) == pytest.approx(complex(lam), rel=1e-12)
    assert operators.fourier_symbol_P(kk, s) == pytest.approx(complex(pi_), rel=1e-12)


def test_a_wrong_printed_form_is_detected():
    # the tests can fail: a sign slip on Euler's constant in D.1 is not confirmed
    g, lam, k, s = sp.EulerGamma, appendix_d.lam, appendix_d.k, appendix_d.s
    wrong = (2 * g - 2 * sp.log(lam * k) - sp.log(s * (1 - s))) * sp.exp(sp.I * lam * k * s)
    assert not registry.compare(appendix_d.S_large_k(), wrong, appendix_d.WHOLE).equal
    assert not registry.compare(appendix_d.euler_constant(), "0.578", [{}]).equal
