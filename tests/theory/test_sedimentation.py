"""Tests for theory.sedimentation: weakly flexible sedimenting filament [thesis 4.3]."""

import math
from fractions import Fraction

import mpmath as mp
import numpy as np
import pytest
import sympy as sp
from scipy import integrate

from theory import exact_polynomials as ep
from theory import sedimentation as sed
from theory.parameters import stiffness_profile

STIFFNESS = ["uniform-material", "constant"]
THETA0S = [0.0, 1e-300, math.pi / 64, math.pi / 4, math.pi / 2]
TIMES = [0.0, 1e-12, 1.0, 50.0, 1e12]
BETAS = [1e-8, 2.0, 1e8]
EPSILONS = [1e-300, 0.01, 0.17]

# Printed closed forms [thesis 4.3.1]: A(c) and the shape h(u), u = s - 1/2.
PRINTED_A = {"uniform-material": lambda c: 3 * (c - mp.mpf(7) / 2) / 80,
             "constant": lambda c: 11 * (c - mp.mpf(369) / 110) / 420}
U = sp.symbols("u")
PRINTED_H = {"uniform-material": U**2 / 64,                                         # eq. 4.29
             "constant": (U**2 - sp.Rational(4, 3) * U**4 + sp.Rational(16, 15) * U**6) / 64}
PRINTED_I = {"uniform-material": (Fraction(1, 1920), Fraction(1, 384), Fraction(1, 384)),
             "constant": (Fraction(1, 2520), Fraction(1, 560), Fraction(101, 50400))}


def mp_params(epsilon, beta, stiffness):
    c = -2 * mp.log(mp.mpf(epsilon))
    A = PRINTED_A[stiffness](c)
    return c, A, A / mp.mpf(beta), mp.mpf(beta) * (c - 3) / A   # c, A, k, K


def close(got, ref, rtol, cond=0.0, atol=0.0):
    """|got - ref| <= rtol (1 + cond) |ref| + atol; cond = condition number w.r.t. k t."""
    return abs(float(got) - float(ref)) <= rtol * (1 + cond) * abs(float(ref)) + atol


# ----------------------------------------------------------------------------------------
# shape and shape integrals
# ----------------------------------------------------------------------------------------
@pytest.mark.parametrize("stiffness", STIFFNESS)
def test_shape_polynomial_equals_printed_form(stiffness):
    # Exact: the coefficients computed from B h_ss = s^2 (1-s)^2 / 2 equal eq. 4.29 / 4.37.
    printed = sp.Poly(PRINTED_H[stiffness], U).all_coeffs()[::-1]
    computed = sed.shape_polynomial(stiffness)
    assert [sp.Rational(f.numerator, f.denominator) for f in computed] == printed
    # Float evaluation against mpmath at 30 digits, rtol 1e-14 (Horner roundings).
    s = np.linspace(0, 1, 9)
    f = sp.lambdify(U, PRINTED_H[stiffness], "mpmath")
    expected = [float(f(mp.mpf(si) - mp.mpf(1) / 2)) for si in s]
    np.testing.assert_allclose(sed.shape(s, stiffness), expected, rtol=1e-14, atol=0)


@pytest.mark.parametrize("stiffness", STIFFNESS)
def test_shape_solves_its_definition(stiffness):
    # sympy: B(s) h_ss = s^2 (1-s)^2 / 2 and h(1/2) = h_s(1/2) = 0 [eq. 4.27-4.28], with B(s)
    # taken from theory.parameters (spheroidal thickness).
    s = sp.symbols("s")
    h = sum(sp.Rational(a.numerator, a.denominator) * (s - sp.Rational(1, 2)) ** k
            for k, a in enumerate(sed.shape_polynomial(stiffness)))
    B = 16 * s**2 * (1 - s) ** 2 if stiffness == "uniform-material" else sp.Integer(1)
    assert sp.expand(B * sp.diff(h, s, 2) - s**2 * (1 - s) ** 2 / 2) == 0
    assert h.subs(s, sp.Rational(1, 2)) == 0 and sp.diff(h, s).subs(s, sp.Rational(1, 2)) == 0
    pts = np.array([0.0, 0.3, 0.5, 1.0])
    expected = [float(B.subs(s, sp.Float(p))) for p in pts]
    np.testing.assert_allclose(stiffness_profile(stiffness).B(pts), expected, rtol=1e-15)


@pytest.mark.parametrize("stiffness", STIFFNESS)
def test_shape_integrals_equal_thesis_values(stiffness):
    # Exact rational arithmetic against the printed values (thesis 4.3.1).
    assert sed.shape_integrals(stiffness) == PRINTED_I[stiffness]


def mp_operator_P(h, s):
    """P[h](s) of eq. 4.10 by Gauss-Legendre quadrature on [0, s] and [s, 1] at 20 digits."""
    with mp.workdps(20):
        s = mp.mpf(s)
        hs = sp.lambdify(U, sp.diff(PRINTED_H[h], U), "mpmath")
        hf = sp.lambdify(U, PRINTED_H[h], "mpmath")
        half = mp.mpf(1) / 2

        def integrand(x):
            return ((hf(s - half) - hf(x - half)) / (s - x) - hs(x - half)) / abs(x - s)
        return float(mp.quad(integrand, [0, s, 1], method="gauss-legendre"))


