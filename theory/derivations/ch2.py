r"""Chapter 2 with appendix A: filaments in shear and extensional flow, derived with sympy
[thesis eq. 2.11-2.52, A.3-A.28].

Conventions: arc length :math:`s \in [0, 1]` in sections 2.2-2.6.1 and
:math:`s \in [-1/2, 1/2]` in section 2.6.2; :math:`c = \ln(1/\epsilon^2)`, so
:math:`\ln(1/(\epsilon^2 e)) = c - 1`; :math:`\lambda_1 = c + 1`, :math:`\lambda_2 = c - 3`;
:math:`\bar\mu = 8\pi\mu\dot\gamma L^4/\kappa` [thesis eq. 2.8]. Appendix A works on
:math:`x \in [-L/2, L/2]` (energy) and on :math:`[0, L]` (free-beam modes).

Derived here (each from the starting point the thesis states):

* 2.11 by differentiating :math:`\boldsymbol x_s\cdot\boldsymbol x_s = 1`; the tension
  equation 2.12 (and its local form 2.27b) from 2.10 with those identities, by a small
  algebra of arc-length derivatives (:func:`_d`, :func:`_dot`);
* 2.20-2.22: the inverse and square root of the local mobility
  :math:`(c+1)\boldsymbol I + (c-3)\boldsymbol x_s\boldsymbol x_s` from its spectrum;
* 2.26: the saturation of the end-to-end MSD from the small-angle statistics of a
  3D wormlike chain (**erratum**: a factor 2);
* 2.28-2.30: the rigid rod in shear from the tangential and normal projections of 2.27a;
  2.33-2.35: the tumbling times and exponents (integral, dominant balance, random walk);
* 2.37-2.43: the stretched tension, its dimensional form, :math:`\tilde\Sigma` from the
  rescaling :math:`\xi = \pi x/L`, the mode variances and the local variance;
* 2.44-2.52: the compressional tension, the centerline equation 2.44, the Monge equation
  2.45, the first threshold of 2.46 (printed 1478 in sect. 2.6.2; a Ritz-Galerkin
  polynomial solution at 40 digits; the thresholds 7000, 17000 are quoted only in sect. 3.1
  and registered by :mod:`theory.derivations.ch3`), 2.47, the projection 2.48 and
  :math:`\sigma = 2.04` (fig. 2.16), the stationary density 2.50 and the mean amplitude
  2.51-2.52 (sympy integrals, both signs of :math:`m`), its :math:`m \to 0` exponent, the
  deterministic (:math:`\sigma \to 0`) limit and the pitchfork;
* appendix A: the Euler-Lagrange equation A.3-A.4, the energy by parts A.8-A.11, the mode
  decomposition A.17 and equipartition A.18-A.19, the variance A.24, the free-free beam
  A.25-A.28 (coefficients, solvability condition, modes, eigenvalues, asymptotics).

Errata: 2.26 prints :math:`2/45` for :math:`1/45`; the text before 2.48 states that 2.46
has orthogonal eigenfunctions, but :math:`\mathcal L` is not symmetric (its advection
term), so the projection behind :math:`\gamma` is a one-mode Galerkin approximation, not
the exact threshold growth rate; A.3 writes :math:`\partial\mathcal E/\partial x` for
:math:`\partial\mathcal E/\partial h`; A.28 writes :math:`k_n^4 = \lambda_n/A` for
:math:`\lambda_n/\kappa`.
"""

from __future__ import annotations

from functools import cache

import mpmath as mp
import sympy as sp
from sympy.calculus.euler import euler_equations

from theory import extension, shear, stretch_coil
from theory.eigen import buckling_thresholds

from .registry import formula

__all__: list[str] = ["DENSITY_POINTS", "TANGENT", "xx"]

# ----------------------------------------------------------------------------------------
# symbols (shared by derived and printed forms: matched by name)
# ----------------------------------------------------------------------------------------
s = sp.Symbol("s", real=True)
t = sp.Symbol("t", real=True)
x = sp.Symbol("x", real=True)
xi = sp.Symbol("xi", real=True)
c = sp.Symbol("c", positive=True)                  # ln(1/epsilon^2) where epsilon is not used
epsilon = sp.Symbol("epsilon", positive=True)
C_EPS = sp.log(1 / epsilon**2)                      # c as a function of epsilon [eq. 1.11]
lambda1, lambda2 = sp.symbols("lambda1 lambda2", positive=True)   # c + 1, c - 3
mu_bar, mu_cr = sp.symbols("mu_bar mu_cr", positive=True)
theta, theta0 = sp.symbols("theta theta0", real=True)
mu, gammadot, kappa, L = sp.symbols("mu gammadot kappa L", positive=True)
l_p, d_r, k_BT = sp.symbols("l_p d_r k_BT", positive=True)
m = sp.Symbol("m", real=True)
gamma, omega, sigma = sp.symbols("gamma omega sigma", positive=True)
a = sp.Symbol("a", nonnegative=True)                # amplitude of the first buckled mode
A1, A2 = sp.symbols("A1 A2", real=True)
k = sp.Symbol("k", positive=True)                   # free-beam wavenumber
T = sp.Function("T")
HALF = sp.Rational(1, 2)

#: exact sample values of c and of epsilon = 0.01, the aspect ratio of the thesis's runs
C_SAMPLE = "log(10000)"
EPS = "1/100"


def _exponents(expr, variables):
    r"""The exponents :math:`v\,\partial_v \ln(\mathrm{expr})` of a power law in ``variables``."""
    return tuple(sp.simplify(v * sp.diff(sp.log(expr), v)) for v in variables)


# ----------------------------------------------------------------------------------------
# 2.2: inextensibility identities and the tension equation
# ----------------------------------------------------------------------------------------
# A scalar algebra for arc-length derivatives: x^(i) is the i-th s-derivative of the
# centerline (i >= 1), xi^(p) that of the Brownian force. A vector is a dict
# {("x", i) or ("xi", p): scalar coefficient}; dot products of two basis vectors are
# symbols, and d/ds acts on them by the product rule.
_DOTS: dict[sp.Symbol, tuple] = {}


def _name(kind, i):
    return kind + ("_" + "s" * i if i else "")


def _dot_symbol(u, v):
    u, v = sorted((u, v), key=lambda key: (key[0] != "xi", key[1]))   # xi first, then x
    if u[0] == "xi" and v[0] == "xi":
        raise ValueError("xi . xi does not occur in the tension equation")
    sym = sp.Symbol(f"({_name(*u)}.{_name(*v)})", real=True)
    _DOTS[sym] = (u, v)
    return sym


def _next(key):
    return (key[0], key[1] + 1)


def _d(expr):
    """d/ds of a scalar: explicit s-dependence (T(s)) plus the product rule on dot symbols."""
    expr = sp.sympify(expr)
    out = sp.diff(expr, s)
    for sym in expr.free_symbols & set(_DOTS):
        u, v = _DOTS[sym]
        out += sp.diff(expr, sym) * (_dot_symbol(_next(u), v) + _dot_symbol(u, _next(v)))
    return out


def _dvec(vec):
    out: dict = {}
    for key, coeff in vec.items():
        out[key] = out.get(key, 0) + _d(coeff)
        out[_next(key)] = out.get(_next(key), 0) + coeff
    return out


def _dot(u, v):
    return sum((cu * cv * _dot_symbol(ku, kv) for ku, cu in u.items() for kv, cv in v.items()),
               sp.Integer(0))


def _add(*terms):
    """Sum of (scalar, vector) pairs."""
    out: dict = {}
    for scale, vec in terms:
        for key, coeff in vec.items():
            out[key] = out.get(key, 0) + scale * coeff
    return out


X1 = {("x", 1): sp.Integer(1)}                     # the unit tangent x_s


def xx(i: int, j: int) -> sp.Symbol:
    r"""The symbol of the dot product :math:`\boldsymbol x^{(i)}\cdot\boldsymbol x^{(j)}`.

    Parameters
    ----------
    i, j : int
        The orders of the arc-length derivatives (1 is the tangent :math:`\boldsymbol x_s`).

    Returns
    -------
    sympy.Symbol
        The (real) dot-product symbol, the same for ``(i, j)`` and ``(j, i)``.
    """
    return _dot_symbol(("x", i), ("x", j))


@cache
def _inextensibility_rules():
    r"""Differentiate :math:`\boldsymbol x_s\cdot\boldsymbol x_s - 1 = 0` four times; the
    k-th derivative is solved for :math:`\boldsymbol x_s\cdot\boldsymbol x^{(k+1)}` after
    substituting the identities already found."""
    rules = {xx(1, 1): sp.Integer(1)}
    condition = xx(1, 1) - 1
    for order in range(2, 6):
        condition = sp.expand(_d(condition).subs(rules))
        target = xx(1, order)
        rules[target] = sp.solve(condition, target)[0]
    return rules


@formula("2.11", "inextensibility identities (2.11b-e)",
         printed=lambda: (sp.Integer(0), -xx(2, 2), -3 * xx(2, 3),
                          -3 * xx(3, 3) - 4 * xx(2, 4)))
def inextensibility_identities():
    r"""[thesis eq. 2.11] :math:`\boldsymbol x_s\cdot\boldsymbol x^{(k)}`, k = 2..5, from
    repeated arc-length derivatives of :math:`\boldsymbol x_s\cdot\boldsymbol x_s = 1`."""
    rules = _inextensibility_rules()
    return tuple(rules[xx(1, order)] for order in range(2, 6))


