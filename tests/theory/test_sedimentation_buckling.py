"""Tests of theory.sedimentation_buckling: Fourier stability of a sedimenting filament
[thesis 4.4.1, eq. 4.47-4.67]."""

import math

import mpmath as mp
import numpy as np
import pytest
import sympy as sp

from theory import sedimentation_buckling as sb

HALVES = {"trailing": (0, sp.Rational(1, 2)), "leading": (sp.Rational(1, 2), 1)}
STIFFNESS = ["constant", "uniform-material"]
PAIRS = [(1, 1), (2, 2), (3, 5), (2, -1), (4, 1), (-3, 2), (7, 7), (1, 0)]
X = sp.symbols("s", real=True)
T0 = X * (1 - X) * (1 - 2 * X)
B = {"constant": sp.Integer(1), "uniform-material": 16 * X**2 * (1 - X) ** 2}


def _sympy_coefficient(op, k, m, half):
    """2 int_half op[e^{4 pi i m s}] e^{-4 pi i k s} ds, integrated exactly by sympy."""
    u = sp.exp(4 * sp.pi * sp.I * m * X)
    expr = sp.diff(T0 * sp.diff(u, X), X) if op == "tension" else \
        sp.diff(B[op] * sp.diff(u, X, 2), X, 2)
    integrand = sp.expand(sp.simplify(expr / u)) * sp.exp(4 * sp.pi * sp.I * (m - k) * X)
    return complex(sp.N(2 * sp.integrate(integrand, (X, *HALVES[half])), 30))


# ----------------------------------------------------------------------------------------
# base state [thesis eq. 4.47-4.49]
# ----------------------------------------------------------------------------------------
def test_base_state_tension_solves_its_equation():
    # sympy: T_s = 1 + F_g, F_g = -6 s(1-s), T(0) = 0 [eq. 4.48-4.49], then T(1) = 0;
    # float comparison rtol 1e-14 (a cubic, a few roundings).
    s = sp.symbols("s")
    T = sp.integrate(1 - 6 * s * (1 - s), (s, 0, s))
    assert sp.simplify(T.subs(s, 1)) == 0
    pts = np.array([0.0, 0.2, 0.5, 0.7, 1.0])
    expected = [float(T.subs(s, sp.Float(p))) for p in pts]
    np.testing.assert_allclose(sb.base_state_tension(pts), expected, rtol=1e-14, atol=1e-16)
    # Tensile trailing half, compressive leading half.
    assert sb.base_state_tension(0.25) > 0 > sb.base_state_tension(0.75)


@pytest.mark.parametrize("epsilon", [1e-300, 0.01, 0.49])
def test_base_state_speed(epsilon):
    # U = 2(c - 1) [eq. 4.47-4.49] in mpmath at 30 digits; rtol 1e-15 (one rounding of log).
    expected = float(2 * (-2 * mp.log(mp.mpf(epsilon)) - 1))
    assert sb.base_state_speed(epsilon) == pytest.approx(expected, rel=1e-15)


# ----------------------------------------------------------------------------------------
# coupling coefficients [thesis eq. 4.56-4.61]
# ----------------------------------------------------------------------------------------
@pytest.mark.parametrize("half", HALVES)
@pytest.mark.parametrize("op", ["tension", *STIFFNESS])
def test_couplings_match_sympy(op, half):
    # exact sympy integrals, rounded to doubles: rtol 1e-12
    for k, m in PAIRS:
        got = (sb.tension_coupling(k, m, half) if op == "tension"
               else sb.bending_coupling(k, m, half, op))
        ref = _sympy_coefficient(op, k, m, half)
        assert abs(got - ref) <= 1e-12 * max(abs(ref), 1.0), (op, half, k, m, got, ref)


def test_couplings_vectorized_matrix():
    k = np.arange(-3, 4)
    A = sb.tension_coupling(k[:, None], k[None, :], "leading")
    assert A.shape == (7, 7)
    assert A[5, 2] == pytest.approx(sb.tension_coupling(2, -1, "leading"), rel=1e-15)


