"""Tests of theory.operators: S, P [thesis eq. 4.10], Götz eigenvalues, appendix D forms."""

from fractions import Fraction

import mpmath as mp
import numpy as np
import pytest
from scipy.special import eval_sh_legendre

from theory import operators as op
from theory.exact_polynomials import evaluate, operator_P

S_POINTS = np.array([0.0, 0.013, 0.3, 0.5, 0.77, 0.999, 1.0])


def _mp_symbol_S(k, s, a, b):
    """Lambda_I(k, s) by mpmath quadrature at 30 digits (independent of Ci/Si)."""
    with mp.workdps(30):
        s = mp.mpf(s)
        f = lambda t: 0 if t == s else (mp.expj(k * (t - s)) - 1) / abs(t - s)   # noqa: E731
        pieces = int(abs(k)) // 3 + 4
        pts = sorted(set(mp.linspace(a, b, pieces)) | {s}) if a < s < b else mp.linspace(a, b,
                                                                                          pieces)
        return complex(mp.quad(f, pts))


@pytest.mark.parametrize("n", range(0, 21))
def test_S_legendre_eigenfunctions(n):
    # Götz: S[L_n] = lambda_n L_n exactly; quadrature and eval_sh_legendre round at ~1e-13.
    g = lambda x: eval_sh_legendre(n, x)   # noqa: E731
    got = op.S(g, S_POINTS)
    np.testing.assert_allclose(got, op.legendre_eigenvalue(n) * g(S_POINTS), rtol=0, atol=1e-12)


def test_legendre_eigenvalue_values():
    # exact harmonic numbers (Fractions) for small n, mpmath harmonic() at 30 digits beyond
    n = np.arange(0, 70)
    exact = [-2 * float(sum((Fraction(1, i) for i in range(1, m + 1)), Fraction(0))) for m in n]
    np.testing.assert_allclose(op.legendre_eigenvalue(n), exact, rtol=1e-15, atol=0)
    big = np.array([65, 1000, 10**6, 10**12])
    ref = [-2 * float(mp.harmonic(int(m))) for m in big]
    np.testing.assert_allclose(op.legendre_eigenvalue(big), ref, rtol=1e-14)
    assert op.legendre_eigenvalue(3) == pytest.approx(-11 / 3, rel=1e-15)


@pytest.mark.parametrize("bad", [-1, 1.5, np.nan, [2, -3]])
def test_legendre_eigenvalue_validation(bad):
    with pytest.raises(ValueError, match="n = "):
        op.legendre_eigenvalue(bad)


@pytest.mark.parametrize("interval", [(0.0, 1.0), (0.0, 0.5), (0.5, 1.0)])
@pytest.mark.parametrize("k", [1e-3, 1.0, 7.5, 40.0, 300.0, -12.0])
def test_symbol_S_exact_vs_mpmath_and_quadrature(interval, k):
    s = np.array([0.05, 0.2, 0.45, 0.5, 0.62, 0.93])
    exact = op.fourier_symbol_S(k, s, interval=interval)
    ref = np.array([_mp_symbol_S(k, si, *interval) for si in s])
    # Ci/Si via scipy: ~1e-15 relative to O(1) values (absolute, since Lambda -> 0 as k -> 0)
    np.testing.assert_allclose(exact, ref, rtol=1e-13, atol=1e-14)
    g = lambda x: np.exp(1j * k * x)   # noqa: E731
    quad = op.S(g, s, interval=interval, wavenumber=k) / g(s)
    # split Gauss-Legendre; the phases k s' round at ~eps |k|, hence the |k| in the bound
    np.testing.assert_allclose(quad, exact, rtol=0, atol=1e-14 * (100 + abs(k)))