#: names of the carried non-local terms x_s . d/ds K[...] (K is linear)
K_TENSION, K_BENDING, K_NOISE = sp.symbols(
    "(x_s.dK[(Tx_s)_s]) (x_s.dK[x_ssss]) (x_s.dK[xi])", real=True)
U_S = sp.Symbol("(x_s.du0)", real=True)            # x_s . d u_0/ds
G_NOISE = sp.sqrt(L / l_p)                          # the noise amplitude sqrt(L/l_p)


@cache
def _tension_equation(brownian: bool, nonlocal_: bool):
    r"""2.10, :math:`\boldsymbol x_s\cdot\partial_s(\Lambda[\boldsymbol f] + K[\boldsymbol f])
    - \bar\mu\,\boldsymbol x_s\cdot\partial_s\boldsymbol u_0 = 0`, with
    :math:`\boldsymbol f = -(T\boldsymbol x_s)_s + \boldsymbol x_{ssss} + \sqrt{L/\ell_p}\,\xi`
    [eq. 2.7] and :math:`\Lambda[\boldsymbol f] = (c+1)\boldsymbol f + (c-3)
    (\boldsymbol x_s\cdot\boldsymbol f)\boldsymbol x_s` [eq. 1.11], reduced by 2.11."""
    rules = _inextensibility_rules()
    Ts = T(s)
    force = {("x", 1): -Ts.diff(s), ("x", 2): -Ts, ("x", 4): sp.Integer(1)}
    if brownian:
        force[("xi", 0)] = G_NOISE
    tangential = sp.expand(_dot(X1, force).subs(rules))
    mobility = _add((c + 1, force), ((c - 3) * tangential, X1))
    local = sp.expand(_dot(X1, _dvec(mobility)).subs(rules))
    nonlocal_part = 0
    if nonlocal_:
        nonlocal_part = -K_TENSION + K_BENDING + (G_NOISE * K_NOISE if brownian else 0)
    return sp.expand(local + nonlocal_part - mu_bar * U_S)


def _printed_tension_equation(brownian: bool, nonlocal_: bool):
    Ts = T(s)
    lhs = -2 * (c - 1) * Ts.diff(s, 2) + (c + 1) * xx(2, 2) * Ts
    rhs = mu_bar * U_S + (7 * c - 5) * xx(2, 4) + 6 * (c - 1) * xx(3, 3)
    if brownian:
        rhs += (-2 * (c - 1) * G_NOISE * _dot_symbol(("xi", 1), ("x", 1))
                - (c - 3) * G_NOISE * _dot_symbol(("xi", 0), ("x", 2)))
    if nonlocal_:
        lhs -= K_TENSION
        rhs -= K_BENDING + (G_NOISE * K_NOISE if brownian else 0)
    return sp.Eq(lhs, rhs)


@formula("2.12", "tension equation (Brownian, non-local)",
         printed=lambda: _printed_tension_equation(True, True))
def tension_equation():
    r"""[thesis eq. 2.12] From 2.10 with the force 2.7 and the identities 2.11; the non-local
    terms :math:`\boldsymbol x_s\cdot\partial_s K[\cdot]` are carried by linearity."""
    return _tension_equation(True, True)


@formula("2.27b", "local tension equation (non-Brownian)",
         printed=lambda: _printed_tension_equation(False, False))
def local_tension_equation():
    r"""[thesis eq. 2.27b] 2.10 without Brownian force and non-local operator."""
    return _tension_equation(False, False)


# ----------------------------------------------------------------------------------------
# 2.3.2: inverse and square root of the local mobility
# ----------------------------------------------------------------------------------------
# The tangent as a rational unit vector (inverse stereographic projection, parameters u, v):
# |t| = 1 identically, so every check below is a rational identity. The printed matrices
# use a symbolic tangent (t1, t2, t3).
_u, _v = sp.symbols("u v", real=True)
_UNIT = sp.Matrix([2 * _u, 2 * _v, 1 - _u**2 - _v**2]) / (1 + _u**2 + _v**2)
#: The symbolic tangent (t1, t2, t3) of the printed mobility matrices.
TANGENT = sp.Matrix(sp.symbols("t1:4", real=True))
_TT = TANGENT * TANGENT.T
_MOBILITY_SAMPLES = [{"c": C_SAMPLE, "t1": "2/7", "t2": "3/7", "t3": "6/7"},
                     {"c": "7/2", "t1": "1/3", "t2": "-2/3", "t3": "2/3"}]


@cache
def _mobility_spectrum():
    r"""Eigenvalues of :math:`(c+1)\boldsymbol I + (c-3)tt`: along :math:`t` and along a normal
    :math:`n = \partial_u t` (:math:`n\cdot t = 0` identically)."""
    mobility = (c + 1) * sp.eye(3) + (c - 3) * _UNIT * _UNIT.T
    normal = _UNIT.diff(_u)
    if sp.cancel(normal.dot(_UNIT)) != 0:
        raise ArithmeticError("n is not normal to t")
    along = sp.cancel((mobility * _UNIT)[0] / _UNIT[0])
    across = sp.cancel((mobility * normal)[0] / normal[0])
    for vec, value in ((_UNIT, along), (normal, across)):
        if any(sp.cancel(e) != 0 for e in mobility * vec - value * vec):
            raise ArithmeticError("not an eigenvector")
    return across, along


def _function_of_mobility(f_across, f_along):
    r""":math:`F(\Lambda) = F(\lambda_\perp)(\boldsymbol I - tt) + F(\lambda_\parallel)tt`
    as :math:`a\boldsymbol I + b\,tt` with the symbolic tangent."""
    across, along = _mobility_spectrum()
    a_, b_ = f_across(across), f_along(along) - f_across(across)
    return sp.simplify(a_) * sp.eye(3) + sp.simplify(b_) * _TT


@formula("2.20", "beta of the inverse mobility (alpha/(1-alpha) and closed form)",
         printed=lambda: ((lambda al: al / (1 - al))((3 - c) / (c + 1)),
                          -(c - 3) / (2 * (c - 1))),
         samples=[{"c": C_SAMPLE}, {"c": "7/2"}])
def inverse_mobility_beta():
    r"""[thesis eq. 2.20] :math:`(\boldsymbol I - \alpha tt)(\boldsymbol I + \beta tt) =
    \boldsymbol I`, :math:`\alpha = (3-c)/(c+1)`, solved for :math:`\beta` (3x3 matrices,
    unit tangent); every element is checked."""
    alpha = (3 - c) / (c + 1)
    beta = sp.Symbol("beta")
    tt = _UNIT * _UNIT.T
    product = (sp.eye(3) - alpha * tt) * (sp.eye(3) + beta * tt) - sp.eye(3)
    solution = sp.solve(sp.cancel(product[0, 0]), beta)[0]
    if any(sp.cancel(e.subs(beta, solution)) != 0 for e in product):
        raise ArithmeticError("beta does not invert the mobility")
    return solution, solution


@formula("2.21", "inverse of the local mobility",
         printed=lambda: (sp.eye(3) - (c - 3) / (2 * (c - 1)) * _TT) / (c + 1),
         samples=_MOBILITY_SAMPLES)
def inverse_mobility():
    r"""[thesis eq. 2.21] :math:`[(c+1)\boldsymbol I + (c-3)\boldsymbol x_s\boldsymbol x_s]^{-1}`
    from its spectrum: :math:`c+1` on the normal plane, :math:`2(c-1)` along the tangent."""
    return _function_of_mobility(lambda e: 1 / e, lambda e: 1 / e)


def _printed_root(sign):
    return sp.sqrt(1 / (c + 1)) * (sp.eye(3) + (-1 + sign * sp.sqrt((c + 1) / (2 * (c - 1))))
                                   * _TT)


@formula("2.22", "square roots B of the inverse mobility (both signs)",
         printed=lambda: (_printed_root(1), _printed_root(-1)), samples=_MOBILITY_SAMPLES)
def inverse_mobility_square_root():
    r"""[thesis eq. 2.22] :math:`\boldsymbol B^2 = \Lambda^{-1}` with the positive root on the
    normal plane and either sign along the tangent."""
    return tuple(_function_of_mobility(lambda e: 1 / sp.sqrt(e),
                                       lambda e, sign=sign: sign / sp.sqrt(e))
                 for sign in (1, -1))


# ----------------------------------------------------------------------------------------
# 2.4: end-to-end fluctuations of a free wormlike chain
# ----------------------------------------------------------------------------------------
@formula("2.26", "saturation of the end-to-end MSD, in units of L^2",
         printed=lambda: sp.Rational(2, 45) * (L / l_p)**2,
         samples=[{"L": 1, "l_p": 4}, {"L": "3/2", "l_p": 25}],
         note="factor 2: a free 3D wormlike chain (l_p of eq. 1.27) saturates at "
              "2 Var R = (1/45)(L/l_p)^2 L^2; printed 2/45")
