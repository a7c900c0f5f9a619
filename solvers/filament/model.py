r"""The discrete model of a scene: explicit velocity terms, the tension equation and the
implicit bending solve.

Only what the scene needs is assembled: no flow terms without a flow, no gravity terms
without gravity, no non-local operator for a local scene.

Velocity [thesis eq. 2.6, 2.16, 2.44, 4.8], with the coefficients ``a, m, b`` of
:mod:`solvers.filament.scene` and :math:`E = b (B x_{ss})_{ss} - F_g \hat y`:

.. math::
    x_t = \underbrace{a u_0 + m[2(c-1) T_s x_s + (c+1) T x_{ss} + \Lambda[F_g \hat y]
          + \mathcal K[(T x_s)_s + F_g \hat y]]}_{\text{explicit } N(x)}
          \; - \; m b (\Lambda + \mathcal K)[(B x_{ss})_{ss}],

where the first bracket uses :math:`x_s \cdot x_s = 1`, :math:`x_s \cdot x_{ss} = 0`.

Tension [thesis eq. 2.12, 2.13, 4.9], from :math:`x_s \cdot x_{ts} = \zeta(1 - |x_s|^2)`:

.. math::
    -2(c-1) T_{ss} - 2 c_s T_s + (c+1)|x_{ss}|^2 T - x_s\cdot\partial_s\mathcal K[(T x_s)_s]
    = \tfrac{a}{m} x_s\cdot\partial_s u_0 - \tfrac{\zeta}{m}(1 - |x_s|^2)
      + b\,[(7c-5) B x_{ss}\cdot x_{ssss} + 6(c-1) B |x_{sss}|^2 + 6 c_s B x_{ss}\cdot x_{sss}
      + (4 c_s B_s + (5c-3) B_{ss}) |x_{ss}|^2 + 4(4c-3) B_s x_{ss}\cdot x_{sss}]
      + (c-3) F_g\, x_{ss}\cdot\hat y + 2(c-1) F_g'\, x_s\cdot\hat y + 2 c_s F_g\, x_s\cdot\hat y
      - x_s\cdot\partial_s \mathcal K[E],

with :math:`T = 0` at both ends. In the last term the tangential part of the bending
force is taken from the inextensibility identities, as in the local terms
(:meth:`FilamentModel._reduced_elastic_force`). Local scenes solve the equation as a
tridiagonal system; non-local scenes by GMRES preconditioned with the exact operator of a
straight filament (factored once per run), :math:`O(N^2)` per iteration.

For the uniform (cylindrical) thickness, :math:`c(s) = \ln(4s(1-s)/\epsilon^2)` diverges
at the ends, where slender-body theory does not hold [thesis section 4.2.2, Johnson
1980]; :func:`local_coefficient` regularizes it smoothly over one radius of the ends.
"""

from __future__ import annotations

from functools import cached_property

import numpy as np
import scipy.linalg as sla

from theory.parameters import stiffness_profile, thickness_profile

from .banded import BandedLU, TridiagonalLU
from .grid import Grid
from .hydrodynamics import NonlocalOperator, apply_local, local_blocks
from .krylov import gmres
from .scene import Scene

__all__ = ["FilamentModel", "local_coefficient"]

_Y = np.array([0.0, 1.0, 0.0])
_BAND = 8  # half-bandwidth of the interleaved (node-major) 3N x 3N bending system


def _dot(u: np.ndarray, v: np.ndarray) -> np.ndarray:
    return np.einsum("ij,ij->i", u, v)


