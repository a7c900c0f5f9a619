"""Tests for theory.suspension: base state and dispersion of fiber suspensions [thesis ch. 5]."""

import math

import mpmath as mp
import numpy as np
import pytest
import sympy as sp

from theory import suspension as sus

mp.mp.dps = 30
NAMES = ("J1", "J2", "K1", "K2", "L1", "L2", "S2")
#: A log grid of eta over the whole range the issue asks for, plus eta = 0.
ETA_GRID = np.concatenate([[0.0], np.logspace(-12, 6, 19)])

# The defining integrands as printed [thesis eq. 5.42, 5.43, 5.59, 5.60, 5.63, 5.64, 5.45].
U, ETA = sp.symbols("u eta")
S2 = 1 - U**2
PRINTED_INTEGRANDS = {
    "J1": S2 * (1 - 2 * U**2),
    "J2": U**2 * S2**2 * (1 - 2 * U**2),
    "K1": U**2 * S2 * (4 * ETA * S2 + 3),
    "K2": U**2 * S2**2 * (4 * ETA * S2 + 3),
    "L1": (-(24 * ETA + 12) * U**2 * S2 + (4 * ETA + 3) * (1 + U**2)
           - 4 * ETA * (U**2 + U**4) + 32 * ETA * S2 * U**4),
    "L2": (-(156 * ETA + 90) * U**4 * S2**2
           + 10 * (4 * ETA + 3) * (U**4 * S2 + sp.Rational(3, 4) * U**2 * S2**2)
           - 40 * ETA * (S2 * U**6 + sp.Rational(3, 4) * S2**2 * U**4)
           + 192 * ETA * S2**2 * U**6),
    "S2": S2,
}


def mp_average(expr, eta):
    """<expr>_eta at 30 digits by tanh-sinh quadrature, split at the Gaussian's width."""
    eta = mp.mpf(eta)
    f = sp.lambdify((U, ETA), expr, "mpmath")
    pts = [mp.mpf(0), mp.mpf(1)]
    if eta > 10:
        pts = [mp.mpf(0), 1 / mp.sqrt(eta), 10 / mp.sqrt(eta), mp.mpf(1)]

    def weight(u):
        return mp.exp(-2 * eta * u * u)

    return mp.quad(lambda u: weight(u) * f(u, eta), pts) / mp.quad(weight, pts)


def mp_growth_rate(k, eta, guess):
    """The root of the dispersion relation (sus.growth_rate docstring) at 30 digits."""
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
# parameters and base state
# ----------------------------------------------------------------------------------------
def test_coefficients_and_scales():
    c = -2 * mp.log(mp.mpf("0.01"))
    k = sus.coefficients(0.01)
    assert k.lambda1 == pytest.approx(float(c + 1), rel=1e-15)
    assert k.lambda2 == pytest.approx(float(c - 3), rel=1e-15)
    assert k.lambda3 == pytest.approx(float(12 * (c - 1)), rel=1e-15)
    assert k.A == pytest.approx(float(3 * (c - mp.mpf(7) / 2) / 80), rel=1e-14)
    omega_m, k_m = sus.isotropic_scales(0.01, 2.0)
    assert omega_m == pytest.approx(float(mp.sqrt(2 * (c - 3) / 5)), rel=1e-15)
    assert k_m == pytest.approx(float(mp.sqrt(6 / (c - 3))), rel=1e-15)
    eta = sus.anisotropy_parameter(1e6, 10.0, 0.01)
    assert eta == pytest.approx(float(3 * (c - 3.5) / 80 * 1e6 / (4 * 12 * (c - 1) * 10)),
                                rel=1e-14)