def end_to_end_msd_saturation():
    r"""[thesis eq. 2.26, 1.27] For :math:`\ell_p \gg L`, :math:`\boldsymbol x_s = (\sqrt{1 -
    |\boldsymbol u|^2}, \boldsymbol u)` with the two transverse components :math:`u_i(s)`
    Brownian motions of variance :math:`s/\ell_p` (so that :math:`\langle\boldsymbol
    x_s\cdot\boldsymbol x_s'\rangle = e^{-|s-s'|/\ell_p}`); to leading order (expanded
    below) :math:`R = L - \frac12\int_0^L |\boldsymbol u - \bar{\boldsymbol u}|^2 ds`.
    For a Gaussian process
    :math:`\mathrm{Var}\int(u - \bar u)^2 = 2\,\mathrm{tr}\,K^2` with :math:`K` the
    covariance of :math:`u - \bar u`; at long times :math:`R(t)` and :math:`R(0)` are
    independent, :math:`\Delta_R = 2\,\mathrm{Var}\,R`."""
    # R^2 = (int sqrt(1 - |u|^2) ds)^2 + |int u ds|^2 with u = O(delta); w = |u(s)|^2,
    # J = int |u|^2 ds, K2 = |int u ds|^2
    delta, w, J, K2 = sp.symbols("delta w J K2", positive=True)
    along = sp.series(sp.sqrt(1 - delta**2 * w), delta, 0, 4).removeO()      # 1 - delta^2 w/2
    along = along.coeff(w, 0) * L + along.coeff(w, 1) * J      # int_0^L: L - delta^2 J/2
    R = sp.series(sp.sqrt(along**2 + delta**2 * K2), delta, 0, 4).removeO()
    if sp.simplify(2 * (L - R) / delta**2 - (J - K2 / L)) != 0:
        raise ArithmeticError("R != L - (J - |int u|^2/L)/2")
    # ... and J - |int u|^2/L = int |u - mean(u)|^2: the shortening of R
    s1, s2 = sp.symbols("s1 s2", positive=True)

    def mean_min(v):                                   # int_0^1 min(v, w) dw
        w = sp.Symbol("w", positive=True)
        return sp.integrate(w, (w, 0, v)) + sp.integrate(v, (w, v, 1))

    mean_mean = sp.integrate(mean_min(s1), (s1, 0, 1))
    covariance = s2 - mean_min(s1) - mean_min(s2) + mean_mean        # K(s1, s2), s2 < s1
    trace = 2 * sp.integrate(sp.integrate(covariance**2, (s2, 0, s1)), (s1, 0, 1))
    var_one = 2 * trace * (L**2 / l_p)**2          # Var int_0^L (u_i - mean)^2 ds
    var_R = sp.Rational(1, 4) * 2 * var_one        # two independent components, (1/2)^2
    return sp.simplify(2 * var_R / L**2)


# ----------------------------------------------------------------------------------------
# 2.5.1: rigid rod in shear
# ----------------------------------------------------------------------------------------
@cache
def _rod_in_shear():
    r"""2.27a for :math:`\boldsymbol x = (1/2 - s)\hat{\boldsymbol e}_\theta`,
    :math:`\boldsymbol u_0 = (y, 0, 0)`, straight (:math:`\boldsymbol x_{ss} = 0`):
    :math:`\bar\mu\boldsymbol x_t = \bar\mu\boldsymbol u_0 - \Lambda\cdot(-T_s\boldsymbol x_s)`,
    projected on :math:`\hat{\boldsymbol e}_\theta` and its normal."""
    th = sp.Function("theta")(t)
    e_theta = sp.Matrix([sp.cos(th), sp.sin(th), 0])
    e_normal = sp.Matrix([-sp.sin(th), sp.cos(th), 0])
    pos = (HALF - s) * e_theta
    x_s = pos.diff(s)
    u0 = sp.Matrix([pos[1], 0, 0])
    Ts = T(s)
    mobility = (C_EPS + 1) * sp.eye(3) + (C_EPS - 3) * x_s * x_s.T
    residual = mu_bar * pos.diff(t) - mu_bar * u0 + mobility * (-Ts.diff(s) * x_s)
    tangential = sp.simplify(residual.dot(e_theta))
    normal = sp.simplify(residual.dot(e_normal))
    return th, pos, tangential, normal


@formula("2.28", "tension of a rigid rod in shear",
         printed=lambda: mu_bar * sp.sin(2 * theta) / (8 * (C_EPS - 1)) * s * (1 - s),
         samples=[{"s": "1/3", "theta": "7/10", "mu_bar": 4000, "epsilon": EPS},
                  {"s": "9/10", "theta": "5/2", "mu_bar": "1/3", "epsilon": "1/20"}],
         implementation=lambda p: shear.rod_tension(p["s"], p["theta"], p["mu_bar"],
                                                    p["epsilon"]))
def rod_tension_in_shear():
    r"""[thesis eq. 2.28] The tangential projection of 2.27a, :math:`T(0) = 0`; also checked:
    :math:`T(1) = 0` and the local tension equation 2.27b, :math:`-2(c-1)T_{ss} =
    \bar\mu\,\boldsymbol x_s\cdot\partial_s\boldsymbol u_0`."""
    th, pos, tangential, _ = _rod_in_shear()
    Ts = T(s)
    solution = sp.dsolve(tangential, Ts, ics={Ts.subs(s, 0): 0}).rhs
    if sp.simplify(solution.subs(s, 1)) != 0:
        raise ArithmeticError("T(1) != 0")
    x_s, u0_s = pos.diff(s), sp.Matrix([pos[1], 0, 0]).diff(s)
    if sp.simplify(-2 * (C_EPS - 1) * solution.diff(s, 2) - mu_bar * x_s.dot(u0_s)) != 0:
        raise ArithmeticError("the tension does not solve 2.27b")
    return solution.subs(th, theta)


@formula("2.29", "angular velocity of a rigid rod in shear",
         printed=lambda: -sp.sin(theta)**2,
         samples=[{"theta": "7/10"}, {"theta": "-3"}],
         implementation=lambda p: shear.rod_angular_velocity(p["theta"]))
def rod_angular_velocity():
    r"""[thesis eq. 2.29] The normal projection of 2.27a (the tension drops out)."""
    th, _, _, normal = _rod_in_shear()
    theta_t = sp.solve(normal, th.diff(t))[0]
    return sp.simplify(theta_t.subs(th, theta))


@formula("2.30", "angle of a rigid rod in shear",
         # cot^{-1} with range (0, pi), continuous in t (sympy's acot has range (-pi/2, pi/2])
         printed=lambda: sp.pi / 2 - sp.atan(t + sp.cot(theta0)),
         samples=[{"t": "1/2", "theta0": "pi/3"}, {"t": 1, "theta0": "10*pi/18"},
                  {"t": 8, "theta0": "17*pi/18"}],
         implementation=lambda p: shear.rod_angle(p["t"], p["theta0"]), simplify=False)
def rod_angle():
    r"""[thesis eq. 2.30] ``dsolve`` of 2.29 with :math:`\theta(0) = \theta_0`; sympy returns
    the principal branch, valid where :math:`t + \cot\theta_0 > 0` (the samples)."""
    th = sp.Function("theta")
    theta0_pos = sp.Symbol("theta0", positive=True)
    solution = sp.dsolve(sp.Eq(th(t).diff(t), rod_angular_velocity().subs(theta, th(t))),
                         th(t), ics={th(0): theta0_pos}).rhs
    return solution.subs(theta0_pos, theta0)


# ----------------------------------------------------------------------------------------
# 2.5.2: tumbling
# ----------------------------------------------------------------------------------------
@cache
def _peak_angle():
    r"""Stationary Fokker-Planck flux of 2.31 near :math:`\theta = 0`
    (:math:`\sin^2\theta \approx \theta^2`, diffusivity :math:`D = 2d_r` from
    :math:`\langle\xi\xi'\rangle = 4d_r\delta`): :math:`J = -\dot\gamma\theta^2 P - D P_\theta`.
    With :math:`\theta = \ell X` the two terms balance when :math:`\dot\gamma\ell^2 = D/\ell`."""
    ell = sp.Symbol("ell", positive=True)
    X, P = sp.Symbol("X", positive=True), sp.Function("P")
    flux = -gammadot * (ell * X)**2 * P(X) - 2 * d_r / ell * P(X).diff(X)
    advection, diffusion = (flux.coeff(P(X)) / X**2, flux.coeff(P(X).diff(X)))
    return sp.solve(sp.Eq(advection, diffusion), ell)[0]


@formula("2.33", "peak angle theta_p ~ (d_r/gammadot)^(1/3): exponents of d_r, gammadot",
         printed=lambda: (sp.Rational(1, 3), -sp.Rational(1, 3)))
def peak_angle_exponents():
    r"""[thesis text before 2.33] Dominant balance of advection and diffusion
    (:func:`_peak_angle`)."""
    return _exponents(_peak_angle(), (d_r, gammadot))


theta_p = sp.Symbol("theta_p", positive=True)


@formula("2.33", "advective time t_adv",
         printed=lambda: 2 / (gammadot * sp.tan(theta_p)),
         samples=[{"theta_p": "3/10", "gammadot": 2}, {"theta_p": "1", "gammadot": "1/7"}])
def advective_time():
    r"""[thesis eq. 2.33] The advective phase:
    :math:`\int_{\theta_p}^{\pi - \theta_p} d\theta/(\dot\gamma\sin^2\theta)`."""
    u = sp.Symbol("u", positive=True)
    return sp.integrate(1 / (gammadot * sp.sin(u)**2), (u, theta_p, sp.pi - theta_p))


