r"""Spectral solution of the suspension eigenvalue problem on the sphere of orientations
[thesis 5.3.2, appendix E].

Operator [thesis eq. 5.25-5.27]
    A horizontal Fourier mode :math:`\psi(\boldsymbol p)\,e^{\mathrm i kx + \lambda t}`
    (:math:`\lambda = -\mathrm i\omega`, so the growth rate is
    :math:`\omega_I = \mathrm{Re}\,\lambda`) of the orientation distribution obeys, with
    :math:`\boldsymbol p = (\sin\theta\cos\varphi, \sin\theta\sin\varphi, \cos\theta)` and
    :math:`u = \cos\theta`,

    .. math::
        \lambda\psi = \mathrm i\lambda_2 k \sin\theta\cos\theta\cos\varphi\,\psi
            - \frac{A}{\beta}(3u^2 - 1)\psi
            - \frac{k^2}{Pe}\left[\lambda_1 + \lambda_2\sin^2\theta\cos^2\varphi\right]\psi
            + \frac{\lambda_3}{Pe}\nabla_p^2\psi
            - \frac{A}{2\beta}\sin 2\theta\,\partial_\theta\psi
            - \mathrm i F_k(\boldsymbol p)\,c[\psi],

    :math:`c[\psi] = \int_\Omega\psi\,d\boldsymbol p` and
    :math:`F_k = (\mathcal N/k)\,\Psi_0\sin\theta\cos\theta\cos\varphi\,(3 + 4\eta\sin^2\theta)`
    (eq. 5.26 with :math:`\nabla_p\Psi_0 = -4u\eta\Psi_0(\boldsymbol I - \boldsymbol{pp})\cdot
    \hat{\boldsymbol z}`), :math:`\Psi_0` the base state [5.19]. The normalized growth rate
    is :math:`\sigma = \max\mathrm{Re}\,\lambda/\omega_m` and :math:`k = k^* k_m` [5.30, 5.34];
    spectra are reported as :math:`\omega/\omega_m = \mathrm i\lambda/\omega_m`
    (imaginary part = growth rate).

Discretization [thesis eq. E.1-E.8]
    Galerkin projection on spherical harmonics of degree :math:`\ell \le M`, using
    :math:`\nabla_p^2 Y_\ell^m = -\ell(\ell+1)Y_\ell^m` (E.7) and the recurrence (E.8),
    which makes :math:`\sin 2\theta\,\partial_\theta Y_\ell^m
    = 2u\,(\ell u Y_\ell^m - \sqrt{(2\ell+1)(\ell^2-m^2)/(2\ell-1)}\,Y_{\ell-1}^m)` a
    polynomial. Every coefficient but :math:`F_k` is a polynomial in :math:`\boldsymbol p`, so
    Gauss-Legendre in :math:`u` with :math:`M + 4` nodes times the trapezoidal rule in
    :math:`\varphi` with :math:`2M + 8` points is exact; :math:`F_k` (which contains
    :math:`e^{-2\eta u^2}`) gets its own Gauss-Legendre rule on
    :math:`|u| \le \min(1, 9/\sqrt{2\eta})`, where the neglected tail is below
    :math:`e^{-81}`.

Symmetries
    Head-tail symmetry :math:`\boldsymbol p \to -\boldsymbol p` decouples even and odd
    :math:`\ell`; the reflection :math:`\varphi\to-\varphi` decouples the real bases
    :math:`\Theta_\ell^m(\theta)\cos m\varphi` and :math:`\Theta_\ell^m(\theta)\sin m\varphi`
    (:math:`\Theta_\ell^m = \mathrm{Re}\,Y_\ell^m(\theta, 0)`, normalized). Only the even-ell
    cosine sector contains :math:`Y_0^0`, hence :math:`c \ne 0`: it holds the instability
    (256 unknowns for :math:`M = 30` instead of :math:`(M+1)^2 = 961`).

Rescaling
    The coefficients of odd-:math:`m` basis functions are multiplied by :math:`\mathrm i k`
    (a diagonal similarity, eigenvalues unchanged for :math:`k > 0`). The matrix is then
    real and polynomial in :math:`k`: :math:`F_k` contributes :math:`\mathcal N(\ldots)`,
    odd-to-even advection :math:`\lambda_2(\ldots)`, even-to-odd advection
    :math:`-\lambda_2 k^2(\ldots)`. :math:`k^* = 0` is the regular limit (the
    zero-wavenumber growth rate).

Cost
    Parameter-independent Gram matrices are cached per :math:`M`; a solve is one dense real
    eigenvalue problem, :math:`O(M^6/8)` flops (about 0.05 s for :math:`M = 30`).
"""