def test_printed_tension_coupling_agrees():
    # (4.58): the printed form equals the derivation, diagonal and off-diagonal
    k, m = np.meshgrid(np.arange(-6, 7), np.arange(-6, 7), indexing="ij")
    np.testing.assert_allclose(sb.tension_coupling_printed(k, m),
                               sb.tension_coupling(k, m, "trailing"), rtol=1e-12, atol=1e-12)


def test_printed_bending_coupling_erratum_on_the_diagonal():
    k, m = np.meshgrid(np.arange(-6, 7), np.arange(-6, 7), indexing="ij")
    off = k != m
    derived = sb.bending_coupling(k, m, "trailing", "uniform-material")
    printed = sb.bending_coupling_printed(k, m)
    np.testing.assert_allclose(printed[off], derived[off], rtol=1e-12)   # (4.61) is right
    # (4.60) diagonal: printed 8((4 pi k)^4/15 - 2 pi i k), derived (8/15)(4 pi k)^4 - 4i(4 pi k)^3
    q = 4 * np.pi
    assert printed[7, 7] == pytest.approx(8 * (q**4 / 15 - 2j * np.pi), rel=1e-14)
    assert derived[7, 7] == pytest.approx(8 * q**4 / 15 - 4j * q**3, rel=1e-14)
    np.testing.assert_allclose(printed[~off].real, derived[~off].real, rtol=1e-13)
    assert abs(printed[7, 7].imag - derived[7, 7].imag) > 7000   # -50.27 vs -7937.6 at k = 1


@pytest.mark.parametrize("half", HALVES)
@pytest.mark.parametrize("stiffness", STIFFNESS)
def test_full_growth_rate_is_diagonal_of_evolution_matrix(half, stiffness):
    ks = np.arange(1, 9)
    M = sb.evolution_matrix(ks, 1e-4, 0.01, half=half, stiffness=stiffness)
    got = sb.growth_rate(ks.astype(float), 1e-4, 0.01, half=half, stiffness=stiffness)
    np.testing.assert_allclose(np.diag(M), got, rtol=1e-13)


@pytest.mark.parametrize("stiffness", STIFFNESS)
def test_printed_full_4_64_4_65(stiffness):
    # (4.64) (B = 1) equals the construction; (4.65) (B = r^4) only in its real part
    k, beta, eps = np.linspace(0.5, 20, 40), 3e-4, 0.01
    c = -2 * math.log(eps)
    full = sb.growth_rate(k, beta, eps, half="trailing", stiffness=stiffness)
    printed = sb.growth_rate(k, beta, eps, half="trailing", stiffness=stiffness,
                              form="printed-full")
    # transcription of the printed (4.64)/(4.65), independently of the implementation
    L1 = c - np.log(4 * (np.pi * k) ** 2 * np.exp(2 * np.euler_gamma - 3))
    L2 = c - np.log(4 * np.pi**2 * k**2 * np.exp(2 * np.euler_gamma - 1))
    if stiffness == "constant":
        ref = L1 * (-np.pi**2 * k**2 - beta * (4 * np.pi * k) ** 4) + 4j * np.pi * k * L2
        np.testing.assert_allclose(full, ref, rtol=1e-13)
    else:
        ref = L1 * (-np.pi**2 * k**2 - 8 * (4 * np.pi * k) ** 4 / 15 * beta
                    + 16j * np.pi * k * beta) + 4j * np.pi * k * L2
        np.testing.assert_allclose(full.real, ref.real, rtol=1e-13)
        np.testing.assert_allclose(full.imag - ref.imag,
                                   L1 * beta * (4 * (4 * np.pi * k) ** 3 - 16 * np.pi * k),
                                   rtol=1e-12)
    np.testing.assert_allclose(printed, ref, rtol=1e-13)