@cache
def _tumbling_times():
    """Leading order of t_adv for small theta_p, and t_diff, with theta_p = C (2.33 peak)."""
    const = sp.Symbol("C", positive=True)
    peak = const * _peak_angle()
    t_adv = sp.series(advective_time(), theta_p, 0, 1).removeO().subs(theta_p, peak)
    # random walk theta_t = xi: Var(theta(t) - theta(0)) = int int 4 d_r delta = 4 d_r t
    tau = sp.Symbol("tau", positive=True)
    t_diff = sp.solve(sp.Eq(4 * d_r * tau, theta_p**2), tau)[0].subs(theta_p, peak)
    return t_adv, t_diff


@formula("2.33", "t_adv ~ d_r^(-1/3) gammadot^(-2/3): exponents",
         printed=lambda: (-sp.Rational(1, 3), -sp.Rational(2, 3)))
def advective_time_exponents():
    r"""[thesis eq. 2.33] Leading term of 2.33 for :math:`\theta_p \to 0` at the peak angle."""
    return _exponents(_tumbling_times()[0], (d_r, gammadot))


@formula("2.34", "t_diff ~ theta_p^2/d_r ~ d_r^(-1/3) gammadot^(-2/3): exponents",
         printed=lambda: (-sp.Rational(1, 3), -sp.Rational(2, 3)))
def diffusive_time_exponents():
    r"""[thesis eq. 2.34] Time for the random walk :math:`\theta_t = \xi` to spread over
    :math:`\theta_p`."""
    return _exponents(_tumbling_times()[1], (d_r, gammadot))


@formula("2.35", "tumbling frequency nu ~ gammadot^(2/3): exponent",
         printed=lambda: sp.Rational(2, 3))
def tumbling_frequency_exponent():
    r"""[thesis eq. 2.35] :math:`\nu = 1/(t_{adv} + t_{diff})`."""
    t_adv, t_diff = _tumbling_times()
    return _exponents(1 / (t_adv + t_diff), (gammadot,))[0]


# ----------------------------------------------------------------------------------------
# 2.6.1: the stretched filament
# ----------------------------------------------------------------------------------------
@formula("2.37", "steady centerline equation of a straight filament: coefficient of x_s",
         printed=lambda: -2 * (c - 1) * T(s).diff(s))
def straight_filament_mobility():
    r"""[thesis eq. 2.37] :math:`[(c+1)\boldsymbol I + (c-3)\boldsymbol x_s\boldsymbol x_s]
    \cdot(-T_s\boldsymbol x_s)` with :math:`\boldsymbol x_s\cdot\boldsymbol x_s = 1`."""
    force = {("x", 1): -T(s).diff(s)}
    vec = _add((c + 1, force), ((c - 3) * _dot(X1, force), X1))
    return sp.factor(sp.expand(vec[("x", 1)].subs(_inextensibility_rules())))


@cache
def _stretched_tension():
    r"""2.37 along :math:`\boldsymbol x_s = (1, 0)` with :math:`\boldsymbol u_0 = (s - 1/2, 0)`,
    :math:`T(0) = 0`; :math:`T(1) = 0` is checked."""
    Ts = T(s)
    ode = sp.Eq(mu_bar * (s - HALF), straight_filament_mobility().subs(c, C_EPS))
    solution = sp.dsolve(ode, Ts, ics={Ts.subs(s, 0): 0}).rhs
    if sp.simplify(solution.subs(s, 1)) != 0:
        raise ArithmeticError("T(1) != 0")
    return sp.factor(solution)


@formula("2.38", "tension of a straight filament on the extensional axis",
         printed=lambda: mu_bar / (4 * (C_EPS - 1)) * s * (1 - s),
         samples=[{"s": "1/3", "mu_bar": 1500, "epsilon": EPS},
                  {"s": "0.05", "mu_bar": "7/3", "epsilon": "1/7"}],
         implementation=lambda p: extension.stretched_tension(p["s"], p["mu_bar"], p["epsilon"]))
def stretched_tension():
    r"""[thesis eq. 2.38] From 2.37 with the boundary conditions :math:`T(0) = T(1) = 0`."""
    return _stretched_tension()


LOG_E = sp.log(1 / (epsilon**2 * sp.E))            # ln(1/(epsilon^2 e)) as printed


@formula("2.39", "dimensional tension on the extensional axis",
         printed=lambda: 2 * sp.pi * mu * gammadot / LOG_E * (L**2 / 4 - x**2),
         samples=[{"x": "0.1", "mu": "1/1000", "gammadot": 3, "kappa": "7e-2", "L": 2,
                   "epsilon": EPS},
                  {"x": "-1/3", "mu": 2, "gammadot": "1/5", "kappa": 5, "L": 1,
                   "epsilon": "1/30"}],
         implementation=lambda p: extension.stretched_tension_dimensional(
             p["x"], p["mu"], p["gammadot"], p["L"], p["epsilon"]))
def stretched_tension_dimensional():
    r"""[thesis eq. 2.39] 2.38 times the force scale :math:`\kappa/L^2`, with
    :math:`s = x/L + 1/2` and :math:`\bar\mu = 8\pi\mu\dot\gamma L^4/\kappa` [eq. 2.8]."""
    tension = stretched_tension().subs({s: x / L + HALF, mu_bar: 8 * sp.pi * mu * gammadot
                                        * L**4 / kappa})
    return sp.factor(sp.simplify(kappa / L**2 * tension))


def _rescaled_operator(bending, tau, length):
    r"""The operator :math:`\kappa W'''' - [\tau(\ell^2/4 - x^2)W']'` on
    :math:`x \in [-\ell/2, \ell/2]` in :math:`\xi = \pi x/\ell` (chain rule), divided by
    :math:`\kappa\pi^4/\ell^4` and matched to :math:`W'''' - \tilde\Sigma[(\pi^2/4 -
    \xi^2)W']'`; returns :math:`(\tilde\Sigma, \Lambda/\lambda)`."""
    W = sp.Function("W")(xi)

    def d_x(e):                                     # d/dx = (pi/length) d/dxi
        return sp.pi / length * e.diff(xi)

    x_of_xi = length * xi / sp.pi
    operator = (bending * d_x(d_x(d_x(d_x(W))))
                - d_x(tau * (length**2 / 4 - x_of_xi**2) * d_x(W)))
    scale = bending * sp.pi**4 / length**4
    sig = sp.Symbol("Sigma")
    residual = sp.expand(operator / scale - (W.diff(xi, 4) - sig * ((sp.pi**2 / 4 - xi**2)
                                                                  * W.diff(xi)).diff(xi)))
    # the coefficient of xi^2 W'' fixes Sigma; then the whole residual must vanish
    solution = sp.solve(residual.coeff(W.diff(xi, 2)).coeff(xi, 2), sig)[0]
    if sp.simplify(sp.expand(residual.subs(sig, solution))) != 0:
        raise ArithmeticError("the rescaled operator is not of the form of eq. 2.40")
    return sp.simplify(solution), 1 / scale


@formula("2.40", "sigma_tilde from mu_bar (text after 2.40)",
         printed=lambda: mu_bar / (4 * sp.pi**4 * LOG_E),
         samples=[{"mu_bar": 1500, "epsilon": EPS}, {"mu_bar": "1/3", "epsilon": "1/40"}],
         implementation=lambda p: extension.sigma_tilde(p["mu_bar"], p["epsilon"]))
def sigma_tilde_from_mu_bar():
    r"""[thesis eq. 2.40] A.6 in units of :math:`L` and :math:`\kappa`, with the tension 2.38
    in :math:`x = s - 1/2` (:math:`s(1-s) = 1/4 - x^2`), rescaled to :math:`\xi = \pi x`."""
    tau = sp.simplify(stretched_tension().subs(s, x + HALF) / (sp.Rational(1, 4) - x**2))
    return _rescaled_operator(1, tau, 1)[0]


@cache
def _dimensional_rescaling():
    tau = sp.simplify(stretched_tension_dimensional() / (L**2 / 4 - x**2))
    return _rescaled_operator(kappa, tau, L)


@formula("2.41", "sigma_tilde (dimensional)",
         printed=lambda: 2 * mu * gammadot * L**4 / (sp.pi**3 * kappa * LOG_E),
         samples=[{"mu": "1/1000", "gammadot": 3, "L": 2, "kappa": "7e-2", "epsilon": EPS},
                  {"mu": 2, "gammadot": "1/5", "L": 1, "kappa": 5, "epsilon": "1/30"}],
         implementation=lambda p: extension.sigma_tilde_dimensional(
             p["mu"], p["gammadot"], p["L"], p["kappa"], p["epsilon"]))
def sigma_tilde_dimensional():
    r"""[thesis eq. 2.41, A.7] The dimensional A.6 with the tension 2.39, rescaled to
    :math:`\xi = \pi x/L`."""
    return _dimensional_rescaling()[0]


lam_n, Lam_n = sp.symbols("lambda_n Lambda_n", positive=True)


@formula("A.7", "rescaled eigenvalue Lambda_n", printed=lambda: L**4 * lam_n / (sp.pi**4 * kappa))
def rescaled_eigenvalue():
    r"""[thesis eq. A.7] :math:`\lambda_n W` of A.6 divided by the scale :math:`\kappa\pi^4/L^4`."""
    return _dimensional_rescaling()[1] * lam_n


# ----------------------------------------------------------------------------------------
# appendix A.1-A.2: Euler-Lagrange equation, energy, equipartition, variance
# ----------------------------------------------------------------------------------------
h = sp.Function("h")
TAU = sp.Symbol("tau", positive=True)               # 2 pi mu gammadot / ln(1/(eps^2 e))
T_A2 = TAU * (L**2 / 4 - x**2)                      # eq. A.2


