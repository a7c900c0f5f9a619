r"""Appendix C: sedimentation of a filament of uniform thickness, derived with sympy
[thesis appendix C].

Scene: a cylinder, :math:`r(s) = 1`, so :math:`F_g = -1`, :math:`B = 1` and the local
coefficient varies along the filament [thesis eq. 1.11, C.2],

.. math:: c(s) = c_0 + \mathcal L(s), \qquad c_0 = \ln(1/\epsilon^2), \qquad
          \mathcal L(s) = \ln(4 s (1-s)) = \ln(1 - 4\zeta^2), \qquad \zeta = s - 1/2 .

Arc length :math:`s \in [0, 1]`; body frame and angle :math:`\theta` as in chapter 4
[thesis eq. 4.13-4.14]. Everything is expanded in :math:`1/c_0 \ll 1`.

Derived here:

- (C.2) :math:`c(s)` from (1.11) with :math:`r = 1`;
- (C.6)-(C.8) the :math:`O(c_0)` and :math:`O(1)` balances of (C.1)-(C.2);
- (C.9)-(C.10) :math:`T_0'` and :math:`u_0''''` from the end conditions, (C.11) the tension,
  (C.12) the deflection by four integrations, (C.15) :math:`\nu(s)`, (C.16) :math:`h(s)`;
- (C.18) the rotation rate from the first moment of (C.17), solved consistently to
  :math:`O(1/c_0)`;
- (C.23) its coefficients evaluated from the printed definitions (C.18)-(C.22), their
  decimals and the bound on :math:`\epsilon`; the bound with the consistent coefficient;
- (C.24) the axial sedimentation speed and (C.25) the axial tension.

Exact integrals: every integrand is a sum of :math:`s^k \ln^a s \ln^b (1-s)`
(:func:`unit_integral`): :math:`\ln(1-s)` is expanded in powers of :math:`s` where a
product of logarithms needs it, and sympy sums the series, which gives the
:math:`\pi^2` terms. Antiderivatives (:func:`integral_from`) substitute :math:`y = 1 - s`
in the :math:`\ln(1-s)` terms so that they stay real.

Errata found: (C.16) flips the signs of :math:`s^4\ln(2s)` and of both polynomial terms
relative to (C.12). (C.18) drops three contributions of the same order as
:math:`J_1, J_2, J_3` (see :func:`rotation_rate_first_moment`); the consistent coefficient of
:math:`1/c_0` is :math:`-29/4000`, not :math:`(749 - 150\pi^2 + 315\ln 2)/9000 \approx -0.0570`,
so the bound :math:`\epsilon < 0.196` becomes :math:`\epsilon < e^{-29/140} \approx 0.81`.
(C.23) prints 0.003 for :math:`7/400 = 0.0175`. The rest is confirmed.
"""

from __future__ import annotations

import functools

import sympy as sp

from theory.parameters import thickness_profile

from .registry import formula

__all__ = ["unit_integral", "value_at", "integral_from", "P_moment", "in_s"]

# ----------------------------------------------------------------------------------------
# symbols (shared by the derived and the printed forms: matched by name)
# ----------------------------------------------------------------------------------------
s = sp.Symbol("s", positive=True)          # arc length, 0 < s < 1
zeta = sp.Symbol("zeta", real=True)        # s - 1/2
theta, theta0, theta1 = sp.symbols("theta theta0 theta1", real=True)
c0, epsilon = sp.symbols("c0 epsilon", positive=True)
U0, U1, V0, V1 = sp.symbols("U0 U1 V0 V1", real=True)
T0_s, u0_ssss = sp.symbols("T0_s u0_ssss", real=True)   # T_0'(zeta), u_0''''(zeta)
HALF = sp.Rational(1, 2)
LN2 = sp.log(2)

LOG_S, LOG_1MS = sp.log(s), sp.log(1 - s)
#: ln(4 s(1-s)) = c(s) - c0, with the logarithm split (ln 4 = 2 ln 2).
L_S = 2 * LN2 + LOG_S + LOG_1MS
#: The same function of zeta as the thesis writes it, ln(1 - 4 zeta^2).
L_ZETA = sp.log(sp.expand(4 * s * (1 - s)).subs(s, zeta + HALF).expand())

_n = sp.Symbol("n", integer=True, positive=True)
_m = sp.Symbol("m", positive=True)
_A, _B = sp.symbols("A_log B_log")         # stand-ins for ln s and ln(1-s)


# ----------------------------------------------------------------------------------------
# exact integration of polynomials times ln s and ln(1-s)
# ----------------------------------------------------------------------------------------
@functools.cache
def _power_moment(a: int):
    r""":math:`\int_0^1 s^m \ln^a s\,ds = \partial_m^a \int_0^1 s^m\,ds
    = \partial_m^a (m+1)^{-1}` (:math:`\partial_m s^m = s^m \ln s`), a function of the
    symbol :math:`m > -1`."""
    return sp.diff(sp.integrate(s**_m, (s, 0, 1), conds="none"), _m, a)


