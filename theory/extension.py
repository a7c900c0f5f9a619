r"""Straight filament on the extensional axis of a planar extensional flow [thesis 2.6.1].

Scene: the flow :math:`\boldsymbol u_0 = (x, -y, 0)` (dimensionless; dimensional
:math:`(\dot\gamma x, -\dot\gamma y, 0)`), a straight filament on the x axis with its
centre at the stagnation point, :math:`\boldsymbol x(s) = (s - 1/2, 0)` for arc length
:math:`s \in [0, 1]`, or :math:`x \in [-L/2, L/2]` in dimensional form. The steady
centerline equation reduces to :math:`\bar\mu \boldsymbol u_0 = -2(c-1) T_s
\boldsymbol x_s` [thesis eq. 2.37] with :math:`T(0) = T(1) = 0`.

Throughout, :math:`c = \ln(1/\epsilon^2)`, so that :math:`\ln(1/(\epsilon^2 e)) = c - 1`,
and :math:`\bar\mu = 8\pi\mu\dot\gamma L^4/\kappa` [thesis eq. 2.8].
"""

from __future__ import annotations

import numpy as np

from theory.parameters import (
    log_slenderness,
    require_finite,
    require_in_range,
    require_positive,
)

__all__ = [
    "stretched_tension",
    "stretched_tension_dimensional",
    "sigma_tilde",
    "sigma_tilde_dimensional",
]


def stretched_tension(s, mu_bar, epsilon):
    r"""Tension in a straight filament on the extensional axis [thesis eq. 2.38].

    .. math:: T(s) = \frac{\bar\mu}{4 (c - 1)}\, s (1 - s), \qquad s \in [0, 1],

    in units of :math:`\kappa/L^2`.

    Parameters
    ----------
    s : array_like
        Arc length in [0, 1].
    mu_bar : array_like
        Flow strength :math:`\bar\mu > 0`.
    epsilon : array_like
        Aspect ratio in (0, 0.5).
    """
    s = require_in_range("s", s, 0.0, 1.0, low_open=False, high_open=False)
    mu_bar = require_positive("mu_bar", mu_bar)
    c = log_slenderness(epsilon)
    return (mu_bar * (s * (1.0 - s)) / (4.0 * (c - 1.0)))[()]


def stretched_tension_dimensional(x, viscosity, strain_rate, length, epsilon):
    r"""Dimensional tension along the extensional axis [thesis eq. 2.39].

    .. math:: T(x) = \frac{2\pi\mu\dot\gamma}{\ln(1/(\epsilon^2 e))}
              \left[\frac{L^2}{4} - x^2\right], \qquad x \in [-L/2, L/2],

    equal to :func:`stretched_tension` times :math:`\kappa/L^2` with
    :math:`\bar\mu = 8\pi\mu\dot\gamma L^4/\kappa` and :math:`x = L(s - 1/2)`.

    Parameters
    ----------
    x : array_like
        Position along the filament, in [-length/2, length/2].
    viscosity, strain_rate, length : array_like
        :math:`\mu > 0`, :math:`\dot\gamma > 0` (extension along x), :math:`L > 0`,
        in any consistent units.
    epsilon : array_like
        Aspect ratio in (0, 0.5).
    """
    viscosity = require_positive("viscosity", viscosity)
    strain_rate = require_positive("strain_rate", strain_rate,
                                   why="the filament must lie on the extensional axis")
    length = require_positive("length", length)
    x = require_finite("x", x)
    half = 0.5 * length
    # The valid range of x depends on length (possibly an array), so check it here.
    ok = np.abs(x) <= half
    if not np.all(ok):
        xb, hb = np.broadcast_arrays(x, half)
        i = np.flatnonzero(~np.broadcast_to(ok, xb.shape))[0]
        xv, hv = float(xb.flat[i]), float(hb.flat[i])
        raise ValueError(f"x = {xv!r} is outside the valid range [{-hv:g}, {hv:g}] "
                         f"(the filament spans [-length/2, length/2])")
    c = log_slenderness(epsilon)
    # (L/2 - x)(L/2 + x) instead of L^2/4 - x^2: no cancellation near the ends.
    return (2.0 * np.pi * viscosity * strain_rate / (c - 1.0) * (half - x) * (half + x))[()]


def sigma_tilde(mu_bar, epsilon):
    r"""Tension-to-bending ratio :math:`\tilde\Sigma` [thesis eq. 2.40-2.41].

    .. math:: \tilde\Sigma = \frac{\bar\mu}{4\pi^4 \ln(1/(\epsilon^2 e))}
              = \frac{\bar\mu}{4\pi^4 (c - 1)} .

    This is the coefficient of the tension term in the rescaled eigenproblem
    :math:`W'''' - \tilde\Sigma[(\pi^2/4 - \xi^2) W']' = \Lambda W` [thesis eq. 2.40].
    Note: section 2.6.2 quotes Kantsler and Goldstein's
    :math:`\Sigma = \bar\mu/(4\lambda_1\pi^4)` with :math:`\lambda_1 = c + 1`, a different
    normalization that is not implemented here.

    Parameters
    ----------
    mu_bar : array_like
        Flow strength :math:`\bar\mu > 0`.
    epsilon : array_like
        Aspect ratio in (0, 0.5).
    """
    mu_bar = require_positive("mu_bar", mu_bar)
    c = log_slenderness(epsilon)
    return (mu_bar / (4.0 * np.pi**4 * (c - 1.0)))[()]


def sigma_tilde_dimensional(viscosity, strain_rate, length, bending_modulus, epsilon):
    r""":math:`\tilde\Sigma` from dimensional quantities [thesis eq. 2.41].

    .. math:: \tilde\Sigma = \frac{2\mu\dot\gamma L^4}{\pi^3 \kappa \ln(1/(\epsilon^2 e))},

    equal to :func:`sigma_tilde` at :math:`\bar\mu = 8\pi\mu\dot\gamma L^4/\kappa`.

    Parameters
    ----------
    viscosity, strain_rate, length, bending_modulus : array_like
        :math:`\mu, \dot\gamma, L, \kappa > 0` in consistent units.
    epsilon : array_like
        Aspect ratio in (0, 0.5).
    """
    viscosity = require_positive("viscosity", viscosity)
    strain_rate = require_positive("strain_rate", strain_rate,
                                   why="the filament must lie on the extensional axis")
    length = require_positive("length", length)
    bending_modulus = require_positive("bending_modulus", bending_modulus)
    c = log_slenderness(epsilon)
    # L^4/kappa grouped: both are small in SI units for biopolymers (1e-20 / 1e-26).
    return (2.0 * viscosity * strain_rate / (np.pi**3 * (c - 1.0))
            * (length**4 / bending_modulus))[()]