@pytest.mark.parametrize("eta", [0.0, 1e-300, 1e-12, 1e-3, 1.0, 100.0, 1e6])
def test_base_state_is_normalized_on_the_sphere(eta):
    z = sus.base_state_normalization(eta)
    ref = mp.quad(lambda u: mp.exp(-2 * mp.mpf(eta) * u * u),
                  [-1, 0, 1] if eta < 10 else [-1, -10 / mp.sqrt(eta), 0,
                                               10 / mp.sqrt(eta), 1])
    assert z == pytest.approx(float(ref), rel=1e-15)
    theta = np.array([0.0, 0.3, math.pi / 2, 2.0])
    expected = [float(mp.exp(-2 * mp.mpf(eta) * mp.cos(t) ** 2) / (2 * mp.pi * ref))
                for t in theta]
    # exp(-x) has condition number x: the tolerance grows with the exponent 2 eta cos^2
    cond = 1 + 2 * eta * np.cos(theta) ** 2
    assert np.all(np.abs(sus.base_state(theta, eta) - expected) <= 4e-16 * cond * expected)


def test_base_state_limits():
    assert sus.base_state(1.0, 0.0) == pytest.approx(1 / (4 * math.pi), rel=1e-15)
    # eta -> infinity: <cos^2 theta> = 1/(4 eta) -> 0, a delta at theta = pi/2 of mass 1/2pi
    for eta in (1e2, 1e4, 1e6):
        assert sus.orientation_average(lambda u: u * u, eta) == pytest.approx(
            1 / (4 * eta), rel=1e-12)
        assert sus.base_state(math.pi / 2, eta) * 2 * math.pi * math.sqrt(math.pi / (2 * eta)) \
            == pytest.approx(1.0, rel=1e-12)


# ----------------------------------------------------------------------------------------
# J, K, L
# ----------------------------------------------------------------------------------------
@pytest.mark.parametrize("name", NAMES)
def test_polynomials_are_the_printed_integrands(name):
    coefs = sus.ORIENTATION_POLYNOMIALS[name]
    built = sum((sp.nsimplify(a) + sp.nsimplify(b) * ETA) * U ** (2 * j)
                for j, (a, b) in enumerate(coefs))
    assert sp.expand(built - PRINTED_INTEGRANDS[name]) == 0


@pytest.mark.parametrize("name", NAMES)
def test_orientation_functions_match_mpmath_over_the_eta_range(name):
    got = sus.orientation_function(name, ETA_GRID)
    ref = np.array([float(mp_average(PRINTED_INTEGRANDS[name], e)) for e in ETA_GRID])
    np.testing.assert_allclose(got, ref, rtol=2e-14, atol=0)


def test_exact_limits():
    assert sus.J1(0.0) == pytest.approx(2 / 5, rel=1e-15)
    assert sus.J2(0.0) == pytest.approx(8 / 315, rel=1e-14)
    assert sus.L1(0.0) == pytest.approx(12 / 5, rel=1e-15)
    assert sus.J1(1e6) == pytest.approx(1.0, abs=1e-6)
    assert sus.J2(1e6) * 4e6 == pytest.approx(1.0, rel=1e-5)
    assert sus.L1(1e6) / sus.J1(1e6) / 4e6 == pytest.approx(1.0, rel=1e-5)
    assert sus.L2(1e6) == pytest.approx(7.5, rel=1e-4)


def test_K1_equals_J1_by_integration_by_parts():
    np.testing.assert_allclose(sus.K1(ETA_GRID), sus.J1(ETA_GRID), rtol=1e-14, atol=0)


@pytest.mark.parametrize("name", NAMES)
def test_series_and_asymptotic_forms(name):
    small = np.array([0.0, 1e-8, 1e-3, 0.1])
    np.testing.assert_allclose(sus.small_eta_form(name, small),
                               sus.orientation_function(name, small), rtol=1e-13, atol=0)
    large = np.array([30.0, 1e3, 1e6])
    np.testing.assert_allclose(sus.large_eta_form(name, large),
                               sus.orientation_function(name, large), rtol=1e-13, atol=0)