@functools.cache
def _moment(k: int, a: int, b: int):
    r""":math:`\int_0^1 s^k \ln^a s\, \ln^b(1-s)\,ds` (:math:`k \ge -1`)."""
    if b == 0:
        if k < 0:
            raise ValueError(f"s^{k} ln(s)^{a} is not integrable on (0, 1)")
        return _power_moment(a).subs(_m, k)
    if a == 0 and k >= 0:       # s -> 1 - s moves the logarithm onto s
        return sp.expand(sum(sp.binomial(k, j) * (-1) ** j * _moment(j, b, 0)
                             for j in range(k + 1)))
    if b == 1:                  # ln(1-s) = -sum_n s^n/n, then integrate term by term
        total = sp.summation(-_power_moment(a).subs(_m, _n + k) / _n, (_n, 1, sp.oo))
        return sp.expand(sp.expand_func(total))
    raise NotImplementedError(f"moment s^{k} ln(s)^{a} ln(1-s)^{b}")


def _log_polynomial(expr):
    """``expr`` as a Poly in (s, A, B), A = ln s, B = ln(1-s), after multiplying by s (so
    that one power 1/s is allowed). Derivatives of (1-s)^k ln(1-s) leave removable
    1/(1-s) terms: each coefficient of A^a B^b is cancelled separately."""
    e = sp.expand(sp.expand(expr).subs({LOG_S: _A, LOG_1MS: _B}))
    if any(f.has(s) for f in e.atoms(sp.log)):
        raise ValueError(f"unsupported logarithm in {expr}")
    parts = sp.collect(e, [_A, _B], evaluate=False, exact=False)
    e = sum((coeff * s if coeff.is_polynomial(s) else sp.expand(sp.cancel(coeff * s))) * key
            for key, coeff in parts.items())
    return sp.Poly(e, s, _A, _B)


def unit_integral(expr: sp.Expr) -> sp.Expr:
    r""":math:`\int_0^1` of a sum of :math:`s^k \ln^a s \ln^b(1-s)`, :math:`k \ge -1`, with
    constant coefficients (exact; see :func:`_moment`).

    Parameters
    ----------
    expr : sympy.Expr
        The integrand, in ``s`` with the logarithms ``ln(s)`` and ``ln(1 - s)``.

    Returns
    -------
    sympy.Expr
        The exact integral over :math:`0 < s < 1`, expanded.
    """
    total = sp.Integer(0)
    for (k1, a, b), coeff in _log_polynomial(expr).terms():
        if k1 == 0 and a == 0 and b == 0:
            raise ValueError("a bare 1/s term: the integral diverges")
        total += coeff * _moment(k1 - 1, a, b)
    return sp.expand(total)


@functools.cache
def _monomial_antiderivative(k: int, a: int):
    r"""A real antiderivative of :math:`s^k \ln^a s` (sympy)."""
    return sp.integrate(s**k * LOG_S**a, s)


def _antiderivative(expr):
    """A real antiderivative of poly + poly*ln(s) + poly*ln(1-s): the ln(1-s) terms are
    integrated in y = 1 - s, where they are poly(y) ln(y)."""
    anti = sp.Integer(0)
    for (k, a, b), coeff in _log_polynomial(expr).terms():
        if a + b > 1 or k == 0:
            raise ValueError(f"unsupported term in {expr}")
        if b == 0:
            anti += coeff * _monomial_antiderivative(k - 1, a)
        else:                   # s^(k-1) ln(1-s) ds = -(1-y)^(k-1) ln(y) dy
            in_y = sp.Poly(sp.expand(-(1 - s) ** (k - 1)), s)
            for (j,), cy in in_y.terms():
                anti += coeff * cy * _monomial_antiderivative(j, 1).subs(s, 1 - s)
    return anti


def value_at(expr: sp.Expr, point: sp.Expr | int) -> sp.Expr:
    """``expr`` at s = ``point``; at the ends 0 and 1 the logarithm that diverges there must
    come with a polynomial that vanishes (0 ln 0 = 0), which is checked.

    Parameters
    ----------
    expr : sympy.Expr
        A function of ``s`` (polynomials times ``ln(s)``, ``ln(1 - s)``).
    point : sympy.Expr or int
        The value of ``s``.

    Returns
    -------
    sympy.Expr
        ``expr`` at ``s = point`` (the limit at the ends 0 and 1).
    """
    if point not in (0, 1):
        return expr.subs(s, point)
    log_term = LOG_S if point == 0 else LOG_1MS
    parts = sp.collect(sp.expand(expr), log_term, evaluate=False)
    if set(parts) - {sp.S.One, log_term}:
        raise ValueError(f"unsupported term in {expr}")
    if log_term in parts and sp.cancel(parts[log_term]).subs(s, point) != 0:
        raise ValueError(f"{expr} diverges at s = {point}")
    # derivatives of (1-s)^k ln(1-s) leave removable poles in the rest: cancel them first
    return sp.cancel(parts.get(sp.S.One, sp.S.Zero)).subs(s, point)


