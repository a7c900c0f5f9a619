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

import numpy as np

from theory.parameters import (
    log_slenderness,
    require_finite,
    require_in_range,
    require_integer,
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


# -- thermal fluctuations of a stretched filament [thesis 2.6.1, appendix A] ---------------
#
# Units: x is the position along the filament in units of L, x in [-1/2, 1/2] (so the
# rescaled coordinate of eq. 2.40 is xi = pi x); variances are in units of L^2.


def _mode_index(n):
    return np.vectorize(lambda k: require_integer("n", k, 1), otypes=[int])(n)


def biharmonic_eigenvalue(n):
    r"""Eigenvalue :math:`\Lambda_n(0) = (k_n/\pi)^4` of the unstretched problem
    [thesis eq. A.25, A.28], :math:`\cos k_n \cosh k_n = 1`, so
    :math:`\Lambda_n \simeq (n + 1/2)^4`. Bending modes :math:`n \ge 1` only.
    """
    from theory.eigen import free_beam_wavenumbers

    n = _mode_index(n)
    k = free_beam_wavenumbers(int(n.max()))
    return ((k[n - 1] / np.pi) ** 4)[()]


def biharmonic_mode(n, x):
    r"""Bending mode :math:`W^{(n)}` of the unstretched filament [thesis eq. A.25-A.28],
    normalized as :math:`\int_{-1/2}^{1/2} W^2\,dx = 1` (eq. A.16 with :math:`L = 1`).

    Centred on the midpoint, the free-free beam modes are

    .. math::
        W^{(n)}(x) = \frac{\cos k x}{\cos(k/2)} + \frac{\cosh k x}{\cosh(k/2)}
        \quad (n \text{ odd: even modes}), \qquad
        W^{(n)}(x) = \frac{\sin k x}{\sin(k/2)} + \frac{\sinh k x}{\sinh(k/2)}
        \quad (n \text{ even: odd modes}),

    with :math:`k = k_n` (:func:`theory.eigen.free_beam_wavenumbers`); the free-end
    conditions :math:`W'' = W''' = 0` at :math:`x = \pm 1/2` become
    :math:`\tan(k/2) = \mp\tanh(k/2)`, equivalent to eq. A.28, and these forms have unit mean
    square with :math:`|W(\pm 1/2)| = 2`. This is eq. A.26-A.27 shifted to the centre; the
    hyperbolic parts are written as :math:`e^{k(|x| - 1/2)}` ratios so that nothing
    overflows for large :math:`n`. Sign: :math:`W(1/2) = 2`.
    """
    from theory.eigen import free_beam_wavenumbers

    n = _mode_index(n)
    x = require_in_range("x", x, -0.5, 0.5, low_open=False, high_open=False)
    n, x = np.broadcast_arrays(n, x)
    k = free_beam_wavenumbers(int(n.max()))[n - 1]
    a = np.abs(x)
    # cosh(kx)/cosh(k/2) and sinh(k|x|)/sinh(k/2) without overflow:
    decay = np.exp(k * (a - 0.5))
    ch = decay * (1.0 + np.exp(-2.0 * k * a)) / (1.0 + np.exp(-k))
    sh = decay * (-np.expm1(-2.0 * k * a)) / (-np.expm1(-k))
    even = n % 2 == 1
    return np.where(even, np.cos(k * x) / np.cos(k / 2) + ch,
                    np.sin(k * x) / np.sin(k / 2) + np.sign(x) * sh)[()]


def biharmonic_variance(x):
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
    ``x`` in units of L, in [-1/2, 1/2].
    """
    x = require_in_range("x", x, -0.5, 0.5, low_open=False, high_open=False)
    x2 = x * x
    return (1 / 320 + x2 * (-37 / 560 + x2 * (5 / 12 - x2 / 5)))[()]


@dataclass(frozen=True)
class FluctuationVariance:
    """:math:`V(x; \\tilde\\Sigma)/L^2` with its error estimate and the resolution used."""

    x: np.ndarray
    variance: np.ndarray
    error: np.ndarray
    resolution: int
    n_modes: int | None


def _variance_kernel(x, sigma_tilde, n, n_modes):
    r""":math:`\pi^{-3}\sum_n (\text{basis}(\xi)^T y_n)^2/\Lambda_n` over the discrete bending
    modes (all of them, or the first ``n_modes``) of the Galerkin problem at ``n``."""
    from scipy.linalg import cho_factor, cho_solve, eigh

    from theory.eigen import get_discretization
    from theory.eigen.stretching import stretching_problem

    disc = get_discretization("galerkin").assemble(stretching_problem(sigma_tilde), n)
    # The first two Legendre-Galerkin basis functions span the rigid modes {1, xi}, exact
    # eigenvectors of the discrete problem; Q spans their B-orthogonal complement.
    Q = np.vstack([-np.linalg.solve(disc.B[:2, :2], disc.B[:2, 2:]), np.eye(n - 2)])
    K, M = Q.T @ disc.A @ Q, Q.T @ disc.B @ Q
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


def fluctuation_variance(x, sigma_tilde, lp_over_L, *, n_modes=None, resolution=256,
                         full_output=False):
    r"""Local variance of thermal shape fluctuations of a stretched filament
    [thesis eq. 2.43, A.24], in units of :math:`L^2`:

    .. math:: \frac{V(x; \tilde\Sigma)}{L^2} = \frac{L}{\ell_p}\,\frac{1}{\pi^4}
              \sum_{n \ge 1} \frac{W^{(n)}(x)^2}{\Lambda_n(\tilde\Sigma)},

    summed over the bending modes of eq. 2.40 (the rigid modes :math:`1` and :math:`\xi`
    are excluded, as in the thesis: the filament's mean orientation stays on the axis),
    with :math:`W^{(n)}` normalized by eq. A.16. ``x`` in units of L, in [-1/2, 1/2].

    Method: the mode sum is the diagonal of the generalized Green's function of
    :math:`D_{\tilde\Sigma}` on the complement of the rigid modes, which the
    Legendre–Galerkin discretization (:mod:`theory.eigen`) at ``resolution`` basis
    functions gives as :math:`b(\xi)^T K^{-1} b(\xi)` — the sum over *all* its modes, with
    no truncation. Its error falls as :math:`N^{-3}` (measured: the kernel's third
    derivative jumps at :math:`x = x'`), so the result is Richardson-extrapolated from
    :math:`N/2` and :math:`N` and the error estimate is :math:`|V_N - V_{N/2}|/7`.
    ``n_modes``: sum only the first ``n_modes`` bending modes instead (the thesis used
    1000); the error estimate then also contains the truncation (full minus truncated).
    At :math:`\tilde\Sigma = 0` this is :func:`biharmonic_variance` in closed form.
    ``full_output=True`` returns a :class:`FluctuationVariance`.
    """
    x = require_in_range("x", x, -0.5, 0.5, low_open=False, high_open=False)
    sigma_tilde = float(require_in_range("sigma_tilde", sigma_tilde, 0.0, 1e6,
                                         low_open=False, high_open=False))
    lp_over_L = float(require_positive("lp_over_L", lp_over_L))
    n = require_integer("resolution", resolution, 16, 4096)
    if n_modes is not None:
        n_modes = require_integer("n_modes", n_modes, 1, n - 3)
    fine = _variance_kernel(x, sigma_tilde, n, None)
    coarse = _variance_kernel(x, sigma_tilde, n // 2, None)
    full = fine + (fine - coarse) / 7.0
    error = np.abs(fine - coarse) / 7.0
    if n_modes is None:
        kernel = full
    else:
        kernel = _variance_kernel(x, sigma_tilde, n, n_modes)
        error = error + np.abs(full - kernel)
    variance, error = kernel / lp_over_L, error / lp_over_L
    if not full_output:
        return np.asarray(variance)[()]
    return FluctuationVariance(np.asarray(x), np.asarray(variance), np.asarray(error), n,
                               n_modes)


def end_variance(sigma_tilde, lp_over_L, **options):
    r"""Variance of the end fluctuations :math:`V_e = [V(-L/2) + V(L/2)]/2` in units of
    :math:`L^2` [thesis fig. 2.12-2.13]; by symmetry :math:`V_e = V(L/2)`. At
    :math:`\tilde\Sigma = 0`, :math:`V_e\,\ell_p/L^3 = 1/105`. Vectorized over
    ``sigma_tilde``; ``options`` as in :func:`fluctuation_variance`.
    """
    sig = np.asarray(require_in_range("sigma_tilde", sigma_tilde, 0.0, 1e6, low_open=False,
                                      high_open=False), dtype=float)
    ends = np.array([-0.5, 0.5])
    out = [np.mean(fluctuation_variance(ends, float(s), lp_over_L, **options))
           for s in sig.ravel()]
    return np.reshape(out, sig.shape)[()]
