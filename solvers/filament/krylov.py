r"""A lean left-preconditioned GMRES for the non-local solves.

Solves :math:`A x = b` by minimizing the preconditioned residual
:math:`\|M^{-1}(b - A x)\|` over Krylov spaces of :math:`M^{-1} A` (modified
Gram-Schmidt, Givens rotations), with restarts. The preconditioner :math:`M` is the
local (or straight-filament) part of the operator, so the preconditioned residual
approximates the error in :math:`x` and, unlike the raw residual of these stiff
systems (:math:`\|A\| \sim b\,h^{-4}`), it is not swamped by rounding. Rounding in
the fourth differences still leaks into the rigid-body modes, which the shift alone
damps, and sets a floor of about :math:`\epsilon_{mach} b h^{-4}\Delta t`: when a
restart no longer halves the residual and the residual is below
:math:`\sqrt{\text{rtol}}`, the solve has reached that floor (as a direct solver
would) and returns. The routine
replaces ``scipy.sparse.linalg.gmres`` only to avoid that routine's fixed per-call cost,
which dominates at the small sizes of a filament (3N unknowns, a handful of iterations).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from ..errors import SolverError

__all__ = ["gmres"]


def gmres(apply: Callable[[np.ndarray], np.ndarray],
          precondition: Callable[[np.ndarray], np.ndarray],
          rhs: np.ndarray, guess: np.ndarray, rtol: float, what: str,
          restart: int = 40, max_restarts: int = 10) -> np.ndarray:
    """Solve ``apply(x) = rhs`` to ``||M^-1 (rhs - apply(x))|| <= rtol * ||M^-1 rhs||``.

    Parameters
    ----------
    apply, precondition : callable
        The operator ``A`` and the action of ``M^-1`` on vectors of the size of ``rhs``.
    rhs, guess : numpy.ndarray
        Right-hand side and starting vector.
    rtol : float
        Relative tolerance on the preconditioned residual.
    what : str
        Name of the solve, for the error message.
    restart, max_restarts : int
        Krylov space size between restarts and the number of restarts.

    Returns
    -------
    numpy.ndarray
        The solution ``x``.

    Raises
    ------
    SolverError
        Naming ``what``, on a non-finite residual or when the tolerance is not reached.
    """
    scale = np.linalg.norm(precondition(rhs))
    if scale == 0.0:
        return np.zeros_like(rhs, dtype=float)       # the solution of A x = 0
    x = np.array(guess, dtype=float)
    target, floor_bound = rtol * scale, np.sqrt(rtol) * scale
    residual = precondition(rhs - apply(x))
    beta, previous = float(np.linalg.norm(residual)), np.inf
    for _ in range(max_restarts):
        if not np.isfinite(beta):
            raise SolverError(f"non-finite residual in the {what} (GMRES)", diagnostic=what)
        if beta <= target or (beta > 0.5 * previous and beta <= floor_bound):
            return x
        previous = beta
        V = np.empty((restart + 1, rhs.size))
        H = np.zeros((restart + 1, restart))
        cs, sn = np.zeros(restart), np.zeros(restart)
        g = np.zeros(restart + 1)
        V[0], g[0] = residual / beta, beta
        m = 0
        for k in range(restart):
            w = precondition(apply(V[k]))
            for i in range(k + 1):                       # modified Gram-Schmidt
                H[i, k] = w @ V[i]
                w -= H[i, k] * V[i]
            H[k + 1, k] = np.linalg.norm(w)
            if H[k + 1, k] > 0:
                V[k + 1] = w / H[k + 1, k]
            for i in range(k):                           # previous Givens rotations
                H[i, k], H[i + 1, k] = (cs[i] * H[i, k] + sn[i] * H[i + 1, k],
                                        -sn[i] * H[i, k] + cs[i] * H[i + 1, k])
            denom = np.hypot(H[k, k], H[k + 1, k])
            if denom == 0:                               # exact breakdown: solved
                break
            cs[k], sn[k] = H[k, k] / denom, H[k + 1, k] / denom
            H[k, k], H[k + 1, k] = denom, 0.0
            g[k], g[k + 1] = cs[k] * g[k], -sn[k] * g[k]
            m = k + 1
            if abs(g[k + 1]) <= target:
                break
        if m:
            y = np.linalg.solve(np.triu(H[:m, :m]), g[:m])
            x = x + y @ V[:m]
        residual = precondition(rhs - apply(x))
        beta = float(np.linalg.norm(residual))
    if beta <= target or (beta > 0.5 * previous and beta <= floor_bound):
        return x
    raise SolverError(f"GMRES did not converge in the {what} (relative preconditioned "
                      f"residual {beta / max(scale, np.finfo(float).tiny):.2e} after "
                      f"{max_restarts} restarts of {restart})", diagnostic=what)
