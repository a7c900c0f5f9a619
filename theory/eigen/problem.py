r"""Problem description: a fourth-order linear eigenproblem on an interval.

An :class:`EigenProblem` is the pair of operators in

.. math:: \mathcal A[u] = \lambda\, \mathcal B[u], \qquad s \in [a, b],

each of the form (an :class:`Operator`)

.. math:: \mathcal K[u] = \big(B(s)\, u''\big)'' - \big(T(s)\, u'\big)' + p(s)\, u' + q(s)\, u,

with the four coefficient groups named ``bending`` (:math:`B`), ``tension`` (:math:`T`),
``advection`` (:math:`p`) and ``mass`` (:math:`q`). The ends are free,
:math:`u'' = u''' = 0` (force- and moment-free [thesis eq. 2.44, 4.70]), and the tension
vanishes there, :math:`T(a) = T(b) = 0`. Multiplying by a test function :math:`v` and
integrating by parts gives the weak form used by the Galerkin and finite-element
discretizations, in which the free-end conditions are natural (all boundary terms vanish):

.. math:: k(v, u) = \int_a^b \big[B\, v'' u'' + T\, v' u' + v\, p\, u' + v\, q\, u\big]\, ds .

A coefficient is a number, a callable ``f(s)`` (vectorized), or ``None`` (absent).
``degree`` bounds the polynomial degree of the coefficients, so that Gauss quadrature is
exact (non-polynomial coefficients are integrated to the quadrature's accuracy).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from theory.parameters import (
    ParameterTypeError,
    require_choice,
    require_finite,
    require_integer,
    require_positive,
)

Coefficient = float | Callable[[np.ndarray], np.ndarray] | None

__all__ = ["Operator", "EigenProblem", "Coefficient", "evaluate_coefficient", "require_problem",
           "ORDERS"]

#: How eigenvalues can be ranked.
ORDERS = ("ascending", "descending-real")


def evaluate_coefficient(coef: Coefficient, s: Any) -> np.ndarray | None:
    """Values of a coefficient at the points ``s``.

    Parameters
    ----------
    coef : float, callable or None
        A constant, a vectorized function of arc length, or ``None`` (absent).
    s : array_like
        Finite points.

    Returns
    -------
    ndarray or None
        The values, shape of ``s`` (``None`` stays ``None``).
    """
    _check_coefficient("coef", coef)
    s = require_finite("s", s)
    if coef is None:
        return None
    if callable(coef):
        return np.broadcast_to(np.asarray(coef(s), dtype=float), s.shape)
    return np.full(s.shape, float(coef))


def _check_coefficient(name: str, coef: Any) -> None:
    if coef is None or callable(coef):
        return
    require_finite(name, coef)
    if np.ndim(coef) != 0:
        raise ParameterTypeError(f"{name} = {coef!r} is not a coefficient (valid: a finite "
                                 "number, a vectorized callable or None)")


@dataclass(frozen=True)
class Operator:
    r"""The operator :math:`(B u'')'' - (T u')' + p u' + q u` (see the module docstring).

    Parameters
    ----------
    bending, tension, advection, mass : float, callable or None
        The coefficients :math:`B, T, p, q`: finite numbers, vectorized callables of arc
        length, or ``None`` (absent).
    """

    bending: Coefficient = None
    tension: Coefficient = None
    advection: Coefficient = None
    mass: Coefficient = None

    def __post_init__(self) -> None:
        for name in ("bending", "tension", "advection", "mass"):
            _check_coefficient(name, getattr(self, name))

    def terms(self) -> dict[str, Coefficient]:
        """The non-empty coefficient groups, by name.

        Returns
        -------
        dict
            ``{name: coefficient}`` for the coefficients that are not ``None``.
        """
        names = ("bending", "tension", "advection", "mass")
        return {n: getattr(self, n) for n in names if getattr(self, n) is not None}

    @property
    def symmetric(self) -> bool:
        """Whether the weak form is symmetric (no advection term)."""
        return self.advection is None


@dataclass(frozen=True)
class EigenProblem:
    r"""The eigenproblem :math:`\mathcal A[u] = \lambda \mathcal B[u]` on ``interval``.

    Parameters
    ----------
    lhs, rhs : Operator
        :math:`\mathcal A` and :math:`\mathcal B`.
    interval : (a, b)
        The arc-length interval, finite with :math:`a < b`; the ends are free.
    order : {"ascending", "descending-real"}
        How eigenvalues are ranked: ascending real part (stiffness-type problems) or
        decreasing real part (growth rates).
    accept : callable, optional
        ``accept(lam) -> bool array``: which eigenvalues are physical (e.g. positive and
        real thresholds); the others are dropped before ranking.
    hermitian : bool
        Symmetric-definite problem (``rhs`` positive definite): solved with ``eigh``.
    norm_weight : float
        Eigenfunctions are normalized to ``norm_weight * int |u|^2 ds = 1`` (positive).
    degree : int
        Upper bound on the polynomial degree of the coefficients (quadrature exactness),
        an integer in [0, 64].
    scale : float
        Typical magnitude of the wanted eigenvalues (positive): drift is measured relative
        to :math:`\max(|\lambda|, \text{scale})`, and it is the shift of the symmetric
        solver.
    phase_at : float, optional
        Fix the sign/phase of eigenfunctions by a real positive value at this point of the
        interval (the slope where the value vanishes, e.g. odd modes); default: by the end
        values.
    name : str
        A label.
    """

    lhs: Operator
    rhs: Operator
    interval: tuple[float, float] = (0.0, 1.0)
    order: str = "ascending"
    accept: Callable[[np.ndarray], np.ndarray] | None = None
    hermitian: bool = False
    norm_weight: float = 1.0
    degree: int = 4
    scale: float = 1.0
    phase_at: float | None = None
    name: str = field(default="eigenproblem")

    def __post_init__(self) -> None:
        for side in ("lhs", "rhs"):
            if not isinstance(getattr(self, side), Operator):
                raise ParameterTypeError(f"{side} = {getattr(self, side)!r} is not an "
                                         "Operator")
        ends = require_finite("interval", self.interval)
        if ends.shape != (2,) or not ends[0] < ends[1] or not math.isfinite(
                float(ends[1]) - float(ends[0])):
            raise ValueError(f"interval = {self.interval!r} is outside the valid range: "
                             "(a, b) with a < b, finite")
        object.__setattr__(self, "interval", (float(ends[0]), float(ends[1])))
        require_choice("order", self.order, ORDERS)
        if self.accept is not None and not callable(self.accept):
            raise ParameterTypeError(f"accept = {self.accept!r} is not callable")
        if not isinstance(self.hermitian, (bool, np.bool_)):
            raise ParameterTypeError(f"hermitian = {self.hermitian!r} is not a bool")
        object.__setattr__(self, "norm_weight",
                           float(require_positive("norm_weight", self.norm_weight)))
        object.__setattr__(self, "degree", require_integer("degree", self.degree, 0, 64))
        object.__setattr__(self, "scale", float(require_positive("scale", self.scale)))
        if self.phase_at is not None:
            a, b = self.interval
            at = require_finite("phase_at", self.phase_at)
            if at.ndim or not a <= float(at) <= b:
                raise ValueError(f"phase_at = {self.phase_at!r} is outside the valid range "
                                 f"[{a:g}, {b:g}] (a point of the interval)")
            object.__setattr__(self, "phase_at", float(at))

    @property
    def length(self) -> float:
        """Length :math:`b - a` of the interval."""
        return float(self.interval[1] - self.interval[0])

    def rank(self, lam: np.ndarray) -> np.ndarray:
        """Indices sorting ``lam`` by the problem's ``order`` (ties broken by imaginary part).

        Parameters
        ----------
        lam : array_like
            Eigenvalues.

        Returns
        -------
        ndarray of int
            The permutation; a conjugate pair ranks ``+`` before ``-``.
        """
        lam = np.asarray(lam, dtype=complex)
        if lam.size == 0:
            return np.zeros(0, dtype=int)
        key = lam.real if self.order == "ascending" else -lam.real
        idx = np.argsort(key, kind="stable")
        # A conjugate pair ranks + before - (its real parts may differ in the last bits).
        for i in range(idx.size - 1):
            x, y = lam[idx[i]], lam[idx[i + 1]]
            if x.imag < 0 < y.imag and abs(x - np.conj(y)) <= 1e-8 * max(abs(x), self.scale):
                idx[i], idx[i + 1] = idx[i + 1], idx[i]
        return idx


def require_problem(problem: Any) -> EigenProblem:
    """Validate that ``problem`` is an :class:`EigenProblem` and return it.

    Parameters
    ----------
    problem : object
        The candidate.

    Returns
    -------
    EigenProblem
        ``problem``.

    Raises
    ------
    ParameterTypeError
        Naming ``problem`` if it is not an :class:`EigenProblem`.
    """
    if not isinstance(problem, EigenProblem):
        raise ParameterTypeError(f"problem = {problem!r} is not an EigenProblem")
    return problem