@pytest.mark.parametrize("interval", [(0.0, 1.0), (0.0, 0.5), (0.5, 1.0)])
@pytest.mark.parametrize("k", [1.0, 7.5, 40.0, 300.0, -12.0])
def test_symbol_P_closed_form_vs_quadrature(interval, k):
    s = np.array([0.0, 0.05, 0.2, 0.45, 0.5, 0.62, 0.93, 1.0])
    g = lambda x: np.exp(1j * k * x)            # noqa: E731
    g_s = lambda x: 1j * k * np.exp(1j * k * x)  # noqa: E731
    sym = op.fourier_symbol_P(k, s, interval=interval)
    quad = op.P(g, g_s, s, interval=interval, wavenumber=k) / g(s)
    # quadrature: the divided difference loses ~eps |g| / h at the node nearest s (h ~ 1e-4
    # here), i.e. ~1e-11 relative to the size 2|k| of the symbol
    np.testing.assert_allclose(quad, sym, rtol=0, atol=1e-10 * max(1.0, abs(k)))
    closed = op.P_closed_form(g, g_s, s, interval=interval) / g(s)
    np.testing.assert_allclose(closed, sym, rtol=0, atol=1e-13 * max(1.0, abs(k)))


def test_P_polynomial_matches_exact_polynomials(rng):
    # exact rational P[g] for a random cubic/quartic in u = s - 1/2 [theory.exact_polynomials]
    coeffs = tuple(Fraction(int(c)) for c in rng.integers(-5, 6, size=6))
    dcoef = tuple(k * c for k, c in enumerate(coeffs))[1:]
    g = lambda x: evaluate(coeffs, x - 0.5)      # noqa: E731
    g_s = lambda x: evaluate(dcoef, x - 0.5)     # noqa: E731
    exact = evaluate(operator_P(coeffs), S_POINTS - 0.5)
    np.testing.assert_allclose(op.P_closed_form(g, g_s, S_POINTS), exact, rtol=0, atol=1e-13)
    # quadrature: rounding eps |g| / h_min, h_min ~ 1.4 dist / n^2 (dist = distance of s from
    # the nearer end, here >= 0.3 -> ~1e-12; at 0.013 from an end -> ~1e-9)
    inner = S_POINTS[[0, 2, 3, 4, 6]]
    np.testing.assert_allclose(op.P(g, g_s, inner), evaluate(operator_P(coeffs), inner - 0.5),
                               rtol=0, atol=1e-11)
    np.testing.assert_allclose(op.P(g, g_s, S_POINTS), exact, rtol=0, atol=1e-8)


def test_S_quadrature_converges_spectrally():
    # a non-polynomial analytic g: error falls geometrically with the node count
    g = lambda x: 1.0 / (1.3 - x)   # noqa: E731
    ref = op.S(g, 0.4, nodes=200)
    errs = [abs(op.S(g, 0.4, nodes=n) - ref) for n in (4, 8, 12, 16)]
    assert errs[-1] < 1e-12
    assert all(e2 < 0.05 * e1 for e1, e2 in zip(errs[:2], errs[1:3], strict=True))


@pytest.mark.parametrize("interval, s", [((0.0, 1.0), 0.3), ((0.0, 0.5), 0.2),
                                         ((0.5, 1.0), 0.7), ((0.0, 1.0), 0.5)])
@pytest.mark.parametrize("which", ["S", "P"])
def test_asymptotic_forms_error_decays_like_1_over_k(interval, s, which):
    # [thesis eq. D.1-D.2, D.8-D.11]: error O(1/(k Delta)); fit the per-decade maximum
    exact = {"S": op.fourier_symbol_S, "P": op.fourier_symbol_P}[which]
    asym = {"S": op.fourier_symbol_S_asymptotic, "P": op.fourier_symbol_P_asymptotic}[which]
    maxima = []
    for dec in range(2, 6):
        k = np.logspace(dec, dec + 1, 300)
        err = np.abs(exact(k, s, interval=interval) - asym(k, s, interval=interval))
        maxima.append(np.max(err / (2 * k) if which == "P" else err))
    slope = np.polyfit(np.arange(2, 6), np.log10(maxima), 1)[0]
    assert slope == pytest.approx(-1.0, abs=0.1)
    delta = min(s - interval[0], interval[1] - s)
    assert maxima[-1] < 4.0 / (1e5 * delta)   # |error| <~ 2/(k (s-a)) + 2/(k (b-s))


