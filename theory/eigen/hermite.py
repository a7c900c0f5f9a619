r"""Hermite cubic finite elements (scikit-fem) for the weak form: an independent check.

The interval is split into ``n`` equal elements carrying ``skfem.ElementLineHermite``
(:math:`C^1` piecewise cubics; degrees of freedom: value and slope at the nodes). The
bilinear forms are those of :mod:`theory.eigen.problem`,

.. math:: k(v, u) = \int_a^b \big[B\, v'' u'' + T\, v' u' + v\, p\, u' + v\, q\, u\big]\, ds,

assembled with ``BilinearForm`` and the ``dd`` helper for second derivatives; the free
ends are natural, so no degree of freedom is constrained. Eigenvalue errors converge as
:math:`O(h^4)` (cubic elements, energy-norm error :math:`O(h^2)`, squared
[Strang & Fix 1973, ch. 6]). The matrices are sparse (banded): large ``n`` is solved by
shift-invert. Discrete functions are evaluated exactly as cubic Hermite splines.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import scipy.sparse as sp
from scipy.interpolate import CubicHermiteSpline
from skfem import Basis, BilinearForm, ElementLineHermite, MeshLine, asm
from skfem.helpers import dd, grad

from theory.eigen.base import Discrete, register, require_resolution
from theory.eigen.problem import EigenProblem, Operator, evaluate_coefficient, require_problem

__all__ = ["assemble_hermite"]


def _assemble(op: Operator, basis: Basis) -> sp.csc_matrix:
    terms = op.terms()

    def coef(name: str, w: Any) -> np.ndarray | None:
        return evaluate_coefficient(terms[name], w.x[0])

    def form(u: Any, v: Any, w: Any) -> Any:
        out = 0.0
        if "bending" in terms:
            out = out + coef("bending", w) * dd(u)[0, 0] * dd(v)[0, 0]
        if "tension" in terms:
            out = out + coef("tension", w) * grad(u)[0] * grad(v)[0]
        if "advection" in terms:
            out = out + coef("advection", w) * grad(u)[0] * v
        if "mass" in terms:
            out = out + coef("mass", w) * u * v
        return out

    # skfem's matrix is indexed [test, trial], like the Galerkin one.
    return asm(BilinearForm(form), basis).tocsc()


@register("fem", n_start=32, n_max=2048, grow=1.5, order=4.0,
          description="Hermite cubic finite elements (scikit-fem), sparse")
def assemble_hermite(problem: EigenProblem, n: int) -> Discrete:
    """Sparse FEM matrices of ``problem`` on ``n`` uniform elements.

    Parameters
    ----------
    problem : EigenProblem
        The problem.
    n : int
        Number of elements, in [2, 8192].

    Returns
    -------
    Discrete
        Sparse ``A``, ``B``, ``G`` (2 n + 2 unknowns) with a Hermite-spline evaluator.
    """
    problem = require_problem(problem)
    n = require_resolution("fem", n)
    a, b = problem.interval
    nodes = np.linspace(a, b, n + 1)
    basis = Basis(MeshLine(nodes), ElementLineHermite(), intorder=max(6, problem.degree + 6))
    A = _assemble(problem.lhs, basis)
    B = _assemble(problem.rhs, basis)
    G = asm(BilinearForm(lambda u, v, w: u * v), basis).tocsc()
    values, slopes = basis.nodal_dofs

    def evaluate(X: np.ndarray, pts: np.ndarray, derivative: int = 0) -> np.ndarray:
        X = np.asarray(X)
        spline = CubicHermiteSpline(nodes, X[values], X[slopes], axis=0)
        return spline(np.ravel(np.asarray(pts, dtype=float)), derivative)

    return Discrete(A, B, G, evaluate, n, sparse=True)
