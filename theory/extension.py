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

from dataclasses import dataclass
from typing import Any

import numpy as np

from theory.eigen.stretching import SIGMA_MAX
from theory.parameters import (
    ParameterTypeError,
    log_slenderness,
    require_finite,
    require_in_range,
    require_integer,
    require_integers,
    require_positive,
)

__all__ = [
    "stretched_tension",
    "stretched_tension_dimensional",
    "sigma_tilde",
    "sigma_tilde_dimensional",
    "biharmonic_eigenvalue",
    "biharmonic_mode",
    "biharmonic_variance",
    "fluctuation_variance",
    "end_variance",
    "FluctuationVariance",
    "SIGMA_MAX",
    "EIGENVALUE_INDEX_MAX",
    "MODE_INDEX_MAX",
]


def _product(factors: list[tuple[Any, int]]) -> np.ndarray | float:
    r""":math:`\prod_i f_i^{p_i}` without intermediate overflow or underflow.

    Each factor is split as :math:`f = m\,2^e` (``numpy.frexp``, :math:`|m| \in [1/2, 1)`);
    the mantissas are multiplied (a few roundings, as the plain product) and the exponents
    added, and ``numpy.ldexp`` gives the result: ``inf`` (or 0) only when the result itself
    is beyond the float range.
    """
    mantissa: Any = 1.0
    exponent: Any = 0
    for value, power in factors:
        m, e = np.frexp(np.asarray(value, dtype=float))
        mantissa = mantissa * m**power
        exponent = exponent + power * e.astype(np.int64)
    with np.errstate(over="ignore", under="ignore"):
        # ldexp's exponent is a C int: clip beyond the float range (the result is inf or 0)
        return np.ldexp(mantissa, np.clip(exponent, -5000, 5000).astype(np.int32))[()]


def stretched_tension(s: Any, mu_bar: Any, epsilon: Any) -> np.ndarray | float:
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

    Returns
    -------
    float or ndarray
        :math:`T(s)` in units of :math:`\kappa/L^2`, broadcast shape of the inputs.
    """
    s = require_in_range("s", s, 0.0, 1.0, low_open=False, high_open=False)
    mu_bar = require_positive("mu_bar", mu_bar)
    c = log_slenderness(epsilon)
    return (mu_bar * (s * (1.0 - s)) / (4.0 * (c - 1.0)))[()]


def stretched_tension_dimensional(x: Any, viscosity: Any, strain_rate: Any, length: Any,
                                  epsilon: Any) -> np.ndarray | float:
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

    Returns
    -------
    float or ndarray
        :math:`T(x)` in the units of :math:`\mu\dot\gamma L^2` (force); ``inf`` only if
        the value exceeds the float range.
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
    return _product([(2.0 * np.pi / (c - 1.0), 1), (viscosity, 1), (strain_rate, 1),
                     (half - x, 1), (half + x, 1)])


def sigma_tilde(mu_bar: Any, epsilon: Any) -> np.ndarray | float:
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

    Returns
    -------
    float or ndarray
        :math:`\tilde\Sigma`.
    """
    mu_bar = require_positive("mu_bar", mu_bar)
    c = log_slenderness(epsilon)
    return (mu_bar / (4.0 * np.pi**4 * (c - 1.0)))[()]


def sigma_tilde_dimensional(viscosity: Any, strain_rate: Any, length: Any,
                            bending_modulus: Any, epsilon: Any) -> np.ndarray | float:
    r""":math:`\tilde\Sigma` from dimensional quantities [thesis eq. 2.41].

    .. math:: \tilde\Sigma = \frac{2\mu\dot\gamma L^4}{\pi^3 \kappa \ln(1/(\epsilon^2 e))},

    equal to :func:`sigma_tilde` at :math:`\bar\mu = 8\pi\mu\dot\gamma L^4/\kappa`.

    Parameters
    ----------
    viscosity, strain_rate, length, bending_modulus : array_like
        :math:`\mu, \dot\gamma, L, \kappa > 0` in consistent units.
    epsilon : array_like
        Aspect ratio in (0, 0.5).

    Returns
    -------
    float or ndarray
        :math:`\tilde\Sigma` (dimensionless); ``inf`` only if the value exceeds the float
        range.
    """
    viscosity = require_positive("viscosity", viscosity)
    strain_rate = require_positive("strain_rate", strain_rate,
                                   why="the filament must lie on the extensional axis")
    length = require_positive("length", length)
    bending_modulus = require_positive("bending_modulus", bending_modulus)
    c = log_slenderness(epsilon)
    # SI values of biopolymers are tiny (L^4 ~ 1e-20, kappa ~ 1e-26): no underflow either
    return _product([(2.0 / (np.pi**3 * (c - 1.0)), 1), (viscosity, 1), (strain_rate, 1),
                     (length, 4), (bending_modulus, -1)])