from __future__ import annotations

import dataclasses
import functools
import math
import time
from collections.abc import Callable
from typing import Any, NamedTuple

import numpy as np
from scipy import linalg, special

from .parameters import (
    ParameterTypeError,
    require_choice,
    require_finite,
    require_in_range,
    require_integer,
    require_positive,
    require_scalar,
)
from .suspension import (
    ETA_MAX,
    anisotropy_parameter,
    base_state,
    coefficients,
    isotropic_scales,
)
from .suspension_dispersion import ALIGNED_GROWTH_RATE

__all__ = [
    "RESOLVED_TOL",
    "K_STAR_MAX",
    "M_RANGE",
    "UNIT_TOL",
    "SphereGrowthRate",
    "growth_rate",
    "spectrum",
    "operator_matrix",
    "orientation_quadrature",
    "surface_divergence",
    "fk_quadrature_rule",
    "clear_cache",
    "OrientationRule",
    "FkRule",
    "QUADRATURE_MAX",
]

#: Valid truncation degrees M (cost O(M^6 / 8): 0.05 s at M = 30, about an hour at 200).
M_RANGE = (2, 200)
#: Largest normalized wavenumber k* = k / k_m: the wavelength 2 pi / (k* k_m) is then far
#: below the fiber length, where the continuum theory of chapter 5 has no meaning, and
#: (k* k_m)^2 / Pe stays far from the float range for moderate Pe.
K_STAR_MAX = 1e6
#: Tolerance on |p| - 1 of the unit vectors given to :func:`surface_divergence`.
UNIT_TOL = 1e-10
#: Largest node count of :func:`orientation_quadrature` (2 n^2 nodes: 2e6 at the bound).
QUADRATURE_MAX = 1000
#: (parity of ell, azimuthal function) of the four decoupled sectors; the first is unstable.
SECTORS = ((0, "cos"), (0, "sin"), (1, "cos"), (1, "sin"))
#: An eigenvalue counts as unstable when Re(lambda) > UNSTABLE_TOL * omega_m.
UNSTABLE_TOL = 1e-9
#: Largest convergence indicator (and excess over sqrt(5/2)) of a ``resolved`` result.
RESOLVED_TOL = 1e-2


@dataclasses.dataclass(frozen=True)
class SphereGrowthRate:
    r"""Result of :func:`growth_rate` with ``full_output=True``.

    ``sigma`` = max Re(lambda)/omega_m of the unstable sector; ``frequency`` = the complex
    omega/omega_m of that mode; ``error_estimate`` = ``|sigma(M) - sigma(M + 6)|``;
    ``n_unstable`` = eigenvalues of the full (M+1)^2 spectrum (four sectors) with
    Re(lambda) > 1e-9 omega_m; ``wall_s`` = wall time of the call in seconds.

    ``resolved`` is the verdict a caller should check before using ``sigma``: the
    indicator is at most :data:`RESOLVED_TOL` and ``sigma`` does not exceed the growth rate
    :math:`\sqrt{5/2}` of the perfectly aligned rigid suspension (5.38), the largest the
    base state allows, by more than that. An under-resolved truncation (very anisotropic
    base states, :math:`\eta \gtrsim M^2`, or large ``k_star`` at large eta) can return a
    spurious mode above that bound (beta = 0.01, eta = 1e4, M = 20: sigma = 8.7 with
    indicator 1.1e-2); it also shows spurious unstable modes in the stable
    sectors (``n_unstable > 1``), which the thesis's check "only one eigenvalue is
    unstable" detects.
    """

    sigma: float
    frequency: complex
    error_estimate: float
    M: int
    n_unstable: int
    eta: float
    k_star: float
    beta: float
    Pe: float
    epsilon: float
    N: float
    wall_s: float

    @property
    def resolved(self) -> bool:
        bound = ALIGNED_GROWTH_RATE + RESOLVED_TOL
        return bool(self.error_estimate <= RESOLVED_TOL and self.sigma <= bound)


