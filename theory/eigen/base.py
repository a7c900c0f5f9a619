"""Shared machinery of the discretizations: the discrete problem and the registry.

A discretization turns an :class:`~theory.eigen.problem.EigenProblem` at resolution ``n``
into a :class:`Discrete` problem :math:`A x = \\lambda B x` together with the Gram matrix
:math:`G` of the :math:`L^2` inner product (used for the eigenvector condition numbers)
and an evaluator of the discrete function with coefficient vector :math:`x` at arbitrary
points. Discretizations register themselves with :func:`register` (cf. Dedalus's
time-stepper registry) and are looked up by name with :func:`get_discretization`.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from theory.parameters import require_choice

__all__ = ["Discrete", "Discretization", "register", "get_discretization", "DISCRETIZATIONS"]


@dataclass
class Discrete:
    """A discretized eigenproblem at one resolution.

    ``A``, ``B``, ``G`` are dense arrays or scipy sparse matrices of size ``ndof``;
    ``evaluate(X, s, derivative)`` returns the ``derivative``-th arc-length derivative of
    the discrete functions with coefficient columns ``X`` at the points ``s``
    (shape ``(len(s), X.shape[1])``); ``symmetric``: symmetric problems give symmetric
    matrices (false for finite differences, whose boundary rows are one-sided);
    ``left_is_dual``: left eigenvectors are dual vectors :math:`G w` (collocation rows)
    rather than coefficients :math:`w` of the adjoint eigenfunction (weak forms).
    """

    A: object
    B: object
    G: object
    evaluate: Callable[[np.ndarray, np.ndarray, int], np.ndarray]
    resolution: int
    sparse: bool
    symmetric: bool = True
    left_is_dual: bool = False

    @property
    def ndof(self) -> int:
        return self.A.shape[0]


@dataclass(frozen=True)
class Discretization:
    """A registered discretization.

    ``assemble(problem, n)`` builds the :class:`Discrete` problem; ``n_start`` and ``n_max``
    bound the automatic resolution, which multiplies ``n`` by ``grow`` at each step;
    ``order`` is the expected algebraic order of convergence (``None``: spectral).
    """

    name: str
    assemble: Callable
    n_start: int
    n_max: int
    grow: float = 1.5
    order: float | None = None
    description: str = ""


DISCRETIZATIONS: dict[str, Discretization] = {}


def register(name: str, *, n_start: int, n_max: int, grow: float = 1.5,
             order: float | None = None, description: str = ""):
    """Decorator registering ``assemble(problem, n) -> Discrete`` under ``name``."""

    def wrap(assemble):
        DISCRETIZATIONS[name] = Discretization(name, assemble, n_start, n_max, grow, order,
                                               description)
        return assemble

    return wrap


def get_discretization(method: str) -> Discretization:
    """The discretization registered as ``method`` (``ValueError`` if unknown)."""
    require_choice("method", method, DISCRETIZATIONS)
    return DISCRETIZATIONS[method]