# -- thermal fluctuations of a stretched filament [thesis 2.6.1, appendix A] ---------------
#
# Units: x is the position along the filament in units of L, x in [-1/2, 1/2] (so the
# rescaled coordinate of eq. 2.40 is xi = pi x); variances are in units of L^2.


#: Largest mode index of :func:`biharmonic_eigenvalue` (every integer below it is a float).
EIGENVALUE_INDEX_MAX = 10**15
#: Largest mode index of :func:`biharmonic_mode`: the phase :math:`k_n x` is rounded to
#: about :math:`10^{-16} k_n`, i.e. :math:`3\times10^{-9}` at this index.
MODE_INDEX_MAX = 10**7


def biharmonic_eigenvalue(n: Any) -> np.ndarray | float:
    r"""Eigenvalue :math:`\Lambda_n(0) = (k_n/\pi)^4` of the unstretched problem
    [thesis eq. A.25, A.28].

    :math:`\cos k_n \cosh k_n = 1`, :math:`k_n = (n + 1/2)\pi + \delta_n`
    (:func:`theory.eigen.free_beam_wavenumber`), evaluated as
    :math:`(n + 1/2 + \delta_n/\pi)^4` (so :math:`\Lambda_n \simeq (n + 1/2)^4`). Only the
    roots asked for are computed, so large indices cost nothing extra.

    Parameters
    ----------
    n : int or array_like of int
        Bending mode indices, integers in :math:`[1, 10^{15}]`.

    Returns
    -------
    float or ndarray
        :math:`\Lambda_n(0)`, shape of ``n``.
    """
    from theory.eigen.free_beam import free_beam_offset

    n = require_integers("n", n, 1, EIGENVALUE_INDEX_MAX)
    return ((n + 0.5 + free_beam_offset(n) / np.pi) ** 4)[()]


def biharmonic_mode(n: Any, x: Any) -> np.ndarray | float:
    r"""Bending mode :math:`W^{(n)}` of the unstretched filament [thesis eq. A.25-A.28],
    normalized as :math:`\int_{-1/2}^{1/2} W^2\,dx = 1` (eq. A.16 with :math:`L = 1`).

    Centred on the midpoint, the free-free beam modes are

    .. math::
        W^{(n)}(x) = \frac{\cos k x}{\cos(k/2)} + \frac{\cosh k x}{\cosh(k/2)}
        \quad (n \text{ odd: even modes}), \qquad
        W^{(n)}(x) = \frac{\sin k x}{\sin(k/2)} + \frac{\sinh k x}{\sinh(k/2)}
        \quad (n \text{ even: odd modes}),

    with :math:`k = k_n` (:func:`theory.eigen.free_beam_wavenumber`); the free-end
    conditions :math:`W'' = W''' = 0` at :math:`x = \pm 1/2` become
    :math:`\tan(k/2) = \mp\tanh(k/2)`, equivalent to eq. A.28, and these forms have unit mean
    square with :math:`|W(\pm 1/2)| = 2`. This is eq. A.26-A.27 shifted to the centre; the
    hyperbolic parts are written as :math:`e^{k(|x| - 1/2)}` ratios so that nothing
    overflows for large :math:`n`. Sign: :math:`W(1/2) = 2`.

    Parameters
    ----------
    n : int or array_like of int
        Bending mode indices, integers in :math:`[1, 10^7]`.
    x : array_like
        Position in units of L, in [-1/2, 1/2] (broadcast with ``n``).

    Returns
    -------
    float or ndarray
        :math:`W^{(n)}(x)`.
    """
    from theory.eigen import free_beam_wavenumber

    n = require_integers("n", n, 1, MODE_INDEX_MAX)
    x = require_in_range("x", x, -0.5, 0.5, low_open=False, high_open=False)
    n, x = np.broadcast_arrays(n, x)
    k = np.asarray(free_beam_wavenumber(n))
    a = np.abs(x)
    # cosh(kx)/cosh(k/2) and sinh(k|x|)/sinh(k/2) without overflow:
    decay = np.exp(k * (a - 0.5))
    ch = decay * (1.0 + np.exp(-2.0 * k * a)) / (1.0 + np.exp(-k))
    sh = decay * (-np.expm1(-2.0 * k * a)) / (-np.expm1(-k))
    even = n % 2 == 1
    return np.where(even, np.cos(k * x) / np.cos(k / 2) + ch,
                    np.sin(k * x) / np.sin(k / 2) + np.sign(x) * sh)[()]