def integral_from(expr: sp.Expr, lower: sp.Expr | int) -> sp.Expr:
    r""":math:`\int_{\rm lower}^{s} {\rm expr}\,ds'` (exact, real).

    Parameters
    ----------
    expr : sympy.Expr
        The integrand: polynomial + polynomial ln(s) + polynomial ln(1 - s), in ``s``.
    lower : sympy.Expr or int
        The lower limit.

    Returns
    -------
    sympy.Expr
        The integral as a function of its upper limit ``s``, expanded.
    """
    anti = _antiderivative(expr)
    return sp.expand(anti - value_at(anti, lower))


def S_polynomial(p):
    r""":math:`S[p](s) = \int_0^1 (p(s') - p(s))/|s'-s|\,ds'` for a polynomial :math:`p`
    [thesis eq. 4.10]: on each side of :math:`s' = s` the integrand is a sign times the
    divided difference, a polynomial, so both halves integrate in closed form."""
    t = sp.Dummy("t")
    quotient = sp.cancel((p.subs(s, t) - p) / (t - s))
    return sp.expand(-sp.integrate(quotient, (t, 0, s)) + sp.integrate(quotient, (t, s, 1)))


def P_moment(weight: sp.Expr, g: sp.Expr) -> sp.Expr:
    r""":math:`\int_0^1 w(s) P[g](s)\,ds` with :math:`P[g] = 2 g_s - \Delta g(s,0) -
    \Delta g(s,1)`: the integrand of :math:`P` [thesis eq. 4.10-4.11] is
    :math:`\mathrm{sign}(s-s')\,\partial_{s'}\Delta g(s,s')`, so the :math:`s'`-integral is
    :math:`2\Delta g(s,s) - \Delta g(s,0) - \Delta g(s,1)` (as in :mod:`theory.operators`).
    The :math:`\Delta g(s, 1)` term is integrated after :math:`s \to 1 - s`, which turns its
    :math:`1/(1-s)` into :math:`1/s`.

    Parameters
    ----------
    weight : sympy.Expr
        The weight :math:`w(s)`, a polynomial in ``s``.
    g : sympy.Expr
        The function :math:`g(s)`, in ``s`` with the logarithms ``ln(s)`` and ``ln(1 - s)``.

    Returns
    -------
    sympy.Expr
        The exact integral (see :func:`unit_integral`).
    """
    def dg_at(end, w, gg):
        return w * (gg - value_at(gg, end)) / (s - end)
    reflect = {s: 1 - s}
    return (2 * unit_integral(weight * sp.diff(g, s))
            - unit_integral(dg_at(0, weight, g))
            - unit_integral(dg_at(1, weight, g).subs(reflect, simultaneous=True)))


# ----------------------------------------------------------------------------------------
# (C.2): the local coefficient
# ----------------------------------------------------------------------------------------
@formula("C.2", "local coefficient c(s) of the uniform filament",
         printed=lambda: sp.log(1 / epsilon**2) + sp.log(4 * s * (1 - s)),
         samples=[{"s": "1/3", "epsilon": "1/100"}, {"s": "0.85", "epsilon": "0.04"}],
         implementation=lambda p: thickness_profile("uniform").c(p["s"], p["epsilon"]))
def local_coefficient():
    r"""Start: :math:`c(s) = \ln(4 s(1-s)/(\epsilon^2 r(s)^2))` [thesis eq. 1.11] with
    :math:`r = 1` [thesis C.1]; split the logarithm. [thesis eq. C.2]"""
    r = sp.Integer(1)
    return sp.expand_log(sp.log(4 * s * (1 - s) / (epsilon**2 * r**2)), force=True)


# ----------------------------------------------------------------------------------------
# (C.6)-(C.10): orders c0 and 1 of (C.1)-(C.2)
# ----------------------------------------------------------------------------------------
def _orders_in_c0(residual):
    """Coefficients of c0^1 and c0^0 of ``residual`` (a Laurent series in x = 1/c0)."""
    x = sp.Symbol("x", positive=True)
    series = sp.series(residual.subs(c0, 1 / x), x, 0, 1).removeO()
    series = sp.expand(series)
    return series.coeff(x, -1), series.coeff(x, 0)


@functools.cache
def _balances():
    r"""Insert :math:`U^{(0)} = c_0U_0 + U_1`, :math:`V^{(0)} = c_0V_0 + V_1`,
    :math:`T^{(0)} = T_0/c_0`, :math:`u = u_0/c_0`, :math:`\theta^{(0)} = \theta_0 +
    \theta_1/c_0` and :math:`c = c_0 + \ln(1-4\zeta^2)` into (C.1)-(C.2) (with
    :math:`\theta_t^{(0)} = 0`). :math:`S` is linear, so :math:`S[T_s] = S[T_0']/c_0` and
    :math:`S[u_{ssss}] = S[u_0'''']/c_0` are :math:`O(1/c_0)` (symbols ``S_T``, ``S_u``).
    Returns the :math:`O(c_0)` and :math:`O(1)` parts of both residuals."""
    S_T, S_u = sp.symbols("S_T S_u")
    c = c0 + L_ZETA
    th = theta0 + theta1 / c0
    U, V = c0 * U0 + U1, c0 * V0 + V1
    tangential = U - (2 * (c - 1) * (T0_s / c0 + sp.cos(th)) + 2 * S_T / c0)          # (C.1)
    normal = V - (-(c + 1) * (u0_ssss / c0 + sp.sin(th)) - S_u / c0)                   # (C.2)
    return _orders_in_c0(tangential), _orders_in_c0(normal)


