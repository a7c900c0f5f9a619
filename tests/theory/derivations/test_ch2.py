"""Tests for theory.derivations.ch2: filaments in shear and extensional flow, appendix A
[thesis ch. 2, app. A].

Every formula's status is pinned; every implementation in theory/ must match its derivation;
every erratum is checked against an independent number (mpmath quadrature or numerical
differentiation at 30 digits, a Karhunen-Loeve series, a seeded Monte Carlo chain, the
eigen solver of theory.eigen), which the derivation matches and the printed form misses.
"""

import mpmath as mp
import numpy as np
import pytest
import sympy as sp

from theory import stretch_coil
from theory.derivations import ch2, registry
from theory.eigen import buckling, buckling_modes

from .pinned import (
    assert_pinned,
    assert_registers,
    derived_value,
    formulas_of,
    printed_value,
)

MODULE = "theory.derivations.ch2"
FORMULAS = formulas_of(MODULE)

C, E = "confirmed", "erratum"
EXPECTED = {
    "2.11: inextensibility identities (2.11b-e)": C,
    "2.12: tension equation (Brownian, non-local)": C,
    "2.27b: local tension equation (non-Brownian)": C,
    "2.20: beta of the inverse mobility (alpha/(1-alpha) and closed form)": C,
    "2.21: inverse of the local mobility": C,
    "2.22: square roots B of the inverse mobility (both signs)": C,
    "2.26: saturation of the end-to-end MSD, in units of L^2": E,
    "2.28: tension of a rigid rod in shear": C,
    "2.29: angular velocity of a rigid rod in shear": C,
    "2.30: angle of a rigid rod in shear": C,
    "2.33: peak angle theta_p ~ (d_r/gammadot)^(1/3): exponents of d_r, gammadot": C,
    "2.33: advective time t_adv": C,
    "2.33: t_adv ~ d_r^(-1/3) gammadot^(-2/3): exponents": C,
    "2.34: t_diff ~ theta_p^2/d_r ~ d_r^(-1/3) gammadot^(-2/3): exponents": C,
    "2.35: tumbling frequency nu ~ gammadot^(2/3): exponent": C,
    "2.37: steady centerline equation of a straight filament: coefficient of x_s": C,
    "2.38: tension of a straight filament on the extensional axis": C,
    "2.39: dimensional tension on the extensional axis": C,
    "2.40: sigma_tilde from mu_bar (text after 2.40)": C,
    "2.41: sigma_tilde (dimensional)": C,
    "A.7: rescaled eigenvalue Lambda_n": C,
    "A.3: Euler-Lagrange operator of the energy A.1": E,
    "A.4: Euler-Lagrange equation: force f(x)": C,
    "A.11: energy density after integration by parts": C,
    "A.17: energy as a sum over modes (three modes)": C,
    "A.18: equipartition <a_m a_n> (two modes)": C,
    "A.19: mode variance <a_m a_n> in Lambda_n and l_p": C,
    "2.42: mode variance <a_m a_n> (= A.19)": C,
    "2.43: local variance V(x) as a mode sum (two modes; = A.24)": C,
    "A.27: coefficient ratio A/B of the free-free mode": C,
    "A.28: solvability condition cos(kL) cosh(kL) = 1": C,
    "A.28: leading-order roots k_n L and Lambda_n(0) for large n": C,
    "A.28: eigenvalue lambda_n = kappa k_n^4 (text after A.28)": E,
    "A.25: Lambda_n(0) = (k_n L/pi)^4 (text after A.28)": C,
    "A.26: free-free mode W^(n)(x) on [0, 1], normalized by A.16": C,
    "2.44: centerline equation: coefficients of x_s, x_ss, x_ssss": C,
    "2.44: tension on the compressional axis (text before 2.45)": C,
    "2.45: Monge equation for h: drift and noise amplitude": C,
    "2.47: amplitude equation before projection (right-hand side of phi da/dt)": C,
    "2.48: gamma, omega, sigma from the projection on phi": C,
    "2.48: symmetry of L behind the orthogonal modes (text before 2.48)": E,
    "2.46: first buckling threshold mu_cr at epsilon = 0.01 (sect. 2.6.2)": C,
    "2.48: sigma at l_p/L = 10 (fig. 2.16)": C,
    "2.48: deterministic pitchfork amplitude (text after 2.48)": C,
    "2.50: stationary density of the amplitude": C,
    "2.51-2.52: mean amplitude <a>, m > 0 (I_{-1/4} + I_{1/4})": C,
    "2.51-2.52: mean amplitude <a>, m < 0 (sqrt(2)/pi K_{1/4})": C,
    "2.51: <a> at m = 0 varies as sigma^(1/4): exponent (text after 2.52)": C,
    "2.51: deterministic limit sigma -> 0 of <a>, m > 0 (text after 2.52)": C,
}
WITH_IMPLEMENTATION = sorted(i for i, f in FORMULAS.items() if f.implementation is not None)
#: epsilon = 0.01, the aspect ratio of the thesis's simulations
EPS = 0.01