def test_asymptotic_outside_interval_D16_D18():
    # s in the trailing half, operator on the leading half: Lambda -> ln((1/2-s)/(1-s)) < 0
    s, k = 0.2, np.array([1e4, 1e5])
    lam = op.fourier_symbol_S(k, s, interval=(0.5, 1.0))
    asym = op.fourier_symbol_S_asymptotic(k, s, interval=(0.5, 1.0))
    np.testing.assert_allclose(asym, np.log(0.3 / 0.8))
    assert np.all(np.abs(lam - asym) < 1e-3)
    pi_ = op.fourier_symbol_P(k, s, interval=(0.5, 1.0)) / k
    assert np.all(np.abs(pi_) < 1e-3)


def test_half_interval_mean_symbol():
    # [thesis eq. D.19, 4.62]: the s-average of D.8 over (0, 1/2), by mpmath quadrature
    k = 37.0
    with mp.workdps(30):
        avg = 2 * mp.quad(lambda s: -2 * mp.euler - 2 * mp.log(k) - mp.log(s * (0.5 - s)),
                          [0, 0.25, 0.5])
    assert op.half_interval_mean_symbol_S(k) == pytest.approx(float(avg), rel=1e-14)
    kk = 3.0
    assert op.half_interval_mean_symbol_S(4 * np.pi * kk) == pytest.approx(
        -2 * np.log(2 * np.pi * kk * np.exp(-(1 - np.euler_gamma))), rel=1e-14)


def test_validation_and_endpoints_without_warnings():
    with pytest.raises(ValueError, match="interval"):
        op.S(np.exp, 0.3, interval=(1.0, 0.0))
    with pytest.raises(ValueError, match="s = "):
        op.S(np.exp, np.nan)
    with pytest.raises(ValueError, match="nodes"):
        op.S(np.exp, 0.3, nodes=1)
    with pytest.raises(ValueError, match="k = "):
        op.fourier_symbol_S_asymptotic(0.0, 0.3)
    with pytest.raises(ValueError, match="k = "):
        op.half_interval_mean_symbol_S(-1.0)
    # ends of the interval and k = 0: finite values, no floating-point error raised
    assert op.fourier_symbol_S(0.0, 0.3) == 0
    assert np.all(np.isfinite(op.fourier_symbol_P(5.0, np.array([0.0, 1.0]))))
    assert np.all(np.isfinite(op.S(np.exp, np.array([0.0, 1.0]))))


def _mp_symbol_P(k, s, a, b):
    """Pi_I(k, s) = 2 q(sbar - s) - q(b - s) - q(a - s), q(x) = (e^{ikx} - 1)/x, q(0) = ik,
    in mpmath at 60 digits (the closed form of P_closed_form, checked against quadrature
    in test_symbol_P_closed_form_vs_quadrature); the cancellation of the ik terms costs
    at most ~2 log10(1/k) of the 60 digits."""
    with mp.workdps(60):
        k, s, a, b = (mp.mpf(v) for v in (k, s, a, b))

        def q(x):
            return 1j * k if x == 0 else (mp.expj(k * x) - 1) / x
        return complex(2 * q(min(max(s, a), b) - s) - q(b - s) - q(a - s))


def _mp_symbol_S_series(k, s, a, b):
    """Lambda_I(k, s) = sign(k) [F(k(b - s)) - F(k(a - s))] (substituting xi = k (s' - s)
    in the definition) with F as its series sign(x) sum i^n x^n / (n n!), in mpmath at 60
    digits."""
    with mp.workdps(60):
        def F(x):
            return mp.sign(x) * mp.nsum(lambda n: (1j) ** n * x**n / (n * mp.factorial(n)),
                                        [1, mp.inf])
        k, s, a, b = (mp.mpf(v) for v in (k, s, a, b))
        return complex(mp.sign(k) * (F(k * (b - s)) - F(k * (a - s))))


