"""The result of an interval eigenproblem solve: eigenvalues, modes, error indicators."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from theory.parameters import require_integer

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
    _vectors: np.ndarray = field(repr=False)
    _rigid_vectors: np.ndarray = field(repr=False)
    _evaluate: object = field(repr=False)

    def __len__(self) -> int:
        return len(self.eigenvalues)

    def _eval(self, vectors, n, s, derivative, what):
        n = require_integer(f"{what} index n", n, -len(vectors.T), len(vectors.T) - 1)
        derivative = require_integer("derivative", derivative, 0, 3)
        s_arr = np.asarray(s, dtype=float)
        values = self._evaluate(vectors[:, [n]], np.ravel(s_arr), derivative)[:, 0]
        return values.reshape(s_arr.shape)[()]

    def mode(self, n: int, s, derivative: int = 0):
        """The ``derivative``-th arc-length derivative of eigenfunction ``n`` at ``s``."""
        return self._eval(self._vectors, n, s, derivative, "mode")

    def modes(self, s, derivative: int = 0) -> np.ndarray:
        """All reported eigenfunctions at the points ``s``: shape ``(len(s), n_modes)``."""
        derivative = require_integer("derivative", derivative, 0, 3)
        return self._evaluate(self._vectors, np.ravel(np.asarray(s, dtype=float)),
                              derivative)

    def rigid_mode(self, n: int, s, derivative: int = 0):
        """Rigid eigenfunction ``n`` (constant or linear), normalized like the modes."""
        return self._eval(self._rigid_vectors, n, s, derivative, "rigid mode")