# ----------------------------------------------------------------------------------------
# statuses and implementations
# ----------------------------------------------------------------------------------------
def test_every_formula_is_pinned():
    assert_registers(FORMULAS, EXPECTED)


@pytest.mark.parametrize("fid", list(EXPECTED))
def test_status_and_implementation(fid):
    assert_pinned(fid, EXPECTED[fid])


def test_implementations_cover_the_brief():
    # shear.py, extension.py (tensions, sigma_tilde, free-beam eigenvalues and modes),
    # stretch_coil.py (density, mean, pitchfork) and theory.eigen (threshold) are all checked
    names = {FORMULAS[fid].equation for fid in WITH_IMPLEMENTATION}
    assert {"2.28", "2.29", "2.30", "2.38", "2.39", "2.40", "2.41", "A.25", "A.26", "2.46",
            "2.48", "2.50", "2.51-2.52", "2.51"} <= names


# ----------------------------------------------------------------------------------------
# errata: the corrected value against an independent number
# ----------------------------------------------------------------------------------------
def test_erratum_2_26_against_the_karhunen_loeve_series():
    # u - mean(u) of a Brownian motion on [0, 1] has KL eigenvalues 1/(n pi)^2 (cosine modes),
    # so Var int (u - mean)^2 = sum 2/(n pi)^4 per component; Delta_R = 2 Var R =
    # 2 * (1/4) * 2 components * sum 2/(n pi)^4 (mpmath nsum, 30 digits)
    fid = "2.26: saturation of the end-to-end MSD, in units of L^2"
    with mp.workdps(30):
        series = mp.nsum(lambda n: 2 / (n * mp.pi) ** 4, [1, mp.inf])
    sample = {"L": 1, "l_p": 1}
    assert abs(derived_value(fid, sample) - series) < 1e-25
    assert abs(printed_value(fid, sample) / series - 2) < 1e-25           # twice too large


def test_erratum_2_26_against_a_monte_carlo_chain(rng):
    # 3D wormlike chain with <t(s).t(s')> = exp(-|s - s'|/l_p) (eq. 1.27): tangent random walk
    # on the sphere, per-step transverse variance ds/l_p per component; 4000 chains give Var R
    # to ~2.5% (sqrt(2/4000)); discretization and O(L/l_p) corrections are ~1%: rtol 0.12
    lp, n_steps, chains = 50.0, 100, 4000
    ds = 1.0 / n_steps
    t = np.zeros((chains, 3))
    t[:, 0] = 1.0
    R = np.zeros((chains, 3))
    for _ in range(n_steps):
        R += 0.5 * ds * t
        kick = rng.standard_normal((chains, 3)) * np.sqrt(ds / lp)
        kick -= np.sum(kick * t, axis=1)[:, None] * t
        t += kick
        t /= np.linalg.norm(t, axis=1)[:, None]
        R += 0.5 * ds * t
    msd_saturation = 2 * np.var(np.linalg.norm(R, axis=1))        # units of L^2
    fid = "2.26: saturation of the end-to-end MSD, in units of L^2"
    sample = {"L": 1, "l_p": lp}
    assert msd_saturation == pytest.approx(float(derived_value(fid, sample).real), rel=0.12)
    assert msd_saturation < 0.6 * float(printed_value(fid, sample).real)


