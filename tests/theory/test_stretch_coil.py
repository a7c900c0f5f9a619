"""Tests for theory.stretch_coil: stochastic Ginzburg–Landau amplitude [thesis 2.6.2]."""

import functools
import math

import mpmath as mp
import numpy as np
import pytest
from scipy import integrate

from theory import stretch_coil as sc

#: (gamma, omega): physical-like (gamma ~ 3.5, omega 5...100) and extreme.
COEFFS = [(3.5, 5.0), (3.5, 100.0), (1e-3, 1e4), (1e3, 1e-3)]
SIGMAS = [1e-8, 1e-5, 1e-2, 1.0, 2.04, 1e3]
M_MAG = [1e-12, 1e-8, 1e-4, 1e-2, 0.3, 1.0, 3.0, 30.0, 1e3, 1e5, 1e8]
MS = [0.0] + M_MAG + [-v for v in M_MAG]


@functools.cache
def mp_moments(m, gamma, omega, sigma):
    """(log N, <a>) by mpmath quadrature of eq. 2.50 over [0, inf) at 30 digits.

    Breakpoints at the peak a* = sqrt(p/2q) and a few widths around it keep mp.quad
    on the narrow Gaussian of large m gamma / sqrt(omega sigma).
    """
    with mp.workdps(30):
        m, gamma, omega, sigma = (mp.mpf(v) for v in (m, gamma, omega, sigma))
        p, q = m * gamma / sigma, omega / sigma
        peak = mp.sqrt(p / (2 * q)) if p > 0 else mp.mpf(0)
        shift = p**2 / (4 * q) if p > 0 else mp.mpf(0)
        w = 1 / mp.sqrt(abs(p) + mp.sqrt(q))
        pts = {mp.mpf(0), peak}
        for k in (3, 10, 40):
            pts.update(v for v in (peak - k * w, peak + k * w) if v > 0)
        pts = sorted(pts) + [mp.inf]

        def f(a):
            # p a^2 - q a^4 - shift, written as -q (a^2 - a*^2)^2 for p > 0 so that 30 digits
            # are not lost to the cancellation of terms ~ kappa^2 (1e27 on this grid)
            if p > 0:
                return mp.exp(-q * (a**2 - peak**2) ** 2)
            return mp.exp(p * a**2 - q * a**4)

        n = mp.quad(f, pts)
        mean = mp.quad(lambda a: a * f(a), pts) / n
        return float(mp.log(n) + shift), float(mean)


def grid():
    for gamma, omega in COEFFS:
        for sigma in SIGMAS:
            for m in MS:
                yield m, gamma, omega, sigma


@pytest.mark.parametrize("sigma", SIGMAS)
@pytest.mark.parametrize("gamma,omega", COEFFS)
def test_mean_matches_mpmath_quadrature(gamma, omega, sigma):
    # Reference: mp.quad of a psi_S and psi_S (eq. 2.50) at 30 digits; rtol 1e-12 (the brief's
    # target; the observed worst case over this grid is 2.6e-14).
    expected = [mp_moments(m, gamma, omega, sigma)[1] for m in MS]
    got = sc.mean_amplitude(np.array(MS), gamma, omega, sigma)
    np.testing.assert_allclose(got, expected, rtol=1e-12, atol=0)


@pytest.mark.parametrize("sigma", SIGMAS)
@pytest.mark.parametrize("gamma,omega", COEFFS)
def test_log_normalization_matches_mpmath(gamma, omega, sigma):
    # Reference: log of mp.quad(psi_S N) at 30 digits. log N grows like kappa^2/4 (1e23 at the
    # grid's largest kappa), so compare it with rtol 1e-13 and, near log N = 0, atol 1e-13.
    expected = np.array([mp_moments(m, gamma, omega, sigma)[0] for m in MS])
    got = sc.log_normalization(np.array(MS), gamma, omega, sigma)
    np.testing.assert_allclose(got, expected, rtol=1e-13, atol=1e-13)