def _jet(expr):
    """Replace h(x) and its derivatives by symbols h, h_x, h_xx, ... (for numerical samples)."""
    expr = sp.sympify(expr).doit()
    for order in range(6, 0, -1):
        expr = expr.subs(h(x).diff(x, order), sp.Symbol("h_" + "x" * order, real=True))
    return expr.subs(h(x), sp.Symbol("h", real=True))


def _energy_density():
    return HALF * (kappa * h(x).diff(x, 2)**2 + T_A2 * h(x).diff(x)**2)     # eq. A.1


_JET_SAMPLES = [{"x": "0.3", "h": "0.2", "h_x": "-1.1", "h_xx": "0.7", "h_xxx": "2.5",
                 "h_xxxx": "-3", "kappa": 2, "tau": "1/3", "L": 1},
                {"x": "-0.45", "h": "-1", "h_x": "0.4", "h_xx": "1.3", "h_xxx": "-0.2",
                 "h_xxxx": "5", "kappa": "1/7", "tau": 11, "L": "3/2"}]


def _printed_a3():
    e = _energy_density()
    jet = {h(x).diff(x, 2): sp.Symbol("H2"), h(x).diff(x): sp.Symbol("H1")}
    back = {v: key for key, v in jet.items()}
    partial_x = sp.diff(e.subs(jet), x).subs(back)          # the explicit dE/dx as printed
    d_hx = sp.diff(e.subs(jet), sp.Symbol("H1")).subs(back)
    d_hxx = sp.diff(e.subs(jet), sp.Symbol("H2")).subs(back)
    return _jet(partial_x - d_hx.diff(x) + d_hxx.diff(x, 2))


@formula("A.3", "Euler-Lagrange operator of the energy A.1",
         printed=_printed_a3, samples=_JET_SAMPLES,
         note="dE/dx printed for dE/dh: the explicit x-dependence of T adds -tau x h_x^2")
def euler_lagrange_operator():
    r"""[thesis eq. A.3] ``sympy.calculus.euler.euler_equations`` of the density A.1 with the
    tension A.2: :math:`\partial e/\partial h - (\partial e/\partial h_x)_x +
    (\partial e/\partial h_{xx})_{xx}`."""
    (equation,) = euler_equations(_energy_density(), h(x), x)
    return _jet(equation.lhs)


@formula("A.4", "Euler-Lagrange equation: force f(x)",
         printed=lambda: _jet(kappa * h(x).diff(x, 4) - (T_A2 * h(x).diff(x)).diff(x)),
         samples=_JET_SAMPLES)
def euler_lagrange_force():
    r"""[thesis eq. A.4] The Euler-Lagrange operator (:func:`euler_lagrange_operator`)."""
    return euler_lagrange_operator()


@formula("A.11", "energy density after integration by parts",
         printed=lambda: _jet(HALF * (kappa * h(x).diff(x, 4)
                                      - (T_A2 * h(x).diff(x)).diff(x)) * h(x)),
         samples=_JET_SAMPLES)
def energy_by_parts():
    r"""[thesis eq. A.8-A.11] :math:`\int u\,v' = [uv] - \int u' v` applied to
    :math:`\kappa h_{xx}\cdot h_{xx}` (twice) and :math:`T h_x\cdot h_x`; the boundary terms
    vanish at :math:`x = \pm L/2` by :math:`h_{xx} = h_{xxx} = 0` and :math:`T = 0` (checked)."""
    hx = [h(x).diff(x, order) for order in range(5)]

    def by_parts(u, v):                        # int u v' = [u v] - int u' v
        return u * v, -u.diff(x) * v

    b1, r1 = by_parts(kappa * hx[2], hx[1])            # A.9: v' = h_xx, v = h_x
    b2, r2 = by_parts(r1 / hx[1], hx[0])               # A.10: r1 = -kappa h_xxx h_x, v = h
    b3, r3 = by_parts(T_A2 * hx[1], hx[0])             # A.9: T h_x . h_x, v = h
    integrand, boundary = r2 + r3, b1 + b2 + b3
    # the same manipulations, checked: A.8 integrand = A.11 integrand + d(boundary)/dx
    if sp.expand(2 * _energy_density() - integrand - boundary.diff(x)) != 0:
        raise ArithmeticError("integration by parts failed")
    free_ends = {hx[2]: 0, hx[3]: 0}
    for end in (L / 2, -L / 2):
        if sp.simplify(boundary.subs(free_ends).subs(x, end)) != 0:
            raise ArithmeticError("boundary terms do not vanish")
    return _jet(HALF * integrand)


_N_MODES = 3
_a = sp.symbols(f"a1:{_N_MODES + 1}", real=True)
_lam = sp.symbols(f"lambda_1:{_N_MODES + 1}", positive=True)
_Lam = sp.symbols(f"Lambda_1:{_N_MODES + 1}", positive=True)
_W = sp.symbols(f"W1:{_N_MODES + 1}", real=True)


@formula("A.17", "energy as a sum over modes (three modes)",
         printed=lambda: L / 2 * sum(an**2 * ln for an, ln in zip(_a, _lam, strict=True)))
def modal_energy():
    r"""[thesis eq. A.15-A.17] :math:`\frac12\int(\sum a_n\lambda_n W^{(n)})(\sum a_m W^{(m)})`
    with the Gram matrix :math:`\int W^{(m)}W^{(n)} = L\delta_{mn}` (A.16)."""
    gram = L * sp.eye(_N_MODES)
    return sp.expand(HALF * sum(_a[i] * _lam[i] * _a[j] * gram[i, j]
                                for i in range(_N_MODES) for j in range(_N_MODES)))


@cache
def _equipartition():
    """Second moments of two modes under the Boltzmann weight exp(-E/k_BT), E of A.17."""
    energy = modal_energy().subs(_a[2], 0)
    weight = sp.exp(-energy / k_BT)
    pair = _a[:2]

    def mean(q):
        return (sp.integrate(q * weight, (pair[0], -sp.oo, sp.oo), (pair[1], -sp.oo, sp.oo))
                / sp.integrate(weight, (pair[0], -sp.oo, sp.oo), (pair[1], -sp.oo, sp.oo)))

    return sp.Matrix(2, 2, lambda i, j: sp.simplify(mean(pair[i] * pair[j])))


@formula("A.18", "equipartition <a_m a_n> (two modes)",
         printed=lambda: sp.Matrix(2, 2, lambda i, j: sp.KroneckerDelta(i, j) * k_BT
                                   / (_lam[j] * L)))
def equipartition():
    r"""[thesis eq. A.18] Gaussian moments of the Boltzmann distribution of A.17."""
    return _equipartition()


def _printed_mode_variance():
    return sp.Matrix(2, 2, lambda i, j: sp.KroneckerDelta(i, j) * L**3
                     / (_Lam[j] * sp.pi**4 * l_p))


def _mode_variance():
    rescale = {_lam[n]: _Lam[n] * sp.pi**4 * kappa / L**4 for n in range(2)}
    return sp.simplify(_equipartition().subs(rescale).subs(k_BT, kappa / l_p))


@formula("A.19", "mode variance <a_m a_n> in Lambda_n and l_p", printed=_printed_mode_variance)
def mode_variance():
    r"""[thesis eq. A.19] A.18 with :math:`\lambda_n = \Lambda_n\pi^4\kappa/L^4` (A.7) and
    :math:`k_BT = \kappa/\ell_p` (1.28)."""
    return _mode_variance()


@formula("2.42", "mode variance <a_m a_n> (= A.19)", printed=_printed_mode_variance)
def mode_variance_chapter():
    r"""[thesis eq. 2.42] As A.19."""
    return _mode_variance()


@formula("2.43", "local variance V(x) as a mode sum (two modes; = A.24)",
         printed=lambda: L**3 / (l_p * sp.pi**4) * (_W[0]**2 / _Lam[0] + _W[1]**2 / _Lam[1]))
def local_variance():
    r"""[thesis eq. 2.43, A.20-A.24] :math:`\langle h^2\rangle = \sum_{mn}\langle a_m a_n\rangle
    W^{(m)}W^{(n)}` with A.19 (mean zero)."""
    cov = _mode_variance()
    return sp.expand(sum(cov[i, j] * _W[i] * _W[j] for i in range(2) for j in range(2)))


# ----------------------------------------------------------------------------------------
# appendix A.3: the free-free beam
# ----------------------------------------------------------------------------------------
_AB = sp.symbols("A B C D")


def _beam_mode(on):
    A_, B_, C_, D_ = _AB
    return (A_ * sp.sin(k * on) + B_ * sp.cos(k * on) + C_ * sp.sinh(k * on)
            + D_ * sp.cosh(k * on))


@cache
def _free_end_system():
    r"""A.26 on :math:`[0, L]`: the conditions :math:`W'' = W''' = 0` at :math:`x = 0` give
    :math:`C = A`, :math:`D = B`; at :math:`x = L` the two remaining rows."""
    A_, B_, C_, D_ = _AB
    W = _beam_mode(x)
    at_zero = sp.solve([W.diff(x, 2).subs(x, 0), W.diff(x, 3).subs(x, 0)], [C_, D_])
    W = W.subs(at_zero)
    rows = [sp.expand(W.diff(x, order).subs(x, L)) for order in (2, 3)]
    return at_zero, W, rows