@formula("C.6", "leading-order velocities (U_0, V_0)",
         printed=lambda: (2 * sp.cos(theta0), -sp.sin(theta0)))
def leading_velocities():
    """Start: the :math:`O(c_0)` parts of (C.1) and (C.2), solved for :math:`U_0, V_0`.
    [thesis eq. C.6]"""
    (t1, _), (n1, _) = _balances()
    return sp.solve(t1, U0)[0], sp.solve(n1, V0)[0]


@formula("C.7", "O(1) tangential balance U_1 + 2 theta_1 sin(theta_0)",
         printed=lambda: 2 * (sp.log(1 - 4 * zeta**2) - 1) * sp.cos(theta0) + 2 * T0_s)
def tangential_balance():
    """Start: the :math:`O(1)` part of (C.1) with :math:`U_0` of (C.6). [thesis eq. C.7]"""
    (t1, t0), _ = _balances()
    u1 = sp.solve(t0.subs(U0, sp.solve(t1, U0)[0]), U1)[0]
    return sp.expand(u1 + 2 * theta1 * sp.sin(theta0))


@formula("C.8", "O(1) normal balance V_1 + theta_1 cos(theta_0)",
         printed=lambda: -u0_ssss - (sp.log(1 - 4 * zeta**2) + 1) * sp.sin(theta0))
def normal_balance():
    """Start: the :math:`O(1)` part of (C.2) with :math:`V_0` of (C.6). [thesis eq. C.8]"""
    _, (n1, n0) = _balances()
    v1 = sp.solve(n0.subs(V0, sp.solve(n1, V0)[0]), V1)[0]
    return sp.expand(v1 + theta1 * sp.cos(theta0))


@functools.cache
def mean_L():
    r""":math:`\int_0^1 \ln(4s(1-s))\,ds = 2\ln 2 - 2`."""
    return unit_integral(L_S)


@formula("C.9", "tension gradient T_0'",
         printed=lambda: -(sp.log(1 - 4 * zeta**2) + 2 * (1 - LN2)) * sp.cos(theta0))
def tension_gradient():
    r"""Start: (C.7), :math:`T_0' = \tfrac12 K - (\ln(1-4\zeta^2) - 1)\cos\theta_0` with the
    constant :math:`K = U_1 + 2\theta_1\sin\theta_0`; the end conditions
    :math:`T_0(\pm 1/2) = 0` require :math:`\int T_0'\,d\zeta = 0`, which fixes :math:`K`.
    [thesis eq. C.9]"""
    K = sp.Symbol("K")
    gradient = sp.solve(tangential_balance() - K, T0_s)[0]
    # T_0' is affine in ln(1 - 4 zeta^2): its mean replaces the logarithm by its mean
    mean = gradient.subs(sp.log(1 - 4 * zeta**2), mean_L())
    return sp.expand(gradient.subs(K, sp.solve(mean, K)[0]))


@formula("C.10", "deflection u_0''''",
         printed=lambda: -(sp.log(1 - 4 * zeta**2) + 2 * (1 - LN2)) * sp.sin(theta0))
def deflection_fourth_derivative():
    r"""Start: (C.8), :math:`u_0'''' = -K - (\ln(1-4\zeta^2) + 1)\sin\theta_0` with the
    constant :math:`K = V_1 + \theta_1\cos\theta_0`; free ends, :math:`u_0'''(\pm 1/2) = 0`,
    require :math:`\int u_0''''\,d\zeta = 0`, which fixes :math:`K`. [thesis eq. C.10]"""
    K = sp.Symbol("K")
    fourth = sp.solve(normal_balance() - K, u0_ssss)[0]
    mean = fourth.subs(sp.log(1 - 4 * zeta**2), mean_L())
    return sp.expand(fourth.subs(K, sp.solve(mean, K)[0]))


def in_s(expr_of_zeta: sp.Expr) -> sp.Expr:
    """A function of zeta (through ln(1 - 4 zeta^2)) written in s with split logarithms.

    Parameters
    ----------
    expr_of_zeta : sympy.Expr
        An expression whose zeta dependence is through ``ln(1 - 4 zeta^2)`` only.

    Returns
    -------
    sympy.Expr
        The expression with ``ln(1 - 4 zeta^2)`` replaced by :data:`L_S`, expanded.
    """
    return sp.expand(expr_of_zeta.subs(sp.log(1 - 4 * zeta**2), L_S))


def _to_zeta(expr_of_s):
    return expr_of_s.subs(s, zeta + HALF)