def test_closed_forms_derived_and_printed():
    eta = np.logspace(-0.5, 3, 8)
    np.testing.assert_allclose(sus.J1_closed_form(eta), sus.J1(eta), rtol=1e-12)
    np.testing.assert_allclose(sus.J2_closed_form(eta), sus.J2(eta), rtol=1e-11)

    # As printed, eq. 5.43 ends with /(128 eta^2): wrong by a factor eta^2 (erratum).
    def j2_printed(e):
        ex = math.exp(-2 * e) / math.erf(math.sqrt(2 * e))
        return ((8 * e**2 - 10 * e + 105) / (32 * math.sqrt(2 * math.pi * e**7)) * ex
                + (32 * e**3 - 96 * e**2 + 150 * e - 105) / (128 * e**2))

    assert abs(j2_printed(10.0) - sus.J2(10.0)) > 10 * sus.J2(10.0)
    # eq. 5.46, as printed, equals the defining average (5.45)
    for e in (0.01, 1.0, 30.0):
        printed = math.sqrt(1 + 4 / 3 * math.sqrt(e / (2 * math.pi)) * math.exp(-2 * e)
                            / math.erf(math.sqrt(2 * e)) + (4 * e - 1) / 3)
        assert sus.marginal_wavenumber(e) == pytest.approx(printed, rel=1e-12)


def test_closed_forms_reject_eta_zero():
    with pytest.raises(ValueError, match="eta"):
        sus.J1_closed_form(0.0)


# ----------------------------------------------------------------------------------------
# long waves and the marginal wavenumber
# ----------------------------------------------------------------------------------------
def test_long_wave_growth_rate_bounds_and_limits():
    s = sus.long_wave_growth_rate(ETA_GRID)
    assert s[0] == pytest.approx(1.0, rel=1e-15)
    assert np.all(np.diff(s) >= -1e-15)
    assert np.all(s >= 1.0 - 1e-15) and np.all(s <= math.sqrt(2.5) * (1 + 1e-15))
    assert s[-1] == pytest.approx(math.sqrt(2.5), rel=1e-6)
    assert sus.long_wave_coefficient(0.0) == pytest.approx(-15 / 14, rel=1e-14)
    assert abs(sus.long_wave_coefficient(1e6)) < 1e-5


def test_marginal_wavenumber_limits():
    assert sus.marginal_wavenumber(0.0) == 1.0
    assert sus.marginal_wavenumber(1e-12) == pytest.approx(1 + 4e-12 / 3 * (2 / 3) / 2,
                                                           rel=1e-15)
    assert sus.marginal_wavenumber(1e6) / math.sqrt(4e6 / 3) == pytest.approx(1.0, rel=1e-6)
    # the growth rate vanishes there
    for eta in (0.0, 1.0, 100.0):
        k = sus.marginal_wavenumber(eta)
        assert sus.growth_rate(k, eta) == 0.0
        assert 0 < sus.growth_rate(0.999 * k, eta) < 0.01 * sus.long_wave_growth_rate(eta)


@pytest.mark.parametrize("eta", [0.0, 0.5, 10.0])
def test_long_wave_expansion_has_fourth_order_error(eta):
    ks = np.array([0.02, 0.04, 0.08])
    err = np.abs(sus.growth_rate(ks, eta) - sus.long_wave_expansion(ks, eta))
    order = np.log(err[1:] / err[:-1]) / np.log(2)
    assert np.all(np.abs(order - 4) < 0.2), order


# ----------------------------------------------------------------------------------------
# the full base-state dispersion relation
# ----------------------------------------------------------------------------------------
@pytest.mark.parametrize("k,eta", [(0.1, 0.0), (0.5, 0.0), (0.99, 0.0), (0.5, 1.0),
                                   (2.0, 10.0), (0.3, 1e-8), (10.0, 1e3), (500.0, 1e6)])
def test_growth_rate_matches_mpmath(k, eta):
    r = sus.growth_rate(k, eta, full_output=True)
    ref = float(mp_growth_rate(k, eta, r.sigma))
    assert abs(r.sigma - ref) <= max(r.error, 1e-15 * ref)
    assert abs(r.sigma - ref) <= 1e-13 * ref
    assert r.error < 1e-11


