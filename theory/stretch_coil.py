r"""Stochastic Ginzburg–Landau amplitude of the stretch-coil transition [thesis 2.6.2].

Scene: a filament at the stagnation point of the hyperbolic flow, near the first buckling
threshold :math:`\bar\mu = \bar\mu_{cr} + m`. The amplitude :math:`a(t)` of the first
buckling mode obeys the Langevin equation [thesis eq. 2.48]

.. math:: \frac{da}{dt} = m\gamma a - 2\omega a^3 + \sqrt{\sigma}\,\zeta(t),
          \qquad \langle\zeta(t)\zeta(t')\rangle = \delta(t - t'),

with :math:`\gamma, \omega, \sigma > 0` and :math:`m` of either sign. Its Fokker–Planck
equation [thesis eq. 2.49] has the stationary density on :math:`a \in [0, \infty)`
[thesis eq. 2.50]

.. math:: \psi_S(a) = \frac{1}{N} \exp\Big[\frac{m\gamma a^2 - \omega a^4}{\sigma}\Big].

Reduced variables
    With :math:`p = m\gamma/\sigma`, :math:`q = \omega/\sigma`, the substitution
    :math:`b = q^{1/4} a` leaves one group, :math:`\kappa = p/\sqrt q =
    m\gamma/\sqrt{\omega\sigma}`: :math:`N = q^{-1/4}\tilde N(\kappa)`,
    :math:`\langle a\rangle = q^{-1/4}\langle b\rangle(\kappa)`, with

    .. math:: \tilde N(\kappa) = \int_0^\infty e^{\kappa b^2 - b^4}\,db
              = \tfrac12 \int_0^\infty t^{-1/2} e^{\kappa t - t^2}\,dt,
              \qquad \tilde M(\kappa) = \int_0^\infty b\, e^{\kappa b^2 - b^4}\,db
              = \tfrac{\sqrt\pi}{4}\,\mathrm{erfcx}(-\kappa/2).

    The :math:`t`-integral is a parabolic cylinder function,
    :math:`\tilde N = \tfrac12 2^{-1/4}\sqrt\pi\, e^{x} D_{-1/2}(-\kappa/\sqrt2)` with
    :math:`x = \kappa^2/8`, i.e. [DLMF 12.7.10, 12.7.11 with :math:`K_\nu` and
    :math:`I_{\pm\nu}`]

    .. math:: \tilde N = \frac{\pi}{4\sqrt2}\sqrt{\kappa}\, e^{x}[I_{-1/4}(x) + I_{1/4}(x)]
              \ (\kappa > 0), \qquad
              \tilde N = \tfrac14\sqrt{|\kappa|}\, e^{x} K_{1/4}(x)\ (\kappa < 0),
              \qquad \tilde N(0) = \Gamma(5/4).

Numerics
    :math:`|\kappa| \le 1`: the Taylor series :math:`\tilde N = \tfrac14\sum_n
    \Gamma(\tfrac{2n+1}{4})\kappa^n/n!` (the Bessel forms have a removable
    :math:`|\kappa|^{1/2} x^{-1/4}` singularity at :math:`\kappa = 0`);
    :math:`1 < |\kappa| \le 10^3`: the Bessel forms with the scaled ``ive`` / ``kve``
    (the factor :math:`e^{\kappa^2/4}` of :math:`\kappa > 0` is carried in the log);
    :math:`|\kappa| > 10^3`: the large-:math:`|\kappa|` (Laplace) expansions, three terms,
    truncation :math:`< 10^{-18}`. Everything is evaluated in the log domain, so nothing
    overflows for any finite parameters.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy.special import erfc, erfcx, ive, kve, roots_legendre

from theory.parameters import require_finite, require_in_range, require_positive

__all__ = [
    "LandauConstants",
    "LANDAU_EPSILON_RANGE",
    "MAX_QUADRATURE_NODES",
    "landau_constants",
    "reduced_flow_distance",
    "log_normalization",
    "log_amplitude_density",
    "amplitude_density",
    "mean_amplitude",
    "mean_amplitude_at_threshold",
    "pitchfork_amplitude",
]

#: |kappa| at and below which the Taylor series of N~ is used.
_KAPPA_SERIES = 1.0
#: |kappa| above which the large-|kappa| expansions are used.
_KAPPA_ASYMPTOTIC = 1.0e3
#: Largest |kappa| the density accepts (the mean accepts any finite parameters).
_KAPPA_DENSITY_MAX = 1.0e150
#: Taylor coefficients Gamma((2n+1)/4) / (4 n!) of N~(kappa); term 40 < 1e-25 at |kappa| = 1.
_SERIES = np.array([math.exp(math.lgamma((2 * n + 1) / 4) - math.lgamma(n + 1)) / 4
                    for n in range(40)])
#: Large-kappa expansions: N~ e^{-k^2/4} = (sqrt(pi)/2) (2/k)^{1/2} S+ (k -> +inf),
#: N~ = sqrt(pi)/(2 sqrt k) S- and M~ = (1/(2k)) T- (k = |kappa| -> inf, kappa < 0);
#: coefficients of k^0, k^-2, k^-4.
_S_PLUS = (1.0, 3.0 / 4.0, 105.0 / 32.0)
_S_MINUS = (1.0, -3.0 / 4.0, 105.0 / 32.0)
_T_MINUS = (1.0, -2.0, 12.0)
_LOG_HALF_SQRT_PI = math.log(0.5 * math.sqrt(math.pi))
_LOG_BESSEL_PLUS = math.log(math.pi / (4.0 * math.sqrt(2.0)))


def _validate(m: Any, gamma: Any, omega: Any, sigma: Any) -> list[np.ndarray]:
    m = require_finite("m", m)
    gamma = require_positive("gamma", gamma)
    omega = require_positive("omega", omega)
    sigma = require_positive("sigma", sigma)
    return np.broadcast_arrays(m, gamma, omega, sigma)


def _log_abs_kappa(m, gamma, omega, sigma):
    """log|kappa| for m != 0, without forming products that could overflow."""
    return np.log(np.abs(m)) + np.log(gamma) - 0.5 * (np.log(omega) + np.log(sigma))


def _poly(coeffs, inv_k2):
    return coeffs[0] + inv_k2 * (coeffs[1] + inv_k2 * coeffs[2])


def _norm_series(kappa):
    r"""Taylor series of :math:`\tilde N(\kappa)`, for :math:`|\kappa| \le 1`."""
    val = np.zeros_like(kappa)
    for c in _SERIES[::-1]:
        val = val * kappa + c
    return val


def _log_norm_scaled(kappa):
    r"""Return :math:`\ln\tilde N(\kappa) - \max(\kappa, 0)^2/4` (``kappa`` a 1-d array)."""
    out = np.empty_like(kappa)
    k = np.abs(kappa)
    ser = k <= _KAPPA_SERIES
    if np.any(ser):
        kk = kappa[ser]
        out[ser] = np.log(_norm_series(kk)) - 0.25 * np.maximum(kk, 0.0) ** 2
    pos = (kappa > _KAPPA_SERIES) & (kappa <= _KAPPA_ASYMPTOTIC)
    if np.any(pos):
        kk = kappa[pos]
        x = kk * kk / 8.0
        out[pos] = _LOG_BESSEL_PLUS + 0.5 * np.log(kk) + np.log(ive(-0.25, x) + ive(0.25, x))
    neg = (kappa < -_KAPPA_SERIES) & (kappa >= -_KAPPA_ASYMPTOTIC)
    if np.any(neg):
        kk = -kappa[neg]
        out[neg] = math.log(0.25) + 0.5 * np.log(kk) + np.log(kve(0.25, kk * kk / 8.0))
    big = kappa > _KAPPA_ASYMPTOTIC
    if np.any(big):
        kk = kappa[big]
        out[big] = (_LOG_HALF_SQRT_PI + 0.5 * np.log(2.0 / kk)
                    + np.log(_poly(_S_PLUS, 1.0 / (kk * kk))))
    small = kappa < -_KAPPA_ASYMPTOTIC
    if np.any(small):
        kk = -kappa[small]
        out[small] = (_LOG_HALF_SQRT_PI - 0.5 * np.log(kk)
                      + np.log(_poly(_S_MINUS, 1.0 / (kk * kk))))
    return out


def reduced_flow_distance(m: Any, gamma: Any, omega: Any, sigma: Any) -> np.ndarray | float:
    r"""The single group of the stationary problem, :math:`\kappa = m\gamma/\sqrt{\omega\sigma}`.

    :math:`\kappa \gg 1`: deterministic pitchfork; :math:`\kappa \ll -1`: half-Gaussian
    around :math:`a = 0`; :math:`|\kappa| \lesssim 1`: the thermally rounded threshold.

    Parameters
    ----------
    m : array_like
        Distance from the threshold, :math:`\bar\mu - \bar\mu_{cr}`, any finite sign.
    gamma, omega, sigma : array_like
        Positive finite coefficients of eq. 2.48 (broadcast with ``m``).

    Returns
    -------
    float or ndarray
        :math:`\kappa`; ``ValueError`` (naming ``m``) if :math:`|\kappa|` exceeds the
        float range.
    """
    m, gamma, omega, sigma = _validate(m, gamma, omega, sigma)
    out = np.zeros(m.shape)
    nz = m != 0
    if np.any(nz):
        logk = _log_abs_kappa(m[nz], gamma[nz], omega[nz], sigma[nz])
        if np.any(logk > 700.0):
            raise ValueError(f"m = {m[nz][np.argmax(logk)]!r} gives |m gamma/sqrt(omega "
                             "sigma)| beyond the float range (valid range: |kappa| < 1e304)")
        out[nz] = np.sign(m[nz]) * np.exp(logk)
    return out[()]


def log_normalization(m: Any, gamma: Any, omega: Any, sigma: Any) -> np.ndarray | float:
    r"""Logarithm of the normalization :math:`N` of :math:`\psi_S` [thesis eq. 2.50].

    .. math:: N = \int_0^\infty \exp\Big[\frac{m\gamma a^2 - \omega a^4}{\sigma}\Big] da
              = \Big(\frac{\sigma}{\omega}\Big)^{1/4} \tilde N(\kappa),

    with :math:`\tilde N` in closed form (module docstring); :math:`N` itself overflows
    (as :math:`e^{\kappa^2/4}`) for :math:`\kappa \gtrsim 53`, its logarithm does not
    (valid for :math:`|\kappa| \le 10^{150}`).

    Parameters
    ----------
    m : array_like
        Distance from the threshold, :math:`\bar\mu - \bar\mu_{cr}`, any finite sign.
    gamma, omega, sigma : array_like
        Positive finite coefficients of eq. 2.48 (broadcast with ``m``).

    Returns
    -------
    float or ndarray
        :math:`\ln N`.
    """
    m, gamma, omega, sigma = _validate(m, gamma, omega, sigma)
    kappa = np.asarray(reduced_flow_distance(m, gamma, omega, sigma), dtype=float)
    if np.any(np.abs(kappa) > _KAPPA_DENSITY_MAX):
        raise ValueError(f"m = {m!r} gives |kappa| = |m gamma/sqrt(omega sigma)| = "
                         f"{np.max(np.abs(kappa)):g} outside the valid range [0, 1e150]")
    out = _log_norm_scaled(kappa.ravel()).reshape(kappa.shape)
    out = out + 0.25 * np.maximum(kappa, 0.0) ** 2 + 0.25 * (np.log(sigma) - np.log(omega))
    return out[()]


def log_amplitude_density(a: Any, m: Any, gamma: Any, omega: Any,
                          sigma: Any) -> np.ndarray | float:
    r"""Logarithm of the stationary amplitude density :math:`\psi_S(a)` [thesis eq. 2.50].

    Evaluated as :math:`\ln\psi_S = \tfrac14\ln q + E - [\ln\tilde N - \kappa_+^2/4]` with
    :math:`b = q^{1/4}a`, :math:`E = -(b^2 - \kappa/2)^2` for :math:`\kappa > 0` (no
    cancellation of the two large terms) and :math:`E = \kappa b^2 - b^4` otherwise.
    ``a`` must be in :math:`[0, \infty)` (the support of :math:`\psi_S`; negative values
    raise ``ValueError``). Requires :math:`|\kappa| \le 10^{150}`.

    Parameters
    ----------
    a : array_like
        Amplitude, finite, :math:`a \ge 0`.
    m : array_like
        Distance from the threshold, any finite sign.
    gamma, omega, sigma : array_like
        Positive finite coefficients of eq. 2.48.

    Returns
    -------
    float or ndarray
        :math:`\ln\psi_S(a)` (very negative, not ``-inf``, where the density underflows).
    """
    a = require_in_range("a", a, 0.0, math.inf, low_open=False,
                         why="psi_S lives on a >= 0")
    kappa = np.asarray(reduced_flow_distance(m, gamma, omega, sigma), dtype=float)
    if np.any(np.abs(kappa) > _KAPPA_DENSITY_MAX):
        raise ValueError(f"m = {m!r} gives |kappa| = |m gamma/sqrt(omega sigma)| = "
                         f"{np.max(np.abs(kappa)):g} outside the valid range [0, 1e150]")
    _, gamma, omega, sigma = _validate(m, gamma, omega, sigma)
    a, kappa, omega, sigma = np.broadcast_arrays(a, kappa, omega, sigma)
    log_q4 = 0.25 * (np.log(omega) - np.log(sigma))
    # b = q^{1/4} a, clipped at 1e75 where the density has long underflowed (|kappa| <= 1e150)
    # (|log_q4| <= 0.25 (745 + 710) < 364, so neither factor overflows)
    b = np.minimum(a, 1e75 * np.exp(-log_q4)) * np.exp(log_q4)
    b2 = b * b
    expo = np.where(kappa > 0, -(b2 - 0.5 * kappa) ** 2, -b2 * (b2 - kappa))
    lognorm = _log_norm_scaled(kappa.ravel()).reshape(kappa.shape)
    return (log_q4 + expo - lognorm)[()]


def amplitude_density(a: Any, m: Any, gamma: Any, omega: Any,
                      sigma: Any) -> np.ndarray | float:
    r"""Stationary density of the buckling amplitude :math:`a \ge 0` [thesis eq. 2.50].

    .. math:: \psi_S(a; m, \gamma, \omega, \sigma) = \frac{1}{N}
              \exp\Big[\frac{1}{\sigma}(m\gamma a^2 - \omega a^4)\Big],
              \qquad \int_0^\infty \psi_S\, da = 1,

    with :math:`N` of :func:`log_normalization`, evaluated as the exponential of
    :func:`log_amplitude_density` (no overflow, e.g. for huge :math:`m\gamma`).

    Parameters
    ----------
    a : array_like
        Amplitude, :math:`a \ge 0` (negative values raise ``ValueError``: the density is
        defined on the half line; the density of the signed :math:`a` is
        :math:`\psi_S(|a|)/2`).
    m : array_like
        Distance from the threshold, :math:`\bar\mu - \bar\mu_{cr}`, any finite sign.
    gamma, omega, sigma : array_like
        Positive coefficients of eq. 2.48.

    Returns
    -------
    float or ndarray
        :math:`\psi_S(a)` (0 where it underflows).
    """
    return np.exp(log_amplitude_density(a, m, gamma, omega, sigma))[()]


def mean_amplitude(m: Any, gamma: Any, omega: Any, sigma: Any) -> np.ndarray | float:
    r"""Mean buckling amplitude :math:`\langle a\rangle = \int_0^\infty a\psi_S\,da`
    [thesis eqs. 2.51-2.52].

    .. math:: \langle a\rangle = \frac{1}{\mathcal G}\sqrt{\frac{2\sigma}{\gamma|m|\pi}}
              \, e^{x}\Big[1 + \mathrm{erf}\Big(\frac{\gamma m}{2\sqrt{\omega\sigma}}\Big)
              \Big], \qquad x = \frac{\gamma^2 m^2}{8\omega\sigma},

    :math:`\mathcal G = \tfrac{\sqrt2}{\pi}K_{1/4}(x)` (:math:`m < 0`),
    :math:`I_{-1/4}(x) + I_{1/4}(x)` (:math:`m \ge 0`), which is
    :math:`(\sigma/\omega)^{1/4}\tilde M(\kappa)/\tilde N(\kappa)` (module docstring;
    the printed form agrees with this derivation). Limits: :math:`m = 0` gives
    :func:`mean_amplitude_at_threshold`; :math:`\kappa \to +\infty` gives
    :func:`pitchfork_amplitude` :math:`\times(1 - \tfrac34\kappa^{-2})`;
    :math:`\kappa \to -\infty` gives :math:`\sqrt{\sigma/(\pi\gamma|m|)}`.
    Accurate to about :math:`10^{-14}` relative for any finite parameters.

    Parameters
    ----------
    m : array_like
        Distance from the threshold, :math:`\bar\mu - \bar\mu_{cr}`, any finite sign.
    gamma, omega, sigma : array_like
        Positive finite coefficients of eq. 2.48 (broadcast with ``m``).

    Returns
    -------
    float or ndarray
        :math:`\langle a\rangle`; ``ValueError`` (naming ``m``) where it exceeds the
        float range.
    """
    m, gamma, omega, sigma = _validate(m, gamma, omega, sigma)
    shape = m.shape
    m, gamma, omega, sigma = (np.ravel(v) for v in (m, gamma, omega, sigma))
    out = np.empty(m.shape)
    logk = np.full(m.shape, -np.inf)
    nz = m != 0
    logk[nz] = _log_abs_kappa(m[nz], gamma[nz], omega[nz], sigma[nz])
    kappa = np.zeros(m.shape)
    fin = nz & (logk <= math.log(_KAPPA_ASYMPTOTIC))
    kappa[fin] = np.sign(m[fin]) * np.exp(logk[fin])
    scale = np.exp(0.25 * (np.log(sigma) - np.log(omega)))          # q^{-1/4}
    mid = ~nz | fin
    if np.any(mid):
        kk = kappa[mid]
        k = np.abs(kk)
        ratio = np.empty_like(kk)
        ser = k <= _KAPPA_SERIES
        # |kappa| <= 1: M~ = (sqrt(pi)/4) erfcx(-kappa/2) over the series N~.
        ratio[ser] = (0.25 * math.sqrt(math.pi) * erfcx(-0.5 * kk[ser])
                      / _norm_series(kk[ser]))
        pos = ~ser & (kk > 0)
        x = k[pos] ** 2 / 8.0
        ratio[pos] = (math.sqrt(2.0) * erfc(-0.5 * kk[pos])
                      / (math.sqrt(math.pi) * np.sqrt(k[pos]) * (ive(-0.25, x) + ive(0.25, x))))
        neg = ~ser & (kk < 0)
        ratio[neg] = (math.sqrt(math.pi) * erfcx(0.5 * k[neg])
                      / (np.sqrt(k[neg]) * kve(0.25, k[neg] ** 2 / 8.0)))
        out[mid] = scale[mid] * ratio
    big = nz & ~fin & (m > 0)
    if np.any(big):
        inv_k2 = np.exp(-2.0 * logk[big])
        out[big] = (pitchfork_amplitude(m[big], gamma[big], omega[big])
                    / _poly(_S_PLUS, inv_k2))
    small = nz & ~fin & (m < 0)
    if np.any(small):
        inv_k2 = np.exp(-2.0 * logk[small])
        half_gauss = np.exp(0.5 * (np.log(sigma[small]) - math.log(math.pi)
                                   - np.log(-m[small]) - np.log(gamma[small])))
        out[small] = half_gauss * _poly(_T_MINUS, inv_k2) / _poly(_S_MINUS, inv_k2)
    return out.reshape(shape)[()]


def mean_amplitude_at_threshold(omega: Any, sigma: Any) -> np.ndarray | float:
    r"""Mean amplitude at the deterministic threshold :math:`m = 0` [thesis eq. 2.51, m -> 0].

    .. math:: \langle a\rangle_{m=0} = \frac{\sqrt\pi}{4\,\Gamma(5/4)}
              \Big(\frac{\sigma}{\omega}\Big)^{1/4}
              \approx 0.5000\,(\sigma/\omega)^{1/4},

    the :math:`\sigma^{1/4}` rounding of the pitchfork (independent of :math:`\gamma`).

    Parameters
    ----------
    omega, sigma : array_like
        Positive finite coefficients of eq. 2.48.

    Returns
    -------
    float or ndarray
        :math:`\langle a\rangle_{m=0}`.
    """
    omega = require_positive("omega", omega)
    sigma = require_positive("sigma", sigma)
    c = math.sqrt(math.pi) / (4.0 * math.gamma(1.25))
    return (c * np.exp(0.25 * (np.log(sigma) - np.log(omega))))[()]


def pitchfork_amplitude(m: Any, gamma: Any, omega: Any) -> np.ndarray | float:
    r"""Deterministic (:math:`\sigma = 0`) branch of eq. 2.48 [thesis section 2.6.2].

    .. math:: a = \sqrt{\frac{\gamma m}{2\omega}} \ (m > 0), \qquad a = 0 \ (m \le 0).

    Parameters
    ----------
    m : array_like
        Distance from the threshold, any finite sign.
    gamma, omega : array_like
        Positive finite coefficients of eq. 2.48.

    Returns
    -------
    float or ndarray
        :math:`a`; ``ValueError`` (naming ``m``) where it exceeds the float range.
    """
    m = require_finite("m", m)
    gamma = require_positive("gamma", gamma)
    omega = require_positive("omega", omega)
    m, gamma, omega = np.broadcast_arrays(m, gamma, omega)
    out = np.zeros(m.shape)
    pos = m > 0
    log_a = 0.5 * (np.log(m[pos]) + np.log(gamma[pos]) - math.log(2.0) - np.log(omega[pos]))
    if np.any(log_a > 709.0):
        raise ValueError(f"m = {m[pos][np.argmax(log_a)]!r}: sqrt(gamma m / 2 omega) exceeds "
                         "the float range (valid range: gamma m / 2 omega < 1e616)")
    out[pos] = np.exp(log_a)
    return out[()]


# -- the constants of eq. 2.48 from the first buckling mode --------------------------------
#: Valid aspect ratios of :func:`landau_constants`: omega = lambda2 A2 / 2 > 0 needs
#: lambda2 = c - 3 > 0, i.e. epsilon < e^{-3/2} = 0.2231.
LANDAU_EPSILON_RANGE = (0.0, math.exp(-1.5))
#: Largest Gauss-Legendre node count of :func:`landau_constants` (any count above twice
#: the mode's degree already integrates exactly).
MAX_QUADRATURE_NODES = 4096


@dataclass(frozen=True)
class LandauConstants:
    """Constants of the amplitude equation (2.48) and the integrals they come from.

    Attributes
    ----------
    mu_cr : float
        First buckling threshold :math:`\\bar\\mu_{cr}` [thesis eq. 2.46].
    A1, A2 : float
        The projections :math:`A_1 = \\int\\phi\\phi_{ssss}`,
        :math:`A_2 = \\int\\phi\\phi_s^2\\phi_{ssss}`.
    gamma, omega, sigma : float
        Linear growth coefficient, cubic saturation and noise strength of eq. 2.48.
    epsilon, lp_over_L : float
        The inputs.
    resolution : int
        Galerkin resolution of the buckling mode.
    error : float
        Relative drift of :math:`\\bar\\mu_{cr}` between resolutions (eigen solver).
    quadrature_nodes : int
        Gauss-Legendre nodes used for :math:`A_1, A_2`.
    """

    mu_cr: float
    A1: float
    A2: float
    gamma: float
    omega: float
    sigma: float
    epsilon: float
    lp_over_L: float
    resolution: int
    error: float
    quadrature_nodes: int


def landau_constants(epsilon: float = 0.01, lp_over_L: float = 10.0, *,
                     quadrature_nodes: int | None = None) -> LandauConstants:
    r"""The constants of the amplitude equation [thesis eq. 2.48] from the first buckling
    mode :math:`\phi` of eq. 2.46 (:func:`theory.eigen.buckling_modes`).

    .. math:: \gamma = \frac{\lambda_1 A_1}{\bar\mu_{cr}}, \qquad
              \omega = \frac{\lambda_2 A_2}{2}, \qquad
              \sigma = \frac{2\lambda_1}{\ell_p/L}, \qquad
              A_1 = \int_{-1/2}^{1/2} \phi\,\phi_{ssss}\,ds, \quad
              A_2 = \int_{-1/2}^{1/2} \phi\,\phi_s^2\,\phi_{ssss}\,ds .

    Normalization: :math:`\int_{-1/2}^{1/2}\phi^2\,ds = 1`, the one for which the
    projection of eq. 2.47 on :math:`\phi` gives eq. 2.48 with
    :math:`\langle\zeta(t)\zeta(t')\rangle = \delta(t - t')`. Because :math:`\phi` solves
    :math:`\lambda_1\phi_{ssss} = \bar\mu_{cr}\mathcal L[\phi]`, the fourth derivative is
    evaluated as :math:`(\bar\mu_{cr}/\lambda_1)\mathcal L[\phi]` (lower derivatives of
    the spectral mode, no loss of accuracy), so :math:`\gamma = \int\phi\,\mathcal L[\phi]`.
    The mode is a polynomial of degree :math:`d` (the Galerkin resolution minus one), so
    the integrand of :math:`A_2` has degree :math:`4d - 2` and Gauss–Legendre quadrature
    with :math:`n \ge 2d` nodes integrates it exactly; that is the default.

    Parameters
    ----------
    epsilon : float
        Aspect ratio, in :math:`(0, e^{-3/2}) = (0, 0.2231)`: :math:`\omega > 0` needs
        :math:`\lambda_2 = c - 3 > 0`.
    lp_over_L : float
        Persistence length over filament length, positive and finite.
    quadrature_nodes : int, optional
        Gauss–Legendre node count, an integer in :math:`[2d, 4096]` (default :math:`2d`,
        exact; more nodes give the same values to rounding).

    Returns
    -------
    LandauConstants
        :math:`\gamma, \omega, \sigma`, the integrals and the mode's resolution
        (:math:`\sigma` is ``inf`` where :math:`2\lambda_1/(\ell_p/L)` exceeds the float
        range, ``lp_over_L`` below about 1e-306).
    """
    from theory.eigen import buckling_modes
    from theory.parameters import Slenderness, require_integer

    require_in_range("epsilon", epsilon, *LANDAU_EPSILON_RANGE,
                     why="omega = lambda2 A2 / 2 > 0 needs lambda2 = ln(1/epsilon^2) - 3 > 0")
    sl = Slenderness(epsilon)
    lp_over_L = float(require_positive("lp_over_L", lp_over_L))
    if quadrature_nodes is not None:
        require_integer("quadrature_nodes", quadrature_nodes, 2, MAX_QUADRATURE_NODES)
    result = buckling_modes(sl.epsilon, n_modes=1)
    degree = result.resolution - 1                # the Galerkin mode is a polynomial
    exact = 2 * degree                            # Gauss-Legendre: exact to 4 d - 1 >= 4 d - 2
    if quadrature_nodes is None:
        nodes = exact
    else:
        nodes = require_integer("quadrature_nodes", quadrature_nodes, exact,
                                MAX_QUADRATURE_NODES,
                                why=f"the integrand has degree {4 * degree - 2}; Gauss-"
                                    f"Legendre needs {exact} nodes to integrate it exactly")
    mu_cr = float(result.eigenvalues[0])
    x, w = roots_legendre(nodes)
    s, w = 0.5 * x, 0.5 * w
    phi, phi_s, phi_ss = (result.mode(0, s, d) for d in range(3))
    ratio = sl.lambda1 / (sl.lambda1 + sl.lambda2)
    operator = phi + 0.5 * ratio * (s * s - 0.25) * phi_ss + s * phi_s     # L[phi], eq. 2.45
    phi_ssss = mu_cr / sl.lambda1 * operator
    A1 = float(w @ (phi * phi_ssss))
    A2 = float(w @ (phi * phi_s**2 * phi_ssss))
    with np.errstate(over="ignore"):
        sigma = float(np.float64(2.0 * sl.lambda1) / np.float64(lp_over_L))
    return LandauConstants(mu_cr=mu_cr, A1=A1, A2=A2, gamma=sl.lambda1 * A1 / mu_cr,
                           omega=sl.lambda2 * A2 / 2.0, sigma=sigma,
                           epsilon=sl.epsilon, lp_over_L=lp_over_L,
                           resolution=result.resolution, error=float(result.errors[0]),
                           quadrature_nodes=nodes)