def _printed_ratio():
    return (sp.sin(k * L) + sp.sinh(k * L)) / (sp.cos(k * L) - sp.cosh(k * L))      # A.27


@formula("A.27", "coefficient ratio A/B of the free-free mode", printed=_printed_ratio)
def free_end_ratio():
    r"""[thesis eq. A.26-A.27] :math:`W'''(L) = 0` solved for :math:`A/B`, after
    :math:`C = A`, :math:`D = B` from the conditions at :math:`x = 0`."""
    at_zero, _, rows = _free_end_system()
    A_, B_, C_, D_ = _AB
    if at_zero != {C_: A_, D_: B_}:
        raise ArithmeticError(f"conditions at x = 0 give {at_zero}")
    return sp.simplify(sp.solve(rows[1], A_)[0] / B_)


@formula("A.28", "solvability condition cos(kL) cosh(kL) = 1",
         printed=lambda: sp.Eq(sp.cos(k * L) * sp.cosh(k * L), 1))
def free_end_condition():
    r"""[thesis eq. A.28] The determinant of the two conditions at :math:`x = L` in
    :math:`(A, B)`, divided by its factor :math:`2k^5`."""
    _, _, rows = _free_end_system()
    A_, B_ = _AB[:2]
    matrix = sp.Matrix([[row.coeff(A_), row.coeff(B_)] for row in rows])
    return sp.simplify(matrix.det() / (2 * k**5))


def free_beam_root(n: int, digits: int = 50):
    r"""The n-th positive root of :math:`\cos k\cosh k = 1` (mpmath, ``digits`` digits),
    from :math:`(n + 1/2)\pi`: the sample points of the free-beam formulas."""
    with mp.workdps(digits + 10):
        root = mp.findroot(lambda q: mp.cos(q) * mp.cosh(q) - 1, (n + mp.mpf(1) / 2) * mp.pi)
        return sp.Float(str(root), digits)


_ROOT_SAMPLES = [{"k": free_beam_root(n), "L": 1, "n": n, "x": xv}
                 for n, xv in ((1, "0.3"), (2, "0.8"), (5, "0.55"))]


n_int = sp.Symbol("n", positive=True, integer=True)


@formula("A.28", "leading-order roots k_n L and Lambda_n(0) for large n",
         printed=lambda: ((n_int + HALF) * sp.pi, (n_int + HALF)**4))
def free_end_asymptotics():
    r"""[thesis text after A.28] :math:`\cos k = \operatorname{sech} k \to 0`: the roots
    approach the zeros of :math:`\cos(kL)`, the :math:`n`-th positive one (:math:`n \ge 1`
    after the rigid mode :math:`k_0 = 0`) being the n-th after :math:`\pi/2`; with
    :math:`\Lambda_n = (k_n L/\pi)^4` (A.7 at :math:`\tilde\Sigma = 0`)."""
    zeros = sp.solveset(sp.cos(k), k, sp.Interval(0, 20 * sp.pi))
    ordered = sorted(zeros)
    # the n-th zero after the first, as a closed form in n (checked on the solved list)
    kn = ordered[0] + n_int * sp.pi
    if any(kn.subs(n_int, j) != ordered[j] for j in range(1, len(ordered))):
        raise ArithmeticError("zeros of cos k are not equally spaced")
    return kn, (kn / sp.pi)**4


@formula("A.28", "eigenvalue lambda_n = kappa k_n^4 (text after A.28)",
         printed=lambda: lam_n / sp.Symbol("A"),
         samples=[{"lambda_n": 3, "kappa": 2, "A": 5}, {"lambda_n": "1/7", "kappa": 9, "A": 1}],
         note="A (the sine coefficient of A.26) printed for kappa (the bending rigidity of "
              "A.6): k_n^4 = lambda_n/kappa")
def free_beam_k4():
    r"""[thesis eq. A.6 at zero strain, A.25] :math:`\kappa W'''' = \lambda W` with
    :math:`W'''' = k^4 W`."""
    W = sp.exp(k * x)                           # any solution of W'''' = k^4 W
    return sp.solve(sp.Eq(kappa * W.diff(x, 4), lam_n * W), k**4)[0]


@formula("A.25", "Lambda_n(0) = (k_n L/pi)^4 (text after A.28)",
         printed=lambda: k**4 * L**4 / sp.pi**4, samples=_ROOT_SAMPLES,
         implementation=lambda p: extension.biharmonic_eigenvalue(int(p["n"])))
def biharmonic_eigenvalue():
    r"""[thesis eq. A.7, A.25] :math:`W_{xxxx} = k^4 W` rescaled to :math:`\xi = \pi x/L`;
    sampled at the roots of A.28 (:func:`free_beam_root`)."""
    lam_of_k = sp.solve(sp.Eq(k**4, free_beam_k4()), lam_n)[0]        # lambda_n = kappa k^4
    return rescaled_eigenvalue().subs(lam_n, lam_of_k)


def _normalized(W):
    """Normalized by (1/L) int_0^L W^2 = 1 (A.16, L = 1; sympy integral, closed form in k),
    with W(L) > 0."""
    norm = sp.sqrt(sp.integrate(sp.expand(W**2), (x, 0, 1)))
    return sp.sign(W.subs(x, 1)) * W / norm


@formula("A.26", "free-free mode W^(n)(x) on [0, 1], normalized by A.16",
         printed=lambda: _normalized(_beam_mode(x).subs(
             {_AB[0]: _printed_ratio(), _AB[1]: 1, _AB[2]: _printed_ratio(), _AB[3]: 1})
             .subs(L, 1)),
         samples=_ROOT_SAMPLES, simplify=False,
         implementation=lambda p: extension.biharmonic_mode(int(p["n"]), p["x"] - 0.5))
def free_beam_mode():
    r"""[thesis eq. A.26-A.28] The mode with :math:`A/B` from the *other* condition,
    :math:`W''(L) = 0`; at the roots of A.28 it coincides with A.27 (the samples)."""
    _, W, rows = _free_end_system()
    A_, B_ = _AB[:2]
    ratio = sp.solve(rows[0], A_)[0] / B_
    return _normalized(W.subs({A_: ratio, B_: 1}).subs(L, 1))


# ----------------------------------------------------------------------------------------
# 2.6.2: the buckling transition
# ----------------------------------------------------------------------------------------
@cache
def _centerline_drift():
    r"""2.6 local, non-Brownian: :math:`-\Lambda[-(T\boldsymbol x_s)_s + \boldsymbol x_{ssss}]`
    with :math:`\Lambda = \lambda_1\boldsymbol I + \lambda_2\boldsymbol x_s\boldsymbol x_s`,
    reduced by :math:`\boldsymbol x_s\cdot\boldsymbol x_s = 1`,
    :math:`\boldsymbol x_s\cdot\boldsymbol x_{ss} = 0` only."""
    Ts = T(s)
    force = {("x", 1): -Ts.diff(s), ("x", 2): -Ts, ("x", 4): sp.Integer(1)}
    rules = {xx(1, 1): 1, xx(1, 2): 0}
    vec = _add((-lambda1, force), (-lambda2 * _dot(X1, force).subs(rules), X1))
    return tuple(sp.expand(vec.get(("x", i), 0)) for i in (1, 2, 4))


@formula("2.44", "centerline equation: coefficients of x_s, x_ss, x_ssss",
         printed=lambda: ((lambda1 + lambda2) * T(s).diff(s) - lambda2 * xx(1, 4),
                          lambda1 * T(s), -lambda1))
def centerline_equation():
    r"""[thesis eq. 2.44] The deterministic part of 2.6 without the flow term."""
    return _centerline_drift()


@cache
def _compressional_tension():
    r"""x-component of 2.44 for the straight filament :math:`\boldsymbol x = (s, 0)` in
    :math:`\boldsymbol u_0 = (-s, 0)`: :math:`0 = -\bar\mu s + (\lambda_1 + \lambda_2)T_s`,
    :math:`T(-1/2) = 0`; :math:`T(1/2) = 0` is checked."""
    Ts = T(s)
    along = _centerline_drift()[0].subs(xx(1, 4), 0)          # x_ssss = 0
    solution = sp.dsolve(sp.Eq(-mu_bar * s + along, 0), Ts, ics={Ts.subs(s, -HALF): 0}).rhs
    if sp.simplify(solution.subs(s, HALF)) != 0:
        raise ArithmeticError("T(1/2) != 0")
    return sp.factor(solution)


@formula("2.44", "tension on the compressional axis (text before 2.45)",
         printed=lambda: mu_bar * (s**2 - sp.Rational(1, 4)) / (2 * (lambda1 + lambda2)))
def compressional_tension():
    r"""[thesis text before 2.45] From 2.44 (:func:`_compressional_tension`)."""
    return _compressional_tension()


hf = sp.Function("h")(s)


def _operator_L(u):
    r""":math:`\mathcal L[u]`, the bracket of 2.45."""
    return (u + HALF * lambda1 / (lambda1 + lambda2) * (s**2 - sp.Rational(1, 4))
            * u.diff(s, 2) + s * u.diff(s))


@formula("2.45", "Monge equation for h: drift and noise amplitude",
         printed=lambda: (mu_bar * _operator_L(hf) - lambda1 * hf.diff(s, 4)
                          - lambda2 * hf.diff(s)**2 * hf.diff(s, 4),
                          sp.sqrt(2 * lambda1 * L / l_p)))
