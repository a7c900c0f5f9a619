"""Tests for theory.suspension_dispersion: the dispersion relation of the base-state
instability, its long waves and marginal wavenumber [thesis eq. 5.29, 5.35, 5.38,
5.40-5.46]."""

import math

import mpmath as mp
import numpy as np
import pytest
import sympy as sp

from theory import suspension_averages as averages
from theory import suspension_dispersion as dispersion

from .test_suspension_averages import ETA_GRID, PRINTED_INTEGRANDS, mp_average

mp.mp.dps = 30


def mp_growth_rate(k, eta, guess):
    """The root of the dispersion relation (dispersion.growth_rate docstring) at 30 digits."""
    k, eta = mp.mpf(k), mp.mpf(eta)
    z = mp.quad(lambda u: mp.exp(-2 * eta * u * u), [0, 1])

    def residual(sig):
        d = sig / (mp.sqrt(15) * k)
        pts = sorted({mp.mpf(0), mp.mpf(1),
                      *[x for f in (0.1, 1, 10) for x in (f * d, 1 - (f * d) ** 2 / 2)
                        if 0 < x < 1]})

        def f(u):
            b2 = 15 * k * k * u * u * (1 - u * u)
            return (mp.exp(-2 * eta * u * u) * (3 + 4 * eta * (1 - u * u))
                    * (1 - sig / mp.sqrt(sig**2 + b2)))

        return mp.quad(f, pts) / z - 3 * k * k

    return mp.findroot(residual, mp.mpf(guess))


# ----------------------------------------------------------------------------------------
# long waves and the marginal wavenumber
# ----------------------------------------------------------------------------------------
def test_long_wave_growth_rate_bounds_and_limits():
    s = dispersion.long_wave_growth_rate(ETA_GRID)
    assert s[0] == pytest.approx(1.0, rel=1e-15)
    assert np.all(np.diff(s) >= -1e-15)
    assert np.all(s >= 1.0 - 1e-15) and np.all(s <= math.sqrt(2.5) * (1 + 1e-15))
    assert s[-1] == pytest.approx(math.sqrt(2.5), rel=1e-6)
    assert dispersion.long_wave_coefficient(0.0) == pytest.approx(-15 / 14, rel=1e-14)
    assert abs(dispersion.long_wave_coefficient(1e6)) < 1e-5


def test_marginal_wavenumber_limits():
    assert dispersion.marginal_wavenumber(0.0) == 1.0
    assert dispersion.marginal_wavenumber(1e-12) == pytest.approx(
        1 + 4e-12 / 3 * (2 / 3) / 2, rel=1e-15)
    assert dispersion.marginal_wavenumber(1e6) / math.sqrt(4e6 / 3) == pytest.approx(1.0, rel=1e-6)
    # the growth rate vanishes there
    for eta in (0.0, 1.0, 100.0):
        k = dispersion.marginal_wavenumber(eta)
        assert dispersion.growth_rate(k, eta) == 0.0
        assert (0 < dispersion.growth_rate(0.999 * k, eta)
                < 0.01 * dispersion.long_wave_growth_rate(eta))


def test_marginal_wavenumber_equals_the_printed_5_46():
    # eq. 5.46, as printed, equals the defining average (5.45)
    for e in (0.01, 1.0, 30.0):
        printed = math.sqrt(1 + 4 / 3 * math.sqrt(e / (2 * math.pi)) * math.exp(-2 * e)
                            / math.erf(math.sqrt(2 * e)) + (4 * e - 1) / 3)
        assert dispersion.marginal_wavenumber(e) == pytest.approx(printed, rel=1e-12)


@pytest.mark.parametrize("eta", [0.0, 0.5, 10.0])
def test_long_wave_expansion_has_fourth_order_error(eta):
    ks = np.array([0.02, 0.04, 0.08])
    err = np.abs(dispersion.growth_rate(ks, eta) - dispersion.long_wave_expansion(ks, eta))
    order = np.log(err[1:] / err[:-1]) / np.log(2)
    assert np.all(np.abs(order - 4) < 0.2), order


# ----------------------------------------------------------------------------------------
# the full base-state dispersion relation
# ----------------------------------------------------------------------------------------
@pytest.mark.parametrize("k,eta", [(0.1, 0.0), (0.5, 0.0), (0.99, 0.0), (0.5, 1.0),
                                   (2.0, 10.0), (0.3, 1e-8), (10.0, 1e3), (500.0, 1e6)])
def test_growth_rate_matches_mpmath(k, eta):
    r = dispersion.growth_rate(k, eta, full_output=True)
    ref = float(mp_growth_rate(k, eta, r.sigma))
    assert abs(r.sigma - ref) <= max(r.error, 1e-15 * ref)
    assert abs(r.sigma - ref) <= 1e-13 * ref
    assert r.error < 1e-11


