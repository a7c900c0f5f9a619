"""Tests for theory.suspension_direct_effects: direct effects of flexibility and Brownian
motion on the suspension instability, the aligned state and the phase diagram
[thesis 5.3.4, 5.3.5, fig. 5.9]."""

import math

import mpmath as mp
import numpy as np
import pytest
import sympy as sp

from theory import suspension as sus
from theory import suspension_averages as averages
from theory import suspension_direct_effects as de
from theory import suspension_dispersion as dispersion

mp.mp.dps = 30


# ----------------------------------------------------------------------------------------
# aligned state, corrections, phase diagram
# ----------------------------------------------------------------------------------------
def test_aligned_growth_rate():
    omega_m, _ = sus.isotropic_scales()
    A = sus.coefficients().A
    for beta in (1e-8, 0.1, 1.0, 1e8):
        x = mp.mpf(A) / (2 * mp.mpf(beta) * mp.mpf(omega_m))
        assert de.aligned_growth_rate(beta) == pytest.approx(
            float(-x + mp.sqrt(x * x + mp.mpf(5) / 2)), rel=1e-14)
    assert de.aligned_growth_rate(1e300) == pytest.approx(math.sqrt(2.5), rel=1e-15)
    assert de.aligned_growth_rate(1.0, alpha=0.0) == 0.0
    assert de.aligned_growth_rate(1.0, alpha=1.0) < de.aligned_growth_rate(1.0)
    # the first-order correction equals the eta -> infinity limit of (5.67)
    beta = 1e4
    first = de.flexible_max_growth_rate(beta, 1e6)
    assert de.aligned_growth_rate(beta) - first == pytest.approx(0.0, abs=2e-6)
    w = de.aligned_frequency(2.0, 1.0, alpha=0.5)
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
        assert abs(de.brownian_max_growth_rate(Pe, 0.0) - exact) < 0.6 * x * x
    assert de.omega_1(0.0, 0.0) == pytest.approx(-0.5j * lam3 * 6, rel=1e-14)
    # (5.66) and (5.67) are one expansion at fixed eta
    for eta in (0.1, 3.0):
        beta = 5.0
        Pe = 4 * lam3 * beta * eta / sus.coefficients().A
        assert de.flexible_max_growth_rate(beta, eta) == pytest.approx(
            de.brownian_max_growth_rate(Pe, eta), rel=1e-14)
        assert de.asymptotic_max_growth_rate(beta, Pe) == pytest.approx(
            de.brownian_max_growth_rate(Pe, eta), rel=1e-13)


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
    om = 1j * float(dispersion.growth_rate(k_star, eta)) * omega_m
    vals = [np.sum(W * f(TH, PH, k_star * k_m, om, eta, float(sus.base_state_normalization(eta))))
            for f in (den, num_g, num_h)]
    return -1j * (vals[1] - vals[2]) / vals[0]


@pytest.mark.parametrize("eta", [0.0, 1.0, 5.0])
def test_omega_1_matches_the_projection_5_54_and_corrects_the_printed_5_65(eta):
    omega_m, _ = sus.isotropic_scales()
    c = sus.coefficients()
    w0 = _projection_omega_1(0.004, eta)
    assert abs(w0.real) < 1e-12 * abs(w0)                  # a pure growth-rate correction
    assert w0.imag == pytest.approx(de.omega_1(0.004, eta).imag, rel=1e-8)
    # k*^2 coefficient of the growth-rate correction Im(omega_1)/omega_m: the quadratic in
    # k*^2 through k* = 0.005, 0.01, 0.02 (the O(k*^6) term left is ~1e-8 relative)
    ks = np.array([0.005, 0.01, 0.02])
    values = [(_projection_omega_1(k, eta) / omega_m).imag for k in ks]
    measured = np.polyfit(ks**2, values, 2)[1]
    corrected = ((de.omega_1(1.0, eta) - de.omega_1(0.0, eta)) / omega_m).imag
    assert measured == pytest.approx(corrected, rel=1e-6)
    # as printed, 3/8 in place of 9/2: wrong by far more than the tolerance
    j1, j2, l1 = averages.J1(eta), averages.J2(eta), averages.L1(eta)
    _, k_m = sus.isotropic_scales()
    printed = corrected + (4.5 - 0.375) * c.lambda2 * c.lambda3 * l1 * j2 / j1**3 * k_m**2 / omega_m
    assert abs(printed / measured - 1) > 0.5


