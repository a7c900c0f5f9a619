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

from fractions import Fraction

import numpy as np

__all__ = ["HALF", "mul", "divide_exact", "antiderivative", "derivative", "integral",
           "operator_P", "evaluate"]

#: The half-length of the interval :math:`u \in [-1/2, 1/2]`, exactly.
HALF = Fraction(1, 2)


def mul(p, q):
    r"""Product :math:`p(u)\,q(u)`."""
    out = [Fraction(0)] * (len(p) + len(q) - 1)
    for i, a in enumerate(p):
        for j, b in enumerate(q):
            out[i + j] += a * b
    return tuple(out)


def divide_exact(p, q):
    r"""Quotient :math:`p(u)/q(u)`; raises ``ArithmeticError`` if the division leaves a remainder.

    ``q`` must have a nonzero leading coefficient ``q[-1]``.
    """
    rem, quot = list(p), [Fraction(0)] * max(len(p) - len(q) + 1, 1)
    for k in range(len(p) - len(q), -1, -1):
        quot[k] = rem[k + len(q) - 1] / q[-1]
        for j, b in enumerate(q):
            rem[k + j] -= quot[k] * b
    if any(rem):
        raise ArithmeticError("polynomial division is not exact")
    return tuple(quot)


def antiderivative(p):
    r"""Antiderivative vanishing at the midpoint: :math:`\int_0^u p(v)\,dv` (i.e. from s = 1/2)."""
    return (Fraction(0),) + tuple(a / (k + 1) for k, a in enumerate(p))


def derivative(p):
    r"""Derivative :math:`dp/du = dp/ds`."""
    return tuple(k * a for k, a in enumerate(p))[1:] or (Fraction(0),)


def integral(p):
    r"""Definite integral over the filament, exactly.

    .. math:: \int_{-1/2}^{1/2} p(u)\,du = \int_0^1 p(s - \tfrac12)\,ds .
    """
    return sum((a * (HALF ** (k + 1) - (-HALF) ** (k + 1)) / (k + 1) for k, a in enumerate(p)),
               Fraction(0))


def operator_P(g):
    r"""Exact :math:`P[g]` of [thesis eq. 4.10] for a polynomial :math:`g(u)`.

    .. math:: P[g](u) = \int_{-1/2}^{1/2} Q(u, u')\,\operatorname{sign}(u - u')\,du',
              \qquad Q(u, u') = \frac{\Delta g(u, u') - g'(u')}{u - u'},

    because :math:`|u' - u| = \operatorname{sign}(u - u')\,(u - u')`. :math:`Q` is a
    polynomial: for :math:`g = u^k`,
    :math:`Q = \sum_{i=0}^{k-2} (k-1-i)\, u^i u'^{k-2-i}`, and
    :math:`\int_{-1/2}^{1/2} u'^l \operatorname{sign}(u - u')\,du'
    = (2u^{l+1} - (1/2)^{l+1} - (-1/2)^{l+1})/(l+1)`.
    Example: :math:`P[u^2] = 2u`, i.e. :math:`P[(s-1/2)^2] = 2s - 1`.
    """
    out = [Fraction(0)] * (len(g) + 1)
    for k, gk in enumerate(g):
        for i in range(k - 1):
            l = k - 2 - i
            coef = gk * (k - 1 - i) / (l + 1)
            out[i + l + 1] += 2 * coef
            out[i] -= coef * (HALF ** (l + 1) + (-HALF) ** (l + 1))
    return tuple(out)


def evaluate(p, u):
    r"""Float values :math:`p(u)` by Horner's rule, elementwise over the array ``u``.

    ``u`` is :math:`s - 1/2` (not :math:`s`); the result has the shape of ``u``.
    """
    u = np.asarray(u, dtype=float)
    acc = np.zeros_like(u)
    for a in reversed(p):
        acc = acc * u + float(a)
    return acc
