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

import numpy as np

from theory.eigen.problem import EigenProblem, Operator
from theory.eigen.result import EigenResult
from theory.eigen.solve import solve
from theory.parameters import Slenderness

__all__ = ["buckling_problem", "buckling_thresholds", "buckling_modes",
           "compression_growth_problem", "threshold_growth_coefficient"]


def buckling_problem(epsilon: float = 0.01) -> EigenProblem:
    """The :class:`EigenProblem` of eq. (2.46) at aspect ratio ``epsilon``."""
    sl = Slenderness(epsilon)
    lam1, lam2 = sl.lambda1, sl.lambda2
    r = lam1 / (lam1 + lam2)

    def tension(s):
        return 0.5 * r * (0.5 - s) * (0.5 + s)

    def advection(s):
        return (1.0 - r) * s

    def accept(mu):
        # The thresholds are real; QZ leaves imaginary parts at the discretization's
        # rounding floor (condition ~ h^-4: ~1e-7 relative for FEM at 250 elements), so
        # "real" means |Im| below 1e-5 |mu|, far under any genuine complex pair.
        return (mu.real > 0) & (np.abs(mu.imag) <= 1e-5 * np.abs(mu))

    return EigenProblem(Operator(bending=lam1),
                        Operator(tension=tension, advection=advection, mass=1.0),
                        (-0.5, 0.5), accept=accept, degree=2, scale=1e3, phase_at=0.0,
                        name=f"buckling(epsilon={sl.epsilon:g})")


def buckling_modes(epsilon: float = 0.01, n_modes: int = 3, method: str = "galerkin",
                   rtol: float = 1e-10, **options) -> EigenResult:
    r"""Thresholds :math:`\bar\mu_{cr}^{(n)}` and modes :math:`\phi^{(n)}` of eq. (2.46) as an
    :class:`~theory.eigen.result.EigenResult` [thesis eq. 2.46]."""
    return solve(buckling_problem(epsilon), n_modes, method, rtol=rtol, **options)


def buckling_thresholds(epsilon: float = 0.01, n_modes: int = 3, method: str = "galerkin",
                        rtol: float = 1e-10, **options) -> np.ndarray:
    r"""The ``n_modes`` lowest critical flow strengths :math:`\bar\mu_{cr}^{(n)}`, ascending
    [thesis eq. 2.46]; see :func:`buckling_modes` for the modes and error indicators."""
    return buckling_modes(epsilon, n_modes, method, rtol, **options).eigenvalues


def compression_growth_problem(mu_bar: float, epsilon: float = 0.01) -> EigenProblem:
    r"""The linear growth-rate problem of eq. (2.45) without noise and nonlinearity,
    :math:`\varsigma\phi = \bar\mu\mathcal L[\phi] - \lambda_1\phi_{ssss}`, free ends,
    ranked by decreasing real part [thesis sect. 2.6.2]. Its marginal curve
    :math:`\varsigma = 0` is eq. (2.46). The rigid modes (translation
    :math:`\varsigma = \bar\mu`, rotation :math:`2\bar\mu`) are reported separately."""
    from theory.parameters import require_positive

    mu = float(require_positive("mu_bar", mu_bar))
    sl = Slenderness(epsilon)
    r = sl.lambda1 / (sl.lambda1 + sl.lambda2)

    def tension(s):
        return mu * 0.5 * r * (0.5 - s) * (0.5 + s)

    def advection(s):
        return mu * (1.0 - r) * s

    return EigenProblem(Operator(bending=-sl.lambda1, tension=tension, advection=advection,
                                 mass=mu), Operator(mass=1.0), (-0.5, 0.5),
                        order="descending-real", degree=2, scale=mu + sl.lambda1 * 500.0,
                        phase_at=0.0, name=f"compression-growth(mu_bar={mu:g})")


def threshold_growth_coefficient(epsilon: float = 0.01, relative_step: float = 1e-4) -> float:
    r"""Exact slope :math:`d\varsigma_1/d\bar\mu` of the first mode's growth rate at
    :math:`\bar\mu_{cr}` (central difference of the eigenvalue of
    :func:`compression_growth_problem`; error :math:`O(\text{step}^2)`, below 1e-9).

    Because :math:`\mathcal L` is not self-adjoint (its advection term), this is
    :math:`\langle\psi, \mathcal L\phi\rangle / \langle\psi, \phi\rangle` with the adjoint
    mode :math:`\psi`, not the thesis's projection :math:`\gamma = \lambda_1 A_1/\bar\mu_{cr}
    = \langle\phi, \mathcal L\phi\rangle` of eq. 2.48 (which assumes orthogonal modes).
    """
    mu_cr = float(buckling_thresholds(epsilon, 1)[0])
    h = relative_step * mu_cr
    rates = [solve(compression_growth_problem(mu, epsilon), 1, rtol=1e-12, warn=False)
             .eigenvalues[0].real for mu in (mu_cr - h, mu_cr + h)]
    return float((rates[1] - rates[0]) / (2.0 * h))
