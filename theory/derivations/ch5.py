r"""Symbolic derivations of chapter 5, sections 5.1-5.3.3 (sedimenting suspensions of weakly
flexible fibers: base state and dispersion relation) and appendix F (the divergence theorem
on the sphere of orientations).

Each function starts from what the thesis states as the starting point and derives the
printed closed form with sympy; :mod:`theory.derivations.registry` compares it with the
formula as printed and with its implementation in :mod:`theory.suspension` /
:mod:`theory.sphere`. The orientation-space calculus and the exact averages here are shared
with :mod:`theory.derivations.ch5_direct_effects` (sections 5.3.4-5.3.5).

Derived here (thesis equation numbers)
    - text of 5.1: the maximum deflection 0.004 L at beta = 1 (from 4.27 with B = r^4);
    - base state: the zero-flux solution (5.17) of (5.16), eta, the normalized (5.19);
    - operators and mean-field terms: the orientational gradient (5.9), the Fourier-space
      Stokeslet (5.21), Jeffery's rotation (5.22), its divergence (5.23), F as a
      divergence (5.27 = 5.26), the flexible drift as a flux (5.47);
    - isotropic base state: k_m (5.30), the kernel expansion (5.31), the azimuthal
      integrals (5.32), the long-wave relation (5.33), omega_0^2 and omega_m (5.34), the
      growth rate (5.35);
    - aligned base state: (5.36), the dispersion relation (5.37), sqrt(5/2) (5.38);
    - appendix F: (F.2), (F.3), (F.4) and the theorem (5.39) on generic polynomial fields;
    - general base state: the long-wave expansion (5.40), sigma(eta) (5.41), J1, J2 in
      closed form and their limits (5.42-5.43), grad Psi0 and F (5.44), the marginal
      wavenumber (5.45-5.46).

Method
    Orientation-space calculus is done in spherical coordinates with the operator (5.9)
    applied to Cartesian components, so a vector field's normal part is kept. Orientation
    integrals of polynomials in :math:`\boldsymbol p` are done exactly: the azimuthal
    average by Fourier projection, the polar average against :math:`e^{-2\eta u^2}` from
    the moments :math:`\langle u^{2j}\rangle = ((2j-1)\langle u^{2j-2}\rangle - 2E)/4\eta`
    (integration by parts), :math:`E = e^{-2\eta}/Z` with
    :math:`Z = \int_{-1}^1e^{-2\eta u^2}du` integrated by sympy (erf). Every base-state
    average is then :math:`a + bE` with a, b rational in eta (compact, fast to compare);
    :func:`closed_form` writes E out before a formula is compared. Long-wave expansions
    truncate the geometric series of the kernel
    :math:`1/(\omega_0 + \lambda_2(\boldsymbol p\cdot\boldsymbol k)
    (\boldsymbol p\cdot\hat{\boldsymbol z}))` before integrating. Delta functions at
    :math:`\theta = \pi/2` are reduced to the canonical form
    :math:`\sum_n c_n(\varphi)\,\delta^{(n)}` by the Leibniz rule that (5.68)-(5.69) state.

Errata found (the implementations in :mod:`theory.suspension` follow the derivation)
    - (5.34): the O(k^2) term of omega_0^2 is :math:`\lambda_2^2k^2/7`, without the
      printed factor :math:`\mathcal N` (only then does (5.35) follow for every N);
    - (5.40): the bracket :math:`1 - (\boldsymbol p\cdot\hat{\boldsymbol z})^2` must be
      :math:`1 - 2(\boldsymbol p\cdot\hat{\boldsymbol z})^2`;
    - (5.43): the closed form of :math:`J_2` ends with :math:`/128\eta^4`, not
      :math:`/128\eta^2`.
"""

from __future__ import annotations

import itertools
from collections.abc import Mapping, Sequence
from functools import cache
from typing import Any

import numpy as np
import sympy as sp

from theory import sedimentation, sphere
from theory import suspension as susp
from theory import suspension_averages as averages
from theory import suspension_dispersion as dispersion

from .registry import formula

__all__ = ["ORIENTATION_INTEGRANDS", "F_over_Psi0", "F_printed_526", "azimuthal_mean",
           "base_state_average", "by_parts", "closed_form", "delta_theta", "div_p",
           "eta_average", "gaussian_moment", "grad_p", "growing_root", "horizontal_wave",
           "integrate_theta_delta", "k_m_of", "kernel_series", "large_eta_limit",
           "long_wave_coefficients_of", "long_wave_growth_terms", "long_wave_relation_derived",
           "material", "moment_ratio", "oblique_wave", "omega_m_of", "on_sphere_zero",
           "printed_function", "reduce_delta", "reduce_trig", "sphere_integral", "truncate"]

# ----------------------------------------------------------------------------------------
# symbols (shared by the derived and the printed forms: the registry matches by name)
# ----------------------------------------------------------------------------------------
theta, phi, alpha = sp.symbols("theta phi alpha", real=True)
u = sp.Symbol("u", real=True)                       # u = cos(theta) = p.z
eta = sp.Symbol("eta", positive=True)
k, k_star = sp.symbols("k k_star", positive=True)
omega, omega0 = sp.symbols("omega omega0")          # complex frequencies
N, Pe, beta, A, omega_m = sp.symbols("N Pe beta A omega_m", positive=True)
lambda1, lambda2, lambda3 = sp.symbols("lambda1 lambda2 lambda3", positive=True)
c_tilde = sp.Symbol("c_tilde")                      # amplitude of the concentration wave
n_exp, r = sp.symbols("n r", positive=True)         # appendix F: v = r^n w

HALF_PI = sp.pi / 2

# ----------------------------------------------------------------------------------------
# orientation-space calculus
# ----------------------------------------------------------------------------------------
p_vec = sp.Matrix([sp.sin(theta) * sp.cos(phi), sp.sin(theta) * sp.sin(phi), sp.cos(theta)])
theta_hat = p_vec.diff(theta)
phi_hat = sp.Matrix([-sp.sin(phi), sp.cos(phi), 0])
z_hat = sp.Matrix([0, 0, 1])
x_hat = sp.Matrix([1, 0, 0])
I3 = sp.eye(3)
projector = I3 - p_vec * p_vec.T                    # I - pp


def grad_p(f: sp.Expr) -> sp.Matrix:
    r"""Orientational gradient (5.9), :math:`\hat\theta\partial_\theta f
    + \hat\varphi\,\partial_\varphi f/\sin\theta`, as a Cartesian column.

    Parameters
    ----------
    f : sympy.Expr
        A function of ``theta`` and ``phi``.

    Returns
    -------
    sympy.Matrix
        The gradient, a 3x1 Cartesian column.
    """
    return theta_hat * sp.diff(f, theta) + phi_hat * sp.diff(f, phi) / sp.sin(theta)


def div_p(w: sp.Matrix) -> sp.Expr:
    r"""Orientational divergence of a Cartesian field :math:`\boldsymbol w(\theta,\varphi)`:
    the operator (5.9) dotted into it, :math:`\hat\theta\cdot\partial_\theta\boldsymbol w
    + \hat\varphi\cdot\partial_\varphi\boldsymbol w/\sin\theta`. The derivatives of the
    basis vectors make the normal part count: ``div_p(p_vec) == 2``.

    Parameters
    ----------
    w : sympy.Matrix
        A 3x1 Cartesian field, function of ``theta`` and ``phi``.

    Returns
    -------
    sympy.Expr
        The orientational divergence.
    """
    return (theta_hat.dot(w.diff(theta)) + phi_hat.dot(w.diff(phi)) / sp.sin(theta))


def horizontal_wave() -> sp.Expr:
    """p.k for the horizontal wave k = k x_hat used from (5.25) on.

    Returns
    -------
    sympy.Expr
        k sin(theta) cos(phi).
    """
    return k * p_vec.dot(x_hat)


# Distributions concentrated at theta = pi/2: sum of h_n(theta, phi) DiracDelta^(n).
def delta_theta(n: int = 0) -> sp.Expr:
    r""":math:`\delta^{(n)}(\theta - \pi/2)`, the n-th derivative of the delta function at
    the equator.

    Parameters
    ----------
    n : int
        Order of the derivative.

    Returns
    -------
    sympy.Expr
        ``DiracDelta(theta - pi/2, n)``.
    """
    return sp.DiracDelta(theta - HALF_PI, n) if n else sp.DiracDelta(theta - HALF_PI)


