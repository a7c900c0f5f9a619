r"""Mean-field stability of a sedimenting suspension of weakly flexible fibers: its
parameters and base state [thesis 5.1-5.2, eq. 5.17-5.19].

Scales and parameters [thesis 5.1-5.2]
    Lengths are scaled by :math:`L`, times by :math:`8\pi\mu L^2/F_G`. A fiber of aspect
    ratio :math:`\epsilon` has :math:`\lambda_1 = c + 1`, :math:`\lambda_2 = c - 3`,
    :math:`\lambda_3 = 12(c - 1)` and the rotation coefficient :math:`A = 3(c - 7/2)/80`
    (spheroidal fiber, eq. 5.2). :math:`\mathcal N = 8\pi n L^3` is the effective volume
    fraction, :math:`Pe = F_G L / k_B T` the gravitational Peclet number [5.18] and

    .. math:: \eta = \frac{A\,Pe}{4\lambda_3\beta}

    the anisotropy of the base state [5.19, 6.1]. Growth rates and wavenumbers are scaled
    by the isotropic rigid-rod values [5.30, 5.34]
    :math:`\omega_m = \sqrt{\mathcal N\lambda_2/5}`, :math:`k_m = \sqrt{3\mathcal N/\lambda_2}`:
    :math:`\sigma = \omega_I/\omega_m`, :math:`k^* = k/k_m`.

Base state [5.17, 5.19]
    :math:`\Psi_0(\theta) = e^{-2\eta\cos^2\theta} / (2\pi Z)`, with
    :math:`Z(\eta) = \int_{-1}^{1} e^{-2\eta u^2}\,du`, normalized on the unit sphere.

The rest of chapter 5 builds on these: the averages :math:`\langle f\rangle_\eta` over the
base state and :math:`J_1, J_2, K_1, K_2, L_1, L_2` [5.42-5.43, 5.59-5.60, 5.63-5.64] are
in :mod:`theory.suspension_averages`; the dispersion relation of the base-state
instability (:math:`\beta, Pe \to \infty` at fixed :math:`\eta`, [5.29, 5.40-5.46]) in
:mod:`theory.suspension_dispersion`; the direct effects of finite :math:`\beta` and
:math:`Pe` (thesis 5.3.4-5.3.5, fig. 5.9) in :mod:`theory.suspension_direct_effects`.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike
from scipy import special

from .parameters import (
    ParameterTypeError,
    Slenderness,
    log_slenderness,
    require_broadcastable,
    require_finite,
    require_in_range,
    require_positive,
)
from .sedimentation import rotation_coefficient

__all__ = [
    "ETA_MAX",
    "N_MAX",
    "SuspensionCoefficients",
    "IsotropicScales",
    "coefficients",
    "require_eta",
    "require_beta",
    "require_Pe",
    "require_N",
    "anisotropy_parameter",
    "isotropic_scales",
    "base_state_normalization",
    "base_state",
]

#: Largest anisotropy accepted. Beyond it the base state is aligned to every digit
#: (:math:`\langle u^2\rangle = 1/4\eta < 10^{-300}`), and the coefficients
#: :math:`a + b\eta` of the averaged polynomials would approach the float range.
ETA_MAX = 1e300


# ----------------------------------------------------------------------------------------
# parameters
# ----------------------------------------------------------------------------------------
def _require_scalar(name, value):
    """A validated array ``value`` (of any real numbers) that must be 0-d."""
    if np.ndim(value) != 0:
        raise ParameterTypeError(f"{name} = {value!r} must be a scalar")
    return value


class SuspensionCoefficients:
    r"""The geometric constants of chapter 5 for aspect ratio ``epsilon`` [thesis 5.1, 5.12].

    Attributes ``c``, ``lambda1``, ``lambda2``, ``lambda3`` (from
    :class:`theory.parameters.Slenderness`) and ``A`` :math:`= 3(c - 7/2)/80` (eq. 5.2, the
    spheroidal fiber of chapter 4 with :math:`B = r^4`).
    """

    __slots__ = ("epsilon", "c", "lambda1", "lambda2", "lambda3", "A")

    def __init__(self, epsilon: float):
        _require_scalar("epsilon", log_slenderness(epsilon))   # named errors first
        slender = Slenderness(epsilon)
        self.epsilon = slender.epsilon
        self.c = slender.c
        self.lambda1 = slender.lambda1
        self.lambda2 = slender.lambda2
        self.lambda3 = slender.lambda3
        self.A = float(rotation_coefficient(self.epsilon, "uniform-material"))

    def __repr__(self) -> str:
        return (f"SuspensionCoefficients(epsilon={self.epsilon!r}, c={self.c:.6g}, "
                f"lambda2={self.lambda2:.6g}, lambda3={self.lambda3:.6g}, A={self.A:.6g})")


class IsotropicScales(NamedTuple):
    r"""Growth-rate and wavenumber scales of the isotropic rigid-rod suspension
    [thesis eq. 5.30, 5.34]."""

    omega_m: float
    k_m: float


def coefficients(epsilon: float = 0.01) -> SuspensionCoefficients:
    """The geometric constants of aspect ratio ``epsilon`` [thesis 5.1, 5.12].

    Parameters
    ----------
    epsilon : float
        Aspect ratio, a scalar in the range where :math:`A > 0` (``epsilon < 0.174``).

    Returns
    -------
    SuspensionCoefficients
        ``c``, ``lambda1``, ``lambda2``, ``lambda3`` and ``A``.
    """
    return SuspensionCoefficients(epsilon)


def require_beta(beta: ArrayLike) -> np.ndarray:
    """Validate the elasto-gravitation number: finite, ``beta > 0`` [thesis 5.1].

    Parameters
    ----------
    beta : array_like
        Elasto-gravitation number.

    Returns
    -------
    numpy.ndarray
        ``beta`` as a float array (``ValueError`` naming ``beta`` otherwise).
    """
    return require_positive("beta", beta, why="the elasto-gravitation number is positive "
                            "and finite")


def require_Pe(Pe: ArrayLike) -> np.ndarray:
    """Validate the Peclet number: finite, ``Pe > 0`` [thesis eq. 5.18].

    Parameters
    ----------
    Pe : array_like
        Gravitational Peclet number.

    Returns
    -------
    numpy.ndarray
        ``Pe`` as a float array (``ValueError`` naming ``Pe`` otherwise).
    """
    return require_positive("Pe", Pe, why="the Peclet number is positive and finite")


#: Largest effective volume fraction accepted (products such as k_m^2 lambda1 stay finite).
N_MAX = 1e300


def require_N(N: float) -> float:
    r"""Validate the effective volume fraction :math:`0 < \mathcal N = 8\pi nL^3 \le`
    ``N_MAX`` (1e300), a scalar.

    Parameters
    ----------
    N : float
        Effective volume fraction.

    Returns
    -------
    float
        ``N`` (``ValueError`` naming ``N`` otherwise).
    """
    arr = require_in_range("N", N, 0.0, N_MAX, high_open=False,
                           why="the effective volume fraction 8 pi n L^3 is positive")
    return float(_require_scalar("N", arr))


def require_eta(eta: ArrayLike) -> np.ndarray:
    """Validate the anisotropy parameter: ``0 <= eta <= ETA_MAX`` (1e300).

    Parameters
    ----------
    eta : array_like
        Anisotropy of the base state.

    Returns
    -------
    numpy.ndarray
        ``eta`` as a float array (``ValueError`` naming ``eta`` otherwise).
    """
    return require_in_range("eta", eta, 0.0, ETA_MAX, low_open=False, high_open=False,
                            why="eta = A Pe / (4 lambda3 beta) is non-negative; beyond 1e300 "
                                "the base state is aligned to every digit")


def anisotropy_parameter(Pe: ArrayLike, beta: ArrayLike,
                         epsilon: float = 0.01) -> np.ndarray | float:
    r"""The base-state anisotropy :math:`\eta = A\,Pe/(4\lambda_3\beta)` [thesis eq. 5.19, 6.1].

    Parameters
    ----------
    Pe : array_like
        Peclet number, positive and finite.
    beta : array_like
        Elasto-gravitation number, positive and finite.
    epsilon : float
        Aspect ratio (scalar).

    Returns
    -------
    numpy.ndarray or float
        :math:`\eta` (+inf where it exceeds the float range), broadcast over ``Pe``, ``beta``.
    """
    Pe, beta = require_Pe(Pe), require_beta(beta)
    k = coefficients(epsilon)
    require_broadcastable(Pe=Pe, beta=beta)
    with np.errstate(over="ignore"):
        return (k.A / (4.0 * k.lambda3) * (Pe / beta))[()]


def isotropic_scales(epsilon: float = 0.01, N: float = 1.0) -> IsotropicScales:
    r"""Scales of the isotropic rigid-rod suspension [thesis eq. 5.30, 5.34].

    .. math:: \omega_m = \sqrt{\mathcal N\lambda_2/5}, \qquad
              k_m = \sqrt{3\mathcal N/\lambda_2}.

    Parameters
    ----------
    epsilon : float
        Aspect ratio (scalar).
    N : float
        Effective volume fraction :math:`\mathcal N > 0` (scalar).

    Returns
    -------
    IsotropicScales
        ``(omega_m, k_m)``.
    """
    N = require_N(N)
    lam2 = coefficients(epsilon).lambda2
    return IsotropicScales(math.sqrt(lam2 / 5.0 * N), math.sqrt(3.0 / lam2 * N))


# ----------------------------------------------------------------------------------------
# base state
# ----------------------------------------------------------------------------------------
def _erf_over_x(x):
    """erf(x)/x, with its limit 2/sqrt(pi) at x = 0 (erf is accurate for tiny x)."""
    x = np.asarray(x, dtype=float)
    small = x < 1e-8
    safe = np.where(small, 1.0, x)
    return np.where(small, 2.0 / math.sqrt(math.pi) * (1.0 - x * x / 3.0),
                    special.erf(safe) / safe)


def base_state_normalization(eta: ArrayLike) -> np.ndarray | float:
    r"""Normalization of the base state [thesis eq. 5.19].

    .. math:: Z(\eta) = \int_{-1}^1 e^{-2\eta u^2}du = \sqrt{\pi/2\eta}\,\mathrm{erf}\sqrt{2\eta},

    with :math:`Z(0) = 2` and no cancellation at any ``eta``.

    Parameters
    ----------
    eta : array_like
        Anisotropy, :math:`0 \le \eta \le` ``ETA_MAX``.

    Returns
    -------
    numpy.ndarray or float
        :math:`Z(\eta)`, the shape of ``eta``.
    """
    eta = require_eta(eta)
    return (math.sqrt(math.pi) * _erf_over_x(np.sqrt(2.0 * eta)))[()]


def base_state(theta: ArrayLike, eta: ArrayLike) -> np.ndarray | float:
    r"""Base-state orientation distribution [thesis eq. 5.17, 5.19].

    .. math:: \Psi_0(\theta) = \frac{1}{2\pi}\frac{e^{-2\eta\cos^2\theta}}{Z(\eta)},
              \qquad \int_\Omega \Psi_0\,d\boldsymbol p = 1 .

    ``eta = 0`` is isotropic, :math:`1/4\pi`; as :math:`\eta\to\infty` it tends to
    :math:`\delta(\theta - \pi/2)/2\pi` (fibers perpendicular to gravity).

    Parameters
    ----------
    theta : array_like
        Polar angle from the vertical (finite).
    eta : array_like
        Anisotropy, :math:`0 \le \eta \le` ``ETA_MAX``.

    Returns
    -------
    numpy.ndarray or float
        :math:`\Psi_0`, broadcast over ``theta`` and ``eta``.
    """
    theta = require_finite("theta", theta)
    eta = require_eta(eta)
    require_broadcastable(theta=theta, eta=eta)
    u = np.cos(theta)
    return (np.exp(-2.0 * (eta * u * u)) / (2.0 * math.pi * base_state_normalization(eta)))[()]