@pytest.mark.parametrize("half", HALVES)
@pytest.mark.parametrize("stiffness", STIFFNESS)
def test_full_minus_approximate_is_the_dropped_logs(half, stiffness):
    k, beta, eps = np.geomspace(0.1, 30, 25), 2e-4, 0.003
    full = sb.growth_rate(k, beta, eps, half=half, stiffness=stiffness)
    approx = sb.growth_rate(k, beta, eps, half=half, stiffness=stiffness, form="approximate")
    # mpmath constants: ln(4 pi^2 e^{2 gamma - 3}), ln(4 pi^2 e^{2 gamma - 1})
    l3 = float(mp.log(4 * mp.pi**2) + 2 * mp.euler - 3)
    l1 = float(mp.log(4 * mp.pi**2) + 2 * mp.euler - 1)
    L = np.log(1 / (eps**2 * k**2))
    elastic = (approx - 4j * np.pi * k * L) / L
    # rtol: rounding of sigma (~1e-16 |sigma|) amplified by |sigma| / |difference| <~ 1e3
    np.testing.assert_allclose(full - approx, -l3 * elastic - 4j * np.pi * k * l1, rtol=1e-11)


@pytest.mark.parametrize("half", HALVES)
def test_approximate_constant_stiffness_is_printed_4_64_4_66(half):
    k, beta, eps = np.geomspace(0.1, 30, 25), 2e-4, 0.01
    L = np.log(1 / (eps**2 * k**2))
    q = 4 * np.pi * k
    ref = (-L * (np.pi**2 * k**2 + beta * q**4 - 1j * q) if half == "trailing"
           else L * (np.pi**2 * k**2 - beta * q**4 + 1j * q))
    for form in ("approximate", "printed-approximate"):
        got = sb.growth_rate(k, beta, eps, half=half, stiffness="constant", form=form)
        np.testing.assert_allclose(got, ref, rtol=1e-13)
    # (4.67) as printed: wave term 4 pi i k (1 - 4 beta)
    got = sb.growth_rate(k, beta, eps, half="leading", stiffness="uniform-material",
                          form="printed-approximate")
    ref67 = L * (np.pi**2 * k**2 - 8 / 15 * beta * q**4 + 1j * q * (1 - 4 * beta))
    np.testing.assert_allclose(got, ref67, rtol=1e-13)


@pytest.mark.parametrize("stiffness", STIFFNESS)
@pytest.mark.parametrize("beta", [1e-5, 1e-4, 1e-3, 1e-2])
def test_critical_and_most_unstable_wavenumbers(stiffness, beta):
    ks = sb.critical_wavenumber(beta, stiffness)
    km = sb.most_unstable_wavenumber(beta, stiffness)
    for form in ("full", "approximate", "printed-approximate"):
        re = sb.growth_rate(ks, beta, 0.01, half="leading", stiffness=stiffness, form=form).real
        scale = abs(sb.growth_rate(km, beta, 0.01, half="leading", stiffness=stiffness,
                                    form=form).real)
        assert abs(re) < 1e-12 * scale
    bt = beta if stiffness == "constant" else 8 * beta / 15
    # d/dk of the bracket pi^2 k^2 - bt (4 pi k)^4 vanishes at k_m
    assert 2 * np.pi**2 * km - 4 * bt * (4 * np.pi) ** 4 * km**3 == pytest.approx(
        0, abs=1e-12 * np.pi**2 * km)
    if stiffness == "uniform-material":   # the printed closed forms [thesis after 4.67]
        assert ks == pytest.approx(math.sqrt(15) / (16 * math.pi * math.sqrt(8 * beta)), rel=1e-14)
        assert km == pytest.approx(math.sqrt(15 / beta) / (64 * math.pi), rel=1e-14)


def test_critical_beta_gives_half_wavenumber():
    assert sb.critical_beta() == pytest.approx(15 / (8 * (8 * math.pi) ** 2), rel=1e-15)
    assert sb.critical_beta() == pytest.approx(0.0030, abs=5e-5)   # thesis: "~0.0030"
    for st in STIFFNESS:
        assert sb.critical_wavenumber(sb.critical_beta(st), st) == pytest.approx(0.5, rel=1e-14)