@pytest.mark.parametrize("stiffness", STIFFNESS)
def test_shape_integrals_by_quadrature(stiffness):
    # I1, I2 by scipy quad of the printed h; I3 by nested quadrature of P[h] (inner:
    # mpmath Gauss-Legendre, which never evaluates the removable singularity s' = s).
    # Quadrature error ~1e-16 relative, hence rtol 1e-12.
    h = sp.lambdify(U, PRINTED_H[stiffness])
    hs = sp.lambdify(U, sp.diff(PRINTED_H[stiffness], U))
    I1, _ = integrate.quad(lambda s: (1 - 6 * s + 6 * s**2) * h(s - 0.5), 0, 1, epsabs=0)
    I2, _ = integrate.quad(lambda s: (s - 0.5) * hs(s - 0.5), 0, 1, epsabs=0)
    I3, _ = integrate.quad(lambda s: (s - 0.5) * mp_operator_P(stiffness, s), 0, 1, epsabs=0)
    exact = sed.shape_integrals(stiffness)
    np.testing.assert_allclose([I1, I2, I3], [float(v) for v in exact], rtol=1e-12)


def test_operator_P_pointwise_against_quadrature():
    # The exact polynomial P[h] against direct quadrature at a few stations (rtol 1e-13).
    for stiffness in STIFFNESS:
        Ph = ep.operator_P(sed.shape_polynomial(stiffness))
        for s in (0.0, 0.13, 0.5, 0.8, 1.0):
            got = ep.evaluate(Ph, np.array(s - 0.5))
            assert close(got, mp_operator_P(stiffness, s), 1e-13, atol=1e-17)


@pytest.mark.parametrize("stiffness", STIFFNESS)
def test_deflection(stiffness):
    # d.n = h sin(theta) / beta [eq. 4.16, 4.26]; at s = 0 the printed h gives 1/256 for the
    # uniform material and (1/4 - 1/12 + 1/60)/64 = 11/3840 for B = 1 (rtol 1e-14).
    h0 = {"uniform-material": 1 / 256, "constant": 11 / 3840}[stiffness]
    got = sed.deflection(0.0, np.array([0.0, math.pi / 2, -math.pi / 6]), 8.0, stiffness)
    np.testing.assert_allclose(got, [0.0, h0 / 8, -h0 / 16], rtol=1e-14, atol=1e-20)


# ----------------------------------------------------------------------------------------
# rotation coefficient and orientation
# ----------------------------------------------------------------------------------------
@pytest.mark.parametrize("stiffness", STIFFNESS)
def test_rotation_coefficient_matches_printed_form(stiffness):
    # Printed A(c) [thesis 4.3.1] in mpmath; vectorized over epsilon. rtol 1e-13: near the
    # threshold (eps = 0.17) the subtraction c - c0 amplifies the rounding of c by ~100.
    eps = np.array([1e-300, 1e-8, 0.01, 0.1, 0.17])
    expected = [float(PRINTED_A[stiffness](-2 * mp.log(mp.mpf(e)))) for e in eps]
    np.testing.assert_allclose(sed.rotation_coefficient(eps, stiffness), expected, rtol=1e-13)


@pytest.mark.parametrize("stiffness, c0", [("uniform-material", 3.5), ("constant", 369 / 110)])
def test_epsilon_threshold(stiffness, c0):
    # eps0 = exp(-c0/2): exp(-7/4) ~ 0.174 and exp(-369/220) ~ 0.187 (thesis: "0.17",
    # "0.19"); rtol 1e-15.
    eps0 = sed.epsilon_threshold(stiffness)
    assert eps0 == pytest.approx(math.exp(-c0 / 2), rel=1e-15)
    assert sed.rotation_coefficient(eps0 * (1 - 1e-9), stiffness) > 0
    for bad in (eps0, 0.3, [0.01, eps0 * (1 + 1e-9)]):
        with pytest.raises(ValueError, match=r"epsilon = .*\(0, 0\.1[78]\d*\).*A > 0"):
            sed.rotation_coefficient(bad, stiffness)


def test_constant_stiffness_allows_slightly_thicker_filaments():
    # 0.18 lies between the two thresholds.
    assert sed.rotation_coefficient(0.18, "constant") > 0
    with pytest.raises(ValueError, match="epsilon = 0.18"):
        sed.rotation_coefficient(0.18, "uniform-material")


@pytest.mark.parametrize("stiffness", STIFFNESS)
@pytest.mark.parametrize("epsilon", EPSILONS)
@pytest.mark.parametrize("beta", BETAS)
def test_orientation_velocities_trajectory_against_mpmath(stiffness, epsilon, beta):
    # Reference: the printed eq. 4.39-4.43 evaluated in mpmath at 60 digits (the printed
    # tan/exp forms need the extra digits for k t ~ 1e-21 and e^{2kt} ~ e^{1e22}).
    # Tolerance 1e-13 (1 + cond): cond is the condition number of each quantity with respect
    # to k t, which carries a relative rounding error of ~1e-16 (e.g. U_x ~ e^{-kt}).
    with mp.workdps(60):
        c, A, k, K = mp_params(epsilon, beta, stiffness)
        for theta0 in THETA0S:
            tan0 = mp.tan(mp.mpf(theta0))
            for t in TIMES:
                kt = k * t
                g = tan0 * mp.exp(kt)
                theta = mp.atan(g)
                Ux = (c - 3) * g / (1 + g**2)
                Vy = -(c + 1) - (c - 3) / (1 + g**2)
                X = K * (theta - mp.mpf(theta0))
                Y = -(c + 1) * t - K / 2 * mp.log((1 + tan0**2) * mp.exp(2 * kt) / (1 + g**2))
                args = (t, theta0, beta, epsilon, stiffness)
                sc = mp.sin(theta) * mp.cos(theta)
                cond_theta = abs(kt * sc / theta) if theta else 0
                assert close(sed.orientation(*args), theta, 1e-13, cond_theta)
                ux, vy = sed.velocities(*args)
                assert close(ux, Ux, 1e-13, abs(kt * mp.cos(2 * theta)), atol=1e-300)
                assert close(vy, Vy, 1e-13)
                x, y = sed.trajectory(*args)
                cond_X = abs(kt * sc / (theta - theta0)) if X else 0
                assert close(x, X, 1e-13, cond_X, atol=1e-300)
                assert close(y, Y, 1e-13)


