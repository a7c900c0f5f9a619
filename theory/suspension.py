r"""Mean-field stability of a sedimenting suspension of weakly flexible fibers [thesis ch. 5].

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

Errata (printed formulas that the derivation contradicts; the code follows the derivation)
    - (5.40): the bracket :math:`[1 - (\boldsymbol p\cdot\hat{\boldsymbol z})^2]` must read
      :math:`[1 - 2(\boldsymbol p\cdot\hat{\boldsymbol z})^2]`; only then does it give
      :math:`J_1` and (5.41) (printed, eta = 0 gives :math:`\sigma_m = \sqrt{4/3}`, not 1).
    - (5.43): the closed form of :math:`J_2` ends with :math:`/128\eta^4`, not
      :math:`/128\eta^2` (:func:`J2_closed_form`).
    - (5.56), hence (5.65): the O(k^2) coefficient of the denominator is
      :math:`\tfrac92 J_2`, not :math:`\tfrac38 J_2` (:func:`omega_1`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import integrate, optimize, special

from .parameters import Slenderness, require_finite, require_in_range, require_positive
from .sedimentation import rotation_coefficient

__all__ = [
    "SuspensionCoefficients",
    "coefficients",
    "require_eta",
    "anisotropy_parameter",
    "isotropic_scales",
    "base_state_normalization",
    "base_state",
    "orientation_average",
    "orientation_function",
    "J1",
    "J2",
    "K1",
    "K2",
    "L1",
    "L2",
    "large_eta_form",
    "small_eta_form",
    "J1_closed_form",
    "J2_closed_form",
    "long_wave_growth_rate",
    "long_wave_coefficient",
    "long_wave_expansion",
    "marginal_wavenumber",
    "DispersionRoot",
    "growth_rate",
    "isotropic_growth_rate",
    "ALIGNED_GROWTH_RATE",
    "aligned_frequency",
    "aligned_growth_rate",
    "omega_1",
    "brownian_max_growth_rate",
    "flexible_max_growth_rate",
    "PHASE_CONTOUR_LEVELS",
    "REGIME_THRESHOLD",
    "REGIMES",
    "direct_effect_sizes",
    "regime",
    "asymptotic_max_growth_rate",
]


# ----------------------------------------------------------------------------------------
# parameters
# ----------------------------------------------------------------------------------------
class SuspensionCoefficients:
    r"""The geometric constants of chapter 5 for aspect ratio ``epsilon`` [thesis 5.1, 5.12].

    Attributes ``c``, ``lambda1``, ``lambda2``, ``lambda3`` (from
    :class:`theory.parameters.Slenderness`) and ``A`` :math:`= 3(c - 7/2)/80` (eq. 5.2, the
    spheroidal fiber of chapter 4 with :math:`B = r^4`).
    """

    __slots__ = ("epsilon", "c", "lambda1", "lambda2", "lambda3", "A")

    def __init__(self, epsilon: float):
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


def coefficients(epsilon: float = 0.01) -> SuspensionCoefficients:
    """:class:`SuspensionCoefficients` of aspect ratio ``epsilon`` (validated: A > 0)."""
    return SuspensionCoefficients(epsilon)


def _require_beta(beta):
    return require_positive("beta", beta, why="the elasto-gravitation number is positive "
                            "and finite")


def _require_Pe(Pe):
    return require_positive("Pe", Pe, why="the Peclet number is positive and finite")


def _require_N(N):
    return require_positive("N", N, why="the effective volume fraction 8 pi n L^3 is positive")


def require_eta(eta):
    """Validate the anisotropy parameter: finite, ``eta >= 0``."""
    return require_positive("eta", eta, allow_zero=True,
                            why="eta = A Pe / (4 lambda3 beta) is non-negative and finite")


def anisotropy_parameter(Pe, beta, epsilon: float = 0.01):
    r"""The base-state anisotropy :math:`\eta = A\,Pe/(4\lambda_3\beta)` [thesis eq. 5.19, 6.1]."""
    Pe, beta = _require_Pe(Pe), _require_beta(beta)
    k = coefficients(epsilon)
    return (k.A * Pe / (4.0 * k.lambda3 * beta))[()]


def isotropic_scales(epsilon: float = 0.01, N: float = 1.0) -> tuple[float, float]:
    r"""``(omega_m, k_m)`` of the isotropic rigid-rod suspension [thesis eq. 5.30, 5.34]:
    :math:`\omega_m = \sqrt{\mathcal N\lambda_2/5}`, :math:`k_m = \sqrt{3\mathcal N/\lambda_2}`."""
    N = float(_require_N(N))
    lam2 = coefficients(epsilon).lambda2
    return math.sqrt(N * lam2 / 5.0), math.sqrt(3.0 * N / lam2)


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


def base_state_normalization(eta):
    r""":math:`Z(\eta) = \int_{-1}^1 e^{-2\eta u^2}du = \sqrt{\pi/2\eta}\,\mathrm{erf}\sqrt{2\eta}`
    [thesis eq. 5.19], with :math:`Z(0) = 2` and no cancellation at any ``eta``."""
    eta = require_eta(eta)
    return (math.sqrt(math.pi) * _erf_over_x(np.sqrt(2.0 * eta)))[()]


def base_state(theta, eta):
    r"""Base-state orientation distribution [thesis eq. 5.17, 5.19].

    .. math:: \Psi_0(\theta) = \frac{1}{2\pi}\frac{e^{-2\eta\cos^2\theta}}{Z(\eta)},
              \qquad \int_\Omega \Psi_0\,d\boldsymbol p = 1 .

    ``eta = 0`` is isotropic, :math:`1/4\pi`; as :math:`\eta\to\infty` it tends to
    :math:`\delta(\theta - \pi/2)/2\pi` (fibers perpendicular to gravity). Vectorized over
    ``theta`` and ``eta``; no overflow for any finite ``eta``.
    """
    theta = require_finite("theta", theta)
    eta = require_eta(eta)
    u = np.cos(theta)
    return (np.exp(-2.0 * eta * u * u) / (2.0 * math.pi * base_state_normalization(eta)))[()]


# ----------------------------------------------------------------------------------------
# orientation averages over the base state
# ----------------------------------------------------------------------------------------
#: Gauss-Legendre nodes of the base-state average. The integrand is exp(-t^2) times a
#: polynomial of degree <= 10 in u = t / sqrt(2 eta) on t in [0, min(sqrt(2 eta), 9)];
#: 64 nodes integrate it to rounding (measured against mpmath at 30 digits).
AVERAGE_NODES = 64
#: Where the Gaussian weight is cut for large eta: exp(-T_CUT^2) = 7e-36 relative.
T_CUT = 9.0
_GL_X, _GL_W = np.polynomial.legendre.leggauss(AVERAGE_NODES)
_GL_X, _GL_W = 0.5 * (_GL_X + 1.0), 0.5 * _GL_W          # on [0, 1]

#: The defining integrands of [thesis eq. 5.42, 5.43, 5.59, 5.60, 5.63, 5.64, 5.45] as
#: polynomials in u^2: coefficient j of u^(2j) is (a_j, b_j), meaning a_j + b_j eta
#: (expanded with sympy from the printed integrands; tests re-expand them).
ORIENTATION_POLYNOMIALS: dict[str, tuple[tuple[float, float], ...]] = {
    # (1 - u^2)(1 - 2u^2)                                              [5.42]
    "J1": ((1, 0), (-3, 0), (2, 0)),
    # u^2 (1 - u^2)^2 (1 - 2u^2)                                       [5.43]
    "J2": ((0, 0), (1, 0), (-4, 0), (5, 0), (-2, 0)),
    # u^2 (1 - u^2)(4 eta (1 - u^2) + 3)                               [5.59]
    "K1": ((0, 0), (3, 4), (-3, -8), (0, 4)),
    # u^2 (1 - u^2)^2 (4 eta (1 - u^2) + 3)                            [5.60]
    "K2": ((0, 0), (3, 4), (-6, -12), (3, 12), (0, -4)),
    # -(24 eta + 12) u^2 (1-u^2) + (4 eta + 3)(1 + u^2) - 4 eta (u^2 + u^4)
    #   + 32 eta (1 - u^2) u^4                                         [5.63]
    "L1": ((3, 4), (-9, -24), (12, 52), (0, -32)),
    # -(156 eta + 90) u^4 (1-u^2)^2 + 10 (4 eta + 3)[u^4 (1-u^2) + 3/4 u^2 (1-u^2)^2]
    #   - 40 eta [(1-u^2) u^6 + 3/4 (1-u^2)^2 u^4] + 192 eta (1-u^2)^2 u^6   [5.64]
    "L2": ((0, 0), (22.5, 30), (-105, -206), (172.5, 514), (-90, -530), (0, 192)),
    # 1 - u^2, the average in the marginal wavenumber                  [5.45]
    "S2": ((1, 0), (-1, 0)),
}


def _average_nodes(eta):
    """Nodes u (shape eta.shape + (n,)) and normalized weights of the base-state average.

    Gauss-Legendre on u in [0, u_c], u_c = min(1, T_CUT / sqrt(2 eta)), weighted by
    exp(-2 eta u^2) and divided by the same rule's integral of the weight: exact for
    polynomials at eta = 0, and resolving the Gaussian of width 1/sqrt(4 eta) at large eta.
    """
    eta = np.asarray(eta, dtype=float)
    t_max = np.sqrt(2.0 * eta)
    u_c = np.where(t_max > T_CUT, T_CUT / np.where(t_max > T_CUT, t_max, 1.0), 1.0)
    u = u_c[..., None] * _GL_X
    w = _GL_W * np.exp(-2.0 * eta[..., None] * u * u)
    return u, w / w.sum(axis=-1, keepdims=True)


def orientation_average(f, eta):
    r"""Base-state average :math:`\langle f\rangle_\eta = \int_{-1}^1 e^{-2\eta u^2} f(u)\,du
    \big/ \int_{-1}^1 e^{-2\eta u^2}\,du` of an even function ``f(u)`` [thesis eq. 5.42].

    ``f`` is called with an array of nodes ``u`` of shape ``eta.shape + (64,)`` and must
    be vectorized. Exact for polynomials of degree < 128 at ``eta = 0``; for eta > 0 the
    error is that of 64-point Gauss-Legendre on the Gaussian (rounding level for
    polynomials of moderate degree, tested against mpmath).
    """
    eta = require_eta(eta)
    u, w = _average_nodes(eta)
    return np.sum(w * f(u), axis=-1)[()]


def orientation_function(name: str, eta):
    r"""One of the functions :math:`J_1, J_2, K_1, K_2, L_1, L_2` [thesis eq. 5.42-5.43,
    5.59-5.60, 5.63-5.64] (or ``"S2"`` :math:`= \langle 1 - u^2\rangle`), evaluated from
    its defining ratio of integrals over :math:`u \in [-1, 1]` for any ``eta`` in
    :math:`[0, \infty)` (see :func:`orientation_average`). Vectorized over ``eta``.
    """
    if name not in ORIENTATION_POLYNOMIALS:
        raise ValueError(f"name = {name!r} is not one of {sorted(ORIENTATION_POLYNOMIALS)}")
    eta = require_eta(eta)
    coef = ORIENTATION_POLYNOMIALS[name]
    eta_n = eta[..., None]

    def integrand(u):
        u2 = u * u
        out = np.zeros_like(u)
        for a, b in reversed(coef):                    # Horner in u^2
            out = out * u2 + (a + b * eta_n)
        return out

    return orientation_average(integrand, eta)


def J1(eta):
    r""":math:`J_1(\eta) = \langle(1-u^2)(1-2u^2)\rangle_\eta` [thesis eq. 5.42];
    :math:`J_1(0) = 2/5`, :math:`J_1(\infty) = 1`."""
    return orientation_function("J1", eta)


def J2(eta):
    r""":math:`J_2(\eta) = \langle u^2(1-u^2)^2(1-2u^2)\rangle_\eta` [thesis eq. 5.43];
    :math:`J_2(0) = 8/315`, :math:`J_2 \sim 1/4\eta` as :math:`\eta\to\infty`."""
    return orientation_function("J2", eta)


def K1(eta):
    r""":math:`K_1(\eta) = \langle u^2(1-u^2)(4\eta(1-u^2)+3)\rangle_\eta` [thesis eq. 5.59].

    An integration by parts (:math:`4\eta u\,e^{-2\eta u^2} = -\partial_u e^{-2\eta u^2}`)
    shows :math:`K_1 = J_1` identically; the tests check it.
    """
    return orientation_function("K1", eta)


def K2(eta):
    r""":math:`K_2(\eta) = \langle u^2(1-u^2)^2(4\eta(1-u^2)+3)\rangle_\eta` [thesis eq. 5.60]."""
    return orientation_function("K2", eta)


def L1(eta):
    r""":math:`L_1(\eta)` of [thesis eq. 5.63]; :math:`L_1(0) = 12/5`,
    :math:`L_1/J_1 \to 4\eta` as :math:`\eta\to\infty`."""
    return orientation_function("L1", eta)


def L2(eta):
    r""":math:`L_2(\eta)` of [thesis eq. 5.64]; :math:`L_2 \to 15/2` as :math:`\eta\to\infty`."""
    return orientation_function("L2", eta)


def _double_factorial_odd(j):
    return math.prod(range(1, 2 * j, 2))


def large_eta_form(name: str, eta):
    r"""Large-``eta`` form of :func:`orientation_function`: the full-line Gaussian moments
    :math:`\langle u^{2j}\rangle = (2j-1)!!/(4\eta)^j`, a polynomial in :math:`1/\eta`
    (e.g. :math:`J_1 = 1 - 3/4\eta + 3/8\eta^2`). It differs from the exact function by
    terms :math:`O(\eta^{1/2} e^{-2\eta})` (below 1e-15 relative for eta > 20)."""
    if name not in ORIENTATION_POLYNOMIALS:
        raise ValueError(f"name = {name!r} is not one of {sorted(ORIENTATION_POLYNOMIALS)}")
    eta = require_positive("eta", eta)
    out = np.zeros_like(eta)
    for j, (a, b) in enumerate(ORIENTATION_POLYNOMIALS[name]):
        out = out + (a + b * eta) * _double_factorial_odd(j) / (4.0 * eta) ** j
    return out[()]


def small_eta_form(name: str, eta, terms: int = 30):
    r"""Small-``eta`` series of :func:`orientation_function`: the moments
    :math:`\langle u^{2j}\rangle = \sum_n \frac{(-2\eta)^n}{n!(2j+2n+1)} \big/
    \sum_n \frac{(-2\eta)^n}{n!(2n+1)}` summed to ``terms`` terms (accurate for
    :math:`\eta \lesssim 1`; at eta = 0 it gives the exact limits, e.g. :math:`J_1(0) = 2/5`)."""
    if name not in ORIENTATION_POLYNOMIALS:
        raise ValueError(f"name = {name!r} is not one of {sorted(ORIENTATION_POLYNOMIALS)}")
    eta = require_in_range("eta", eta, 0.0, 2.0, low_open=False,
                           why="the small-eta series is used for eta <= 2")
    n = np.arange(terms)
    factorial = np.array([math.factorial(int(i)) for i in n], dtype=float)
    powers = (-2.0 * eta[..., None]) ** n / factorial

    def moment_sum(j):
        return np.sum(powers / (2 * j + 2 * n + 1), axis=-1)

    z = moment_sum(0)
    out = np.zeros_like(eta)
    for j, (a, b) in enumerate(ORIENTATION_POLYNOMIALS[name]):
        out = out + (a + b * eta) * moment_sum(j) / z
    return out[()]


def _E(eta):
    """exp(-2 eta) / erf(sqrt(2 eta)), the transcendental part of the closed forms."""
    return np.exp(-2.0 * eta) / special.erf(np.sqrt(2.0 * eta))


def J1_closed_form(eta):
    r"""Closed form of :math:`J_1` [thesis eq. 5.42], derived (and as printed):

    .. math:: J_1 = \frac{2\eta - 3}{2\sqrt{2\pi\eta^3}}\frac{e^{-2\eta}}{\mathrm{erf}\sqrt{2\eta}}
              + \frac{8\eta^2 - 6\eta + 3}{8\eta^2}.

    It cancels catastrophically as :math:`\eta\to0` (use :func:`J1` there); ``eta > 0``.
    """
    eta = require_positive("eta", eta, why="the closed form is singular at eta = 0")
    return ((2 * eta - 3) / (2 * np.sqrt(2 * math.pi * eta**3)) * _E(eta)
            + (8 * eta**2 - 6 * eta + 3) / (8 * eta**2))[()]


def J2_closed_form(eta):
    r"""Closed form of :math:`J_2` [thesis eq. 5.43], derived:

    .. math:: J_2 = \frac{8\eta^2 - 10\eta + 105}{32\sqrt{2\pi\eta^7}}
              \frac{e^{-2\eta}}{\mathrm{erf}\sqrt{2\eta}}
              + \frac{32\eta^3 - 96\eta^2 + 150\eta - 105}{128\eta^4}.

    **Erratum:** the thesis prints the last denominator as :math:`128\eta^2`, which would
    make :math:`J_2 \sim \eta/4 \to \infty`, against its own statement
    :math:`J_2(\infty) = 0` and the defining integral. Cancels as :math:`\eta\to0`; ``eta > 0``.
    """
    eta = require_positive("eta", eta, why="the closed form is singular at eta = 0")
    return ((8 * eta**2 - 10 * eta + 105) / (32 * np.sqrt(2 * math.pi * eta**7)) * _E(eta)
            + (32 * eta**3 - 96 * eta**2 + 150 * eta - 105) / (128 * eta**4))[()]


# ----------------------------------------------------------------------------------------
# the base-state dispersion relation (beta, Pe -> infinity at fixed eta)
# ----------------------------------------------------------------------------------------
def long_wave_growth_rate(eta):
    r"""Zero-wavenumber (maximum) growth rate of the base-state instability [thesis eq. 5.41]:

    .. math:: \sigma_m(\eta) = \sqrt{5/2}\,J_1(\eta)^{1/2},

    increasing from 1 (isotropic, eq. 5.35) to :math:`\sqrt{5/2}` (aligned, eq. 5.38).
    """
    return np.sqrt(2.5 * J1(eta))[()]


def long_wave_coefficient(eta):
    r"""The :math:`O(k^{*2})` coefficient of the long-wave growth rate [thesis eq. 5.41]:

    .. math:: \sigma = \sigma_m(\eta) + C(\eta)\,k^{*2} + O(k^{*4}), \qquad
              C(\eta) = -\frac{27\sqrt{10}}{8}\frac{J_2}{J_1^{3/2}},

    with :math:`C(0) = -15/14` [5.35] and :math:`C \to 0` as :math:`\eta\to\infty` [5.38].
    """
    return (-27.0 * math.sqrt(10.0) / 8.0 * J2(eta) / J1(eta) ** 1.5)[()]


def long_wave_expansion(k_star, eta):
    r""":math:`\sigma_m(\eta) + C(\eta) k^{*2}` [thesis eq. 5.41]; at eta = 0 it is
    :math:`1 - \tfrac{15}{14}k^{*2}` [5.35]."""
    k_star = require_positive("k_star", k_star, allow_zero=True)
    return (long_wave_growth_rate(eta) + long_wave_coefficient(eta) * k_star**2)[()]


def marginal_wavenumber(eta):
    r"""Zero-growth-rate wavenumber :math:`k_m^*(\eta)` [thesis eq. 5.45-5.46]:

    .. math:: k_m^{*2} = 1 + \frac{4\eta}{3}\langle 1 - u^2\rangle_\eta
              = 1 + \frac43\sqrt{\frac{\eta}{2\pi}}\frac{e^{-2\eta}}{\mathrm{erf}\sqrt{2\eta}}
                + \frac{4\eta - 1}{3},

    evaluated from the average (no cancellation as :math:`\eta\to0`); it grows as
    :math:`\sqrt{4\eta/3}` for large eta.
    """
    eta = require_eta(eta)
    return np.sqrt(1.0 + 4.0 * eta / 3.0 * orientation_function("S2", eta))[()]


@dataclass(frozen=True)
class DispersionRoot:
    """A normalized growth rate with its error estimate (absolute, in units of omega_m)."""

    sigma: np.ndarray | float
    error: np.ndarray | float


#: Relative tolerance asked of each adaptive quadrature in :func:`growth_rate`.
DISPERSION_RTOL = 1e-12
#: Absolute tolerance of each quadrature (the integrals are O(1)): rounding level.
DISPERSION_ATOL = 1e-15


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
    if k_star == 0.0:
        return sigma_m, 4e-16 * sigma_m
    k_marg = float(marginal_wavenumber(eta))
    if k_star >= k_marg:
        return 0.0, 0.0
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


def growth_rate(k_star, eta, *, full_output: bool = False):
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

    Numerics: the azimuthal integral is exact; the polar one is adaptive Gauss-Kronrod with
    relative tolerance 1e-12 in the angle from the equator, split at the boundary layers of
    width :math:`\sigma/\sqrt{15}k^*` that form as :math:`\sigma \to 0` (the nearly
    singular integrand). For :math:`k^* < k_m^*/2` the relation is solved as written; nearer
    the marginal wavenumber as :math:`\sigma\langle w/\sqrt{\sigma^2 + b^2}\rangle =
    3(k_m^{*2} - k^{*2})` (:math:`w = 3 + 4\eta(1-u^2)`), whose positive integrand keeps
    the relative accuracy of :math:`\sigma` as it vanishes. The root is bracketed (Brent).
    ``full_output=True`` returns a :class:`DispersionRoot` whose ``error`` is the quadrature
    error propagated through the slope of the dispersion relation plus the root tolerance.
    Vectorized over broadcast ``k_star >= 0`` and ``eta >= 0``.
    """
    k_star = require_positive("k_star", k_star, allow_zero=True)
    eta = require_eta(eta)
    k_b, eta_b = np.broadcast_arrays(k_star, eta)
    sigma = np.empty(k_b.shape)
    error = np.empty(k_b.shape)
    for idx in np.ndindex(k_b.shape):
        sigma[idx], error[idx] = _growth_rate_scalar(float(k_b[idx]), float(eta_b[idx]))
    if full_output:
        return DispersionRoot(sigma[()], error[()])
    return sigma[()]