def test_growth_rate_near_marginal_stays_accurate():
    # the integrand is nearly singular as sigma -> 0; the error estimate bounds the error
    for k in (0.999, 0.99999, 1 - 1e-9):
        r = sus.growth_rate(k, 0.0, full_output=True)
        ref = float(mp_growth_rate(k, 0.0, r.sigma))
        assert 0 < r.sigma < 1e-3
        assert abs(r.sigma - ref) <= r.error
        # relative accuracy limited only by the conditioning of k_m^2 - k^2 in the input
        assert abs(r.sigma - ref) <= 1e-12 * ref * (1 + k**2 / (1 - k**2))


def test_growth_rate_is_vectorized_and_monotone():
    k = np.linspace(0, 1.2, 13)
    s = sus.isotropic_growth_rate(k)
    assert s.shape == k.shape and s[0] == pytest.approx(1.0, rel=1e-15)
    assert np.all(np.diff(s) <= 0)
    assert np.all(s[k >= 1] == 0)
    grid = sus.growth_rate(k[:, None], np.array([0.0, 1.0, 10.0])[None, :])
    assert grid.shape == (13, 3)
    assert np.all(np.diff(grid, axis=1) >= 0)    # anisotropy destabilizes [fig. 5.5]


# ----------------------------------------------------------------------------------------
# aligned state, corrections, phase diagram
# ----------------------------------------------------------------------------------------
def test_aligned_growth_rate():
    omega_m, _ = sus.isotropic_scales()
    A = sus.coefficients().A
    for beta in (1e-8, 0.1, 1.0, 1e8):
        x = mp.mpf(A) / (2 * mp.mpf(beta) * mp.mpf(omega_m))
        assert sus.aligned_growth_rate(beta) == pytest.approx(
            float(-x + mp.sqrt(x * x + mp.mpf(5) / 2)), rel=1e-14)
    assert sus.aligned_growth_rate(1e300) == pytest.approx(math.sqrt(2.5), rel=1e-15)
    assert sus.aligned_growth_rate(1.0, alpha=0.0) == 0.0
    assert sus.aligned_growth_rate(1.0, alpha=1.0) < sus.aligned_growth_rate(1.0)
    # the first-order correction equals the eta -> infinity limit of (5.67)
    beta = 1e4
    first = sus.flexible_max_growth_rate(beta, 1e6)
    assert sus.aligned_growth_rate(beta) - first == pytest.approx(0.0, abs=2e-6)
    w = sus.aligned_frequency(2.0, 1.0, alpha=0.5)
    k = sus.coefficients()
    assert w.real == pytest.approx(-k.lambda1 * 2.0 * sus.isotropic_scales()[1]
                                   * math.cos(0.5) / omega_m, rel=1e-15)


def test_brownian_correction_matches_exact_isotropic_result():
    # eta = 0, k = 0: lam (lam + 6 lambda3 / Pe) = omega_m^2 exactly; (5.66) is its first term
    omega_m, _ = sus.isotropic_scales()
    lam3 = sus.coefficients().lambda3
    for Pe in (1e5, 1e6, 1e7):
        x = 3 * lam3 / (omega_m * Pe)
        exact = -x + math.sqrt(x * x + 1)
        assert abs(sus.brownian_max_growth_rate(Pe, 0.0) - exact) < 0.6 * x * x
    assert sus.omega_1(0.0, 0.0) == pytest.approx(-0.5j * lam3 * 6, rel=1e-14)
    # (5.66) and (5.67) are one expansion at fixed eta
    for eta in (0.1, 3.0):
        beta = 5.0
        Pe = 4 * lam3 * beta * eta / sus.coefficients().A
        assert sus.flexible_max_growth_rate(beta, eta) == pytest.approx(
            sus.brownian_max_growth_rate(Pe, eta), rel=1e-14)
        assert sus.asymptotic_max_growth_rate(beta, Pe) == pytest.approx(
            sus.brownian_max_growth_rate(Pe, eta), rel=1e-13)


