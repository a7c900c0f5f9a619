r"""Wavenumbers of the free-free beam [thesis eq. A.25-A.28].

The biharmonic problem :math:`W'''' = k^4 W` on :math:`[0, 1]` with free ends
:math:`W'' = W''' = 0` has the solvability condition [thesis eq. A.28]

.. math:: \cos k \cosh k = 1 \iff \cos k = \operatorname{sech} k,

with :math:`k_0 = 0` (the rigid modes) and :math:`k_n \simeq (n + 1/2)\pi`. Writing
:math:`k_n = (n + \tfrac12)\pi + \delta_n` gives :math:`\sin\delta_n = (-1)^{n+1}
\operatorname{sech} k_n`, solved by fixed-point iteration (contraction factor
:math:`\le \operatorname{sech} k_1 < 0.02`) with :math:`\operatorname{sech} k = 2e^{-k} /
(1 + e^{-2k})`, which neither overflows nor cancels for large :math:`n`. Each root is
computed from its own index, so a single large :math:`n` costs no more than a small one
(:func:`free_beam_wavenumber`); for :math:`n \gtrsim 12`, :math:`|\delta_n| < 10^{-16} k_n`
and :math:`k_n` is :math:`(n + 1/2)\pi` to rounding.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from theory.parameters import INTEGER_MAX, require_integer, require_integers

__all__ = ["free_beam_wavenumber", "free_beam_wavenumbers", "free_beam_offset",
           "MAX_COUNT"]

#: Largest ``n`` of :func:`free_beam_wavenumbers` (the array of all roots up to it).
MAX_COUNT = 10**7


def _sech(k: np.ndarray) -> np.ndarray:
    e = np.exp(-k)
    return 2.0 * e / (1.0 + e * e)


def free_beam_offset(n: Any) -> np.ndarray:
    r"""The offsets :math:`\delta_n = k_n - (n + \tfrac12)\pi` of the free-beam roots
    [thesis eq. A.28].

    Fixed point of :math:`\delta = \arcsin((-1)^{n+1}\operatorname{sech}((n+\tfrac12)\pi
    + \delta))`, starting at 0 (converged to rounding in at most 40 steps).

    Parameters
    ----------
    n : int or array_like of int
        Root indices, integers in :math:`[1, 10^{15}]`.

    Returns
    -------
    ndarray
        :math:`\delta_n`, shape of ``n`` (:math:`\delta_1 = 0.01765\ldots`,
        :math:`|\delta_n| \approx 2 e^{-(n + 1/2)\pi}`).
    """
    j = require_integers("n", n, 1, INTEGER_MAX).astype(float)
    k0 = (j + 0.5) * np.pi
    sign = np.where(np.mod(j, 2.0) == 1.0, 1.0, -1.0)  # (-1)^(n+1)
    delta = np.zeros_like(k0)
    for _ in range(40):
        new = np.arcsin(sign * _sech(k0 + delta))
        if np.array_equal(new, delta):
            break
        delta = new
    return delta[()]


def free_beam_wavenumber(n: Any) -> np.ndarray:
    r"""The ``n``-th positive root :math:`k_n` of :math:`\cos k \cosh k = 1` [thesis eq. A.28].

    Parameters
    ----------
    n : int or array_like of int
        Root indices, integers in :math:`[1, 10^{15}]` (any order; only the roots asked
        for are computed).

    Returns
    -------
    ndarray
        :math:`k_n = (n + 1/2)\pi + \delta_n` (:func:`free_beam_offset`), shape of ``n``;
        :math:`k_1 = 4.730040744862704\ldots`.
    """
    j = require_integers("n", n, 1, INTEGER_MAX).astype(float)
    return ((j + 0.5) * np.pi + free_beam_offset(j))[()]


def free_beam_wavenumbers(n: int) -> np.ndarray:
    r"""The first ``n`` positive roots :math:`k_1 < \dots < k_n` of :math:`\cos k \cosh k = 1`
    [thesis eq. A.28]; :math:`k_1 = 4.730040744862704\ldots`.

    On an interval of length :math:`L` the free-beam eigenvalues are :math:`(k_n/L)^4`; on
    :math:`\xi \in [-\pi/2, \pi/2]`, :math:`\Lambda_n = (k_n/\pi)^4` [thesis eq. A.7].

    Parameters
    ----------
    n : int
        Number of roots, in [1, :data:`MAX_COUNT`] (use :func:`free_beam_wavenumber` for
        single large indices).

    Returns
    -------
    ndarray
        Shape ``(n,)``.
    """
    n = require_integer("n", n, 1, MAX_COUNT)
    return np.asarray(free_beam_wavenumber(np.arange(1, n + 1)))