def test_printed_mean_formula_agrees_with_quadrature():
    # Reference: eqs. 2.51-2.52 transcribed as printed (mpmath, 30 digits) against mp.quad.
    # They agree: no erratum in the printed constants, sign or branches.
    def printed(m, gamma, omega, sigma):
        # 80 digits: 1 + erf(z) cancels for z = gamma m / 2 sqrt(omega sigma) ~ -8 (m = -30)
        with mp.workdps(80):
            m, gamma, omega, sigma = (mp.mpf(v) for v in (m, gamma, omega, sigma))
            x = gamma**2 * m**2 / (8 * omega * sigma)
            g = (mp.sqrt(2) / mp.pi * mp.besselk(0.25, x) if m < 0
                 else mp.besseli(-0.25, x) + mp.besseli(0.25, x))
            return float(mp.sqrt(2 * sigma / (gamma * abs(m) * mp.pi)) * mp.exp(x)
                         * (1 + mp.erf(gamma * m / (2 * mp.sqrt(omega * sigma)))) / g)

    for m in (-30.0, -1.0, -0.01, 0.01, 0.5, 1.0, 3.0, 30.0):
        ref = mp_moments(m, 3.5, 20.0, 2.04)[1]
        assert printed(m, 3.5, 20.0, 2.04) == pytest.approx(ref, rel=1e-13)


def test_density_matches_mpmath_pointwise():
    # Reference: exp(p a^2 - q a^4) / N with N from mp.quad (30 digits); rtol 1e-12.
    # kappa stays moderate here: at kappa >> 1 the density at a given float a is
    # ill-conditioned (d ln psi / d ln a ~ kappa^2 near the peak), not the implementation.
    gamma, omega, sigma = 3.5, 20.0, 2.04
    for m in (-50.0, -1.0, -1e-9, 0.0, 1e-9, 1.0, 5.0, 50.0):
        log_n, _ = mp_moments(m, gamma, omega, sigma)
        a = np.array([0.0, 1e-3, 0.1, 0.3, 0.5, 0.8, 1.2])
        with mp.workdps(30):
            expected = [float(mp.exp((m * gamma * mp.mpf(v) ** 2 - omega * mp.mpf(v) ** 4)
                                     / sigma - log_n)) for v in a]
        np.testing.assert_allclose(sc.amplitude_density(a, m, gamma, omega, sigma), expected,
                                   rtol=1e-12, atol=0)


@pytest.mark.parametrize("m,sigma", [(-1e8, 1e-8), (-1.0, 1.0), (0.0, 1e-8), (0.0, 1e3),
                                     (1.0, 2.04), (1e3, 1e-8), (1e8, 1e3)])
def test_density_is_normalized(m, sigma):
    # Reference: the definition int_0^inf psi_S da = 1; scipy.quad over [0, peak +- 60 widths];
    # rtol 1e-9 (quadrature tolerance; the density is ill-conditioned at kappa ~ 1e12).
    gamma, omega = 3.5, 20.0
    p, q = m * gamma / sigma, omega / sigma
    peak = math.sqrt(p / (2 * q)) if p > 0 else 0.0
    w = 1 / math.sqrt(abs(p) + math.sqrt(q))
    lo, hi = max(peak - 60 * w, 0.0), peak + 60 * w

    def f(a):
        return float(sc.amplitude_density(a, m, gamma, omega, sigma))

    total, _ = integrate.quad(f, lo, hi, points=[peak] if peak > lo else None,
                              epsabs=0, epsrel=1e-11, limit=200)
    assert total == pytest.approx(1.0, rel=1e-9)


