r"""Exact rational polynomials in :math:`u = s - 1/2` and the operator :math:`P` [thesis eq. 4.10].

Representation
    A polynomial is a tuple of :class:`fractions.Fraction` coefficients in increasing
    powers of :math:`u = s - 1/2`: ``p = (p0, p1, ..., pn)`` stands for

    .. math:: p(u) = \sum_{k=0}^{n} p_k u^k, \qquad u = s - \tfrac12 \in [-\tfrac12, \tfrac12],

    so arc length :math:`s \in [0, 1]` maps to the symmetric interval and the parity of a
    shape about the filament midpoint is the parity in :math:`u`. All operations are exact
    (rational arithmetic); only :func:`evaluate` rounds, to floats. Trailing zero
    coefficients are allowed, and the zero polynomial is ``(Fraction(0),)``.

The non-local operator of the weakly flexible sedimenting filament [thesis eq. 4.10-4.11],

.. math:: P[g](s) = \int_0^1 \frac{\Delta g(s, s') - g_s(s')}{|s' - s|}\,ds', \qquad
          \Delta g(s, s') = \frac{g(s) - g(s')}{s - s'},

commutes with translations of arc length, so it acts on polynomials in :math:`u` by the
same formula with :math:`s, s' \in [0, 1]` replaced by :math:`u, u' \in [-1/2, 1/2]`; it
maps a polynomial of degree :math:`n` to one of degree :math:`n - 1` (see
:func:`operator_P`).
"""

from __future__ import annotations

import numbers
from collections.abc import Sequence
from fractions import Fraction
from typing import Any

import numpy as np

from theory.parameters import ParameterTypeError, require_finite

__all__ = ["HALF", "Polynomial", "mul", "divide_exact", "antiderivative", "derivative",
           "integral", "operator_P", "evaluate", "require_polynomial"]

#: The half-length of the interval :math:`u \in [-1/2, 1/2]`, exactly.
HALF = Fraction(1, 2)

#: A polynomial: exact rational coefficients in increasing powers of :math:`u = s - 1/2`.
Polynomial = tuple[Fraction, ...]


def require_polynomial(name: str, p: Any) -> Polynomial:
    """Validate a polynomial: a non-empty sequence of exact rationals (ints or Fractions).

    Parameters
    ----------
    name : str
        Parameter name used in the error messages.
    p : sequence of int or Fraction
        Coefficients in increasing powers of :math:`u` (floats, bools and complex numbers
        are refused: the arithmetic is exact).

    Returns
    -------
    tuple of Fraction
        The coefficients.
    """
    if isinstance(p, (str, bytes)) or not isinstance(p, Sequence) or len(p) == 0:
        raise ParameterTypeError(f"{name} = {p!r} is not a polynomial (valid: a non-empty "
                                 "tuple of ints or Fractions)")
    for a in p:
        if isinstance(a, (bool, np.bool_)) or not isinstance(a, numbers.Rational):
            raise ParameterTypeError(f"{name} = {p!r} is not a polynomial: coefficient "
                                     f"{a!r} is not an int or Fraction")
    return tuple(Fraction(a) for a in p)


def mul(p: Sequence[Fraction], q: Sequence[Fraction]) -> Polynomial:
    r"""Product :math:`p(u)\,q(u)`.

    Parameters
    ----------
    p, q : tuple of Fraction
        Polynomials.

    Returns
    -------
    tuple of Fraction
        The product, degree ``len(p) + len(q) - 2``.
    """
    p, q = require_polynomial("p", p), require_polynomial("q", q)
    out = [Fraction(0)] * (len(p) + len(q) - 1)
    for i, a in enumerate(p):
        for j, b in enumerate(q):
            out[i + j] += a * b
    return tuple(out)


def divide_exact(p: Sequence[Fraction], q: Sequence[Fraction]) -> Polynomial:
    r"""Quotient :math:`p(u)/q(u)`; raises ``ArithmeticError`` if the division leaves a remainder.

    Parameters
    ----------
    p : tuple of Fraction
        Dividend.
    q : tuple of Fraction
        Divisor, with a nonzero leading coefficient ``q[-1]``.

    Returns
    -------
    tuple of Fraction
        The quotient.
    """
    p, q = require_polynomial("p", p), require_polynomial("q", q)
    if q[-1] == 0:
        raise ValueError(f"q = {q!r} is outside the valid range: a nonzero leading "
                         "coefficient q[-1]")
    rem, quot = list(p), [Fraction(0)] * max(len(p) - len(q) + 1, 1)
    for k in range(len(p) - len(q), -1, -1):
        quot[k] = rem[k + len(q) - 1] / q[-1]
        for j, b in enumerate(q):
            rem[k + j] -= quot[k] * b
    if any(rem):
        raise ArithmeticError("polynomial division is not exact")
    return tuple(quot)


