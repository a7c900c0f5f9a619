"""Tests of the Fourier stability theory of sedimentation buckling [thesis 4.4.1, 4.56-4.67]."""

import math

import mpmath as mp
import numpy as np
import pytest
import sympy as sp

from theory import sedimentation as sed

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


@pytest.mark.parametrize("half", HALVES)
@pytest.mark.parametrize("op", ["tension", *STIFFNESS])
def test_couplings_match_sympy(op, half):
    # exact sympy integrals, rounded to doubles: rtol 1e-12
    for k, m in PAIRS:
        got = (sed.tension_coupling(k, m, half) if op == "tension"
               else sed.bending_coupling(k, m, half, op))
        ref = _sympy_coefficient(op, k, m, half)
        assert abs(got - ref) <= 1e-12 * max(abs(ref), 1.0), (op, half, k, m, got, ref)


def test_couplings_vectorized_matrix():
    k = np.arange(-3, 4)
    A = sed.tension_coupling(k[:, None], k[None, :], "leading")
    assert A.shape == (7, 7)
    assert A[5, 2] == pytest.approx(sed.tension_coupling(2, -1, "leading"), rel=1e-15)


def test_printed_tension_coupling_agrees():
    # (4.58): the printed form equals the derivation, diagonal and off-diagonal
    k, m = np.meshgrid(np.arange(-6, 7), np.arange(-6, 7), indexing="ij")
    np.testing.assert_allclose(sed.tension_coupling_printed(k, m),
                               sed.tension_coupling(k, m, "trailing"), rtol=1e-12, atol=1e-12)


def test_printed_bending_coupling_erratum_on_the_diagonal():
    k, m = np.meshgrid(np.arange(-6, 7), np.arange(-6, 7), indexing="ij")
    off = k != m
    derived = sed.bending_coupling(k, m, "trailing", "uniform-material")
    printed = sed.bending_coupling_printed(k, m)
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
    M = sed.evolution_matrix(ks, 1e-4, 0.01, half=half, stiffness=stiffness)
    got = sed.growth_rate(ks.astype(float), 1e-4, 0.01, half=half, stiffness=stiffness)
    np.testing.assert_allclose(np.diag(M), got, rtol=1e-13)


