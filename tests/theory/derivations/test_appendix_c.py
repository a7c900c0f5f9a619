"""Tests for theory.derivations.appendix_c: the filament of uniform thickness [thesis app. C].

Every formula's status is pinned; the one implementation in theory/ must match its
derivation; every erratum is checked against an independent number: mpmath quadrature of
the boundary-value problem (C.10) for h, and, for the rotation rate (C.18)/(C.23), a
Legendre-Galerkin solution of the O(1/beta) problem at finite c0 (no expansion in 1/c0),
whose large-c0 behaviour gives the two coefficients. The same Galerkin code reproduces the
chapter-4 coefficient A of the spheroid [eq. 4.37], which tests the code itself.
"""

import functools
import math

import mpmath as mp
import numpy as np
import pytest
import sympy as sp
from numpy.polynomial import legendre as npleg
from numpy.polynomial.legendre import Legendre

from solvers.filament import Gravity, MidpointTangent, Resolution, Scene, StraightFilament, simulate
from solvers.filament.model import local_coefficient
from theory import operators
from theory.derivations import appendix_c as C
from theory.derivations import registry

from .pinned import assert_pinned, assert_registers, formulas_of, result

MODULE = "theory.derivations.appendix_c"
FORMULAS = formulas_of(MODULE)

OK, E = "confirmed", "erratum"
EXPECTED = {
    "C.2: local coefficient c(s) of the uniform filament": OK,
    "C.6: leading-order velocities (U_0, V_0)": OK,
    "C.7: O(1) tangential balance U_1 + 2 theta_1 sin(theta_0)": OK,
    "C.8: O(1) normal balance V_1 + theta_1 cos(theta_0)": OK,
    "C.9: tension gradient T_0'": OK,
    "C.10: deflection u_0''''": OK,
    "C.11: leading-order tension T_0(zeta)": OK,
    "C.12: leading-order deflection u_0(zeta)": OK,
    "C.15: tension profile nu(s)": OK,
    "C.16: deflection profile h(s)": E,
    "C.18: rotation rate theta_tau to O(1/c0), first moment of (C.17)": E,
    "C.23: rotation-rate coefficients evaluated from (C.18)-(C.22)": OK,
    "C.23: O(1) rotation coefficient, decimal": E,
    "C.23: O(1/c0) rotation coefficient from (C.18)-(C.22), decimal": OK,
    "C.23: epsilon bound for a positive rate, from the (C.18)-(C.22) coefficients": OK,
    "C.23: epsilon bound from the (C.18)-(C.22) coefficients, decimal": OK,
    "C.23: epsilon bound for a positive rate, consistent coefficients": E,
    "C.24: axial sedimentation speed U": OK,
    "C.25: axial tension T(s)": OK,
}

s = C.s
HALF = sp.Rational(1, 2)


def _float(expr):
    return float(sp.N(expr, 30))


# ----------------------------------------------------------------------------------------
# statuses and implementations
# ----------------------------------------------------------------------------------------
def test_the_module_registers_exactly_the_expected_formulas():
    assert_registers(FORMULAS, EXPECTED)


@pytest.mark.parametrize("formula_id", sorted(EXPECTED))
def test_status_and_implementation(formula_id):
    assert_pinned(formula_id, EXPECTED[formula_id])


def test_the_local_coefficient_matches_theory_parameters():
    r = result("C.2: local coefficient c(s) of the uniform filament")
    assert r.implementation == "matches" and r.implementation_difference < 1e-12


# ----------------------------------------------------------------------------------------
# the exact integration helpers against mpmath
# ----------------------------------------------------------------------------------------
@pytest.mark.parametrize("k, a, b", [(0, 0, 1), (3, 1, 0), (2, 2, 0), (4, 0, 2), (2, 1, 1),
                                     (5, 1, 1), (-1, 0, 1)])
def test_log_moments_against_mpmath(k, a, b):
    exact = _float(C.unit_integral(s**k * sp.log(s) ** a * sp.log(1 - s) ** b))
    with mp.workdps(30):
        quad = mp.quad(lambda t: t**k * mp.log(t) ** a * mp.log(1 - t) ** b, [0, 0.5, 1])
    assert exact == pytest.approx(float(quad), rel=1e-14)   # mpmath at 30 digits