def test_orientation_general_angles_against_ode():
    # Any real theta0: scipy DOP853 solution of theta_t = (A / 2 beta) sin 2 theta [eq. 4.38]
    # at rtol 1e-12, hence rtol 1e-9 on the comparison.
    beta, eps, st = 2.0, 0.01, "constant"
    t = np.linspace(0, 60, 7)
    for theta0 in (3.0, -2.0, 10.0, -7.5, math.pi / 2 + 0.1):
        sol = integrate.solve_ivp(lambda _, y: sed.rotation_rate(y, beta, eps, st), (0, 60),
                                  [theta0], method="DOP853", rtol=1e-12, atol=1e-14, t_eval=t)
        np.testing.assert_allclose(sed.orientation(t, theta0, beta, eps, st), sol.y[0],
                                   rtol=1e-9)


def test_orientation_symmetries(rng):
    # The dynamics have period pi and are odd in theta: theta(t; theta0 + pi) = theta + pi,
    # theta(t; -theta0) = -theta (rounding of the shifted angle only: atol 1e-14).
    t = rng.uniform(-100, 100, size=20)
    th0 = rng.uniform(-3, 3, size=20)
    args = (2.0, 0.01, "constant")
    base = sed.orientation(t, th0, *args)
    np.testing.assert_allclose(sed.orientation(t, th0 + np.pi, *args), base + np.pi, atol=1e-14)
    np.testing.assert_allclose(sed.orientation(t, -th0, *args), -base, atol=1e-14)


def test_rates_are_time_derivatives():
    # Central differences (h = 1e-4 on time scale beta/A ~ 80; error ~ h^2) vs eq. 4.38 and
    # eq. 4.40-4.41: d theta/dt = rotation_rate, dX/dt = U_x, dY/dt = V_y (rtol 1e-7).
    beta, eps, st = 2.0, 0.01, "constant"
    t = np.linspace(-30, 200, 24)[:, None]
    theta0 = np.array([1e-3, math.pi / 64, math.pi / 4, 1.5, -0.7])
    h = 1e-4
    dth = (sed.orientation(t + h, theta0, beta, eps, st)
           - sed.orientation(t - h, theta0, beta, eps, st)) / (2 * h)
    rate = sed.rotation_rate(sed.orientation(t, theta0, beta, eps, st), beta, eps, st)
    np.testing.assert_allclose(dth, rate, rtol=1e-7, atol=1e-12)
    (xp, yp), (xm, ym) = (sed.trajectory(t + h, theta0, beta, eps, st),
                          sed.trajectory(t - h, theta0, beta, eps, st))
    ux, vy = sed.velocities(t, theta0, beta, eps, st)
    np.testing.assert_allclose((xp - xm) / (2 * h), ux, rtol=1e-7, atol=1e-9)
    np.testing.assert_allclose((yp - ym) / (2 * h), vy, rtol=1e-7)


@pytest.mark.parametrize("theta0", [math.pi / 64, math.pi / 4, -1.2])
def test_trajectory_is_integral_of_velocities(theta0):
    # scipy quad of U_x, V_y from 0 to t (smooth integrands, error ~1e-14): rtol 1e-11.
    beta, eps, st = 2.0, 0.01, "constant"
    for t in (0.5, 30.0, 200.0):
        X = integrate.quad(lambda s: sed.velocities(s, theta0, beta, eps, st)[0], 0, t,
                           epsabs=0, epsrel=1e-13, limit=200)[0]
        Y = integrate.quad(lambda s: sed.velocities(s, theta0, beta, eps, st)[1], 0, t,
                           epsabs=0, epsrel=1e-13, limit=200)[0]
        np.testing.assert_allclose(sed.trajectory(t, theta0, beta, eps, st), (X, Y), rtol=1e-11)


@pytest.mark.parametrize("stiffness", STIFFNESS)
def test_limits_of_the_trajectory(stiffness):
    eps, beta, t = 0.01, 2.0, 1e12
    c = -2 * math.log(eps)
    # theta0 = 0: no rotation, Y = -2(c-1) t; theta0 = pi/2: Y = -(c+1) t (rtol 1e-14).
    assert sed.trajectory(t, 0.0, beta, eps, stiffness) == pytest.approx(
        (0.0, -2 * (c - 1) * t), rel=1e-14)
    assert sed.trajectory(t, math.pi / 2, beta, eps, stiffness)[1] == pytest.approx(
        -(c + 1) * t, rel=1e-14)
    # X(t -> inf) = terminal drift [eq. 4.45]; the float pi/2 differs from the exact angle by
    # 6e-17, hence atol 1e-15 * K on top of rtol 1e-14.
    theta0 = np.array([1e-300, math.pi / 64, math.pi / 4, math.pi / 2, -math.pi / 3])
    K = beta * (c - 3) / sed.rotation_coefficient(eps, stiffness)
    np.testing.assert_allclose(sed.trajectory(t, theta0, beta, eps, stiffness)[0],
                               sed.terminal_drift(beta, theta0, eps, stiffness),
                               rtol=1e-14, atol=1e-15 * K)
    # Terminal settling speed -(c + 1) ~ -10.21 at eps = 0.01, as quoted (4 digits printed).
    vy = sed.velocities(t, math.pi / 4, beta, eps, stiffness)[1]
    assert vy == pytest.approx(-10.21, abs=5e-3)
    assert vy == pytest.approx(-(c + 1), rel=1e-15)