@pytest.mark.parametrize("stiffness", STIFFNESS)
def test_printed_full_4_64_4_65(stiffness):
    # (4.64) (B = 1) equals the construction; (4.65) (B = r^4) only in its real part
    k, beta, eps = np.linspace(0.5, 20, 40), 3e-4, 0.01
    c = -2 * math.log(eps)
    full = sed.growth_rate(k, beta, eps, half="trailing", stiffness=stiffness)
    printed = sed.growth_rate(k, beta, eps, half="trailing", stiffness=stiffness,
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
    full = sed.growth_rate(k, beta, eps, half=half, stiffness=stiffness)
    approx = sed.growth_rate(k, beta, eps, half=half, stiffness=stiffness, form="approximate")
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
        got = sed.growth_rate(k, beta, eps, half=half, stiffness="constant", form=form)
        np.testing.assert_allclose(got, ref, rtol=1e-13)
    # (4.67) as printed: wave term 4 pi i k (1 - 4 beta)
    got = sed.growth_rate(k, beta, eps, half="leading", stiffness="uniform-material",
                          form="printed-approximate")
    ref67 = L * (np.pi**2 * k**2 - 8 / 15 * beta * q**4 + 1j * q * (1 - 4 * beta))
    np.testing.assert_allclose(got, ref67, rtol=1e-13)


@pytest.mark.parametrize("stiffness", STIFFNESS)
@pytest.mark.parametrize("beta", [1e-5, 1e-4, 1e-3, 1e-2])
def test_critical_and_most_unstable_wavenumbers(stiffness, beta):
    ks = sed.critical_wavenumber(beta, stiffness)
    km = sed.most_unstable_wavenumber(beta, stiffness)
    for form in ("full", "approximate", "printed-approximate"):
        re = sed.growth_rate(ks, beta, 0.01, half="leading", stiffness=stiffness, form=form).real
        scale = abs(sed.growth_rate(km, beta, 0.01, half="leading", stiffness=stiffness,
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
    assert sed.critical_beta() == pytest.approx(15 / (8 * (8 * math.pi) ** 2), rel=1e-15)
    assert sed.critical_beta() == pytest.approx(0.0030, abs=5e-5)   # thesis: "~0.0030"
    for st in STIFFNESS:
        assert sed.critical_wavenumber(sed.critical_beta(st), st) == pytest.approx(0.5, rel=1e-14)


@pytest.mark.parametrize("form", ["full", "approximate"])
def test_max_growth_wavenumber_maximizes_real_part(form):
    beta, eps = 1e-4, 0.01
    kmax = sed.max_growth_wavenumber(beta, eps, stiffness="constant", form=form)
    f = lambda k: sed.growth_rate(k, beta, eps, half="leading", stiffness="constant",  # noqa
                                  form=form).real
    h = 1e-4 * kmax
    assert f(kmax) > f(kmax - h) and f(kmax) > f(kmax + h)
    # the log's k-dependence shifts the maximum below the bracket's k_m by a few percent
    km = sed.most_unstable_wavenumber(beta, "constant")
    assert 0.85 * km < kmax < km


BETA_GRID = np.geomspace(1e-8, 1e2, 21)


@pytest.mark.parametrize("stiffness", STIFFNESS)
@pytest.mark.parametrize("form", ["full", "approximate"])
def test_trailing_stable_leading_unstable_below_kstar(stiffness, form):
    eps = 1e-3
    k = np.geomspace(1e-3, 0.3 / eps, 301)           # epsilon k < 0.4: log factors positive
    K, Bt = np.meshgrid(k, BETA_GRID)
    tr = sed.growth_rate(K, Bt, eps, half="trailing", stiffness=stiffness, form=form).real
    assert np.all(tr < 0)
    le = sed.growth_rate(K, Bt, eps, half="leading", stiffness=stiffness, form=form).real
    ks = sed.critical_wavenumber(Bt, stiffness)
    away = np.abs(K / ks - 1) > 1e-9
    np.testing.assert_array_equal((le > 0)[away], (K < ks)[away])


def test_extremes_without_warnings():
    k = np.geomspace(1e-3, 1e3, 13)[:, None, None]
    beta = np.geomspace(1e-8, 1e2, 11)[None, :, None]
    eps = np.geomspace(1e-6, 0.1, 6)[None, None, :]
    for half in HALVES:
        for st in STIFFNESS:
            for form in ("full", "approximate", "printed-approximate"):
                out = sed.growth_rate(k, beta, eps, half=half, stiffness=st, form=form)
                assert out.shape == (13, 11, 6) and np.all(np.isfinite(out))
    assert np.all(np.isfinite(sed.critical_wavenumber(BETA_GRID, "constant")))
    assert np.all(np.isfinite(sed.most_unstable_wavenumber(BETA_GRID, "uniform-material")))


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
        sed.growth_rate(args.pop("k"), args.pop("beta"), args.pop("epsilon"), **args)


def test_other_validation():
    with pytest.raises(ValueError, match="half = 'trailing'"):
        sed.critical_wavenumber(1e-4, "constant", half="trailing")
    with pytest.raises(ValueError, match="beta = "):
        sed.most_unstable_wavenumber(-1.0, "constant")
    with pytest.raises(ValueError, match="stiffness = "):
        sed.critical_beta("steel")
    with pytest.raises(ValueError, match="wavenumbers = "):
        sed.evolution_matrix([0, 1, 2], 1e-4, half="leading", stiffness="constant")
    with pytest.raises(ValueError, match="k = "):
        sed.tension_coupling(1.5, 2, "trailing")
    with pytest.raises(ValueError, match="epsilon = "):
        sed.max_growth_wavenumber(1e-8, 0.4, stiffness="constant")