@dataclasses.dataclass(frozen=True)
class _Problem:
    k: float
    k_star: float
    beta: float
    Pe: float
    epsilon: float
    N: float
    M: int
    eta: float
    omega_m: float
    lambda1: float
    lambda2: float
    lambda3: float
    A: float
    fk_nodes: int | None = None


def _problem(k_star: Any, beta: Any, Pe: Any, epsilon: Any, N: Any, M: Any) -> _Problem:
    for name, value in (("k_star", k_star), ("beta", beta), ("Pe", Pe), ("N", N),
                        ("epsilon", epsilon)):
        require_scalar(name, value)
    k_star = float(require_in_range("k_star", k_star, 0.0, K_STAR_MAX, low_open=False,
                                    high_open=False, why="the normalized wavenumber"))
    beta = float(require_positive("beta", beta, why="the elasto-gravitation number"))
    Pe = float(require_positive("Pe", Pe, why="the Peclet number"))
    N = float(require_positive("N", N, why="the effective volume fraction"))
    M = require_integer("M", M, *M_RANGE, why="spherical-harmonic truncation degree")
    co = coefficients(epsilon)
    omega_m, k_m = isotropic_scales(co.epsilon, N)
    if not omega_m > 0:
        raise ValueError(f"N = {N!r} is outside the valid range: the growth-rate scale "
                         "omega_m = sqrt(N lambda2 / 5) underflows to 0 (N >= 1e-300)")
    eta = float(anisotropy_parameter(Pe, beta, co.epsilon))
    if not eta <= ETA_MAX:
        raise ValueError(f"Pe = {Pe!r}, beta = {beta!r}: the anisotropy eta = A Pe / "
                         f"(4 lambda3 beta) = {eta:g} is outside the valid range [0, "
                         f"{ETA_MAX:g}]")
    return _Problem(k=k_star * k_m, k_star=k_star, beta=beta, Pe=Pe, epsilon=co.epsilon, N=N,
                    M=M, eta=eta, omega_m=omega_m, lambda1=co.lambda1, lambda2=co.lambda2,
                    lambda3=co.lambda3, A=co.A)


def _require_finite_matrix(L: np.ndarray, P: _Problem) -> np.ndarray:
    """``L`` if all its entries are finite; otherwise ``ValueError`` naming the parameters."""
    if not np.all(np.isfinite(L)):
        raise ValueError(f"k_star = {P.k_star!r}, beta = {P.beta!r}, Pe = {P.Pe!r}, "
                         f"N = {P.N!r}: the entries of eq. 5.25's matrix, A/beta, "
                         "lambda3/Pe, (k_star k_m)^2/Pe and N, exceed the float range "
                         "(valid range: each below ~1e300)")
    return L


# ----------------------------------------------------------------------------------------
# quadrature
# ----------------------------------------------------------------------------------------
def _product_rule(n_u, n_f, half_width=1.0):
    """Gauss-Legendre(n_u) on |u| <= half_width times trapezoid(n_f) in phi."""
    x, wx = np.polynomial.legendre.leggauss(n_u)
    u, wu = half_width * x, half_width * wx
    f = 2.0 * np.pi * np.arange(n_f) / n_f
    uu, ff = np.meshgrid(u, f, indexing="ij")
    s = np.sqrt(1.0 - uu * uu)
    nodes = np.stack([s * np.cos(ff), s * np.sin(ff), uu], axis=-1).reshape(-1, 3)
    weights = np.outer(wu, np.full(n_f, 2.0 * np.pi / n_f)).ravel()
    return nodes, weights