def test_growth_rate_near_marginal_stays_accurate():
    # the integrand is nearly singular as sigma -> 0; the error estimate bounds the error
    for k in (0.999, 0.99999, 1 - 1e-9):
        r = dispersion.growth_rate(k, 0.0, full_output=True)
        ref = float(mp_growth_rate(k, 0.0, r.sigma))
        assert 0 < r.sigma < 1e-3
        assert abs(r.sigma - ref) <= r.error
        # relative accuracy limited only by the conditioning of k_m^2 - k^2 in the input
        assert abs(r.sigma - ref) <= 1e-12 * ref * (1 + k**2 / (1 - k**2))


def test_growth_rate_is_vectorized_and_monotone():
    k = np.linspace(0, 1.2, 13)
    s = dispersion.isotropic_growth_rate(k)
    assert s.shape == k.shape and s[0] == pytest.approx(1.0, rel=1e-15)
    assert np.all(np.diff(s) <= 0)
    assert np.all(s[k >= 1] == 0)
    grid = dispersion.growth_rate(k[:, None], np.array([0.0, 1.0, 10.0])[None, :])
    assert grid.shape == (13, 3)
    assert np.all(np.diff(grid, axis=1) >= 0)    # anisotropy destabilizes [fig. 5.5]


@pytest.mark.parametrize("eta", [0.0, 0.7, 30.0])
def test_the_printed_bracket_of_5_40_is_an_erratum(eta):
    """(5.40) at k = 0: omega_0^2/(N lambda2) = -<Psi_0 (p.k)^2 [1 - 2 (p.z)^2]>, i.e.
    sigma_m^2 = 5 <(1-u^2)(1-2u^2)>/2 = 5 J1/2 (5.41), which the spectral solution confirms
    (claim ch5.base-state). As printed, with [1 - (p.z)^2], eta = 0 would give
    sigma_m = sqrt(4/3) instead of the Koch-Shaqfeh value 1."""
    # the phi-average of (p.k)^2 = sin^2(theta) cos^2(phi) is (1 - u^2)/2
    corrected = 5 * averages.orientation_average(lambda u: (1 - u * u) * (1 - 2 * u * u) / 2, eta)
    printed = 5 * averages.orientation_average(lambda u: (1 - u * u) ** 2 / 2, eta)
    assert math.sqrt(corrected) == pytest.approx(dispersion.long_wave_growth_rate(eta), rel=1e-13)
    # (the two brackets agree only as eta -> infinity, where u = cos(theta) -> 0)
    assert abs(math.sqrt(printed) / dispersion.long_wave_growth_rate(eta) - 1) > 2e-3
    if eta == 0.0:
        assert math.sqrt(printed) == pytest.approx(math.sqrt(4 / 3), rel=1e-14)


# ----------------------------------------------------------------------------------------
# validation
# ----------------------------------------------------------------------------------------
@pytest.mark.parametrize("call, name", [
    (lambda: dispersion.growth_rate(-0.1, 1.0), "k_star"),
    (lambda: dispersion.growth_rate(0.1, -1.0), "eta"),
])
def test_invalid_inputs_name_the_parameter(call, name):
    with pytest.raises(ValueError, match=rf"^{name} = "):
        call()


@pytest.mark.parametrize("call, name", [
    (lambda: dispersion.growth_rate({}, 1.0), "k_star"),
    (lambda: dispersion.growth_rate(0.1, [1.0, "x"]), "eta"),
    (lambda: dispersion.growth_rate(0.1, 1.0, full_output="yes"), "full_output"),
    (lambda: dispersion.growth_rate(0.1, 1.0, full_output=1), "full_output"),
    (lambda: dispersion.long_wave_expansion(None, 1.0), "k_star"),
])
def test_non_numbers_name_the_parameter(call, name):
    # A TypeError (or ValueError) that names the parameter, not numpy's own message.
    with pytest.raises((TypeError, ValueError), match=rf"^{name} = "):
        call()


# ----------------------------------------------------------------------------------------
# extremes: long waves
# ----------------------------------------------------------------------------------------
def mp_long_wave(k, eta):
    """sigma_m + C k*^2 of (5.41) with J1, J2 by mpmath quadrature at 30 digits."""
    j1 = mp_average(PRINTED_INTEGRANDS["J1"], eta)
    j2 = mp_average(PRINTED_INTEGRANDS["J2"], eta)
    return mp.sqrt(mp.mpf(5) / 2 * j1) - 27 * mp.sqrt(10) / 8 * j2 / j1**1.5 * mp.mpf(k) ** 2