def test_erratum_a_3_against_the_first_variation():
    # dE[h + e eta]/de at e = 0 = int (kappa h'' eta'' + T h' eta') dx (mpmath quad, 30 digits)
    # must equal int EL[h] eta dx: the derived operator does, the printed one (dE/dx) does not.
    # h = sin(3x) + x^2, eta = x (1/4 - x^2)^4 (its derivatives to order 3 vanish at +-1/2).
    fid = "A.3: Euler-Lagrange operator of the energy A.1"
    kappa, tau, L = mp.mpf(2), mp.mpf(1) / 3, mp.mpf(1)
    xs = sp.Symbol("x", real=True)
    h_expr = sp.sin(3 * xs) + xs**2
    eta_expr = xs * (sp.Rational(1, 4) - xs**2) ** 4
    h_d = [sp.lambdify(xs, h_expr.diff(xs, j), "mpmath") for j in range(5)]
    eta_d = [sp.lambdify(xs, eta_expr.diff(xs, j), "mpmath") for j in range(3)]
    with mp.workdps(30):
        def tension(x):
            return tau * (L**2 / 4 - x**2)

        variation = mp.quad(lambda x: kappa * h_d[2](x) * eta_d[2](x)
                            + tension(x) * h_d[1](x) * eta_d[1](x), [-0.5, 0.5])

        def projected(expr):
            op = sp.lambdify(sorted(expr.free_symbols, key=str), expr, "mpmath")
            names = [str(v) for v in sorted(expr.free_symbols, key=str)]

            def at(x):
                values = {"x": x, "kappa": kappa, "tau": tau, "L": L, "h": h_d[0](x),
                          "h_x": h_d[1](x), "h_xx": h_d[2](x), "h_xxx": h_d[3](x),
                          "h_xxxx": h_d[4](x)}
                return op(*[values[n] for n in names])
            return mp.quad(lambda x: at(x) * eta_d[0](x), [-0.5, 0.5])

        derived = projected(FORMULAS[fid].derive())
        printed = projected(FORMULAS[fid].printed())
    assert abs(derived - variation) < 1e-25 * abs(variation)
    assert abs(printed - variation) > 1e-3 * abs(variation)
    # and the printed form differs by exactly dE/dx = T'(x) h_x^2 / 2 = -tau x h_x^2
    x_, hx_ = sp.symbols("x h_x", real=True)
    difference = FORMULAS[fid].printed() - FORMULAS[fid].derive()
    assert sp.expand(difference - (-sp.Symbol("tau", positive=True) * x_ * hx_**2)) == 0


def test_erratum_a_28_k4_against_the_beam_equation():
    # kappa W'''' = lambda W (A.6 at zero strain) for W = cosh(k x) holds with k^4 = lambda/kappa
    # (mpmath numerical 4th derivative, 30 digits), not with the printed lambda/A.
    fid = "A.28: eigenvalue lambda_n = kappa k_n^4 (text after A.28)"
    sample = {"lambda_n": 3, "kappa": 2, "A": 5}
    x0 = mp.mpf("0.3")

    def residual(k4):
        k = mp.re(k4) ** (mp.mpf(1) / 4)
        return 2 * mp.diff(lambda q: mp.cosh(k * q), x0, 4) - 3 * mp.cosh(k * x0)

    with mp.workdps(30):
        assert abs(residual(derived_value(fid, sample))) < 1e-20
        assert abs(residual(printed_value(fid, sample))) > 0.1


def test_erratum_l_not_symmetric_against_quadrature():
    # int (v L[u] - u L[v]) ds for u = s^2, v = s^4 at epsilon = 0.01 by mpmath quadrature with
    # numerical derivatives (30 digits): nonzero, equal to the derived -lambda2/(224(l1 + l2))
    fid = "2.48: symmetry of L behind the orthogonal modes (text before 2.48)"
    with mp.workdps(30):
        c = mp.log(10**4)
        l1, l2 = c + 1, c - 3

        def L(f, s):
            return (f(s) + l1 / (2 * (l1 + l2)) * (s**2 - mp.mpf(1) / 4) * mp.diff(f, s, 2)
                    + s * mp.diff(f, s))

        def u(s):
            return s**2

        def v(s):
            return s**4

        value = mp.quad(lambda s: v(s) * L(u, s) - u(s) * L(v, s), [-0.5, 0.5])
    sample = {"lambda1": "1 + log(10000)", "lambda2": "log(10000) - 3"}
    assert abs(derived_value(fid, sample) - value) < 1e-20
    assert abs(value) > 1e-3 and printed_value(fid, sample) == 0