def reduce_delta(expr: sp.Expr, orders: int = 3) -> tuple[sp.Expr, ...]:
    r"""Canonical coefficients :math:`(c_0, c_1, \ldots)` of ``expr`` :math:`=\sum_n
    h_n(\theta)\delta^{(n)}(\theta - \pi/2)` as :math:`\sum_m c_m\delta^{(m)}`, by the
    rule of (5.68)-(5.69), :math:`h\delta^{(n)} = \sum_j (-1)^j\binom nj
    h^{(j)}(\pi/2)\,\delta^{(n-j)}` (pair both sides with a test function).

    Parameters
    ----------
    expr : sympy.Expr
        A sum of functions of theta times ``delta_theta(n)``, ``n < orders``;
        ``ValueError`` if anything else is left.
    orders : int
        Number of delta orders kept.

    Returns
    -------
    tuple of sympy.Expr
        The coefficients :math:`(c_0, \ldots, c_{\rm orders - 1})`, functions of phi
        (see :func:`reduce_trig`).
    """
    expr = sp.expand(expr)
    parts = sp.collect(expr, [delta_theta(n) for n in range(orders)], evaluate=False)
    coefficients = [sp.Integer(0)] * orders
    for n in range(orders):
        h = parts.get(delta_theta(n), 0)
        for j in range(n + 1):
            coefficients[n - j] += ((-1) ** j * sp.binomial(n, j)
                                    * sp.diff(h, theta, j).subs(theta, HALF_PI))
    left = expr - sum(parts.get(delta_theta(n), 0) * delta_theta(n) for n in range(orders))
    if sp.expand(left) != 0:
        raise ValueError(f"not a distribution at theta = pi/2 of order < {orders}: {left}")
    return tuple(reduce_trig(c) for c in coefficients)


def reduce_trig(expr: sp.Expr, angles: Sequence[sp.Symbol] = (phi, alpha)) -> sp.Expr:
    """``expr`` expanded with sin(x)^2 replaced by 1 - cos(x)^2 for each angle x (a
    canonical form for polynomials in sin x, cos x).

    Parameters
    ----------
    expr : sympy.Expr
        A polynomial in the sines and cosines of ``angles``.
    angles : sequence of sympy.Symbol
        The angles reduced.

    Returns
    -------
    sympy.Expr
        ``expr`` with at most the first power of each sine.
    """
    expr = sp.expand(expr)
    for x in angles:
        s_, c_ = sp.sin(x), sp.cos(x)
        if expr.has(s_):
            expr = sp.expand(sp.rem(sp.Poly(expr, s_), sp.Poly(s_**2 + c_**2 - 1, s_)).as_expr())
    return expr


def integrate_theta_delta(h: sp.Expr, coefficients: Sequence[sp.Expr]) -> sp.Expr:
    r""":math:`\int_0^\pi h(\theta)\sum_n c_n\delta^{(n)}(\theta-\pi/2)\,d\theta
    = \sum_n (-1)^n c_n h^{(n)}(\pi/2)`.

    Parameters
    ----------
    h : sympy.Expr
        A function of ``theta``.
    coefficients : sequence of sympy.Expr
        The canonical coefficients :math:`c_n` (as from :func:`reduce_delta`).

    Returns
    -------
    sympy.Expr
        The integral over theta.
    """
    return sum((-1) ** n * c * sp.diff(h, theta, n).subs(theta, HALF_PI)
               for n, c in enumerate(coefficients))


# ----------------------------------------------------------------------------------------
# exact orientation integrals of polynomials in p
# ----------------------------------------------------------------------------------------
_U, _S, _C, _SP = sp.symbols("U_cos S_sin C_cos SP_sin", real=True)   # cos/sin th, cos/sin ph
_TO_POLYNOMIAL = {sp.cos(theta): _U, sp.sin(theta): _S, sp.cos(phi): _C, sp.sin(phi): _SP}


@cache
def _azimuthal_mean_of_monomial(a, b):
    r""":math:`\frac1{2\pi}\int_0^{2\pi}\cos^a\varphi\sin^b\varphi\,d\varphi`: the constant
    Fourier coefficient of :math:`((z + z^{-1})/2)^a((z - z^{-1})/2i)^b`,
    :math:`z = e^{i\varphi}`."""
    z = sp.Symbol("z")
    product = sp.expand(((z**2 + 1) / 2) ** a * ((z**2 - 1) / (2 * sp.I)) ** b)
    return sp.nsimplify(product.coeff(z, a + b))


def azimuthal_mean(expr: sp.Expr) -> sp.Expr:
    """Average over phi of ``expr`` (polynomial in cos(phi), sin(phi)); theta stays.

    Parameters
    ----------
    expr : sympy.Expr
        A polynomial in cos(phi), sin(phi) (coefficients may depend on theta).

    Returns
    -------
    sympy.Expr
        The mean over :math:`0 \\le \\varphi < 2\\pi`, expanded.
    """
    poly = sp.Poly(sp.expand(sp.expand(expr).xreplace(_TO_POLYNOMIAL)), _C, _SP)
    return sp.expand(sum(c * _azimuthal_mean_of_monomial(a, b) for (a, b), c in poly.terms()))


@cache
def gaussian_moment(j):
    r""":math:`\int_{-1}^1 e^{-2\eta u^2}u^{2j}\,du`, from :math:`j = 0` by
    :math:`-\tfrac12\partial_\eta` (differentiation under the integral sign)."""
    if j == 0:
        return sp.integrate(sp.exp(-2 * eta * u**2), (u, -1, 1))
    return sp.expand(-sp.diff(gaussian_moment(j - 1), eta) / 2)


#: :math:`E = e^{-2\eta}/Z(\eta)`, the one transcendental of every base-state average.
E_eta = sp.Symbol("E_eta", positive=True)


@cache
def moment_ratio(j):
    r""":math:`\langle u^{2j}\rangle_\eta = \int e^{-2\eta u^2}u^{2j}du / Z` in terms of
    :math:`E = e^{-2\eta}/Z`: integrating :math:`u^{2j-1}\cdot u\,e^{-2\eta u^2}` by parts,
    :math:`4\eta\langle u^{2j}\rangle = (2j-1)\langle u^{2j-2}\rangle - 2E`."""
    if j == 0:
        return sp.Integer(1)
    return sp.expand(((2 * j - 1) * moment_ratio(j - 1) - 2 * E_eta) / (4 * eta))


def closed_form(expr: sp.Expr | tuple) -> sp.Expr | tuple:
    r"""``expr`` (or a tuple of them) with :math:`E = e^{-2\eta}/Z` written out (Z from
    :func:`gaussian_moment`).

    Parameters
    ----------
    expr : sympy.Expr or tuple
        An average in terms of :data:`E_eta`, or a tuple of them.

    Returns
    -------
    sympy.Expr or tuple
        The same with :data:`E_eta` replaced by :math:`e^{-2\eta}/Z(\eta)`.
    """
    if isinstance(expr, tuple):
        return tuple(closed_form(e) for e in expr)
    return expr.subs(E_eta, sp.exp(-2 * eta) / gaussian_moment(0))


def _flat_moment(j):
    return sp.Rational(2, 2 * j + 1)                 # int_{-1}^1 u^(2j) du