def test_threshold_limit_and_continuity():
    # Reference: at m = 0, <a> = sqrt(pi) / (4 Gamma(5/4)) (sigma/omega)^{1/4} (mpmath);
    # <a> is analytic in m, so m = +-1e-12 ... differ by O(kappa) only: rtol 1e-15 / 1e-11.
    gamma, omega, sigma = 3.5, 20.0, 2.04
    with mp.workdps(30):
        exact = float(mp.sqrt(mp.pi) / (4 * mp.gamma(1.25)) * (mp.mpf(sigma) / omega) ** 0.25)
    assert sc.mean_amplitude(0.0, gamma, omega, sigma) == pytest.approx(exact, rel=1e-15)
    assert sc.mean_amplitude_at_threshold(omega, sigma) == pytest.approx(exact, rel=1e-15)
    for eps in (5e-324, 1e-300, 1e-12):
        for sign in (1.0, -1.0):
            assert sc.mean_amplitude(sign * eps, gamma, omega, sigma) == pytest.approx(
                exact, rel=1e-11)
    # slope across m = 0 is smooth: central and one-sided differences agree
    h = 1e-6
    up = sc.mean_amplitude(h, gamma, omega, sigma) - exact
    down = exact - sc.mean_amplitude(-h, gamma, omega, sigma)
    assert up == pytest.approx(down, rel=1e-5)


@pytest.mark.parametrize("kappa_switch", [1.0, 1e3])
def test_continuity_across_branch_switches(kappa_switch):
    # Reference: mp.quad (30 digits). Across each switch of method (series/Bessel at
    # |kappa| = 1, Bessel/asymptotic at 1e3) both sides, kappa (1 -+ 1e-9), match the
    # quadrature to rtol 1e-13 for both signs, so the jump is below the method accuracy.
    gamma, omega, sigma = 3.5, 20.0, 2.04
    m0 = kappa_switch * math.sqrt(omega * sigma) / gamma
    for sign in (1.0, -1.0):
        ms = sign * m0 * np.array([1 - 1e-9, 1 + 1e-9])
        expected = [mp_moments(float(m), gamma, omega, sigma)[1] for m in ms]
        np.testing.assert_allclose(sc.mean_amplitude(ms, gamma, omega, sigma), expected,
                                   rtol=1e-13, atol=0)


def test_sigma_quarter_scaling_at_threshold():
    # Reference: <a>(m=0) is exactly proportional to sigma^{1/4} (dimensional analysis);
    # rtol 1e-14 (a few roundings).
    sigmas = np.logspace(-8, 3, 12)
    vals = sc.mean_amplitude(0.0, 3.5, 20.0, sigmas)
    np.testing.assert_allclose(vals / sigmas**0.25, vals[0] / sigmas[0] ** 0.25, rtol=1e-14)
    slope = np.polyfit(np.log(sigmas), np.log(vals), 1)[0]
    assert slope == pytest.approx(0.25, abs=1e-12)


def test_deterministic_limit():
    # Reference: sigma -> 0 gives the pitchfork sqrt(gamma m / 2 omega) for m > 0 with the
    # relative correction 1/(1 + 3/(4k^2) + 105/(32k^4)) (Laplace expansion), and
    # sqrt(sigma/(pi gamma |m|)) -> 0 for m < 0.
    gamma, omega, m = 3.5, 20.0, 2.0
    branch = math.sqrt(gamma * m / (2 * omega))
    assert sc.pitchfork_amplitude(m, gamma, omega) == pytest.approx(branch, rel=1e-15)
    assert sc.pitchfork_amplitude(-m, gamma, omega) == 0.0
    for sigma in (1e-4, 1e-8, 1e-12, 1e-100):
        kappa = m * gamma / math.sqrt(omega * sigma)
        k2 = kappa**2
        assert sc.mean_amplitude(m, gamma, omega, sigma) == pytest.approx(
            branch / (1 + 0.75 / k2 + 105 / (32 * k2**2)), rel=1e-11)
        # m < 0: <a> = sqrt(sigma/(pi gamma |m|)) (1 - 2/k^2 + 12/k^4)/(1 - 3/(4k^2) + 105/(32k^4))
        # (Watson's lemma, k = |kappa| >= 156 here, next terms ~ 1e2 / k^6 < 1e-11)
        half_gauss = math.sqrt(sigma / (math.pi * gamma * m))
        below = sc.mean_amplitude(-m, gamma, omega, sigma)
        assert below == pytest.approx(half_gauss * (1 - 2 / k2 + 12 / k2**2)
                                      / (1 - 0.75 / k2 + 105 / (32 * k2**2)), rel=1e-11)
    assert sc.mean_amplitude(-m, gamma, omega, 1e-100) < 1e-50