def orientation_quadrature(n: int) -> OrientationRule:
    r"""Product rule on the unit sphere: Gauss-Legendre(``n``) in :math:`u = \cos\theta` times
    the trapezoidal rule with ``2n`` points in :math:`\varphi` [thesis appendix E].

    Exact for polynomials in :math:`\boldsymbol p` of degree :math:`\le 2n - 1`.

    Parameters
    ----------
    n : int
        Number of Gauss-Legendre nodes, in [1, 1000].

    Returns
    -------
    OrientationRule
        ``(nodes, weights)``: unit vectors :math:`\boldsymbol p` of shape ``(2 n^2, 3)``
        and weights of shape ``(2 n^2,)`` summing to :math:`4\pi`.
    """
    n = require_integer("n", n, 1, QUADRATURE_MAX, why="number of Gauss-Legendre nodes")
    return OrientationRule(*_product_rule(n, 2 * n))


def surface_divergence(jacobian: Callable[[np.ndarray], Any], p: Any) -> np.ndarray:
    r"""Orientational divergence :math:`\nabla_p\cdot\boldsymbol w
    = \mathrm{tr}[(\boldsymbol I - \boldsymbol{pp})\cdot\nabla\boldsymbol w]` [thesis app. F].

    ``jacobian(p)`` returns the Cartesian Jacobians :math:`J_{ij} = \partial w_i/\partial x_j`,
    shape ``(n, 3, 3)``, of any smooth extension of :math:`\boldsymbol w` to
    :math:`\mathbb R^3`, at unit vectors ``p`` of shape ``(n, 3)``. Projecting with
    :math:`\boldsymbol I - \boldsymbol{pp}` gives the Jacobian of the degree-0 extension
    :math:`\boldsymbol w(\boldsymbol x/|\boldsymbol x|)`, so the normal part of
    :math:`\boldsymbol w` is included (:math:`\nabla_p\cdot\boldsymbol p = 2`) and the
    divergence theorem (F.4) reads
    :math:`\int_\Omega\nabla_p\cdot\boldsymbol w\,d\boldsymbol p
    = 2\int_\Omega\boldsymbol p\cdot\boldsymbol w\,d\boldsymbol p`.

    Parameters
    ----------
    jacobian : callable
        ``jacobian(p)`` returns finite real Jacobians of shape ``(n, 3, 3)``.
    p : array_like
        Unit vectors, shape ``(n, 3)``, :math:`||\boldsymbol p| - 1| \le` ``UNIT_TOL``.

    Returns
    -------
    ndarray
        :math:`\nabla_p\cdot\boldsymbol w` at each ``p``, shape ``(n,)``.
    """
    if not callable(jacobian):
        raise ParameterTypeError(f"jacobian = {jacobian!r} is not callable (valid: a "
                                 "function of p returning (n, 3, 3) Jacobians)")
    p = require_finite("p", p)
    if p.ndim != 2 or p.shape[1] != 3:
        raise ValueError(f"p has shape {p.shape}, outside the valid range: (n, 3) unit "
                         "vectors")
    off = np.abs(np.linalg.norm(p, axis=1) - 1.0)
    if np.any(off > UNIT_TOL):
        i = int(np.argmax(off))
        raise ValueError(f"p[{i}] = {p[i].tolist()!r} has norm {1.0 + float(off[i]):.17g}, "
                         f"outside the valid range: unit vectors (|p| - 1 within {UNIT_TOL:g})")
    J = require_finite("jacobian(p)", jacobian(p))
    if J.shape != (p.shape[0], 3, 3):
        raise ValueError(f"jacobian(p) has shape {J.shape}, outside the valid range: "
                         f"{(p.shape[0], 3, 3)}")
    return np.einsum("nii->n", J) - np.einsum("ni,nij,nj->n", p, J, p)


# ----------------------------------------------------------------------------------------
# sector matrices
# ----------------------------------------------------------------------------------------
def _theta(l, m, u):
    """Theta_l^m(u) = Re Y_l^m(arccos u, 0), orthonormal with weight 2 pi du; 0 if |m| > l."""
    l, m = np.broadcast_arrays(np.asarray(l), np.asarray(m))
    ok = np.abs(m) <= l
    values = special.sph_harm_y(np.where(ok, l, 0)[..., None], np.where(ok, m, 0)[..., None],
                                np.arccos(u), 0.0).real
    return np.where(ok[..., None], values, 0.0)