# ----------------------------------------------------------------------------------------
# (C.11)-(C.16): tension and deflection profiles
# ----------------------------------------------------------------------------------------
@functools.cache
def nu():
    r""":math:`\nu(s) = T_0/\cos\theta_0 = \int_0^s T_0'/\cos\theta_0`, :math:`T_0(0) = 0`."""
    return integral_from(in_s(tension_gradient() / sp.cos(theta0)), 0)


@functools.cache
def h():
    r""":math:`h(s) = u_0/\sin\theta_0` from :math:`h'''' = u_0''''/\sin\theta_0` (C.10):
    integrate from the end :math:`s = 0` for :math:`h''' , h''` (free end:
    :math:`h''(0) = h'''(0) = 0`) and from the midpoint for :math:`h', h` (the definition of
    :math:`d`: :math:`h(1/2) = h'(1/2) = 0`). The far-end conditions then hold because
    :math:`h''''` has zero mean and is even about 1/2 (checked in the tests)."""
    h3 = integral_from(in_s(deflection_fourth_derivative() / sp.sin(theta0)), 0)
    h2 = integral_from(h3, 0)
    return integral_from(integral_from(h2, HALF), HALF)


@formula("C.11", "leading-order tension T_0(zeta)",
         printed=lambda: (2 * LN2 * zeta - (zeta - HALF) * sp.log(1 - 2 * zeta)
                          - (zeta + HALF) * sp.log(1 + 2 * zeta)) * sp.cos(theta0),
         samples=[{"zeta": "-3/10", "theta0": "0.7"}, {"zeta": "1/5", "theta0": "1.3"}],
         simplify=False)
def tension_profile():
    r"""Start: (C.9) integrated from the trailing end, :math:`T_0(-1/2) = 0`.
    [thesis eq. C.11]"""
    return _to_zeta(nu()) * sp.cos(theta0)


@formula("C.12", "leading-order deflection u_0(zeta)",
         printed=lambda: sp.Rational(1, 24) * (
             -(zeta - HALF) ** 4 * sp.log(1 - 2 * zeta) - (zeta + HALF) ** 4 * sp.log(1 + 2 * zeta)
             + (sp.Rational(13, 6) + 2 * LN2) * zeta**4
             + sp.Rational(1, 4) * (12 * LN2 + 1) * zeta**2) * sp.sin(theta0),
         samples=[{"zeta": "-3/10", "theta0": "0.7"}, {"zeta": "1/5", "theta0": "1.3"}],
         simplify=False)
def deflection_profile():
    r"""Start: (C.10) with free ends :math:`u_0'' = u_0''' = 0` at :math:`\zeta = \pm 1/2`
    and :math:`u_0(0) = u_0'(0) = 0`, integrated four times (:func:`h`). [thesis eq. C.12]"""
    return _to_zeta(h()) * sp.sin(theta0)


@formula("C.15", "tension profile nu(s)",
         printed=lambda: (1 - s) * sp.log(1 - s) - s * sp.log(s))
def tension_profile_nu():
    r"""Start: (C.11) with :math:`\zeta = s - 1/2`: :math:`T^{(0)} = c_0^{-1}\nu(s)
    \cos\theta^{(0)}` [thesis eq. C.13]. [thesis eq. C.15]"""
    return nu()


@formula("C.16", "deflection profile h(s)",
         printed=lambda: -sp.Rational(1, 24) * (
             (s - 1) ** 4 * sp.log(2 - 2 * s) - s**4 * sp.log(2 * s)
             + (sp.Rational(13, 6) + 2 * LN2) * (s - HALF) ** 4
             + (3 * LN2 + sp.Rational(1, 4)) * (s - HALF) ** 2),
         samples=[{"s": "1/5"}, {"s": "7/10"}], simplify=False,
         note="signs of s^4 ln(2s) and of both polynomial terms flipped vs (C.12): "
              "h = -(1/24)[(s-1)^4 ln(2-2s) + s^4 ln(2s) - (13/6 + 2 ln 2)(s-1/2)^4 "
              "- (3 ln 2 + 1/4)(s-1/2)^2]")
def deflection_profile_h():
    r"""Start: (C.12) with :math:`\zeta = s - 1/2`: :math:`u = c_0^{-1} h(s)
    \sin\theta^{(0)}` [thesis eq. C.14]. [thesis eq. C.16]"""
    return h()


# ----------------------------------------------------------------------------------------
# (C.17)-(C.23): the rotation rate
# ----------------------------------------------------------------------------------------
ZETA_S = s - HALF


@functools.cache
def J_integrals():
    r""":math:`(J_0, J_1, J_2, J_3)` exactly as defined in [thesis eq. C.19-C.22], with
    :math:`\nu` of (C.15) and the derived :math:`h` (C.12)."""
    h_s, nu_s = sp.diff(h(), s), sp.diff(nu(), s)
    return (unit_integral(ZETA_S * h_s),
            unit_integral(ZETA_S * sp.diff(nu() * h_s, s)),
            unit_integral(ZETA_S * nu_s * h_s),
            unit_integral(ZETA_S * (L_S - 3) * h_s))