def local_coefficient(thickness: str, s: np.ndarray,
                      epsilon: float) -> tuple[np.ndarray, np.ndarray]:
    r"""The local slender-body coefficient :math:`c(s)` and :math:`c_s` at the nodes.

    Spheroid: constant :math:`\ln(1/\epsilon^2)`. Uniform cylinder: :math:`c(s) =
    \ln(4 q/\epsilon^2)`, :math:`q = s(1-s)`, diverges at the ends, where slender-body
    theory fails within about one radius; the model replaces :math:`q` by
    :math:`\rho = \sqrt{q^2 + q_0^2}`, :math:`q_0 = \epsilon(1-\epsilon)`, which equals the
    value one radius from an end at the end itself, changes :math:`c` by
    :math:`O(\epsilon^2/q^2)` in the interior, keeps :math:`c + 1 > 0` and
    :math:`2c - 2 > 0` (a positive mobility) at every resolution, and is smooth, so the
    discretization keeps its second order once :math:`h < \epsilon`.

    Parameters
    ----------
    thickness : str
        ``"spheroidal"`` or ``"uniform"``.
    s : numpy.ndarray
        Arc length of the nodes in [0, 1].
    epsilon : float
        Aspect ratio a/L.

    Returns
    -------
    tuple of numpy.ndarray
        (c, c_s) at the nodes.
    """
    profile = thickness_profile(thickness)
    if thickness != "uniform":
        return profile.c(s, epsilon), profile.c_s(s, epsilon)
    q, q0 = s * (1.0 - s), epsilon * (1.0 - epsilon)
    rho2 = q**2 + q0**2
    c = -2.0 * np.log(epsilon) + np.log(4.0 * np.sqrt(rho2))
    return c, q * (1.0 - 2.0 * s) / rho2


def _band_index(D4):
    """Where each entry of ``Lambda_i[alpha, beta] * D4[i, j]`` goes in banded storage.

    Node-major ordering p = 3 i + alpha; banded row ``_BAND + p - q`` and column ``q``.
    """
    D4 = D4.tocoo()
    i, j, v = D4.row, D4.col, D4.data
    alpha, beta = np.meshgrid(np.arange(3), np.arange(3), indexing="ij")
    alpha, beta = alpha.ravel()[None, :], beta.ravel()[None, :]
    p, q = 3 * i[:, None] + alpha, 3 * j[:, None] + beta
    node = np.broadcast_to(i[:, None], p.shape)
    value = np.broadcast_to(v[:, None], p.shape)
    flat = (_BAND + p - q, q, node, np.broadcast_to(alpha, p.shape),
            np.broadcast_to(beta, p.shape), value)
    return tuple(np.ascontiguousarray(a).ravel() for a in flat)