def test_omega_1_at_eta_zero_in_closed_form():
    # K2/J1 = 4/7, L2/J1^2 = 50/7, L1 J2/J1^3 = 20/21 at eta = 0 (all from the moments of u)
    c = sus.coefficients()
    omega_m, _ = sus.isotropic_scales()
    exact = (60 / 7 * c.lambda3 - 3 * c.lambda1 / c.lambda2 - 9 / 7) / omega_m
    coefficient = ((de.omega_1(1.0, 0.0) - de.omega_1(0.0, 0.0)) / omega_m).imag
    assert coefficient == pytest.approx(exact, rel=1e-13)
    # the identity behind the corrected (5.56): <u^4 (1-u^2)^2 (3 + 4 eta (1-u^2))> = 3 J2
    for eta in (0.0, 0.3, 7.0, 1e3):
        avg = averages.orientation_average(
            lambda u, eta=eta: u**4 * (1 - u * u) ** 2 * (3 + 4 * eta * (1 - u * u)), eta)
        assert avg == pytest.approx(3 * averages.J2(eta), rel=1e-12)




def test_regimes_at_the_corners_of_fig_5_9():
    assert de.regime(1e6, 1e5) == "A"
    assert de.regime(100.0, 1e7) == "B"
    assert de.regime(0.1, 1e7) == "C"
    assert de.regime(1e6, 1e3) == "D"
    assert de.regime(0.1, 1e3) == "E"
    assert set(de.REGIMES) == {"A", "B", "C", "D", "E"}




# ----------------------------------------------------------------------------------------
# validation and extremes
# ----------------------------------------------------------------------------------------
@pytest.mark.parametrize("call, name", [
    (lambda: de.aligned_growth_rate(0.0), "beta"),
    (lambda: de.aligned_growth_rate(1.0, alpha=4.0), "alpha"),
    (lambda: de.aligned_growth_rate(1.0, N=-1.0), "N"),
    (lambda: de.aligned_growth_rate(1.0, N=[1.0, 2.0]), "N"),
    (lambda: de.aligned_frequency("1", 1.0), "k_star"),
    (lambda: de.brownian_max_growth_rate(np.inf, 1), "Pe"),
    (lambda: de.brownian_max_growth_rate(1e6, 1j), "eta"),
    (lambda: de.flexible_max_growth_rate(1.0, 0.0), "eta"),
    (lambda: de.flexible_max_growth_rate({}, 1.0), "beta"),
    (lambda: de.omega_1(0.1, 1.0, epsilon=0.3), "epsilon"),
    (lambda: de.omega_1(None, 1.0), "k_star"),
    (lambda: de.direct_effect_sizes(1.0, "1e6"), "Pe"),
    (lambda: de.regime(1.0, 1e6, threshold=0.0), "threshold"),
    (lambda: de.regime(1.0, 1e6, threshold=[0.01, "x"]), "threshold"),
])
def test_invalid_inputs_name_the_parameter(call, name):
    with pytest.raises((TypeError, ValueError), match=rf"^{name} = "):
        call()


def test_omega_1_for_huge_wavenumbers_is_imaginary_infinity():
    # Regression: omega_1(1e300, 1.0) was nan (1j * inf). omega_1 is -i[... + k*^2 (...)]:
    # purely imaginary, with the sign of the finite k*^2 coefficient (positive here).
    w = de.omega_1(1e300, 1.0)
    assert w.real == 0.0 and w.imag == math.inf
    assert (de.omega_1(1.0, 1.0) - de.omega_1(0.0, 1.0)).imag > 0


@pytest.mark.parametrize("N", [1e-300, 1.0, 1e300])
def test_omega_1_over_the_range_of_N_against_mpmath(N):
    # The corrected (5.65) evaluated in mpmath at 30 digits from the same J, K, L (floats):
    # rtol 1e-13. For N = 1e-300, lambda2 lambda3 / N alone would overflow; k^2 carries N.
    eta, k_star, eps = 0.7, 0.3, 0.01
    c = sus.coefficients(eps)
    _, k_m = sus.isotropic_scales(eps, N)
    j1, j2, k1, k2, l1, l2 = (mp.mpf(float(f(eta))) for f in (
        averages.J1, averages.J2, averages.K1, averages.K2, averages.L1, averages.L2))
    with mp.workdps(30):
        lam1, lam2, lam3, n = (mp.mpf(x) for x in (c.lambda1, c.lambda2, c.lambda3, N))
        ksq = (mp.mpf(k_star) * mp.sqrt(3 * n / lam2)) ** 2
        bracket = (-lam2 * lam3 / n * l2 / j1**2 + lam1 * k1 / j1 + 3 * lam2 / 4 * k2 / j1
                   + 9 * lam2 * lam3 / (2 * n) * l1 * j2 / j1**3)
        ref = -(lam3 / 2 * l1 / j1 + ksq * bracket)
    w = de.omega_1(k_star, eta, eps, N)
    assert w.real == 0.0
    assert w.imag == pytest.approx(float(ref), rel=1e-13)
    assert k_m > 0