@functools.cache
def moment_representer():
    r"""The polynomial :math:`w` with :math:`\int_0^1 w f''''\,ds = \int_0^1 (s-\tfrac12) f'\,ds`
    for every :math:`f` with free ends (:math:`f'' = f''' = 0` at 0 and 1) and
    :math:`f''''` of zero mean. Integrating by parts four times, this needs
    :math:`w'''' = -1`, :math:`w'' = 0` at both ends, :math:`w'''(0) = 1/2` and
    :math:`w'''(1) = -1/2`
    (:math:`w` up to a constant, which the zero mean removes):
    :math:`w = \zeta^2/16 - \zeta^4/24`."""
    w3 = -ZETA_S                                  # w'''' = -1, w'''(0) = 1/2, w'''(1) = -1/2
    w2 = sp.integrate(w3, (s, 0, s))              # w''(0) = 0 (and w''(1) = 0)
    w1 = sp.integrate(w2, (s, HALF, s))
    return sp.expand(sp.integrate(w1, (s, HALF, s)))


@functools.cache
def shape_correction_moment():
    r""":math:`\int_0^1 \zeta\, h_1'\,ds` for the :math:`O(c_0^{-2})` deflection
    :math:`u = (c_0^{-1} h + c_0^{-2} h_1)\sin\theta + \dots`

    Exactly in :math:`c_0`, (C.2) gives :math:`u'''' + \sin\theta = -V\,\mathcal{N}^{-1}[1]`
    with :math:`\mathcal N = c(s) + 1 + S`; the free ends require zero mean, so
    :math:`u'''' = \sin\theta\,(g/\langle g\rangle - 1)`, :math:`g = \mathcal N^{-1}[1]`.
    The Neumann series :math:`g = x - x^2 M[1] + x^3 M[M[1]]`, :math:`x = 1/c_0`,
    :math:`M[f] = (\mathcal L + 1) f + S[f]`, has :math:`M[1] = \mathcal L + 1` and
    :math:`M[M[1]] = (\mathcal L + 1)^2 + S[\mathcal L]`. The :math:`x^2` term of
    :math:`g/\langle g\rangle - 1` is :math:`h_1''''` (its :math:`x` term is (C.10)). Only its
    moment against :math:`w` (:func:`moment_representer`) is needed, and
    :math:`\int w\, S[\mathcal L] = \int S[w]\,\mathcal L` (:math:`S` is symmetric),
    :math:`\langle S[\mathcal L]\rangle = \int S[1]\mathcal L = 0`."""
    x, a, b, mean_a, mean_b = sp.symbols("x a b mean_a mean_b")
    ratio = (1 - x * a + x**2 * b) / (1 - x * mean_a + x**2 * mean_b)
    h1_ssss = sp.expand(sp.series(ratio, x, 0, 3).removeO().coeff(x, 2))
    w = moment_representer()
    a_fn = L_S + 1
    moments = {a: unit_integral(w * a_fn),
               b: unit_integral(w * a_fn**2) + unit_integral(S_polynomial(w) * L_S),
               mean_a: unit_integral(a_fn), mean_b: unit_integral(a_fn**2)}
    poly = sp.Poly(h1_ssss, a, b)
    total = sp.Integer(0)
    for (pa, pb), coeff in poly.terms():         # h1'''' is linear in a, b
        if pa + pb > 1:
            raise ArithmeticError("h1'''' is not linear in the functions a, b")
        factor = moments[a] if pa else moments[b] if pb else unit_integral(w)
        total += coeff.subs({mean_a: moments[mean_a], mean_b: moments[mean_b]}) * factor
    return sp.expand(total)


@functools.cache
def nonlocal_moment():
    r""":math:`\int_0^1 \zeta\,(S[h_s] + P[h])\,ds`: the first moment of the non-local term
    of (C.17), :math:`\int [\Delta u\,F_t(s') - u_s F_t(s)]/|s-s'|\,ds'` with
    :math:`F_t = T_s + \cos\theta = \cos\theta + O(1/c_0)`, which is
    :math:`c_0^{-1}\sin\theta\cos\theta\,(S[h_s] + P[h])` at leading order.
    :math:`\int\zeta S[h_s] = \int S[\zeta] h_s` (:math:`S` is symmetric)."""
    h_s = sp.diff(h(), s)
    return unit_integral(S_polynomial(ZETA_S) * h_s) + P_moment(ZETA_S, h())


def _c0_expansion_of_rate():
    r"""(num1, num2, den1, den2): :math:`\Omega/(\sin\theta\cos\theta) =
    (x\,n_1 + x^2 n_2)/(x\,d_1 + x^2 d_2) + O(x^2)`, :math:`x = 1/c_0` (see
    :func:`rotation_rate_first_moment`)."""
    J0, J1, J2, J3 = J_integrals()
    h_s = sp.diff(h(), s)
    # from q = N^{-1}[zeta] = x zeta - x^2 (L - 1) zeta (S[zeta] = -2 zeta):
    weight_correction = unit_integral((L_S - 1) * ZETA_S * h_s)
    num2 = (J1 + J2 + J3 + nonlocal_moment() + shape_correction_moment()
            - weight_correction)
    return J0, num2, unit_integral(ZETA_S**2), -unit_integral((L_S - 1) * ZETA_S**2)


