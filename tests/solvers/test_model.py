"""Tests for solvers.filament.model: the tension equation against an independent ODE
solution, the implicit bending solve against dense linear algebra, and the explicit
velocity of a straight rod [thesis eq. 2.6, 2.12, 4.9]."""

import math
from functools import cache

import numpy as np
import pytest
import sympy as sp
from scipy.integrate import solve_ivp

from solvers.filament import Gravity, Scene
from solvers.filament.grid import Grid
from solvers.filament.hydrodynamics import NonlocalOperator, apply_local
from solvers.filament.model import FilamentModel

# -- a curved, unit-speed planar centreline: x_s = (cos th, sin th, 0) ---------------------
_s = sp.symbols("s")
_theta = 0.3 * _s + 0.7 * _s**2 - 0.4 * _s**3
_xs = sp.Matrix([sp.cos(_theta), sp.sin(_theta), 0])
_DERIVATIVES = [sp.lambdify(_s, list(_xs.diff(_s, k)), "numpy") for k in range(5)]


def xder(t, k):
    """Exact k-th arc-length derivative of the centreline (k = 1..5), shape (len(t), 3)."""
    t = np.atleast_1d(np.asarray(t, dtype=float))
    return np.stack([np.broadcast_to(np.asarray(c, dtype=float), t.shape)
                     for c in _DERIVATIVES[k - 1](t)], axis=-1)


def _dot(u, v):
    return np.einsum("ij,ij->i", u, v)


def profiles(scene, t):
    """c, c_s, (B, B', B'', B'''), (F_g, F_g') from the definitions in theory.parameters'
    docstring [thesis eq. 1.11, 4.1, 4.7, section 4.2.2], written out here; for the uniform
    thickness s(1-s) is replaced by sqrt((s(1-s))^2 + (eps(1-eps))^2) (the smooth end
    regularization of solvers.filament.model.local_coefficient)."""
    eps = scene.epsilon
    c0 = -2.0 * math.log(eps)
    if scene.thickness == "uniform":
        q, q0 = t * (1 - t), eps * (1 - eps)
        c = c0 + 0.5 * np.log(16 * (q**2 + q0**2))
        c_s = q * (1 - 2 * t) / (q**2 + q0**2)
    else:
        c, c_s = np.full_like(t, c0), np.zeros_like(t)
    if scene.stiffness == "uniform-material" and scene.thickness == "spheroidal":
        B = [16 * t**2 * (1 - t) ** 2, 32 * t * (1 - t) * (1 - 2 * t),
             32 * (1 - 6 * t + 6 * t**2), 32 * (12 * t - 6)]
    else:
        B = [np.ones_like(t)] + [np.zeros_like(t)] * 3
    if scene.gravity is None:
        F = [np.zeros_like(t)] * 2
    elif scene.thickness == "spheroidal":
        F = [-6 * t * (1 - t), -6 * (1 - 2 * t)]
    else:
        F = [-np.ones_like(t), np.zeros_like(t)]
    return c, c_s, B, F


def tension_source(scene, t):
    r"""(1/m) x_s . d/ds V0 with V0 = a u0 - m Lambda[b (B x_ss)_ss - F_g y]: the velocity
    without the tension, differentiated by the product rule only (no inextensibility
    identities, unlike the model's eq. 2.12 form)."""
    a, m, b = scene.coefficients
    c, c_s, B, F = profiles(scene, t)
    x1, x2, x3, x4, x5 = (xder(t, k) for k in range(1, 6))
    y = np.array([0.0, 1.0, 0.0])
    f = b * (B[0][:, None] * x4 + 2 * B[1][:, None] * x3 + B[2][:, None] * x2) \
        - F[0][:, None] * y
    f_s = b * (B[0][:, None] * x5 + 3 * B[1][:, None] * x4 + 3 * B[2][:, None] * x3
               + B[3][:, None] * x2) - F[1][:, None] * y
    tf, tf_s = _dot(x1, f), _dot(x2, f) + _dot(x1, f_s)
    dLambda = (c_s[:, None] * f + (c + 1)[:, None] * f_s + c_s[:, None] * tf[:, None] * x1
               + (c - 3)[:, None] * (tf[:, None] * x2 + tf_s[:, None] * x1))
    q = -m * _dot(x1, dLambda)
    if scene.flow is not None:  # linear flows: constant gradient
        G = scene.flow.gradient(np.zeros((len(t), 3)), 0.0)
        q = q + a * _dot(x1, np.einsum("nij,nj->ni", G, x1))
    return q / m, c, _dot(x2, x2)


