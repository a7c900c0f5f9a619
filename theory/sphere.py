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

import numpy as np
from scipy import linalg, special

from .parameters import require_choice, require_integer, require_positive
from .suspension import (
    ALIGNED_GROWTH_RATE,
    anisotropy_parameter,
    base_state,
    coefficients,
    isotropic_scales,
)

__all__ = [
    "RESOLVED_TOL",
    "SphereGrowthRate",
    "growth_rate",
    "spectrum",
    "operator_matrix",
    "orientation_quadrature",
    "surface_divergence",
]

M_RANGE = (2, 200)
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


def _problem(k_star, beta, Pe, epsilon, N, M) -> _Problem:
    for name, value in (("k_star", k_star), ("beta", beta), ("Pe", Pe), ("N", N)):
        if np.ndim(value) != 0:
            raise ValueError(f"{name} = {value!r} must be a scalar (valid range: real numbers)")
    k_star = float(require_positive("k_star", k_star, allow_zero=True,
                                    why="the wavenumber is non-negative and finite"))
    beta = float(require_positive("beta", beta, why="the elasto-gravitation number"))
    Pe = float(require_positive("Pe", Pe, why="the Peclet number"))
    N = float(require_positive("N", N, why="the effective volume fraction"))
    M = require_integer("M", M, *M_RANGE, why="spherical-harmonic truncation degree")
    co = coefficients(epsilon)
    omega_m, k_m = isotropic_scales(co.epsilon, N)
    return _Problem(k=k_star * k_m, k_star=k_star, beta=beta, Pe=Pe, epsilon=co.epsilon, N=N,
                    M=M, eta=float(anisotropy_parameter(Pe, beta, co.epsilon)),
                    omega_m=omega_m, lambda1=co.lambda1, lambda2=co.lambda2,
                    lambda3=co.lambda3, A=co.A)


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


def orientation_quadrature(n):
    r"""Product rule on the unit sphere: Gauss-Legendre(``n``) in :math:`u = \cos\theta` times
    the trapezoidal rule with ``2n`` points in :math:`\varphi` [thesis appendix E].

    Returns ``(nodes, weights)``, nodes of shape ``(2 n^2, 3)`` (unit vectors
    :math:`\boldsymbol p`) and weights summing to :math:`4\pi`; exact for polynomials in
    :math:`\boldsymbol p` of degree :math:`\le 2n - 1`.
    """
    n = require_integer("n", n, 1, 10_000, why="number of Gauss-Legendre nodes")
    return _product_rule(n, 2 * n)


def surface_divergence(jacobian, p):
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
    """
    p = np.asarray(p, dtype=float)
    J = np.asarray(jacobian(p), dtype=float)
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


@functools.lru_cache(maxsize=16)
def _sector_structure(M, parity, trig):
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
    out = dict(ls=ls, ms=ms, lap=(ls * (ls + 1)).astype(float), flex=flex, aniso=aniso,
               adv_eo=adv_eo, adv_oe=adv_oe)
    for a in out.values():
        a.flags.writeable = False
    return out


def _fk_rule(M, eta):
    """(n_u, half_width) of the Gauss-Legendre rule for F_k: exp(-2 eta u^2) times a
    polynomial of degree <= M + 4; the tail beyond |u| = 9/sqrt(2 eta) is below e^-81."""
    return M + 64, (min(1.0, 9.0 / math.sqrt(2.0 * eta)) if eta > 0 else 1.0)


def _fk_profile(u, eta):
    """k F_k / (N cos phi) = Psi0 u sqrt(1 - u^2) (3 + 4 eta (1 - u^2)) [thesis eq. 5.26]."""
    return (base_state(np.arccos(u), eta) * u * np.sqrt(1.0 - u * u)
            * (3.0 + 4.0 * eta * (1.0 - u * u)))


def _sector_matrix(P: _Problem, parity, trig):
    S = _sector_structure(P.M, parity, trig)
    k2 = P.k * P.k
    L = (-(P.A / P.beta) * S["flex"] - (P.lambda2 * k2 / P.Pe) * S["aniso"]
         + P.lambda2 * (S["adv_eo"] - k2 * S["adv_oe"]))
    L[np.diag_indices_from(L)] -= (P.lambda1 * k2 + P.lambda3 * S["lap"]) / P.Pe
    if parity == 0 and trig == "cos":
        # column of B_00 = 1/sqrt(4 pi): c[B_00] = sqrt(4 pi) (E.6); rows m = 1 only.
        rows = np.flatnonzero(S["ms"] == 1)
        n_u, half_width = _fk_rule(P.M, P.eta)
        x, wx = np.polynomial.legendre.leggauss(n_u)
        u, w = half_width * x, half_width * wx
        theta = _theta(S["ls"][rows], 1, u)
        L[rows, 0] += (P.N * math.sqrt(4.0 * np.pi) * np.pi * math.sqrt(2.0)
                       * (theta @ (w * _fk_profile(u, P.eta))))
    return L


def _eigvals(L):
    return linalg.eigvals(L, overwrite_a=True, check_finite=False)


def _normalized(lam, omega_m):
    om = 1j * np.asarray(lam) / omega_m
    return om[np.lexsort((-om.real, -om.imag))]


def _complex_matrix(P: _Problem):
    """Brute-force (M+1)^2 Galerkin matrix in the complex basis Y_l^m, no symmetry used."""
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
    n_F, half_width = _fk_rule(M, P.eta)
    nF, wF = _product_rule(n_F, 2 * M + 8, half_width)
    tF = np.arccos(np.clip(nF[:, 2], -1.0, 1.0))
    fF = np.mod(np.arctan2(nF[:, 1], nF[:, 0]), 2.0 * np.pi)
    YF = special.sph_harm_y(ls[:, None], ms[:, None], tF, fF)
    Fk = (P.N / k) * _fk_profile(np.cos(tF), P.eta) * np.cos(fF)
    L -= 1j * np.outer((YF.conj() * wF) @ Fk, c)
    return L


# ----------------------------------------------------------------------------------------
# public API
# ----------------------------------------------------------------------------------------
def operator_matrix(k_star, beta, Pe, epsilon=0.01, N=1.0, M=30, *, basis="sector"):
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
    """
    require_choice("basis", basis, ("sector", "complex"))
    P = _problem(k_star, beta, Pe, epsilon, N, M)
    if basis == "sector":
        return _sector_matrix(P, *SECTORS[0])
    if P.k_star == 0.0:
        raise ValueError("k_star = 0.0 is outside the valid range (0, inf) for "
                         "basis='complex' (F_k ~ 1/k is not rescaled there)")
    return _complex_matrix(P)