def monge_equation():
    r"""[thesis eq. 2.45] The y-component of 2.44 for :math:`\boldsymbol x = (s, h)`,
    :math:`\boldsymbol x_s = (1, h_s)`, :math:`\boldsymbol u_0 = (-s, h)` and the compressional
    tension; the noise :math:`\Lambda\cdot\boldsymbol f^{Br}` has covariance
    :math:`\Lambda(2L/\ell_p)\Lambda^{-1}\Lambda` (inverse from 2.21), whose yy element at
    leading order in :math:`h_s` gives the amplitude."""
    tangent, second, fourth = _centerline_drift()
    Ts = _compressional_tension()
    to_monge = [(T(s).diff(s), Ts.diff(s)), (T(s), Ts), (xx(1, 4), hf.diff(s) * hf.diff(s, 4))]
    drift = (mu_bar * hf + tangent.subs(to_monge) * hf.diff(s)
             + second.subs(to_monge) * hf.diff(s, 2) + fourth * hf.diff(s, 4))
    # noise: unit tangent (1, h_s)/sqrt(1 + h_s^2); covariance (2L/l_p) Lam Lam^-1 Lam^T
    hs = sp.Symbol("h_s", real=True)
    unit = sp.Matrix([1, hs]) / sp.sqrt(1 + hs**2)
    mobility = lambda1 * sp.eye(2) + lambda2 * unit * unit.T
    covariance = 2 * L / l_p * mobility * mobility.inv() * mobility.T
    leading = sp.limit(sp.simplify(covariance[1, 1]), hs, 0)
    return sp.expand(sp.simplify(drift)), sp.sqrt(leading)

phi = sp.Function("phi")(s)
PHI = sp.symbols("phi phi_s phi_ss phi_sss phi_ssss", real=True)     # phi and derivatives
XI_NOISE = sp.Symbol("xi_noise", real=True)                          # xi(s, t)


def _phi_jet(expr):
    """phi(s) and its derivatives as the symbols PHI (highest first)."""
    for order in range(4, 0, -1):
        expr = expr.subs(phi.diff(s, order), PHI[order])
    return expr.subs(phi, PHI[0])


@formula("2.47", "amplitude equation before projection (right-hand side of phi da/dt)",
         printed=lambda: (m * lambda1 / mu_cr * a * PHI[4] - lambda2 * a**3 * PHI[1]**2 * PHI[4]
                          + sp.sqrt(2 * lambda1 * L / l_p) * XI_NOISE))
def amplitude_equation():
    r"""[thesis eq. 2.47] 2.45 with :math:`h = a(t)\phi(s)`, :math:`\bar\mu = \bar\mu_{cr} + m`,
    and the marginal condition 2.46, :math:`\bar\mu_{cr}\mathcal L[\phi] =
    \lambda_1\phi_{ssss}`, solved for :math:`\phi_{ss}` and substituted."""
    drift, amplitude = monge_equation()
    rhs = _phi_jet(drift.subs(hf, a * phi).doit().subs(mu_bar, mu_cr + m))
    marginal = sp.solve(sp.Eq(mu_cr * _phi_jet(_operator_L(phi)), lambda1 * PHI[4]), PHI[2])[0]
    return sp.expand(sp.simplify(rhs.subs(PHI[2], marginal))) + amplitude * XI_NOISE


@formula("2.48", "gamma, omega, sigma from the projection on phi",
         printed=lambda: (lambda1 * A1 / mu_cr, lambda2 * A2 / 2, 2 * lambda1 * L / l_p))
def landau_coefficients():
    r"""[thesis eq. 2.48] :math:`\int\phi\,\cdot` 2.47 with :math:`\int\phi^2 = 1`,
    :math:`A_1 = \int\phi\phi_{ssss}`, :math:`A_2 = \int\phi\phi_s^2\phi_{ssss}`,
    :math:`\zeta = \int\xi\phi` (so :math:`\langle\zeta\zeta'\rangle = \int\phi^2\,\delta`);
    matched to :math:`m\gamma a - 2\omega a^3 + \sqrt\sigma\zeta`."""
    rhs = sp.expand(PHI[0] * amplitude_equation())
    integrals = {PHI[0] * PHI[4]: A1, PHI[0] * PHI[1]**2 * PHI[4]: A2}

    def project(term):
        """int_{-1/2}^{1/2} of a monomial in phi: one of the named integrals A1, A2."""
        if term == 0:
            return term
        const, rest = term.as_independent(*PHI)
        return const * integrals[rest]

    linear = project(rhs.coeff(a, 1).coeff(m, 1))
    cubic = project(rhs.coeff(a, 3))
    noise = rhs.coeff(XI_NOISE) / PHI[0]             # multiplies zeta = int xi phi ds
    return sp.simplify(linear), sp.simplify(-cubic / 2), sp.simplify(noise**2)


@formula("2.48", "symmetry of L behind the orthogonal modes (text before 2.48)",
         printed=lambda: sp.Integer(0),
         samples=[{"lambda1": "1 + log(10000)", "lambda2": "log(10000) - 3"},
                  {"lambda1": 5, "lambda2": 1}],
         note="L is not symmetric (advection term): int(vL[u] - uL[v]) = "
              "-lambda2/(224(lambda1+lambda2)) for u = s^2, v = s^4; the modes of 2.46 are "
              "not orthogonal, and gamma = lambda1 A1/mu_cr = 2.208 (eps = 0.01) is a one-mode "
              "Galerkin value, not the threshold growth rate d(sigma_1)/d(mu_bar) = 3.452")
def operator_symmetry():
    r"""[thesis text before 2.48] :math:`\int_{-1/2}^{1/2}(v\mathcal L[u] - u\mathcal L[v])ds`
    for two even polynomials; zero for a symmetric (self-adjoint) :math:`\mathcal L`."""
    u, v = s**2, s**4
    return sp.factor(sp.integrate(v * _operator_L(u) - u * _operator_L(v), (s, -HALF, HALF)))


# -- the first threshold of 2.46 (Ritz-Galerkin with polynomials, mpmath) --------------------
@cache
def buckling_threshold_galerkin(epsilon_value: str = EPS, degree: int = 32, digits: int = 40):
    r"""Lowest positive :math:`\bar\mu` of 2.46 from its weak form (multiply by :math:`v`,
    integrate by parts; the free-end conditions are natural):
    :math:`\lambda_1\int\phi''v'' = \bar\mu\int[T\phi'v' + (1 - r)s\phi'v + \phi v]`,
    :math:`T = \frac r2(\frac14 - s^2)`, :math:`r = \lambda_1/(\lambda_1 + \lambda_2)`,
    on even monomials :math:`s^j`, :math:`j \le` ``degree`` (the first mode is even); exact
    moments :math:`\int s^n ds`, eigenvalues by mpmath at ``digits + 20`` digits (converged
    to 30 digits at degree 28)."""
    with mp.workdps(digits + 20):
        exact = sp.Rational(epsilon_value)
        eps = mp.mpf(exact.p) / exact.q
        c_ = -2 * mp.log(eps)
        l1, l2 = c_ + 1, c_ - 3
        r = l1 / (l1 + l2)

        def moment(n):                               # int_{-1/2}^{1/2} s^n ds
            return mp.mpf(0) if n % 2 else 2 * (mp.mpf(1) / 2) ** (n + 1) / (n + 1)

        powers = list(range(0, degree + 1, 2))
        size = len(powers)
        stiffness, mass = mp.matrix(size, size), mp.matrix(size, size)
        for row, i in enumerate(powers):            # test function v = s^i
            for col, j in enumerate(powers):        # trial function phi = s^j
                if i >= 2 and j >= 2:
                    stiffness[row, col] = l1 * i * (i - 1) * j * (j - 1) * moment(i + j - 4)
                tension = (r / 2 * i * j * (moment(i + j - 2) / 4 - moment(i + j))
                           if i and j else 0)
                mass[row, col] = tension + (1 - r) * j * moment(i + j) + moment(i + j)
        values = mp.eig(mp.inverse(mass) * stiffness, left=False, right=False)
        positive = sorted(v.real for v in values if v.real > 1)
        return sp.Float(str(positive[0]), digits)


@formula("2.46", "first buckling threshold mu_cr at epsilon = 0.01 (sect. 2.6.2)",
         printed=lambda: "1478", samples=[{"epsilon": EPS}],
         implementation=lambda p: buckling_thresholds(p["epsilon"], 1)[0])
def first_buckling_threshold():
    r"""[thesis sect. 2.6.2, "mu_cr ~ 1478"; eq. 2.46] :func:`buckling_threshold_galerkin`."""
    return buckling_threshold_galerkin()


@formula("2.48", "sigma at l_p/L = 10 (fig. 2.16)", printed=lambda: "2.04",
         samples=[{"epsilon": EPS, "lp_over_L": 10}],
         implementation=lambda p: stretch_coil.landau_constants(p["epsilon"],
                                                                p["lp_over_L"]).sigma)
def sigma_at_fig_2_16():
    r"""[thesis fig. 2.16 caption] :math:`\sigma = 2\lambda_1 L/\ell_p` (2.48) at
    :math:`\epsilon = 0.01`, :math:`\ell_p/L = 10`."""
    return landau_coefficients()[2].subs({lambda1: C_EPS + 1, L: 1, l_p: 10}).subs(
        epsilon, sp.Rational(1, 100))