def test_erratum_l_not_symmetric_consequences_in_theory_eigen():
    # The modes of 2.46 (theory.eigen, Legendre-Galerkin) are not orthogonal: phi_1 and phi_3
    # (both even) overlap by 1.4e-2, far above the solver's error (1e-12); and the projection
    # gamma = lambda1 A1/mu_cr of 2.48 (theory.stretch_coil) is not the exact threshold slope
    # d varsigma_1 / d mu_bar (central difference of the growth rate, theory.eigen).
    modes = buckling_modes(EPS, n_modes=3)
    nodes, weights = np.polynomial.legendre.leggauss(200)
    s, w = 0.5 * nodes, 0.5 * weights
    overlap = w @ (modes.mode(0, s, 0) * modes.mode(2, s, 0))
    assert abs(overlap) > 1e-3
    gamma = stretch_coil.landau_constants(EPS, 10.0).gamma
    slope = buckling.threshold_growth_coefficient(EPS)
    assert abs(slope / gamma - 1) > 0.3                     # 3.452 vs 2.208


# ----------------------------------------------------------------------------------------
# further checks of confirmed formulas against independent numbers
# ----------------------------------------------------------------------------------------
def test_mobility_inverse_and_square_roots_numerically(rng):
    # numpy: for a random unit tangent, Lambda Lambda^-1 = I and B B = B B^T = Lambda^-1
    # (both signs), with the derived matrices; float64 rtol 1e-12
    t = rng.standard_normal(3)
    t /= np.linalg.norm(t)
    c = float(np.log(1e4))
    subs = {ch2.c: c, **dict(zip(ch2.TANGENT, t, strict=True))}
    mobility = (c + 1) * np.eye(3) + (c - 3) * np.outer(t, t)
    inverse = np.array(ch2.inverse_mobility().subs(subs), dtype=float)
    assert np.allclose(mobility @ inverse, np.eye(3), rtol=0, atol=1e-12)
    for root in ch2.inverse_mobility_square_root():
        B = np.array(root.subs(subs), dtype=float)
        assert np.allclose(B, B.T, rtol=0, atol=1e-14)
        assert np.allclose(B @ B, inverse, rtol=0, atol=1e-12)


def test_tension_equation_detects_a_wrong_coefficient():
    # the comparison must fail if a printed coefficient were changed: (7c - 5) -> (7c - 3)
    printed = FORMULAS["2.12: tension equation (Brownian, non-local)"].printed()
    assert registry.compare(ch2.tension_equation(), printed).equal
    wrong = printed.lhs - printed.rhs - 2 * ch2.xx(2, 4)
    assert not registry.is_zero(ch2.tension_equation() - wrong)


def test_rod_tension_solves_the_printed_tension_equation():
    # 2.28 against 2.27b directly: -2(c-1) T'' = mu_bar x_s . u0_s = mu_bar sin(2 theta)/2
    T = ch2.rod_tension_in_shear()
    c = ch2.C_EPS
    lhs = -2 * (c - 1) * T.diff(ch2.s, 2)
    assert sp.simplify(lhs - ch2.mu_bar * sp.sin(2 * ch2.theta) / 2) == 0


def test_rod_angle_solves_2_29_on_both_branches():
    # the printed (0, pi) branch of cot^-1 solves theta_t = -sin^2 theta with theta(0) = theta0
    # also where t + cot(theta0) < 0 (where sympy's principal branch is off by pi)
    theta = FORMULAS["2.30: angle of a rigid rod in shear"].printed()
    t, th0 = ch2.t, ch2.theta0
    assert sp.simplify(theta.diff(t) + sp.sin(theta) ** 2) == 0
    for value in (sp.pi / 3, 17 * sp.pi / 18):
        assert sp.simplify(theta.subs({t: 0, th0: value}) - value) == 0