def test_extreme_inputs_raise_no_floating_point_errors():
    # conftest sets np.seterr(all="raise"): any overflow/invalid here would fail the test.
    for m, gamma, omega, sigma in [(1e300, 1e300, 1.0, 1e-300), (-1e300, 1e300, 1e-3, 1e-300),
                                   (1e-300, 1e-300, 1e300, 1e300), (1e8, 3.5, 5.0, 1e-8)]:
        v = sc.mean_amplitude(m, gamma, omega, sigma)
        assert np.isfinite(v) and v >= 0
    dens = sc.amplitude_density([0.0, 1.0, 1e300], 1e8, 3.5, 5.0, 1e-8)
    assert np.all(np.isfinite(dens)) and dens[-1] == 0.0
    assert np.isfinite(sc.log_normalization(1e8, 3.5, 5.0, 1e-8))
    assert sc.amplitude_density(1e300, -1e8, 3.5, 5.0, 1e-8) == 0.0


def test_vectorized_broadcasting():
    m = np.linspace(-3, 3, 5)[:, None]
    sigma = np.array([0.1, 1.0, 10.0])
    out = sc.mean_amplitude(m, 3.5, 20.0, sigma)
    assert out.shape == (5, 3)
    assert out[2, 1] == sc.mean_amplitude(0.0, 3.5, 20.0, 1.0)
    assert sc.amplitude_density(np.linspace(0, 1, 4)[:, None], m.T, 3.5, 20.0, 1.0).shape == (4, 5)
    assert isinstance(sc.mean_amplitude(1.0, 3.5, 20.0, 1.0), float)


@pytest.mark.parametrize("call,name", [
    (lambda: sc.mean_amplitude(np.nan, 3.5, 20.0, 1.0), "m"),
    (lambda: sc.mean_amplitude(1.0, 0.0, 20.0, 1.0), "gamma"),
    (lambda: sc.mean_amplitude(1.0, 3.5, -1.0, 1.0), "omega"),
    (lambda: sc.mean_amplitude(1.0, 3.5, 20.0, 0.0), "sigma"),
    (lambda: sc.mean_amplitude(1.0, 3.5, 20.0, np.inf), "sigma"),
    (lambda: sc.amplitude_density(-0.1, 1.0, 3.5, 20.0, 1.0), "a"),
    (lambda: sc.amplitude_density(np.inf, 1.0, 3.5, 20.0, 1.0), "a"),
    (lambda: sc.amplitude_density(1.0, 1e300, 1e300, 1e-3, 1e-300), "m"),
    (lambda: sc.mean_amplitude_at_threshold(0.0, 1.0), "omega"),
    (lambda: sc.pitchfork_amplitude(1.0, 3.5, 0.0), "omega"),
    (lambda: sc.mean_amplitude(1e300, 1e300, 1e-300, 1.0), "m"),   # <a> ~ 1e450
])
def test_validation(call, name):
    with pytest.raises(ValueError, match=rf"^{name} = "):
        call()


# -- landau_constants ------------------------------------------------------------------------
def test_landau_constants_from_the_first_buckling_mode():
    # References: A1 = int phi phi'''' = int phi''^2 by parts with free ends (evaluated
    # here from the mode's second derivative, independent of the L[phi] route used by the
    # implementation; rtol 1e-10); sigma = 2 lambda1 L/lp = 2.04 at lp/L = 10 (thesis fig.
    # 2.16 caption); mu_cr ~ 1478 (thesis 2.6.2).
    from theory.eigen import buckling_modes
    from theory.stretch_coil import landau_constants

    k = landau_constants(0.01, 10.0)
    mode = buckling_modes(0.01, 1)
    x, w = np.polynomial.legendre.leggauss(200)
    s, w = 0.5 * x, 0.5 * w
    assert w @ mode.mode(0, s) ** 2 == pytest.approx(1.0, rel=1e-12)
    assert k.A1 == pytest.approx(w @ mode.mode(0, s, 2) ** 2, rel=1e-10)
    assert round(k.sigma, 2) == 2.04 and k.mu_cr == pytest.approx(1478, abs=0.5)
    assert k.gamma == pytest.approx(k.A1 * (np.log(1e4) + 1) / k.mu_cr, rel=1e-14)
    assert k.gamma > 0 and k.omega > 0 and k.A2 > 0
    assert landau_constants(0.01, 100.0).sigma == pytest.approx(k.sigma / 10, rel=1e-14)