def biharmonic_variance(x: Any) -> np.ndarray | float:
    r"""Closed form of :math:`V(x; 0)\,\ell_p/L^3` for the unstretched filament
    [thesis eq. 2.43 at :math:`\tilde\Sigma = 0`, appendix A.3]:

    .. math::
        \frac{\ell_p}{L^3} V(x; 0) = \frac{1}{\pi^4}\sum_{n\ge1}
        \frac{W^{(n)}(x)^2}{\Lambda_n(0)} = G(x, x)
        = \frac{1}{320} - \frac{37 x^2}{560} + \frac{5 x^4}{12} - \frac{x^6}{5},

    where :math:`G` is the generalized Green's function of :math:`\partial_x^4` with free
    ends on the complement of the rigid modes :math:`\{1, x\}`:
    :math:`\partial_x^4 G(x, y) = \delta(x - y) - 1 - 12 x y`,
    :math:`\int G\,dx = \int x G\,dx = 0` (its eigen-expansion is the mode sum). Derived with
    sympy (``tests/theory/test_extension.py``); the end value is :math:`1/105`.

    Parameters
    ----------
    x : array_like
        Position in units of L, in [-1/2, 1/2].

    Returns
    -------
    float or ndarray
        :math:`V(x; 0)\,\ell_p/L^3`, shape of ``x``.
    """
    x = require_in_range("x", x, -0.5, 0.5, low_open=False, high_open=False)
    x2 = x * x
    return (1 / 320 + x2 * (-37 / 560 + x2 * (5 / 12 - x2 / 5)))[()]


@dataclass(frozen=True)
class FluctuationVariance:
    """:math:`V(x; \\tilde\\Sigma)/L^2` with its error estimate and the resolution used.

    Attributes
    ----------
    x, variance, error : ndarray
        Positions (units of L), variances (units of L^2) and their error estimates.
    resolution : int
        Galerkin resolution :math:`N` (Richardson from :math:`N/2` and :math:`N`).
    n_modes : int or None
        Number of modes summed (``None``: all of the discretization's).
    """

    x: np.ndarray
    variance: np.ndarray
    error: np.ndarray
    resolution: int
    n_modes: int | None


def _variance_kernel(x: np.ndarray, sigma_tilde: float, n: int,
                     n_modes: int | None) -> np.ndarray:
    r""":math:`\pi^{-3}\sum_n (\text{basis}(\xi)^T y_n)^2/\Lambda_n` over the discrete bending
    modes (all of them, or the first ``n_modes``) of the Galerkin problem at ``n``."""
    from scipy.linalg import cho_factor, cho_solve, eigh

    from theory.eigen import get_discretization
    from theory.eigen.stretching import stretching_problem

    disc = get_discretization("galerkin").assemble(stretching_problem(sigma_tilde), n)
    A, B = np.asarray(disc.A), np.asarray(disc.B)
    # The first two Legendre-Galerkin basis functions span the rigid modes {1, xi}, exact
    # eigenvectors of the discrete problem; Q spans their B-orthogonal complement.
    Q = np.vstack([-np.linalg.solve(B[:2, :2], B[:2, 2:]), np.eye(n - 2)])
    K, M = Q.T @ A @ Q, Q.T @ B @ Q
    b = disc.evaluate(Q, np.pi * np.ravel(x), 0)
    if n_modes is None:
        total = np.einsum("ij,ji->i", b, cho_solve(cho_factor(K), b.T))
    else:
        # M y = (1/Lambda) K y with y^T K y = 1: K is near the identity (the bending form
        # is diagonal in this basis), M is ill-conditioned, so K takes the Cholesky role;
        # then W^2/Lambda = (b^T y)^2 and the lowest modes have the largest 1/Lambda.
        m = n - 2
        _, Y = eigh(M, K, subset_by_index=[m - n_modes, m - 1])
        total = np.sum((b @ Y) ** 2, axis=1)
    return total.reshape(np.shape(x)) / np.pi**3


def _sigma_tilde(value: Any) -> np.ndarray:
    return require_in_range("sigma_tilde", value, 0.0, SIGMA_MAX, low_open=False,
                            high_open=False, why="the strain rate of eq. 2.40")