def isotropic_growth_rate(k_star, *, full_output: bool = False):
    r"""Growth rate of the isotropic rigid-rod suspension, Koch & Shaqfeh's problem
    [thesis eq. 5.30]: :func:`growth_rate` at :math:`\eta = 0`; :math:`\sigma(0) = 1`,
    :math:`\sigma = 1 - \tfrac{15}{14}k^{*2} + O(k^{*4})` [5.35], zero at :math:`k^* = 1`."""
    return growth_rate(k_star, 0.0, full_output=full_output)


# ----------------------------------------------------------------------------------------
# the perfectly aligned base state [thesis 5.3.3, 5.3.5]
# ----------------------------------------------------------------------------------------
#: Growth rate of the perfectly aligned rigid suspension, sqrt(5/2) [thesis eq. 5.38].
ALIGNED_GROWTH_RATE = math.sqrt(2.5)


def _require_alpha(alpha):
    return require_in_range("alpha", alpha, 0.0, math.pi, low_open=False, high_open=False,
                            why="the wave direction is measured from gravity")


def aligned_frequency(k_star, beta, epsilon: float = 0.01, N: float = 1.0,
                      alpha: float = math.pi / 2):
    r"""Complex frequency of the growing mode of the perfectly aligned suspension
    :math:`\Psi_0 = \delta(\theta - \pi/2)/2\pi` with flexibility [thesis eq. 5.73, 5.75],
    normalized by :math:`\omega_m`, for a wave :math:`\hat k = (\sin\alpha, 0, \cos\alpha)`:

    .. math:: \omega = -\lambda_1 k\cos\alpha - \frac{iA}{2\beta}
              + i\sqrt{\frac{A^2}{4\beta^2} + \frac{\lambda_2\mathcal N\sin^4\alpha}{2}} .

    For a horizontal wave (``alpha = pi/2``) I re-derived it from the ansatz
    :math:`\tilde\psi = f_1\delta + f_2\delta'` in (5.71)-(5.72):
    :math:`\Omega^2 + (A/\beta)\Omega - \lambda_2\mathcal N/2 = 0` with :math:`\omega = i\Omega`.
    ``k_star`` (= k/k_m) only enters the real part (vertical propagation).
    """
    k_star = require_positive("k_star", k_star, allow_zero=True)
    beta = _require_beta(beta)
    alpha = _require_alpha(alpha)
    k = coefficients(epsilon)
    omega_m, k_m = isotropic_scales(epsilon, N)
    x = k.A / (2.0 * beta * omega_m)
    q = 2.5 * np.sin(alpha) ** 4                   # lambda2 N sin^4(alpha) / (2 omega_m^2)
    growth = q / (x + np.sqrt(x * x + q))           # -x + sqrt(x^2 + q), no cancellation
    real = -k.lambda1 * k_star * k_m * np.cos(alpha) / omega_m
    return (real + 1j * growth)[()]