def test_S_of_a_polynomial_is_its_legendre_eigenvalue():
    # S[L_n] = -2 H_n L_n on shifted Legendre polynomials [thesis text after eq. 4.21]
    for n in range(5):
        Ln = sp.legendre(n, 2 * s - 1)
        eigen = -2 * sp.harmonic(n)
        assert sp.expand(C.S_polynomial(Ln) - eigen * Ln) == 0


def test_P_moment_matches_quadrature_of_its_definition():
    # theory.operators.P integrates the definition (4.10) numerically (float64)
    g = s**4 * sp.log(s) + (1 - s) ** 3
    exact = _float(C.P_moment(C.ZETA_S, g))
    f, f_s = sp.lambdify(s, g, "numpy"), sp.lambdify(s, sp.diff(g, s), "numpy")
    x, w = npleg.leggauss(200)
    t = (x + 1) / 2
    quad = np.sum(w / 2 * (t - 0.5) * operators.P(f, f_s, t, nodes=80))
    assert exact == pytest.approx(quad, rel=1e-9)   # P's rounding near the ends ~1e-9


# ----------------------------------------------------------------------------------------
# the profiles: boundary conditions and signs
# ----------------------------------------------------------------------------------------
def test_h_solves_the_boundary_value_problem_of_C10():
    h = C.h()
    fourth = C.in_s(C.deflection_fourth_derivative() / sp.sin(C.theta0))
    assert sp.cancel(sp.diff(h, s, 4) - fourth) == 0
    for end in (0, 1):                       # free ends (the far end s = 1 is not imposed)
        assert C.value_at(sp.diff(h, s, 2), end) == 0
        assert C.value_at(sp.diff(h, s, 3), end) == 0
    assert h.subs(s, HALF) == 0 and sp.diff(h, s).subs(s, HALF) == 0
    # symmetric about the midpoint [thesis text after C.5]
    assert _float(h.subs(s, sp.Rational(1, 5))) == pytest.approx(
        _float(h.subs(s, sp.Rational(4, 5))), rel=1e-14)


def test_the_tension_vanishes_at_both_ends_and_is_compressive_in_the_leading_half():
    nu = C.nu()
    assert C.value_at(nu, 0) == 0 and C.value_at(nu, 1) == 0
    values = [_float(nu.subs(s, sp.Rational(k, 20))) for k in range(1, 20)]
    # [thesis text after C.25]: T > 0 for s < 1/2, T < 0 for s > 1/2
    assert all(v > 0 for v in values[:9]) and abs(values[9]) < 1e-15
    assert all(v < 0 for v in values[10:])


def test_h_against_mpmath_quadrature_of_the_boundary_value_problem():
    """C.16 erratum: h(1/5) from the Green's function of (C.10), h'''' = -(L - <L>) with
    h''(0) = h'''(0) = 0 and h(1/2) = h'(1/2) = 0: h''(t) = int_0^t (t - r) F(r) dr and
    h(s) = int_{1/2}^s (s - t) h''(t) dt (mpmath, 20 digits)."""
    with mp.workdps(20):
        mean = mp.quad(lambda r: mp.log(4 * r * (1 - r)), [0, 1])

        def h_ss(t):
            return mp.quad(lambda r: -(t - r) * (mp.log(4 * r * (1 - r)) - mean), [0, t])
        point = mp.mpf(1) / 5
        independent = float(mp.quad(lambda t: (point - t) * h_ss(t), [mp.mpf(1) / 2, point]))
    sample = {"s": "1/5"}
    derived = float(registry.numeric_value(C.h(), sample)[0].real)
    printed = FORMULAS["C.16: deflection profile h(s)"].printed()
    printed_value = float(registry.numeric_value(printed, sample)[0].real)
    assert derived == pytest.approx(independent, rel=1e-12)   # quadrature at 20 digits
    assert abs(printed_value - independent) > 0.5 * abs(independent)


# ----------------------------------------------------------------------------------------
# the rotation rate: exact pieces and the finite-c0 Galerkin solution
# ----------------------------------------------------------------------------------------
def test_the_moment_representer_gives_J0():
    # int w h'''' = int (s - 1/2) h_s for the free-ended h: the same J0 two ways
    fourth = C.in_s(C.deflection_fourth_derivative() / sp.sin(C.theta0))
    assert sp.simplify(C.unit_integral(C.moment_representer() * fourth)
                       - C.J_integrals()[0]) == 0