@cache
def reference_tension(scene):
    r"""T(s) from x_s . x_ts = 0: the BVP -2((c-1) T')' + (c+1)|x_ss|^2 T = source,
    T(0) = T(1) = 0, by linear shooting with scipy's DOP853 (rtol 1e-12), in conservative
    form (flux (c-1) T'), integrating separately over [0, eps], [eps, 1-eps], [1-eps, 1]
    where the uniform cylinder's regularized c(s) varies fastest."""
    eps = scene.epsilon

    def rhs(t, y, forced):
        q, c, k2 = tension_source(scene, np.array([t]))
        return [y[1] / (c[0] - 1), ((c[0] + 1) * k2[0] * y[0] - forced * q[0]) / 2]

    breaks = [0.0, eps, 1 - eps, 1.0]

    def shoot(y0, forced):
        pieces, y = [], y0
        for lo, hi in zip(breaks[:-1], breaks[1:], strict=True):
            r = solve_ivp(rhs, (lo, hi), y, args=(forced,), method="DOP853", rtol=1e-12,
                          atol=1e-13, dense_output=True)
            pieces.append(r.sol)
            y = r.y[:, -1]
        return pieces, y

    particular, end_p = shoot([0.0, 0.0], 1.0)
    homogeneous, end_h = shoot([0.0, 1.0], 0.0)
    alpha = -end_p[0] / end_h[0]

    def T(t):
        out = np.empty_like(t)
        for i, (lo, hi) in enumerate(zip(breaks[:-1], breaks[1:], strict=True)):
            sel = (t >= lo) & (t <= hi)
            out[sel] = particular[i](t[sel])[0] + alpha * homogeneous[i](t[sel])[0]
        return out

    return T


def model_tension(scene, N):
    """The model's local tension with the exact derivatives passed in (so only the
    tension equation's discretization is under test); penalty irrelevant (|x_s| = 1)."""
    g = Grid(N)
    model = FilamentModel(scene, g, penalty=0.0)
    derivs = tuple(xder(g.s, k) for k in range(1, 5))
    return g, model.tension(np.zeros((N, 3)), 0.0, derivs, None)


SMOOTH_SCENES = {
    "material-stiffness+shear": Scene(stiffness="uniform-material", flow="shear",
                                      mu_bar=10.0),
    "gravity-spheroid": Scene(gravity=Gravity(0.3)),
    "extension-flow-time": Scene(flow="extension", mu_bar=3.0, time_unit="flow"),
}


@pytest.mark.parametrize("name", sorted(SMOOTH_SCENES))
def test_local_tension_converges_to_ode_solution(name):
    # Reference: the BVP above (independent derivation and solver). Second-order FD with
    # smooth coefficients: slope within 0.1 of 2 over N = 33..257, and T = 0 at the ends.
    scene = SMOOTH_SCENES[name]
    T_ref = reference_tension(scene)
    ns = np.array([33, 65, 129, 257])
    errors = []
    for N in ns:
        g, T = model_tension(scene, N)
        assert T[0] == 0.0 and T[-1] == 0.0
        errors.append(np.max(np.abs(T - T_ref(g.s))))
    order = np.polyfit(np.log(1.0 / (ns - 1)), np.log(errors), 1)[0]
    assert abs(order - 2.0) < 0.1, errors
    assert errors[-1] < 1e-4 * np.max(np.abs(T))


@pytest.mark.parametrize("kwargs", [dict(), dict(gravity=Gravity(0.5)),
                                    dict(flow="compression", mu_bar=50.0)])
def test_local_tension_uniform_thickness(kwargs):
    # Uniform thickness: c(s) varies on the scale epsilon = 0.01 near the ends (smoothly
    # regularized there), so second order sets in once h < epsilon: slope within 0.15 of 2
    # over N = 257..1025 against the BVP solution.
    scene = Scene(thickness="uniform", **kwargs)
    T_ref = reference_tension(scene)
    ns = np.array([257, 513, 1025])
    errors = []
    for N in ns:
        g, T = model_tension(scene, N)
        errors.append(np.max(np.abs(T - T_ref(g.s))))
    order = np.polyfit(np.log(1.0 / (ns - 1)), np.log(errors), 1)[0]
    assert abs(order - 2.0) < 0.15, errors


