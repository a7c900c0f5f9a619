r"""Fluctuation modes of a filament stretched by an extensional flow [thesis sect. 2.6.1, app. A].

The eigenproblem [thesis eq. 2.40, A.7]

.. math:: W'''' - \tilde\Sigma \Big[\Big(\frac{\pi^2}{4} - \xi^2\Big) W'\Big]' = \Lambda W,
          \qquad \xi \in [-\pi/2, \pi/2], \qquad W'' = W''' = 0 \text{ at } \xi = \pm\pi/2,

with :math:`\tilde\Sigma \ge 0` the dimensionless strain rate [thesis eq. 2.41] and the
normalization :math:`\frac1\pi \int W^2\, d\xi = 1` [thesis eq. A.16]. The operator is
self-adjoint and non-negative (the energy, eq. A.8-A.11). :math:`W = 1` (:math:`\Lambda=0`)
and :math:`W = \xi` (:math:`\Lambda = 2\tilde\Sigma`, since
:math:`[(\pi^2/4 - \xi^2)]' = -2\xi`) are exact rigid modes, reported separately. At
:math:`\tilde\Sigma = 0`, :math:`\Lambda_n = (k_n/\pi)^4` with :math:`k_n` the free-beam
wavenumbers [thesis eq. A.28]; with :math:`\xi = \pi x/2` the tension operator is
:math:`\tilde\Sigma` times Legendre's :math:`-[(1 - x^2) W_x]_x`, so
:math:`\Lambda_n \approx \tilde\Sigma (n+1)(n+2)` for :math:`\tilde\Sigma \gg 1`, with end
boundary layers of width :math:`\sim \tilde\Sigma^{-1/3}`.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from theory.eigen.problem import EigenProblem, Operator
from theory.eigen.result import EigenResult
from theory.eigen.solve import solve
from theory.parameters import require_in_range

__all__ = ["stretching_problem", "stretched_modes", "SIGMA_MAX"]

#: Largest strain rate sigma_tilde accepted (closed range [0, SIGMA_MAX]); the end boundary
#: layers have width ~ SIGMA_MAX^(-1/3) = 0.01 there.
SIGMA_MAX = 1e6


def stretching_problem(sigma_tilde: float) -> EigenProblem:
    r"""The :class:`EigenProblem` of eq. (2.40) at strain rate ``sigma_tilde`` [thesis eq. 2.40].

    Parameters
    ----------
    sigma_tilde : float
        :math:`\tilde\Sigma`, in [0, :data:`SIGMA_MAX`].

    Returns
    -------
    EigenProblem
        Symmetric-definite problem on :math:`[-\pi/2, \pi/2]`.
    """
    sig = float(require_in_range("sigma_tilde", sigma_tilde, 0.0, SIGMA_MAX, low_open=False,
                                 high_open=False, why="the strain rate is non-negative"))
    half = math.pi / 2.0

    def tension(xi: np.ndarray) -> np.ndarray:
        return sig * (half - xi) * (half + xi)

    return EigenProblem(Operator(bending=1.0, tension=tension if sig > 0 else None),
                        Operator(mass=1.0), (-half, half), hermitian=True,
                        norm_weight=1.0 / math.pi, degree=2, scale=5.0 + 6.0 * sig,
                        name=f"stretched(sigma_tilde={sig:g})")


def stretched_modes(sigma_tilde: float, n_modes: int = 4, method: str = "galerkin",
                    **options: Any) -> EigenResult:
    r"""The ``n_modes`` lowest bending eigenpairs :math:`(\Lambda_n, W^{(n)})` of eq. (2.40)
    [thesis eq. 2.40, A.7, A.16].

    The result's ``rigid_eigenvalues`` are :math:`0` and, for :math:`\tilde\Sigma > 0`,
    :math:`2\tilde\Sigma`.

    Parameters
    ----------
    sigma_tilde : float
        :math:`\tilde\Sigma`, in [0, :data:`SIGMA_MAX`].
    n_modes : int
        Number of eigenpairs, in [1, 500].
    method : str
        ``"galerkin"``, ``"fem"`` or ``"fd"``.
    **options
        Passed to :func:`theory.eigen.solve.solve` (``rtol``, ``resolution``, ...).

    Returns
    -------
    EigenResult
        Eigenvalues :math:`\Lambda_n` (ascending) and modes normalized by eq. A.16.
    """
    return solve(stretching_problem(sigma_tilde), n_modes, method, **options)
