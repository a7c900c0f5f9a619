r"""Wavenumbers of the free-free beam [thesis eq. A.25-A.28].

The biharmonic problem :math:`W'''' = k^4 W` on :math:`[0, 1]` with free ends
:math:`W'' = W''' = 0` has the solvability condition [thesis eq. A.28]

.. math:: \cos k \cosh k = 1 \iff \cos k = \operatorname{sech} k,

with :math:`k_0 = 0` (the rigid modes) and :math:`k_n \simeq (n + 1/2)\pi`. Writing
:math:`k_n = (n + \tfrac12)\pi + \delta_n` gives :math:`\sin\delta_n = (-1)^{n+1}
\operatorname{sech} k_n`, solved by fixed-point iteration (contraction factor
:math:`\le \operatorname{sech} k_1 < 0.02`) with :math:`\operatorname{sech} k = 2e^{-k} /
(1 + e^{-2k})`, which neither overflows nor cancels for large :math:`n`.
"""

from __future__ import annotations

import numpy as np

from theory.parameters import require_integer

__all__ = ["free_beam_wavenumbers"]


def _sech(k: np.ndarray) -> np.ndarray:
    e = np.exp(-k)
    return 2.0 * e / (1.0 + e * e)


def free_beam_wavenumbers(n: int) -> np.ndarray:
    r"""The first ``n`` positive roots :math:`k_1 < \dots < k_n` of :math:`\cos k \cosh k = 1`
    [thesis eq. A.28]; :math:`k_1 = 4.730040744862704\ldots`.

    On an interval of length :math:`L` the free-beam eigenvalues are :math:`(k_n/L)^4`; on
    :math:`\xi \in [-\pi/2, \pi/2]`, :math:`\Lambda_n = (k_n/\pi)^4` [thesis eq. A.7].
    """
    n = require_integer("n", n, 1, 10**8)
    j = np.arange(1, n + 1)
    k0 = (j + 0.5) * np.pi
    sign = np.where(j % 2 == 1, 1.0, -1.0)  # (-1)^(j+1)
    delta = np.zeros(n)
    for _ in range(40):
        new = np.arcsin(sign * _sech(k0 + delta))
        if np.array_equal(new, delta):
            break
        delta = new
    return k0 + delta