def test_landau_constants_do_not_depend_on_the_eigen_method():
    # Independent discretization: Hermite FEM (O(h^4)) modes; A1, A2 agree to 1e-5.
    from theory.eigen import buckling_modes
    from theory.parameters import Slenderness
    from theory.stretch_coil import landau_constants

    k = landau_constants(0.01, 10.0)
    fem = buckling_modes(0.01, 1, method="fem", rtol=1e-7)
    s = np.linspace(-0.5, 0.5, 4001)
    phi, phi_s, phi_ss = (np.real(fem.mode(0, s, d)) for d in range(3))
    sl = Slenderness(0.01)
    L = phi + 0.5 * sl.lambda1 / (sl.lambda1 + sl.lambda2) * (s * s - 0.25) * phi_ss + s * phi_s
    phi4 = fem.eigenvalues[0].real / sl.lambda1 * L
    A2 = np.trapezoid(phi * phi_s**2 * phi4, s)
    assert k.A2 == pytest.approx(A2, rel=1e-5)


def test_landau_constants_validate_inputs():
    from theory.stretch_coil import landau_constants

    with pytest.raises(ValueError, match="lp_over_L"):
        landau_constants(0.01, -1.0)
    with pytest.raises(ValueError, match="epsilon"):
        landau_constants(0.7, 10.0)


@pytest.mark.parametrize("epsilon", [0.3, math.exp(-1.5), 0.0])
def test_landau_constants_need_positive_lambda2(epsilon):
    # omega = lambda2 A2 / 2 with lambda2 = ln(1/eps^2) - 3 < 0 for eps > e^{-3/2}: the old
    # code returned a negative omega at eps = 0.3.
    from theory.stretch_coil import landau_constants

    with pytest.raises(ValueError, match=r"^epsilon = .*\(0, 0\.22313\)"):
        landau_constants(epsilon, 10.0)


@pytest.mark.parametrize("nodes", [2, 69, 2.5, True, "200", 10**6])
def test_landau_constants_validate_quadrature_nodes(nodes):
    # 2 nodes gave wrong-sign constants and 2.5 was truncated: the integrand of A2 has
    # degree 4 d - 2 (d = 35 at eps = 0.01), so at least 2 d = 70 nodes are needed.
    from theory.stretch_coil import landau_constants

    with pytest.raises(ValueError, match=r"^quadrature_nodes = "):
        landau_constants(0.01, 10.0, quadrature_nodes=nodes)


def test_landau_constants_quadrature_is_exact_and_cheap():
    # Reference: the same integrals with 2000 nodes (exact for the polynomial mode, like the
    # default 2 d nodes: they agree to rounding, rtol 1e-12). 2000 nodes took 15 s before
    # (numpy's leggauss); scipy's roots_legendre makes it well under a second.
    import time

    from theory.stretch_coil import landau_constants

    default = landau_constants(0.01, 10.0)
    start = time.perf_counter()
    many = landau_constants(0.01, 10.0, quadrature_nodes=2000)
    assert time.perf_counter() - start < 5.0          # measured 0.1 s; slack for load
    assert default.quadrature_nodes == 2 * (default.resolution - 1)
    for name in ("A1", "A2", "gamma", "omega"):
        assert getattr(many, name) == pytest.approx(getattr(default, name), rel=1e-12)