class FilamentModel:
    """Discrete operators of ``scene`` on ``grid`` (see module docstring)."""

    def __init__(self, scene: Scene, grid: Grid, penalty: float, gmres_rtol: float = 1e-10):
        self.scene, self.grid = scene, grid
        self.penalty = float(penalty)
        self.gmres_rtol = gmres_rtol
        self.a, self.m, self.b = scene.coefficients
        s, eps = grid.s, scene.epsilon
        thickness = thickness_profile(scene.thickness)
        self.c, self.c_s = local_coefficient(scene.thickness, s, eps)
        stiffness = stiffness_profile(scene.stiffness, scene.thickness)
        self.B, self.B_s, self.B_ss = (stiffness.B(s), stiffness.B_s(s), stiffness.B_ss(s))
        self.elastic = grid.elastic_matrix(self.B)
        self._band_index = _band_index(self.elastic)
        self.F_g: np.ndarray | None = None
        self.F_g_s: np.ndarray | None = None
        if scene.gravity is not None:
            self.F_g, self.F_g_s = thickness.F_g(s), thickness.F_g_s(s)
        self.flow = scene.imposed_flow
        self.nonlocal_ = scene.hydrodynamics == "nonlocal"
        self.delta = 2.0 * eps
        # The x-independent part of the local tension operator (interior nodes).
        h, ci, csi = grid.h, self.c[1:-1], self.c_s[1:-1]
        self._tension_lower = (-2.0 * (ci - 1.0) / h**2 + csi / h)[1:]
        self._tension_upper = (-2.0 * (ci - 1.0) / h**2 - csi / h)[:-1]
        self._tension_diag = 4.0 * (ci - 1.0) / h**2

    def nonlocal_operator(self, x: np.ndarray, tangent: np.ndarray) -> NonlocalOperator | None:
        if not self.nonlocal_:
            return None
        return NonlocalOperator(self.grid.s, self.grid.weights, x, tangent, self.delta)

    # -- tension -----------------------------------------------------------------------
    def tension(self, x: np.ndarray, t: float, derivs, K: NonlocalOperator | None,
                guess: np.ndarray | None = None):
        """Solve the tension equation (module docstring) for ``x`` at time ``t``.

        ``guess`` (e.g. the previous step's tension) starts GMRES in non-local scenes.
        """
        d1, d2, d3, d4 = derivs
        c, cs, B, Bs, Bss = self.c, self.c_s, self.B, self.B_s, self.B_ss
        d2d2, d2d3, d2d4, d3d3 = _dot(d2, d2), _dot(d2, d3), _dot(d2, d4), _dot(d3, d3)
        rhs = -(self.penalty / self.m) * (1.0 - _dot(d1, d1))
        rhs += self.b * ((7 * c - 5) * B * d2d4 + 6 * (c - 1) * B * d3d3
                         + 6 * cs * B * d2d3 + (4 * cs * Bs + (5 * c - 3) * Bss) * d2d2
                         + 4 * (4 * c - 3) * Bs * d2d3)
        if self.flow is not None:
            G = self.flow.gradient(x, t)
            rhs += (self.a / self.m) * _dot(d1, np.einsum("nij,nj->ni", G, d1))
        if self.F_g is not None:
            rhs += ((c - 3) * self.F_g * d2[:, 1] + 2 * (c - 1) * self.F_g_s * d1[:, 1]
                    + 2 * cs * self.F_g * d1[:, 1])
        diag = self._tension_diag + (c[1:-1] + 1.0) * d2d2[1:-1]
        local = TridiagonalLU(self._tension_lower, diag, self._tension_upper)
        if K is None:
            interior = local.solve(rhs[1:-1])
        else:
            E = self._reduced_elastic_force(x, d1, d2d3, d2d2)
            if self.F_g is not None:
                E = E - self.F_g[:, None] * _Y
            rhs -= _dot(d1, self.grid.d(K.apply(E), 1))
            start = local.solve(rhs[1:-1]) if guess is None else guess[1:-1]
            interior = self._nonlocal_tension(diag, local, rhs[1:-1], start, d1, d2, K)
        return np.concatenate([[0.0], interior, [0.0]])

    def _reduced_elastic_force(self, x, d1, d2d3, d2d2):
        r"""Bending force with its tangential part from the inextensibility identities,
        :math:`x_s\cdot(B x_{ss})_{ss} = -3B x_{ss}\cdot x_{sss} - 2B_s |x_{ss}|^2`
        [thesis eq. 2.11], as the local terms of the tension equation use them. The
        discrete tangential part also carries :math:`b\,\partial_s^4` of the length error,
        which through the explicit tension would be an unstable stiff term."""
        E = self.elastic @ (x - x[self.grid.N // 2])      # relative: see explicit()
        along = _dot(d1, E) / _dot(d1, d1)
        reduced = -3.0 * self.B * d2d3 - 2.0 * self.B_s * d2d2
        return self.b * (E + (reduced - along)[:, None] * d1)

    def _nonlocal_tension(self, diag, local, rhs, start, d1, d2, K):
        lower, upper = self._tension_lower, self._tension_upper

        def apply(Ti):
            T = np.concatenate([[0.0], Ti, [0.0]])
            out = diag * Ti
            out[:-1] += upper * Ti[1:]
            out[1:] += lower * Ti[:-1]
            force = self.grid.d(T, 1)[:, None] * d1 + T[:, None] * d2   # (T x_s)_s
            return out - _dot(d1, self.grid.d(K.apply(force), 1))[1:-1]

        def precondition(r):
            return sla.lu_solve(self._straight_tension_lu, r, check_finite=False)

        return self._gmres(apply, precondition, rhs, start, "tension equation")

    # -- explicit velocity ---------------------------------------------------------------
    def explicit(self, x: np.ndarray, t: float, tension_guess: np.ndarray | None = None):
        """Return ``(N(x), T, x_s)``: the explicit velocity, the tension and the tangent.

        Derivatives are taken of ``x`` relative to its midpoint node: differences of
        order four amplify rounding by :math:`h^{-4}`, relative to the size of the
        coordinates, which grows without bound for a sedimenting filament.
        """
        derivs = self.grid.derivatives(x - x[self.grid.N // 2])
        d1, d2 = derivs[0], derivs[1]
        K = self.nonlocal_operator(x, d1)
        T = self.tension(x, t, derivs, K, tension_guess)
        Ts = self.grid.d(T, 1)
        c = self.c
        velocity = self.m * (2.0 * ((c - 1.0) * Ts)[:, None] * d1
                             + ((c + 1.0) * T)[:, None] * d2)
        if self.F_g is not None:
            velocity += self.m * apply_local(c, d1, self.F_g[:, None] * _Y)
        if K is not None:
            force = Ts[:, None] * d1 + T[:, None] * d2                    # (T x_s)_s
            if self.F_g is not None:
                force = force + self.F_g[:, None] * _Y
            velocity += self.m * K.apply(force)
        if self.flow is not None:
            velocity += self.a * self.flow.velocity(x, t)
        return velocity, T, d1

    # -- implicit bending solve ------------------------------------------------------------
    def implicit_solve(self, shift: float, x_tilde: np.ndarray, rhs: np.ndarray,
                       guess: np.ndarray) -> np.ndarray:
        r"""Solve :math:`\text{shift}\, x + m b (\Lambda_{\tilde x} + \mathcal K_{\tilde x})
        [(B x_{ss})_{ss}] = \text{rhs}` with the mobility evaluated at ``x_tilde``."""
        # The operator annihilates translations: solve for the positions relative to a
        # reference point, so that rounding scales with the filament, not its distance
        # travelled (see explicit()).
        n = self.grid.N
        origin = x_tilde[n // 2].copy()
        x_tilde, guess, rhs = x_tilde - origin, guess - origin, rhs - shift * origin
        tangent = self.grid.d(x_tilde, 1)
        blocks = local_blocks(self.c, tangent)
        local = BandedLU(self._banded_system(shift, blocks), _BAND, _BAND)
        if not self.nonlocal_:
            return local.solve(rhs.reshape(-1)).reshape(n, 3) + origin
        K = NonlocalOperator(self.grid.s, self.grid.weights, x_tilde, tangent, self.delta)
        mb = self.m * self.b

        def apply(v):
            v = v.reshape(n, 3)
            bend = self.elastic @ v
            out = shift * v + mb * (np.einsum("nij,nj->ni", blocks, bend) + K.apply(bend))
            return out.reshape(-1)

        x = self._gmres(apply, local.solve, rhs.reshape(-1), guess.reshape(-1),
                        "bending solve")
        return x.reshape(n, 3) + origin

    def _banded_system(self, shift: float, blocks: np.ndarray) -> np.ndarray:
        """LAPACK band storage of ``shift I + m b Lambda (x) D4_B`` (node-major order)."""
        rows, cols, node, alpha, beta, value = self._band_index
        ab = np.zeros((3 * _BAND + 1, 3 * self.grid.N))
        ab[_BAND + rows, cols] = (self.m * self.b) * blocks[node, alpha, beta] * value
        ab[2 * _BAND] += shift
        return ab

    # -- GMRES ----------------------------------------------------------------------------
    def _gmres(self, apply, precondition, rhs, guess, what: str):
        return gmres(apply, precondition, rhs, guess, self.gmres_rtol, what)

    @cached_property
    def _straight_tension_lu(self):
        r"""LU factors of the non-local tension operator of a *straight* filament,

        :math:`-2(c-1)T_{ss} - 2c_sT_s - 2\partial_s S_\delta[T_s]` with
        :math:`S_\delta[g](s) = \int_0^1 (g(s') - g(s))/\sqrt{(s-s')^2+\delta^2}\,ds'`
        (the tangential action of :math:`\mathcal K_\delta`, independent of orientation):
        a preconditioner that is exact for straight filaments and stays close to the
        operator while the filament is weakly bent. Computed once per run.
        """
        g, n = self.grid, self.grid.N
        kernel = g.weights[None, :] / np.sqrt((g.s[:, None] - g.s[None, :]) ** 2
                                              + self.delta**2)
        S = kernel - np.diag(kernel.sum(axis=1))
        D1 = g.matrix(1).toarray()
        full = -2.0 * D1 @ S @ D1
        full[np.arange(1, n - 1), np.arange(1, n - 1)] += self._tension_diag
        full[np.arange(2, n - 1), np.arange(1, n - 2)] += self._tension_lower
        full[np.arange(1, n - 2), np.arange(2, n - 1)] += self._tension_upper
        return sla.lu_factor(full[1:-1, 1:-1])
