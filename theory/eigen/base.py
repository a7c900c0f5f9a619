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
from typing import TYPE_CHECKING, Any, TypeAlias

import numpy as np
import scipy.sparse as sp

from theory.parameters import ParameterTypeError, require_choice, require_integer

if TYPE_CHECKING:
    from theory.eigen.problem import EigenProblem

__all__ = ["Discrete", "Discretization", "Matrix", "Evaluator", "register",
           "get_discretization", "require_resolution", "DISCRETIZATIONS"]

#: A dense array or a scipy sparse matrix.
Matrix: TypeAlias = "np.ndarray | sp.spmatrix | sp.sparray"
#: ``evaluate(X, s, derivative)``: derivative of the discrete functions with coefficient
#: columns ``X`` at the points ``s``, shape ``(len(s), X.shape[1])``.
Evaluator: TypeAlias = Callable[[np.ndarray, np.ndarray, int], np.ndarray]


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

    A: Matrix
    B: Matrix
    G: Matrix
    evaluate: Evaluator
    resolution: int
    sparse: bool
    symmetric: bool = True
    left_is_dual: bool = False

    @property
    def ndof(self) -> int:
        """Number of unknowns."""
        return int(self.A.shape[0])


@dataclass(frozen=True)
class Discretization:
    """A registered discretization.

    ``assemble(problem, n)`` builds the :class:`Discrete` problem; ``n_start`` and ``n_max``
    bound the automatic resolution, which multiplies ``n`` by ``grow`` at each step;
    ``n_limit`` is the largest resolution accepted at all (memory and time);
    ``order`` is the expected algebraic order of convergence (``None``: spectral).
    """

    name: str
    assemble: Callable[[EigenProblem, int], Discrete]
    n_start: int
    n_max: int
    grow: float = 1.5
    order: float | None = None
    description: str = ""
    n_limit: int = 0

    def __post_init__(self) -> None:
        if self.n_limit == 0:
            object.__setattr__(self, "n_limit", 4 * self.n_max)


DISCRETIZATIONS: dict[str, Discretization] = {}


def register(name: str, *, n_start: int, n_max: int, grow: float = 1.5,
             order: float | None = None, description: str = "",
             n_limit: int = 0) -> Callable[[Callable[[EigenProblem, int], Discrete]],
                                           Callable[[EigenProblem, int], Discrete]]:
    """Decorator registering ``assemble(problem, n) -> Discrete`` under ``name``.

    Parameters
    ----------
    name : str
        The ``method`` name of the discretization.
    n_start, n_max : int
        First and largest resolution of the automatic refinement.
    grow : float
        Refinement factor (> 1).
    order : float, optional
        Expected algebraic convergence order (``None``: spectral).
    description : str
        One line for listings.
    n_limit : int
        Largest resolution accepted at all (default ``4 n_max``).

    Returns
    -------
    callable
        The decorator; it returns ``assemble`` unchanged.
    """
    if not isinstance(name, str):
        raise ParameterTypeError(f"name = {name!r} is not a string (valid: a method name)")
    n_start = require_integer("n_start", n_start, 2)
    n_max = require_integer("n_max", n_max, n_start, why="at least n_start")
    n_limit = require_integer("n_limit", n_limit, 0)

    def wrap(assemble: Callable[[EigenProblem, int], Discrete]
             ) -> Callable[[EigenProblem, int], Discrete]:
        DISCRETIZATIONS[name] = Discretization(name, assemble, n_start, n_max, grow, order,
                                               description, n_limit)
        return assemble

    return wrap


def get_discretization(method: str) -> Discretization:
    """The discretization registered as ``method``.

    Parameters
    ----------
    method : str
        A key of :data:`DISCRETIZATIONS` (``"galerkin"``, ``"fem"``, ``"fd"``).

    Returns
    -------
    Discretization
        The registry entry.

    Raises
    ------
    ValueError
        Naming ``method`` and the registered names.
    """
    require_choice("method", method, DISCRETIZATIONS)
    return DISCRETIZATIONS[method]


def require_resolution(method: str, n: Any, low: int = 2) -> int:
    """Validate a resolution ``n`` of the discretization ``method``.

    Parameters
    ----------
    method : str
        A registered discretization.
    n : int
        The resolution, in [``low``, the discretization's ``n_limit``].
    low : int
        Smallest valid resolution.

    Returns
    -------
    int
        ``n``.
    """
    entry = get_discretization(method)
    return require_integer("n", n, low, entry.n_limit,
                           why=f"resolution of the {method!r} discretization")