def aligned_growth_rate(beta, epsilon: float = 0.01, N: float = 1.0,
                        alpha: float = math.pi / 2):
    r"""Growth rate of the perfectly aligned suspension of flexible fibers
    [thesis eq. 5.74, 5.75]:

    .. math:: \sigma = -\frac{A}{2\omega_m\beta}
              + \sqrt{\frac{A^2}{4\omega_m^2\beta^2} + \frac52\sin^4\alpha},

    evaluated as :math:`\tfrac52\sin^4\alpha/(x + \sqrt{x^2 + \tfrac52\sin^4\alpha})`,
    :math:`x = A/2\omega_m\beta` (no cancellation for small beta, where
    :math:`\sigma \approx 5\omega_m\beta\sin^4\alpha/2A`). Independent of the wavenumber;
    tends to :math:`\sqrt{5/2}` [5.38] as :math:`\beta\to\infty`.
    """
    return np.imag(aligned_frequency(0.0, beta, epsilon, N, alpha))[()]


# ----------------------------------------------------------------------------------------
# direct effects of Brownian motion and flexibility [thesis 5.3.4]
# ----------------------------------------------------------------------------------------
def omega_1(k_star, eta, epsilon: float = 0.01, N: float = 1.0):
    r"""First-order correction :math:`\omega_1` of the complex frequency,
    :math:`\omega = \omega_0 + Pe^{-1}\omega_1 + O(Pe^{-2})` at fixed eta, in the long-wave
    limit [thesis eq. 5.65, corrected]:

    .. math:: \omega_1 = -i\frac{\lambda_3}{2}\frac{L_1}{J_1}
              - ik^2\Big[-\frac{\lambda_2\lambda_3}{\mathcal N}\frac{L_2}{J_1^2}
              + \frac{\lambda_1K_1}{J_1} + \frac{3\lambda_2}{4}\frac{K_2}{J_1}
              + \frac{9\lambda_2\lambda_3}{2\mathcal N}\frac{L_1J_2}{J_1^3}\Big] + O(k^4),

    in the thesis's units of time (:math:`8\pi\mu L^2/F_G`), with :math:`k = k^*k_m`; the
    growth-rate correction is :math:`\sigma_1 = \mathrm{Im}\,\omega_1/\omega_m`.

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
    Vectorized over ``k_star`` and ``eta``.
    """
    k_star = require_positive("k_star", k_star, allow_zero=True)
    eta = require_eta(eta)
    c = coefficients(epsilon)
    _, k_m = isotropic_scales(epsilon, N)
    N = float(N)
    j1, j2, k1, k2, l1, l2 = (orientation_function(n, eta)
                              for n in ("J1", "J2", "K1", "K2", "L1", "L2"))
    lam23 = c.lambda2 * c.lambda3 / N
    k2_term = (-lam23 * l2 / j1**2 + c.lambda1 * k1 / j1 + 0.75 * c.lambda2 * k2 / j1
               + 4.5 * lam23 * l1 * j2 / j1**3)
    return np.asarray(-0.5j * c.lambda3 * l1 / j1 - 1j * (k_star * k_m) ** 2 * k2_term)[()]


