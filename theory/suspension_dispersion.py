r"""The dispersion relation of the base-state instability of a sedimenting suspension of
weakly flexible fibers [thesis eq. 5.29, 5.35, 5.38, 5.40-5.46].

With :math:`\beta, Pe \to \infty` at fixed anisotropy :math:`\eta` (the base state
:math:`\Psi_0` of :func:`theory.suspension.base_state` keeps its shape while the direct
effects of flexibility and diffusion vanish), a horizontal concentration wave of
wavenumber :math:`k^* = k/k_m` grows at the rate :math:`\sigma = \omega_I/\omega_m`
(scales of :func:`theory.suspension.isotropic_scales` [5.30, 5.34]) that solves

.. math:: \frac{1}{3k^{*2}}\Big\langle\big(3 + 4\eta(1-u^2)\big)
          \Big[1 - \frac{\sigma}{\sqrt{\sigma^2 + 15k^{*2}u^2(1-u^2)}}\Big]
          \Big\rangle_\eta = 1,

:math:`u = \cos\theta`, :math:`\langle\cdot\rangle_\eta` the base-state average of
:mod:`theory.suspension_averages` (:func:`growth_rate`, [5.29, 5.44] integrated over the
azimuth). Its long-wave expansion [5.41] is

.. math:: \sigma = \sigma_m(\eta) + C(\eta)k^{*2} + D(\eta)k^{*4} + O(k^{*6}), \qquad
          \sigma_m = \sqrt{5J_1/2}, \quad C = -\frac{27\sqrt{10}}{8}\frac{J_2}{J_1^{3/2}},

(:math:`D`, not printed, derived in :func:`long_wave_quartic_coefficient`), and the
growth rate vanishes at the marginal wavenumber [5.45-5.46]

.. math:: k_m^{*2} = 1 + \frac{4\eta}{3}\langle 1 - u^2\rangle_\eta .

Its limits are the isotropic suspension of Koch & Shaqfeh (:math:`\eta = 0`,
:math:`\sigma = 1 - \tfrac{15}{14}k^{*2} + O(k^{*4})`, :math:`k_m^* = 1` [5.35],
:func:`isotropic_growth_rate`) and the perfectly aligned one (:math:`\eta \to \infty`,
:math:`\sigma = \sqrt{5/2}` at every wavenumber [5.38], ``ALIGNED_GROWTH_RATE``). The
direct effects of finite :math:`\beta` and :math:`Pe` (thesis 5.3.4-5.3.5) are in
:mod:`theory.suspension_direct_effects`.

Erratum (a printed formula that the derivation contradicts; the code follows the derivation)
    - (5.40): the bracket :math:`[1 - (\boldsymbol p\cdot\hat{\boldsymbol z})^2]` must read
      :math:`[1 - 2(\boldsymbol p\cdot\hat{\boldsymbol z})^2]`; only then does it give
      :math:`J_1` and (5.41) (printed, eta = 0 gives :math:`\sigma_m = \sqrt{4/3}`, not 1).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike
from scipy import integrate, optimize

from .parameters import require_bool, require_broadcastable, require_positive
from .suspension import base_state_normalization, require_eta
from .suspension_averages import J1, J2, T_CUT, orientation_average, orientation_function

__all__ = [
    "long_wave_growth_rate",
    "long_wave_coefficient",
    "long_wave_quartic_coefficient",
    "long_wave_expansion",
    "marginal_wavenumber",
    "DispersionRoot",
    "DISPERSION_RTOL",
    "LONG_WAVE_SWITCH",
    "QUARTIC_BOUND",
    "growth_rate",
    "isotropic_growth_rate",
    "ALIGNED_GROWTH_RATE",
]


# ----------------------------------------------------------------------------------------
# long waves and the marginal wavenumber [thesis eq. 5.41, 5.45-5.46]
# ----------------------------------------------------------------------------------------
def long_wave_growth_rate(eta: ArrayLike) -> np.ndarray | float:
    r"""Zero-wavenumber (maximum) growth rate of the base-state instability [thesis eq. 5.41]:

    .. math:: \sigma_m(\eta) = \sqrt{5/2}\,J_1(\eta)^{1/2},

    increasing from 1 (isotropic, eq. 5.35) to :math:`\sqrt{5/2}` (aligned, eq. 5.38).

    Parameters
    ----------
    eta : array_like
        Anisotropy, :math:`0 \le \eta \le` ``ETA_MAX``.

    Returns
    -------
    numpy.ndarray or float
        :math:`\sigma_m(\eta)`.
    """
    return np.sqrt(2.5 * J1(eta))[()]


def long_wave_coefficient(eta: ArrayLike) -> np.ndarray | float:
    r"""The :math:`O(k^{*2})` coefficient of the long-wave growth rate [thesis eq. 5.41]:

    .. math:: \sigma = \sigma_m(\eta) + C(\eta)\,k^{*2} + O(k^{*4}), \qquad
              C(\eta) = -\frac{27\sqrt{10}}{8}\frac{J_2}{J_1^{3/2}},

    with :math:`C(0) = -15/14` [5.35] and :math:`C \to 0` as :math:`\eta\to\infty` [5.38].

    Parameters
    ----------
    eta : array_like
        Anisotropy, :math:`0 \le \eta \le` ``ETA_MAX``.

    Returns
    -------
    numpy.ndarray or float
        :math:`C(\eta) < 0`.
    """
    return (-27.0 * math.sqrt(10.0) / 8.0 * J2(eta) / J1(eta) ** 1.5)[()]


def long_wave_quartic_coefficient(eta: ArrayLike) -> np.ndarray | float:
    r"""The :math:`O(k^{*4})` coefficient :math:`D(\eta)` of the long-wave growth rate
    (derived here from the dispersion relation [thesis eq. 5.29, 5.40]; not printed).

    Expanding :math:`1 - \sigma/\sqrt{\sigma^2 + b^2} = b^2/2\sigma^2 - 3b^4/8\sigma^4
    + 5b^6/16\sigma^6 - \dots`, :math:`b^2 = 15k^{*2}g`, :math:`g = u^2(1-u^2)`, turns the
    dispersion relation (see :func:`growth_rate`) into
    :math:`x^3 = a_1x^2 - a_2k^{*2}x + a_3k^{*4} + O(k^{*6})` for :math:`x = \sigma^2`, with
    :math:`w = 3 + 4\eta(1-u^2)` and

    .. math:: a_1 = \tfrac52\langle wg\rangle = \tfrac52 J_1, \quad
              a_2 = \tfrac{225}{8}\langle wg^2\rangle = \tfrac{675}{8}J_2, \quad
              a_3 = \tfrac{5625}{16}\langle wg^3\rangle

    (:math:`\langle wg\rangle = K_1 = J_1` and :math:`\langle wg^2\rangle = 3J_2` by parts).
    Solving order by order, :math:`\sigma = \sqrt{a_1} - \frac{a_2}{2a_1^{3/2}}k^{*2}
    + D k^{*4} + O(k^{*6})` (the first two terms are (5.41)) with

    .. math:: D = \sqrt{a_1}\left(\frac{a_3}{2a_1^3} - \frac{5a_2^2}{8a_1^4}\right),
              \qquad D(0) = -\frac{3375}{56056}.

    Parameters
    ----------
    eta : array_like
        Anisotropy, :math:`0 \le \eta \le` ``ETA_MAX``.

    Returns
    -------
    numpy.ndarray or float
        :math:`D(\eta)` (it changes sign near :math:`\eta = 0.4`).
    """
    eta = require_eta(eta)
    eta_n = eta[..., None]
    wg3 = orientation_average(lambda u: (3.0 + 4.0 * eta_n * (1.0 - u * u))
                              * (u * u * (1.0 - u * u)) ** 3, eta)
    a1, a2, a3 = 2.5 * J1(eta), 84.375 * J2(eta), 351.5625 * wg3
    return (np.sqrt(a1) * (a3 / (2.0 * a1**3) - 5.0 * a2**2 / (8.0 * a1**4)))[()]


def long_wave_expansion(k_star: ArrayLike, eta: ArrayLike) -> np.ndarray | float:
    r"""The long-wave growth rate to :math:`O(k^{*2})` [thesis eq. 5.41]:

    .. math:: \sigma \approx \sigma_m(\eta) + C(\eta) k^{*2};

    at eta = 0 it is :math:`1 - \tfrac{15}{14}k^{*2}` [5.35].

    Parameters
    ----------
    k_star : array_like
        Normalized wavenumber :math:`k^* \ge 0`.
    eta : array_like
        Anisotropy, :math:`0 \le \eta \le` ``ETA_MAX``.

    Returns
    -------
    numpy.ndarray or float
        The expansion, broadcast over ``k_star`` and ``eta`` (-inf where it overflows).
    """
    k_star = require_positive("k_star", k_star, allow_zero=True)
    require_broadcastable(k_star=k_star, eta=require_eta(eta))
    with np.errstate(over="ignore"):
        return (long_wave_growth_rate(eta) + (long_wave_coefficient(eta) * k_star) * k_star)[()]


def marginal_wavenumber(eta: ArrayLike) -> np.ndarray | float:
    r"""Zero-growth-rate wavenumber :math:`k_m^*(\eta)` [thesis eq. 5.45-5.46]:

    .. math:: k_m^{*2} = 1 + \frac{4\eta}{3}\langle 1 - u^2\rangle_\eta
              = 1 + \frac43\sqrt{\frac{\eta}{2\pi}}\frac{e^{-2\eta}}{\mathrm{erf}\sqrt{2\eta}}
                + \frac{4\eta - 1}{3},

    evaluated from the average (no cancellation as :math:`\eta\to0`); it grows as
    :math:`\sqrt{4\eta/3}` for large eta.

    Parameters
    ----------
    eta : array_like
        Anisotropy, :math:`0 \le \eta \le` ``ETA_MAX``.

    Returns
    -------
    numpy.ndarray or float
        :math:`k_m^*(\eta) \ge 1`.
    """
    eta = require_eta(eta)
    return np.sqrt(1.0 + 4.0 * eta / 3.0 * orientation_function("S2", eta))[()]


# ----------------------------------------------------------------------------------------
# the full relation, solved at any wavenumber [thesis eq. 5.29, 5.44]
# ----------------------------------------------------------------------------------------
@dataclass(frozen=True)
class DispersionRoot:
    """A normalized growth rate with its error estimate (absolute, in units of omega_m)."""

    sigma: np.ndarray | float
    error: np.ndarray | float


#: Relative tolerance asked of each adaptive quadrature in :func:`growth_rate`.
DISPERSION_RTOL = 1e-12
#: Absolute tolerance of each quadrature (the integrals are O(1)): rounding level.
DISPERSION_ATOL = 1e-15
#: Below k*/k_m*(eta) = LONG_WAVE_SWITCH :func:`growth_rate` uses the long-wave expansion:
#: its O(k*^4) term, |D| k*^4 <= QUARTIC_BOUND (k*/k_m*)^4, is below 1e-16 there, while
#: the O(k*^4) residual that decides the sign of the bracketed relation still exceeds the
#: quadrature tolerance by a factor ~1e4 above it (the bracket loses its sign near 1e-7).
LONG_WAVE_SWITCH = 5e-5
#: Bound on |D(eta)| k_m*(eta)^4 for every eta (D of :func:`long_wave_quartic_coefficient`):
#: it increases monotonically from -0.060 at eta = 0 to 9.635 as eta -> infinity (tested).
QUARTIC_BOUND = 10.0
#: Relative error of sigma_m(eta) and C(eta) from the 64-point averages (J1, J2).
_LONG_WAVE_ROUNDING = 2e-15


def _dispersion_integral(sigma, k_star, eta, kernel, rtol=None):
    r""":math:`\langle (3 + 4\eta(1-u^2))\,\mathrm{kernel}(\sigma, b^2)\rangle_\eta` with
    :math:`b^2 = 15k^{*2}u^2(1-u^2)`. Returns (value, absolute error estimate).

    In the angle from the equator, :math:`v = \pi/2 - \theta` (:math:`u = \sin v`), both
    boundary layers of the nearly singular kernel, at u = 0 and u = 1, have the width
    :math:`\sigma/(\sqrt{15}k^*)` (in u, the layer at u = 1 is only
    :math:`\sigma^2/30k^{*2}` wide and drowns in rounding for :math:`\sigma \lesssim 10^{-7}`).
    The half :math:`v > \pi/4` is integrated in :math:`\theta = \pi/2 - v` so that each
    layer sits at an endpoint 0 of its variable. Adaptive Gauss-Kronrod (QUADPACK), split at
    the layers; for large eta the Gaussian weight is cut at :math:`u_c` (see T_CUT).
    """
    t_max = math.sqrt(2.0 * eta)
    u_c = min(1.0, T_CUT / t_max) if t_max > 0 else 1.0
    v_c = math.asin(u_c)
    d = sigma / (math.sqrt(15.0) * k_star)
    norm = 0.5 * float(base_state_normalization(eta))       # int_0^1 exp(-2 eta u^2) du
    rtol = DISPERSION_RTOL if rtol is None else rtol

    def integrand(u, s):
        b2 = 15.0 * (k_star * u * s) ** 2
        return math.exp(-2.0 * eta * u * u) * (3.0 + 4.0 * eta * s * s) * kernel(sigma, b2) * s

    # v in [0, pi/4] (u = sin v), and w = pi/2 - v in [0, pi/4] (u = cos w) so that the
    # layer at u = 1 sits at w = 0, where floating point resolves it
    pieces = [(lambda v: integrand(math.sin(v), math.cos(v)), 0.0, min(v_c, 0.25 * math.pi))]
    if v_c > 0.25 * math.pi:
        pieces.append((lambda w: integrand(math.cos(w), math.sin(w)),
                       0.5 * math.pi - v_c, 0.25 * math.pi))
    value = error = 0.0
    for f, lo, hi in pieces:
        edges = [lo, *sorted({x for x in (d, 10 * d) if lo < x < hi}), hi]
        for a, b in zip(edges[:-1], edges[1:], strict=True):
            v, e = integrate.quad(f, a, b, epsabs=DISPERSION_ATOL, epsrel=rtol, limit=200)
            value += v
            error += e
    return value / norm, error / norm


def _one_minus_ratio(sigma, b2):
    """1 - sigma / sqrt(sigma^2 + b^2), written without cancellation for small b."""
    r = math.sqrt(sigma * sigma + b2)
    return b2 / (r * (sigma + r)) if r > 0 else 0.0


def _ratio_derivative(sigma, b2):
    """-(d/d sigma) of _one_minus_ratio: b^2 / (sigma^2 + b^2)^(3/2)."""
    r2 = sigma * sigma + b2
    return b2 / (r2 * math.sqrt(r2)) if r2 > 0 else 0.0


def _inverse_root(sigma, b2):
    """1 / sqrt(sigma^2 + b^2), the positive kernel of the near-marginal form."""
    return 1.0 / math.sqrt(sigma * sigma + b2)


def _growth_rate_scalar(k_star, eta):
    sigma_m = float(long_wave_growth_rate(eta))
    k_marg = float(marginal_wavenumber(eta))
    if k_star >= k_marg:
        return 0.0, 0.0
    if k_star <= LONG_WAVE_SWITCH * k_marg:
        # sigma_m + C k*^2, with a bound on its O(k*^4) term as the error (the O(k*^6)
        # term is ~(k*/k_m*)^6 < 1e-25)
        sigma = float(long_wave_expansion(k_star, eta))
        quartic = QUARTIC_BOUND * (k_star / k_marg) ** 4
        return sigma, quartic + _LONG_WAVE_ROUNDING * sigma_m
    gap = 3.0 * (k_marg**2 - k_star**2)          # <3 + 4 eta (1 - u^2)> - 3 k*^2

    if k_star < 0.5 * k_marg:
        # long waves: <w (1 - sigma/r)> = 3 k*^2 is O(k*^2) on both sides, no cancellation
        def residual(sigma):
            return _dispersion_integral(sigma, k_star, eta, _one_minus_ratio)[0] \
                - 3.0 * k_star**2
        kernel = _one_minus_ratio
    else:
        # near marginal: sigma <w / r> = gap, a positive integral (relative accuracy as
        # sigma -> 0, where the first form would subtract two O(1) numbers)
        def residual(sigma):
            if sigma == 0.0:
                return gap
            return gap - sigma * _dispersion_integral(sigma, k_star, eta, _inverse_root)[0]
        kernel = _inverse_root

    # residual decreases strictly in sigma, > 0 at 0 and < 0 at sigma_m(eta).
    root = optimize.brentq(residual, 0.0, sigma_m, xtol=1e-300, rtol=1e-15, maxiter=200)
    value, err = _dispersion_integral(root, k_star, eta, kernel)
    # d/dsigma of sigma <w / r> (= -d/dsigma <w (1 - sigma/r)>) is <w b^2 / r^3>
    slope, _ = _dispersion_integral(root, k_star, eta, _ratio_derivative, rtol=1e-6)
    scale = 1.0 if kernel is _one_minus_ratio else root
    # rounding: the gap k_m*^2 - k*^2 carries 2 ulp of k*^2, amplified near the margin
    rounding = 4.4e-16 * root * (1.0 + k_star**2 / (k_marg**2 - k_star**2))
    return root, scale * err / slope + rounding


def growth_rate(k_star: ArrayLike, eta: ArrayLike, *,
                full_output: bool = False) -> np.ndarray | float | DispersionRoot:
    r"""Growth rate of the base-state instability at any wavenumber [thesis eq. 5.29, 5.44].

    With :math:`\beta, Pe \to \infty` at fixed :math:`\eta`, the eigenfunction is
    :math:`\tilde\psi_0 = \mathcal F\tilde c_0/(\omega_0 + \lambda_2(\boldsymbol p\cdot
    \boldsymbol k)(\boldsymbol p\cdot\hat z))` [5.28] and the dispersion relation (5.44),
    for a horizontal wave and :math:`\omega_0 = i\sigma\omega_m`, integrates exactly over
    the azimuth (:math:`\int_0^{2\pi}\cos\varphi\,d\varphi/(i\Omega + a\cos\varphi) =
    (2\pi/a)(1 - \Omega/\sqrt{\Omega^2 + a^2})`) to the universal form

    .. math:: \frac{1}{3k^{*2}}\Big\langle\big(3 + 4\eta(1-u^2)\big)
              \Big[1 - \frac{\sigma}{\sqrt{\sigma^2 + 15k^{*2}u^2(1-u^2)}}\Big]
              \Big\rangle_\eta = 1,

    independent of :math:`\epsilon` and :math:`\mathcal N` (:math:`\sigma = \omega_I/\omega_m`,
    :math:`k^* = k/k_m`). Its left side decreases strictly in :math:`\sigma`, so the
    unstable root is unique and lies in :math:`(0, \sigma_m(\eta))` for
    :math:`k^* < k_m^*(\eta)`; beyond the marginal wavenumber no discrete mode grows and the
    growth rate is 0 (the real-frequency continuum). At :math:`k^* = 0` it is (5.41).

    Numerics: for :math:`k^* \le` ``LONG_WAVE_SWITCH`` :math:`\cdot\,k_m^*(\eta)` (5e-5),
    where the two sides of the relation agree to :math:`O(k^{*4})` and the bracket of the
    root would drown in the quadrature error, the long-wave expansion (5.41)
    :math:`\sigma_m + Ck^{*2}` (:func:`long_wave_expansion`), whose error is a bound on
    the :math:`O(k^{*4})` term, :math:`|D|k^{*4} \le 10(k^*/k_m^*)^4`
    (:func:`long_wave_quartic_coefficient`, ``QUARTIC_BOUND``), plus the rounding of
    :math:`\sigma_m` and :math:`C`. Above, the azimuthal integral is exact;
    the polar one is adaptive Gauss-Kronrod with relative tolerance 1e-12 in the angle from
    the equator, split at the boundary layers of width :math:`\sigma/\sqrt{15}k^*` that
    form as :math:`\sigma \to 0` (the nearly singular integrand). For
    :math:`k^* < k_m^*/2` the relation is solved as written; nearer the marginal
    wavenumber as :math:`\sigma\langle w/\sqrt{\sigma^2 + b^2}\rangle =
    3(k_m^{*2} - k^{*2})` (:math:`w = 3 + 4\eta(1-u^2)`), whose positive integrand keeps
    the relative accuracy of :math:`\sigma` as it vanishes. The root is bracketed (Brent),
    and its error is the quadrature error propagated through the slope of the dispersion
    relation plus the root tolerance.

    Parameters
    ----------
    k_star : array_like
        Normalized wavenumber :math:`k^* \ge 0` (finite).
    eta : array_like
        Anisotropy, :math:`0 \le \eta \le` ``ETA_MAX``.
    full_output : bool
        Also return the error estimate.

    Returns
    -------
    numpy.ndarray or float or DispersionRoot
        :math:`\sigma`, broadcast over ``k_star`` and ``eta``; with ``full_output=True`` a
        :class:`DispersionRoot` ``(sigma, error)``, ``error`` an absolute estimate.
    """
    k_star = require_positive("k_star", k_star, allow_zero=True)
    eta = require_eta(eta)
    full_output = require_bool("full_output", full_output)
    shape = require_broadcastable(k_star=k_star, eta=eta)
    k_b, eta_b = np.broadcast_to(k_star, shape), np.broadcast_to(eta, shape)
    sigma = np.empty(k_b.shape)
    error = np.empty(k_b.shape)
    for idx in np.ndindex(k_b.shape):
        sigma[idx], error[idx] = _growth_rate_scalar(float(k_b[idx]), float(eta_b[idx]))
    if full_output:
        return DispersionRoot(sigma[()], error[()])
    return sigma[()]


def isotropic_growth_rate(k_star: ArrayLike, *,
                          full_output: bool = False) -> np.ndarray | float | DispersionRoot:
    r"""Growth rate of the isotropic rigid-rod suspension, Koch & Shaqfeh's problem
    [thesis eq. 5.30]: :func:`growth_rate` at :math:`\eta = 0`; :math:`\sigma(0) = 1`,
    :math:`\sigma = 1 - \tfrac{15}{14}k^{*2} + O(k^{*4})` [5.35], zero at :math:`k^* = 1`.

    Parameters
    ----------
    k_star : array_like
        Normalized wavenumber :math:`k^* \ge 0`.
    full_output : bool
        Also return the error estimate (see :func:`growth_rate`).

    Returns
    -------
    numpy.ndarray or float or DispersionRoot
        As :func:`growth_rate`.
    """
    return growth_rate(k_star, 0.0, full_output=full_output)


#: Growth rate of the perfectly aligned rigid suspension, the eta -> infinity limit of
#: sigma_m(eta): sqrt(5/2) [thesis eq. 5.38].
ALIGNED_GROWTH_RATE = math.sqrt(2.5)