def _projection_omega_1(k_star, eta, n_u=200, n_phi=48):
    """omega_1 from the projection (5.54) itself, by quadrature on the sphere (Gauss-Legendre
    in u = cos theta, trapezoid in phi), with psi_0 = F/(omega_0 + lambda2 (p.k)(p.z)) and
    H integrated by parts as in (5.61): independent of the long-wave expansion (5.56-5.65)."""
    c = sus.coefficients()
    omega_m, k_m = sus.isotropic_scales()
    th, ph, k, w0, et, Z = sp.symbols("theta phi k omega0 eta Z")
    u, s = sp.cos(th), sp.sin(th)
    F = sp.exp(-2 * et * u**2) / (2 * sp.pi * Z) / k * s * sp.cos(ph) * u * (3 + 4 * et * s**2)
    D = w0 + c.lambda2 * k * s * sp.cos(ph) * u
    psi0 = F / D
    flux = sp.diff(psi0, th) - 2 * et * psi0 * sp.sin(2 * th)
    H = -c.lambda3 * (flux * sp.diff(1 / D, th) + sp.diff(psi0, ph) * sp.diff(1 / D, ph) / s**2)
    G = (c.lambda1 * k**2 + c.lambda2 * (k * s * sp.cos(ph)) ** 2) * F / D**2
    args = (th, ph, k, w0, et, Z)
    den, num_g, num_h = (sp.lambdify(args, e, "numpy") for e in (F / D**2, G, H))
    x, w = np.polynomial.legendre.leggauss(n_u)
    TH, PH = np.arccos(x)[:, None], (2 * np.pi * np.arange(n_phi) / n_phi)[None, :]
    W = w[:, None] * (2 * np.pi / n_phi)
    om = 1j * float(sus.growth_rate(k_star, eta)) * omega_m
    vals = [np.sum(W * f(TH, PH, k_star * k_m, om, eta, float(sus.base_state_normalization(eta))))
            for f in (den, num_g, num_h)]
    return -1j * (vals[1] - vals[2]) / vals[0]


@pytest.mark.parametrize("eta", [0.0, 1.0, 5.0])
def test_omega_1_matches_the_projection_5_54_and_corrects_the_printed_5_65(eta):
    omega_m, _ = sus.isotropic_scales()
    c = sus.coefficients()
    w0 = _projection_omega_1(0.004, eta)
    assert abs(w0.real) < 1e-12 * abs(w0)                  # a pure growth-rate correction
    assert w0.imag == pytest.approx(sus.omega_1(0.004, eta).imag, rel=1e-8)
    # k*^2 coefficient of the growth-rate correction Im(omega_1)/omega_m: the quadratic in
    # k*^2 through k* = 0.005, 0.01, 0.02 (the O(k*^6) term left is ~1e-8 relative)
    ks = np.array([0.005, 0.01, 0.02])
    values = [(_projection_omega_1(k, eta) / omega_m).imag for k in ks]
    measured = np.polyfit(ks**2, values, 2)[1]
    corrected = ((sus.omega_1(1.0, eta) - sus.omega_1(0.0, eta)) / omega_m).imag
    assert measured == pytest.approx(corrected, rel=1e-6)
    # as printed, 3/8 in place of 9/2: wrong by far more than the tolerance
    j1, j2, l1 = sus.J1(eta), sus.J2(eta), sus.L1(eta)
    _, k_m = sus.isotropic_scales()
    printed = corrected + (4.5 - 0.375) * c.lambda2 * c.lambda3 * l1 * j2 / j1**3 * k_m**2 / omega_m
    assert abs(printed / measured - 1) > 0.5