@pytest.mark.parametrize("beta", BETAS)
@pytest.mark.parametrize("theta0", [1e-200, math.pi / 64, math.pi / 4, 1.5, -0.3])
def test_trajectory_depth_agrees_with_parametric_path(beta, theta0):
    # The implicit path eq. 4.44 at X = X(t) must give Y(t) (eq. 4.43), over times from
    # the past (X -> -K theta0) to the future (X -> X(inf)). The map X -> Y has condition
    # number ~ e^{|kt|}/|kt| at both ends (Y ~ ln phi, phi = theta0 + X/K -> 0 or pi/2), so
    # |kt| <= 8 and rtol 1e-10 (= 1e-13 * 1e3). (theta0 = 1e-200, not 1e-300: theta0 e^{-5}
    # and theta0 * 1e-12 must stay clear of subnormal numbers.)
    eps, st = 0.01, "constant"
    k = sed.rotation_coefficient(eps, st) / beta
    t = np.array([-5.0, -3.0, -1e-6, 1e-12, 0.5, 4.0, 8.0]) / k
    X, Y = sed.trajectory(t, theta0, beta, eps, st)
    keep = (X != 0) & (np.abs(sed.orientation(t, theta0, beta, eps, st)) < 1.5707)
    np.testing.assert_allclose(sed.trajectory_depth(X[keep], theta0, beta, eps, st), Y[keep],
                               rtol=1e-10)


@pytest.mark.parametrize("stiffness", STIFFNESS)
def test_terminal_drift(stiffness):
    eps, beta = 0.01, 10.0
    c = -2 * math.log(eps)
    K = beta * (c - 3) / sed.rotation_coefficient(eps, stiffness)
    # Printed eq. 4.45 and its limits: 0 at theta0 = 0, pi K/2 as theta0 -> 0+, odd (rtol 1e-15).
    assert sed.terminal_drift(beta, 0.0, eps, stiffness) == 0.0
    assert sed.terminal_drift(beta, 1e-300, eps, stiffness) == pytest.approx(math.pi * K / 2,
                                                                             rel=1e-15)
    th = np.linspace(-math.pi / 2, math.pi / 2, 9)
    X = sed.terminal_drift(beta, th, eps, stiffness)
    np.testing.assert_allclose(X, -X[::-1], rtol=1e-15, atol=1e-15 * K)
    pos = th > 0
    np.testing.assert_allclose(X[pos], K * (math.pi / 2 - th[pos]), rtol=1e-14, atol=1e-15 * K)
    assert np.all(np.diff(X[pos]) < 0)   # monotonic in the initial angle
    with pytest.raises(ValueError, match=r"theta0 = 2\.0 .*\[-1\.5708, 1\.5708\]"):
        sed.terminal_drift(beta, 2.0, eps, stiffness)


@pytest.mark.parametrize("stiffness", STIFFNESS)
@pytest.mark.parametrize("beta", [1e-8, 2.0, 1e8])
def test_cloud_statistics_against_quadrature(stiffness, beta):
    # Mean and variance of X(inf) for theta0 with density sin(theta0) on [0, pi/2], by
    # scipy quad (smooth integrand, error ~1e-15): rtol 1e-12.
    eps = 0.01
    drift = lambda th: sed.terminal_drift(beta, th, eps, stiffness)  # noqa: E731
    mean = integrate.quad(lambda th: drift(th) * math.sin(th), 0, math.pi / 2)[0]
    second = integrate.quad(lambda th: drift(th) ** 2 * math.sin(th), 0, math.pi / 2)[0]
    assert sed.cloud_drift_mean(beta, eps, stiffness) == pytest.approx(mean, rel=1e-12)
    assert sed.cloud_drift_variance(beta, eps, stiffness) == pytest.approx(second - mean**2,
                                                                           rel=1e-12)


# ----------------------------------------------------------------------------------------
# leading-order velocity and tension
# ----------------------------------------------------------------------------------------
@pytest.mark.parametrize("epsilon", [1e-300, 0.01, 0.3])
def test_leading_order_velocity(epsilon):
    # Eq. 4.22 assembled from the body frame (eq. 4.13-4.14) in mpmath, rtol 1e-14 (or an
    # absolute 1e-14 (c+1) for components that vanish).
    theta = [0.0, 0.3, math.pi / 4, math.pi / 2, 2.5, -1.0]
    ux, uy = sed.leading_order_velocity(np.array(theta), epsilon)
    c = -2 * mp.log(mp.mpf(epsilon))
    for i, th in enumerate(theta):
        th = mp.mpf(th)
        t_hat = mp.matrix([mp.sin(th), -mp.cos(th)])
        n_hat = mp.matrix([mp.cos(th), mp.sin(th)])
        U = 2 * (c - 1) * mp.cos(th) * t_hat - (c + 1) * mp.sin(th) * n_hat
        assert close(ux[i], U[0], 1e-14, atol=1e-14 * float(c + 1))
        assert close(uy[i], U[1], 1e-14)
    # At t = 0 the slow-time velocities reduce to the leading-order velocity.
    np.testing.assert_allclose(sed.velocities(0.0, np.array(theta), 2.0, min(epsilon, 0.1),
                                              "constant"),
                               sed.leading_order_velocity(np.array(theta), min(epsilon, 0.1)),
                               rtol=1e-14, atol=1e-14)