@pytest.mark.parametrize("form", ["full", "approximate"])
def test_max_growth_wavenumber_maximizes_real_part(form):
    beta, eps = 1e-4, 0.01
    kmax = sb.max_growth_wavenumber(beta, eps, stiffness="constant", form=form)
    f = lambda k: sb.growth_rate(k, beta, eps, half="leading", stiffness="constant",  # noqa
                                  form=form).real
    h = 1e-4 * kmax
    assert f(kmax) > f(kmax - h) and f(kmax) > f(kmax + h)
    # the log's k-dependence shifts the maximum below the bracket's k_m by a few percent
    km = sb.most_unstable_wavenumber(beta, "constant")
    assert 0.85 * km < kmax < km


BETA_GRID = np.geomspace(1e-8, 1e2, 21)


@pytest.mark.parametrize("stiffness", STIFFNESS)
@pytest.mark.parametrize("form", ["full", "approximate"])
def test_trailing_stable_leading_unstable_below_kstar(stiffness, form):
    eps = 1e-3
    k = np.geomspace(1e-3, 0.3 / eps, 301)           # epsilon k < 0.4: log factors positive
    K, Bt = np.meshgrid(k, BETA_GRID)
    tr = sb.growth_rate(K, Bt, eps, half="trailing", stiffness=stiffness, form=form).real
    assert np.all(tr < 0)
    le = sb.growth_rate(K, Bt, eps, half="leading", stiffness=stiffness, form=form).real
    ks = sb.critical_wavenumber(Bt, stiffness)
    away = np.abs(K / ks - 1) > 1e-9
    np.testing.assert_array_equal((le > 0)[away], (K < ks)[away])


def test_extremes_without_warnings():
    k = np.geomspace(1e-3, 1e3, 13)[:, None, None]
    beta = np.geomspace(1e-8, 1e2, 11)[None, :, None]
    eps = np.geomspace(1e-6, 0.1, 6)[None, None, :]
    for half in HALVES:
        for st in STIFFNESS:
            for form in ("full", "approximate", "printed-approximate"):
                out = sb.growth_rate(k, beta, eps, half=half, stiffness=st, form=form)
                assert out.shape == (13, 11, 6) and np.all(np.isfinite(out))
    assert np.all(np.isfinite(sb.critical_wavenumber(BETA_GRID, "constant")))
    assert np.all(np.isfinite(sb.most_unstable_wavenumber(BETA_GRID, "uniform-material")))


@pytest.mark.parametrize("kwargs, match", [
    ({"k": 0.0}, "k = "), ({"k": -1.0}, "k = "), ({"k": np.inf}, "k = "),
    ({"beta": 0.0}, "beta = "), ({"beta": np.inf}, "beta"), ({"epsilon": 0.7}, "epsilon = "),
    ({"epsilon": 0.0}, "epsilon = "), ({"half": "middle"}, "half = "),
    ({"stiffness": "steel"}, "stiffness = "), ({"form": "exact"}, "form = "),
    ({"form": "printed-full", "half": "leading"}, "form = "),
])
def test_growth_rate_validation(kwargs, match):
    args = {"k": 2.0, "beta": 1e-4, "epsilon": 0.01, "half": "trailing",
            "stiffness": "constant", **kwargs}
    with pytest.raises(ValueError, match=match):
        sb.growth_rate(args.pop("k"), args.pop("beta"), args.pop("epsilon"), **args)


def test_other_validation():
    with pytest.raises(ValueError, match="half = 'trailing'"):
        sb.critical_wavenumber(1e-4, "constant", half="trailing")
    with pytest.raises(ValueError, match="beta = "):
        sb.most_unstable_wavenumber(-1.0, "constant")
    with pytest.raises(ValueError, match="stiffness = "):
        sb.critical_beta("steel")
    with pytest.raises(ValueError, match="wavenumbers = "):
        sb.evolution_matrix([0, 1, 2], 1e-4, half="leading", stiffness="constant")
    with pytest.raises(ValueError, match="k = "):
        sb.tension_coupling(1.5, 2, "trailing")
    with pytest.raises(ValueError, match="epsilon = "):
        sb.max_growth_wavenumber(1e-8, 0.4, stiffness="constant")