def antiderivative(p: Sequence[Fraction]) -> Polynomial:
    r"""Antiderivative vanishing at the midpoint: :math:`\int_0^u p(v)\,dv` (i.e. from s = 1/2).

    Parameters
    ----------
    p : tuple of Fraction
        Polynomial.

    Returns
    -------
    tuple of Fraction
        One degree higher, zero constant term.
    """
    p = require_polynomial("p", p)
    return (Fraction(0),) + tuple(a / (k + 1) for k, a in enumerate(p))


def derivative(p: Sequence[Fraction]) -> Polynomial:
    r"""Derivative :math:`dp/du = dp/ds`.

    Parameters
    ----------
    p : tuple of Fraction
        Polynomial.

    Returns
    -------
    tuple of Fraction
        One degree lower (``(Fraction(0),)`` for a constant).
    """
    p = require_polynomial("p", p)
    return tuple(k * a for k, a in enumerate(p))[1:] or (Fraction(0),)


def integral(p: Sequence[Fraction]) -> Fraction:
    r"""Definite integral over the filament, exactly.

    .. math:: \int_{-1/2}^{1/2} p(u)\,du = \int_0^1 p(s - \tfrac12)\,ds .

    Parameters
    ----------
    p : tuple of Fraction
        Polynomial.

    Returns
    -------
    Fraction
        The integral.
    """
    p = require_polynomial("p", p)
    return sum((a * (HALF ** (k + 1) - (-HALF) ** (k + 1)) / (k + 1) for k, a in enumerate(p)),
               Fraction(0))


def operator_P(g: Sequence[Fraction]) -> Polynomial:
    r"""Exact :math:`P[g]` of [thesis eq. 4.10] for a polynomial :math:`g(u)`.

    .. math:: P[g](u) = \int_{-1/2}^{1/2} Q(u, u')\,\operatorname{sign}(u - u')\,du',
              \qquad Q(u, u') = \frac{\Delta g(u, u') - g'(u')}{u - u'},

    because :math:`|u' - u| = \operatorname{sign}(u - u')\,(u - u')`. :math:`Q` is a
    polynomial: for :math:`g = u^k`,
    :math:`Q = \sum_{i=0}^{k-2} (k-1-i)\, u^i u'^{k-2-i}`, and
    :math:`\int_{-1/2}^{1/2} u'^l \operatorname{sign}(u - u')\,du'
    = (2u^{l+1} - (1/2)^{l+1} - (-1/2)^{l+1})/(l+1)`.
    Example: :math:`P[u^2] = 2u`, i.e. :math:`P[(s-1/2)^2] = 2s - 1`.

    Parameters
    ----------
    g : tuple of Fraction
        Polynomial of degree :math:`n`.

    Returns
    -------
    tuple of Fraction
        :math:`P[g]`, of degree :math:`n - 1` (trailing zeros kept).
    """
    g = require_polynomial("g", g)
    out = [Fraction(0)] * (len(g) + 1)
    for k, gk in enumerate(g):
        for i in range(k - 1):
            l = k - 2 - i
            coef = gk * (k - 1 - i) / (l + 1)
            out[i + l + 1] += 2 * coef
            out[i] -= coef * (HALF ** (l + 1) + (-HALF) ** (l + 1))
    return tuple(out)


def evaluate(p: Sequence[Fraction], u: Any) -> np.ndarray:
    r"""Float values :math:`p(u)` by Horner's rule, elementwise over the array ``u``.

    Parameters
    ----------
    p : tuple of Fraction
        Polynomial.
    u : array_like
        Finite points :math:`u = s - 1/2` (not :math:`s`).

    Returns
    -------
    ndarray
        :math:`p(u)`, shape of ``u`` (``inf`` where the value exceeds the float range).
    """
    p = require_polynomial("p", p)
    u = require_finite("u", u)
    try:
        coeffs = [float(a) for a in p]
    except OverflowError:
        raise ValueError(f"p = {p!r} has a coefficient outside the valid range: below "
                         "1.8e308 in magnitude (evaluate rounds to floats)") from None
    acc = np.zeros_like(u)
    with np.errstate(over="ignore"):
        for a in reversed(coeffs):
            acc = acc * u + a
    return acc
