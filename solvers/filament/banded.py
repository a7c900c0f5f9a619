"""Factor-once, solve-many banded and tridiagonal systems (LAPACK ``gbtrf/gbtrs``,
``gttrf/gttrs``).

The filament's linear systems are solved once per step (local scenes) or once per GMRES
iteration as a preconditioner (non-local scenes); calling LAPACK directly keeps the
per-solve cost O(N) without scipy's input validation on every call.
"""

from __future__ import annotations

import numpy as np
from scipy.linalg import lapack

from ..errors import SolverError

__all__ = ["BandedLU", "TridiagonalLU"]


class BandedLU:
    """LU factors of a band matrix given in LAPACK general-band storage.

    ``ab`` has shape ``(2*kl + ku + 1, n)``: rows ``kl ..`` hold the matrix in the
    layout of :func:`scipy.linalg.solve_banded` (``A[i, j]`` at ``ab[kl + ku + i - j, j]``);
    the top ``kl`` rows are workspace for pivoting.
    """

    def __init__(self, ab: np.ndarray, kl: int, ku: int):
        self.kl, self.ku = kl, ku
        self.lu, self.piv, info = lapack.dgbtrf(ab, kl, ku, overwrite_ab=1)
        if info != 0:
            raise SolverError(f"singular banded system (LAPACK dgbtrf info={info})",
                              diagnostic="banded solve")

    def solve(self, rhs: np.ndarray) -> np.ndarray:
        b = rhs.reshape(rhs.shape[0], -1)
        x, info = lapack.dgbtrs(self.lu, self.kl, self.ku, b, self.piv)
        if info != 0:
            raise SolverError(f"banded solve failed (LAPACK dgbtrs info={info})",
                              diagnostic="banded solve")
        return x.reshape(rhs.shape)


class TridiagonalLU:
    """LU factors of the tridiagonal matrix with sub-, main and super-diagonals."""

    def __init__(self, lower: np.ndarray, diag: np.ndarray, upper: np.ndarray):
        *self.factors, info = lapack.dgttrf(lower, diag, upper)
        if info != 0:
            raise SolverError(f"singular tension system (LAPACK dgttrf info={info})",
                              diagnostic="tension equation")

    def solve(self, rhs: np.ndarray) -> np.ndarray:
        x, info = lapack.dgttrs(*self.factors, np.asarray(rhs, dtype=float))
        if info != 0:
            raise SolverError(f"tension solve failed (LAPACK dgttrs info={info})",
                              diagnostic="tension equation")
        return x