def test_tensions_solve_their_equations():
    # sympy: T_s - F_g cos(theta) = cos(theta) [eq. 4.23], F_g = -6 s(1-s), T(0) = 0, then
    # T(1) = 0. Float comparison rtol 1e-14.
    s, th = sp.symbols("s theta")
    T = sp.integrate(sp.cos(th) * (1 - 6 * s * (1 - s)), (s, 0, s))
    assert sp.simplify(T.subs(s, 1)) == 0
    pts = np.array([0.0, 0.2, 0.5, 0.7, 1.0])
    for theta in (0.0, 0.4, 2.0):
        expected = [float(T.subs({s: sp.Float(p), th: sp.Float(theta)})) for p in pts]
        np.testing.assert_allclose(sed.leading_order_tension(pts, theta), expected,
                                   rtol=1e-14, atol=1e-16)


def test_broadcasting():
    st = "constant"
    t, th0 = np.zeros((4, 1)), np.linspace(0, 1, 3)
    beta, eps = np.array([1.0, 2.0, 3.0]), np.full((2, 1, 1), 0.01)
    assert sed.orientation(t, th0, beta, eps, st).shape == (2, 4, 3)
    assert sed.velocities(t, th0, 1.0, 0.01, st)[0].shape == (4, 3)
    assert sed.trajectory(t, th0, beta, 0.01, st)[1].shape == (4, 3)
    assert sed.rotation_coefficient(np.full((2, 5), 0.01), st).shape == (2, 5)
    assert sed.shape(np.zeros((3, 2)), st).shape == (3, 2)
    assert sed.terminal_drift(beta[:, None], th0, 0.01, st).shape == (3, 3)
    assert np.ndim(sed.orientation(1.0, 0.3, 2.0, 0.01, st)) == 0


@pytest.mark.parametrize("call, match", [
    (lambda: sed.orientation(1.0, 0.3, math.inf, 0.01, "constant"),
     r"beta = inf .*no reorientation"),
    (lambda: sed.orientation(1.0, 0.3, 0.0, 0.01, "constant"), r"beta = 0\.0 .*\(0, inf\)"),
    (lambda: sed.orientation(1.0, 0.3, -1.0, 0.01, "constant"), "beta"),
    (lambda: sed.orientation(math.nan, 0.3, 1.0, 0.01, "constant"), "t = nan"),
    (lambda: sed.trajectory(1.0, math.inf, 1.0, 0.01, "constant"), "theta0 = inf"),
    (lambda: sed.velocities(1.0, 0.3, 1.0, 0.01, "soft"), "stiffness = 'soft'"),
    (lambda: sed.velocities(1.0, 0.3, 1.0, 0.2, "uniform-material"),
     r"epsilon = 0\.2 .*A > 0"),
    (lambda: sed.shape(1.2, "constant"), r"s = 1\.2 .*\[0, 1\]"),
    (lambda: sed.shape_integrals("soft"), "stiffness"),
    (lambda: sed.leading_order_velocity(0.3, 0.5), r"epsilon = 0\.5 .*\(0, 0\.5\)"),
    (lambda: sed.leading_order_tension(-0.1, 0.3), "s = -0.1"),
    (lambda: sed.trajectory_depth(1.0, 0.0, 2.0, 0.01, "constant"), "theta0 = 0.0"),
    (lambda: sed.trajectory_depth(1.0, 2.0, 2.0, 0.01, "constant"), "theta0 = 2.0"),
    (lambda: sed.trajectory_depth(1e9, 0.3, 2.0, 0.01, "constant"), r"X = 1000000000\.0"),
    (lambda: sed.trajectory_depth(-1e9, -0.3, 2.0, 0.01, "constant"), r"X = -1000000000\.0"),
    (lambda: sed.cloud_drift_mean(0.0, 0.01, "constant"), "beta"),
    (lambda: sed.deflection(0.5, 0.1, math.inf, "constant"), "beta = inf"),
])
def test_bad_input_names_the_parameter(call, match):
    with pytest.raises(ValueError, match=match):
        call()


def test_stiffness_is_required():
    with pytest.raises(TypeError):
        sed.orientation(1.0, 0.3, 2.0, 0.01)  # type: ignore[call-arg]


# ----------------------------------------------------------------------------------------
# terminal maximum deflection [thesis fig. 4.3b]
# ----------------------------------------------------------------------------------------
H0 = {"uniform-material": Fraction(1, 256), "constant": Fraction(11, 3840)}   # printed h(0)


def printed_poly(stiffness):
    """Printed h (eq. 4.29 / 4.37) as exact Fraction coefficients in u = s - 1/2."""
    return tuple(Fraction(int(c.p), int(c.q))
                 for c in sp.Poly(PRINTED_H[stiffness], U).all_coeffs()[::-1])


def mp_scaled_length(beta, stiffness):
    """beta L(beta) = 2 int_0^{1/2} sqrt(beta^2 + h_u^2) du for the printed h, by mpmath
    tanh-sinh at 30 digits, with breakpoints graded geometrically from the branch points
    u ~ +-32 i beta towards the midpoint (the integrand is near-singular there)."""
    hs = sp.lambdify(U, sp.diff(PRINTED_H[stiffness], U), "mpmath")
    with mp.workdps(30):
        b, half = mp.mpf(beta), mp.mpf(1) / 2
        pts = [mp.mpf(0)] + [32 * b * 2**k for k in range(-4, 2000) if 32 * b * 2**k < half]
        return 2 * mp.quad(lambda u: mp.sqrt(b**2 + hs(u) ** 2), pts + [half])


