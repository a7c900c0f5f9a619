"""Tests for theory.shear: rigid rod in planar shear flow [thesis section 2.5.1]."""

import math

import mpmath as mp
import numpy as np
import pytest
import sympy as sp

from theory import shear

THETA0S = [0.0, 1e-300, -1e-300, math.pi / 64, math.pi / 4, math.pi / 2, 10 * math.pi / 18,
           17 * math.pi / 18, math.pi, math.pi - 1e-10, -7.0, 12.3, -math.pi / 2]
TIMES = [0.0, 1e-12, 0.3, 1.0, 10.0, 1e8, 1e300, -0.5, -1e8, -1e300]


def mp_rod_angle(t, theta0):
    """theta = n pi + acot(t + cot theta0'), acot on the branch (0, pi), at 50 digits."""
    with mp.workdps(50):
        th0 = mp.mpf(theta0)          # the exact binary value of the float
        if th0 == 0:
            return th0                # fixed point
        n = mp.floor(th0 / mp.pi)
        x = t + mp.cot(th0)           # cot is pi-periodic: cot(theta0') = cot(theta0)
        if x == 0:
            return n * mp.pi + mp.pi / 2
        # mpmath's acot is in (-pi/2, pi/2]; group (n+1) pi for x < 0 to keep the
        # result relatively accurate when it is close to a multiple of pi (e.g. 0).
        return (n if x > 0 else n + 1) * mp.pi + mp.acot(x)


# (t, theta0) = (-+1e300, +-1e300) are left out: there t sin(theta0) = -1 to rounding, the rod
# is crossing pi/2 where d theta/dt = -1, and theta is ill-conditioned in t (cond ~ 1e300).
CASES = [(t, th) for t in TIMES for th in THETA0S if not (abs(t) == 1e300 and abs(th) == 1e-300
                                                           and t * th < 0)]


@pytest.mark.parametrize("t, theta0", CASES)
def test_rod_angle_matches_mpmath_acot(t, theta0):
    # Reference: eq. 2.30 in mpmath at 50 digits. Tolerance: relative 1e-15 (~4 ulps), also
    # for results just next to a multiple of pi (e.g. -1e-300, pi - 1e-10).
    ref = mp_rod_angle(t, theta0)
    got = shear.rod_angle(t, theta0)
    assert abs(got - float(ref)) <= 1e-15 * abs(float(ref))


@pytest.mark.parametrize("theta0", [17 * math.pi / 18, 10 * math.pi / 18, -2.0])
def test_rod_angle_solves_the_ode(theta0):
    # Reference: mpmath Taylor-series ODE solution of theta_t = -sin^2 theta [eq. 2.29] at
    # 20 digits; the closed form must agree to double precision (rtol 1e-13).
    with mp.workdps(20):
        sol = mp.odefun(lambda t, y: -mp.sin(y) ** 2, 0, mp.mpf(theta0))
        for t in (0.5, 2.0):
            assert shear.rod_angle(t, theta0) == pytest.approx(float(sol(t)), rel=1e-13)


def test_rod_angle_is_continuous_and_starts_at_theta0(rng):
    theta0 = rng.uniform(-20, 20, size=50)
    # theta(0) = theta0 up to rounding of the stored angle (2 ulps of max(|theta0|, pi)).
    got0 = shear.rod_angle(0.0, theta0)
    assert np.all(np.abs(got0 - theta0) <= 2 * np.spacing(np.maximum(np.abs(theta0), np.pi)))
    # |theta_t| <= 1, so on a grid of step dt no jump can exceed dt (plus rounding).
    t = np.linspace(-50, 50, 20001)
    theta = shear.rod_angle(t[:, None], theta0[None, :])
    assert np.max(np.abs(np.diff(theta, axis=0))) <= (t[1] - t[0]) * (1 + 1e-9)
    # theta stays in [n pi, (n+1) pi] and decreases monotonically.
    assert np.all(np.diff(theta, axis=0) <= 0)


def test_rod_angle_derivative_is_angular_velocity():
    # Central differences (h = 1e-5, truncation ~h^2 * theta''' ~ 1e-10) vs eq. 2.29.
    t = np.linspace(-3, 3, 13)[:, None]
    theta0 = np.array([0.2, 1.4, 2.9, -4.0])
    h = 1e-5
    dtheta = (shear.rod_angle(t + h, theta0) - shear.rod_angle(t - h, theta0)) / (2 * h)
    expected = shear.rod_angular_velocity(shear.rod_angle(t, theta0))
    np.testing.assert_allclose(dtheta, expected, rtol=1e-8, atol=1e-10)