def _sector_basis(M, parity, trig):
    pairs = [(l, m) for l in range(parity, M + 1, 2)
             for m in range(0 if trig == "cos" else 1, l + 1)]
    ls, ms = (np.array(x, dtype=int) for x in zip(*pairs, strict=True))
    return ls, ms


@dataclasses.dataclass(frozen=True)
class _SectorStructure:
    """Parameter-independent pieces of one sector matrix (read-only arrays): the basis
    degrees ``ls``, orders ``ms``, ``l(l+1)`` (``lap``) and the Gram-type matrices of the
    flexibility, anisotropic-drag and advection terms."""

    ls: np.ndarray
    ms: np.ndarray
    lap: np.ndarray
    flex: np.ndarray
    aniso: np.ndarray
    adv_eo: np.ndarray
    adv_oe: np.ndarray


class OrientationRule(NamedTuple):
    """A quadrature rule on the unit sphere: unit vectors ``nodes`` (n, 3) and ``weights``."""

    nodes: np.ndarray
    weights: np.ndarray


class FkRule(NamedTuple):
    """Gauss-Legendre rule of the F_k column: ``n_u`` nodes on ``|u| <= half_width``."""

    n_u: int
    half_width: float


def clear_cache() -> None:
    """Forget the cached parameter-independent Gram matrices (per truncation ``M``).

    For timing a cold start; results do not depend on the cache.

    Returns
    -------
    None
    """
    _sector_structure.cache_clear()


@functools.lru_cache(maxsize=16)
def _sector_structure(M: int, parity: int, trig: str) -> _SectorStructure:
    """Parameter-independent pieces of one sector matrix (read-only arrays)."""
    ls, ms = _sector_basis(M, parity, trig)
    u, w = np.polynomial.legendre.leggauss(M + 4)
    V = _theta(ls, ms, u)
    cl = np.sqrt(np.where(ls > 0, (2 * ls + 1) * (ls**2 - ms**2) / np.maximum(2 * ls - 1, 1),
                          0.0))
    D = u * (ls[:, None] * u * V - cl[:, None] * _theta(ls - 1, ms, u))  # (sin 2t / 2) d/dt

    n_f = 2 * M + 8
    f = 2.0 * np.pi * np.arange(n_f) / n_f
    m_all = np.arange(M + 1)
    tau = (np.cos if trig == "cos" else np.sin)(np.outer(m_all, f))
    tau[1:] *= math.sqrt(2.0)

    def fourier(h):   # C[m', m] = int tau_m' h tau_m dphi, exact for n_f > 2M + 2
        return ((tau * h) @ tau.T * (2.0 * np.pi / n_f))[np.ix_(ms, ms)]

    def gram(g):
        return (V * (w * g)) @ V.T

    s = np.sqrt(1.0 - u * u)
    flex = fourier(1.0) * (gram(3.0 * u * u - 1.0) + (V * w) @ D.T)
    aniso = fourier(np.cos(f) ** 2) * gram(s * s)
    adv = fourier(np.cos(f)) * gram(u * s)
    odd = (ms % 2 == 1)
    adv_eo = np.where(~odd[:, None] & odd[None, :], adv, 0.0)     # even row, odd column
    adv_oe = np.where(odd[:, None] & ~odd[None, :], adv, 0.0)     # odd row, even column
    out = _SectorStructure(ls=ls, ms=ms, lap=(ls * (ls + 1)).astype(float), flex=flex,
                           aniso=aniso, adv_eo=adv_eo, adv_oe=adv_oe)
    for f in dataclasses.fields(out):
        getattr(out, f.name).flags.writeable = False
    return out