# -- the implicit bending solve -------------------------------------------------------------
def curved_positions(s):
    return np.stack([np.sin(1.3 * s) / 1.3, 0.2 * np.cos(2 * s), 0.3 * s**2], axis=-1)


def dense_operator(scene, N, shift, x_tilde):
    """shift I + m b (Lambda + K)[(B x_ss)_ss] as a dense 3N x 3N matrix, node-major
    (p = 3 i + alpha), from the elastic matrix, explicit 3x3 blocks and (non-local) the
    NonlocalOperator matrix permuted from component-major order."""
    g = Grid(N)
    model = FilamentModel(scene, g, penalty=0.0)
    _, m, b = scene.coefficients
    A = g.elastic_matrix(model.B).toarray()
    t = g.d(x_tilde, 1)
    mobility = np.zeros((3 * N, 3 * N))
    for i in range(N):
        mobility[3 * i:3 * i + 3, 3 * i:3 * i + 3] = ((model.c[i] + 1) * np.eye(3)
                                                      + (model.c[i] - 3) * np.outer(t[i], t[i]))
    if scene.hydrodynamics == "nonlocal":
        K = NonlocalOperator(g.s, g.weights, x_tilde, t, 2 * scene.epsilon).matrix
        perm = np.array([a * N + i for i in range(N) for a in range(3)])
        mobility += K[np.ix_(perm, perm)]
    return model, shift * np.eye(3 * N) + m * b * mobility @ np.kron(A, np.eye(3))


@pytest.mark.parametrize("kwargs", [
    dict(),
    dict(stiffness="uniform-material"),
    dict(thickness="uniform", gravity=Gravity(0.2)),
    dict(hydrodynamics="nonlocal"),
    dict(hydrodynamics="nonlocal", flow="shear", mu_bar=10.0, time_unit="flow"),
])
def test_implicit_solve_matches_dense_solve(kwargs, rng):
    # Reference: numpy.linalg.solve of the dense operator. cond ~ m b (c+1) 16/h^4 / shift
    # ~ 1e5 here; banded LU and GMRES (rtol 1e-10 on the preconditioned residual) agree to
    # ~1e-10 relative: rtol 1e-8 on the positions.
    scene = Scene(**kwargs)
    N, dt = 25, 1e-3
    g = Grid(N)
    shift = 1.5 / dt
    x_tilde = curved_positions(g.s) + np.array([3.0, -1.0, 0.5])
    rhs = shift * x_tilde + 50.0 * rng.standard_normal((N, 3))
    model, M = dense_operator(scene, N, shift, x_tilde)
    expected = np.linalg.solve(M, rhs.reshape(-1)).reshape(N, 3)
    got = model.implicit_solve(shift, x_tilde, rhs, x_tilde)
    np.testing.assert_allclose(got, expected, rtol=0, atol=1e-8 * np.max(np.abs(expected)))


# -- explicit velocity of a straight rod in a linear flow ------------------------------------
@pytest.mark.parametrize("flow", ["shear", "extension", "compression"])
@pytest.mark.parametrize("time_unit", ["elastic", "flow"])
def test_straight_rod_explicit_velocity(flow, time_unit):
    # A straight rod: no bending force, x_ss = 0. The tension only moves it along itself,
    # so the normal velocity is exactly a u0 . n; the tension is quadratic in s (its ODE
    # has a constant source) and the second-order stencils are exact on it, so the
    # discrete stretching rate x_s . D1 v vanishes to rounding (atol 1e-9 |a|).
    scene = Scene(flow=flow, mu_bar=7.0, time_unit=time_unit)
    a = scene.coefficients[0]
    g = Grid(17)
    angle = 0.4
    tangent = np.array([math.cos(angle), math.sin(angle), 0.0])
    normal = np.array([-math.sin(angle), math.cos(angle), 0.0])
    x = np.array([0.2, -0.3, 0.0]) + np.outer(g.s - 0.5, tangent)
    model = FilamentModel(scene, g, penalty=0.0)
    velocity, T, x_s = model.explicit(x, 0.0)
    np.testing.assert_allclose(velocity @ normal, a * scene.flow.velocity(x, 0.0) @ normal,
                               rtol=0, atol=1e-12 * max(1.0, a))
    np.testing.assert_allclose(_dot(x_s, g.d(velocity, 1)), 0.0, rtol=0, atol=1e-9 * a)
    # T(s) = (a/m) (t . G t) s (1 - s) / (4 (c - 1)) [solution of -2(c-1) T'' = (a/m) t.G.t]
    c = scene.slenderness.c
    _, m, _ = scene.coefficients
    stretch = tangent @ scene.flow.gradient(x, 0.0)[0] @ tangent
    np.testing.assert_allclose(T, (a / m) * stretch * g.s * (1 - g.s) / (4 * (c - 1)),
                               rtol=0, atol=1e-10 * max(1.0, abs(a / m)))