def spectrum(k_star, beta, Pe, epsilon=0.01, N=1.0, M=30, *, sectors="unstable"):
    r"""Normalized complex frequencies :math:`\omega/\omega_m = \mathrm i\lambda/\omega_m` of
    the truncated eq. 5.25, sorted by decreasing imaginary part (growth rate)
    [thesis eq. 5.25, E.5].

    ``sectors="unstable"``: the even-:math:`\ell` cosine sector (the one with
    :math:`c[\psi]\ne 0`); ``"all"``: the full :math:`(M+1)^2` spectrum, the union of the
    four parity sectors.
    """
    require_choice("sectors", sectors, ("unstable", "all"))
    P = _problem(k_star, beta, Pe, epsilon, N, M)
    chosen = SECTORS[:1] if sectors == "unstable" else SECTORS
    lam = np.concatenate([_eigvals(_sector_matrix(P, *sec)) for sec in chosen])
    return _normalized(lam, P.omega_m)


def growth_rate(k_star, beta, Pe, epsilon=0.01, N=1.0, M=30, *, full_output=False):
    r"""Normalized growth rate :math:`\sigma = \max\mathrm{Re}\,\lambda/\omega_m` of the most
    unstable mode [thesis eq. 5.25, 5.30, fig. 5.2-5.3] (negative when nothing grows).

    With ``full_output=True`` returns a :class:`SphereGrowthRate`, which also solves at
    truncation ``M + 6`` (``error_estimate``) and the three stable sectors (``n_unstable``).
    Scalar inputs only: ``k_star >= 0``, ``beta``, ``Pe``, ``N > 0`` finite, ``M`` an
    integer in [2, 200], ``epsilon`` as in :func:`theory.suspension.coefficients`.
    The plain float is the most unstable eigenvalue at truncation ``M`` as it is; check
    ``full_output=True``'s ``resolved`` before trusting it at large eta or large ``k_star``.
    """
    start = time.perf_counter()
    P = _problem(k_star, beta, Pe, epsilon, N, M)
    om = _normalized(_eigvals(_sector_matrix(P, *SECTORS[0])), P.omega_m)
    sigma = float(om[0].imag)
    if not full_output:
        return sigma
    P6 = dataclasses.replace(P, M=P.M + 6)
    sigma6 = float(np.max(_eigvals(_sector_matrix(P6, *SECTORS[0])).real) / P.omega_m)
    others = np.concatenate([_eigvals(_sector_matrix(P, *sec)) for sec in SECTORS[1:]])
    n_unstable = int(np.sum(om.imag > UNSTABLE_TOL)
                     + np.sum(others.real > UNSTABLE_TOL * P.omega_m))
    return SphereGrowthRate(sigma=sigma, frequency=complex(om[0]),
                            error_estimate=abs(sigma - sigma6), M=P.M, n_unstable=n_unstable,
                            eta=P.eta, k_star=P.k_star, beta=P.beta, Pe=P.Pe,
                            epsilon=P.epsilon, N=P.N, wall_s=time.perf_counter() - start)
