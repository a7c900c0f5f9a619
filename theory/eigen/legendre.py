r"""Legendre–Galerkin discretization of the weak form (the primary method).

On the reference interval :math:`x \in [-1, 1]` (mapped affinely onto :math:`[a, b]`) the
basis is

.. math:: \phi_0 = 1, \qquad \phi_1 = x, \qquad
          \phi_k'' = c_n P_n(x), \quad n = k - 2 \ge 0, \quad c_n = \sqrt{(2n+1)/2},

so that :math:`\int_{-1}^{1} \phi_j'' \phi_k''\,dx = \delta_{jk}` and the bending form of
a constant stiffness is diagonal. With :math:`(2n+1) P_n = P'_{n+1} - P'_{n-1}` the second
antiderivative is a three-term Legendre combination, for :math:`n \ge 2`

.. math:: \frac{\phi_k}{c_n} = \frac{P_{n+2} - P_n}{(2n+1)(2n+3)}
          - \frac{P_n - P_{n-2}}{(2n+1)(2n-1)},

which vanishes with its first derivative at :math:`x = \pm 1`; :math:`\phi_2 = c_0 (P_2 -
P_0)/3`, :math:`\phi_3 = c_1 (P_3 - 6 P_1)/15`. No boundary condition is imposed: the
free-end conditions are natural in the weak form (:mod:`theory.eigen.problem`). Legendre
values and derivatives come from the three-term recurrence and
:math:`D^m P_{j+1} = D^m P_{j-1} + (2j+1) D^{m-1} P_j`, which are stable, and the forms are
integrated by Gauss–Legendre quadrature, exact for polynomial coefficients of degree
``problem.degree``. Resolution ``n`` is the number of basis functions (degree ``n - 1``).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from scipy.special import roots_legendre

from theory.eigen.base import Discrete, register, require_resolution
from theory.eigen.problem import EigenProblem, Operator, evaluate_coefficient, require_problem
from theory.parameters import require_in_range, require_integer

__all__ = ["legendre_derivatives", "basis_coefficients", "basis_values", "assemble_galerkin",
           "MAX_DEGREE"]

#: Largest Legendre degree of :func:`legendre_derivatives` and basis size of
#: :func:`basis_coefficients` (memory of the value tables).
MAX_DEGREE = 100_000


def legendre_derivatives(x: Any, jmax: int, dmax: int) -> np.ndarray:
    """Values and derivatives of the Legendre polynomials by their recurrences.

    Parameters
    ----------
    x : array_like
        Points of the reference interval [-1, 1] (outside it the values grow like
        :math:`|x|^j` and overflow).
    jmax : int
        Largest degree, in [0, :data:`MAX_DEGREE`].
    dmax : int
        Largest derivative order, in [0, 8].

    Returns
    -------
    ndarray
        ``V[d, j, i] = P_j^{(d)}(x_i)`` for ``d <= dmax``, ``j <= jmax``.
    """
    x = np.ravel(require_in_range("x", x, -1.0, 1.0, low_open=False, high_open=False,
                                  why="the reference interval"))
    jmax = require_integer("jmax", jmax, 0, MAX_DEGREE)
    dmax = require_integer("dmax", dmax, 0, 8)
    V = np.zeros((dmax + 1, jmax + 1, x.size))
    V[0, 0] = 1.0
    if jmax >= 1:
        V[0, 1] = x
        if dmax >= 1:
            V[1, 1] = 1.0
    for j in range(1, jmax):
        V[0, j + 1] = ((2 * j + 1) * x * V[0, j] - j * V[0, j - 1]) / (j + 1)
        for d in range(1, dmax + 1):
            V[d, j + 1] = V[d, j - 1] + (2 * j + 1) * V[d - 1, j]
    return V


def basis_coefficients(N: int) -> np.ndarray:
    """Legendre coefficients of the Galerkin basis (module docstring).

    Parameters
    ----------
    N : int
        Number of basis functions, in [1, :data:`MAX_DEGREE`].

    Returns
    -------
    ndarray
        ``C[k, j]`` with :math:`\\phi_k = \\sum_j C_{kj} P_j`, ``k < N``; shape
        ``(N, max(N, 2))``.
    """
    N = require_integer("N", N, 1, MAX_DEGREE)
    C = np.zeros((N, max(N, 2)))
    C[0, 0] = 1.0
    if N > 1:
        C[1, 1] = 1.0
    for k in range(2, N):
        n = k - 2
        cn = math.sqrt((2 * n + 1) / 2.0)
        if n == 0:
            C[k, 2], C[k, 0] = cn / 3.0, -cn / 3.0
        elif n == 1:
            C[k, 3], C[k, 1] = cn / 15.0, -6.0 * cn / 15.0
        else:
            up = 1.0 / ((2 * n + 1) * (2 * n + 3))
            down = 1.0 / ((2 * n + 1) * (2 * n - 1))
            C[k, n + 2] = cn * up
            C[k, n] = -cn * (up + down)
            C[k, n - 2] = cn * down
    return C


def basis_values(N: int, x: Any, derivative: int) -> np.ndarray:
    """Values of the Galerkin basis functions on the reference interval.

    Parameters
    ----------
    N : int
        Number of basis functions, in [1, :data:`MAX_DEGREE`].
    x : array_like
        Finite points of [-1, 1].
    derivative : int
        Derivative order, in [0, 8].

    Returns
    -------
    ndarray
        ``Phi[k, i] = phi_k^{(derivative)}(x_i)``.
    """
    C = basis_coefficients(N)
    derivative = require_integer("derivative", derivative, 0, 8)
    V = legendre_derivatives(x, C.shape[1] - 1, derivative)
    return C @ V[derivative]


def _form(op: Operator, Phi: list[np.ndarray], s: np.ndarray, wJ: np.ndarray,
          J: float) -> np.ndarray:
    """The matrix ``K[test, trial]`` of the weak form of ``op`` at quadrature nodes ``s``."""
    d1, d2 = Phi[1] / J, Phi[2] / J**2
    K = np.zeros((Phi[0].shape[0],) * 2)
    pairs = {"bending": (d2, d2), "tension": (d1, d1), "advection": (Phi[0], d1),
             "mass": (Phi[0], Phi[0])}
    for name, coef in op.terms().items():
        test, trial = pairs[name]
        K += (test * (wJ * evaluate_coefficient(coef, s))) @ trial.T
    return K


@register("galerkin", n_start=24, n_max=400, grow=1.5, order=None, n_limit=4096,
          description="Legendre-Galerkin weak form, dense QZ / eigh")
def assemble_galerkin(problem: EigenProblem, n: int) -> Discrete:
    """Dense Galerkin matrices of ``problem`` with ``n`` basis functions.

    Parameters
    ----------
    problem : EigenProblem
        The problem.
    n : int
        Number of basis functions (polynomial degree ``n - 1``), in [2, 4096].

    Returns
    -------
    Discrete
        Dense ``A``, ``B`` and Gram matrix ``G``, with a polynomial evaluator.
    """
    problem = require_problem(problem)
    n = require_resolution("galerkin", n)
    a, b = problem.interval
    J = (b - a) / 2.0
    xq, wq = roots_legendre(n + problem.degree // 2 + 2)
    s = a + J * (xq + 1.0)
    C = basis_coefficients(n)
    V = legendre_derivatives(xq, C.shape[1] - 1, 2)
    Phi = [C @ V[d] for d in range(3)]
    wJ = wq * J
    A = _form(problem.lhs, Phi, s, wJ, J)
    B = _form(problem.rhs, Phi, s, wJ, J)
    G = (Phi[0] * wJ) @ Phi[0].T

    def evaluate(X: np.ndarray, pts: np.ndarray, derivative: int = 0) -> np.ndarray:
        x = 2.0 * (np.asarray(pts, dtype=float) - a) / (b - a) - 1.0
        V = legendre_derivatives(np.ravel(x), C.shape[1] - 1, derivative)
        return (C @ V[derivative]).T @ X / J**derivative

    return Discrete(A, B, G, evaluate, n, sparse=False)