#: Points inside, near the midpoint, near an end and outside; k across the switch of the
#: series (|k| max(|s - a|, |b - s|) = 1) and down to 1e-12.
SMALL_K = [1e-12, 1e-6, 1e-3, 0.5, 0.9999, 1.0, 1.0001, 1.5, 2.0, 3.0, -0.7]
SMALL_K_S = [0.0, 1e-9, 0.3, 0.5, 0.5 + 1e-10, 0.77, 1.0, -0.4, 1.9]


@pytest.mark.parametrize("interval", [(0.0, 1.0), (0.0, 0.5), (-0.5, 0.5)])
def test_symbol_P_small_k_against_mpmath(interval):
    # Defect: the closed form lost 3.9e-3 relative at (k, s) = (1e-6, 0.5) and returned 0 at
    # (1e-12, 0.5), where Pi = i k^3 / 12. Reference: mpmath at 60 digits (above). rtol
    # 4e-16 (10 + phase): a few roundings plus the rounding of the phases k (s - a).
    for k in SMALL_K:
        for s in SMALL_K_S:
            got = op.fourier_symbol_P(k, s, interval=interval)
            ref = _mp_symbol_P(k, s, *interval)
            phase = abs(k) * max(abs(s - interval[0]), abs(s - interval[1]))
            assert abs(got - ref) <= 4e-16 * (10 + phase) * abs(ref), (k, s, got, ref)
    assert op.fourier_symbol_P(1e-12, 0.5) == pytest.approx(1j * 1e-36 / 12, rel=1e-15)


@pytest.mark.parametrize("interval", [(0.0, 1.0), (0.0, 0.5), (-0.5, 0.5)])
def test_symbol_S_small_k_against_mpmath(interval):
    # Near the midpoint Im Lambda ~ k (a + b - 2 s) was a difference of two Si (1.9e-8
    # relative at k = 1e-12); the Taylor series in k keeps full accuracy. Reference: the
    # series definition of F in mpmath at 60 digits; rtol as for Pi.
    for k in SMALL_K:
        for s in SMALL_K_S:
            got = op.fourier_symbol_S(k, s, interval=interval)
            ref = _mp_symbol_S_series(k, s, *interval)
            phase = abs(k) * max(abs(s - interval[0]), abs(s - interval[1]))
            assert abs(got - ref) <= 4e-16 * (10 + phase) * abs(ref), (k, s, got, ref)


@pytest.mark.parametrize("bad", [3 + 1j, np.complex128(3.0), True, "3", {"n": 3}])
def test_legendre_eigenvalue_refuses_complex_and_non_numbers(bad):
    # 3 + 1j passed the integer check (its imaginary part was dropped with a warning).
    with pytest.raises(TypeError, match=r"^n = "):
        op.legendre_eigenvalue(bad)


def test_symbols_and_quadrature_refuse_overflowing_phases_and_node_counts():
    with pytest.raises(ValueError, match=r"^k = .*s = .*phase"):
        op.fourier_symbol_S(1e300, 1e300)
    with pytest.raises(ValueError, match=r"^k = .*s = .*phase"):
        op.fourier_symbol_P(1e300, -1e300)
    with pytest.raises(ValueError, match=r"^wavenumber = 1e\+300"):
        op.S(np.exp, 0.3, wavenumber=1e300)
    with pytest.raises(TypeError, match=r"^g = 'exp' is not callable"):
        op.S("exp", 0.3)
    # far from any overflow: finite, and k = 0 gives exactly 0
    assert op.fourier_symbol_S(0.0, 1e13) == 0 and op.fourier_symbol_P(0.0, -1e300) == 0
