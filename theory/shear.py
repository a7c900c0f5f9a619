r"""Rigid rod in planar shear flow [thesis section 2.5.1].

Scene: a straight, inextensible filament with its centre on the plane of zero velocity
of the dimensionless shear flow :math:`\boldsymbol u_0 = (y, 0, 0)`; time is in units of
the inverse shear rate :math:`\dot\gamma^{-1}` and tension in units of
:math:`\kappa/L^2`. The filament is :math:`\boldsymbol x(s, t) = (1/2 - s)\,
\hat{\boldsymbol e}_\theta`, :math:`\hat{\boldsymbol e}_\theta = (\cos\theta, \sin\theta,
0)`, with arc length :math:`s \in [0, 1]` and :math:`\theta` the angle to the x axis.
Brownian forces and non-local hydrodynamics are neglected.

The slender-body coefficient is :math:`c = \ln(1/\epsilon^2)` (spheroidal filament).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from theory.parameters import (
    log_slenderness,
    require_finite,
    require_in_range,
    require_positive,
)

__all__ = ["rod_angle", "rod_angular_velocity", "rod_tension"]


def rod_angle(t: Any, theta0: Any) -> np.ndarray | float:
    r"""Orientation of a rigid rod in shear flow [thesis eq. 2.30].

    The angle obeys :math:`\theta_t = -\sin^2\theta` [thesis eq. 2.29], solved by

    .. math:: \cot\theta(t) = t + \cot\theta_0 .

    The branch of :math:`\cot^{-1}` is the one that keeps :math:`\theta` continuous in
    :math:`t` with :math:`\theta(0) = \theta_0`, for any real :math:`\theta_0`: writing
    :math:`\theta_0 = \theta_0' + n\pi` with :math:`\theta_0' \in [0, \pi)`,

    .. math:: \theta(t) = n\pi + \operatorname{arctan2}(\sin\theta_0',\,
              \cos\theta_0' + t \sin\theta_0'),

    which stays in :math:`[n\pi, (n+1)\pi]`; :math:`\theta_0' = 0` is a (semi-stable)
    fixed point. As :math:`t \to \infty`, :math:`\theta - n\pi \sim 1/t` is computed
    without cancellation.

    Parameters
    ----------
    t : array_like
        Time in units of :math:`1/\dot\gamma` (any finite real, also negative).
    theta0 : array_like
        Initial angle with the flow direction (any finite real).

    Returns
    -------
    theta : ndarray
        Broadcast shape of ``t`` and ``theta0``.
    """
    t = require_finite("t", t)
    theta0 = require_finite("theta0", theta0)
    sin0, cos0 = np.sin(theta0), np.cos(theta0)
    # Number n of half turns: the nearest multiple m of pi, minus one when theta0 lies just
    # below it (decided from the sign of the sine, not from theta0/pi, which misplaces
    # floats such as np.pi that are slightly below a multiple of pi).
    m = np.rint(theta0 / np.pi)
    parity_m = 1.0 - 2.0 * np.mod(m, 2.0)
    n = m - (parity_m * sin0 < 0)
    parity = 1.0 - 2.0 * np.mod(n, 2.0)
    s = parity * sin0  # sin(theta0') >= 0, with full relative accuracy
    c = parity * cos0
    x = c + t * s
    phi = np.arctan2(s, x)     # theta - n pi, in [0, pi]
    psi = np.arctan2(s, -x)    # pi - phi, accurate where phi is close to pi
    theta = np.where(phi <= 0.5 * np.pi, n * np.pi + phi, (n + 1.0) * np.pi - psi)
    return theta[()]


def rod_angular_velocity(theta: Any) -> np.ndarray | float:
    r"""Angular velocity of a rigid rod in shear flow [thesis eq. 2.29].

    .. math:: \frac{\partial\theta}{\partial t} = -\sin^2\theta .

    Parameters
    ----------
    theta : array_like
        Angle with the flow direction (finite).

    Returns
    -------
    float or ndarray
        :math:`\theta_t`, shape of ``theta``.
    """
    theta = require_finite("theta", theta)
    return (-np.sin(theta) ** 2)[()]


def rod_tension(s: Any, theta: Any, mu_bar: Any, epsilon: Any) -> np.ndarray | float:
    r"""Line tension of a rigid rod in shear flow [thesis eq. 2.28].

    .. math:: T(s) = \frac{\bar\mu \sin 2\theta}{8 (c - 1)}\, s (1 - s),
              \qquad c = \ln(1/\epsilon^2),

    the solution of :math:`-2(c-1) T_{ss} = \bar\mu\, \boldsymbol x_s \cdot \partial_s
    \boldsymbol u_0` with :math:`T(0) = T(1) = 0` [thesis eq. 2.27b]. Positive (tensile)
    in the first and third quadrants, compressive in the second and fourth.

    Parameters
    ----------
    s : array_like
        Arc length in [0, 1].
    theta : array_like
        Angle of the rod with the flow direction (finite).
    mu_bar : array_like
        Flow strength :math:`\bar\mu = 8\pi\mu\dot\gamma L^4/\kappa > 0` [thesis eq. 2.8].
    epsilon : array_like
        Aspect ratio in (0, 0.5).

    Returns
    -------
    T : ndarray
        Tension in units of :math:`\kappa/L^2`.
    """
    s = require_in_range("s", s, 0.0, 1.0, low_open=False, high_open=False)
    theta = require_finite("theta", theta)
    mu_bar = require_positive("mu_bar", mu_bar)
    c = log_slenderness(epsilon)
    # sin 2 theta as 2 sin cos: no overflow of 2 theta for |theta| near the float maximum
    sin2 = 2.0 * np.sin(theta) * np.cos(theta)
    return (mu_bar * sin2 * (s * (1.0 - s)) / (8.0 * (c - 1.0)))[()]
