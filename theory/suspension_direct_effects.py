r"""Direct effects of flexibility and Brownian motion on the suspension instability
[thesis 5.3.4, 5.3.5, fig. 5.9].

The base-state theory of :mod:`theory.suspension_dispersion` lets
:math:`\beta, Pe \to \infty` at fixed :math:`\eta = A\,Pe/4\lambda_3\beta`; flexibility and
rotary diffusion then act only through the anisotropy of :math:`\Psi_0`. Their *direct*
effects are the terms of order :math:`\beta^{-1}` and :math:`Pe^{-1}` of the eigenvalue
problem (5.25): with :math:`\beta^{-1} = (4\lambda_3\eta/A)Pe^{-1}` [thesis eq. 5.47] the
complex frequency is :math:`\omega = \omega_0 + Pe^{-1}\omega_1 + O(Pe^{-2})`, and projecting
on the adjoint gives :math:`\omega_1` in the long-wave limit [5.54-5.65] and the first-order
maximum growth rates [5.66-5.67], both stabilizing.

In the perfectly aligned state :math:`\Psi_0 = \delta(\theta - \pi/2)/2\pi` the problem is
solved exactly with flexibility [5.3.5]: for a wave :math:`\hat k = (\sin\alpha, 0, \cos\alpha)`

.. math:: \omega = -\lambda_1 k\cos\alpha - \frac{iA}{2\beta}
          + i\sqrt{\frac{A^2}{4\beta^2} + \frac{\lambda_2\mathcal N\sin^4\alpha}{2}}
          \qquad [\text{eq. 5.73-5.75}].

The phase diagram (fig. 5.9) sorts :math:`(\beta, Pe)` into the regimes (A)-(E) by which of
the base-state enhancement and the two direct effects changes :math:`\sigma_m` by more than
0.01. Scales and parameters are those of :mod:`theory.suspension`.

Erratum (the code follows the derivation)
    (5.56), hence (5.65): the O(k^2) coefficient of the denominator is
    :math:`\tfrac92 J_2`, not :math:`\tfrac38 J_2` (:func:`omega_1`).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike

from .parameters import require_broadcastable, require_in_range, require_positive
from .suspension import (
    ETA_MAX,
    anisotropy_parameter,
    coefficients,
    isotropic_scales,
    require_beta,
    require_eta,
    require_Pe,
)
from .suspension_averages import J1, J2, K1, K2, L1, L2
from .suspension_dispersion import long_wave_growth_rate

__all__ = [
    "aligned_frequency",
    "aligned_growth_rate",
    "omega_1",
    "brownian_max_growth_rate",
    "flexible_max_growth_rate",
    "PHASE_CONTOUR_LEVELS",
    "REGIME_THRESHOLD",
    "REGIMES",
    "DirectEffectSizes",
    "direct_effect_sizes",
    "regime",
    "asymptotic_max_growth_rate",
]


def _complex(re, im):
    """re + i im elementwise without ``1j * inf = nan + inf j``."""
    out = np.empty(np.broadcast_shapes(np.shape(re), np.shape(im)), dtype=complex)
    out.real, out.imag = re, im
    return out


# ----------------------------------------------------------------------------------------
# the perfectly aligned base state with flexibility [thesis 5.3.5]
# ----------------------------------------------------------------------------------------
def _require_alpha(alpha):
    return require_in_range("alpha", alpha, 0.0, math.pi, low_open=False, high_open=False,
                            why="the wave direction is measured from gravity")


def aligned_frequency(k_star: ArrayLike, beta: ArrayLike, epsilon: float = 0.01,
                      N: float = 1.0, alpha: ArrayLike = math.pi / 2) -> np.ndarray | complex:
    r"""Complex frequency of the growing mode of the perfectly aligned suspension
    :math:`\Psi_0 = \delta(\theta - \pi/2)/2\pi` with flexibility [thesis eq. 5.73, 5.75],
    normalized by :math:`\omega_m`, for a wave :math:`\hat k = (\sin\alpha, 0, \cos\alpha)`:

    .. math:: \omega = -\lambda_1 k\cos\alpha - \frac{iA}{2\beta}
              + i\sqrt{\frac{A^2}{4\beta^2} + \frac{\lambda_2\mathcal N\sin^4\alpha}{2}} .

    For a horizontal wave (``alpha = pi/2``) it follows from the ansatz
    :math:`\tilde\psi = f_1\delta + f_2\delta'` in (5.71)-(5.72):
    :math:`\Omega^2 + (A/\beta)\Omega - \lambda_2\mathcal N/2 = 0` with :math:`\omega = i\Omega`
    (re-derived in :mod:`theory.derivations.ch5_direct_effects`). The growth rate is
    evaluated as in :func:`aligned_growth_rate`.

    Parameters
    ----------
    k_star : array_like
        Normalized wavenumber :math:`k^* = k/k_m \ge 0`; it only enters the real part
        (vertical propagation).
    beta : array_like
        Elasto-gravitation number, positive and finite.
    epsilon : float
        Aspect ratio (scalar).
    N : float
        Effective volume fraction (scalar).
    alpha : array_like
        Angle of the wave vector from gravity, in :math:`[0, \pi]`.

    Returns
    -------
    numpy.ndarray or complex
        :math:`\omega/\omega_m`, broadcast over ``k_star``, ``beta``, ``alpha``.
    """
    k_star = require_positive("k_star", k_star, allow_zero=True)
    beta = require_beta(beta)
    alpha = _require_alpha(alpha)
    k = coefficients(epsilon)
    omega_m, k_m = isotropic_scales(epsilon, N)
    require_broadcastable(k_star=k_star, beta=beta, alpha=alpha)
    q = 2.5 * np.sin(alpha) ** 4                   # lambda2 N sin^4(alpha) / (2 omega_m^2)
    with np.errstate(over="ignore"):               # +-inf only where the value overflows
        x = k.A / (2.0 * omega_m) / beta           # x = inf (subnormal beta): growth 0
        growth = q / (x + np.hypot(x, np.sqrt(q)))  # -x + sqrt(x^2 + q), no cancellation
        real = k_star * (-k.lambda1 * k_m / omega_m * np.cos(alpha))
    return _complex(real, growth)[()]


def aligned_growth_rate(beta: ArrayLike, epsilon: float = 0.01, N: float = 1.0,
                        alpha: ArrayLike = math.pi / 2) -> np.ndarray | float:
    r"""Growth rate of the perfectly aligned suspension of flexible fibers
    [thesis eq. 5.74, 5.75]:

    .. math:: \sigma = -\frac{A}{2\omega_m\beta}
              + \sqrt{\frac{A^2}{4\omega_m^2\beta^2} + \frac52\sin^4\alpha},

    evaluated as :math:`\tfrac52\sin^4\alpha/(x + \sqrt{x^2 + \tfrac52\sin^4\alpha})`,
    :math:`x = A/2\omega_m\beta` (no cancellation for small beta, where
    :math:`\sigma \approx 5\omega_m\beta\sin^4\alpha/2A`). Independent of the wavenumber;
    tends to :math:`\sqrt{5/2}` [5.38] as :math:`\beta\to\infty`.

    Parameters
    ----------
    beta : array_like
        Elasto-gravitation number, positive and finite.
    epsilon : float
        Aspect ratio (scalar).
    N : float
        Effective volume fraction (scalar).
    alpha : array_like
        Angle of the wave vector from gravity, in :math:`[0, \pi]`.

    Returns
    -------
    numpy.ndarray or float
        :math:`\sigma`, broadcast over ``beta`` and ``alpha``.
    """
    return np.asarray(np.imag(aligned_frequency(0.0, beta, epsilon, N, alpha)))[()]


# ----------------------------------------------------------------------------------------
# direct effects of Brownian motion and flexibility [thesis 5.3.4]
# ----------------------------------------------------------------------------------------
def omega_1(k_star: ArrayLike, eta: ArrayLike, epsilon: float = 0.01,
            N: float = 1.0) -> np.ndarray | complex:
    r"""First-order correction :math:`\omega_1` of the complex frequency,
    :math:`\omega = \omega_0 + Pe^{-1}\omega_1 + O(Pe^{-2})` at fixed eta, in the long-wave
    limit [thesis eq. 5.65, corrected]:

    .. math:: \omega_1 = -i\frac{\lambda_3}{2}\frac{L_1}{J_1}
              - ik^2\Big[-\frac{\lambda_2\lambda_3}{\mathcal N}\frac{L_2}{J_1^2}
              + \frac{\lambda_1K_1}{J_1} + \frac{3\lambda_2}{4}\frac{K_2}{J_1}
              + \frac{9\lambda_2\lambda_3}{2\mathcal N}\frac{L_1J_2}{J_1^3}\Big] + O(k^4),

    in the thesis's units of time (:math:`8\pi\mu L^2/F_G`), with :math:`k = k^*k_m`; the
    growth-rate correction is :math:`\sigma_1 = \mathrm{Im}\,\omega_1/\omega_m`. Evaluated as
    :math:`-i[\tfrac{\lambda_3}{2}\tfrac{L_1}{J_1} + k^{*2}(3\lambda_3 M + k_m^2 R)]` with
    :math:`k^2\lambda_2\lambda_3/\mathcal N = 3k^{*2}\lambda_3` (no overflow for small
    :math:`\mathcal N`), :math:`M = \tfrac92 L_1J_2/J_1^3 - L_2/J_1^2`,
    :math:`R = \lambda_1K_1/J_1 + \tfrac34\lambda_2K_2/J_1`, as a purely imaginary number
    (a huge ``k_star`` gives :math:`\pm i\infty`, not nan).

    Erratum: the thesis prints the last coefficient as :math:`3/8` instead of :math:`9/2`.
    It comes from the denominator (5.56) of the projection (5.54), whose O(k^2) term is
    :math:`\tfrac92(\lambda_2/\omega_0)^2J_2k^2`, not :math:`\tfrac38(\ldots)`: the cubic
    term :math:`-4y^3` of :math:`(1+y)^{-2}` times the azimuthal average
    :math:`\langle\cos^4\phi\rangle = 3/8` gives
    :math:`\tfrac32\langle u^4(1-u^2)^2(3 + 4\eta(1-u^2))\rangle = \tfrac92 J_2` after
    one integration by parts. (5.58) and (5.62) are right as printed. At eta = 0 the
    corrected k*^2 coefficient of :math:`Pe(\sigma - \sigma_0)` is
    :math:`[\tfrac{60}{7}\lambda_3 - 3\mathcal N\lambda_1/\lambda_2 - \tfrac97\mathcal N]
    /\omega_m` (752.17 at epsilon = 0.01, N = 1; the printed form gives 1794), which the
    spectral solution of (5.25) and a direct quadrature of (5.54) reproduce.

    Parameters
    ----------
    k_star : array_like
        Normalized wavenumber :math:`k^* \ge 0`.
    eta : array_like
        Anisotropy, :math:`0 \le \eta \le` ``ETA_MAX``.
    epsilon : float
        Aspect ratio (scalar).
    N : float
        Effective volume fraction (scalar).

    Returns
    -------
    numpy.ndarray or complex
        :math:`\omega_1`, broadcast over ``k_star`` and ``eta``.
    """
    k_star = require_positive("k_star", k_star, allow_zero=True)
    eta = require_eta(eta)
    c = coefficients(epsilon)
    _, k_m = isotropic_scales(epsilon, N)
    require_broadcastable(k_star=k_star, eta=eta)
    j1, j2, k1, k2, l1, l2 = (f(eta) for f in (J1, J2, K1, K2, L1, L2))
    # k^2 [...] = k*^2 (3 lambda3 M + k_m^2 R): one bracket, so a huge k* gives +-inf
    bracket = (3.0 * c.lambda3 * (4.5 * l1 * j2 / j1**3 - l2 / j1**2)
               + k_m**2 * (c.lambda1 * k1 / j1 + 0.75 * c.lambda2 * k2 / j1))
    with np.errstate(over="ignore"):               # +-inf only where the value overflows
        imag = -(0.5 * c.lambda3 * l1 / j1 + k_star * (k_star * bracket))
    return _complex(np.zeros_like(imag), imag)[()]


def brownian_max_growth_rate(Pe: ArrayLike, eta: ArrayLike, epsilon: float = 0.01,
                             N: float = 1.0) -> np.ndarray | float:
    r"""Maximum growth rate with the direct effect of Brownian motion [thesis eq. 5.66]:

    .. math:: \sigma_m^{Pe}(Pe;\eta) = \sigma_m(\eta)
              - \frac{\lambda_3}{2\omega_m}\frac{L_1}{J_1}Pe^{-1} + O(Pe^{-2}).

    At eta = 0 (:math:`L_1/J_1 = 6`) it is the first term of the exact isotropic Brownian
    result :math:`\sigma = -x + \sqrt{x^2 + 1}`, :math:`x = 3\lambda_3/\omega_m Pe`.

    Parameters
    ----------
    Pe : array_like
        Peclet number, positive and finite.
    eta : array_like
        Anisotropy, :math:`0 \le \eta \le` ``ETA_MAX``.
    epsilon : float
        Aspect ratio (scalar).
    N : float
        Effective volume fraction (scalar).

    Returns
    -------
    numpy.ndarray or float
        :math:`\sigma_m^{Pe}` (-inf where the correction overflows), broadcast over
        ``Pe`` and ``eta``.
    """
    Pe = require_Pe(Pe)
    eta = require_eta(eta)
    c = coefficients(epsilon)
    omega_m, _ = isotropic_scales(epsilon, N)
    require_broadcastable(Pe=Pe, eta=eta)
    with np.errstate(over="ignore"):       # L1/J1 >= 6 last: inf only if the value is
        correction = c.lambda3 / (2.0 * omega_m) / Pe * (L1(eta) / J1(eta))
    return (long_wave_growth_rate(eta) - correction)[()]


def flexible_max_growth_rate(beta: ArrayLike, eta: ArrayLike, epsilon: float = 0.01,
                             N: float = 1.0) -> np.ndarray | float:
    r"""Maximum growth rate with the direct effect of flexibility [thesis eq. 5.67]:

    .. math:: \sigma_m^{\beta}(\beta;\eta) = \sigma_m(\eta)
              - \frac{A}{8\omega_m\eta}\frac{L_1}{J_1}\beta^{-1} + O(\beta^{-2}),

    (5.66) with :math:`Pe^{-1} = A\beta^{-1}/4\lambda_3\eta`; as :math:`\eta\to\infty`
    (:math:`L_1/J_1 \to 4\eta`) the correction tends to :math:`-A/2\omega_m\beta`, the
    first-order term of (5.74).

    Parameters
    ----------
    beta : array_like
        Elasto-gravitation number, positive and finite.
    eta : array_like
        Anisotropy, :math:`0 < \eta \le` ``ETA_MAX`` (at eta = 0 the fixed-eta expansion
        has Pe = 0).
    epsilon : float
        Aspect ratio (scalar).
    N : float
        Effective volume fraction (scalar).

    Returns
    -------
    numpy.ndarray or float
        :math:`\sigma_m^{\beta}` (-inf where the correction overflows), broadcast over
        ``beta`` and ``eta``.
    """
    beta = require_beta(beta)
    eta = require_eta(eta)
    eta = require_positive("eta", eta, why="at eta = 0 the fixed-eta expansion has Pe = 0")
    c = coefficients(epsilon)
    omega_m, _ = isotropic_scales(epsilon, N)
    require_broadcastable(beta=beta, eta=eta)
    with np.errstate(over="ignore"):       # (L1/J1)/eta ~ 4 for large eta: no overflow
        correction = c.A / (8.0 * omega_m) / beta * (L1(eta) / J1(eta) / eta)
    return (long_wave_growth_rate(eta) - correction)[()]


# ----------------------------------------------------------------------------------------
# the phase diagram [thesis fig. 5.9]
# ----------------------------------------------------------------------------------------
#: Contour levels of the maximum growth rate in fig. 5.9: negative / positive (0),
#: the band of width 0.01 around the rigid-rod value 1 that defines regime (A), and two
#: levels of the base-state enhancement (up to sqrt(5/2) = 1.58).
PHASE_CONTOUR_LEVELS = (0.0, 0.99, 1.01, 1.2, 1.4)
#: Size of an effect on sigma_m below which fig. 5.9 calls it negligible (the thesis's
#: "departure of +-0.01 from unity" that defines regime (A)).
REGIME_THRESHOLD = 0.01
#: The regimes of fig. 5.9, by letter.
REGIMES = {
    "A": "near-isotropic base state, negligible direct effects: rigid-rod dynamics",
    "B": "anisotropic base state, negligible direct effects: self-similar enhancement",
    "C": "stabilization by the direct effect of flexibility",
    "D": "stabilization by the direct effect of rotational diffusion",
    "E": "combined direct effects of flexibility and Brownian motion",
}


class DirectEffectSizes(NamedTuple):
    """The sizes of the two direct effects on sigma_m [thesis 5.3.4]."""

    brownian: np.ndarray | float
    flexibility: np.ndarray | float


def direct_effect_sizes(beta: ArrayLike, Pe: ArrayLike, epsilon: float = 0.01,
                        N: float = 1.0) -> DirectEffectSizes:
    r"""The sizes of the two direct (stabilizing) effects on :math:`\sigma_m` [thesis 5.3.4]:
    Brownian :math:`3\lambda_3/(\omega_m Pe)` (the isotropic limit of (5.66),
    :math:`L_1/J_1 = 6`) and flexibility :math:`A/(2\omega_m\beta)` (the aligned limit of
    (5.67) and (5.74)).

    Parameters
    ----------
    beta : array_like
        Elasto-gravitation number, positive and finite.
    Pe : array_like
        Peclet number, positive and finite.
    epsilon : float
        Aspect ratio (scalar).
    N : float
        Effective volume fraction (scalar).

    Returns
    -------
    DirectEffectSizes
        ``(brownian, flexibility)`` (+inf where a size exceeds the float range).
    """
    beta, Pe = require_beta(beta), require_Pe(Pe)
    c = coefficients(epsilon)
    omega_m, _ = isotropic_scales(epsilon, N)
    with np.errstate(over="ignore"):
        return DirectEffectSizes((3.0 * c.lambda3 / omega_m / Pe)[()],
                                 (c.A / (2.0 * omega_m) / beta)[()])


def regime(beta: ArrayLike, Pe: ArrayLike, epsilon: float = 0.01, N: float = 1.0,
           threshold: ArrayLike = REGIME_THRESHOLD) -> np.ndarray | str:
    r"""The region (A)-(E) of the phase diagram [thesis fig. 5.9] at ``(beta, Pe)``.

    The thesis draws its boundaries "only to guide the eye"; this makes them definite with
    one rule: an effect is significant when it changes :math:`\sigma_m` by more than
    ``threshold`` (0.01, the thesis's width of regime A). With the direct effects of
    :func:`direct_effect_sizes` and the base-state enhancement
    :math:`\sigma_m(\eta) - 1` (5.41): (A) none significant; (B) only the base state;
    (C) flexibility, not Brownian motion; (D) Brownian motion, not flexibility; (E) both.
    Beyond :math:`\eta` = ``ETA_MAX`` the enhancement is taken at ``ETA_MAX``, where it
    equals its limit :math:`\sqrt{5/2} - 1` to rounding.

    Parameters
    ----------
    beta : array_like
        Elasto-gravitation number, positive and finite.
    Pe : array_like
        Peclet number, positive and finite.
    epsilon : float
        Aspect ratio (scalar).
    N : float
        Effective volume fraction (scalar).
    threshold : array_like
        Size of a significant effect, positive (broadcast with ``beta`` and ``Pe``).

    Returns
    -------
    numpy.ndarray or str
        One-letter regime names (see :data:`REGIMES`), broadcast over ``beta`` and ``Pe``.
    """
    threshold = require_positive("threshold", threshold)
    brownian, flexible = direct_effect_sizes(beta, Pe, epsilon, N)
    require_broadcastable(beta=flexible, Pe=brownian, threshold=threshold)
    eta = np.minimum(anisotropy_parameter(Pe, beta, epsilon), ETA_MAX)
    base = long_wave_growth_rate(eta) - 1.0
    b, f, e = np.broadcast_arrays(brownian > threshold, flexible > threshold,
                                  base > threshold)
    out = np.where(b & f, "E", np.where(f, "C", np.where(b, "D", np.where(e, "B", "A"))))
    return out[()]


def asymptotic_max_growth_rate(beta: ArrayLike, Pe: ArrayLike, epsilon: float = 0.01,
                               N: float = 1.0) -> np.ndarray | float:
    r"""Maximum growth rate to first order in the direct effects at fixed
    :math:`\eta = A\,Pe/4\lambda_3\beta` [thesis eq. 5.66 = 5.67]: both forms are the same
    expansion, :math:`\sigma_m(\eta) - (\lambda_3/2\omega_m)(L_1/J_1)Pe^{-1}`.

    Parameters
    ----------
    beta : array_like
        Elasto-gravitation number, positive and finite.
    Pe : array_like
        Peclet number, positive and finite.
    epsilon : float
        Aspect ratio (scalar).
    N : float
        Effective volume fraction (scalar).

    Returns
    -------
    numpy.ndarray or float
        The first-order maximum growth rate, broadcast over ``beta`` and ``Pe``
        (``ValueError`` naming both where :math:`\eta` exceeds ``ETA_MAX``).
    """
    eta = anisotropy_parameter(Pe, beta, epsilon)
    if np.any(eta > ETA_MAX):
        Pe_b, beta_b, eta_b = np.broadcast_arrays(Pe, beta, eta)
        i = np.flatnonzero(eta_b > ETA_MAX)[0]
        raise ValueError(f"beta = {float(beta_b.flat[i])!r}, Pe = {float(Pe_b.flat[i])!r} "
                         "are outside the valid range: eta = A Pe / (4 lambda3 beta) = "
                         f"{float(eta_b.flat[i]):g} exceeds ETA_MAX = {ETA_MAX:g}")
    return brownian_max_growth_rate(Pe, eta, epsilon, N)
