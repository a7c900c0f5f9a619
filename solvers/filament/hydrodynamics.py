r"""Slender-body mobility: the local operator and the regularized non-local operator.

Local operator [thesis eq. 1.11]:
:math:`\Lambda[f] = (c+1) f + (c-3)\, x_s (x_s \cdot f)`.

Non-local operator, regularized [thesis eq. 2.18, Tornberg & Shelley 2004]:

.. math::
    \mathcal K_\delta[f](s) = \int_0^1 \left(
        \frac{I + \hat r \hat r}{\sqrt{|r|^2 + \delta^2}} \cdot f(s')
      - \frac{I + x_s x_s}{\sqrt{|s - s'|^2 + \delta^2}} \cdot f(s) \right) ds',
    \qquad r = x(s) - x(s'),

with :math:`\delta = 2\epsilon`. The regularization changes the operator of eq. 1.12 by
:math:`O(\epsilon^2 \log\epsilon)` in the interior of the filament and :math:`O(\epsilon)`
within a few :math:`\epsilon` of its ends [thesis section 2.3.1]; it also keeps
:math:`\Lambda + \mathcal K` positive at wavelengths shorter than the filament radius.

The integral is evaluated by the trapezoidal rule applied to the *combined* integrand,
which is smooth on the scale :math:`\delta`: the near-singular parts of the two terms
cancel, and at :math:`s' = s` the integrand vanishes (:math:`\hat r \to x_s`). The
quadrature error is :math:`O(h^2/\delta^2)` for :math:`h < \delta`; for coarser grids it
stays of the size of the regularization error itself. Assembling the :math:`3N \times 3N`
matrix and applying it both cost :math:`O(N^2)`.
"""

from __future__ import annotations

import numpy as np

__all__ = ["apply_local", "local_blocks", "NonlocalOperator"]


def local_blocks(c: np.ndarray, tangent: np.ndarray) -> np.ndarray:
    r"""Per-node 3x3 blocks of the local mobility :math:`\Lambda = (c+1) I + (c-3) t t^T`
    [thesis eq. 1.10].

    Parameters
    ----------
    c : numpy.ndarray
        Local coefficient at the nodes, shape (N,).
    tangent : numpy.ndarray
        Tangent at the nodes, shape (N, 3).

    Returns
    -------
    numpy.ndarray
        Shape (N, 3, 3).
    """
    eye = np.eye(3)
    return ((c + 1.0)[:, None, None] * eye
            + (c - 3.0)[:, None, None] * tangent[:, :, None] * tangent[:, None, :])


def apply_local(c: np.ndarray, tangent: np.ndarray, f: np.ndarray) -> np.ndarray:
    r"""The local mobility applied to a force density, :math:`\Lambda[f] = (c+1) f +
    (c-3)(t\cdot f)\, t` [thesis eq. 1.10], at every node.

    Parameters
    ----------
    c : numpy.ndarray
        Local coefficient at the nodes, shape (N,).
    tangent : numpy.ndarray
        Tangent at the nodes, shape (N, 3).
    f : numpy.ndarray
        Force density, shape (N, 3).

    Returns
    -------
    numpy.ndarray
        Shape (N, 3).
    """
    along = np.einsum("ij,ij->i", tangent, f)
    return (c + 1.0)[:, None] * f + ((c - 3.0) * along)[:, None] * tangent


class NonlocalOperator:
    r"""The matrix of :math:`\mathcal K_\delta` for one configuration ``x`` (``(N, 3)``).

    ``tangent`` is :math:`x_s` at the nodes (its dyad appears in the subtracted term and
    as the limit of :math:`\hat r \hat r` at :math:`s' = s`). The matrix is stored
    component-major, ``matrix[a*N + i, b*N + j]``, so that it is assembled from
    contiguous N x N blocks.
    """

    def __init__(self, s: np.ndarray, weights: np.ndarray, x: np.ndarray,
                 tangent: np.ndarray, delta: float):
        n = len(s)
        X = x.T
        r = X[:, :, None] - X[:, None, :]                      # r[a, i, j] = x_i - x_j
        r2 = np.einsum("aij,aij->ij", r, r)
        inv_dist = weights[None, :] / np.sqrt(r2 + delta**2)   # w_j / sqrt(|r|^2 + delta^2)
        np.fill_diagonal(r2, 1.0)                              # r_ii = 0: no dyad term there
        dyad = inv_dist / r2
        # M[a, i, b, j] = w_j (delta_ab + r_a r_b / |r|^2) / sqrt(|r|^2 + delta^2)
        M = np.empty((3, n, 3, n))
        for a in range(3):
            ra = r[a] * dyad
            for b in range(a, 3):
                np.multiply(ra, r[b], out=M[a, :, b, :])
                if a == b:
                    M[a, :, a, :] += inv_dist
                else:
                    M[b, :, a, :] = M[a, :, b, :]
        # Diagonal blocks: the limit r_hat -> x_s, minus the subtracted local integral.
        subtracted = (weights[None, :] / np.sqrt((s[:, None] - s[None, :]) ** 2 + delta**2))
        coef = weights / delta - subtracted.sum(axis=1)
        idx = np.arange(n)
        for a in range(3):
            for b in range(3):
                M[a, idx, b, idx] = coef * ((a == b) + tangent[:, a] * tangent[:, b])
        self.matrix = M.reshape(3 * n, 3 * n)

    def apply(self, f: np.ndarray) -> np.ndarray:
        r""":math:`\mathcal K_\delta[f]` for nodal forces ``f`` of shape ``(N, 3)``."""
        return (self.matrix @ f.T.reshape(-1)).reshape(3, -1).T
