"""The result of an interval eigenproblem solve: eigenvalues, modes, error indicators."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from theory.eigen.base import Evaluator
from theory.parameters import require_in_range, require_integer

__all__ = ["EigenResult"]


@dataclass
class EigenResult:
    r"""Converged eigenpairs of an :class:`~theory.eigen.problem.EigenProblem`.

    Attributes
    ----------
    eigenvalues : ndarray
        The requested (bending) eigenvalues, ranked by the problem's ``order``; real for
        real problems.
    errors : ndarray
        Error indicator per eigenvalue: the relative drift
        :math:`|\lambda_N - \lambda_{N'}| / \max(|\lambda_{N'}|, \text{scale})` between
        resolutions :math:`N` and :math:`N' \approx 1.5 N` (eigenvalues are those at
        :math:`N'`).
    condition : ndarray
        Eigenvalue condition numbers :math:`\kappa_n = \|y\|\,\|x\| / |y^H B x|` in the
        :math:`L^2` norm (:math:`x`, :math:`y` right and left eigenfunctions); 1 for a
        self-adjoint problem, large near a merging of eigenvalues; ``nan`` when the
        sparse solver (no left vectors) was used.
    rigid_eigenvalues : ndarray
        Eigenvalues of the rigid modes (eigenfunctions in :math:`\mathrm{span}\{1, s\}`).
    rejected : ndarray
        Eigenvalues at :math:`N'` rejected as spurious (drift above ``drift_tol``) that
        rank before the last reported eigenvalue.
    method, resolution, coarse_resolution, converged, wall_time
        The discretization, its resolutions :math:`N'` and :math:`N`, whether all reported
        eigenvalues met ``rtol`` with no rejected eigenvalue among them, and the solve time
        in seconds (all resolutions tried).
    rtol : float
        The requested relative accuracy.
    interval : (a, b)
        The interval of the problem; modes are evaluated on it.

    Eigenfunctions are normalized to ``norm_weight * int |u|^2 ds = 1`` with the phase
    fixed by the end value of larger modulus (left end on ties) being real positive;
    evaluate them with :meth:`mode` (0-based index).
    """

    eigenvalues: np.ndarray
    errors: np.ndarray
    condition: np.ndarray
    rigid_eigenvalues: np.ndarray
    rejected: np.ndarray
    method: str
    resolution: int
    coarse_resolution: int
    converged: bool
    wall_time: float
    rtol: float
    interval: tuple[float, float]
    _vectors: np.ndarray = field(repr=False)
    _rigid_vectors: np.ndarray = field(repr=False)
    _evaluate: Evaluator = field(repr=False)

    def __len__(self) -> int:
        return len(self.eigenvalues)

    def _points(self, s: Any) -> np.ndarray:
        a, b = self.interval
        return require_in_range("s", s, a, b, low_open=False, high_open=False,
                                why="a point of the problem's interval")

    def _eval(self, vectors: np.ndarray, n: Any, s: Any, derivative: Any,
              what: str) -> np.ndarray:
        count = vectors.shape[1]
        if count == 0:
            raise ValueError(f"{what} index n = {n!r} is outside the valid range: this "
                             f"result has no {what}s")
        n = require_integer(f"{what} index n", n, -count, count - 1)
        derivative = require_integer("derivative", derivative, 0, 3)
        s_arr = self._points(s)
        values = self._evaluate(vectors[:, [n]], np.ravel(s_arr), derivative)[:, 0]
        return values.reshape(s_arr.shape)[()]

    def mode(self, n: int, s: Any, derivative: int = 0) -> np.ndarray:
        """The ``derivative``-th arc-length derivative of eigenfunction ``n`` at ``s``.

        Parameters
        ----------
        n : int
            Mode index, ``0 <= n < len(self)`` (negative indices count from the end).
        s : array_like
            Points of the interval (finite, inside ``interval``).
        derivative : int
            Derivative order, 0 to 3.

        Returns
        -------
        ndarray or scalar
            Values, shape of ``s`` (complex for complex modes).
        """
        return self._eval(self._vectors, n, s, derivative, "mode")

    def modes(self, s: Any, derivative: int = 0) -> np.ndarray:
        """All reported eigenfunctions at the points ``s``.

        Parameters
        ----------
        s : array_like
            Points of the interval (finite, inside ``interval``).
        derivative : int
            Derivative order, 0 to 3.

        Returns
        -------
        ndarray
            Shape ``(len(s), n_modes)`` (``s`` flattened).
        """
        derivative = require_integer("derivative", derivative, 0, 3)
        return self._evaluate(self._vectors, np.ravel(self._points(s)), derivative)

    def rigid_mode(self, n: int, s: Any, derivative: int = 0) -> np.ndarray:
        """Rigid eigenfunction ``n`` (constant or linear), normalized like the modes.

        Parameters
        ----------
        n : int
            Index among the rigid modes.
        s : array_like
            Points of the interval.
        derivative : int
            Derivative order, 0 to 3.

        Returns
        -------
        ndarray or scalar
            Values, shape of ``s``.
        """
        return self._eval(self._rigid_vectors, n, s, derivative, "rigid mode")