def brownian_max_growth_rate(Pe, eta, epsilon: float = 0.01, N: float = 1.0):
    r"""Maximum growth rate with the direct effect of Brownian motion [thesis eq. 5.66]:

    .. math:: \sigma_m^{Pe}(Pe;\eta) = \sigma_m(\eta)
              - \frac{\lambda_3}{2\omega_m}\frac{L_1}{J_1}Pe^{-1} + O(Pe^{-2}).

    At eta = 0 (:math:`L_1/J_1 = 6`) it is the first term of the exact isotropic Brownian
    result :math:`\sigma = -x + \sqrt{x^2 + 1}`, :math:`x = 3\lambda_3/\omega_m Pe`.
    """
    Pe = _require_Pe(Pe)
    eta = require_eta(eta)
    c = coefficients(epsilon)
    omega_m, _ = isotropic_scales(epsilon, N)
    return (long_wave_growth_rate(eta)
            - c.lambda3 / (2 * omega_m) * L1(eta) / J1(eta) / Pe)[()]


def flexible_max_growth_rate(beta, eta, epsilon: float = 0.01, N: float = 1.0):
    r"""Maximum growth rate with the direct effect of flexibility [thesis eq. 5.67]:

    .. math:: \sigma_m^{\beta}(\beta;\eta) = \sigma_m(\eta)
              - \frac{A}{8\omega_m\eta}\frac{L_1}{J_1}\beta^{-1} + O(\beta^{-2}),

    (5.66) with :math:`Pe^{-1} = A\beta^{-1}/4\lambda_3\eta`; as :math:`\eta\to\infty`
    (:math:`L_1/J_1 \to 4\eta`) the correction tends to :math:`-A/2\omega_m\beta`, the
    first-order term of (5.74). ``eta > 0``.
    """
    beta = _require_beta(beta)
    eta = require_positive("eta", eta, why="at eta = 0 the fixed-eta expansion has Pe = 0")
    c = coefficients(epsilon)
    omega_m, _ = isotropic_scales(epsilon, N)
    return (long_wave_growth_rate(eta)
            - c.A / (8 * omega_m * eta) * L1(eta) / J1(eta) / beta)[()]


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
REGIMES = {
    "A": "near-isotropic base state, negligible direct effects: rigid-rod dynamics",
    "B": "anisotropic base state, negligible direct effects: self-similar enhancement",
    "C": "stabilization by the direct effect of flexibility",
    "D": "stabilization by the direct effect of rotational diffusion",
    "E": "combined direct effects of flexibility and Brownian motion",
}


