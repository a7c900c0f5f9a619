r"""Second-order finite differences on a uniform grid (the thesis's method [thesis 4.4.2]).

Unknowns are the nodal values :math:`u_i = u(s_i)`, :math:`s_i = a + i h`,
:math:`i = 0 \dots n`, :math:`h = (b - a)/n`. The free-end conditions
:math:`u'' = u''' = 0` are imposed with two ghost points at each end,

.. math:: u_{-1} = 2 u_0 - u_1, \qquad u_{-2} = 4 u_0 - 4 u_1 + u_2

(and symmetrically at :math:`s_n`), from the centred stencils
:math:`(u_{1} - 2u_0 + u_{-1})/h^2 = 0` and :math:`(u_2 - 2u_1 + 2u_{-1} - u_{-2})/2h^3 = 0`.
The operator :math:`(B u'')'' - (T u')' + p u' + q u` is discretized in conservative form,

.. math:: \big[\delta^2 (B\, \delta^2 u)\big]_i
          - \frac{T_{i+1/2}(u_{i+1} - u_i) - T_{i-1/2}(u_i - u_{i-1})}{h^2}
          + p_i \frac{u_{i+1} - u_{i-1}}{2h} + q_i u_i ,

with :math:`\delta^2` the three-point second difference (for constant :math:`B` the usual
five-point fourth difference), at every node including the ends. All stencils are
second-order accurate, so eigenvalue errors are :math:`O(h^2)`. Discrete functions are
evaluated between nodes by the natural cubic spline (:math:`u'' = 0` at the ends).
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
from scipy.interpolate import CubicSpline

from theory.eigen.base import Discrete, register, require_resolution
from theory.eigen.problem import EigenProblem, Operator, evaluate_coefficient, require_problem
from theory.parameters import require_integer

__all__ = ["assemble_finite_difference", "ghost_extension"]


def ghost_extension(n: int) -> sp.csr_matrix:
    """Matrix ``E`` mapping nodal values ``u_0..u_n`` to ``u_{-2}..u_{n+2}`` (free ends).

    Parameters
    ----------
    n : int
        Number of intervals, in [2, 10^7].

    Returns
    -------
    scipy.sparse.csr_matrix
        Shape ``(n + 5, n + 1)``: the ghost values from the free-end stencils.
    """
    n = require_integer("n", n, 2, 10**7)
    rows: list[int] = []
    cols: list[int] = []
    vals: list[float] = []

    def put(r: int, c: int, v: float) -> None:
        rows.append(r)
        cols.append(c)
        vals.append(v)

    for i in range(n + 1):
        put(i + 2, i, 1.0)
    for r, coeffs in ((0, (4.0, -4.0, 1.0)), (1, (2.0, -1.0, 0.0))):
        for k, v in enumerate(coeffs):
            if v:
                put(r, k, v)
                put(n + 4 - r, n - k, v)
    return sp.csr_matrix((vals, (rows, cols)), shape=(n + 5, n + 1))


def _stencil(rows: int, cols: int, offsets: tuple[int, ...],
             weights: tuple[float, ...]) -> sp.csr_matrix:
    """``rows x cols`` matrix with constant ``weights`` on the diagonals ``offsets``."""
    return sp.diags([np.full(rows, w) for w in weights], offsets, shape=(rows, cols),
                    format="csr")


def _operator(op: Operator, a: float, h: float, n: int, E: sp.csr_matrix) -> sp.csc_matrix:
    """``(n+1) x (n+1)`` matrix of ``op``; extended index ``e = i + 2`` is node ``i``."""
    terms = op.terms()
    nodes = a + h * np.arange(n + 1)
    K = sp.csr_matrix((n + 1, n + 5))
    if "bending" in terms:
        d2 = _stencil(n + 3, n + 5, (0, 1, 2), (1.0, -2.0, 1.0)) / h**2  # nodes -1..n+1
        d2b = _stencil(n + 1, n + 3, (0, 1, 2), (1.0, -2.0, 1.0)) / h**2  # nodes 0..n
        Bv = evaluate_coefficient(terms["bending"], a + h * np.arange(-1, n + 2))
        K = K + d2b @ sp.diags(Bv) @ d2
    if "tension" in terms:
        grad = _stencil(n + 2, n + 5, (1, 2), (-1.0, 1.0)) / h  # (u_j - u_{j-1})/h, j=0..n+1
        div = _stencil(n + 1, n + 2, (0, 1), (-1.0, 1.0)) / h
        T = evaluate_coefficient(terms["tension"], a + h * (np.arange(n + 2) - 0.5))
        K = K - div @ sp.diags(T) @ grad
    if "advection" in terms:
        d1 = _stencil(n + 1, n + 5, (1, 3), (-0.5, 0.5)) / h
        K = K + sp.diags(evaluate_coefficient(terms["advection"], nodes)) @ d1
    if "mass" in terms:
        K = K + sp.diags(evaluate_coefficient(terms["mass"], nodes)) @ \
            _stencil(n + 1, n + 5, (2,), (1.0,))
    return sp.csc_matrix(K @ E)


@register("fd", n_start=64, n_max=4096, grow=1.5, order=2.0,
          description="second-order finite differences with ghost points, sparse")
def assemble_finite_difference(problem: EigenProblem, n: int) -> Discrete:
    """Sparse FD matrices of ``problem`` on ``n`` uniform intervals (``n + 1`` nodes).

    Parameters
    ----------
    problem : EigenProblem
        The problem.
    n : int
        Number of intervals, in [2, 16384].

    Returns
    -------
    Discrete
        Sparse ``A``, ``B`` (non-symmetric boundary rows) and the trapezoidal Gram matrix,
        with a natural-spline evaluator.
    """
    problem = require_problem(problem)
    n = require_resolution("fd", n)
    a, b = problem.interval
    h = (b - a) / n
    E = ghost_extension(n)
    A = _operator(problem.lhs, a, h, n, E)
    B = _operator(problem.rhs, a, h, n, E)
    w = np.full(n + 1, h)
    w[[0, -1]] = h / 2.0
    G = sp.diags(w).tocsc()
    nodes = a + h * np.arange(n + 1)

    def evaluate(X: np.ndarray, pts: np.ndarray, derivative: int = 0) -> np.ndarray:
        spline = CubicSpline(nodes, np.asarray(X), axis=0, bc_type="natural")
        return spline(np.ravel(np.asarray(pts, dtype=float)), derivative)

    return Discrete(A, B, G, evaluate, n, sparse=True, symmetric=False,
                    left_is_dual=True)
