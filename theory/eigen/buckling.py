r"""Buckling thresholds of a filament in compressional flow [thesis sect. 2.6.2].

Marginal stability of the linearized eq. (2.45) gives the eigenproblem [thesis eq. 2.46]

.. math:: \bar\mu_{cr}\, \mathcal L[\phi] = \lambda_1 \phi_{ssss}, \qquad
          \mathcal L[h] = h + \frac12 \frac{\lambda_1}{\lambda_1 + \lambda_2}
          \Big(s^2 - \frac14\Big) h_{ss} + s h_s,
          \qquad s \in [-\tfrac12, \tfrac12],

with free ends :math:`\phi'' = \phi''' = 0`, :math:`\lambda_1 = c + 1`,
:math:`\lambda_2 = c - 3`, :math:`c = \ln(1/\epsilon^2)` [thesis eq. 1.11]. With
:math:`r = \lambda_1/(\lambda_1 + \lambda_2)` and :math:`T = \frac r2 (\frac14 - s^2)`,
:math:`\mathcal L[h] = -(T h_s)_s + (1 - r) s h_s + h` (divergence form; :math:`T = 0` at
the ends), so the weak form is

.. math:: \lambda_1 \int \phi'' v''\, ds = \bar\mu \int \big[T \phi' v'
          + (1 - r) s \phi' v + \phi v\big]\, ds .

The rigid modes :math:`1, s` have :math:`\bar\mu = 0` and are reported separately; the
thresholds are the positive real eigenvalues, ascending. Young & Shelley [2007] (quoted in
thesis sect. 2.6.2) give :math:`\bar\mu_{cr} \approx 1478` at :math:`\epsilon = 0.01`.
Modes are normalized to :math:`\int \phi^2 ds = 1` with :math:`\phi(0) > 0` (even modes)
or :math:`\phi'(0) > 0` (odd modes).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from theory.eigen.problem import EigenProblem, Operator
from theory.eigen.result import EigenResult
from theory.eigen.solve import solve
from theory.parameters import Slenderness, require_in_range

__all__ = ["buckling_problem", "buckling_thresholds", "buckling_modes",
           "compression_growth_problem", "threshold_growth_coefficient",
           "RELATIVE_STEP_RANGE", "MU_BAR_MAX"]

#: Valid relative steps of :func:`threshold_growth_coefficient`: below 1e-8 the rounding
#: of the growth rates (about 1e-12 of the bending scale) over the step exceeds 1e-4
#: relative; above 0.5 the lower flow strength approaches 0.
RELATIVE_STEP_RANGE = (1e-8, 0.5)
#: Largest flow strength of :func:`compression_growth_problem` (the growth rates scale
#: like mu_bar; beyond it the eigenproblem's entries approach the float range).
MU_BAR_MAX = 1e150


def buckling_problem(epsilon: float = 0.01) -> EigenProblem:
    """The :class:`EigenProblem` of eq. (2.46) at aspect ratio ``epsilon``.

    Parameters
    ----------
    epsilon : float
        Aspect ratio, in (0, 0.5).

    Returns
    -------
    EigenProblem
        Weak form of :math:`\\bar\\mu_{cr}\\mathcal L[\\phi] = \\lambda_1\\phi_{ssss}` on
        :math:`[-1/2, 1/2]`, accepting positive real eigenvalues.
    """
    sl = Slenderness(epsilon)
    lam1, lam2 = sl.lambda1, sl.lambda2
    r = lam1 / (lam1 + lam2)

    def tension(s: np.ndarray) -> np.ndarray:
        return 0.5 * r * (0.5 - s) * (0.5 + s)

    def advection(s: np.ndarray) -> np.ndarray:
        return (1.0 - r) * s

    def accept(mu: np.ndarray) -> np.ndarray:
        # The thresholds are real; QZ leaves imaginary parts at the discretization's
        # rounding floor (condition ~ h^-4: ~1e-7 relative for FEM at 250 elements), so
        # "real" means |Im| below 1e-5 |mu|, far under any genuine complex pair.
        return (mu.real > 0) & (np.abs(mu.imag) <= 1e-5 * np.abs(mu))

    return EigenProblem(Operator(bending=lam1),
                        Operator(tension=tension, advection=advection, mass=1.0),
                        (-0.5, 0.5), accept=accept, degree=2, scale=1e3, phase_at=0.0,
                        name=f"buckling(epsilon={sl.epsilon:g})")


def buckling_modes(epsilon: float = 0.01, n_modes: int = 3, method: str = "galerkin",
                   rtol: float = 1e-10, **options: Any) -> EigenResult:
    r"""Thresholds :math:`\bar\mu_{cr}^{(n)}` and modes :math:`\phi^{(n)}` of eq. (2.46)
    [thesis eq. 2.46].

    Parameters
    ----------
    epsilon : float
        Aspect ratio, in (0, 0.5).
    n_modes : int
        Number of thresholds, in [1, 500].
    method : str
        ``"galerkin"``, ``"fem"`` or ``"fd"``.
    rtol : float
        Target relative drift, in [1e-16, 1).
    **options
        Passed to :func:`theory.eigen.solve.solve`.

    Returns
    -------
    EigenResult
        Thresholds (ascending), modes normalized to :math:`\int\phi^2 ds = 1`, errors.
    """
    return solve(buckling_problem(epsilon), n_modes, method, rtol=rtol, **options)


def buckling_thresholds(epsilon: float = 0.01, n_modes: int = 3, method: str = "galerkin",
                        rtol: float = 1e-10, **options: Any) -> np.ndarray:
    r"""The ``n_modes`` lowest critical flow strengths :math:`\bar\mu_{cr}^{(n)}`, ascending
    [thesis eq. 2.46]; see :func:`buckling_modes` for the modes and error indicators.

    Parameters
    ----------
    epsilon, n_modes, method, rtol, **options
        As in :func:`buckling_modes`.

    Returns
    -------
    ndarray
        The thresholds, shape ``(n_modes,)`` (fewer if not converged).
    """
    return buckling_modes(epsilon, n_modes, method, rtol, **options).eigenvalues


def compression_growth_problem(mu_bar: float, epsilon: float = 0.01) -> EigenProblem:
    r"""The linear growth-rate problem of eq. (2.45) without noise and nonlinearity
    [thesis sect. 2.6.2].

    :math:`\varsigma\phi = \bar\mu\mathcal L[\phi] - \lambda_1\phi_{ssss}`, free ends,
    ranked by decreasing real part. Its marginal curve :math:`\varsigma = 0` is
    eq. (2.46). The rigid modes (translation :math:`\varsigma = \bar\mu`, rotation
    :math:`2\bar\mu`) are reported separately.

    Parameters
    ----------
    mu_bar : float
        Flow strength, in :math:`(0, 10^{150}]`.
    epsilon : float
        Aspect ratio, in (0, 0.5).

    Returns
    -------
    EigenProblem
        The problem (``descending-real`` order).
    """
    mu = float(require_in_range("mu_bar", mu_bar, 0.0, MU_BAR_MAX, high_open=False))
    sl = Slenderness(epsilon)
    r = sl.lambda1 / (sl.lambda1 + sl.lambda2)

    def tension(s: np.ndarray) -> np.ndarray:
        return mu * 0.5 * r * (0.5 - s) * (0.5 + s)

    def advection(s: np.ndarray) -> np.ndarray:
        return mu * (1.0 - r) * s

    return EigenProblem(Operator(bending=-sl.lambda1, tension=tension, advection=advection,
                                 mass=mu), Operator(mass=1.0), (-0.5, 0.5),
                        order="descending-real", degree=2, scale=mu + sl.lambda1 * 500.0,
                        phase_at=0.0, name=f"compression-growth(mu_bar={mu:g})")


def threshold_growth_coefficient(epsilon: float = 0.01,
                                 relative_step: float = 1e-4) -> float:
    r"""Exact slope :math:`d\varsigma_1/d\bar\mu` of the first mode's growth rate at
    :math:`\bar\mu_{cr}` [thesis sect. 2.6.2].

    Central difference of the eigenvalue of :func:`compression_growth_problem` at
    :math:`\bar\mu_{cr}(1 \pm h)`; error :math:`O(h^2)`, below 1e-9 at the default step.
    Because :math:`\mathcal L` is not self-adjoint (its advection term), this is
    :math:`\langle\psi, \mathcal L\phi\rangle / \langle\psi, \phi\rangle` with the adjoint
    mode :math:`\psi`, not the thesis's projection :math:`\gamma = \lambda_1 A_1/\bar\mu_{cr}
    = \langle\phi, \mathcal L\phi\rangle` of eq. 2.48 (which assumes orthogonal modes).

    Parameters
    ----------
    epsilon : float
        Aspect ratio, in (0, 0.5).
    relative_step : float
        :math:`h`, in :data:`RELATIVE_STEP_RANGE` = [1e-8, 0.5).

    Returns
    -------
    float
        :math:`d\varsigma_1/d\bar\mu` at the first threshold.
    """
    step = float(require_in_range("relative_step", relative_step, *RELATIVE_STEP_RANGE,
                                  low_open=False,
                                  why="central-difference step relative to mu_cr"))
    mu_cr = float(buckling_thresholds(epsilon, 1)[0])
    h = step * mu_cr
    rates = [solve(compression_growth_problem(mu, epsilon), 1, rtol=1e-12, warn=False)
             .eigenvalues[0].real for mu in (mu_cr - h, mu_cr + h)]
    return float((rates[1] - rates[0]) / (2.0 * h))
