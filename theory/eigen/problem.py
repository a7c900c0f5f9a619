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

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

Coefficient = float | Callable[[np.ndarray], np.ndarray] | None

__all__ = ["Operator", "EigenProblem", "evaluate_coefficient"]


def evaluate_coefficient(coef: Coefficient, s: np.ndarray) -> np.ndarray | None:
    """Values of a coefficient at the points ``s`` (``None`` stays ``None``)."""
    if coef is None:
        return None
    if callable(coef):
        return np.broadcast_to(np.asarray(coef(s), dtype=float), s.shape)
    return np.full(s.shape, float(coef))


@dataclass(frozen=True)
class Operator:
    r"""The operator :math:`(B u'')'' - (T u')' + p u' + q u` (see the module docstring)."""

    bending: Coefficient = None
    tension: Coefficient = None
    advection: Coefficient = None
    mass: Coefficient = None

    def terms(self) -> dict[str, Coefficient]:
        """The non-empty coefficient groups, by name."""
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
        The arc-length interval; the ends are free.
    order : {"ascending", "descending-real"}
        How eigenvalues are ranked: ascending real part (stiffness-type problems) or
        decreasing real part (growth rates).
    accept : callable, optional
        ``accept(lam) -> bool array``: which eigenvalues are physical (e.g. positive and
        real thresholds); the others are dropped before ranking.
    hermitian : bool
        Symmetric-definite problem (``rhs`` positive definite): solved with ``eigh``.
    norm_weight : float
        Eigenfunctions are normalized to ``norm_weight * int |u|^2 ds = 1``.
    degree : int
        Upper bound on the polynomial degree of the coefficients (quadrature exactness).
    scale : float
        Typical magnitude of the wanted eigenvalues: drift is measured relative to
        :math:`\max(|\lambda|, \text{scale})`, and it is the shift of the symmetric solver.
    phase_at : float, optional
        Fix the sign/phase of eigenfunctions by a real positive value at this point (the
        slope where the value vanishes, e.g. odd modes); default: by the end values.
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

    @property
    def length(self) -> float:
        return float(self.interval[1] - self.interval[0])

    def rank(self, lam: np.ndarray) -> np.ndarray:
        """Indices sorting ``lam`` by the problem's ``order`` (ties broken by imaginary part)."""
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