# -- 2.48-2.52: the stochastic pitchfork ------------------------------------------------------
@formula("2.48", "deterministic pitchfork amplitude (text after 2.48)",
         printed=lambda: sp.sqrt(gamma * m / (2 * omega)),
         samples=[{"m": "0.7", "gamma": "2.2", "omega": 3}, {"m": 40, "gamma": 1, "omega": "0.5"}],
         implementation=lambda p: stretch_coil.pitchfork_amplitude(p["m"], p["gamma"],
                                                                   p["omega"]))
def pitchfork():
    r"""[thesis text after 2.48] The nonzero fixed point of :math:`m\gamma a - 2\omega a^3`
    (:math:`\sigma = 0`, :math:`m > 0`) that is stable (negative slope), :math:`a > 0`."""
    mp_ = sp.Symbol("m", positive=True)
    amp = sp.Symbol("a", positive=True)
    drift = mp_ * gamma * amp - 2 * omega * amp**3
    (root,) = sp.solve(drift / amp, amp)
    if not sp.simplify(drift.diff(amp).subs(amp, root)).is_negative:
        raise ArithmeticError("the branch is not stable")
    return root.subs(mp_, m)


@cache
def _stationary_density():
    r"""Zero-flux stationary solution of 2.49,
    :math:`(m\gamma a - 2\omega a^3)\psi - \frac\sigma2\psi_a = 0`, with
    :math:`\psi(0) = 1` (unnormalized)."""
    psi = sp.Function("psi")
    flux = (m * gamma * a - 2 * omega * a**3) * psi(a) - sigma / 2 * psi(a).diff(a)
    unnormalized = sp.dsolve(flux, psi(a), ics={psi(0): 1}).rhs
    return unnormalized


def _normalization_value(sample):
    r"""The thesis's definition of :math:`N`, :math:`\int_0^\infty\exp[(m\gamma a^2 -
    \omega a^4)/\sigma]da`, by mpmath quadrature at 45 digits (a sample value of the symbol
    ``N`` in the printed 2.50)."""
    with mp.workdps(45):
        m_, g_, w_, s_ = (mp.mpf(str(sp.N(sp.nsimplify(sample[key]), 50)))
                          for key in ("m", "gamma", "omega", "sigma"))
        value = mp.quad(lambda q: mp.exp((m_ * g_ * q**2 - w_ * q**4) / s_), [0, 1, 3, mp.inf])
        return sp.Float(str(value), 45)


#: Parameter points at which the stationary density (2.50) is checked.
DENSITY_POINTS = [{"a": "0.8", "m": "1/2", "gamma": "2.2", "omega": "1.3", "sigma": "2.04"},
                   {"a": "0.3", "m": "-0.7", "gamma": "3.5", "omega": 5, "sigma": "1/4"}]
_DENSITY_SAMPLES = [{**p, "N": _normalization_value(p)} for p in DENSITY_POINTS]


@cache
def _moments(sign):
    r""":math:`(N, M) = (\int_0^\infty\psi_S, \int_0^\infty a\psi_S)` (unnormalized
    :math:`\psi_S` of :func:`_stationary_density`) by sympy ``integrate``, with
    :math:`p = m\gamma/\sigma` of sign ``sign`` and :math:`q = \omega/\sigma`."""
    amp, p_, q_ = sp.symbols("a p q", positive=True)
    weight = sp.exp(sign * p_ * amp**2 - q_ * amp**4)
    back = {p_: sign * m * gamma / sigma, q_: omega / sigma}
    if sp.simplify(sp.log(_stationary_density().subs(a, amp)) - sp.log(weight).subs(back)) != 0:
        raise ArithmeticError("weight differs from the stationary density")
    norm = sp.integrate(weight, (amp, 0, sp.oo)).subs(back)
    first = sp.integrate(amp * weight, (amp, 0, sp.oo)).subs(back)
    return norm, first


@formula("2.50", "stationary density of the amplitude",
         printed=lambda: sp.exp((m * gamma * a**2 - omega * a**4) / sigma) / sp.Symbol("N"),
         samples=_DENSITY_SAMPLES, simplify=False,
         implementation=lambda p: stretch_coil.amplitude_density(
             p["a"], p["m"], p["gamma"], p["omega"], p["sigma"]))
def stationary_density():
    r"""[thesis eq. 2.49-2.50] ``dsolve`` of the zero-flux condition, normalized by the closed
    form of :math:`N` (:func:`_moments`; the samples give the printed ``N`` the value of its
    defining integral)."""
    weight = _stationary_density()
    return sp.Piecewise((weight / _moments(1)[0], m > 0), (weight / _moments(-1)[0], True))


def _mean_amplitude(sign):
    r""":math:`\langle a\rangle = M/N` (:func:`_moments`)."""
    norm, first = _moments(sign)
    return first / norm


def _printed_mean(branch):
    x_ = gamma**2 * m**2 / (8 * omega * sigma)
    G = (sp.sqrt(2) / sp.pi * sp.besselk(sp.Rational(1, 4), x_) if branch < 0
         else sp.besseli(-sp.Rational(1, 4), x_) + sp.besseli(sp.Rational(1, 4), x_))
    return (1 / G * sp.sqrt(2 * sigma / (gamma * sp.Abs(m) * sp.pi)) * sp.exp(x_)
            * (1 + sp.erf(gamma * m / (2 * sp.sqrt(omega * sigma)))))


def _mean_implementation(p):
    return stretch_coil.mean_amplitude(p["m"], p["gamma"], p["omega"], p["sigma"])


@formula("2.51-2.52", "mean amplitude <a>, m > 0 (I_{-1/4} + I_{1/4})",
         printed=lambda: _printed_mean(1),
         samples=[{"m": "1/2", "gamma": "2.2", "omega": "1.3", "sigma": "2.04"},
                  {"m": 30, "gamma": "3.5", "omega": 5, "sigma": "1/4"}],
         implementation=_mean_implementation, simplify=False)
def mean_amplitude_positive():
    r"""[thesis eq. 2.51-2.52, m > 0] :func:`_mean_amplitude`."""
    return _mean_amplitude(1)


@formula("2.51-2.52", "mean amplitude <a>, m < 0 (sqrt(2)/pi K_{1/4})",
         printed=lambda: _printed_mean(-1),
         samples=[{"m": "-1/2", "gamma": "2.2", "omega": "1.3", "sigma": "2.04"},
                  {"m": -3, "gamma": "3.5", "omega": 5, "sigma": "1/4"}],
         implementation=_mean_implementation, simplify=False)
def mean_amplitude_negative():
    r"""[thesis eq. 2.51-2.52, m < 0] :func:`_mean_amplitude` with :math:`p < 0` (sympy
    gives :math:`I_{-1/4} - I_{1/4} = \frac{\sqrt2}{\pi}K_{1/4}`)."""
    return _mean_amplitude(-1)


def mean_amplitude_threshold_value():
    r""":math:`\langle a\rangle` at :math:`m = 0` from the defining integrals (exact)."""
    amp = sp.Symbol("a", positive=True)
    weight = _stationary_density().subs({m: 0, a: amp})
    return sp.simplify(sp.integrate(amp * weight, (amp, 0, sp.oo))
                       / sp.integrate(weight, (amp, 0, sp.oo)))


@formula("2.51", "<a> at m = 0 varies as sigma^(1/4): exponent (text after 2.52)",
         printed=lambda: sp.Rational(1, 4))
def threshold_exponent():
    r"""[thesis text after 2.52] :func:`mean_amplitude_threshold_value`."""
    return _exponents(mean_amplitude_threshold_value(), (sigma,))[0]


@formula("2.51", "deterministic limit sigma -> 0 of <a>, m > 0 (text after 2.52)",
         printed=lambda: sp.sqrt(gamma * m / (2 * omega)),
         samples=[{"m": "0.7", "gamma": "2.2", "omega": 3}],
         implementation=lambda p: stretch_coil.mean_amplitude(p["m"], p["gamma"], p["omega"],
                                                              1e-12))
def deterministic_limit():
    r"""[thesis text after 2.52] Laplace's method on :math:`\psi_S \propto e^{f(a)/\sigma}`:
    with :math:`a = a^* + \sqrt\sigma u` the exponent is :math:`f(a^*)/\sigma +
    f''(a^*)u^2/2 + O(\sqrt\sigma)` when :math:`f'(a^*) = 0`, so the density concentrates
    at the maximizer :math:`a^*` of :math:`f`, and :math:`\langle a\rangle \to a^*`."""
    mp_, amp, u = sp.Symbol("m", positive=True), sp.Symbol("a", positive=True), sp.Symbol("u")
    root_sigma = sp.Symbol("r", positive=True)
    f = sp.log(_stationary_density()).expand(force=True).subs({m: mp_, a: amp}) * sigma
    f = sp.simplify(f)
    (peak,) = sp.solve(f.diff(amp), amp)
    local = sp.expand(f.subs(amp, peak + root_sigma * u).subs(sigma, root_sigma**2)
                      / root_sigma**2)
    expansion = sp.series(local, root_sigma, 0, 1).removeO()
    if sp.expand(expansion.coeff(u, 1)) != 0 or not sp.simplify(expansion.coeff(u, 2)).is_negative:
        raise ArithmeticError("not a Gaussian peak at the maximizer")
    return peak.subs(mp_, m)