@pytest.mark.parametrize("stiffness", STIFFNESS)
def test_terminal_max_deflection_plain(stiffness):
    # d~ = h(0)/beta with the printed h(0) (rtol 1e-15: one division); it is the maximum of
    # the theta = pi/2 deflection over s (eq. 4.16, 4.26), attained at the ends.
    beta = np.array([1e-6, 0.02, 1.0, 8.0, 1e6])
    h0 = float(H0[stiffness])
    got = sed.terminal_max_deflection(beta, stiffness)
    np.testing.assert_allclose(got, h0 / beta, rtol=1e-15, atol=0)
    s = np.linspace(0, 1, 2001)[:, None]
    d = sed.deflection(s, math.pi / 2, beta, stiffness)
    np.testing.assert_allclose(d.max(axis=0), got, rtol=1e-15, atol=0)
    np.testing.assert_allclose(d[0], got, rtol=1e-15, atol=0)


@pytest.mark.parametrize("stiffness", STIFFNESS)
@pytest.mark.parametrize("beta", [1e-9, 1e-4, 0.02, 1.0, 8.0, 1e6])
def test_terminal_max_deflection_length_preserving_against_mpmath(stiffness, beta):
    # h(0) / (beta L) with beta L by mpmath at 30 digits (see mp_scaled_length). The library's
    # 32-node sinh-mapped Gauss-Legendre rule is converged to rounding (observed <= 2.2e-16
    # over 1e-10 <= beta <= 1e6), so rtol 1e-15 (a few roundings in the sum and division).
    ref = mp.mpf(H0[stiffness].numerator) / H0[stiffness].denominator / mp_scaled_length(
        beta, stiffness)
    got = sed.terminal_max_deflection(beta, stiffness, length_preserving=True)
    assert got == pytest.approx(float(ref), rel=1e-15)


def test_terminal_length_uniform_material_closed_form():
    # For h = u^2/64, h_u = u/32 and L = (1/a)[x sqrt(1 + x^2) + asinh x], a = 1/(32 beta),
    # x = a/2 (elementary integral of sqrt(1 + a^2 u^2)), evaluated in mpmath at 30 digits,
    # over 600 decades of beta; rtol 1e-15 as above.
    beta = np.logspace(-300, 300, 121)
    got = sed.terminal_max_deflection(beta, "uniform-material", length_preserving=True)
    with mp.workdps(30):
        ref = []
        for b in beta:
            a = 1 / (32 * mp.mpf(b))
            x = a / 2
            L = (x * mp.sqrt(1 + x**2) + mp.asinh(x)) / a
            ref.append(float(1 / (256 * mp.mpf(b) * L)))
    np.testing.assert_allclose(got, ref, rtol=1e-15, atol=0)


@pytest.mark.parametrize("stiffness", STIFFNESS)
def test_terminal_length_small_deflection_expansion(stiffness):
    # sqrt(1 + x) = 1 + x/2 - x^2/8 + x^3/16 - ..., x = h_s^2/beta^2 <= 1/4096, so
    # L - 1 = J/(2 beta^2) - K/(8 beta^4) + r, |r| <= N/(16 beta^6) (alternating series with
    # decreasing terms), J = int h_s^2, K = int h_s^4, N = int h_s^6, all exact rationals of
    # the printed h. L = d~ / d~_rescaled carries ~5e-16 of rounding, so atol 1e-15 on L - 1.
    dh = ep.derivative(printed_poly(stiffness))
    dh2 = ep.mul(dh, dh)
    J, K, N = (ep.integral(dh2), ep.integral(ep.mul(dh2, dh2)),
               ep.integral(ep.mul(dh2, ep.mul(dh2, dh2))))
    if stiffness == "uniform-material":
        assert J == Fraction(1, 12288)   # int_{-1/2}^{1/2} u^2 / 1024 du, by hand
    for beta in (0.5, 2.0, 5.0, 20.0, 60.0):
        L = (sed.terminal_max_deflection(beta, stiffness)
             / sed.terminal_max_deflection(beta, stiffness, length_preserving=True))
        expansion = float(J) / (2 * beta**2) - float(K) / (8 * beta**4)
        assert abs((L - 1) - expansion) <= float(N) / (16 * beta**6) + 1e-15
        # The leading term alone is correct to O(beta^-4).
        assert (L - 1) == pytest.approx(float(J) / (2 * beta**2), rel=float(K / J) / beta**2)


@pytest.mark.parametrize("stiffness", STIFFNESS)
def test_terminal_max_deflection_limits(stiffness):
    h0 = float(H0[stiffness])
    # beta -> inf: L -> 1, so the rescaled deflection is h(0)/beta (L - 1 ~ J/(2 beta^2) is
    # below rounding for beta >= 1e8; rtol 1e-15).
    big = np.array([1e8, 1e12, 1e300])
    np.testing.assert_allclose(sed.terminal_max_deflection(big, stiffness, True), h0 / big,
                               rtol=1e-15, atol=0)
    # beta -> 0: beta L -> int |h_s| = 2 h(0) (h monotonic on each half), so the rescaled
    # deflection -> 1/2, the largest symmetric deflection of a unit-length filament
    # [thesis 4.3, fig. 4.3b plateau]. 2R/(2h(0)) ~ 16 beta^2 ln(1/beta)/h(0) is below 1e-16
    # at beta = 1e-11: equal to 1/2 within rtol 1e-15 there and for any smaller beta.
    small = np.array([1e-320, 1e-300, 1e-30, 1e-11])
    np.testing.assert_allclose(sed.terminal_max_deflection(small, stiffness, True), 0.5,
                               rtol=1e-15, atol=0)
    # Monotonic in beta and below the plain prediction (L > 1); continuous across the
    # internal thresholds beta = 1e-11 (correction dropped) and beta = 1 (map scale).
    beta = np.logspace(-14, 14, 561)
    d = sed.terminal_max_deflection(beta, stiffness, length_preserving=True)
    assert np.all(np.diff(d) <= 0)
    assert np.all(d <= sed.terminal_max_deflection(beta, stiffness) * (1 + 1e-15))
    for b0 in (1e-11, 1.0):
        lo, hi = sed.terminal_max_deflection(np.array([b0 * (1 - 1e-12), b0 * (1 + 1e-12)]),
                                             stiffness, True)
        assert hi == pytest.approx(lo, rel=1e-14)