def test_omega_1_at_eta_zero_in_closed_form():
    # K2/J1 = 4/7, L2/J1^2 = 50/7, L1 J2/J1^3 = 20/21 at eta = 0 (all from the moments of u)
    c = sus.coefficients()
    omega_m, _ = sus.isotropic_scales()
    exact = (60 / 7 * c.lambda3 - 3 * c.lambda1 / c.lambda2 - 9 / 7) / omega_m
    coefficient = ((sus.omega_1(1.0, 0.0) - sus.omega_1(0.0, 0.0)) / omega_m).imag
    assert coefficient == pytest.approx(exact, rel=1e-13)
    # the identity behind the corrected (5.56): <u^4 (1-u^2)^2 (3 + 4 eta (1-u^2))> = 3 J2
    for eta in (0.0, 0.3, 7.0, 1e3):
        avg = sus.orientation_average(
            lambda u, eta=eta: u**4 * (1 - u * u) ** 2 * (3 + 4 * eta * (1 - u * u)), eta)
        assert avg == pytest.approx(3 * sus.J2(eta), rel=1e-12)


@pytest.mark.parametrize("eta", [0.0, 0.7, 30.0])
def test_the_printed_bracket_of_5_40_is_an_erratum(eta):
    """(5.40) at k = 0: omega_0^2/(N lambda2) = -<Psi_0 (p.k)^2 [1 - 2 (p.z)^2]>, i.e.
    sigma_m^2 = 5 <(1-u^2)(1-2u^2)>/2 = 5 J1/2 (5.41), which the spectral solution confirms
    (claim ch5.base-state). As printed, with [1 - (p.z)^2], eta = 0 would give
    sigma_m = sqrt(4/3) instead of the Koch-Shaqfeh value 1."""
    # the phi-average of (p.k)^2 = sin^2(theta) cos^2(phi) is (1 - u^2)/2
    corrected = 5 * sus.orientation_average(lambda u: (1 - u * u) * (1 - 2 * u * u) / 2, eta)
    printed = 5 * sus.orientation_average(lambda u: (1 - u * u) ** 2 / 2, eta)
    assert math.sqrt(corrected) == pytest.approx(sus.long_wave_growth_rate(eta), rel=1e-13)
    # (the two brackets agree only as eta -> infinity, where u = cos(theta) -> 0)
    assert abs(math.sqrt(printed) / sus.long_wave_growth_rate(eta) - 1) > 2e-3
    if eta == 0.0:
        assert math.sqrt(printed) == pytest.approx(math.sqrt(4 / 3), rel=1e-14)


def test_regimes_at_the_corners_of_fig_5_9():
    assert sus.regime(1e6, 1e5) == "A"
    assert sus.regime(100.0, 1e7) == "B"
    assert sus.regime(0.1, 1e7) == "C"
    assert sus.regime(1e6, 1e3) == "D"
    assert sus.regime(0.1, 1e3) == "E"
    assert set(sus.REGIMES) == {"A", "B", "C", "D", "E"}


# ----------------------------------------------------------------------------------------
# validation
# ----------------------------------------------------------------------------------------
@pytest.mark.parametrize("call", [
    lambda: sus.J1(-1.0), lambda: sus.J1(np.nan), lambda: sus.J2(np.inf),
    lambda: sus.growth_rate(-0.1, 1.0), lambda: sus.growth_rate(0.1, -1.0),
    lambda: sus.base_state(np.nan, 1.0), lambda: sus.anisotropy_parameter(0.0, 1.0),
    lambda: sus.anisotropy_parameter(1.0, -1.0), lambda: sus.isotropic_scales(0.01, 0.0),
    lambda: sus.aligned_growth_rate(0.0), lambda: sus.aligned_growth_rate(1.0, alpha=4.0),
    lambda: sus.aligned_growth_rate(1.0, N=-1.0), lambda: sus.brownian_max_growth_rate(np.inf, 1),
    lambda: sus.flexible_max_growth_rate(1.0, 0.0), lambda: sus.coefficients(0.3),
    lambda: sus.orientation_function("J3", 1.0), lambda: sus.small_eta_form("J1", 5.0),
])
def test_invalid_inputs_raise_value_error(call):
    with pytest.raises(ValueError):
        call()


def test_error_message_names_the_parameter():
    with pytest.raises(ValueError, match=r"eta = -1.0 is outside the valid range \[0, inf\)"):
        sus.J1(-1.0)