def fk_quadrature_rule(M: int, eta: float, fk_nodes: int | None = None) -> FkRule:
    r"""The Gauss-Legendre rule for the :math:`F_k` column [thesis eq. 5.26].

    The integrand is :math:`e^{-2\eta u^2}` times a polynomial of degree :math:`\le M + 4`;
    the tail beyond :math:`|u| = 9/\sqrt{2\eta}` is below :math:`e^{-81}`.

    Parameters
    ----------
    M : int
        Truncation degree, in ``M_RANGE`` (or up to 6 above it: the error estimate of
        :func:`growth_rate` solves at ``M + 6``).
    eta : float
        Anisotropy of the base state, in [0, ``ETA_MAX``].
    fk_nodes : int, optional
        Node count, in [M + 4, 10000] (default ``M + 64``).

    Returns
    -------
    FkRule
        ``(n_u, half_width)``: the number of nodes and the half-width
        :math:`\min(1, 9/\sqrt{2\eta})` of the covered :math:`|u|` range.
    """
    M = require_integer("M", M, M_RANGE[0], M_RANGE[1] + 6)
    eta = float(require_in_range("eta", eta, 0.0, ETA_MAX, low_open=False, high_open=False))
    n_u = M + 64 if fk_nodes is None else require_integer("fk_nodes", fk_nodes, M + 4, 10_000)
    return FkRule(n_u, min(1.0, 9.0 / math.sqrt(2.0 * eta)) if eta > 0 else 1.0)


def _fk_profile(u: np.ndarray, eta: float) -> np.ndarray:
    """k F_k / (N cos phi) = Psi0 u sqrt(1 - u^2) (3 + 4 eta (1 - u^2)) [thesis eq. 5.26]."""
    return (base_state(np.arccos(u), eta) * u * np.sqrt(1.0 - u * u)
            * (3.0 + 4.0 * eta * (1.0 - u * u)))


def _sector_matrix(P: _Problem, parity: int, trig: str) -> np.ndarray:
    S = _sector_structure(P.M, parity, trig)
    with np.errstate(over="ignore", invalid="ignore"):     # checked below
        k2 = P.k * P.k
        L = (-(P.A / P.beta) * S.flex - (P.lambda2 * k2 / P.Pe) * S.aniso
             + P.lambda2 * (S.adv_eo - k2 * S.adv_oe))
        L[np.diag_indices_from(L)] -= (P.lambda1 * k2 + P.lambda3 * S.lap) / P.Pe
        if parity == 0 and trig == "cos":
            # column of B_00 = 1/sqrt(4 pi): c[B_00] = sqrt(4 pi) (E.6); rows m = 1 only.
            rows = np.flatnonzero(S.ms == 1)
            n_u, half_width = fk_quadrature_rule(P.M, P.eta, P.fk_nodes)
            x, wx = np.polynomial.legendre.leggauss(n_u)
            u, w = half_width * x, half_width * wx
            theta = _theta(S.ls[rows], 1, u)
            L[rows, 0] += (P.N * math.sqrt(4.0 * np.pi) * np.pi * math.sqrt(2.0)
                           * (theta @ (w * _fk_profile(u, P.eta))))
    return _require_finite_matrix(L, P)


def _eigvals(L: np.ndarray, P: _Problem) -> np.ndarray:
    """Eigenvalues of the finite matrix ``L``, checked finite."""
    with np.errstate(over="ignore", invalid="ignore"):
        lam = linalg.eigvals(L, overwrite_a=True, check_finite=False)
    return _require_finite_matrix(lam, P)


def _normalized(lam: np.ndarray, P: _Problem) -> np.ndarray:
    with np.errstate(over="ignore", invalid="ignore"):
        om = 1j * np.asarray(lam) / P.omega_m
    om = _require_finite_matrix(om, P)
    return om[np.lexsort((-om.real, -om.imag))]


def _complex_matrix(P: _Problem) -> np.ndarray:
    """Brute-force (M+1)^2 Galerkin matrix in the complex basis Y_l^m, no symmetry used."""
    with np.errstate(over="ignore", invalid="ignore"):     # checked by _complex_entries
        return _complex_entries(P)