def test_terminal_max_deflection_broadcasting_and_errors():
    beta = np.full((3, 2), 0.05)
    for lp in (False, True):
        assert sed.terminal_max_deflection(beta, "constant", lp).shape == (3, 2)
        assert np.ndim(sed.terminal_max_deflection(0.05, "constant", lp)) == 0
    for bad, match in [(0.0, r"beta = 0\.0 .*\(0, inf\)"), (-1.0, "beta = -1.0"),
                       (math.nan, "beta = nan"), (math.inf, "beta = inf"),
                       ([1.0, -2.0], "beta = -2.0")]:
        for lp in (False, True):
            with pytest.raises(ValueError, match=match):
                sed.terminal_max_deflection(bad, "constant", lp)
    with pytest.raises(ValueError, match="stiffness = 'soft'"):
        sed.terminal_max_deflection(1.0, "soft")
    with pytest.raises(ValueError, match="length_preserving = 'yes'"):
        sed.terminal_max_deflection(1.0, "constant", "yes")


# ----------------------------------------------------------------------------------------
# extremes: overflow of k t and of K = beta (c - 3) / A, tiny angles, non-numbers
# ----------------------------------------------------------------------------------------
def mp_trajectory(t, theta0, beta, epsilon, stiffness):
    """(X, Y) of the printed eq. 4.42-4.43 in mpmath with 40 digits beyond those that the
    differences theta - theta0 and the logarithm lose for small |k t| (mpmath's exponent
    range is unbounded, so e^{2kt} with |kt| ~ 1e309 is exact)."""
    with mp.workdps(40):
        kt = mp_params(epsilon, beta, stiffness)[2] * mp.mpf(t)
        lost = int(-mp.log10(abs(kt))) if 0 < abs(kt) < 1 else 0
    with mp.workdps(40 + lost):
        c, A, k, K = mp_params(epsilon, beta, stiffness)
        t, th0 = mp.mpf(t), mp.mpf(theta0)
        kt = k * t
        tan0 = mp.tan(th0)
        X = K * (mp.atan(tan0 * mp.exp(kt)) - th0)
        log_ratio = mp.log(1 + tan0**2) + 2 * kt - mp.log(1 + tan0**2 * mp.exp(2 * kt))
        return X, -(c + 1) * t - K / 2 * log_ratio


@pytest.mark.parametrize("stiffness", STIFFNESS)
@pytest.mark.parametrize("beta", [1e-10, 2.0, 1e300, 1.7e308])
@pytest.mark.parametrize("theta0", [1e-300, 0.5, math.pi / 2, -1.2])
def test_trajectory_in_the_far_past_against_mpmath(stiffness, beta, theta0):
    # Regression: trajectory(-1e300, 0.5, 1e-10, 0.01, "constant") returned Y = inf (k t
    # overflowed); Y ~ 1.64e301 is right. Past times through the switch z = -2 k t = 1 of
    # the two forms of Y (k t = -0.5), against mpmath at 40 digits; rtol 1e-13 (a few
    # roundings; Y depends on k t with condition number <= 1 here).
    eps = 0.01
    k = float(sed.rotation_coefficient(eps, stiffness)) / beta
    with np.errstate(over="ignore"):            # k is subnormal for beta = 1.7e308
        times = [-1e300, -1e20, -3.0 / k, -0.5 / k * (1 + 1e-9), -0.5 / k * (1 - 1e-9),
                 -1e-300]
    for t in filter(math.isfinite, times):
        X, Y = sed.trajectory(t, theta0, beta, eps, stiffness)
        X_ref, Y_ref = mp_trajectory(t, theta0, beta, eps, stiffness)
        assert close(Y, Y_ref, 1e-13), (t, Y, Y_ref)
        assert close(X, X_ref, 1e-13, atol=1e-300), (t, X, X_ref)
    ref = mp_trajectory(-1e300, 0.5, 1e-10, 0.01, "constant")[1]
    assert float(ref) == pytest.approx(1.6420680743952e301, rel=1e-12)   # the number


def test_trajectory_is_continuous_across_the_switch_of_forms():
    # At k t = -1/2 the depth changes formula; over a step dt the path moves by |V_y| dt
    # (|V_y| <= 2(c - 1)), so the two sides agree to that plus rounding (rtol 1e-14).
    beta, eps, st = 2.0, 0.01, "constant"
    c = -2 * math.log(eps)
    t0 = -0.5 * beta / float(sed.rotation_coefficient(eps, st))
    for theta0 in (1e-3, 0.5, 1.5):
        dt = 1e-12 * abs(t0)
        lo = sed.trajectory(t0 - dt, theta0, beta, eps, st)[1]
        hi = sed.trajectory(t0 + dt, theta0, beta, eps, st)[1]
        assert abs(hi - lo) <= 2 * (c - 1) * 2 * dt + 1e-14 * abs(lo)