# ----------------------------------------------------------------------------------------
# extremes: overflow, huge and subnormal parameters, non-numbers
# ----------------------------------------------------------------------------------------
def mp_growth_rate(k, beta, eps, half, stiffness):
    """sigma(k), form "full", from the derived diagonal (a_kk, b_kk) in mpmath at 30 digits:
    (c - ln(4 pi^2 k^2 e^{2 gamma - 3})) (a - beta b)
    + 4 pi i k (c - ln(4 pi^2 k^2 e^{2 gamma - 1})) with a = -+ pi^2 k^2, q = 4 pi k and
    b = q^4 (B = 1) or 8 q^4 / 15 -+ 4 i q^3 (B = r^4)."""
    with mp.workdps(30):
        k, beta = mp.mpf(k), mp.mpf(beta)
        c = -2 * mp.log(mp.mpf(eps))
        sgn = 1 if half == "trailing" else -1
        q = 4 * mp.pi * k
        a = -sgn * (mp.pi * k) ** 2
        b = q**4 if stiffness == "constant" else 8 * q**4 / 15 - sgn * 4j * q**3
        lt = c - mp.log(4 * mp.pi**2 * k**2) - 2 * mp.euler + 3
        la = c - mp.log(4 * mp.pi**2 * k**2) - 2 * mp.euler + 1
        return lt * (a - beta * b) + 1j * q * la, lt, la, q


def _close_or_overflow(got, ref, rtol):
    """got equals ref to rtol, or is +-inf where |ref| exceeds the float range."""
    if abs(ref) > 1.7976931348623157e308:
        return got == (math.inf if ref > 0 else -math.inf)
    return abs(got - float(ref)) <= rtol * abs(float(ref)) + 1e-300


@pytest.mark.parametrize("half", HALVES)
@pytest.mark.parametrize("stiffness", STIFFNESS)
def test_growth_rate_at_extreme_wavenumbers_against_mpmath(half, stiffness):
    # Regression: for k > 1e76 (4 pi k)^4 overflowed and a complex product made nan.
    # Real and imaginary parts against mpmath at 30 digits: rtol 1e-13 (a few roundings;
    # the log factors are far from their zeros here), or +-inf where the exact value
    # exceeds the float range. The imaginary part of B = r^4 is q (L_a -+ 4 beta q^2 L_t),
    # whose terms may cancel: its tolerance carries that condition number.
    eps = 0.01
    for beta in (1e-300, 1e-4, 1e300):
        for k in (1e-300, 1e-3, 3.0, 1e3, 1e20, 1e77, 1e150, 1e300, 1.7e308):
            got = sb.growth_rate(k, beta, eps, half=half, stiffness=stiffness)
            ref, lt, la, q = mp_growth_rate(k, beta, eps, half, stiffness)
            assert not np.isnan(got), (k, beta)
            assert _close_or_overflow(got.real, mp.re(ref), 1e-13), (k, beta, got, ref)
            cond = 1.0
            if stiffness == "uniform-material" and mp.im(ref) != 0:
                cond += abs(q) * (abs(la) + abs(4 * beta * q**2 * lt)) / abs(mp.im(ref))
            assert _close_or_overflow(got.imag, mp.im(ref), 1e-13 * cond), (k, beta, got, ref)


def test_evolution_matrix_overflow_is_inf_not_nan():
    # beta = 1.7e308: beta b_kk exceeds the float range on the diagonal (-inf, exact), the
    # off-diagonal B = 1 entries are the tension couplings only (b_km = 0); no nan.
    ks = np.arange(1, 4)
    M = sb.evolution_matrix(ks, 1.7e308, 0.01, half="trailing", stiffness="constant")
    assert not np.any(np.isnan(M))
    assert np.all(np.diag(M).real == -math.inf)
    ref = sb.evolution_matrix(ks, 1e-4, 0.01, half="trailing", stiffness="constant")
    off = ~np.eye(3, dtype=bool)
    np.testing.assert_allclose(M[off], ref[off], rtol=1e-14)   # beta drops out off-diagonal