def _complex_entries(P: _Problem) -> np.ndarray:
    M, k = P.M, P.k
    ls = np.array([l for l in range(M + 1) for m in range(-l, l + 1)])
    ms = np.array([m for l in range(M + 1) for m in range(-l, l + 1)])
    nodes, w = _product_rule(M + 4, 2 * M + 8)
    t = np.arccos(np.clip(nodes[:, 2], -1.0, 1.0))
    f = np.mod(np.arctan2(nodes[:, 1], nodes[:, 0]), 2.0 * np.pi)
    Y, dY = special.sph_harm_y(ls[:, None], ms[:, None], t, f, diff_n=1)
    u, s, cf = np.cos(t), np.sin(t), np.cos(f)
    mult = (1j * P.lambda2 * k * s * u * cf - (P.A / P.beta) * (3 * u * u - 1)
            - (k * k / P.Pe) * (P.lambda1 + P.lambda2 * s * s * cf * cf))
    LY = (mult * Y - (P.lambda3 / P.Pe) * (ls * (ls + 1))[:, None] * Y
          - (P.A / (2 * P.beta)) * np.sin(2 * t) * dY[..., 0])
    L = (Y.conj() * w) @ LY.T
    c = Y @ w                                                   # c[Y_l^m] by quadrature
    n_F, half_width = fk_quadrature_rule(M, P.eta, P.fk_nodes)
    nF, wF = _product_rule(n_F, 2 * M + 8, half_width)
    tF = np.arccos(np.clip(nF[:, 2], -1.0, 1.0))
    fF = np.mod(np.arctan2(nF[:, 1], nF[:, 0]), 2.0 * np.pi)
    YF = special.sph_harm_y(ls[:, None], ms[:, None], tF, fF)
    Fk = (P.N / k) * _fk_profile(np.cos(tF), P.eta) * np.cos(fF)
    L -= 1j * np.outer((YF.conj() * wF) @ Fk, c)
    return _require_finite_matrix(L, P)


# ----------------------------------------------------------------------------------------
# public API
# ----------------------------------------------------------------------------------------
def operator_matrix(k_star: float, beta: float, Pe: float, epsilon: float = 0.01,
                    N: float = 1.0, M: int = 30, *, basis: str = "sector",
                    fk_nodes: int | None = None) -> np.ndarray:
    r"""Galerkin matrix whose eigenvalues are :math:`\lambda = -\mathrm i\omega` of eq. 5.25
    [thesis eq. 5.25-5.27, E.5].

    ``basis="sector"``: the real matrix of the unstable sector (even :math:`\ell \le M`,
    :math:`\Theta_\ell^m\cos m\varphi`, :math:`m = 0..\ell`, ordered by ``l`` then ``m``;
    ``(M/2+1)^2`` unknowns for even ``M``) in the rescaled coefficients
    (odd-:math:`m` coefficients times :math:`\mathrm i k`), valid at ``k_star = 0``.
    ``basis="complex"``: the full :math:`(M+1)^2` matrix :math:`\langle Y_{\ell'}^{m'},
    \mathcal L Y_\ell^m\rangle` (E.5) in ``sph_harm_y``'s basis, ordered by ``l`` then
    ``m = -l..l``, by brute-force product quadrature (:math:`\partial_\theta` from
    ``sph_harm_y(diff_n=1)``, :math:`c` by quadrature), without symmetry or rescaling: it
    needs ``k_star > 0`` and is meant as an independent check.

    Parameters
    ----------
    k_star : float
        Normalized wavenumber :math:`k/k_m`, in [0, :data:`K_STAR_MAX`] (``basis="complex"``:
        positive).
    beta : float
        Elasto-gravitation number, positive and finite.
    Pe : float
        Peclet number, positive and finite (with ``beta``: :math:`\eta \le 10^{300}`).
    epsilon : float
        Aspect ratio (as in :func:`theory.suspension.coefficients`).
    N : float
        Effective volume fraction, in (0, 1e300].
    M : int
        Truncation degree, in :data:`M_RANGE`.
    basis : {"sector", "complex"}
        Which matrix.
    fk_nodes : int, optional
        Gauss-Legendre nodes of the :math:`F_k` column (:func:`fk_quadrature_rule`).

    Returns
    -------
    ndarray
        Real (sector) or complex matrix; ``ValueError`` if its entries exceed the float
        range.
    """
    require_choice("basis", basis, ("sector", "complex"))
    P = dataclasses.replace(_problem(k_star, beta, Pe, epsilon, N, M), fk_nodes=fk_nodes)
    if fk_nodes is not None:
        fk_quadrature_rule(P.M, P.eta, fk_nodes)
    if basis == "sector":
        return _sector_matrix(P, *SECTORS[0])
    if P.k == 0.0:
        raise ValueError(f"k_star = {P.k_star!r} is outside the valid range for "
                         "basis='complex': k = k_star k_m must be positive (F_k ~ 1/k is not "
                         "rescaled there), and it is 0 (or underflows to 0 with N)")
    return _complex_matrix(P)