def test_aligned_growth_rate_for_tiny_beta():
    # x = A/(2 omega_m beta) -> infinity: sigma = q/(x + sqrt(x^2 + q)) ~ q/(2x), q = 5/2,
    # against mpmath at 30 digits (rtol 1e-14); subnormal beta no longer overflows.
    omega_m, _ = sus.isotropic_scales()
    A = sus.coefficients().A
    for beta in (1e-300, 1e-100):
        with mp.workdps(30):
            x = mp.mpf(A) / (2 * mp.mpf(omega_m) * mp.mpf(beta))
            ref = mp.mpf(5) / 2 / (x + mp.sqrt(x * x + mp.mpf(5) / 2))
        assert de.aligned_growth_rate(beta) == pytest.approx(float(ref), rel=1e-14)
    assert 0.0 <= de.aligned_growth_rate(5e-324) < 1e-300


def test_aligned_frequency_for_huge_wavenumbers():
    # The real part -lambda1 k* k_m cos(alpha) / omega_m exceeds the float range for
    # k* = 1.7e308 (exact: -inf); the growth rate is unchanged.
    w = de.aligned_frequency(1.7e308, 1.0, alpha=0.5)
    assert w.real == -math.inf
    assert w.imag == pytest.approx(de.aligned_growth_rate(1.0, alpha=0.5), rel=1e-15)


def test_regime_and_asymptotic_rate_beyond_eta_max():
    # beta = 1e-300 at Pe = 1e6 gives eta ~ 5e302 > ETA_MAX: the regime needs only the
    # saturated base-state enhancement (sqrt(5/2) - 1, reached to rounding at ETA_MAX), the
    # first-order rate is refused with a message naming beta and Pe.
    assert de.regime(1e-300, 1e6) == "C"
    assert de.regime(1e-300, 1e3) == "E"
    with pytest.raises(ValueError, match=r"^beta = 1e-300, Pe = 1000000.0 "):
        de.asymptotic_max_growth_rate(1e-300, 1e6)
    # thresholds broadcast with beta and Pe
    assert list(de.regime(1e6, 1e5, threshold=np.array([1e-8, 0.01]))) == ["E", "A"]


def test_direct_effect_sizes_are_named():
    omega_m, _ = sus.isotropic_scales()
    co = sus.coefficients()
    sizes = de.direct_effect_sizes(2.0, 1e6)
    assert sizes.brownian == pytest.approx(3 * co.lambda3 / (omega_m * 1e6), rel=1e-15)
    assert sizes.flexibility == pytest.approx(co.A / (2 * omega_m * 2.0), rel=1e-15)


def test_first_order_rates_without_intermediate_overflow():
    # (5.66)-(5.67) at extreme N, eta and Pe: the corrections are finite (regression: the
    # product A/(8 omega_m) * L1/J1 overflowed before the division by eta). mpmath at
    # 30 digits from the same float L1/J1, sigma_m: rtol 1e-14.
    eps, N, eta, beta = 0.1, 1e-162, 1e229, 1.0
    co = sus.coefficients(eps)
    omega_m, _ = sus.isotropic_scales(eps, N)
    ratio = mp.mpf(float(averages.L1(eta) / averages.J1(eta)))
    sigma_m = float(dispersion.long_wave_growth_rate(eta))
    with mp.workdps(30):
        ref = sigma_m - mp.mpf(co.A) / (8 * mp.mpf(omega_m) * eta) * ratio / beta
    assert de.flexible_max_growth_rate(beta, eta, eps, N) == pytest.approx(float(ref), rel=1e-14)
    Pe = 1e300
    with mp.workdps(30):
        ref = sigma_m - mp.mpf(co.lambda3) / (2 * mp.mpf(omega_m)) * ratio / Pe
    assert de.brownian_max_growth_rate(Pe, eta, eps, N) == pytest.approx(float(ref), rel=1e-14)