def _printed_rate():
    """(C.18) as printed, 6 [J0 + (J1 + J2 + J3)/c0] sin(2 theta), with the J's as defined
    in (C.19)-(C.22) (evaluated exactly: the printed form is a combination of them)."""
    J0, J1, J2, J3 = J_integrals()
    return 6 * (J0 + (J1 + J2 + J3) / c0) * sp.sin(2 * theta)


@formula("C.18", "rotation rate theta_tau to O(1/c0), first moment of (C.17)",
         printed=_printed_rate,
         samples=[{"c0": "ln(10000)", "theta": "0.7"}, {"c0": "20", "theta": "1.2"}],
         note="(C.18) drops the non-local term, the O(c0^-2) shape and the c(s)-weighting of "
              "u_1 in (C.17): consistent 1/c0 coefficient -29/4000, not (749-150pi^2+315ln2)"
              "/9000 = -0.0570")
def rotation_rate_first_moment():
    r"""Start: (C.17), the :math:`O(\beta^{-1})` normal balance,
    :math:`V^{(1)} + \zeta\Omega = \mathcal N[Y] + R`, with
    :math:`\Omega = \theta_\tau^{(0)} + \theta_t^{(1)}`, :math:`\mathcal N = c(s) + 1 + S`,
    :math:`Y = (T^{(0)}u_s)_s - u_1'''' - \theta^{(1)}\cos\theta`, and
    :math:`R = (c(s) - 3)F_t u_s + \int[\Delta u F_t(s') - u_s F_t(s)]/|s-s'|ds'`,
    :math:`F_t = T^{(0)}_s + \cos\theta`. The unknown :math:`u_1` has free ends, so
    :math:`\int\zeta u_1'''' = 0`: the solvability condition is on :math:`Y`, not on
    :math:`\mathcal N[Y]` (for the spheroid, :math:`\zeta` is an eigenfunction of
    :math:`\mathcal N` and the two coincide). With :math:`q = \mathcal N^{-1}[\zeta]`
    (:math:`\mathcal N` symmetric; :math:`V^{(1)}` drops by parity),

    .. math:: \int\zeta Y = \int \zeta (T^{(0)}u_s)_s
              \;\Rightarrow\; \Omega = \frac{\int q R - \int T^{(0)} u_s}{\int \zeta q} .

    (For constant :math:`c` this is (4.32).) Expanding in :math:`x = 1/c_0`:
    :math:`q = x\zeta - x^2(\mathcal L - 1)\zeta`, :math:`F_t = \cos\theta(1 + x\nu_s)`,
    :math:`T^{(0)} = x\nu\cos\theta`, :math:`u = (x h + x^2 h_1)\sin\theta` gives
    :math:`\Omega/(\sin\theta\cos\theta) = 12[J_0 + x(J_1 + J_2 + J_3 + K + H_1 - W
    + 12 J_0 \int(\mathcal L - 1)\zeta^2)]`, with the non-local moment :math:`K`
    (:func:`nonlocal_moment`), the shape correction :math:`H_1 = \int\zeta h_1'`
    (:func:`shape_correction_moment`) and :math:`W = \int(\mathcal L - 1)\zeta h_s`. The
    thesis keeps only :math:`J_1 + J_2 + J_3`. With :math:`\theta_t^{(1)} = 0`,
    :math:`\theta_\tau = \Omega`. [thesis eq. C.17-C.18]

    The tests check this against a Legendre-Galerkin solution of the same problem at
    finite :math:`c_0` (its large-:math:`c_0` fit), which also reproduces (4.37) for the
    spheroid and a time-dependent simulation (solvers.filament, local hydrodynamics,
    :math:`\epsilon = 0.01`). At :math:`\epsilon = 0.01` (:math:`c_0 = 9.2`) neither
    two-term form is accurate (the series in :math:`1/c_0` converges slowly)."""
    x = sp.Symbol("x", positive=True)
    n1, n2, d1, d2 = _c0_expansion_of_rate()
    ratio = sp.series((x * n1 + x**2 * n2) / (x * d1 + x**2 * d2), x, 0, 2).removeO()
    ratio = sp.expand(ratio)
    rate = (ratio.coeff(x, 0) + ratio.coeff(x, 1) / c0) * sp.sin(2 * theta) / 2
    return rate


@functools.cache
def consistent_coefficients():
    r"""(coefficient of :math:`\sin 2\theta/\beta`, of :math:`\sin 2\theta/(\beta c_0)`) from
    :func:`rotation_rate_first_moment`: :math:`(7/400, -29/4000)`."""
    rate = sp.expand(rotation_rate_first_moment() / sp.sin(2 * theta))
    return rate.coeff(c0, 0), rate.coeff(c0, -1)


@functools.cache
def _thesis_coefficients():
    J0, J1, J2, J3 = J_integrals()
    return sp.expand(6 * J0), sp.expand(6 * (J1 + J2 + J3))