def test_J0_against_mpmath():
    """C.23 erratum (0.003): 6 J0 = 7/400. Independently: J0 = -int w (L - <L>) ds with the
    representer w = zeta^2/16 - zeta^4/24 (mpmath, 30 digits)."""
    with mp.workdps(30):
        mean = mp.quad(lambda r: mp.log(4 * r * (1 - r)), [0, 1])
        J0 = mp.quad(lambda t: -((t - 0.5) ** 2 / 16 - (t - 0.5) ** 4 / 24)
                     * (mp.log(4 * t * (1 - t)) - mean), [0, 0.5, 1])
    assert _float(C.J_integrals()[0]) == pytest.approx(float(J0), rel=1e-14)
    assert float(6 * J0) == pytest.approx(0.0175, rel=1e-14)
    assert abs(float(6 * J0) - 0.003) > 0.01


def test_nonlocal_moment_against_quadrature_of_S_and_P():
    h = C.h()
    f, f_s = sp.lambdify(s, h, "numpy"), sp.lambdify(s, sp.diff(h, s), "numpy")
    x, w = npleg.leggauss(200)
    t = (x + 1) / 2
    integrand = (t - 0.5) * (operators.S(f_s, t, nodes=80) + operators.P(f, f_s, t, nodes=80))
    assert _float(C.nonlocal_moment()) == pytest.approx(np.sum(w / 2 * integrand), rel=1e-7)


def test_the_consistent_coefficients_are_rational():
    a0, a1 = C.consistent_coefficients()
    assert (a0, a1) == (sp.Rational(7, 400), sp.Rational(-29, 4000))


def _graded_rule(epsilon=None, nodes=40, ratio=0.25, smallest=1e-18):
    """Composite Gauss-Legendre on [0, 1] graded geometrically toward both ends, with
    L = c(s) - c0 at the nodes: ln(4 s(1-s)), or with ``epsilon`` the solver's regularized
    coefficient (solvers.filament.model.local_coefficient). L is evaluated on the half
    nearer the end and mirrored (no cancellation in 1 - s). Integrals of polynomials times
    L are exact to rounding."""
    edges = [0.5]
    while edges[-1] > smallest:
        edges.append(edges[-1] * ratio)
    edges = np.array([0.0] + edges[::-1])
    x, w = npleg.leggauss(nodes)
    a, b = edges[:-1, None], edges[1:, None]
    left, w_left = (a + (b - a) * (x + 1) / 2).ravel(), ((b - a) / 2 * w).ravel()
    if epsilon is None:
        L_left = np.log(4 * left * (1 - left))
    else:
        L_left = local_coefficient("uniform", left, epsilon)[0] + 2 * np.log(epsilon)
    return (np.concatenate([left, 1 - left[::-1]]), np.concatenate([w_left, w_left[::-1]]),
            np.concatenate([L_left, L_left[::-1]]))


@functools.cache
def _multiplication_by_L(degree, thickness, epsilon):
    """Galerkin matrix of f -> L f on shifted Legendre polynomials (L = 0 for the spheroid)."""
    s_q, w_q, L_q = _graded_rule(epsilon)
    L_q = L_q if thickness == "uniform" else 0.0 * L_q
    V = npleg.legvander(2 * s_q - 1, degree)
    return (2 * np.arange(degree + 1) + 1)[:, None] * (V.T * (w_q * L_q)) @ V, (s_q, w_q, L_q)


