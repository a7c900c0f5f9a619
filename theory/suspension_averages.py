r"""Orientation averages over the base state of a sedimenting fiber suspension
[thesis eq. 5.42-5.43, 5.45, 5.59-5.60, 5.63-5.64].

The base state :math:`\Psi_0(\theta) = e^{-2\eta\cos^2\theta}/(2\pi Z(\eta))`
[5.17, 5.19] (:func:`theory.suspension.base_state`) depends on the polar angle alone, so
the average of an even function :math:`f(u)` of :math:`u = \cos\theta` over the unit
sphere is a ratio of integrals on :math:`[-1, 1]`:

.. math:: \langle f\rangle_\eta = \int_\Omega \Psi_0\,f\,d\boldsymbol p
          = \frac{\int_{-1}^1 e^{-2\eta u^2} f(u)\,du}{\int_{-1}^1 e^{-2\eta u^2}\,du}.

The growth rates of chapter 5 need the averages of polynomials in :math:`u^2` whose
coefficients are linear in :math:`\eta` (:data:`ORIENTATION_POLYNOMIALS`):

.. math:: J_1 = \langle(1-u^2)(1-2u^2)\rangle_\eta, \qquad
          J_2 = \langle u^2(1-u^2)^2(1-2u^2)\rangle_\eta

[5.42, 5.43] in the long-wave growth rate (5.41); :math:`K_1 = \langle u^2(1-u^2)w\rangle`,
:math:`K_2 = \langle u^2(1-u^2)^2 w\rangle` with :math:`w = 4\eta(1-u^2) + 3` [5.59, 5.60]
and :math:`L_1, L_2` [5.63, 5.64] in the direct effects of thermal diffusion
(:mod:`theory.suspension_direct_effects`); and :math:`\langle 1 - u^2\rangle` in the
marginal wavenumber [5.45]. Their limits: :math:`J_1(0) = 2/5`, :math:`J_1(\infty) = 1`,
:math:`J_2(0) = 8/315`, :math:`J_2 \sim 1/4\eta`, :math:`K_1 = J_1` identically (by
parts), :math:`L_1(0) = 12/5`, :math:`L_1/J_1 \to 4\eta`, :math:`L_2 \to 15/2`.

They are evaluated in three independent ways, which the tests cross-check:

The defining ratio (:func:`orientation_average`, :func:`orientation_function`, :func:`J1`...)
    64-point Gauss-Legendre on :math:`u \in [0, u_c]`, :math:`u_c = \min(1, T/\sqrt{2\eta})`
    (``T_CUT`` = 9), weighted by :math:`e^{-2\eta u^2}` and normalized by the same rule's
    integral of the weight; valid for :math:`0 \le \eta \le` ``ETA_MAX``.
Small eta (:func:`small_eta_form`, :math:`\eta \le 2`)
    With :math:`e^{-2\eta u^2} = e^{-2\eta}e^{2\eta(1-u^2)}`, a ratio of positive series,

    .. math:: \langle f\rangle_\eta = \frac{\sum_n \frac{(2\eta)^n}{n!}\int_0^1(1-u^2)^n f\,du}
              {\sum_n \frac{(2\eta)^n}{n!}\int_0^1(1-u^2)^n\,du}, \qquad
              \int_0^1 (1-u^2)^n u^{2j}\,du = \frac{2^n n!\,(2j-1)!!}{(2n+2j+1)!!}.
Large eta (:func:`large_eta_form`)
    The full-line Gaussian moments :math:`\langle u^{2j}\rangle = (2j-1)!!/(4\eta)^j` make
    each average :math:`b_0\eta` plus a polynomial in :math:`1/4\eta`, e.g.
    :math:`J_1 = 1 - 3/4\eta + 3/8\eta^2`, exact up to :math:`O(\eta^{1/2}e^{-2\eta})`.
Closed forms (:func:`J1_closed_form`, :func:`J2_closed_form`) [5.42, 5.43]
    With :math:`E = e^{-2\eta}/\mathrm{erf}\sqrt{2\eta}`,

    .. math:: J_1 = \frac{2\eta - 3}{2\sqrt{2\pi\eta^3}}E + \frac{8\eta^2 - 6\eta + 3}{8\eta^2},
              \qquad
              J_2 = \frac{8\eta^2 - 10\eta + 105}{32\sqrt{2\pi\eta^7}}E
              + \frac{32\eta^3 - 96\eta^2 + 150\eta - 105}{128\eta^4},

    evaluated for :math:`\eta \ge 2` and replaced by the series below, where they cancel.

Erratum (a printed formula that the derivation contradicts; the code follows the derivation)
    - (5.43): the closed form of :math:`J_2` ends with :math:`/128\eta^4`, not
      :math:`/128\eta^2` (:func:`J2_closed_form`).
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable
from fractions import Fraction

import numpy as np
from numpy.typing import ArrayLike
from scipy import special

from .parameters import require_choice, require_in_range, require_integer, require_positive
from .suspension import require_eta

__all__ = [
    "AVERAGE_NODES",
    "T_CUT",
    "ORIENTATION_POLYNOMIALS",
    "orientation_average",
    "orientation_function",
    "J1",
    "J2",
    "K1",
    "K2",
    "L1",
    "L2",
    "large_eta_form",
    "small_eta_form",
    "SMALL_ETA_MAX",
    "J1_closed_form",
    "J2_closed_form",
]


# ----------------------------------------------------------------------------------------
# the defining ratio of integrals
# ----------------------------------------------------------------------------------------
#: Gauss-Legendre nodes of the base-state average. The integrand is exp(-t^2) times a
#: polynomial of degree <= 10 in u = t / sqrt(2 eta) on t in [0, min(sqrt(2 eta), 9)];
#: 64 nodes integrate it to rounding (measured against mpmath at 30 digits).
AVERAGE_NODES = 64
#: Where the Gaussian weight is cut for large eta: exp(-T_CUT^2) = 7e-36 relative.
T_CUT = 9.0
_GL_X, _GL_W = np.polynomial.legendre.leggauss(AVERAGE_NODES)
_GL_X, _GL_W = 0.5 * (_GL_X + 1.0), 0.5 * _GL_W          # on [0, 1]

#: The defining integrands of [thesis eq. 5.42, 5.43, 5.59, 5.60, 5.63, 5.64, 5.45] as
#: polynomials in u^2: coefficient j of u^(2j) is (a_j, b_j), meaning a_j + b_j eta
#: (expanded with sympy from the printed integrands; tests re-expand them).
ORIENTATION_POLYNOMIALS: dict[str, tuple[tuple[float, float], ...]] = {
    # (1 - u^2)(1 - 2u^2)                                              [5.42]
    "J1": ((1, 0), (-3, 0), (2, 0)),
    # u^2 (1 - u^2)^2 (1 - 2u^2)                                       [5.43]
    "J2": ((0, 0), (1, 0), (-4, 0), (5, 0), (-2, 0)),
    # u^2 (1 - u^2)(4 eta (1 - u^2) + 3)                               [5.59]
    "K1": ((0, 0), (3, 4), (-3, -8), (0, 4)),
    # u^2 (1 - u^2)^2 (4 eta (1 - u^2) + 3)                            [5.60]
    "K2": ((0, 0), (3, 4), (-6, -12), (3, 12), (0, -4)),
    # -(24 eta + 12) u^2 (1-u^2) + (4 eta + 3)(1 + u^2) - 4 eta (u^2 + u^4)
    #   + 32 eta (1 - u^2) u^4                                         [5.63]
    "L1": ((3, 4), (-9, -24), (12, 52), (0, -32)),
    # -(156 eta + 90) u^4 (1-u^2)^2 + 10 (4 eta + 3)[u^4 (1-u^2) + 3/4 u^2 (1-u^2)^2]
    #   - 40 eta [(1-u^2) u^6 + 3/4 (1-u^2)^2 u^4] + 192 eta (1-u^2)^2 u^6   [5.64]
    "L2": ((0, 0), (22.5, 30), (-105, -206), (172.5, 514), (-90, -530), (0, 192)),
    # 1 - u^2, the average in the marginal wavenumber                  [5.45]
    "S2": ((1, 0), (-1, 0)),
}


def _require_name(name):
    return require_choice("name", name, tuple(ORIENTATION_POLYNOMIALS))


def _average_nodes(eta):
    """Nodes u (shape eta.shape + (n,)) and normalized weights of the base-state average.

    Gauss-Legendre on u in [0, u_c], u_c = min(1, T_CUT / sqrt(2 eta)), weighted by
    exp(-2 eta u^2) and divided by the same rule's integral of the weight: exact for
    polynomials at eta = 0, and resolving the Gaussian of width 1/sqrt(4 eta) at large eta.
    """
    eta = np.asarray(eta, dtype=float)
    t_max = np.sqrt(2.0 * eta)
    u_c = np.where(t_max > T_CUT, T_CUT / np.where(t_max > T_CUT, t_max, 1.0), 1.0)
    u = u_c[..., None] * _GL_X
    w = _GL_W * np.exp(-2.0 * eta[..., None] * u * u)
    return u, w / w.sum(axis=-1, keepdims=True)


def orientation_average(f: Callable[[np.ndarray], np.ndarray],
                        eta: ArrayLike) -> np.ndarray | float:
    r"""Base-state average of an even function ``f(u)`` [thesis eq. 5.42].

    .. math:: \langle f\rangle_\eta = \frac{\int_{-1}^1 e^{-2\eta u^2} f(u)\,du}
              {\int_{-1}^1 e^{-2\eta u^2}\,du} .

    Exact for polynomials of degree < 128 at ``eta = 0``; for eta > 0 the error is that of
    64-point Gauss-Legendre on the Gaussian (rounding level for polynomials of moderate
    degree, tested against mpmath).

    Parameters
    ----------
    f : callable
        Vectorized even function, called with an array of nodes ``u`` of shape
        ``eta.shape + (64,)``.
    eta : array_like
        Anisotropy, :math:`0 \le \eta \le` ``ETA_MAX``.

    Returns
    -------
    numpy.ndarray or float
        :math:`\langle f\rangle_\eta`, the shape of ``eta``.
    """
    if not callable(f):
        raise TypeError(f"f = {f!r} is not a function of u: pass a vectorized callable")
    eta = require_eta(eta)
    u, w = _average_nodes(eta)
    return np.sum(w * f(u), axis=-1)[()]


def orientation_function(name: str, eta: ArrayLike) -> np.ndarray | float:
    r"""One of :math:`J_1, J_2, K_1, K_2, L_1, L_2` [thesis eq. 5.42-5.43, 5.59-5.60,
    5.63-5.64], or ``"S2"`` :math:`= \langle 1 - u^2\rangle` [5.45], from its defining
    ratio of integrals over :math:`u \in [-1, 1]` (see :func:`orientation_average`).

    Parameters
    ----------
    name : {"J1", "J2", "K1", "K2", "L1", "L2", "S2"}
        Which function (see :data:`ORIENTATION_POLYNOMIALS`).
    eta : array_like
        Anisotropy, :math:`0 \le \eta \le` ``ETA_MAX``.

    Returns
    -------
    numpy.ndarray or float
        The function at ``eta``, the shape of ``eta``.
    """
    coef = ORIENTATION_POLYNOMIALS[_require_name(name)]
    eta = require_eta(eta)
    eta_n = eta[..., None]

    def integrand(u):
        u2 = u * u
        out = np.zeros_like(u)
        for a, b in reversed(coef):                    # Horner in u^2
            out = out * u2 + (a + b * eta_n)
        return out

    return orientation_average(integrand, eta)


def J1(eta: ArrayLike) -> np.ndarray | float:
    r""":math:`J_1(\eta) = \langle(1-u^2)(1-2u^2)\rangle_\eta` [thesis eq. 5.42];
    :math:`J_1(0) = 2/5`, :math:`J_1(\infty) = 1`.

    Parameters
    ----------
    eta : array_like
        Anisotropy, :math:`0 \le \eta \le` ``ETA_MAX``.

    Returns
    -------
    numpy.ndarray or float
        :math:`J_1(\eta)`.
    """
    return orientation_function("J1", eta)


def J2(eta: ArrayLike) -> np.ndarray | float:
    r""":math:`J_2(\eta) = \langle u^2(1-u^2)^2(1-2u^2)\rangle_\eta` [thesis eq. 5.43];
    :math:`J_2(0) = 8/315`, :math:`J_2 \sim 1/4\eta` as :math:`\eta\to\infty`.

    Parameters
    ----------
    eta : array_like
        Anisotropy, :math:`0 \le \eta \le` ``ETA_MAX``.

    Returns
    -------
    numpy.ndarray or float
        :math:`J_2(\eta)`.
    """
    return orientation_function("J2", eta)


def K1(eta: ArrayLike) -> np.ndarray | float:
    r""":math:`K_1(\eta) = \langle u^2(1-u^2)(4\eta(1-u^2)+3)\rangle_\eta` [thesis eq. 5.59].

    An integration by parts (:math:`4\eta u\,e^{-2\eta u^2} = -\partial_u e^{-2\eta u^2}`)
    shows :math:`K_1 = J_1` identically; the tests check it.

    Parameters
    ----------
    eta : array_like
        Anisotropy, :math:`0 \le \eta \le` ``ETA_MAX``.

    Returns
    -------
    numpy.ndarray or float
        :math:`K_1(\eta)`.
    """
    return orientation_function("K1", eta)


def K2(eta: ArrayLike) -> np.ndarray | float:
    r""":math:`K_2(\eta) = \langle u^2(1-u^2)^2(4\eta(1-u^2)+3)\rangle_\eta` [thesis eq. 5.60].

    Parameters
    ----------
    eta : array_like
        Anisotropy, :math:`0 \le \eta \le` ``ETA_MAX``.

    Returns
    -------
    numpy.ndarray or float
        :math:`K_2(\eta)`.
    """
    return orientation_function("K2", eta)


def L1(eta: ArrayLike) -> np.ndarray | float:
    r""":math:`L_1(\eta)` of [thesis eq. 5.63]; :math:`L_1(0) = 12/5`,
    :math:`L_1/J_1 \to 4\eta` as :math:`\eta\to\infty`.

    Parameters
    ----------
    eta : array_like
        Anisotropy, :math:`0 \le \eta \le` ``ETA_MAX``.

    Returns
    -------
    numpy.ndarray or float
        :math:`L_1(\eta)`.
    """
    return orientation_function("L1", eta)


def L2(eta: ArrayLike) -> np.ndarray | float:
    r""":math:`L_2(\eta)` of [thesis eq. 5.64]; :math:`L_2 \to 15/2` as :math:`\eta\to\infty`.

    Parameters
    ----------
    eta : array_like
        Anisotropy, :math:`0 \le \eta \le` ``ETA_MAX``.

    Returns
    -------
    numpy.ndarray or float
        :math:`L_2(\eta)`.
    """
    return orientation_function("L2", eta)


# ----------------------------------------------------------------------------------------
# large- and small-eta forms
# ----------------------------------------------------------------------------------------
def _double_factorial_odd(j):
    """(2j - 1)!! for j >= 0 ((-1)!! = 1)."""
    return math.prod(range(1, 2 * j, 2))


@functools.cache
def _large_eta_coefficients(name):
    r"""Coefficients of the large-eta form: :math:`b_0` and the :math:`p_i` of the polynomial
    in :math:`x = 1/4\eta`, from :math:`(a_j + b_j\eta)(2j-1)!!\,x^j = a_j(2j-1)!!\,x^j
    + \tfrac14 b_j(2j-1)!!\,x^{j-1}` (:math:`j \ge 1`); :math:`b_0\eta` is kept apart."""
    coef = ORIENTATION_POLYNOMIALS[name]
    p = [Fraction(0)] * len(coef)
    for j, (a, b) in enumerate(coef):
        p[j] += Fraction(a) * _double_factorial_odd(j)
        if j:
            p[j - 1] += Fraction(b) * _double_factorial_odd(j) / 4
    while len(p) > 1 and p[-1] == 0:          # a nonzero leading coefficient for Horner
        p.pop()
    return float(coef[0][1]), tuple(float(c) for c in p)


def large_eta_form(name: str, eta: ArrayLike) -> np.ndarray | float:
    r"""Large-``eta`` form of :func:`orientation_function` [thesis eq. 5.42-5.43 and text].

    The full-line Gaussian moments :math:`\langle u^{2j}\rangle = (2j-1)!!/(4\eta)^j` make
    each function :math:`b_0\eta` plus a polynomial in :math:`x = 1/4\eta` (e.g.
    :math:`J_1 = 1 - 3/4\eta + 3/8\eta^2`, :math:`L_1 = 4\eta + O(1)`), evaluated by
    Horner's rule. It differs from the exact function by terms
    :math:`O(\eta^{1/2} e^{-2\eta})` (below 1e-15 relative for eta > 20). For small eta the
    polynomial in :math:`1/\eta` is large; where it exceeds the float range the result is
    +-inf (its exact rounding).

    Parameters
    ----------
    name : {"J1", "J2", "K1", "K2", "L1", "L2", "S2"}
        Which function.
    eta : array_like
        Anisotropy, :math:`0 < \eta \le` ``ETA_MAX``.

    Returns
    -------
    numpy.ndarray or float
        The large-eta form, the shape of ``eta``.
    """
    b0, p = _large_eta_coefficients(_require_name(name))
    eta = require_eta(eta)
    eta = require_positive("eta", eta, why="the large-eta form is a polynomial in 1/eta")
    with np.errstate(over="ignore"):          # +-inf only where the value overflows
        x = 0.25 / eta
        out = np.full_like(x, p[-1])
        for c in reversed(p[:-1]):
            out = out * x + c
        return (b0 * eta + out)[()]


#: Largest eta of :func:`small_eta_form`.
SMALL_ETA_MAX = 2.0
#: Range of the number of terms of :func:`small_eta_form`.
SMALL_ETA_TERMS = (1, 200)


@functools.cache
def _small_eta_coefficients(name, terms):
    r"""Exact :math:`(A_n, B_n, D_n)`, :math:`n < ` terms: :math:`\int_0^1 (1-u^2)^n f\,du`
    for the a- and b-parts of ``name`` and for :math:`f = 1`, as floats.

    :math:`\int_0^1 (1-u^2)^n u^{2j}\,du = 2^n n!\,(2j-1)!!/(2n+2j+1)!!` (a Beta function)."""
    coef = ORIENTATION_POLYNOMIALS[name]
    rows = []
    for n in range(terms):
        moments = [Fraction(2**n * math.factorial(n) * _double_factorial_odd(j),
                            _double_factorial_odd(n + j + 1)) for j in range(len(coef))]
        rows.append((float(sum(Fraction(a) * m for (a, _), m in zip(coef, moments,
                                                                      strict=True))),
                     float(sum(Fraction(b) * m for (_, b), m in zip(coef, moments,
                                                                      strict=True))),
                     float(moments[0])))
    return np.array(rows)


def small_eta_form(name: str, eta: ArrayLike, terms: int = 30) -> np.ndarray | float:
    r"""Small-``eta`` series of :func:`orientation_function` [thesis eq. 5.42-5.43 and text].

    Multiplying numerator and denominator of :math:`\langle f\rangle_\eta` by
    :math:`e^{2\eta}` (:math:`e^{-2\eta u^2} = e^{-2\eta}e^{2\eta(1-u^2)}`) gives a ratio of
    power series with positive weights,

    .. math:: \langle f\rangle_\eta = \frac{\sum_n \frac{(2\eta)^n}{n!}
              \int_0^1 (1-u^2)^n f\,du}{\sum_n \frac{(2\eta)^n}{n!}\int_0^1 (1-u^2)^n\,du},

    whose coefficients are exact rationals (Beta functions), all positive for the
    functions here: no cancellation. Summed to ``terms`` terms; with the default 30 the
    truncation is below rounding for :math:`\eta \le 2`. At eta = 0 it gives the exact
    limits, e.g. :math:`J_1(0) = 2/5`.

    Parameters
    ----------
    name : {"J1", "J2", "K1", "K2", "L1", "L2", "S2"}
        Which function.
    eta : array_like
        Anisotropy, :math:`0 \le \eta \le 2`.
    terms : int
        Number of terms, an integer in 1..200.

    Returns
    -------
    numpy.ndarray or float
        The series, the shape of ``eta``.
    """
    name = _require_name(name)
    terms = require_integer("terms", terms, *SMALL_ETA_TERMS,
                            why="the number of terms of the series")
    eta = require_in_range("eta", eta, 0.0, SMALL_ETA_MAX, low_open=False, high_open=False,
                           why="the small-eta series is used for eta <= 2")
    rows = _small_eta_coefficients(name, terms)
    weight = np.ones_like(eta)
    num_a, num_b, den = (np.zeros_like(eta) for _ in range(3))
    for n, (a_n, b_n, d_n) in enumerate(rows):
        if n:
            weight = weight * (2.0 * eta / n)
        num_a, num_b, den = num_a + weight * a_n, num_b + weight * b_n, den + weight * d_n
    return ((num_a + eta * num_b) / den)[()]


# ----------------------------------------------------------------------------------------
# closed forms [thesis eq. 5.42, 5.43]
# ----------------------------------------------------------------------------------------
def _closed_form(name, eta, large):
    """The closed form ``large(eta)`` for eta >= SMALL_ETA_MAX, the series below."""
    eta = require_eta(eta)
    eta = require_positive("eta", eta, why="the closed form is singular at eta = 0")
    small = eta < SMALL_ETA_MAX
    big_eta = np.where(small, SMALL_ETA_MAX, eta)
    return np.where(small, small_eta_form(name, np.where(small, eta, 0.0)),
                    large(big_eta))[()]


def _E_over_sqrt(eta):
    r""":math:`e^{-2\eta}/(\mathrm{erf}\sqrt{2\eta}\,\sqrt{2\pi\eta})` for eta >= 2 (underflows
    harmlessly to 0 beyond eta ~ 370)."""
    return np.exp(-2.0 * eta) / (special.erf(np.sqrt(2.0 * eta)) * np.sqrt(2.0 * math.pi * eta))


def J1_closed_form(eta: ArrayLike) -> np.ndarray | float:
    r"""Closed form of :math:`J_1` [thesis eq. 5.42], derived (and as printed):

    .. math:: J_1 = \frac{2\eta - 3}{2\sqrt{2\pi\eta^3}}\frac{e^{-2\eta}}{\mathrm{erf}\sqrt{2\eta}}
              + \frac{8\eta^2 - 6\eta + 3}{8\eta^2}.

    Evaluated as :math:`(1 - \tfrac{3}{2\eta})E + 1 - \tfrac{3}{4\eta} + \tfrac{3}{8\eta^2}`,
    :math:`E = e^{-2\eta}/(\mathrm{erf}\sqrt{2\eta}\sqrt{2\pi\eta})`, which neither
    overflows nor cancels for :math:`\eta \ge 2`; below, where the closed form cancels
    catastrophically (terms :math:`O(\eta^{-2})` for a result :math:`O(1)`), by
    :func:`small_eta_form`. Both are accurate to rounding.

    Parameters
    ----------
    eta : array_like
        Anisotropy, :math:`0 < \eta \le` ``ETA_MAX`` (the form is singular at 0).

    Returns
    -------
    numpy.ndarray or float
        :math:`J_1(\eta)`.
    """
    def large(e):
        x = 1.0 / e
        return (1.0 - 1.5 * x) * _E_over_sqrt(e) + (1.0 - 0.75 * x + 0.375 * x * x)
    return _closed_form("J1", eta, large)


def J2_closed_form(eta: ArrayLike) -> np.ndarray | float:
    r"""Closed form of :math:`J_2` [thesis eq. 5.43], derived:

    .. math:: J_2 = \frac{8\eta^2 - 10\eta + 105}{32\sqrt{2\pi\eta^7}}
              \frac{e^{-2\eta}}{\mathrm{erf}\sqrt{2\eta}}
              + \frac{32\eta^3 - 96\eta^2 + 150\eta - 105}{128\eta^4}.

    **Erratum:** the thesis prints the last denominator as :math:`128\eta^2`, which would
    make :math:`J_2 \sim \eta/4 \to \infty`, against its own statement
    :math:`J_2(\infty) = 0` and the defining integral. Evaluated as
    :math:`\frac{1}{4\eta}[(1 - \tfrac{5}{4\eta} + \tfrac{105}{8\eta^2})E
    + 1 - \tfrac3\eta + \tfrac{75}{16\eta^2} - \tfrac{105}{32\eta^3}]` (E as in
    :func:`J1_closed_form`) for :math:`\eta \ge 2`, by :func:`small_eta_form` below.

    Parameters
    ----------
    eta : array_like
        Anisotropy, :math:`0 < \eta \le` ``ETA_MAX`` (the form is singular at 0).

    Returns
    -------
    numpy.ndarray or float
        :math:`J_2(\eta)`.
    """
    def large(e):
        x = 1.0 / e
        poly_e = 1.0 - 1.25 * x + 13.125 * x * x
        poly = 1.0 + x * (-3.0 + x * (4.6875 - 3.28125 * x))
        return 0.25 * x * (poly_e * _E_over_sqrt(e) + poly)
    return _closed_form("J2", eta, large)