def spectrum(k_star: float, beta: float, Pe: float, epsilon: float = 0.01, N: float = 1.0,
             M: int = 30, *, sectors: str = "unstable") -> np.ndarray:
    r"""Normalized complex frequencies :math:`\omega/\omega_m = \mathrm i\lambda/\omega_m` of
    the truncated eq. 5.25, sorted by decreasing imaginary part (growth rate)
    [thesis eq. 5.25, E.5].

    Parameters
    ----------
    k_star, beta, Pe, epsilon, N, M
        As in :func:`operator_matrix`.
    sectors : {"unstable", "all"}
        ``"unstable"``: the even-:math:`\ell` cosine sector (the one with
        :math:`c[\psi]\ne 0`); ``"all"``: the full :math:`(M+1)^2` spectrum, the union of
        the four parity sectors.

    Returns
    -------
    ndarray
        Complex :math:`\omega/\omega_m`, imaginary part (growth rate) decreasing.
    """
    require_choice("sectors", sectors, ("unstable", "all"))
    P = _problem(k_star, beta, Pe, epsilon, N, M)
    chosen = SECTORS[:1] if sectors == "unstable" else SECTORS
    lam = np.concatenate([_eigvals(_sector_matrix(P, *sec), P) for sec in chosen])
    return _normalized(lam, P)


def growth_rate(k_star: float, beta: float, Pe: float, epsilon: float = 0.01,
                N: float = 1.0, M: int = 30, *,
                full_output: bool = False) -> float | SphereGrowthRate:
    r"""Normalized growth rate :math:`\sigma = \max\mathrm{Re}\,\lambda/\omega_m` of the most
    unstable mode [thesis eq. 5.25, 5.30, fig. 5.2-5.3] (negative when nothing grows).

    The plain float is the most unstable eigenvalue at truncation ``M`` as it is; check
    ``full_output=True``'s ``resolved`` before trusting it at large eta or large ``k_star``.

    Parameters
    ----------
    k_star, beta, Pe, epsilon, N, M
        As in :func:`operator_matrix` (scalars).
    full_output : bool
        Return a :class:`SphereGrowthRate`, which also solves at truncation ``M + 6``
        (``error_estimate``) and the three stable sectors (``n_unstable``).

    Returns
    -------
    float or SphereGrowthRate
        :math:`\sigma`.
    """
    if not isinstance(full_output, (bool, np.bool_)):
        raise ParameterTypeError(f"full_output = {full_output!r} is not one of [False, True]")
    start = time.perf_counter()
    P = _problem(k_star, beta, Pe, epsilon, N, M)
    om = _normalized(_eigvals(_sector_matrix(P, *SECTORS[0]), P), P)
    sigma = float(om[0].imag)
    if not full_output:
        return sigma
    P6 = dataclasses.replace(P, M=P.M + 6)
    sigma6 = float(np.max(_normalized(_eigvals(_sector_matrix(P6, *SECTORS[0]), P6),
                                      P6).imag))
    others = np.concatenate([_eigvals(_sector_matrix(P, *sec), P) for sec in SECTORS[1:]])
    n_unstable = int(np.sum(om.imag > UNSTABLE_TOL)
                     + np.sum(others.real > UNSTABLE_TOL * P.omega_m))
    return SphereGrowthRate(sigma=sigma, frequency=complex(om[0]),
                            error_estimate=abs(sigma - sigma6), M=P.M, n_unstable=n_unstable,
                            eta=P.eta, k_star=P.k_star, beta=P.beta, Pe=P.Pe,
                            epsilon=P.epsilon, N=P.N, wall_s=time.perf_counter() - start)