def galerkin_rate(c0, degree, thickness="uniform", hydrodynamics="nonlocal", epsilon=None):
    r""":math:`\Omega/(\sin\theta\cos\theta)` of the :math:`O(\beta^{-1})` problem at finite
    :math:`c_0`, with :math:`c(s) = c_0 + \mathcal L(s)` (uniform; with ``epsilon``, the
    solver's regularized :math:`c(s)` and :math:`c_0 = \ln(1/\epsilon^2)`) or :math:`c_0`
    (spheroid, :math:`F_g = -6s(1-s)`), B = 1. Polynomials of the given degree; :math:`S`
    is diagonal on Legendre polynomials (and absent, with the non-local term N, for local
    hydrodynamics). The steps follow the solvability condition of
    :func:`appendix_c.rotation_rate_first_moment` without expanding in :math:`1/c_0`:
    :math:`g = \mathcal N^{-1}[1]`, :math:`q = \mathcal N^{-1}[\zeta]`,
    :math:`m = \mathcal M^{-1}[1]` (:math:`\mathcal N = c + 1 + S`,
    :math:`\mathcal M = c - 1 + S`), :math:`\phi = m/\langle m\rangle`,
    :math:`h'''' = F_g + g/\langle g\rangle`, :math:`\tau' = \phi + F_g`, and
    :math:`\Omega/(sc) = [\int q((c-3)\phi h' + N) - \int \tau h'] / \int\zeta q`."""
    if epsilon is not None:
        c0 = -2 * math.log(epsilon)
    M, (s_q, w_q, L_q) = _multiplication_by_L(degree, thickness, epsilon)
    harmonic = np.concatenate([[0.0], np.cumsum(1.0 / np.arange(1, degree + 1))])
    S_diag = -2.0 * harmonic if hydrodynamics == "nonlocal" else 0.0 * harmonic

    def inverse(shift, rhs):
        return np.linalg.solve((c0 + shift) * np.eye(degree + 1) + M + np.diag(S_diag), rhs)

    unit = np.eye(degree + 1)
    dom = [0, 1]
    g = Legendre(inverse(1.0, unit[0]), domain=dom)
    q = Legendre(inverse(1.0, 0.5 * unit[1]), domain=dom)          # zeta = P_1(2s-1)/2
    m = Legendre(inverse(-1.0, unit[0]), domain=dom)
    if thickness == "uniform":
        F_g = Legendre([-1.0], domain=dom)
    else:
        F_g = 6.0 * Legendre.fromroots([0, 1], domain=dom)          # -6 s (1 - s)
    phi = m / m.coef[0]
    h_sss = (F_g + g / g.coef[0]).integ(lbnd=0)                    # free end s = 0
    h_s = h_sss.integ(lbnd=0).integ(lbnd=0.5)
    h = h_s.integ(lbnd=0.5)
    tau = (phi + F_g).integ(lbnd=0)
    x, wx = npleg.leggauss(120)
    sn, wn = (x + 1) / 2, wx / 2
    N = 0.0
    if hydrodynamics == "nonlocal":
        # N(s) = int [Dh(s,s') phi(s') - h_s(s) phi(s)]/|s-s'| ds'
        #      = int (Dh - h_s(s)) phi(s')/|s-s'| ds' + h_s(s) S[phi](s), GL on each side of s
        S_phi = Legendre(S_diag[:len(phi.coef)] * phi.coef, domain=dom)
        lo = np.stack([np.zeros_like(sn), sn])
        hi = np.stack([sn, np.ones_like(sn)])
        t = lo[..., None] + (hi - lo)[..., None] * (x + 1) / 2
        wt = (hi - lo)[..., None] * wx / 2
        si = sn[None, :, None]
        divided = (h(si) - h(t)) / (si - t)
        N = np.sum(wt * (divided - h_s(si)) * phi(t) / np.abs(t - si), axis=(0, 2)) \
            + h_s(sn) * S_phi(sn)
    numerator = (np.sum(w_q * q(s_q) * (c0 + L_q - 3) * phi(s_q) * h_s(s_q))
                 + np.sum(wn * q(sn) * N) - np.sum(wn * tau(sn) * h_s(sn)))
    return numerator / np.sum(wn * (sn - 0.5) * q(sn))


def _large_c0_fit(degree, hydrodynamics):
    """(a, b) of Omega/(12 sin cos) = a + b/c0 + ... fitted over c0 = 25..800 (quartic in
    1/c0; the end regions where c(s) + 1 < 0 are ~e^{-25} wide, far below the resolution)."""
    c0s = np.array([25.0, 50.0, 100.0, 200.0, 400.0, 800.0])
    y = np.array([galerkin_rate(c, degree, hydrodynamics=hydrodynamics) for c in c0s]) / 12
    return np.linalg.lstsq(np.vander(1 / c0s, 5, increasing=True), y, rcond=None)[0][:2]


@pytest.mark.parametrize("c0", [5.0, 9.21, 20.0])
def test_the_galerkin_code_reproduces_the_spheroid_coefficient(c0):
    # chapter 4, B = 1: Omega/(sin cos) = A = 11 (c - 369/110)/420 [thesis eq. 4.37, confirmed
    # in ch4]; h is a polynomial there, so degree 12 is exact (rounding ~1e-12)
    assert galerkin_rate(c0, 12, thickness="spheroidal") == pytest.approx(
        11 * (c0 - 369 / 110) / 420, rel=1e-9)