@pytest.mark.parametrize("eta", [0.0, 1.0, 1e16, 1e300])
def test_growth_rate_of_long_waves(eta):
    # Regression: growth_rate(1e-9, 1.0) raised "f(a) and f(b) must have different signs"
    # (the bracket of the root loses its sign below k*/k_m* ~ 3e-8, and everywhere near
    # eta ~ 1e16), and growth_rate(1e-300, 0.0) raised ZeroDivisionError. Below
    # LONG_WAVE_SWITCH k_m* the result is (5.41), whose O(k*^4) term is below 1e-16;
    # against mpmath at 30 digits it is within its error estimate, which is ~1e-15 sigma.
    k_m = float(dispersion.marginal_wavenumber(eta))
    for k in (0.0, 1e-300, 1e-9, 1.0, 0.5 * dispersion.LONG_WAVE_SWITCH * k_m):
        if k > dispersion.LONG_WAVE_SWITCH * k_m:
            continue
        r = dispersion.growth_rate(k, eta, full_output=True)
        ref = float(mp_long_wave(k, eta))
        assert abs(r.sigma - ref) <= r.error, (k, r, ref)
        assert r.error <= 4e-15 * ref
    assert dispersion.growth_rate(1e-9, 1.0) == pytest.approx(
        float(dispersion.long_wave_growth_rate(1.0)), rel=1e-15)
    assert float(mp_long_wave(0, 1.0)) == pytest.approx(1.2214, abs=5e-5)   # the value


@pytest.mark.parametrize("eta", [0.0, 0.4, 1.0, 30.0, 1e6])
def test_growth_rate_is_continuous_across_the_long_wave_switch(eta):
    # Just below the switch: (5.41); just above: the bracketed root of the full relation,
    # checked against the mpmath root (30 digits) within its error estimate. The two sides
    # differ by the change of sigma over the step (|d sigma/dk*| <= 2|C| k*) plus the two
    # error estimates. eta = 0.4 is near the zero of the O(k*^4) coefficient.
    k0 = dispersion.LONG_WAVE_SWITCH * float(dispersion.marginal_wavenumber(eta))
    dk = 1e-9 * k0
    lo = dispersion.growth_rate(k0 - dk, eta, full_output=True)
    hi = dispersion.growth_rate(k0 + dk, eta, full_output=True)
    slope = 2 * abs(float(dispersion.long_wave_coefficient(eta))) * k0
    assert abs(hi.sigma - lo.sigma) <= lo.error + hi.error + slope * 2 * dk
    ref = float(mp_growth_rate(k0 + dk, eta, hi.sigma))
    assert abs(hi.sigma - ref) <= max(hi.error, 1e-15 * ref)
    assert abs(lo.sigma - float(mp_long_wave(k0 - dk, eta))) <= lo.error


def test_long_wave_quartic_coefficient_isotropic_by_sympy():
    # Independent derivation: expand the isotropic relation (1/3k^2) int_0^1 3 [1 - sigma /
    # sqrt(sigma^2 + 15 k^2 u^2 (1-u^2))] du = 1 in k, with sigma = 1 + s2 k^2 + s4 k^4,
    # and solve order by order (sympy, exact): s2 = -15/14 (5.35), s4 = -3375/56056.
    k, u, s2, s4 = sp.symbols("k u s2 s4")
    sigma = 1 + s2 * k**2 + s4 * k**4
    b2 = 15 * k**2 * u**2 * (1 - u**2)
    kernel = sp.series(1 - sigma / sp.sqrt(sigma**2 + b2), k, 0, 7).removeO()
    relation = sp.expand(sp.integrate(sp.expand(kernel), (u, 0, 1)) / k**2 - 1)
    c2 = sp.solve(relation.coeff(k, 2), s2)[0]
    c4 = sp.solve(relation.coeff(k, 4).subs(s2, c2), s4)[0]
    assert c2 == sp.Rational(-15, 14) and c4 == sp.Rational(-3375, 56056)
    assert dispersion.long_wave_quartic_coefficient(0.0) == pytest.approx(-3375 / 56056, rel=1e-14)


@pytest.mark.parametrize("eta", [0.0, 2.0, 30.0, 1e3])
def test_long_wave_quartic_coefficient_against_the_growth_rate(eta):
    # (sigma - sigma_m - C k*^2)/k*^4 at k* = 0.01 k_m* (the bracketed root, rel. error
    # ~1e-14, divided by k*^4 ~ 1e-8 k_m*^4) equals D to O(k*^2): rtol 2e-3.
    k = 0.01 * float(dispersion.marginal_wavenumber(eta))
    measured = (dispersion.growth_rate(k, eta) - dispersion.long_wave_expansion(k, eta)) / k**4
    assert measured == pytest.approx(float(dispersion.long_wave_quartic_coefficient(eta)), rel=2e-3)


def test_quartic_bound_holds_for_every_eta():
    # |D| k_m*^4 <= QUARTIC_BOUND, the error bound of the long-wave branch: D k_m*^4 rises
    # monotonically from -0.060 (eta = 0) to its limit 9.635 (rounding allowance 1e-12).
    eta = np.concatenate([[0.0], np.logspace(-12, 100, 225)])
    scaled = (dispersion.long_wave_quartic_coefficient(eta)
              * dispersion.marginal_wavenumber(eta) ** 4)
    assert np.all(np.abs(scaled) <= dispersion.QUARTIC_BOUND)
    assert np.all(np.diff(scaled) >= -1e-12 * np.abs(scaled[1:]))
    assert scaled[-1] == pytest.approx(9.635, abs=1e-3)