def fluctuation_variance(x: Any, sigma_tilde: float, lp_over_L: float, *,
                         n_modes: int | None = None, resolution: int = 256,
                         full_output: bool = False) -> np.ndarray | float | FluctuationVariance:
    r"""Local variance of thermal shape fluctuations of a stretched filament
    [thesis eq. 2.43, A.24], in units of :math:`L^2`:

    .. math:: \frac{V(x; \tilde\Sigma)}{L^2} = \frac{L}{\ell_p}\,\frac{1}{\pi^4}
              \sum_{n \ge 1} \frac{W^{(n)}(x)^2}{\Lambda_n(\tilde\Sigma)},

    summed over the bending modes of eq. 2.40 (the rigid modes :math:`1` and :math:`\xi`
    are excluded, as in the thesis: the filament's mean orientation stays on the axis),
    with :math:`W^{(n)}` normalized by eq. A.16.

    Method: the mode sum is the diagonal of the generalized Green's function of
    :math:`D_{\tilde\Sigma}` on the complement of the rigid modes, which the
    Legendre–Galerkin discretization (:mod:`theory.eigen`) at ``resolution`` basis
    functions gives as :math:`b(\xi)^T K^{-1} b(\xi)` — the sum over *all* its modes, with
    no truncation. Its error falls as :math:`N^{-3}` (measured: the kernel's third
    derivative jumps at :math:`x = x'`), so the result is Richardson-extrapolated from
    :math:`N/2` and :math:`N` and the error estimate is :math:`|V_N - V_{N/2}|/7`.
    At :math:`\tilde\Sigma = 0` this is :func:`biharmonic_variance` in closed form.

    Parameters
    ----------
    x : array_like
        Positions in units of L, in [-1/2, 1/2].
    sigma_tilde : float
        Strain rate :math:`\tilde\Sigma`, in [0, :data:`SIGMA_MAX`] = [0, 1e6] (the range
        of :func:`theory.eigen.stretching_problem`).
    lp_over_L : float
        Persistence length over length, positive and finite.
    n_modes : int, optional
        Sum only the first ``n_modes`` bending modes (the thesis used 1000), an integer in
        [1, resolution - 3]; the error estimate then also contains the truncation (full
        minus truncated).
    resolution : int
        Galerkin resolution :math:`N`, in [16, 4096].
    full_output : bool
        Return a :class:`FluctuationVariance` instead of the variances.

    Returns
    -------
    float, ndarray or FluctuationVariance
        :math:`V(x; \tilde\Sigma)/L^2`, shape of ``x`` (``inf`` only where it exceeds the
        float range, ``lp_over_L`` below about 1e-306).
    """
    x = require_in_range("x", x, -0.5, 0.5, low_open=False, high_open=False)
    sig = _sigma_tilde(sigma_tilde)
    if sig.ndim:
        raise ParameterTypeError(f"sigma_tilde = {sigma_tilde!r} must be a scalar (valid "
                                 "range: [0, 1e6]; end_variance is vectorized)")
    sig_f = float(sig)
    lp = require_positive("lp_over_L", lp_over_L)
    if lp.ndim:
        raise ParameterTypeError(f"lp_over_L = {lp_over_L!r} must be a scalar (valid range: "
                                 "(0, inf))")
    n = require_integer("resolution", resolution, 16, 4096)
    if n_modes is not None:
        n_modes = require_integer("n_modes", n_modes, 1, n - 3)
    if not isinstance(full_output, (bool, np.bool_)):
        raise ParameterTypeError(f"full_output = {full_output!r} is not one of [False, True]")
    fine = _variance_kernel(x, sig_f, n, None)
    coarse = _variance_kernel(x, sig_f, n // 2, None)
    full = fine + (fine - coarse) / 7.0
    error = np.abs(fine - coarse) / 7.0
    if n_modes is None:
        kernel = full
    else:
        kernel = _variance_kernel(x, sig_f, n, n_modes)
        error = error + np.abs(full - kernel)
    with np.errstate(over="ignore"):     # inf only where V itself exceeds the float range
        variance, error = kernel / float(lp), error / float(lp)
    if not full_output:
        return np.asarray(variance)[()]
    return FluctuationVariance(np.asarray(x), np.asarray(variance), np.asarray(error), n,
                               n_modes)


def end_variance(sigma_tilde: Any, lp_over_L: float, **options: Any) -> np.ndarray | float:
    r"""Variance of the end fluctuations :math:`V_e = [V(-L/2) + V(L/2)]/2` in units of
    :math:`L^2` [thesis fig. 2.12-2.13].

    By symmetry :math:`V_e = V(L/2)`. At :math:`\tilde\Sigma = 0`,
    :math:`V_e\,\ell_p/L^3 = 1/105`.

    Parameters
    ----------
    sigma_tilde : array_like
        Strain rates, in [0, :data:`SIGMA_MAX`] (vectorized).
    lp_over_L : float
        Persistence length over length, positive and finite.
    **options
        ``n_modes``, ``resolution`` as in :func:`fluctuation_variance`.

    Returns
    -------
    float or ndarray
        :math:`V_e/L^2`, shape of ``sigma_tilde`` (``inf`` where it exceeds the float
        range).
    """
    sig = _sigma_tilde(sigma_tilde)
    if "full_output" in options:
        raise ParameterTypeError("full_output is not an option of end_variance (use "
                                 "fluctuation_variance)")
    ends = np.array([-0.5, 0.5])
    out = [np.mean(np.asarray(fluctuation_variance(ends, float(s), lp_over_L, **options)))
           for s in sig.ravel()]
    return np.reshape(out, sig.shape)[()]