def test_the_rotation_coefficients_against_the_finite_c0_galerkin_solution():
    """C.18 and C.23 errata: the large-c0 fit of the Galerkin solution (degree 60). The exact
    solution has logarithmic end singularities, so the Galerkin error decays algebraically
    (b: 3.0%, 0.9%, 0.5% off at degree 20, 40, 60); tolerance 1.5% on b. The thesis's
    b = J1 + J2 + J3 is 8 times larger."""
    a, b = _large_c0_fit(60, "nonlocal")
    derived_a, derived_b = (float(v) / 6 for v in C.consistent_coefficients())
    thesis_b = _float(C.rate_correction_decimal()) / 6
    assert a == pytest.approx(derived_a, rel=1e-5)     # 5e-7 off at degree 60
    assert b == pytest.approx(derived_b, rel=1.5e-2)
    assert abs(thesis_b - b) > 5 * abs(b)
    # the epsilon bound of a positive rate: exp(-29/140) (consistent) vs 0.196 (printed)
    bound = math.exp(b / a / 2)
    assert bound == pytest.approx(_float(C.epsilon_bound_consistent()), rel=1e-2)
    assert bound > 0.5 > 0.196


def test_the_expansion_machinery_with_local_hydrodynamics():
    """Without S and the non-local term (local slender-body theory) the same expansion, with
    q = x zeta - x^2 (L + 1) zeta and h1'''' built from M[f] = (L + 1) f, gives
    6 b = 13229/36000 - pi^2/24; the Galerkin fit (degree 60, S = 0, N = 0) agrees."""
    J0, J1, J2, J3 = C.J_integrals()
    a_fn, h_s, w = C.L_S + 1, sp.diff(C.h(), s), C.moment_representer()
    A, B = C.unit_integral(a_fn), C.unit_integral(a_fn**2)
    H1 = C.unit_integral(w * (a_fn**2 - B - A * (a_fn - A)))
    b_local = (J1 + J2 + J3 + H1 - C.unit_integral(a_fn * C.ZETA_S * h_s)
               + 12 * J0 * C.unit_integral(a_fn * C.ZETA_S**2))
    assert sp.simplify(6 * b_local - (sp.Rational(13229, 36000) - sp.pi**2 / 24)) == 0
    a, b = _large_c0_fit(60, "local")
    assert a == pytest.approx(_float(J0), rel=1e-5)
    assert b == pytest.approx(_float(b_local), rel=5e-3)    # 0.06% off at degree 60


def test_the_solvability_condition_reproduces_a_time_dependent_simulation():
    """The finite-c0 solvability condition (Galerkin, with the solver's regularized c(s),
    local hydrodynamics) against solvers.filament at epsilon = 0.01, beta = 2: a straight
    uniform filament released at pi/4; tan(theta) = tan(theta0) exp(2 kappa t / beta) with
    kappa = Omega/(2 sin cos). Measured: kappa = 0.01068 (N = 129; the same at beta = 8 and
    dt = 0.02) vs 0.01066; tolerance 1% (O(h^2), O(1/beta)). The two-term forms are not
    accurate at c0 = 9.2: 7/400 - 0.0438/c0 = 0.0127, the thesis's 0.0113."""
    beta, theta0, epsilon = 2.0, math.pi / 4, 0.01
    scene = Scene(epsilon=epsilon, gravity=Gravity(beta=beta), thickness="uniform",
                  stiffness="constant", hydrodynamics="local",
                  initial=StraightFilament(angle=theta0 - math.pi / 2))
    tracker = MidpointTangent(0.5)
    simulate(scene, Resolution(N=129, dt=0.05), 80.0, observers=[tracker])
    t, theta = np.asarray(tracker.t), tracker.angle + math.pi / 2
    keep = (theta < math.pi / 2 - 0.1) & (t > 2.0)       # after the shape has relaxed
    slope = np.polyfit(t[keep], np.log(np.tan(theta[keep])), 1)[0]
    kappa = galerkin_rate(None, 60, hydrodynamics="local", epsilon=epsilon) / 2
    assert slope * beta / 2 == pytest.approx(kappa, rel=1e-2)


def test_the_printed_rotation_rate_misses_the_derived_one():
    r = result("C.18: rotation rate theta_tau to O(1/c0), first moment of (C.17)")
    derived = C.rotation_rate_first_moment()
    printed = FORMULAS[r.id].printed()
    point = {"c0": "ln(10000)", "theta": "0.7"}   # epsilon = 0.01
    d, p = (float(registry.numeric_value(e, point)[0].real) for e in (derived, printed))
    assert d == pytest.approx((7 / 400 - 29 / 4000 / math.log(1e4)) * math.sin(1.4), rel=1e-14)
    assert p < 0.75 * d