def test_free_beam_modes_are_orthonormal_and_free():
    # mpmath quadrature (30 digits) of the derived modes n = 1, 2, 3 on [0, 1]: A.16, and
    # W'' = W''' = 0 at both ends (numerical derivatives)
    x = ch2.x
    derived = FORMULAS["A.26: free-free mode W^(n)(x) on [0, 1], normalized by A.16"].derive()
    with mp.workdps(30):
        modes = [sp.lambdify(x, derived.subs(ch2.k, ch2.free_beam_root(n)), "mpmath")
                 for n in (1, 2, 3)]
        for i, f in enumerate(modes):
            for j, g in enumerate(modes):
                value = mp.quad(lambda q, f=f, g=g: f(q) * g(q), [0, 0.5, 1])
                assert abs(value - (i == j)) < 1e-20
            for end in (mp.mpf(0), mp.mpf(1)):
                assert abs(mp.diff(f, end, 2)) < 1e-15 and abs(mp.diff(f, end, 3)) < 1e-13


def test_free_beam_asymptotics_against_the_roots():
    # k_n - (n + 1/2) pi = (-1)^(n+1) 2 exp(-(n + 1/2) pi) (1 + O(e^{-k})): the printed
    # leading order with an exponentially small error (mpmath roots, 50 digits)
    for n in range(1, 7):
        k0 = (n + mp.mpf(1) / 2) * mp.pi
        delta = mp.mpf(str(ch2.free_beam_root(n))) - k0
        assert abs(delta / ((-1) ** (n + 1) * 2 * mp.exp(-k0)) - 1) < 0.05


def test_threshold_galerkin_against_the_fem_solver():
    # the 40-digit polynomial Ritz-Galerkin value against theory.eigen's Hermite FEM (a
    # different discretization; its own rtol 1e-8)
    fem = buckling.buckling_thresholds(EPS, 1, method="fem", rtol=1e-8)[0]
    assert float(ch2.buckling_threshold_galerkin()) == pytest.approx(fem, rel=1e-7)


def test_stationary_density_is_normalized():
    # mpmath quadrature (30 digits) of the derived density over [0, inf) at both samples
    density = FORMULAS["2.50: stationary density of the amplitude"].derive()
    for point in ch2.DENSITY_POINTS:
        sub = {sym: sp.nsimplify(point[sym.name]) for sym in density.free_symbols
               if sym.name != "a"}
        f = sp.lambdify(ch2.a, density.subs(sub), "mpmath")
        with mp.workdps(30):
            total = mp.quad(lambda q, f=f: mp.re(f(q)), [0, 1, 3, mp.inf])
        assert abs(total - 1) < 1e-25


@pytest.mark.parametrize("side", [1, -1])
def test_mean_amplitude_at_threshold_is_the_limit_of_2_51(side):
    # 2.51 as printed at m = +-1e-12 (mpmath, 30 digits; the m -> 0 error is O(|m|)) against
    # the exact m = 0 value from the integrals and theory.stretch_coil
    omega, sigma, gamma = 1.3, 2.04, 2.2
    exact = ch2.mean_amplitude_threshold_value().subs({ch2.omega: omega, ch2.sigma: sigma})
    fid = ("2.51-2.52: mean amplitude <a>, m > 0 (I_{-1/4} + I_{1/4})" if side > 0
           else "2.51-2.52: mean amplitude <a>, m < 0 (sqrt(2)/pi K_{1/4})")
    near = printed_value(fid, {"m": side * sp.Rational(1, 10**12), "gamma": gamma,
                               "omega": omega, "sigma": sigma})
    assert float(abs(near - sp.N(exact, 30))) < 1e-10
    assert float(exact) == pytest.approx(stretch_coil.mean_amplitude_at_threshold(omega, sigma),
                                         rel=1e-13)


def test_mean_amplitude_against_quadrature():
    # <a> = int a psi / int psi by mpmath quadrature (30 digits) vs the derived closed forms
    for fid, m in (("2.51-2.52: mean amplitude <a>, m > 0 (I_{-1/4} + I_{1/4})", 3),
                   ("2.51-2.52: mean amplitude <a>, m < 0 (sqrt(2)/pi K_{1/4})", -3)):
        with mp.workdps(30):
            g, w, s = mp.mpf("3.5"), mp.mpf(5), mp.mpf(1) / 4

            def weight(q, m=m, g=g, w=w, s=s):
                return mp.exp((m * g * q**2 - w * q**4) / s)
            ref = (mp.quad(lambda q: q * weight(q), [0, 1, mp.inf])
                   / mp.quad(weight, [0, 1, mp.inf]))
        value = derived_value(fid, {"m": m, "gamma": "3.5", "omega": 5, "sigma": "1/4"})
        assert abs(value - ref) < 1e-25 * abs(ref)