def _polar_integral(expr, moment):
    """int_{-1}^1 (weight) expr du for expr polynomial in u = cos(theta), sin(theta)^2."""
    poly = sp.Poly(sp.expand(expr), _S, _U)
    total = sp.Integer(0)
    for (m, n), c in poly.terms():
        if m % 2:
            raise ValueError("odd power of sin(theta) left after the azimuthal average")
        if n % 2:
            continue                                 # odd in u: the weight is even
        # sin^m = (1 - u^2)^(m/2)
        total += c * sum(sp.binomial(m // 2, i) * (-1) ** i * moment(n // 2 + i)
                         for i in range(m // 2 + 1))
    return total


def sphere_integral(expr: sp.Expr) -> sp.Expr:
    r""":math:`\int_\Omega \mathrm{expr}\,d\boldsymbol p` (``expr`` polynomial in the
    components of :math:`\boldsymbol p`, in theta and phi).

    Parameters
    ----------
    expr : sympy.Expr
        A polynomial in the components of :math:`\boldsymbol p`.

    Returns
    -------
    sympy.Expr
        The integral over the unit sphere, exact.
    """
    return 2 * sp.pi * _polar_integral(azimuthal_mean(expr), _flat_moment)


def base_state_average(expr: sp.Expr) -> sp.Expr:
    r""":math:`\int_\Omega\Psi_0\,\mathrm{expr}\,d\boldsymbol p` with the base state (5.19),
    :math:`\Psi_0 = e^{-2\eta u^2}/2\pi Z`: the azimuthal mean averaged over u with weight
    :math:`e^{-2\eta u^2}/Z`, in terms of :data:`E_eta` (see :func:`closed_form`).

    Parameters
    ----------
    expr : sympy.Expr
        A polynomial in the components of :math:`\boldsymbol p`.

    Returns
    -------
    sympy.Expr
        The average, :math:`a + bE` with a, b rational in eta.
    """
    total = _polar_integral(azimuthal_mean(expr), moment_ratio)
    return sp.collect(sp.expand(total), E_eta)


def eta_average(f_of_u: sp.Expr, isotropic: bool = False) -> sp.Expr:
    r"""The thesis's ratio :math:`\int_{-1}^1 e^{-2\eta u^2}f(u)\,du / \int_{-1}^1
    e^{-2\eta u^2}du` (5.42) of a polynomial ``f_of_u``; ``isotropic``: at eta = 0.

    Parameters
    ----------
    f_of_u : sympy.Expr
        A polynomial in ``u`` (coefficients may depend on eta).
    isotropic : bool
        Whether the weight is that of eta = 0 (uniform).

    Returns
    -------
    sympy.Expr
        The ratio, in terms of :data:`E_eta` (a rational number when ``isotropic``).
    """
    expr = sp.expand(f_of_u).subs(u, _U)
    if isotropic:
        return _polar_integral(expr, _flat_moment) / _flat_moment(0)
    return sp.collect(sp.expand(_polar_integral(expr, moment_ratio)), E_eta)


def on_sphere_zero(expr: sp.Expr) -> bool:
    """True if ``expr`` (polynomial in cos/sin of theta and phi) vanishes identically:
    reduce it modulo sin^2 + cos^2 = 1 for both angles.

    Parameters
    ----------
    expr : sympy.Expr
        A polynomial in cos/sin of theta and phi.

    Returns
    -------
    bool
        Whether ``expr`` is identically zero on the sphere.
    """
    e = sp.expand(sp.expand(expr).xreplace(_TO_POLYNOMIAL))
    for s_, c_ in ((_S, _U), (_SP, _C)):
        e = sp.rem(sp.Poly(e, s_), sp.Poly(s_**2 + c_**2 - 1, s_)).as_expr()
    return sp.expand(e) == 0


def large_eta_limit(expr: sp.Expr, power: int = 0) -> sp.Expr:
    r""":math:`\lim_{\eta\to\infty}\eta^{-power}\,\mathrm{expr}` for an average in terms of
    :data:`E_eta`: :math:`E = e^{-2\eta}/Z \sim \sqrt{2\eta/\pi}\,e^{-2\eta}` vanishes
    faster than any power of eta, so it is dropped before the (algebraic) limit.

    Parameters
    ----------
    expr : sympy.Expr
        An average in terms of :data:`E_eta` and eta.
    power : int
        The power of eta divided out.

    Returns
    -------
    sympy.Expr
        The limit (possibly infinite).
    """
    return sp.limit(sp.cancel(expr.subs(E_eta, 0) / eta**power), eta, sp.oo)


def truncate(expr: sp.Expr, var: sp.Symbol, order: int) -> sp.Expr:
    """Terms of ``expr`` (a Laurent polynomial in ``var``) up to ``var**order``.

    Parameters
    ----------
    expr : sympy.Expr
        A Laurent polynomial in ``var`` (powers from ``var**-3``).
    var : sympy.Symbol
        The expansion variable.
    order : int
        The highest power kept.

    Returns
    -------
    sympy.Expr
        The terms of ``var**-3`` to ``var**order``.
    """
    expr = sp.expand(expr)
    return sum(expr.coeff(var, j) * var**j for j in range(-3, order + 1))


def kernel_series(order: int) -> tuple[sp.Expr, sp.Symbol]:
    r"""Geometric series of :math:`1/(\omega_0 + \lambda_2 X)` in X to :math:`X^{order}`.

    Parameters
    ----------
    order : int
        The highest power of X kept.

    Returns
    -------
    series : sympy.Expr
        The truncated series.
    X : sympy.Symbol
        Its variable.
    """
    X = sp.Symbol("X")
    return sp.series(1 / (omega0 + lambda2 * X), X, 0, order + 1).removeO(), X


# ----------------------------------------------------------------------------------------
# the orientation functions as the thesis defines them (5.42, 5.43, 5.59-5.60, 5.63-5.64)
# ----------------------------------------------------------------------------------------
ORIENTATION_INTEGRANDS = {
    "J1": (1 - u**2) * (1 - 2 * u**2),
    "J2": u**2 * (1 - u**2) ** 2 * (1 - 2 * u**2),
    "K1": u**2 * (1 - u**2) * (4 * eta * (1 - u**2) + 3),
    "K2": u**2 * (1 - u**2) ** 2 * (4 * eta * (1 - u**2) + 3),
    "L1": (-(24 * eta + 12) * u**2 * (1 - u**2) + (4 * eta + 3) * (1 + u**2)
           - 4 * eta * (u**2 + u**4) + 32 * eta * (1 - u**2) * u**4),
    "L2": (-(156 * eta + 90) * u**4 * (1 - u**2) ** 2
           + 10 * (4 * eta + 3) * (u**4 * (1 - u**2) + sp.Rational(3, 4) * u**2 * (1 - u**2) ** 2)
           - 40 * eta * ((1 - u**2) * u**6 + sp.Rational(3, 4) * (1 - u**2) ** 2 * u**4)
           + 192 * eta * (1 - u**2) ** 2 * u**6),
}


@cache
def printed_function(name):
    """J1, J2, K1, K2, L1 or L2 as printed: the defining ratio of integrals, evaluated
    (in terms of :data:`E_eta`)."""
    return eta_average(ORIENTATION_INTEGRANDS[name])


# ----------------------------------------------------------------------------------------
# sample points
# ----------------------------------------------------------------------------------------
def material(epsilon: str | float | sp.Expr = "1/100", N_value: str | float | sp.Expr = 1,
             **extra: str | float | sp.Expr) -> dict[str, sp.Expr]:
    """Exact geometric constants (5.1-5.2, 5.12) and the scales (5.30, 5.34) for a sample.

    Parameters
    ----------
    epsilon : str, float or sympy.Expr
        The aspect ratio (read exactly, ``nsimplify``).
    N_value : str, float or sympy.Expr
        The effective volume fraction :math:`\\mathcal N`.
    **extra : str, float or sympy.Expr
        Further sample values, by symbol name.

    Returns
    -------
    dict
        ``{symbol name: exact value}``: epsilon, N, lambda1-3, A, omega_m, k_m and
        ``extra``.
    """
    epsilon = sp.nsimplify(epsilon)
    c = sp.log(1 / epsilon**2)
    lam2 = c - 3
    out = {"epsilon": epsilon, "N": sp.nsimplify(N_value), "lambda1": c + 1, "lambda2": lam2,
           "lambda3": 12 * (c - 1), "A": 3 * (c - sp.Rational(7, 2)) / 80,
           "omega_m": sp.sqrt(sp.nsimplify(N_value) * lam2 / 5),
           "k_m": sp.sqrt(3 * sp.nsimplify(N_value) / lam2)}
    out.update({key: sp.nsimplify(v) for key, v in extra.items()})
    return out


ETA_SAMPLES = [{"eta": "7/10"}, {"eta": "5/2"}]
OMEGA_SAMPLES = [{"eta": "7/10", "k": "1/3", "omega0": sp.I * sp.Rational(5, 4), "N": "2/3",
                  "lambda1": "31/3", "lambda2": "23/3", "lambda3": "300"},
                 {"eta": "5/2", "k": "1/5", "omega0": sp.Rational(1, 2) + 2 * sp.I, "N": "3",
                  "lambda1": "11", "lambda2": "7", "lambda3": "96"}]


def omega_m_of(p: Mapping[str, Any]) -> float:
    """The growth-rate scale omega_m of (5.34) at a sample, from the implementation.

    Parameters
    ----------
    p : mapping
        A sample with ``"epsilon"`` and ``"N"``.

    Returns
    -------
    float
        omega_m (:func:`theory.suspension.isotropic_scales`).
    """
    return susp.isotropic_scales(p["epsilon"], p["N"])[0]


def k_m_of(p: Mapping[str, Any]) -> float:
    """The wavenumber scale k_m of (5.30) at a sample, from the implementation.

    Parameters
    ----------
    p : mapping
        A sample with ``"epsilon"`` and ``"N"``.

    Returns
    -------
    float
        k_m (:func:`theory.suspension.isotropic_scales`).
    """
    return susp.isotropic_scales(p["epsilon"], p["N"])[1]


# ========================================================================================
# 5.1  the micromechanical model
# ========================================================================================
@formula("5.2 (text)", "maximum deflection L/(256 beta) at beta = 1", printed=lambda: "0.004",
         samples=[{}],
         implementation=lambda p: sedimentation.terminal_max_deflection(1.0, "uniform-material"))
def maximum_deflection():
    r"""Terminal deflection of a spheroidal fiber of uniform material at beta = 1 [thesis
    text after eq. 5.2]: solve (4.27)-(4.28), :math:`B h_{ss} = s^2(1-s)^2/2`,
    :math:`h(1/2) = h_s(1/2) = 0`, with :math:`B = r^4`, :math:`r = 2\sqrt{s(1-s)}`, and
    take the largest :math:`h/\beta` on [0, 1]."""
    s = sp.Symbol("s", real=True)
    h = sp.Function("h")
    B = (2 * sp.sqrt(s * (1 - s))) ** 4
    ode = sp.Eq(h(s).diff(s, 2), sp.cancel(s**2 * (1 - s) ** 2 / 2 / B))
    mid = sp.Rational(1, 2)
    shape = sp.dsolve(ode, h(s), ics={h(mid): 0, h(s).diff(s).subs(s, mid): 0}).rhs
    beta_value = 1
    return sp.maximum(shape, s, sp.Interval(0, 1)) / beta_value


# ========================================================================================
# 5.2  the base state
# ========================================================================================
F_G, L_fiber, mu, k_B, T, kappa, m0 = sp.symbols("F_G L mu k_B T kappa m_0", positive=True)


@formula("5.17", "base-state orientation distribution (zero-flux solution of 5.16)",
         printed=lambda: m0 * sp.exp(-A * F_G**2 * L_fiber**3 / (4 * k_B * T * lambda3 * kappa)
                                     * sp.cos(2 * theta)),
         samples=[{"A": "1/7", "F_G": "3/2", "L": "2", "k_B": "1/3", "T": "5", "lambda3": "40",
                   "kappa": "7/10", "m_0": "1/9", "theta": "6/7", "mu": "1"}])
def base_state_unnormalized():
    r"""Steady axisymmetric solution of (5.16), :math:`\nabla_p\cdot(\dot{\boldsymbol p}_s
    \Psi_0) = d\nabla_p^2\Psi_0` [thesis eq. 5.17], with :math:`\dot{\boldsymbol p}_s`
    (5.2) and :math:`d` (5.12), :math:`\beta = \kappa/F_GL^2` (ch. 4, :math:`\kappa =
    \pi Ea^4/4`). For :math:`\Psi_0(\theta)` the equation is
    :math:`(\sin\theta\,J)' = 0` with the flux :math:`J = \dot p_s\Psi_0 - d\Psi_0'`;
    :math:`\sin\theta\,J` vanishes at the pole, so :math:`J = 0`. The constant is fixed by
    :math:`\Psi_0(\pi/4) = m_0` (where :math:`\cos2\theta = 0`)."""
    beta_kappa = kappa / (F_G * L_fiber**2)
    pdot = F_G / (8 * sp.pi * mu * L_fiber**2) * A / (2 * beta_kappa) * sp.sin(2 * theta)
    d = k_B * T * lambda3 / (8 * sp.pi * mu * L_fiber**3)
    Psi = sp.Function("Psi0")
    flux = pdot * Psi(theta) - d * Psi(theta).diff(theta)
    solution = sp.dsolve(sp.Eq(flux, 0), Psi(theta), ics={Psi(sp.pi / 4): m0}).rhs
    # the zero-flux solution satisfies the full equation (5.16)
    residual = (sp.diff(sp.sin(theta) * (pdot * solution - d * solution.diff(theta)), theta)
                / sp.sin(theta))
    assert sp.simplify(residual) == 0
    return solution


def _exponent_coefficient():
    """The coefficient X of Psi0 = m0 exp(-X cos 2 theta) in (5.17), in Pe and beta."""
    Psi = base_state_unnormalized()
    X = sp.simplify(sp.diff(sp.log(Psi / m0), theta) / (2 * sp.sin(2 * theta)))
    # Pe = F_G L / k_B T (5.18), beta = kappa / F_G L^2 (ch. 4)
    return sp.simplify(X.subs({k_B: F_G * L_fiber / (Pe * T), kappa: beta * F_G * L_fiber**2}))


@formula("5.19", "anisotropy parameter eta",
         printed=lambda: A * Pe / (4 * lambda3 * beta),
         samples=[material(Pe=1000, beta=10), material("1/50", Pe=37, beta="1/3")],
         implementation=lambda p: susp.anisotropy_parameter(p["Pe"], p["beta"], p["epsilon"]))
def anisotropy_parameter():
    r"""The coefficient of :math:`-\cos2\theta` in the exponent of (5.17) with
    :math:`Pe = F_GL/k_BT` (5.18) and :math:`\beta = \kappa/F_GL^2` [thesis eq. 5.19]."""
    return _exponent_coefficient()


@formula("5.19", "normalized base state",
         printed=lambda: (sp.exp(-2 * eta * sp.cos(theta) ** 2)
                          / (2 * sp.pi * sp.Integral(sp.exp(-2 * eta * u**2), (u, -1, 1)))),
         samples=[{"theta": "6/7", "eta": "7/10"}, {"theta": "2", "eta": "13/4"}],
         implementation=lambda p: susp.base_state(p["theta"], p["eta"]), simplify=False)
def normalized_base_state():
    r""":math:`\Psi_0 = m_0e^{-\eta\cos2\theta}` (5.17 with 5.19's eta) normalized by
    :math:`\int_\Omega\Psi_0\,d\boldsymbol p = 2\pi\int_0^\pi\Psi_0\sin\theta\,d\theta = 1`,
    integrated in :math:`u = \cos\theta` (:math:`\cos2\theta = 2u^2 - 1`) [thesis eq. 5.19]."""
    Psi = base_state_unnormalized().subs({k_B: F_G * L_fiber / (Pe * T),
                                          kappa: beta * F_G * L_fiber**2})
    Psi = sp.simplify(Psi.subs(Pe, sp.solve(sp.Eq(_exponent_coefficient(), eta), Pe)[0]))
    # integrand in u (sin(theta) d theta = -du), constant factors pulled out of the exp
    in_u = sp.expand(sp.expand_trig(Psi).subs(sp.cos(theta), u), power_exp=True)
    total = 2 * sp.pi * sp.integrate(in_u, (u, -1, 1))
    m0_value = sp.solve(sp.Eq(total, 1), m0)[0]
    return Psi.subs(m0, m0_value)


@formula("5.19", "normalization integral Z",
         printed=lambda: sp.Integral(sp.exp(-2 * eta * u**2), (u, -1, 1)),
         samples=ETA_SAMPLES + [{"eta": "1/1000"}],
         implementation=lambda p: susp.base_state_normalization(p["eta"]), simplify=False)
def normalization_integral():
    r""":math:`Z(\eta) = \int_{-1}^1e^{-2\eta u^2}du` in closed form (the denominator of
    5.19), :math:`\sqrt{\pi/2\eta}\,\mathrm{erf}\sqrt{2\eta}` [thesis eq. 5.19]."""
    return gaussian_moment(0)


# ========================================================================================
# 5.3.1  the eigenvalue problem
# ========================================================================================
def _monomials(degree):
    x = sp.symbols("x1 x2 x3", real=True)
    return x, [sp.Mul(*c) for d in range(degree + 1)
               for c in itertools.combinations_with_replacement(x, d)]


ANGLE_SAMPLES = [{"theta": "7/10", "phi": "11/5"}, {"theta": "2", "phi": "1/3"}]


@formula("5.9", "orientational gradient (I - pp).d/dp in spherical coordinates",
         printed=lambda: tuple(
             grad_p(m.subs(dict(zip(_monomials(2)[0], p_vec, strict=True))))
             for m in _monomials(2)[1]),
         samples=ANGLE_SAMPLES, simplify=False)
def orientational_gradient():
    r""":math:`(\boldsymbol I - \boldsymbol{pp})\cdot\partial f/\partial\boldsymbol p` for
    every monomial f of degree <= 2 of the Cartesian components (so, by linearity, for
    every such polynomial), evaluated on the sphere [thesis eq. 5.9]; printed: the
    spherical form :math:`\hat\theta\partial_\theta + \hat\varphi\partial_\varphi/\sin\theta`."""
    x, monomials = _monomials(2)
    on_sphere = dict(zip(x, p_vec, strict=True))
    return tuple(projector * sp.Matrix([sp.diff(m, xi) for xi in x]).subs(on_sphere)
                 for m in monomials)


n_density = sp.Symbol("n", positive=True)
kx, ky, kz, Fx, Fy, Fz = sp.symbols("k_x k_y k_z F_x F_y F_z", real=True)


def _stokeslet(k_vec, force):
    """(n / mu k^2) (I - k k / k^2) . F c (5.21 as printed)."""
    k2 = k_vec.dot(k_vec)
    return n_density / (mu * k2) * (I3 - k_vec * k_vec.T / k2) * force * c_tilde


@formula("5.21", "Fourier-space disturbance velocity (Hasimoto)",
         printed=lambda: _stokeslet(sp.Matrix([kx, ky, kz]), sp.Matrix([Fx, Fy, Fz])))
def disturbance_velocity():
    r"""Fourier transform of the forced Stokes equations (5.13) for the perturbation
    :math:`c' = \tilde c\,e^{i\boldsymbol k\cdot\boldsymbol x}`:
    :math:`\mu k^2\tilde{\boldsymbol u} + i\boldsymbol k\tilde q = n\boldsymbol F_G\tilde c`,
    :math:`\boldsymbol k\cdot\tilde{\boldsymbol u} = 0`, solved [thesis eq. 5.21]."""
    k_vec, force = sp.Matrix([kx, ky, kz]), sp.Matrix([Fx, Fy, Fz])
    u_t = sp.Matrix(sp.symbols("u1:4"))
    q_t = sp.Symbol("q")
    equations = list(mu * k_vec.dot(k_vec) * u_t + sp.I * k_vec * q_t
                     - n_density * force * c_tilde) + [k_vec.dot(u_t)]
    solution = sp.solve(equations, list(u_t) + [q_t], dict=True)[0]
    return u_t.subs(solution)


def _printed_522():
    p, k_vec = sp.Matrix(sp.symbols("p1:4")), sp.Matrix([kx, ky, kz])
    k2 = k_vec.dot(k_vec)
    return (sp.I * n_density / (mu * k2) * p.dot(k_vec) * (I3 - p * p.T)
            * (I3 - k_vec * k_vec.T / k2) * sp.Matrix([Fx, Fy, Fz]) * c_tilde)


def _jeffery_rotation(p, k_vec, velocity):
    """(I - pp) . (E + W) . p with grad u = i u k^T (5.5 with gamma = 1)."""
    G = sp.I * velocity * k_vec.T                   # (grad u)_ij = du_i/dx_j
    E, W = (G + G.T) / 2, (G - G.T) / 2
    return (sp.eye(3) - p * p.T) * (E + W) * p


@formula("5.22", "Fourier-space rotation rate from Jeffery's equation",
         printed=_printed_522,
         samples=[{"p1": "1/3", "p2": "-2/3", "p3": "2/3", "k_x": "3/2", "k_y": "-1/2",
                   "k_z": "2", "F_x": "1/5", "F_y": "-3", "F_z": "7/4", "n": "2", "mu": "1/3",
                   "c_tilde": "5/7"},
                  {"p1": "0.6", "p2": "0", "p3": "0.8", "k_x": "1", "k_y": "2", "k_z": "-1/3",
                   "F_x": "0", "F_y": "1/2", "F_z": "-5", "n": "3/2", "mu": "2",
                   "c_tilde": "-1/3"}],
         simplify=False)
def disturbance_rotation():
    r"""Jeffery's equation (5.5) with :math:`\gamma = 1` for the mode (5.21):
    :math:`\mathcal E + \mathcal W = \nabla_x\boldsymbol u`, with
    :math:`(\nabla_x\boldsymbol u)_{ij} = ik_j\tilde u_i` [thesis eq. 5.22]."""
    k_vec = sp.Matrix([kx, ky, kz])
    return _jeffery_rotation(sp.Matrix(sp.symbols("p1:4")), k_vec, disturbance_velocity())


def oblique_wave() -> tuple[sp.Matrix, sp.Matrix]:
    """k = k (sin alpha, 0, cos alpha) and F_G = -F_G z_hat.

    Returns
    -------
    k_vec : sympy.Matrix
        The wave vector, a 3x1 column.
    force : sympy.Matrix
        The gravitational force, a 3x1 column.
    """
    return k * sp.Matrix([sp.sin(alpha), 0, sp.cos(alpha)]), -F_G * z_hat


@formula("5.23", "orientational divergence of the rotation rate",
         printed=lambda: (-3 * sp.I * n_density / (mu * k**2) * p_vec.dot(oblique_wave()[0])
                          * p_vec.dot((I3 - oblique_wave()[0] * oblique_wave()[0].T / k**2)
                                      * oblique_wave()[1]) * c_tilde),
         samples=[{**a, "alpha": al, "k": "3/2", "n": "2", "mu": "1/3", "F_G": "5/4",
                   "c_tilde": "7/5"} for a, al in zip(ANGLE_SAMPLES, ["1/3", "5/2"],
                                                      strict=True)],
         simplify=False)
def rotation_divergence():
    r""":math:`\nabla_p\cdot\tilde{\dot{\boldsymbol p}}` of (5.22) for a wave
    :math:`\boldsymbol k = k(\sin\alpha, 0, \cos\alpha)` and :math:`\boldsymbol F_G =
    -F_G\hat{\boldsymbol z}`, with the operator (5.9) [thesis eq. 5.23]."""
    k_vec, force = oblique_wave()
    rate = sp.I * n_density / (mu * k**2) * p_vec.dot(k_vec) * projector * (
        I3 - k_vec * k_vec.T / k**2) * force * c_tilde
    return div_p(rate)


Psi0_fn = sp.Function("Psi0")


def F_printed_526(Psi: sp.Expr, k_vec: sp.Matrix | None = None,
                  b: sp.Matrix | None = None) -> sp.Expr:
    r"""The bracket of (5.26) (or, with ``b`` = (I - kk).z, of 5.24) times N / k^2.

    Parameters
    ----------
    Psi : sympy.Expr
        The base state, a function of theta (and phi).
    k_vec : sympy.Matrix, optional
        The wave vector; the horizontal ``k x_hat`` when None.
    b : sympy.Matrix, optional
        The vector dotted into; ``z_hat`` when None.

    Returns
    -------
    sympy.Expr
        F as printed in (5.26).
    """
    k_vec = k * x_hat if k_vec is None else k_vec
    b = z_hat if b is None else b
    pk = p_vec.dot(k_vec)
    return N / k**2 * (3 * Psi * pk * p_vec.dot(b) - pk * grad_p(Psi).dot(projector * b))


@formula("5.27", "F as an orientational divergence (equal to 5.26)",
         printed=lambda: F_printed_526(Psi0_fn(theta)))
def F_divergence_form():
    r""":math:`-\frac{\mathcal N}{k^2}\nabla_p\cdot[\Psi_0(\boldsymbol p\cdot\boldsymbol k)
    (\boldsymbol I - \boldsymbol{pp})\cdot\hat{\boldsymbol z}]` for an arbitrary
    axisymmetric :math:`\Psi_0(\theta)` and a horizontal wave [thesis eq. 5.27]; printed:
    the form (5.26)."""
    W = Psi0_fn(theta) * horizontal_wave() * projector * z_hat
    return -N / k**2 * div_p(W)


@formula("5.47", "the flexible drift as a flux at fixed eta",
         printed=lambda: -lambda3 / Pe * div_p(
             grad_p(sp.Function("psi")(theta, phi))
             - 2 * eta * sp.Function("psi")(theta, phi) * sp.sin(2 * theta) * theta_hat))
def flexible_drift_flux():
    r"""The flexibility and diffusion terms of (5.25), :math:`A\beta^{-1}(3\cos^2\theta - 1)
    \tilde\psi + \frac A2\beta^{-1}\sin2\theta\,\partial_\theta\tilde\psi
    - \lambda_3Pe^{-1}\nabla_p^2\tilde\psi`, with :math:`\beta^{-1} = (4\lambda_3\eta/A)
    Pe^{-1}` (5.19) [thesis eq. 5.47]."""
    psi = sp.Function("psi")(theta, phi)
    terms = (A / beta * (3 * sp.cos(theta) ** 2 - 1) * psi
             + A / (2 * beta) * sp.sin(2 * theta) * psi.diff(theta)
             - lambda3 / Pe * div_p(grad_p(psi)))
    return sp.expand(terms.subs(beta, A * Pe / (4 * lambda3 * eta)))


# ========================================================================================
# 5.3.3  the isotropic base state
# ========================================================================================
@formula("5.30", "zero-growth-rate wavenumber k_m (isotropic)",
         printed=lambda: sp.sqrt(3 * N / lambda2),
         samples=[material(), material("1/30", 3)],
         implementation=lambda p: k_m_of(p))
def isotropic_marginal_wavenumber():
    r"""Set :math:`\omega_0 = 0` in (5.30), :math:`\frac{3\mathcal N}{4\pi k^2}\int_\Omega
    \frac{(\boldsymbol p\cdot\boldsymbol k)(\boldsymbol p\cdot\hat z)}{\omega_0 + \lambda_2
    (\boldsymbol p\cdot\boldsymbol k)(\boldsymbol p\cdot\hat z)}d\boldsymbol p = 1`, and
    solve for k [thesis eq. 5.30]."""
    X = horizontal_wave() * sp.cos(theta)
    integrand = (X / (omega0 + lambda2 * X)).subs(omega0, 0)
    lhs = 3 * N / (4 * sp.pi * k**2) * sphere_integral(integrand)
    return sp.solve(sp.Eq(lhs, 1), k)[0]


@formula("5.31", "long-wave expansion of the kernel (times omega_0)",
         printed=lambda: (1 - lambda2 / omega0 * sp.Symbol("X") + lambda2**2 / omega0**2
                          * sp.Symbol("X") ** 2 - lambda2**3 / omega0**3 * sp.Symbol("X") ** 3))
def kernel_expansion():
    r""":math:`\omega_0/(\omega_0 + \lambda_2X)`, :math:`X = (\boldsymbol p\cdot\boldsymbol k)
    (\boldsymbol p\cdot\hat z) = O(k)`, to :math:`O(X^3)` (error :math:`O(k^4)`)
    [thesis eq. 5.31]."""
    series, X = kernel_series(3)
    return sp.expand(omega0 * series)


@formula("5.32a", "azimuthal integral of (p.k_hat)^2",
         printed=lambda: sp.pi * sp.sin(theta) ** 2)
def azimuthal_integral_2():
    r""":math:`\int_0^{2\pi}(\boldsymbol p\cdot\hat{\boldsymbol k})^2d\varphi`,
    :math:`\boldsymbol p\cdot\hat{\boldsymbol k} = \sin\theta\cos\varphi` [thesis eq. 5.32a]."""
    return sp.integrate((sp.sin(theta) * sp.cos(phi)) ** 2, (phi, 0, 2 * sp.pi))


@formula("5.32b", "azimuthal integral of (p.k_hat)^4",
         printed=lambda: 3 * sp.pi / 4 * sp.sin(theta) ** 4)
def azimuthal_integral_4():
    r""":math:`\int_0^{2\pi}(\boldsymbol p\cdot\hat{\boldsymbol k})^4d\varphi`
    [thesis eq. 5.32b]."""
    return sp.integrate((sp.sin(theta) * sp.cos(phi)) ** 4, (phi, 0, 2 * sp.pi))


@formula("5.32c", "azimuthal integrals of odd powers (2m + 1 = 1, 3, 5, 7)",
         printed=lambda: (0, 0, 0, 0))
def azimuthal_integral_odd():
    r""":math:`\int_0^{2\pi}(\boldsymbol p\cdot\hat{\boldsymbol k})^{2m+1}d\varphi` for
    m = 0..3 [thesis eq. 5.32c]."""
    return tuple(sp.integrate((sp.sin(theta) * sp.cos(phi)) ** (2 * m + 1), (phi, 0, 2 * sp.pi))
                 for m in range(4))


@cache
def _isotropic_long_wave_relation():
    r""":math:`\omega_0^2\times` the left side of (5.30) with the kernel (5.31)."""
    series, X = kernel_series(3)
    X_value = horizontal_wave() * sp.cos(theta)
    integrand = X_value * series.subs(X, X_value)
    lhs = 3 * N / (4 * sp.pi * k**2) * sphere_integral(integrand)
    return sp.expand(omega0**2 * truncate(lhs, k, 2))


@formula("5.33", "long-wave relation for omega_0^2 (isotropic)",
         printed=lambda: (-3 * N * lambda2 / 4 * sp.Integral(u**2 * (1 - u**2), (u, -1, 1)).doit()
                          - 9 * N * lambda2**3 * k**2 / (16 * omega0**2)
                          * sp.Integral(u**4 * (1 - u**2) ** 2, (u, -1, 1)).doit()))
def isotropic_long_wave_relation():
    r"""(5.30) expanded with (5.31) and integrated over orientations; since (5.30) reads
    LHS = 1, :math:`\omega_0^2 = \omega_0^2\,\mathrm{LHS}` [thesis eq. 5.33]."""
    return _isotropic_long_wave_relation()


def _solve_long_wave(relation):
    r"""Solve :math:`W = a + b k^2/W` (:math:`W = \omega_0^2`) to O(k^2): the root that
    tends to a as k -> 0, expanded."""
    a = relation.coeff(k, 0)
    b = sp.expand(relation.coeff(k, 2) * omega0**2)
    W = sp.Symbol("W")
    roots = sp.solve(sp.Eq(W, a + b * k**2 / W), W)
    root = next(x for x in roots if sp.simplify(x.subs(k, 0) - a) == 0)
    return sp.series(root, k, 0, 3).removeO()


@formula("5.34", "omega_0^2 to O(k^2) (isotropic)",
         printed=lambda: -N * lambda2 / 5 + N * lambda2**2 * k**2 / 7,
         samples=[{"N": "1/3", "lambda2": "23/3", "k": "1/4"}, {"N": "5/2", "lambda2": "7",
                                                                "k": "2/3"}],
         note="stray factor N in the O(k^2) term: it is lambda2^2 k^2/7 (N cancels between "
              "5.33 and omega_0^2 = -N lambda2/5); as printed 5.35 holds only for N = 1")
def isotropic_omega0_squared():
    r"""(5.33) solved for :math:`\omega_0^2` to O(k^2) [thesis eq. 5.34]."""
    return sp.expand(_solve_long_wave(_isotropic_long_wave_relation()))


@formula("5.34", "zero-wavenumber growth rate omega_m (isotropic)",
         printed=lambda: sp.sqrt(N * lambda2 / 5),
         samples=[material(), material("1/30", 3)],
         implementation=lambda p: omega_m_of(p))
def isotropic_omega_m():
    r""":math:`\omega_0 = \pm i\omega_m` at k = 0 of (5.34): :math:`\omega_m =
    \sqrt{-\omega_0^2(0)}` [thesis eq. 5.34]."""
    return sp.sqrt(-isotropic_omega0_squared().subs(k, 0))


def _sigma_series(omega0_squared):
    r""":math:`\sigma = \mathrm{Im}\,\omega_0/\omega_m = \sqrt{-\omega_0^2}/\omega_m` with
    :math:`k = k^*k_m`, to O(k*^2) (omega_m, k_m from 5.34, 5.30)."""
    scaled = (-omega0_squared).subs(k, k_star * isotropic_marginal_wavenumber())
    sigma = sp.sqrt(scaled) / isotropic_omega_m()
    return sp.expand(sp.series(sigma, k_star, 0, 3).removeO())


@formula("5.35", "isotropic long-wave growth rate",
         printed=lambda: 1 - sp.Rational(15, 14) * k_star**2,
         samples=[{"k_star": "1/5"}, {"k_star": "7/10"}],
         implementation=lambda p: dispersion.long_wave_expansion(p["k_star"], 0.0))
def isotropic_growth_rate():
    r""":math:`\sigma = \sqrt{-\omega_0^2}/\omega_m` from (5.33) solved to O(k^2), in
    :math:`k^* = k/k_m` [thesis eq. 5.35]."""
    return _sigma_series(isotropic_omega0_squared())


# ========================================================================================
# 5.3.3  the perfectly aligned base state
# ========================================================================================
@formula("5.36", "(I - pp).z . theta_hat", printed=lambda: -sp.sin(theta))
def delta_gradient_projection():
    r""":math:`(\boldsymbol I - \boldsymbol{pp})\cdot\hat z\cdot\hat\theta`, the factor of
    :math:`\delta'` in :math:`(\boldsymbol I - \boldsymbol{pp})\cdot\hat z\cdot\nabla_p\delta
    = (\ldots)\cdot\hat\theta\,\delta'` [thesis eq. 5.36]."""
    return sp.simplify((projector * z_hat).dot(theta_hat))


def _D_horizontal():
    return omega0 + lambda2 * horizontal_wave() * sp.cos(theta)


@formula("5.37", "aligned dispersion relation, integrated over theta",
         printed=lambda: sp.integrate(k * sp.sin(theta) ** 3 * sp.cos(phi) * delta_theta(1)
                                      / _D_horizontal(), (theta, 0, sp.pi)))
def aligned_dispersion_theta():
    r"""(5.29) with :math:`\Psi_0 = \delta(\theta - \pi/2)/2\pi` in (5.26), multiplied by
    :math:`2\pi k^2/\mathcal N`; both sides integrated over theta (sympy's delta
    calculus), leaving the phi integrand [thesis eq. 5.37]."""
    F = F_printed_526(delta_theta(0) / (2 * sp.pi))
    integrand = 2 * sp.pi * k**2 / N * F * sp.sin(theta) / _D_horizontal()
    return sp.simplify(sp.integrate(sp.expand(integrand), (theta, 0, sp.pi)))


def growing_root(roots: Sequence[sp.Expr], subs: Mapping[sp.Symbol, Any]) -> sp.Expr:
    """The root with the largest imaginary part at a generic parameter point ``subs``.

    Parameters
    ----------
    roots : sequence of sympy.Expr
        Candidate roots (complex frequencies).
    subs : mapping
        ``{symbol: value}`` making every root a number.

    Returns
    -------
    sympy.Expr
        The growing root (symbolic).
    """
    return max(roots, key=lambda x: complex(x.subs(subs)).imag)


@formula("5.38", "aligned complex frequency omega_0",
         printed=lambda: sp.I * sp.sqrt(N * lambda2 / 2))
def aligned_frequency():
    r""":math:`\int_0^{2\pi}(\ldots)d\varphi = 2\pi k^2/\mathcal N` from (5.37), solved for
    the growing :math:`\omega_0` [thesis eq. 5.38]."""
    lhs = sp.integrate(aligned_dispersion_theta(), (phi, 0, 2 * sp.pi))
    roots = sp.solve(sp.Eq(lhs, 2 * sp.pi * k**2 / N), omega0)
    return growing_root(roots, {N: 1, lambda2: 1, k: 1})


@formula("5.38", "aligned growth rate over omega_m",
         printed=lambda: sp.sqrt(sp.Rational(5, 2)), samples=[{}],
         implementation=lambda p: dispersion.ALIGNED_GROWTH_RATE)
def aligned_growth_ratio():
    r""":math:`\mathrm{Im}\,\omega_0/\omega_m` with (5.38) and (5.34) [thesis eq. 5.38]."""
    return sp.simplify(sp.im(aligned_frequency()) / isotropic_omega_m())


# ========================================================================================
# appendix F  the divergence theorem on the sphere
# ========================================================================================
def _generic_field(degree=2):
    r"""A generic polynomial field :math:`\boldsymbol w(\boldsymbol x) = \sum_b a_b
    \boldsymbol w_b` over the basis fields :math:`\hat{\boldsymbol e}_i x^ay^bz^c` of total
    degree <= ``degree``, with symbolic coefficients :math:`a_b` (normal parts included)."""
    x, monomials = _monomials(degree)
    fields = [sp.Matrix([m if j == i else 0 for j in range(3)])
              for m in monomials for i in range(3)]
    a = sp.symbols(f"a0:{len(fields)}", real=True)
    return x, a, sum((ab * wb for ab, wb in zip(a, fields, strict=True)), sp.zeros(3, 1))


def _on_sphere(w, x):
    return w.subs(dict(zip(x, p_vec, strict=True)))


#: coefficient values of the generic field at two sample points (arbitrary rationals)
FIELD_SAMPLES = [{f"a{i}": sp.Rational((-1) ** i * (i % 7 + 1), i % 5 + 2) for i in range(30)},
                 {f"a{i}": sp.Rational(i * i % 11 - 5, 3) for i in range(30)}]


def _basis_fields(degree=2):
    """The basis fields e_i x^a y^b z^c of total degree <= ``degree`` (as columns)."""
    x, a, w = _generic_field(degree)
    return x, [w.diff(ab) for ab in a]


def _printed_F2():
    x, fields = _basis_fields()
    return tuple(n_exp * r ** (n_exp - 1) * p_vec.dot(_on_sphere(w, x))
                 + r ** (n_exp - 1) * div_p(_on_sphere(w, x)) for w in fields)


@formula("F.2", "divergence of v = r^n w(p) in radial and orientational parts",
         printed=_printed_F2,
         samples=[{**a, "r": rv, "n": nv} for a, rv, nv in
                  zip(ANGLE_SAMPLES, ["2/3", "3/2"], ["1", "5/2"], strict=True)],
         simplify=False)
def radial_divergence():
    r"""Cartesian :math:`\nabla\cdot\boldsymbol v` of :math:`\boldsymbol v(\boldsymbol x) =
    r^n\boldsymbol w(\boldsymbol x/r)` at :math:`\boldsymbol x = r\boldsymbol p`, for each
    basis field of degree <= 2 (so, by linearity, for every such polynomial field)
    [thesis eq. F.2]; printed: :math:`nr^{n-1}\boldsymbol p\cdot\boldsymbol w
    + r^{n-1}\nabla_p\cdot\boldsymbol w`."""
    x, fields = _basis_fields()
    radius = sp.sqrt(sum(xi**2 for xi in x))
    out = []
    for w in fields:
        v = radius**n_exp * w.subs({xi: xi / radius for xi in x}, simultaneous=True)
        divergence = sum(sp.diff(v[i], x[i]) for i in range(3))
        out.append(divergence.subs(dict(zip(x, r * p_vec, strict=True))))
    return tuple(out)


@formula("F.3", "radial integrals (coefficients of p.w and div_p w)",
         printed=lambda: (n_exp / (n_exp + 2), 1 / (n_exp + 2)))
def radial_integrals():
    r"""(F.2) integrated over the unit ball, :math:`dV = r^2dr\,d\boldsymbol p`: the
    coefficients of :math:`\int_\Omega\boldsymbol p\cdot\boldsymbol w` and
    :math:`\int_\Omega\nabla_p\cdot\boldsymbol w` (:math:`n \ge 1`) [thesis eq. F.3]."""
    radial = sp.integrate(r ** (n_exp - 1) * r**2, (r, 0, 1))
    return (n_exp * radial, radial)


P_int, D_int = sp.symbols("int_p_dot_w int_div_p_w")


@formula("F.4", "divergence theorem in orientation space", printed=lambda: 2 * P_int)
def divergence_theorem():
    r"""Gauss (F.1), :math:`\int_V\nabla\cdot\boldsymbol v\,dV = \int_\Omega\boldsymbol p\cdot
    \boldsymbol v\,d\boldsymbol p`, with (F.3) on the left and
    :math:`\boldsymbol v = \boldsymbol w` on :math:`\Omega`, solved for
    :math:`\int_\Omega\nabla_p\cdot\boldsymbol w\,d\boldsymbol p` [thesis eq. F.4]."""
    a, b = radial_integrals()
    return sp.solve(sp.Eq(a * P_int + b * D_int, P_int), D_int)[0]


def _quadrature_divergence_integral(p):
    """int_Omega div_p w dp of the generic field by theory.sphere's product rule."""
    x, a, w = _generic_field()
    jacobian = sp.lambdify([*x, *a], w.jacobian(sp.Matrix(x)), "numpy")
    values = [p[str(ab)] for ab in a]
    nodes, weights = sphere.orientation_quadrature(8)

    def jacobians(points):
        return np.array([np.array(jacobian(*q, *values), dtype=float) for q in points])

    return float(weights @ sphere.surface_divergence(jacobians, nodes))


@formula("5.39", "divergence theorem on a generic polynomial field of degree <= 2",
         printed=lambda: 2 * sphere_integral(p_vec.dot(_on_sphere(_generic_field()[2],
                                                                  _generic_field()[0]))),
         samples=FIELD_SAMPLES, implementation=_quadrature_divergence_integral)
def divergence_theorem_on_fields():
    r""":math:`\int_\Omega\nabla_p\cdot\boldsymbol w\,d\boldsymbol p` integrated exactly for
    the generic field of degree <= 2 (tangential and normal parts) [thesis eq. 5.39, F.4];
    printed: :math:`2\int_\Omega\boldsymbol p\cdot\boldsymbol w\,d\boldsymbol p`."""
    x, _, w = _generic_field()
    return sphere_integral(sp.expand(div_p(_on_sphere(w, x))))


# ========================================================================================
# 5.3.3  the general anisotropic base state
# ========================================================================================
def by_parts(V: sp.Matrix, g: sp.Expr) -> sp.Expr:
    r""":math:`\int_\Omega g\,\nabla_p\cdot(\Psi_0\boldsymbol V)\,d\boldsymbol p` for the base
    state by (5.39): :math:`\nabla_p\cdot(g\Psi_0\boldsymbol V) = g\nabla_p\cdot(\Psi_0
    \boldsymbol V) + \Psi_0\boldsymbol V\cdot\nabla_pg` integrates to
    :math:`2\int\Psi_0 g\,\boldsymbol p\cdot\boldsymbol V`, hence
    :math:`2\langle g\,\boldsymbol p\cdot\boldsymbol V\rangle
    - \langle\boldsymbol V\cdot\nabla_pg\rangle` (both as base-state averages).

    Parameters
    ----------
    V : sympy.Matrix
        A 3x1 Cartesian field on the sphere.
    g : sympy.Expr
        A polynomial in the components of :math:`\boldsymbol p`.

    Returns
    -------
    sympy.Expr
        The integral, in terms of :data:`E_eta`.
    """
    normal = p_vec.dot(V)
    boundary = 0 if on_sphere_zero(normal) else 2 * base_state_average(g * normal)
    return boundary - base_state_average(V.dot(grad_p(g)))


@cache
def long_wave_relation_derived():
    r""":math:`\omega_0^2/\mathcal N\lambda_2` = its product with the left side of (5.29),
    F from (5.27), the base state (5.19), the kernel series to O(k^4), by parts (5.39).
    (The integrand is (p.k) (I - pp).z . grad_p(kernel) / k^2: the kernel to X^3 gives
    it to O(k^2).)"""
    series, X = kernel_series(3)
    X_value = horizontal_wave() * sp.cos(theta)
    g = series.subs(X, X_value)
    V = horizontal_wave() * projector * z_hat       # F = -(N/k^2) div_p(Psi0 V)
    lhs = -N / k**2 * by_parts(V, g)
    return sp.expand(omega0**2 / (N * lambda2) * truncate(lhs, k, 2))


def _printed_540():
    pk_hat = p_vec.dot(x_hat)
    pz = sp.cos(theta)
    return closed_form(-base_state_average(
        pk_hat**2 * (1 - pz**2) * (1 + 3 * lambda2**2 * k**2 / omega0**2 * pk_hat**2 * pz**2)))


@formula("5.40", "long-wave expansion of the dispersion relation",
         printed=_printed_540, samples=OMEGA_SAMPLES, simplify=False,
         note="bracket [1 - (p.z)^2] must read [1 - 2(p.z)^2] (from (I-pp).z . grad_p of "
              "(p.k)(p.z)); as printed, eta = 0 gives omega_0^2 = -4 N lambda2/15")
def long_wave_relation():
    r"""(5.29) with F from (5.27) for the base state (5.19), integrated by parts with the
    divergence theorem (5.39), the kernel expanded for :math:`k\to0` [thesis eq. 5.40]."""
    return closed_form(long_wave_relation_derived())


def long_wave_coefficients_of(relation: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
    """(r0, r2) of relation = r0 + r2 lambda2^2 k^2 / omega0^2.

    Parameters
    ----------
    relation : sympy.Expr
        The long-wave relation, expanded in k.

    Returns
    -------
    tuple of sympy.Expr
        (r0, r2), free of omega0 and k.
    """
    r0 = relation.coeff(k, 0)
    r2 = sp.expand(relation.coeff(k, 2) * omega0**2 / lambda2**2)
    assert not (r0.has(omega0) or r2.has(omega0) or r2.has(k))
    return r0, r2


def _long_wave_sigma(r0, r2):
    r"""(sigma_m, O(k*^2) coefficient) of :math:`\omega_0^2 = \mathcal N\lambda_2(r_0 + r_2
    \lambda_2^2k^2/\omega_0^2)` (the averages r0 < 0, r2 as symbols, then substituted)."""
    rho0, rho2 = sp.symbols("rho0 rho2", negative=True)
    W = _solve_long_wave(sp.expand(N * lambda2 * (rho0 + rho2 * lambda2**2 * k**2
                                                  / omega0**2)))
    sigma = _sigma_series(W)
    return tuple(sp.simplify(sigma.coeff(k_star, j)).subs({rho0: r0, rho2: r2})
                 for j in (0, 2))


@cache
def long_wave_growth_terms():
    return _long_wave_sigma(*long_wave_coefficients_of(long_wave_relation_derived()))


@formula("5.41", "long-wave growth rate: sigma_m(eta) and its O(k*^2) coefficient",
         printed=lambda: closed_form((
             sp.sqrt(sp.Rational(5, 2)) * sp.sqrt(printed_function("J1")),
             -27 * sp.sqrt(10) / 8 * printed_function("J2")
             / printed_function("J1") ** sp.Rational(3, 2))),
         samples=ETA_SAMPLES, simplify=False,
         implementation=lambda p: (dispersion.long_wave_growth_rate(p["eta"]),
                                   dispersion.long_wave_coefficient(p["eta"])))
def long_wave_growth():
    r"""(5.40) (corrected) solved for :math:`\omega_0 = i\omega_I` to O(k^2), with
    :math:`\sigma = \omega_I/\omega_m` and :math:`k^* = k/k_m` [thesis eq. 5.41]."""
    return closed_form(long_wave_growth_terms())


def _isotropic_averages():
    """(r0, r2) of the corrected (5.40) at eta = 0, from the same integrand."""
    pk_hat, pz = p_vec.dot(x_hat), sp.cos(theta)
    r0 = -sphere_integral(pk_hat**2 * (1 - 2 * pz**2)) / (4 * sp.pi)
    r2 = -3 * sphere_integral(pk_hat**4 * pz**2 * (1 - 2 * pz**2)) / (4 * sp.pi)
    return r0, r2


@formula("5.41 (text)", "O(k*^2) coefficient at eta = 0",
         printed=lambda: -sp.Rational(15, 14))
def long_wave_coefficient_isotropic():
    r"""The coefficient of (5.41) for the isotropic weight (eta = 0): the averages of
    (5.40) with :math:`\Psi_0 = 1/4\pi` [thesis text after eq. 5.43]."""
    sigma_m, coefficient = _long_wave_sigma(*_isotropic_averages())
    return sp.simplify(coefficient)


def _J_closed(ratio):
    return sp.exp(-2 * eta) / sp.erf(sp.sqrt(2 * eta)) * ratio


@formula("5.42", "J1 in closed form",
         printed=lambda: (_J_closed((2 * eta - 3) / (2 * sp.sqrt(2 * sp.pi * eta**3)))
                          + (8 * eta**2 - 6 * eta + 3) / (8 * eta**2)),
         samples=ETA_SAMPLES, simplify=False,
         implementation=lambda p: averages.J1_closed_form(p["eta"]))
def J1_closed_form():
    r"""The defining ratio (5.42), :math:`\langle(1-u^2)(1-2u^2)\rangle_\eta`, integrated
    exactly [thesis eq. 5.42]."""
    return closed_form(eta_average(ORIENTATION_INTEGRANDS["J1"]))


@formula("5.43", "J2 in closed form",
         printed=lambda: (_J_closed((8 * eta**2 - 10 * eta + 105)
                                    / (32 * sp.sqrt(2 * sp.pi * eta**7)))
                          + (32 * eta**3 - 96 * eta**2 + 150 * eta - 105) / (128 * eta**2)),
         samples=ETA_SAMPLES, simplify=False,
         implementation=lambda p: averages.J2_closed_form(p["eta"]),
         note="exponent: the last denominator is 128 eta^4, not 128 eta^2 (as printed J2 "
              "grows like eta/4 instead of vanishing as eta -> infinity)")
def J2_closed_form():
    r"""The defining ratio (5.43), :math:`\langle u^2(1-u^2)^2(1-2u^2)\rangle_\eta`,
    integrated exactly [thesis eq. 5.43]."""
    return closed_form(eta_average(ORIENTATION_INTEGRANDS["J2"]))


@formula("5.43 (text)", "limits J1(0), J2(0), J1(inf), J2(inf)",
         printed=lambda: (sp.Rational(2, 5), sp.Rational(8, 315), 1, 0))
def J_limits():
    r""":math:`J_{1,2}(0)` from the defining ratios with the flat weight, and their limits
    :math:`\eta\to\infty` [thesis text after eq. 5.43]."""
    names = ("J1", "J2")
    at_zero = [eta_average(ORIENTATION_INTEGRANDS[n], isotropic=True) for n in names]
    at_infinity = [large_eta_limit(eta_average(ORIENTATION_INTEGRANDS[n])) for n in names]
    return (*at_zero, *at_infinity)


Z_sym = sp.Symbol("Z", positive=True)


def _base_state_psi():
    return sp.exp(-2 * eta * sp.cos(theta) ** 2) / (2 * sp.pi * Z_sym)


@formula("5.44 (text)", "gradient of the base state",
         printed=lambda: -4 * sp.cos(theta) * eta * _base_state_psi() * projector * z_hat)
def base_state_gradient():
    r""":math:`\nabla_p\Psi_0` of (5.19) with (5.9) [thesis text before eq. 5.44]."""
    return sp.simplify(grad_p(_base_state_psi()))


@formula("5.44", "F for the base state",
         printed=lambda: (N / k**2 * _base_state_psi() * horizontal_wave() * sp.cos(theta)
                          * (3 + 4 * eta * (1 - sp.cos(theta) ** 2))))
def base_state_F():
    r""":math:`\mathcal F` of (5.27) for the base state (5.19), a horizontal wave
    [thesis eq. 5.44]."""
    return sp.simplify(-N / k**2 * div_p(_base_state_psi() * horizontal_wave()
                                         * projector * z_hat))


@cache
def F_over_Psi0():
    """F / Psi0 from the derived (5.44)."""
    return sp.simplify(base_state_F() / _base_state_psi())


@cache
def _marginal_condition():
    kernel = sp.cancel(F_over_Psi0() / (lambda2 * horizontal_wave() * sp.cos(theta)))
    k2 = sp.Symbol("k2", positive=True)
    lhs = base_state_average(kernel).subs(k, sp.sqrt(k2))
    return sp.expand(sp.solve(sp.Eq(lhs, 1), k2)[0] * lambda2 / N)


@formula("5.45", "marginal condition k^2 lambda2 / N",
         printed=lambda: closed_form(3 + 4 * eta * eta_average(1 - u**2)),
         samples=ETA_SAMPLES, simplify=False)
def marginal_condition():
    r""":math:`\omega_0 = 0` in (5.44): :math:`\frac{\mathcal N}{k^2}\int_\Omega\frac{\Psi_0
    \ldots}{\lambda_2(\boldsymbol p\cdot\boldsymbol k)(\boldsymbol p\cdot\hat z)} = 1`
    solved for :math:`k^2\lambda_2/\mathcal N` [thesis eq. 5.45]."""
    return closed_form(_marginal_condition())


@formula("5.46", "marginal wavenumber k_m*(eta)",
         printed=lambda: sp.sqrt(1 + sp.Rational(4, 3) * sp.sqrt(eta / (2 * sp.pi))
                                 * sp.exp(-2 * eta) / sp.erf(sp.sqrt(2 * eta))
                                 + (4 * eta - 1) / 3),
         samples=ETA_SAMPLES, simplify=False,
         implementation=lambda p: dispersion.marginal_wavenumber(p["eta"]))
def marginal_wavenumber():
    r""":math:`k/k_m` from (5.45) and :math:`k_m^2 = 3\mathcal N/\lambda_2` (5.30)
    [thesis eq. 5.46]."""
    ratio = _marginal_condition() * N / lambda2 / isotropic_marginal_wavenumber() ** 2
    return closed_form(sp.sqrt(sp.expand(ratio)))