def test_huge_beta_gives_finite_exact_values():
    # K = beta (c - 3) / A overflows for beta ~ 1e308, but X = K (theta - theta0) and the
    # depth stay finite (X ~ (c - 3) t sin(2 theta0) / 2); no inf * 0 = nan at t = 0 or
    # theta0 = 0. Against mpmath (rtol 1e-13) and exact zeros.
    eps, st, beta = 0.01, "constant", 1.7e308
    for t in (0.0, 1.0, 1e300):
        for theta0 in (0.0, 0.4):
            X, Y = sed.trajectory(t, theta0, beta, eps, st)
            X_ref, Y_ref = mp_trajectory(t, theta0, beta, eps, st)
            assert close(X, X_ref, 1e-13, atol=1e-300) and close(Y, Y_ref, 1e-13)
    assert sed.terminal_drift(beta, 0.0, eps, st) == 0.0
    assert sed.terminal_drift(beta, 0.4, eps, st) == math.inf      # exact: K > 1.8e308
    # the depth at X = 1 for beta = 1e300: X / K ~ 3e-302, Y = O(1) (rtol 1e-13)
    assert close(sed.trajectory_depth(1.0, 0.4, 1e300, eps, st),
                 _mp_depth(1.0, 0.4, 1e300, eps, st), 1e-13)


def _mp_depth(X, theta0, beta, epsilon, stiffness):
    """Y(X) of eq. 4.44 in mpmath with 40 digits beyond those lost in phi / theta0 - 1."""
    with mp.workdps(40):
        delta = mp.mpf(X) / mp_params(epsilon, beta, stiffness)[3]
        lost = int(-mp.log10(abs(delta))) if 0 < abs(delta) < 1 else 0
    with mp.workdps(40 + lost):
        c, A, k, K = mp_params(epsilon, beta, stiffness)
        th0 = mp.mpf(theta0)
        phi = th0 + mp.mpf(X) / K
        alpha = (c + 1) / (c - 3)
        return -K * (alpha * mp.log(mp.tan(phi) / mp.tan(th0)) + mp.log(mp.sin(phi) / mp.sin(th0)))


@pytest.mark.parametrize("theta0", [5e-324, 1e-300, -1e-300])
def test_trajectory_depth_for_tiny_initial_angles(theta0):
    # Regression: the ratio tan(phi)/tan(theta0) overflowed for subnormal theta0; Y is
    # finite (~ ln(1/theta0)). Against mpmath at 40 digits, rtol 1e-13.
    beta, eps, st = 2.0, 0.01, "constant"
    X = 0.999 * sed.terminal_drift(beta, theta0, eps, st)
    assert close(sed.trajectory_depth(X, theta0, beta, eps, st),
                 _mp_depth(X, theta0, beta, eps, st), 1e-13)


def test_rates_for_huge_angles_and_subnormal_beta():
    # theta = 1.7e308: sin(2 theta) is evaluated as 2 sin cos (2 theta would overflow to inf
    # and give nan); against mpmath at 40 digits (the float angle taken exactly), rtol 1e-14.
    eps, st = 0.01, "constant"
    A = float(sed.rotation_coefficient(eps, st))
    with mp.workdps(400):
        ref = mp.mpf(A) / 2 * mp.sin(2 * mp.mpf(1.7e308))
    assert sed.rotation_rate(1.7e308, 1.0, eps, st) == pytest.approx(float(ref), rel=1e-13)
    # subnormal beta: the exact rates exceed the float range (+inf), and theta = 0 gives 0
    assert sed.rotation_rate(0.3, 5e-324, eps, st) == math.inf
    assert sed.rotation_rate(0.0, 5e-324, eps, st) == 0.0
    assert sed.deflection(0.0, 0.3, 5e-324, st) == math.inf


@pytest.mark.parametrize("call, name", [
    (lambda: sed.shape("0.3", "constant"), "s"),
    (lambda: sed.shape(0.3, {}), "stiffness"),
    (lambda: sed.shape(0.3, ["constant"]), "stiffness"),
    (lambda: sed.orientation(1.0, 1 + 1j, 2.0, 0.01, "constant"), "theta0"),
    (lambda: sed.orientation({}, 0.3, 2.0, 0.01, "constant"), "t"),
    (lambda: sed.trajectory(1.0, 0.3, "2", 0.01, "constant"), "beta"),
    (lambda: sed.trajectory(1.0, 0.3, 2.0, 0.01j, "constant"), "epsilon"),
    (lambda: sed.velocities(1.0, 0.3, True, 0.01, "constant"), "beta"),
    (lambda: sed.terminal_max_deflection(1.0, "constant", 1), "length_preserving"),
    (lambda: sed.terminal_max_deflection(1.0, "constant", "yes"), "length_preserving"),
    (lambda: sed.leading_order_tension(0.3, None), "theta"),
    (lambda: sed.rotation_coefficient("0.01", "constant"), "epsilon"),
    (lambda: sed.cloud_drift_variance([1.0, "x"], 0.01, "constant"), "beta"),
])
def test_non_numbers_name_the_parameter(call, name):
    # Strings, dicts, complex numbers, booleans and None are refused with a TypeError (or
    # ValueError) that names the parameter, not numpy's own message.
    with pytest.raises((TypeError, ValueError), match=rf"^{name} = "):
        call()


def test_cloud_variance_near_the_float_maximum():
    # (pi - 3) K^2 = 1.19e308 at beta = 1e153 is finite, although K^2 alone is not
    # (regression: the square overflowed first). mpmath at 30 digits, rtol 1e-14.
    eps, st, beta = 0.01, "uniform-material", 1e153
    with mp.workdps(30):
        c, A, k, K = mp_params(eps, beta, st)
        ref = (mp.pi - 3) * K**2
    assert sed.cloud_drift_variance(beta, eps, st) == pytest.approx(float(ref), rel=1e-14)