@pytest.mark.parametrize("beta", [1e-4, 1e100, 1.7e308])
def test_max_growth_wavenumber_against_mpmath(beta):
    # The root of d/dk [L(k) f(k)] by mpmath findroot at 30 digits (f = pi^2 k^2 - beta
    # (4 pi k)^4, L = c - ln k^2 - ln(4 pi^2 e^{2 gamma - 3}), B = 1); rtol 1e-12 (brentq
    # tolerance 1e-14 in k/k*). beta = 1.7e308 used to overflow (beta (4 pi)^4).
    eps = 0.01
    got = sb.max_growth_wavenumber(beta, eps, stiffness="constant")
    with mp.workdps(30):
        c, b = -2 * mp.log(mp.mpf(eps)), mp.mpf(beta)
        drop = mp.log(4 * mp.pi**2) + 2 * mp.euler - 3

        def d(k):
            L = c - 2 * mp.log(k) - drop
            f = mp.pi**2 * k**2 - b * (4 * mp.pi * k) ** 4
            fp = 2 * mp.pi**2 * k - 4 * b * (4 * mp.pi) ** 4 * k**3
            return -2 / k * f + L * fp
        kstar = 1 / (16 * mp.pi * mp.sqrt(b))          # solve in x = k / k* (an O(1) root)
        ref = kstar * mp.findroot(lambda x: d(x * kstar) / (kstar * mp.pi**2),
                                  mp.mpf(got) / kstar)
    assert got == pytest.approx(float(ref), rel=1e-12)


def test_wavenumber_formulas_for_huge_beta():
    # k_m = 1/(16 pi sqrt(2 beta)) used to overflow at 2 beta; mpmath at 30 digits, rtol 1e-15
    with mp.workdps(30):
        ref = 1 / (16 * mp.pi * mp.sqrt(2 * mp.mpf(1.7e308)))
    assert sb.most_unstable_wavenumber(1.7e308, "constant") == pytest.approx(float(ref),
                                                                             rel=1e-15)


@pytest.mark.parametrize("call, name", [
    (lambda: sb.tension_coupling(1.5, 2, "trailing"), "k"),
    (lambda: sb.tension_coupling(1, True, "trailing"), "m"),
    (lambda: sb.tension_coupling("1", 2, "trailing"), "k"),
    (lambda: sb.tension_coupling(1, 2e15, "trailing"), "m"),
    (lambda: sb.tension_coupling(1, 2, {}), "half"),
    (lambda: sb.bending_coupling(1, 2, "trailing", ["constant"]), "stiffness"),
    (lambda: sb.tension_coupling_printed(1 + 0j, 2), "k"),
    (lambda: sb.evolution_matrix([1, 2], [1e-4, 2e-4], half="leading", stiffness="constant"),
     "beta"),
    (lambda: sb.evolution_matrix([1, 2], 1e-4, [0.01, 0.02], half="leading",
                                 stiffness="constant"), "epsilon"),
    (lambda: sb.growth_rate(2.0, "1e-4", half="leading", stiffness="constant"), "beta"),
    (lambda: sb.growth_rate(2.0, 1e-4, half="leading", stiffness="constant", form=None),
     "form"),
    (lambda: sb.critical_wavenumber(1e-4, "constant", half=0), "half"),
    (lambda: sb.base_state_tension("0.3"), "s"),
    (lambda: sb.base_state_speed(1j), "epsilon"),
])
def test_non_numbers_name_the_parameter(call, name):
    # A TypeError (or ValueError) that names the parameter, not numpy's own message.
    with pytest.raises((TypeError, ValueError), match=rf"^{name} = "):
        call()