# -- the tension makes the discrete motion inextensible ---------------------------------------
_GL_NODES, _GL_WEIGHTS = np.polynomial.legendre.leggauss(12)
_FREE_AMPLITUDE = 12.0


def free_end_theta(s):
    """Tangent angle with theta' = A s^2 (1-s)^2: x_ss = x_sss = 0 at both ends (the free-end
    conditions the elastic operator assumes), so the bending force is smooth up to them."""
    return _FREE_AMPLITUDE * (s**3 / 3 - s**4 / 2 + s**5 / 5) + 0.4


def free_end_positions(s):
    """x(s) = int_0^s (cos theta, sin theta, 0) by 12-point Gauss-Legendre per cell
    (exact to rounding for this smooth integrand): unit speed, |x_s| = 1."""
    lo, hi = s[:-1], s[1:]
    u = 0.5 * (lo + hi)[:, None] + 0.5 * (hi - lo)[:, None] * _GL_NODES[None, :]
    half = 0.5 * (hi - lo)
    steps = np.stack([(np.cos(free_end_theta(u)) * _GL_WEIGHTS).sum(1) * half,
                      (np.sin(free_end_theta(u)) * _GL_WEIGHTS).sum(1) * half], axis=1)
    x = np.zeros((len(s), 3))
    x[1:, :2] = np.cumsum(steps, axis=0)
    return x


def stretching_rate(scene, N):
    """x_s . D1 v for the full velocity v = N(x) - m b (Lambda + K)[(B x_ss)_ss] on the
    free-end curve, relative to max|v|."""
    g = Grid(N)
    x = free_end_positions(g.s)
    model = FilamentModel(scene, g, penalty=0.0)
    explicit, _, d1 = model.explicit(x, 0.0)
    E = model.elastic @ x
    K = model.nonlocal_operator(x, d1)
    bend = apply_local(model.c, d1, E) + (K.apply(E) if K is not None else 0.0)
    v = explicit - model.m * model.b * bend
    return _dot(d1, g.d(v, 1)) / np.max(np.abs(v))


INEXTENSIBLE_SCENES = {
    "local-shear": Scene(flow="shear", mu_bar=10.0),
    "local-gravity-material-B": Scene(gravity=Gravity(0.5), stiffness="uniform-material"),
    "nonlocal-shear-flow-time": Scene(flow="shear", mu_bar=10.0, time_unit="flow",
                                      hydrodynamics="nonlocal"),
    "nonlocal-gravity": Scene(gravity=Gravity(0.5), hydrodynamics="nonlocal"),
    "nonlocal-extension-material-B": Scene(flow="extension", mu_bar=30.0,
                                           hydrodynamics="nonlocal",
                                           stiffness="uniform-material"),
}


@pytest.mark.parametrize("name", sorted(INEXTENSIBLE_SCENES))
def test_tension_makes_the_motion_inextensible_at_second_order(name):
    # Reference: the continuum identity x_s . v_s = 0 [thesis eq. 2.9] that the tension
    # equation enforces. On a curved free-end shape with bending, flow or gravity (and
    # K_delta), the discrete stretching rate in the middle half of the filament vanishes
    # at second order: slope within 0.1 of 2 over N = 33..257. A wrong sign or factor in
    # any term of the tension equation leaves an O(1) rate instead.
    scene = INEXTENSIBLE_SCENES[name]
    ns = np.array([33, 65, 129, 257])
    middle = []
    for N in ns:
        sigma = stretching_rate(scene, N)
        middle.append(np.max(np.abs(sigma[N // 4:3 * N // 4 + 1])))
    order = np.polyfit(np.log(1.0 / (ns - 1)), np.log(middle), 1)[0]
    assert abs(order - 2.0) < 0.1, middle
    assert middle[-1] < 1e-3
