r"""Chapter 4, sections 4.2-4.3: sedimentation of a weakly flexible filament, derived with
sympy [thesis ch. 4].

Scene: the spheroidal filament :math:`r(s) = 2\sqrt{s(1-s)}` (so :math:`c = \ln(1/\epsilon^2)`
is constant), weight density :math:`F_g(s)\hat{\boldsymbol y}`, stiffness ``"uniform-material"``
(:math:`B = r^4`) or ``"constant"`` (:math:`B = 1`); arc length :math:`s \in [0, 1]`, body frame
:math:`\hat{\boldsymbol t} = \sin\theta\,\hat{\boldsymbol x} - \cos\theta\,\hat{\boldsymbol y}`,
:math:`\hat{\boldsymbol n} = \cos\theta\,\hat{\boldsymbol x} + \sin\theta\,\hat{\boldsymbol y}`
[thesis eq. 4.13-4.14].

The integral operators :math:`S` and :math:`P` of [thesis eq. 4.10-4.11] are applied exactly to
polynomials (:func:`S_op`, :func:`P_op`): the integrands are a sign times a polynomial in
:math:`s'`, so splitting the integral at :math:`s' = s` integrates them in closed form. This
is independent of :mod:`theory.exact_polynomials`, which the implementations use. The
polynomial helpers here are shared with :mod:`theory.derivations.ch4_buckling` (section 4.4).

Derived here (section 4.2-4.3, weakly flexible filament):

- the fluid force (4.3) from the energy (4.1) (Euler-Lagrange equation); the weight density
  and stiffness of the spheroid [text after 4.9], and the stiffness quoted in the
  conclusion [section 4.5];
- the tangential and normal projections (4.20)-(4.21) of the slender-body equation (4.8)
  for the straight filament, from the operators (1.11)-(1.12);
- their Legendre/polynomial solution: (4.22) velocity, (4.23), (4.24), and
  :math:`\theta_t^{(0)} = 0`; (4.25) tension; (4.27) :math:`B h_{ss}`; (4.29), (4.37) shapes;
- the projection of (4.30) on :math:`s - 1/2` giving (4.31)-(4.32) for any shape :math:`h`;
  :math:`I_1, I_2, I_3` (4.33)-(4.35) and :math:`A` for both stiffness profiles, and the bounds
  on :math:`\epsilon` where :math:`A > 0` (printed decimals 0.17, 0.19);
- (4.38) rotation rate, (4.39) orientation, (4.40)-(4.41) velocities and the terminal
  speed (-10.21), (4.42)-(4.43) trajectory, (4.44) implicit path, (4.45) drift and its
  maximum, the cloud mean and variance [section 4.3.2].

Not derived (recorded with the reason): the tension equation (4.9) and the
:math:`O(\beta^{-1})` balance (4.30), the starting point of (4.31)-(4.32).

Erratum found: the conclusion writes :math:`16 s^2 (1 - s^2)` for :math:`16 s^2 (1-s)^2`.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable, Sequence

import sympy as sp

from theory import sedimentation as sed

from .registry import formula, not_derived

__all__ = ["A_PRINTED", "HALF", "N_HAT", "T_HAT", "Y_HAT", "H_GENERIC", "P_op", "S_op",
           "apply_linear", "divided_difference", "epsilon_of", "exact_quotient",
           "generic_polynomial", "integral01", "poly_integral", "shape_integrals_of",
           "solve_identity", "solve_tangential", "stiffness_of"]

# ----------------------------------------------------------------------------------------
# symbols (shared by the derived and the printed forms: matched by name)
# ----------------------------------------------------------------------------------------
s = sp.Symbol("s", real=True)
s_prime = sp.Symbol("s_prime", real=True)           # integration variable s'
theta, theta0, theta_t, theta1 = sp.symbols("theta theta0 theta_t theta1", real=True)
c, A, beta, t = sp.symbols("c A beta t", positive=True)
X = sp.Symbol("X", real=True)
HALF = sp.Rational(1, 2)

T_HAT = sp.Matrix([sp.sin(theta), -sp.cos(theta)])   # [thesis eq. 4.13]
N_HAT = sp.Matrix([sp.cos(theta), sp.sin(theta)])    # [thesis eq. 4.14]
Y_HAT = sp.Matrix([0, 1])

#: A as printed after (4.36) and (4.37); also used to make samples where A and c agree.
A_PRINTED = {"uniform-material": 3 * (c - sp.Rational(7, 2)) / 80,
             "constant": 11 * (c - sp.Rational(369, 110)) / 420}


def epsilon_of(c_value: float) -> float:
    """The aspect ratio of a sample's c = ln(1/epsilon^2), for the implementations.

    Parameters
    ----------
    c_value : float
        c = ln(1/epsilon^2).

    Returns
    -------
    float
        epsilon = exp(-c/2).
    """
    return math.exp(-c_value / 2)


def _sample(**values):
    """A sample point with exact string values and, when c is given, the A of the
    uniform-material profile at that c (the profile of the thesis's formulas 4.38-4.45)."""
    out = {name: str(v) for name, v in values.items()}
    if "c" in values:
        out["A"] = str(A_PRINTED["uniform-material"].subs(c, sp.nsimplify(values["c"])))
    return out


# ----------------------------------------------------------------------------------------
# exact S and P on polynomials [thesis eq. 4.10-4.11]
# ----------------------------------------------------------------------------------------
def poly_integral(expr: sp.Expr, var: sp.Symbol, lower: sp.Expr | int,
                  upper: sp.Expr | int) -> sp.Expr:
    """Definite integral of a polynomial in ``var`` (other symbols are coefficients).

    Parameters
    ----------
    expr : sympy.Expr
        A polynomial in ``var``.
    var : sympy.Symbol
        The integration variable.
    lower, upper : sympy.Expr or int
        The limits (may contain other symbols).

    Returns
    -------
    sympy.Expr
        The integral from ``lower`` to ``upper``.
    """
    anti = sp.Poly(sp.expand(expr), var).integrate().as_expr()
    return anti.subs(var, upper) - anti.subs(var, lower)


def exact_quotient(numerator: sp.Expr, divisor: sp.Expr) -> sp.Expr:
    """numerator / divisor as a polynomial in s'; the division must leave no remainder.

    Parameters
    ----------
    numerator, divisor : sympy.Expr
        Polynomials in ``s_prime``; ``ArithmeticError`` if the division is not exact.

    Returns
    -------
    sympy.Expr
        The quotient, a polynomial in ``s_prime``.
    """
    q, r = sp.div(sp.expand(numerator), divisor, s_prime)
    if sp.expand(r) != 0:
        raise ArithmeticError("the division is not exact")
    return q


def divided_difference(g: sp.Expr) -> sp.Expr:
    r""":math:`\Delta g(s, s') = (g(s') - g(s))/(s' - s)`, a polynomial in :math:`s, s'`.

    Parameters
    ----------
    g : sympy.Expr
        A polynomial in ``s``.

    Returns
    -------
    sympy.Expr
        :math:`\Delta g`, a polynomial in ``s`` and ``s_prime``.
    """
    return exact_quotient(g.subs(s, s_prime) - g, s_prime - s)


@functools.cache
def _S_monomial(n):
    r""":math:`S[s^n]`: the integrand is :math:`\pm\Delta g(s, s')` for :math:`s' \gtrless s`,
    so :math:`S[g] = \int_s^1 \Delta g\,ds' - \int_0^s \Delta g\,ds'`."""
    d = divided_difference(s**n)
    return sp.expand(poly_integral(d, s_prime, s, 1) - poly_integral(d, s_prime, 0, s))


@functools.cache
def _P_monomial(n):
    r""":math:`P[s^n]`: :math:`Q = (\Delta g - g_s(s'))/(s - s')` is a polynomial (the numerator
    vanishes at :math:`s' = s`) and :math:`1/|s'-s| = \pm 1/(s - s')` for :math:`s' \lessgtr s`,
    so :math:`P[g] = \int_0^s Q\,ds' - \int_s^1 Q\,ds'`."""
    g = s**n
    q = exact_quotient(divided_difference(g) - sp.diff(g, s).subs(s, s_prime), s - s_prime)
    return sp.expand(poly_integral(q, s_prime, 0, s) - poly_integral(q, s_prime, s, 1))


def apply_linear(monomial_image: Callable[[int], sp.Expr], g: sp.Expr) -> sp.Expr:
    """A linear operator on a polynomial g(s) (other symbols are coefficients), term by term.

    Parameters
    ----------
    monomial_image : callable
        The operator's image of :math:`s^n`, as a function of ``n``.
    g : sympy.Expr
        A polynomial in ``s``.

    Returns
    -------
    sympy.Expr
        The operator applied to ``g``, expanded.
    """
    poly = sp.Poly(sp.expand(g), s)
    return sp.expand(sum(coeff * monomial_image(n) for (n,), coeff in poly.terms()))


def S_op(g: sp.Expr) -> sp.Expr:
    r""":math:`S[g](s) = \int_0^1 (g(s') - g(s))/|s' - s|\,ds'` for a polynomial :math:`g(s)`
    [thesis eq. 4.10], exactly.

    Parameters
    ----------
    g : sympy.Expr
        A polynomial in ``s`` (other symbols are coefficients).

    Returns
    -------
    sympy.Expr
        :math:`S[g](s)`, expanded.
    """
    return apply_linear(_S_monomial, g)


def P_op(g: sp.Expr) -> sp.Expr:
    r""":math:`P[g](s) = \int_0^1 (\Delta g(s, s') - g_s(s'))/|s' - s|\,ds'` for a polynomial
    :math:`g(s)`, :math:`\Delta g(s, s') = (g(s) - g(s'))/(s - s')` [thesis eq. 4.10-4.11],
    exactly.

    Parameters
    ----------
    g : sympy.Expr
        A polynomial in ``s`` (other symbols are coefficients).

    Returns
    -------
    sympy.Expr
        :math:`P[g](s)`, expanded.
    """
    return apply_linear(_P_monomial, g)


def generic_polynomial(name: str, degree: int) -> tuple[sp.Expr, tuple[sp.Symbol, ...]]:
    """A polynomial in s of the given degree with symbolic coefficients name0, name1, ...

    Parameters
    ----------
    name : str
        Prefix of the coefficient symbols.
    degree : int
        Degree of the polynomial.

    Returns
    -------
    polynomial : sympy.Expr
        sum_i a_i s^i.
    coefficients : tuple of sympy.Symbol
        The coefficients a_0, ..., a_degree (named name0, name1, ...).
    """
    coeffs = sp.symbols(f"{name}0:{degree + 1}")
    return sum(a * s**i for i, a in enumerate(coeffs)), coeffs


def integral01(expr: sp.Expr) -> sp.Expr:
    r""":math:`\int_0^1 {\rm expr}\,ds` of a polynomial in ``s``.

    Parameters
    ----------
    expr : sympy.Expr
        A polynomial in ``s`` (other symbols are coefficients).

    Returns
    -------
    sympy.Expr
        The integral over :math:`0 \le s \le 1`.
    """
    return poly_integral(expr, s, 0, 1)


def solve_identity(residual: sp.Expr, constraints: Sequence[sp.Expr],
                   unknowns: Sequence[sp.Symbol]) -> dict[sp.Symbol, sp.Expr]:
    """Solve 'residual(s) = 0 for every s' (its coefficients in s) plus the constraints.

    Parameters
    ----------
    residual : sympy.Expr
        A polynomial in ``s`` that must vanish identically.
    constraints : sequence of sympy.Expr
        Further expressions that must vanish.
    unknowns : sequence of sympy.Symbol
        The symbols solved for; ``ArithmeticError`` unless the solution is unique.

    Returns
    -------
    dict
        The solution, ``{unknown: value}``.
    """
    equations = sp.Poly(sp.expand(residual), s).all_coeffs() + list(constraints)
    solutions = sp.solve(equations, unknowns, dict=True)
    if len(solutions) != 1:
        raise ArithmeticError(f"expected one solution, found {len(solutions)}")
    return solutions[0]


# ----------------------------------------------------------------------------------------
# energetics and the equations taken as starting points [thesis 4.2]
# ----------------------------------------------------------------------------------------
@formula("4.3", "fluid force per length f (one Cartesian component)",
         printed=lambda: (-sp.Function("F_g")(s) - sp.diff(sp.Function("T")(s)
                          * sp.Function("x")(s).diff(s), s)
                          + sp.diff(sp.Function("B")(s) * sp.Function("x")(s).diff(s, 2), s, 2)))
def fluid_force():
    r"""Start: the energy (4.1); its Euler-Lagrange equation (the vanishing of the bulk term of
    the first variation (4.2)), solved for :math:`f`. Each Cartesian component of
    :math:`\boldsymbol x` enters (4.1) alike [thesis eq. 4.1-4.3]."""
    x, B, T, f, Fg = (sp.Function(n)(s) for n in ("x", "B", "T", "f", "F_g"))
    density = (B * x.diff(s, 2) ** 2 / 2 + T * (x.diff(s) ** 2 - 1) / 2 - f * x - Fg * x)
    (equation,) = sp.euler_equations(density, x, s)
    (force,) = sp.solve(equation.lhs - equation.rhs, f)
    return sp.expand(force)


not_derived("4.9", "tension equation",
            "needs the inextensibility constraint applied to (4.8) for a general curved shape "
            "with the full non-local operator K (Tornberg & Shelley [28]); used by the solvers, "
            "checked there", module=__name__)
not_derived("4.30", "O(1/beta) normal balance",
            "the second-order expansion of (4.8) in 1/beta (curved shape, T^(1), perturbed "
            "frame) is not carried out here; (4.30) is the starting point of 4.31-4.32",
            module=__name__)


# ----------------------------------------------------------------------------------------
# the spheroidal filament [thesis text after eq. 4.9]
# ----------------------------------------------------------------------------------------
R_SPHEROID = 2 * sp.sqrt(s * (1 - s))


@formula("4.9", "weight density F_g of the spheroid",
         printed=lambda: -6 * s * (1 - s))
def weight_density():
    r"""Weight per length :math:`\propto r(s)^2` with :math:`\int_0^1 F_g\,ds = -1` (the
    scaling of (4.7)), :math:`r = 2\sqrt{s(1-s)}` [thesis eq. 4.7, text after 4.9]."""
    area = sp.expand(R_SPHEROID**2)
    return sp.expand(-area / integral01(area))


def stiffness_of(stiffness: str) -> sp.Expr:
    """B(s): r^4 for a uniform material, 1 for the thesis's simulations [thesis 4.2.2].

    Parameters
    ----------
    stiffness : str
        ``"uniform-material"`` (:math:`B = r^4`) or ``"constant"`` (:math:`B = 1`).

    Returns
    -------
    sympy.Expr
        The stiffness :math:`B(s)` of the spheroid.
    """
    return sp.expand(R_SPHEROID**4) if stiffness == "uniform-material" else sp.Integer(1)


@formula("4.9", "stiffness B = r^4 of the uniform-material spheroid",
         printed=lambda: 16 * s**2 * (1 - s) ** 2)
def stiffness_uniform_material():
    r""":math:`B = EI \propto r^4` [thesis text after eq. 4.1 and 4.9]."""
    return stiffness_of("uniform-material")


@formula("sec. 4.5", "stiffness B of the spheroid quoted in the conclusion",
         printed=lambda: 16 * s**2 * (1 - s**2), samples=[{"s": "3/10"}, {"s": "4/5"}],
         simplify=False,  # an erratum: simplify cannot succeed
         note="16 s^2 (1 - s^2) for 16 s^2 (1 - s)^2 = r(s)^4 (a transcription slip; "
              "the text after 4.9 and 4.46 has it right)")
def stiffness_in_conclusion():
    r"""The conclusion restates :math:`B(s) = r(s)^4` [thesis section 4.5]."""
    return stiffness_of("uniform-material")


# ----------------------------------------------------------------------------------------
# leading order of the weakly flexible filament [thesis 4.3.1]
# ----------------------------------------------------------------------------------------
def _straight_filament_velocity(T, M, Fg):
    r"""Right side of (4.8), :math:`-\Lambda[f] - K[f]`, for the straight filament
    :math:`\boldsymbol x = \boldsymbol r + (s - 1/2)\hat{\boldsymbol t}` with the force at
    leading order, :math:`f = -F_g\hat{\boldsymbol y} - T_s\hat{\boldsymbol t}
    + M\hat{\boldsymbol n}` (:math:`M = (B u_{ss})_{ss}`: :math:`\beta (B\boldsymbol x_{ss})_{ss}`
    with :math:`\boldsymbol d = \beta^{-1} u \hat{\boldsymbol n}` [eq. 4.7, 4.16]).
    Vectors are written in the orthonormal body frame, so the components are the
    (tangential, normal) projections."""
    if (T_HAT.dot(T_HAT), N_HAT.dot(N_HAT), T_HAT.dot(N_HAT)) != (1, 1, 0):
        if sp.simplify(T_HAT.dot(T_HAT) - 1) != 0 or sp.simplify(T_HAT.dot(N_HAT)) != 0:
            raise ArithmeticError("the body frame is not orthonormal")
    t_b, n_b = sp.Matrix([1, 0]), sp.Matrix([0, 1])
    y_b = sp.Matrix([Y_HAT.dot(T_HAT), Y_HAT.dot(N_HAT)])     # y = -cos(theta) t + sin(theta) n
    f = -Fg * y_b - sp.diff(T, s) * t_b + M * n_b
    tt = t_b * t_b.T
    local = ((c + 1) * sp.eye(2) + (c - 3) * tt) * f                 # (1.11), x_s = t
    # (1.12): r(s, s') = (s - s') t, so r r^T / |r|^2 = t t^T and |r| = |s - s'|:
    # the kernel (I + t t^T)(f(s') - f(s))/|s - s'| integrates to (I + t t^T) S[f].
    r = (s - s_prime) * t_b
    rr = (r * r.T / (r.T * r)[0]).applyfunc(sp.cancel)
    nonlocal_ = (sp.eye(2) + rr) * f.applyfunc(S_op)
    return [sp.expand(v) for v in -local - nonlocal_]


_T_GEN, _ = generic_polynomial("tau", 4)      # a generic tension polynomial
_M_GEN, _ = generic_polynomial("mu", 4)       # a generic (B u_ss)_ss
_FG_GEN, _ = generic_polynomial("f", 2)       # a generic weight density


@formula("4.20-4.21", "tangential and normal projections of (4.8), straight filament",
         printed=lambda: sp.Matrix([
             2 * (c - 1) * (sp.diff(_T_GEN, s) - _FG_GEN * sp.cos(theta))
             + 2 * S_op(sp.diff(_T_GEN, s) - _FG_GEN * sp.cos(theta)),
             -(c + 1) * (_M_GEN - _FG_GEN * sp.sin(theta))
             - S_op(_M_GEN - _FG_GEN * sp.sin(theta))]))
def straight_filament_projections():
    r"""Start: (4.8) with the local operator (1.11) and the non-local operator (1.12) for the
    straight filament at leading order in :math:`\beta^{-1}`, generic polynomial
    :math:`T(s)`, :math:`(B u_{ss})_{ss}` and :math:`F_g(s)`; dotted with
    :math:`\hat{\boldsymbol t}` and :math:`\hat{\boldsymbol n}` these are :math:`U^{(0)}` and
    :math:`V^{(0)} + (s - 1/2)\theta^{(0)}_t` [thesis eq. 4.20-4.21]."""
    return sp.Matrix(_straight_filament_velocity(_T_GEN, _M_GEN, _FG_GEN))


def solve_tangential(total: sp.Expr, degree: int = 4) -> tuple[sp.Expr, sp.Expr]:
    r"""Solve :math:`U = 2(c-1) g + 2 S[g]` (U constant) with :math:`\int_0^1 g = ` total
    for :math:`U` and a polynomial :math:`g` (Legendre modes: :math:`(c - 1 + \lambda_n)
    g_n = 0` for :math:`n \ge 1`).

    Parameters
    ----------
    total : sympy.Expr
        The prescribed :math:`\int_0^1 g\,ds`.
    degree : int
        Degree of the trial polynomial :math:`g`.

    Returns
    -------
    U : sympy.Expr
        The constant :math:`U`.
    g : sympy.Expr
        The polynomial :math:`g(s)`.
    """
    g, coeffs = generic_polynomial("g", degree)
    U = sp.Symbol("U")
    sol = solve_identity(U - 2 * (c - 1) * g - 2 * S_op(g), [integral01(g) - total],
                          [U, *coeffs])
    return sp.simplify(sol[U]), sp.simplify(g.subs(sol))


def _solve_normal(total, degree=4):
    r"""Solve :math:`V + (s - 1/2)\theta_t = -(c+1) w - S[w]` with :math:`\int_0^1 w = ` total
    for :math:`V` and a polynomial :math:`w`, :math:`\theta_t` left free."""
    w, coeffs = generic_polynomial("w", degree)
    V = sp.Symbol("V")
    sol = solve_identity(V + (s - HALF) * theta_t + (c + 1) * w + S_op(w),
                          [integral01(w) - total], [V, *coeffs])
    return sp.simplify(sol[V]), sp.simplify(w.subs(sol))


@sp.cacheit
def _leading_order():
    r"""(U, g, V, w) of (4.20)-(4.21): :math:`g = T_s - F_g\cos\theta`, :math:`w = (Bu_{ss})_{ss}
    - F_g\sin\theta`. The end conditions fix the means: :math:`T(0) = T(1) = 0` (free ends,
    4.5) gives :math:`\int g = -\cos\theta\int F_g`, and :math:`(Bu_{ss})_s = 0` at the ends
    (4.5 at leading order) gives :math:`\int w = -\sin\theta\int F_g`."""
    weight = integral01(weight_density())            # = -1
    U, g = solve_tangential(-sp.cos(theta) * weight)
    V, w = _solve_normal(-sp.sin(theta) * weight)
    return U, g, V, w


@formula("4.22", "leading-order velocity U^(0) (x, y components)",
         printed=lambda: 2 * (c - 1) * sp.cos(theta) * T_HAT - (c + 1) * sp.sin(theta) * N_HAT,
         samples=[_sample(theta="7/10", c=9), _sample(theta="-2", c="23/2")],
         implementation=lambda p: sed.leading_order_velocity(p["theta"], epsilon_of(p["c"])))
def leading_order_velocity():
    r"""Start: (4.20)-(4.21) solved in the polynomial (Legendre) basis, :math:`S[\mathcal L_n]
    = \lambda_n\mathcal L_n`; :math:`\boldsymbol U^{(0)} = U^{(0)}\hat{\boldsymbol t}
    + V^{(0)}\hat{\boldsymbol n}` [thesis eq. 4.20-4.22]."""
    U, _, V, _ = _leading_order()
    return (U * T_HAT + V * N_HAT).applyfunc(sp.simplify)


@formula("4.23", "T_s^(0) - F_g cos(theta)", printed=lambda: sp.cos(theta))
def tangential_force_balance():
    r"""The polynomial :math:`g = T^{(0)}_s - F_g\cos\theta^{(0)}` solving (4.20)
    [thesis eq. 4.23]."""
    return _leading_order()[1]


@formula("4.24", "(B u_ss)_ss - (F_g + 1) sin(theta)",
         printed=lambda: (s - HALF) / (1 - c) * theta_t)
def normal_force_balance():
    r"""The polynomial :math:`w - \sin\theta` with :math:`w` solving (4.21) [thesis eq. 4.24]."""
    return sp.factor(_leading_order()[3] - sp.sin(theta))


@formula("4.24", "theta_t^(0) (text after 4.25)", printed=lambda: sp.Integer(0))
def no_fast_rotation():
    r"""Multiply (4.24) by :math:`s - 1/2` and integrate, with :math:`N = B u_{ss}` a generic
    polynomial obeying :math:`N = N_s = 0` at both ends (4.4, 4.5) [thesis text after 4.25]."""
    q, _ = generic_polynomial("q", 2)
    N = s**2 * (1 - s) ** 2 * q            # the general polynomial with those end conditions
    lhs = sp.diff(N, s, 2) - (weight_density() + 1) * sp.sin(theta)
    balance = integral01((s - HALF) * (lhs - normal_force_balance()))
    return sp.solve(balance, theta_t)[0]


@formula("4.25", "leading-order tension T^(0)",
         printed=lambda: s * (1 - 2 * s) * (1 - s) * sp.cos(theta),
         samples=[{"s": "3/10", "theta": "7/10"}, {"s": "4/5", "theta": "-2"}],
         implementation=lambda p: sed.leading_order_tension(p["s"], p["theta"]))
def leading_order_tension():
    r"""Integrate (4.23) from the free end :math:`T(0) = 0`; :math:`T(1) = 0` follows
    [thesis eq. 4.23, 4.25]."""
    Ts = tangential_force_balance() + weight_density() * sp.cos(theta)
    T = sp.integrate(Ts.subs(s, s_prime), (s_prime, 0, s))
    if sp.simplify(T.subs(s, 1)) != 0:
        raise ArithmeticError("the tension does not vanish at the leading end")
    return sp.factor(T)


@formula("4.27", "B h_ss", printed=lambda: s**2 * (1 - s) ** 2 / 2)
def bending_moment():
    r"""Integrate (4.24) twice with :math:`\theta_t^{(0)} = 0`, :math:`N = B u_{ss}` and
    :math:`N = N_s = 0` at :math:`s = 0` (4.4-4.5); :math:`u = h\sin\theta` (4.26)
    [thesis eq. 4.24, 4.26-4.27]."""
    N_ss = (weight_density() + 1) * sp.sin(theta) + normal_force_balance().subs(
        theta_t, no_fast_rotation())
    N_s = sp.integrate(N_ss.subs(s, s_prime), (s_prime, 0, s))
    N = sp.integrate(N_s.subs(s, s_prime), (s_prime, 0, s))
    if sp.simplify(N.subs(s, 1)) != 0 or sp.simplify(N_s.subs(s, 1)) != 0:
        raise ArithmeticError("the end conditions at s = 1 are not met")
    return sp.factor(N / sp.sin(theta))


@sp.cacheit
def _shape(stiffness):
    r"""h from :math:`B h_{ss}` with :math:`h(1/2) = h_s(1/2) = 0` [thesis eq. 4.27-4.28]."""
    h_ss = sp.cancel(bending_moment() / stiffness_of(stiffness))
    h_s = sp.integrate(h_ss.subs(s, s_prime), (s_prime, HALF, s))
    return sp.expand(sp.integrate(h_s.subs(s, s_prime), (s_prime, HALF, s)))


@formula("4.29", "shape h, uniform-material B = r^4",
         printed=lambda: (s - HALF) ** 2 / 64,
         samples=[{"s": "1/5"}, {"s": "9/10"}],
         implementation=lambda p: sed.shape(p["s"], "uniform-material"))
def shape_uniform_material():
    r""":math:`B = 16 s^2(1-s)^2` in (4.27)-(4.28) [thesis eq. 4.29]."""
    return _shape("uniform-material")


@formula("4.37", "shape h, constant B = 1",
         printed=lambda: ((s - HALF) ** 2 - sp.Rational(4, 3) * (s - HALF) ** 4
                          + sp.Rational(16, 15) * (s - HALF) ** 6) / 64,
         samples=[{"s": "1/5"}, {"s": "9/10"}],
         implementation=lambda p: sed.shape(p["s"], "constant"))
def shape_constant():
    r""":math:`B = 1` in (4.27)-(4.28) [thesis eq. 4.37]."""
    return _shape("constant")


def shape_integrals_of(h: sp.Expr) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    r""":math:`(I_1, I_2, I_3)` of a polynomial shape by their definitions
    [thesis eq. 4.33-4.35].

    Parameters
    ----------
    h : sympy.Expr
        The shape, a polynomial in ``s``.

    Returns
    -------
    tuple of sympy.Expr
        :math:`(I_1, I_2, I_3)`.
    """
    return (integral01((1 - 6 * s + 6 * s**2) * h),
            integral01((s - HALF) * sp.diff(h, s)),
            integral01((s - HALF) * P_op(h)))


H_GENERIC, _ = generic_polynomial("h", 6)        # a generic shape polynomial


def _rotation_A(I1, I2, I3):
    """A in terms of I1, I2, I3 [thesis eq. 4.32]."""
    return 12 * ((c - 1) * I1 + (c - 5) * I2 + I3)


@formula("4.31-4.32", "slow rotation rate theta_tau + theta_t^(1), any shape h",
         printed=lambda: _rotation_A(*shape_integrals_of(H_GENERIC)) / 2 * sp.sin(2 * theta))
def slow_rotation_rate():
    r"""Start: (4.30) with :math:`T^{(0)}` (4.25), :math:`u = h\sin\theta` for a generic
    polynomial :math:`h`, :math:`N_1 = B u_{1,ss}` generic with :math:`N_1 = N_{1,s} = 0` at
    the ends and :math:`\theta^{(1)}` free; multiply by :math:`s - 1/2`, integrate and solve
    for :math:`\theta_\tau^{(0)} + \theta_t^{(1)}` [thesis eq. 4.30-4.35]."""
    rate, V1 = sp.symbols("R V1")
    q, _ = generic_polynomial("q", 2)
    N1 = s**2 * (1 - s) ** 2 * q
    u = H_GENERIC * sp.sin(theta)
    T0 = leading_order_tension()
    Fg = weight_density()
    W = sp.diff(T0 * sp.diff(u, s), s) - sp.diff(N1, s, 2) + theta1 * sp.cos(theta) * Fg
    u_s = sp.diff(u, s)
    rhs = ((c + 1) * W + (c - 3) * u_s * sp.cos(theta) + S_op(W)
           + sp.cos(theta) * S_op(u_s) + sp.cos(theta) * P_op(u))
    lhs = V1 + (s - HALF) * rate
    moment = integral01(sp.expand((s - HALF) * (lhs - rhs)))
    return sp.expand(sp.solve(moment, rate)[0])


_PRINTED_I = {"uniform-material": (sp.Rational(1, 1920), sp.Rational(1, 384), sp.Rational(1, 384)),
              "constant": (sp.Rational(1, 2520), sp.Rational(1, 560), sp.Rational(101, 50400))}


def _register_integrals(stiffness):
    """Register I1, I2, I3 of one stiffness profile [thesis eq. 4.33-4.35, values after
    4.36 (uniform-material) and 4.37 (constant)]."""
    for i, eq in enumerate(("4.33", "4.34", "4.35")):
        @formula(eq, f"I{i + 1}, {stiffness}",
                 printed=lambda st=stiffness, i=i: _PRINTED_I[st][i], samples=[{}],
                 implementation=lambda p, st=stiffness, i=i: float(sed.shape_integrals(st)[i]))
        def shape_integral(st=stiffness, i=i):
            """I_i of the shape h of (4.29) or (4.37) by its definition (4.33)-(4.35)."""
            return shape_integrals_of(_shape(st))[i]


_register_integrals("uniform-material")
_register_integrals("constant")


def _A(stiffness):
    return sp.expand(_rotation_A(*shape_integrals_of(_shape(stiffness))))


@formula("4.36", "rotation coefficient A, uniform-material (text after 4.36)",
         printed=lambda: A_PRINTED["uniform-material"],
         samples=[{"c": "9"}, {"c": "23/2"}],
         implementation=lambda p: sed.rotation_coefficient(epsilon_of(p["c"]), "uniform-material"))
def rotation_coefficient_uniform_material():
    r""":math:`A = 12((c-1)I_1 + (c-5)I_2 + I_3)` with the shape (4.29) [thesis eq. 4.32, 4.36]."""
    return _A("uniform-material")


@formula("4.37", "rotation coefficient A, constant B (text after 4.37)",
         printed=lambda: A_PRINTED["constant"],
         samples=[{"c": "9"}, {"c": "23/2"}],
         implementation=lambda p: sed.rotation_coefficient(epsilon_of(p["c"]), "constant"))
def rotation_coefficient_constant():
    r""":math:`A = 12((c-1)I_1 + (c-5)I_2 + I_3)` with the shape (4.37) [thesis eq. 4.32, 4.37]."""
    return _A("constant")


def _epsilon_bound(stiffness):
    r""":math:`\epsilon_0 = e^{-c_0/2}` with :math:`A(c_0) = 0`; :math:`A > 0` for
    :math:`\epsilon < \epsilon_0` (A increases with c)."""
    A_of_c = _A(stiffness)
    if sp.diff(A_of_c, c) <= 0:
        raise ArithmeticError("A does not increase with c")
    (c0,) = sp.solve(A_of_c, c)
    return sp.exp(-c0 / 2)


@formula("4.36", "epsilon bound for A > 0, uniform-material", printed=lambda: sp.exp(
    -sp.Rational(7, 4)), samples=[{}],
         implementation=lambda p: sed.epsilon_threshold("uniform-material"))
def epsilon_bound_uniform_material():
    r""":math:`A > 0` for :math:`\epsilon < \exp(-7/4)` [thesis text after eq. 4.36]."""
    return _epsilon_bound("uniform-material")


@formula("4.36", "epsilon bound for A > 0, uniform-material, decimal", printed=lambda: "0.17",
         samples=[{}], implementation=lambda p: sed.epsilon_threshold("uniform-material"))
def epsilon_bound_uniform_material_decimal():
    r""":math:`\exp(-7/4) \approx 0.17` [thesis text after eq. 4.36]."""
    return _epsilon_bound("uniform-material")


@formula("4.37", "epsilon bound for A > 0, constant B, decimal", printed=lambda: "0.19",
         samples=[{}], implementation=lambda p: sed.epsilon_threshold("constant"))
def epsilon_bound_constant_decimal():
    r""":math:`A > 0` for :math:`\epsilon \lesssim 0.19` [thesis text after eq. 4.37]."""
    return _epsilon_bound("constant")


# ----------------------------------------------------------------------------------------
# trajectories and clouds [thesis 4.3.2]; A > 0, and the formulas with theta0 in (0, pi/2)
# ----------------------------------------------------------------------------------------
_TRAJECTORY_SAMPLES = [_sample(t="3/2", theta0="2/5", beta=2, c=9),
                       _sample(t="7", theta0="-11/10", beta="1/2", c="23/2")]


def _trajectory_implementation(function, index=None):
    """Call a theory.sedimentation trajectory function at a sample (uniform-material A)."""
    def call(p):
        out = function(p["t"], p["theta0"], p["beta"], epsilon_of(p["c"]), "uniform-material")
        return out if index is None else out[index]
    return call


@formula("4.38", "rotation rate theta_t on the single time t",
         printed=lambda: A / (2 * beta) * sp.sin(2 * theta),
         samples=[_sample(theta="7/10", beta=2, c=9), _sample(theta="-2", beta="1/3", c="23/2")],
         implementation=lambda p: sed.rotation_rate(p["theta"], p["beta"], epsilon_of(p["c"]),
                                                    "uniform-material"))
def rotation_rate():
    r"""Start: (4.36), :math:`\theta_\tau = (A/2)\sin 2\theta` (the secular condition on
    (4.31): :math:`\theta^{(1)} = \theta^{(1)}(\tau)`), with :math:`\tau = t/\beta`; the chain
    rule gives :math:`\theta_t` [thesis eq. 4.36, 4.38]."""
    tau = t / beta
    return sp.diff(tau, t) * A / 2 * sp.sin(2 * theta)


@sp.cacheit
def _tan_theta():
    r""":math:`q = \tan\theta` obeys :math:`q_t = (1 + q^2)\theta_t`, which (4.38) makes linear;
    solved from :math:`q(0) = \tan\theta_0` [thesis eq. 4.38-4.39]."""
    q = sp.Function("q")
    rate = sp.simplify((1 + sp.tan(theta) ** 2) * rotation_rate())   # (A/beta) tan(theta)
    linear = sp.simplify(rate / sp.tan(theta))
    if linear.has(theta):
        raise ArithmeticError("the equation for tan(theta) is not linear")
    sol = sp.dsolve(sp.Eq(q(t).diff(t), linear * q(t)), q(t), ics={q(0): sp.tan(theta0)})
    return sol.rhs


@formula("4.39", "orientation tan(theta(t))",
         printed=lambda: sp.tan(theta0) * sp.exp(A * t / beta),
         samples=_TRAJECTORY_SAMPLES,
         implementation=lambda p: math.tan(_trajectory_implementation(sed.orientation)(p)))
def orientation():
    r"""Integrate (4.38) from :math:`\theta(0) = \theta_0` [thesis eq. 4.39]."""
    return _tan_theta()


def _velocity_along_path():
    r"""(4.22) with :math:`\theta = \arctan(\tan\theta_0 e^{At/\beta})`
    (:math:`|\theta| < \pi/2`)."""
    return leading_order_velocity().subs(theta, sp.atan(_tan_theta())).applyfunc(sp.simplify)


@formula("4.40", "horizontal velocity U_x(t)",
         printed=lambda: (c - 3) * sp.tan(theta0) * sp.exp(A * t / beta)
         / (1 + sp.tan(theta0) ** 2 * sp.exp(2 * A * t / beta)),
         samples=_TRAJECTORY_SAMPLES,
         implementation=_trajectory_implementation(sed.velocities, 0))
def horizontal_velocity():
    r"""Insert (4.39) in (4.22) [thesis eq. 4.40]."""
    return _velocity_along_path()[0]


@formula("4.41", "vertical velocity V_y(t)",
         printed=lambda: -(c + 1) - (c - 3) / (1 + sp.tan(theta0) ** 2
                                              * sp.exp(2 * A * t / beta)),
         samples=_TRAJECTORY_SAMPLES,
         implementation=_trajectory_implementation(sed.velocities, 1))
def vertical_velocity():
    r"""Insert (4.39) in (4.22) [thesis eq. 4.41]."""
    return _velocity_along_path()[1]


@formula("4.41", "terminal vertical velocity V_y(t -> oo) (text after 4.45)",
         printed=lambda: -(c + 1), samples=[_sample(c=9), _sample(c="23/2")],
         implementation=lambda p: sed.velocities(1e6, 0.3, 1.0, epsilon_of(p["c"]),
                                                 "uniform-material")[1])
def terminal_vertical_velocity():
    r"""The limit :math:`t \to \infty` of (4.41) (A > 0) [thesis text after eq. 4.45]."""
    return sp.cancel(sp.limit(vertical_velocity(), t, sp.oo))   # tan(theta0) != 0


@formula("4.41", "terminal vertical velocity at epsilon = 0.01, decimal", printed=lambda: "-10.21",
         samples=[{}], implementation=lambda p: sed.velocities(1e6, 0.3, 1.0, 0.01,
                                                               "uniform-material")[1])
def terminal_vertical_velocity_decimal():
    r""":math:`-(c + 1)` at :math:`\epsilon = 0.01` [thesis text after eq. 4.45]."""
    return terminal_vertical_velocity().subs(c, sp.log(1 / sp.Rational(1, 100) ** 2))


def _time_integral(velocity, upper):
    r""":math:`\int_0^{upper} v\,dt'` by the substitution :math:`w = \tan\theta_0 e^{At'/\beta}`
    (:math:`dt' = \beta\,dw/(A w)`), for :math:`0 < \theta_0 < \pi/2`; the principal branch
    :math:`\arctan\tan\theta_0 = \theta_0` holds there."""
    w, T = sp.symbols("w T", positive=True)
    integrand = velocity.subs(sp.tan(theta0), T).subs(sp.exp(A * t / beta), w / T)
    integrand = sp.simplify(integrand.subs(t, beta / A * sp.log(w / T)) * beta / (A * w))
    top = T * sp.exp(A * upper / beta) if upper is not sp.oo else sp.oo
    return sp.integrate(integrand, (w, T, top)).subs(T, sp.tan(theta0)).subs(
        sp.atan(sp.tan(theta0)), theta0)


@formula("4.42", "trajectory X(t): tan(A X/(beta (c-3)) + theta0)",
         printed=lambda: sp.tan(theta0) * sp.exp(A * t / beta),
         samples=[_sample(t="3/2", theta0="2/5", beta=2, c=9),
                  _sample(t="7", theta0="11/10", beta="1/2", c="23/2")],
         implementation=lambda p: math.tan(
             sed.trajectory(p["t"], p["theta0"], p["beta"], epsilon_of(p["c"]),
                            "uniform-material")[0]
             * p["A"] / (p["beta"] * (p["c"] - 3)) + p["theta0"]))
def trajectory_x():
    r""":math:`X = \int_0^t U_x\,dt'` from (4.40); the printed relation's left side
    [thesis eq. 4.42]."""
    Xt = _time_integral(horizontal_velocity(), t)
    return sp.simplify(sp.tan(A * Xt / (beta * (c - 3)) + theta0))


@formula("4.43", "trajectory Y(t)",
         printed=lambda: -(c + 1) * t - beta * (c - 3) / (2 * A) * sp.log(
             (1 + sp.tan(theta0) ** 2) * sp.exp(2 * A * t / beta)
             / (1 + sp.tan(theta0) ** 2 * sp.exp(2 * A * t / beta))),
         samples=_TRAJECTORY_SAMPLES, simplify=False,
         implementation=_trajectory_implementation(sed.trajectory, 1))
def trajectory_y():
    r""":math:`Y = \int_0^t V_y\,dt'` from (4.41) [thesis eq. 4.43]."""
    tp = sp.Symbol("t_p", positive=True)
    return sp.integrate(vertical_velocity().subs(t, tp), (tp, 0, t))


@formula("4.44", "implicit path: left side with Y(X)",
         printed=lambda: sp.tan(A * X / (beta * (c - 3)) + theta0) ** ((c + 1) / (c - 3))
         * sp.sin(A * X / (beta * (c - 3)) + theta0),
         samples=[_sample(X="1/2", theta0="2/5", beta=2, c=9),
                  _sample(X="1/10", theta0="6/5", beta="1/2", c="23/2")],
         simplify=False,
         implementation=lambda p: (
             math.tan(p["theta0"]) ** ((p["c"] + 1) / (p["c"] - 3)) * math.sin(p["theta0"])
             * math.exp(-p["A"] * sed.trajectory_depth(p["X"], p["theta0"], p["beta"],
                                                       epsilon_of(p["c"]), "uniform-material")
                        / (p["beta"] * (p["c"] - 3)))))
def implicit_path():
    r"""Along the path :math:`dY/dq = V_y/q_t` with :math:`q = \tan\theta`, :math:`q_t =
    (A/\beta) q` (4.39) and :math:`V_y(q)` (4.41); :math:`\theta = AX/(\beta(c-3)) + \theta_0`
    by (4.42). Returns :math:`\tan^\alpha\theta_0\sin\theta_0\, e^{-AY/(\beta(c-3))}`,
    :math:`\alpha = (c+1)/(c-3)` [thesis eq. 4.44]."""
    q = sp.Symbol("q", positive=True)
    tau = sp.tan(theta0) * sp.exp(A * t / beta)
    Vy_of_q = sp.simplify(vertical_velocity().subs(sp.exp(2 * A * t / beta),
                                                   (q / sp.tan(theta0)) ** 2))
    if Vy_of_q.has(t) or sp.simplify(_tan_theta() - tau) != 0:
        raise ArithmeticError("V_y is not a function of tan(theta) alone")
    q_t = q * sp.simplify(sp.diff(_tan_theta(), t) / _tan_theta())    # (A/beta) q, from (4.39)
    qp = sp.Symbol("q_p", positive=True)
    dY_dq = sp.apart(sp.cancel(Vy_of_q / q_t).subs(q, qp), qp)          # partial fractions
    Yq = sp.integrate(dY_dq, (qp, sp.tan(theta0), q))
    Y_of_X = Yq.subs(q, sp.tan(A * X / (beta * (c - 3)) + theta0))
    alpha = (c + 1) / (c - 3)
    return sp.tan(theta0) ** alpha * sp.sin(theta0) * sp.exp(-A * Y_of_X / (beta * (c - 3)))


@formula("4.45", "terminal drift X(oo)",
         printed=lambda: beta * (c - 3) / A * (sp.pi / 2 - theta0),
         samples=[_sample(theta0="2/5", beta=2, c=9), _sample(theta0="11/10", beta="1/2",
                                                               c="23/2")],
         implementation=lambda p: sed.terminal_drift(p["beta"], p["theta0"], epsilon_of(p["c"]),
                                                     "uniform-material"))
def terminal_drift():
    r""":math:`X(\infty) = \int_0^\infty U_x\,dt` from (4.40), :math:`0 < \theta_0 < \pi/2`
    [thesis eq. 4.45]."""
    return sp.simplify(_time_integral(horizontal_velocity(), sp.oo))


@formula("4.45", "maximum drift, theta0 -> 0+ (text after 4.45)",
         printed=lambda: sp.pi * beta * (c - 3) / (2 * A))
def maximum_drift():
    r"""The limit :math:`\theta_0 \to 0^+` of (4.45) [thesis text after eq. 4.45]."""
    return sp.limit(terminal_drift(), theta0, 0, "+")


def _cloud_moment(power):
    r""":math:`\int_0^{\pi/2} X(\infty)^n \rho(\theta_0)\,d\theta_0` with
    :math:`\rho = \sin\theta_0`."""
    rho = sp.sin(theta0)
    if sp.integrate(rho, (theta0, 0, sp.pi / 2)) != 1:
        raise ArithmeticError("the orientation density is not normalized")
    return sp.integrate(terminal_drift() ** power * rho, (theta0, 0, sp.pi / 2))


_CLOUD_SAMPLES = [_sample(beta=2, c=9), _sample(beta="1/2", c="23/2")]


@formula("sec. 4.3.2", "cloud: mean drift",
         printed=lambda: (sp.pi - 2) * beta * (c - 3) / (2 * A), samples=_CLOUD_SAMPLES,
         implementation=lambda p: sed.cloud_drift_mean(p["beta"], epsilon_of(p["c"]),
                                                       "uniform-material"))
def cloud_mean():
    r"""Mean of (4.45) over orientations with density :math:`\sin\theta_0` on
    :math:`[0, \pi/2]` [thesis section 4.3.2]."""
    return sp.simplify(_cloud_moment(1))


@formula("sec. 4.3.2", "cloud: variance of the drift",
         printed=lambda: (sp.pi - 3) * beta**2 * (c - 3) ** 2 / A**2, samples=_CLOUD_SAMPLES,
         implementation=lambda p: sed.cloud_drift_variance(p["beta"], epsilon_of(p["c"]),
                                                           "uniform-material"))
def cloud_variance():
    r"""Second moment minus the squared mean [thesis section 4.3.2]."""
    return sp.simplify(_cloud_moment(2) - _cloud_moment(1) ** 2)