def test_rod_angle_large_time_asymptote():
    # theta ~ 1/t as t -> inf (cot theta = t + cot theta0): with t = 1e300, theta = 1e-300
    # (1 - cot(theta0)/t + ...) to machine precision; no cancellation in the stable form.
    assert shear.rod_angle(1e300, math.pi / 4) == pytest.approx(1e-300, rel=1e-15)
    assert shear.rod_angle(1e300, 0.0) == 0.0  # fixed point


def test_rod_angle_broadcasts():
    got = shear.rod_angle(np.zeros((3, 1)), np.ones(4))
    assert got.shape == (3, 4)
    assert np.ndim(shear.rod_angle(1.0, 1.0)) == 0


def test_rod_angular_velocity_values():
    # -sin^2 theta: exact values at 0, pi/2 and pi/4 (1/2 to rounding, rtol 1e-15).
    assert shear.rod_angular_velocity(0.0) == 0.0
    assert shear.rod_angular_velocity(math.pi / 2) == -1.0
    assert shear.rod_angular_velocity(math.pi / 4) == pytest.approx(-0.5, rel=1e-15)


def sympy_rod_tension():
    """Solve eq. 2.27b for the straight rod: -2(c-1) T'' = mu x_s . d_s u0, T(0) = T(1) = 0."""
    s, th, mu, c = sp.symbols("s theta mu c", positive=True)
    x = (sp.Rational(1, 2) - s) * sp.Matrix([sp.cos(th), sp.sin(th)])
    u0 = sp.Matrix([x[1], 0])
    forcing = mu * x.diff(s).dot(u0.diff(s))
    T = sp.Function("T")
    sol = sp.dsolve(sp.Eq(-2 * (c - 1) * T(s).diff(s, 2), forcing), T(s),
                    ics={T(0): 0, T(1): 0}).rhs
    return sp.lambdify((s, th, mu, c), sol, "mpmath")


@pytest.mark.parametrize("epsilon", [1e-300, 1e-8, 0.01, 0.17, 0.49])
def test_rod_tension_solves_tension_equation(epsilon):
    # Reference: sympy solution of the tension ODE, evaluated in mpmath (rtol 1e-13: a few
    # roundings in the float evaluation).
    ref = sympy_rod_tension()
    s = np.array([0.0, 0.1, 0.5, 0.77, 1.0])
    for theta in (0.3, 2.0, -1.0):
        for mu_bar in (1e-8, 4e5):
            c = -2 * mp.log(mp.mpf(epsilon))
            expected = [float(ref(mp.mpf(si), mp.mpf(theta), mu_bar, c)) for si in s]
            np.testing.assert_allclose(shear.rod_tension(s, theta, mu_bar, epsilon), expected,
                                       rtol=1e-13, atol=0)


def test_rod_tension_sign_by_quadrant():
    # Tensile in quadrants 1 and 3, compressive in 2 and 4 (thesis discussion of fig. 2.7).
    theta = np.array([0.4, 2.0, 3.5, 5.5])
    T = shear.rod_tension(0.5, theta, 1.0, 0.01)
    np.testing.assert_array_equal(np.sign(T), [1, -1, 1, -1])


@pytest.mark.parametrize("call, name", [
    (lambda: shear.rod_angle(np.nan, 0.1), "t"),
    (lambda: shear.rod_angle(1.0, np.inf), "theta0"),
    (lambda: shear.rod_angular_velocity([0.0, np.nan]), "theta"),
    (lambda: shear.rod_tension(1.5, 0.1, 1.0, 0.01), r"s = 1\.5 .*\[0, 1\]"),
    (lambda: shear.rod_tension(0.5, 0.1, 0.0, 0.01), r"mu_bar = 0\.0 .*\(0, inf\)"),
    (lambda: shear.rod_tension(0.5, 0.1, np.inf, 0.01), "mu_bar"),
    (lambda: shear.rod_tension(0.5, 0.1, 1.0, 0.6), r"epsilon = 0\.6 .*\(0, 0\.5\)"),
    (lambda: shear.rod_tension(0.5, 0.1, 1.0, 0.0), "epsilon"),
])
def test_bad_input_names_the_parameter(call, name):
    with pytest.raises(ValueError, match=name):
        call()
