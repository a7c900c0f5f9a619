r"""Uniform arc-length grid and its second-order finite-difference operators.

The thesis's discretization [thesis section 2.3.1, Tornberg & Shelley 2004]: ``N``
equally spaced points :math:`s_j = j h`, :math:`h = 1/(N-1)`, second-order divided
differences, centered in the interior and skewed (one-sided, still second order) at
the ends.

The elastic force :math:`(B x_{ss})_{ss}` is discretized in conservative form,

.. math:: M_j = B_j (D_2 x)_j \ (1 \le j \le N-2), \qquad M_0 = M_{N-1} = 0,
          \qquad [(B x_{ss})_{ss}]_j = (D_2 M)_j,

where the outer :math:`D_2` uses the ghost value :math:`M_{-1} = M_1` (and likewise at
:math:`s = 1`). :math:`M = 0` is the moment-free condition :math:`B x_{ss} = 0`
[thesis eq. 2.3, 4.4] and the reflection is the force-free condition
:math:`(B x_{ss})_s = T x_s = 0` [eq. 2.3, 4.5] with :math:`T = 0` at the ends. For
constant :math:`B` this is exactly the centered stencil with ghost points eliminated by
:math:`x_{ss} = x_{sss} = 0`; for :math:`B = r^4`, which vanishes at the ends, the
moment condition holds by itself. The operator is the gradient of the discrete bending
energy :math:`\tfrac12 \sum_j h B_j |D_2 x_j|^2` with respect to the trapezoidal inner
product, hence symmetric and dissipative; its eigenvalues and solutions converge at
second order (see ``tests/solvers/test_grid.py``).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from fractions import Fraction
from functools import cache, cached_property

import numpy as np
import scipy.sparse as sp

from theory.parameters import require_integer

__all__ = ["Grid", "stencil_weights", "MIN_POINTS"]

#: The skewed fourth-derivative stencil needs six points; the tension equation needs an
#: interior. Fewer points cannot represent a bent filament.
MIN_POINTS = 8


@cache
def _exact_weights(offsets: tuple[int, ...], order: int) -> tuple[float, ...]:
    n = len(offsets)
    rows = [[Fraction(o) ** k for o in offsets] for k in range(n)]
    rhs = [Fraction(0)] * n
    rhs[order] = Fraction(math.factorial(order))
    # Gauss-Jordan elimination in exact arithmetic.
    aug = [row + [b] for row, b in zip(rows, rhs, strict=True)]
    for col in range(n):
        pivot = next(r for r in range(col, n) if aug[r][col] != 0)
        aug[col], aug[pivot] = aug[pivot], aug[col]
        lead = aug[col][col]
        aug[col] = [v / lead for v in aug[col]]
        for r in range(n):
            if r != col and aug[r][col] != 0:
                factor = aug[r][col]
                aug[r] = [a - factor * b for a, b in zip(aug[r], aug[col], strict=True)]
    return tuple(float(aug[r][n]) for r in range(n))


def stencil_weights(offsets: Sequence[int], order: int) -> np.ndarray:
    """Finite-difference weights (in units of ``h**-order``) on integer ``offsets``.

    Solves the moment (Vandermonde) conditions exactly in rational arithmetic, so the
    weights are exact.

    Parameters
    ----------
    offsets : sequence of int
        Stencil offsets in grid spacings (at least ``order + 1`` of them).
    order : int
        Derivative order.

    Returns
    -------
    numpy.ndarray
        One weight per offset.
    """
    return np.array(_exact_weights(tuple(int(o) for o in offsets), int(order)))


# Offsets of the second-order stencils: centered in the interior, skewed near the ends.
_CENTERED: dict[int, tuple[int, ...]] = {
    1: (-1, 0, 1), 2: (-1, 0, 1), 3: (-2, -1, 0, 1, 2), 4: (-2, -1, 0, 1, 2)}
# Offsets used at node 0 and node 1 (mirrored at the other end).
_SKEWED: dict[int, list[tuple[int, ...]]] = {
    1: [(0, 1, 2)],
    2: [(0, 1, 2, 3)],
    3: [(0, 1, 2, 3, 4), (-1, 0, 1, 2, 3)],
    4: [(0, 1, 2, 3, 4, 5), (-1, 0, 1, 2, 3, 4)],
}


def _derivative_matrix(n: int, h: float, order: int) -> sp.csr_matrix:
    rows, cols, vals = [], [], []

    def put(j, offsets):
        for o, w in zip(offsets, stencil_weights(offsets, order), strict=True):
            rows.append(j)
            cols.append(j + o)
            vals.append(w)

    skewed = _SKEWED[order]
    for j in range(n):
        near_start, near_end = j < len(skewed), n - 1 - j < len(skewed)
        if near_start:
            put(j, skewed[j])
        elif near_end:
            mirrored = tuple(-o for o in skewed[n - 1 - j])
            put(j, mirrored)
        else:
            put(j, _CENTERED[order])
    return sp.csr_matrix((np.array(vals) / h**order, (rows, cols)), shape=(n, n))


class Grid:
    """``N`` equally spaced nodes on ``s in [0, 1]`` with second-order operators.

    Attributes: ``N``, ``h``, ``s``, ``weights`` (trapezoidal rule), ``midpoint``
    (interpolation weights onto ``s = 1/2``).
    """

    def __init__(self, N: int):
        self.N = require_integer("N", N, MIN_POINTS,
                                 why="the skewed end stencils need at least eight points")
        self.h = 1.0 / (self.N - 1)
        self.s = np.linspace(0.0, 1.0, self.N)
        w = np.full(self.N, self.h)
        w[[0, -1]] = 0.5 * self.h
        self.weights = w

    # -- derivatives of nodal data (arrays of shape (N,) or (N, k)) --------------------
    @cached_property
    def _D(self):
        return {k: _derivative_matrix(self.N, self.h, k) for k in (1, 2, 3, 4)}

    def d(self, f: np.ndarray, order: int) -> np.ndarray:
        """Second-order ``order``-th derivative along the first axis."""
        return self._D[order] @ f

    def matrix(self, order: int) -> sp.csr_matrix:
        """The sparse ``order``-th derivative matrix."""
        return self._D[order]

    @cached_property
    def _stacked(self) -> sp.csr_matrix:
        return sp.vstack([self._D[k] for k in (1, 2, 3, 4)]).tocsr()

    def derivatives(self, f: np.ndarray) -> tuple[np.ndarray, ...]:
        """First to fourth derivatives of ``f`` in one sparse product."""
        return tuple(np.split(self._stacked @ f, 4))

    # -- conservative elastic operator (B x_ss)_ss with free-end conditions -------------
    def elastic_matrix(self, B_nodes: np.ndarray) -> sp.csr_matrix:
        """Pentadiagonal matrix of :math:`(B x_{ss})_{ss}` (module docstring)."""
        n, h2 = self.N, self.h**2
        inner = sp.diags([np.ones(n - 2), -2.0 * np.ones(n - 2), np.ones(n - 2)],
                         [0, 1, 2], shape=(n - 2, n)) / h2           # D2 at nodes 1..N-2
        moment = sp.diags(np.asarray(B_nodes, dtype=float)[1:-1]) @ inner  # M_1..M_{N-2}
        # Outer D2 acting on (M_0 = 0, M_1, ..., M_{N-2}, M_{N-1} = 0) with M_{-1} = M_1.
        outer = sp.lil_matrix((n, n - 2))
        for j in range(n):
            for k, w in ((j - 1, 1.0), (j, -2.0), (j + 1, 1.0)):
                if k == -1:
                    k = 1
                if k == n:
                    k = n - 2
                if 1 <= k <= n - 2:
                    outer[j, k - 1] += w
        return (sp.csr_matrix(outer) / h2 @ moment).tocsr()

    # -- quadrature and interpolation ----------------------------------------------------
    def integrate(self, f: np.ndarray) -> np.ndarray:
        """Trapezoidal rule over ``s`` (second order)."""
        return np.tensordot(self.weights, f, axes=(0, 0))

    @cached_property
    def midpoint(self) -> tuple[np.ndarray, np.ndarray]:
        """(indices, weights) that interpolate nodal data linearly onto ``s = 1/2``."""
        if self.N % 2:
            return np.array([self.N // 2]), np.array([1.0])
        return np.array([self.N // 2 - 1, self.N // 2]), np.array([0.5, 0.5])

    def at_midpoint(self, f: np.ndarray) -> np.ndarray:
        idx, w = self.midpoint
        return np.tensordot(w, f[idx], axes=(0, 0))

    def tangent_at_midpoint(self, x: np.ndarray) -> np.ndarray:
        """Second-order :math:`x_s(1/2)`: centered difference across the middle."""
        if self.N % 2:
            return self.d(x, 1)[self.N // 2]
        j = self.N // 2
        return (x[j] - x[j - 1]) / self.h
