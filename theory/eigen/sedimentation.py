r"""Linear eigenmodes of a sedimenting flexible filament, local theory [thesis sect. 4.4.2].

Keeping the local slender-body terms and :math:`B(s) = 1`, the shape perturbation obeys
eq. (4.68), :math:`u_t = (c+1)[(T_0 u_s)_s - \beta u_{ssss}] + (c-3) u_s` with
:math:`T_0 = s(1-s)(1-2s)`, and normal modes :math:`u = \varphi_n e^{\sigma_n t}` solve
[thesis eq. 4.69-4.70]

.. math:: \sigma_n \varphi_n = 2[c - 1 - 3(c+1) s(1-s)]\, \varphi_n'
          + (c+1)\big[s(1-s)(1-2s)\, \varphi_n'' - \beta \varphi_n''''\big],
          \qquad s \in [0, 1],

with :math:`\varphi'' = \varphi''' = 0` at both ends, :math:`c = \ln(1/\epsilon^2)` and the
elasto-gravitation number :math:`\beta > 0`. (Expanding :math:`(c+1)(T_0 u_s)_s +
(c-3)u_s` gives the printed advection coefficient, since :math:`T_0' = 1 - 6s(1-s)`.)
In the form of :mod:`theory.eigen.problem`: bending :math:`-(c+1)\beta`, tension
:math:`-(c+1) T_0` (zero at the ends, so the weak form has no boundary terms), advection
:math:`c - 3`. The operator is not self-adjoint and strongly non-normal for small
:math:`\beta`; eigenvalues are complex, ranked by decreasing real part. The constant mode
(:math:`\sigma = 0`) is rigid and reported separately. Below
:math:`\beta \approx 2.5\times10^{-4}` the thesis finds :math:`\sigma_1, \sigma_2` merging into a
complex-conjugate pair [thesis fig. 4.11-4.12]; :func:`sedimentation_merging_beta` locates
the merging.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from scipy.optimize import brentq

from theory.eigen.problem import EigenProblem, Operator
from theory.eigen.result import EigenResult
from theory.eigen.solve import solve
from theory.parameters import Slenderness, require_finite, require_in_range, require_integer

__all__ = ["sedimentation_problem", "sedimentation_modes", "sedimentation_merging_beta",
           "BETA_RANGE"]

#: Open range of the elasto-gravitation number beta.
BETA_RANGE = (0.0, 1e8)


def sedimentation_problem(beta: float, epsilon: float = 0.01) -> EigenProblem:
    r"""The :class:`EigenProblem` of eq. (4.69)-(4.70) [thesis eq. 4.69-4.70].

    Parameters
    ----------
    beta : float
        Elasto-gravitation number, in :data:`BETA_RANGE` = (0, 1e8).
    epsilon : float
        Aspect ratio, in (0, 0.5).

    Returns
    -------
    EigenProblem
        Non-self-adjoint problem on [0, 1], ranked by decreasing real part.
    """
    b = float(require_in_range("beta", beta, *BETA_RANGE,
                               why="the elasto-gravitation number is positive"))
    sl = Slenderness(epsilon)
    c = sl.c

    def tension(s: np.ndarray) -> np.ndarray:
        return -(c + 1.0) * s * (1.0 - s) * (1.0 - 2.0 * s)

    return EigenProblem(Operator(bending=-(c + 1.0) * b, tension=tension, advection=c - 3.0),
                        Operator(mass=1.0), (0.0, 1.0), order="descending-real", degree=3,
                        scale=c + 1.0,
                        name=f"sedimentation(beta={b:g}, epsilon={sl.epsilon:g})")


def sedimentation_modes(beta: float, epsilon: float = 0.01, n_modes: int = 4,
                        method: str = "galerkin", rtol: float = 1e-8,
                        **options: Any) -> EigenResult:
    r"""The ``n_modes`` eigenpairs :math:`(\sigma_n, \varphi_n)` of eq. (4.69) with the largest
    real parts (decreasing) [thesis eq. 4.69-4.70].

    Modes are normalized to :math:`\int_0^1 |\varphi|^2 ds = 1`; ``result.condition``
    holds the eigenvalue condition numbers (they diverge where :math:`\sigma_1, \sigma_2`
    merge).

    Parameters
    ----------
    beta : float
        Elasto-gravitation number, in (0, 1e8).
    epsilon : float
        Aspect ratio, in (0, 0.5).
    n_modes : int
        Number of eigenpairs, in [1, 500].
    method : str
        ``"galerkin"``, ``"fem"`` or ``"fd"``.
    rtol : float
        Target relative drift, in [1e-16, 1).
    **options
        Passed to :func:`theory.eigen.solve.solve`.

    Returns
    -------
    EigenResult
        Growth rates (complex in general) and modes.
    """
    return solve(sedimentation_problem(beta, epsilon), n_modes, method, rtol=rtol, **options)


def _imag_gap(beta: float, epsilon: float, resolution: int) -> float:
    """Signed distance from merging: :math:`\\sigma_1 - \\sigma_2` if real, else
    :math:`-2|\\mathrm{Im}\\,\\sigma_1|` (a continuous function crossing 0 at the merging)."""
    res = solve(sedimentation_problem(beta, epsilon), 2, "galerkin", rtol=1e-6,
                resolution=resolution)
    s1, s2 = res.eigenvalues[:2]
    if abs(complex(s1).imag) > 1e-9 * abs(s1):
        return -2.0 * abs(complex(s1).imag)
    return float(np.real(s1) - np.real(s2))


def sedimentation_merging_beta(epsilon: float = 0.01, bracket: Any = (1e-4, 1e-3), *,
                               resolution: int = 64, xtol: float = 1e-9) -> float:
    r"""The largest :math:`\beta` in ``bracket`` at which :math:`\sigma_1` and :math:`\sigma_2`
    merge into a complex-conjugate pair [thesis sect. 4.4.2: :math:`\beta \approx 2.5\times
    10^{-4}`], by Brent's method on :math:`\log\beta` of the real gap / imaginary part.

    At a merging (an exceptional point) :math:`\sigma_1 - \sigma_2 \propto
    \sqrt{\beta - \beta_*}`; the gap function changes sign there, and the root is located
    to ``xtol`` in :math:`\log\beta`.

    Parameters
    ----------
    epsilon : float
        Aspect ratio, in (0, 0.5).
    bracket : (low, high)
        Search interval of :math:`\beta`, :math:`0 < low < high < 10^8`.
    resolution : int
        Galerkin resolution of each solve, in [16, 400].
    xtol : float
        Tolerance in :math:`\log\beta`, in [1e-14, 0.1].

    Returns
    -------
    float
        The merging value :math:`\beta_*`.

    Raises
    ------
    ValueError
        If the bracket does not contain a merging (naming ``bracket``).
    """
    Slenderness(epsilon)
    ends = require_finite("bracket", bracket)
    if ends.shape != (2,):
        raise ValueError(f"bracket = {bracket!r} is outside the valid range: a pair "
                         "(low, high) of betas")
    lo, hi = (float(require_in_range("bracket", v, *BETA_RANGE)) for v in ends)
    if not lo < hi:
        raise ValueError(f"bracket = {bracket!r} is outside the valid range: low < high")
    resolution = require_integer("resolution", resolution, 16, 400)
    xtol = float(require_in_range("xtol", xtol, 1e-14, 0.1, low_open=False, high_open=False))
    grid = np.geomspace(lo, hi, 7)
    gaps = [_imag_gap(b, epsilon, resolution) for b in grid]
    for i in range(len(grid) - 1, 0, -1):
        if gaps[i] > 0 >= gaps[i - 1]:
            f = lambda lb: _imag_gap(math.exp(lb), epsilon, resolution)  # noqa: E731
            return math.exp(brentq(f, math.log(grid[i - 1]), math.log(grid[i]), xtol=xtol))
    raise ValueError(f"bracket = {bracket!r}: sigma_1, sigma_2 do not merge inside it "
                     f"(valid range: a bracket containing the merging)")