@formula("C.23", "rotation-rate coefficients evaluated from (C.18)-(C.22)",
         printed=lambda: (sp.Rational(7, 400),
                          (749 - 150 * sp.pi**2 + 315 * LN2) / 9000))
def rate_coefficients_from_J():
    r"""Start: :math:`\theta_t = \beta^{-1}\theta_\tau` with (C.18) and the integrals
    (C.19)-(C.22) of :math:`\nu` (C.15) and :math:`h` (C.12): the coefficients
    :math:`6J_0` and :math:`6(J_1 + J_2 + J_3)` (this checks the thesis's arithmetic; see
    :func:`rotation_rate_first_moment` for (C.18) itself). [thesis eq. C.23]"""
    return _thesis_coefficients()


@formula("C.23", "O(1) rotation coefficient, decimal", printed=lambda: "0.003",
         samples=[{}], note="7/400 = 0.0175 printed as 0.003")
def rate_leading_decimal():
    r"""Start: :math:`6J_0 = 7/400` (both (C.18) and the consistent moment agree).
    [thesis eq. C.23, second line]"""
    return _thesis_coefficients()[0]


@formula("C.23", "O(1/c0) rotation coefficient from (C.18)-(C.22), decimal",
         printed=lambda: "-0.057", samples=[{}])
def rate_correction_decimal():
    r"""Start: :math:`6(J_1 + J_2 + J_3)` as evaluated from (C.18)-(C.22) (the consistent
    coefficient is :math:`-29/4000 = -0.00725`, see (C.18)). [thesis eq. C.23]"""
    return _thesis_coefficients()[1]


def _epsilon_bound(coefficients):
    r""":math:`\epsilon` below which :math:`a_0 + a_1/c_0 > 0` (:math:`a_1 < 0`):
    :math:`c_0 > -a_1/a_0`, :math:`\epsilon = e^{-c_0/2}`."""
    a0, a1 = coefficients
    c_star = sp.solve(a0 + a1 / c0, c0)[0]
    return sp.exp(-c_star / 2)


@formula("C.23", "epsilon bound for a positive rate, from the (C.18)-(C.22) coefficients",
         printed=lambda: 2 * sp.exp(sp.Rational(107, 45) - 10 * sp.pi**2 / 21),
         samples=[{}])
def epsilon_bound_from_J():
    """Start: the coefficients of (C.23) as evaluated from (C.18)-(C.22); the rate is
    positive (:math:`\\theta = \\pm\\pi/2` stable) for :math:`c_0 > c_0^*`.
    [thesis text after C.23]"""
    return sp.simplify(_epsilon_bound(_thesis_coefficients()))


@formula("C.23", "epsilon bound from the (C.18)-(C.22) coefficients, decimal",
         printed=lambda: "0.196", samples=[{}])
def epsilon_bound_decimal():
    """Start: as above. [thesis text after C.23]"""
    return epsilon_bound_from_J()


@formula("C.23", "epsilon bound for a positive rate, consistent coefficients",
         printed=lambda: 2 * sp.exp(sp.Rational(107, 45) - 10 * sp.pi**2 / 21),
         samples=[{}],
         note="with the consistent 1/c0 coefficient -29/4000 (see C.18) the rate is positive "
              "for epsilon < exp(-29/140) = 0.813, i.e. throughout the slender regime")
def epsilon_bound_consistent():
    """Start: the coefficients :math:`(7/400, -29/4000)` of
    :func:`rotation_rate_first_moment`. [thesis text after C.23]"""
    return _epsilon_bound(consistent_coefficients())


# ----------------------------------------------------------------------------------------
# (C.24)-(C.25): axial sedimentation
# ----------------------------------------------------------------------------------------
@formula("C.24", "axial sedimentation speed U",
         printed=lambda: 2 * c0 + 2 * (2 * LN2 - 3))
def axial_speed():
    r"""Start: :math:`U^{(0)} = c_0U_0 + U_1` from (C.6)-(C.7) at :math:`\theta^{(0)} = 0`,
    with :math:`U_1 + 2\theta_1\sin\theta_0 = 2\langle\ln(1-4\zeta^2) - 1\rangle
    \cos\theta_0` (the mean of (C.7): :math:`\int T_0' = 0`). [thesis eq. C.24]"""
    mean_u1 = tangential_balance().subs({T0_s: 0, sp.log(1 - 4 * zeta**2): mean_L()})
    u0 = leading_velocities()[0]
    return sp.expand((c0 * u0 + mean_u1).subs(theta0, 0))


@formula("C.25", "axial tension T(s)", printed=lambda: ((1 - s) * sp.log(1 - s)
                                                         - s * sp.log(s)) / c0)
def axial_tension():
    r"""Start: :math:`T^{(0)} = c_0^{-1}\nu(s)\cos\theta^{(0)}` (C.13) at
    :math:`\theta^{(0)} = 0`. [thesis eq. C.25]"""
    return (nu() * sp.cos(theta0) / c0).subs(theta0, 0)