def direct_effect_sizes(beta, Pe, epsilon: float = 0.01, N: float = 1.0):
    r"""The sizes of the two direct (stabilizing) effects on :math:`\sigma_m` [thesis 5.3.4]:
    Brownian :math:`3\lambda_3/(\omega_m Pe)` (the isotropic limit of (5.66),
    :math:`L_1/J_1 = 6`) and flexibility :math:`A/(2\omega_m\beta)` (the aligned limit of
    (5.67) and (5.74)). Returns ``(brownian, flexibility)``."""
    beta, Pe = _require_beta(beta), _require_Pe(Pe)
    c = coefficients(epsilon)
    omega_m, _ = isotropic_scales(epsilon, N)
    return (3 * c.lambda3 / (omega_m * Pe))[()], (c.A / (2 * omega_m * beta))[()]


def regime(beta, Pe, epsilon: float = 0.01, N: float = 1.0,
           threshold: float = REGIME_THRESHOLD):
    r"""The region (A)-(E) of the phase diagram [thesis fig. 5.9] at ``(beta, Pe)``.

    The thesis draws its boundaries "only to guide the eye"; this makes them definite with
    one rule: an effect is significant when it changes :math:`\sigma_m` by more than
    ``threshold`` (0.01, the thesis's width of regime A). With the direct effects of
    :func:`direct_effect_sizes` and the base-state enhancement
    :math:`\sigma_m(\eta) - 1` (5.41): (A) none significant; (B) only the base state;
    (C) flexibility, not Brownian motion; (D) Brownian motion, not flexibility; (E) both.
    Returns an array of one-letter strings (see :data:`REGIMES`).
    """
    threshold = float(require_positive("threshold", threshold))
    brownian, flexible = direct_effect_sizes(beta, Pe, epsilon, N)
    eta = anisotropy_parameter(Pe, beta, epsilon)
    base = long_wave_growth_rate(eta) - 1.0
    b, f, e = np.broadcast_arrays(brownian > threshold, flexible > threshold,
                                  base > threshold)
    out = np.where(b & f, "E", np.where(f, "C", np.where(b, "D", np.where(e, "B", "A"))))
    return out[()]


def asymptotic_max_growth_rate(beta, Pe, epsilon: float = 0.01, N: float = 1.0):
    r"""Maximum growth rate to first order in the direct effects at fixed
    :math:`\eta = A\,Pe/4\lambda_3\beta` [thesis eq. 5.66 = 5.67]: both forms are the same
    expansion, :math:`\sigma_m(\eta) - (\lambda_3/2\omega_m)(L_1/J_1)Pe^{-1}`."""
    eta = anisotropy_parameter(Pe, beta, epsilon)
    return brownian_max_growth_rate(Pe, eta, epsilon, N)
