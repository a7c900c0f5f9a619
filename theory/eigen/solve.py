r"""Solving :math:`A x = \lambda B x`: dense QZ, shift-invert, drift test, resolution control.

:func:`solve` discretizes an :class:`~theory.eigen.problem.EigenProblem` at two
resolutions :math:`N` and :math:`N' = \lceil 1.5 N \rceil` and

1. solves each pencil densely (``scipy.linalg.eigh`` for symmetric-definite problems, QZ
   ``scipy.linalg.eig(A, B, left=True, right=True)`` otherwise; infinite eigenvalues of
   a singular :math:`B`, :math:`|\beta| \le 10^{-13} |\alpha|`, are discarded), or, for
   sparse discretizations above ``dense_max`` unknowns, by shift-invert Arnoldi on
   :math:`(A - \sigma B)^{-1} B` (``scipy.sparse.linalg.eigs``), with the shift taken from
   the previous resolution;
2. separates the rigid modes: exact eigenpairs with eigenfunctions in
   :math:`\mathrm{span}\{1, s\}` (:func:`exact_rigid_modes`), matched to the computed ones;
3. rejects spurious eigenvalues: the drift of each eigenvalue at :math:`N'` to the nearest
   one at :math:`N`, :math:`\delta = |\lambda_{N'} - \lambda_N| / \max(|\lambda_{N'}|,
   \text{scale})`, must be below ``drift_tol``;
4. without a fixed ``resolution``, multiplies :math:`N` by the discretization's growth
   factor until the ``n_modes`` leading eigenvalues have :math:`\delta \le` ``rtol`` and
   no rejected eigenvalue ranks among them (a warning is issued at ``n_max`` or when the
   drift stops decreasing, i.e. at the round-off floor of the discretization).
"""

from __future__ import annotations

import cmath
import math
import numbers
import time
import warnings
from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np
import scipy.linalg as la
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from scipy.special import roots_legendre

from theory.eigen import finite_difference, hermite, legendre  # noqa: F401  (registration)
from theory.eigen.base import Discrete, Discretization, Matrix, get_discretization
from theory.eigen.problem import EigenProblem, require_problem
from theory.eigen.result import EigenResult
from theory.parameters import (
    ParameterTypeError,
    require_in_range,
    require_integer,
    require_positive,
)

__all__ = ["solve", "raw_spectrum", "exact_rigid_modes", "rigid_mask", "RawSpectrum",
           "RigidEigenvalue", "RTOL_MIN"]

#: Smallest ``rtol`` of :func:`solve`: the drift between resolutions cannot fall below the
#: rounding of the eigenvalues.
RTOL_MIN = 1e-16


class RawSpectrum(NamedTuple):
    """Eigenpairs of one discretization at one resolution (:func:`raw_spectrum`).

    ``left`` is ``None`` when left eigenvectors were not computed.
    """

    eigenvalues: np.ndarray
    right: np.ndarray
    left: np.ndarray | None
    discrete: Discrete


class RigidEigenvalue(NamedTuple):
    """An exact eigenvalue with eigenfunctions in span{1, s} (:func:`exact_rigid_modes`)."""

    eigenvalue: complex
    multiplicity: int


@dataclass(frozen=True)
class _Analysis:
    """Drift test between two raw spectra: the pieces of an :class:`EigenResult`."""

    idx: np.ndarray            # indices (into the fine spectrum) of the reported modes
    drift: np.ndarray          # their relative drift
    rejected: np.ndarray       # rejected eigenvalues ranking before the last reported one
    converged: bool
    rigid_idx: np.ndarray      # indices of the rigid modes, by |lambda|
    window_drift: float        # largest drift of the n_modes leading eigenvalues


def _dense(M: Matrix) -> np.ndarray:
    if isinstance(M, np.ndarray):
        return M
    return np.asarray(M.toarray())


def _optional_bool(name: str, value: Any) -> bool | None:
    if value is None or isinstance(value, (bool, np.bool_)):
        return None if value is None else bool(value)
    raise ParameterTypeError(f"{name} = {value!r} is not one of [None, False, True]")


def _resolution(name: str, value: Any, disc: Discretization) -> int:
    return require_integer(name, value, 4, disc.n_limit,
                           why=f"resolution of the {disc.name!r} discretization")


def raw_spectrum(problem: EigenProblem, method: str, n: int, *, sparse: bool | None = None,
                 shift: complex | None = None, k: int = 20,
                 dense_max: int = 400) -> RawSpectrum:
    """Eigenvalues, right and left eigenvectors at the single resolution ``n``.

    Parameters
    ----------
    problem : EigenProblem
        The problem.
    method : str
        A registered discretization (``"galerkin"``, ``"fem"``, ``"fd"``).
    n : int
        Resolution, in [4, the discretization's ``n_limit``].
    sparse : bool, optional
        Force (``True``) or forbid (``False``) the shift-invert solver; default: sparse
        discretizations above ``dense_max`` unknowns use it when a ``shift`` is given.
    shift : complex, optional
        Shift of the sparse solver (finite).
    k : int
        Number of eigenpairs of the sparse solver, in [1, 10000].
    dense_max : int
        Largest number of unknowns solved densely by default, in [1, 10^6].

    Returns
    -------
    RawSpectrum
        All finite eigenvalues for the dense solvers, the ``k`` nearest ``shift`` for the
        sparse one; ``left`` is ``None`` if not computed.
    """
    problem = require_problem(problem)
    entry = get_discretization(method)
    n = _resolution("n", n, entry)
    sparse = _optional_bool("sparse", sparse)
    k = require_integer("k", k, 1, 10_000)
    dense_max = require_integer("dense_max", dense_max, 1, 10**6)
    shift_c = 0j
    if shift is not None:
        if isinstance(shift, (bool, np.bool_)) or not isinstance(shift, numbers.Number):
            raise ParameterTypeError(f"shift = {shift!r} is not a complex number (valid range: "
                                     "finite complex numbers or None)")
        shift_c = complex(shift)
        if not cmath.isfinite(shift_c):
            raise ValueError(f"shift = {shift!r} must be finite (valid range: finite complex "
                             "numbers or None)")
    disc: Discrete = entry.assemble(problem, n)
    use_sparse = (disc.sparse and disc.ndof > dense_max) if sparse is None else sparse
    if use_sparse and disc.sparse and shift is not None:
        lam, X, Y = _shift_invert(disc, shift_c, k)
        return RawSpectrum(lam, X, Y, disc)
    A, B = _dense(disc.A), _dense(disc.B)
    if problem.hermitian and disc.symmetric:
        # B (the mass matrix) is ill conditioned (~N^8 in the Galerkin basis); the pencil
        # B x = theta (A + s B) x, theta = 1/(lambda + s), has a well conditioned
        # right-hand side and the same eigenvectors [Shen 1994, sect. 3].
        A, B = 0.5 * (A + A.T), 0.5 * (B + B.T)
        s = problem.scale
        theta, X = la.eigh(B, A + s * B)
        ok = theta > 0
        lam = 1.0 / theta[ok] - s
        return RawSpectrum(lam.astype(complex), X[:, ok], X[:, ok], disc)
    w, Y, X = la.eig(A, B, left=True, right=True, homogeneous_eigvals=True)
    alpha, beta = w
    finite = np.abs(beta) > 1e-13 * np.abs(alpha)
    lam = alpha[finite] / beta[finite]
    return RawSpectrum(lam, X[:, finite], Y[:, finite], disc)


def _shift_invert(disc: Discrete, shift: complex,
                  k: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    r"""``k`` eigenpairs nearest ``shift`` by Arnoldi on :math:`(A - \sigma B)^{-1} B`, and
    the left eigenvectors from the adjoint operator :math:`(A - \sigma B)^{-H} B^H`."""
    A = sp.csc_matrix(disc.A).astype(complex)
    B = sp.csc_matrix(disc.B).astype(complex)
    lu = spla.splu(sp.csc_matrix(A - shift * B))
    BH = sp.csc_matrix(B.conj().T)
    k = min(k, disc.ndof - 2)
    right = spla.LinearOperator(A.shape, matvec=lambda x: lu.solve(B @ x), dtype=complex)
    left = spla.LinearOperator(A.shape, matvec=lambda y: lu.solve(BH @ y, trans="H"),
                               dtype=complex)
    theta, X = spla.eigs(right, k=k, tol=1e-14)
    theta_l, Y = spla.eigs(left, k=k, tol=1e-14)
    order = [int(np.argmin(np.abs(np.conj(theta_l) - t))) for t in theta]
    ok = np.abs(theta) > 0
    return shift + 1.0 / theta[ok], X[:, ok], Y[:, order][:, ok]


def exact_rigid_modes(problem: EigenProblem) -> list[RigidEigenvalue]:
    r"""Eigenvalues with eigenfunctions in span{1, s}, with their multiplicities.

    A rigid mode solves the rectangular problem :math:`A_{:,R}\,u = \lambda B_{:,R}\,u`
    (columns: the two linear Galerkin basis functions; rows: all test polynomials up to
    degree 5, enough for coefficients of degree <= 3). Candidates come from the square
    2 x 2 block; the multiplicity is the null-space dimension of the 6 x 2 matrix.

    Parameters
    ----------
    problem : EigenProblem
        The problem.

    Returns
    -------
    list of RigidEigenvalue
        ``(eigenvalue, multiplicity)`` pairs, distinct eigenvalues.
    """
    problem = require_problem(problem)
    disc = get_discretization("galerkin").assemble(problem, 6)
    A, B = _dense(disc.A)[:, :2], _dense(disc.B)[:, :2]
    out: list[RigidEigenvalue] = []
    for lam in la.eigvals(A[:2], B[:2]):
        if not np.isfinite(lam) or any(abs(lam - m) <= 1e-13 * problem.scale for m, _ in out):
            continue
        sv = la.svdvals(A - lam * B)
        tol = 1e-10 * max(np.abs(A).max(), abs(lam) * np.abs(B).max(), 1e-300)
        mult = int(np.sum(sv <= tol))
        if mult:
            out.append(RigidEigenvalue(complex(lam), mult))
    return out


def rigid_mask(problem: EigenProblem, disc: Discrete, lam: np.ndarray,
               X: np.ndarray) -> np.ndarray:
    """Which computed eigenpairs are the rigid modes of ``problem``.

    For each exact rigid eigenvalue of multiplicity m (:func:`exact_rigid_modes`), flag
    the m computed eigenpairs nearest to it among those whose functions lie in
    span{1, s} (relative L2 residual below 1e-3), if within 1e-4 of it relative to
    ``max(|lambda|, scale)``.

    Parameters
    ----------
    problem : EigenProblem
        The problem.
    disc : Discrete
        The discrete problem the eigenpairs come from (its ``evaluate``).
    lam : ndarray
        Computed eigenvalues, shape ``(m,)``.
    X : ndarray
        Their coefficient vectors as columns, shape ``(ndof, m)``.

    Returns
    -------
    ndarray of bool
        Shape ``(m,)``: true for the rigid modes.
    """
    problem = require_problem(problem)
    lam = np.asarray(lam)
    a, b = problem.interval
    xq, wq = roots_legendre(48)
    s = a + (b - a) * (xq + 1.0) / 2.0
    U = disc.evaluate(X, s, 0)
    W = np.sqrt(wq)[:, None]
    P = np.linalg.qr(W * np.stack([np.ones_like(s), xq], axis=1))[0]
    WU = W * U
    resid = WU - P @ (P.conj().T @ WU)
    linear = np.linalg.norm(resid, axis=0) <= 1e-3 * np.linalg.norm(WU, axis=0)
    mask = np.zeros(lam.shape, dtype=bool)
    for lam_r, mult in exact_rigid_modes(problem):
        cand = np.flatnonzero(linear & ~mask)
        near = cand[np.argsort(np.abs(lam[cand] - lam_r))][:mult]
        near = near[np.abs(lam[near] - lam_r) <= 1e-4 * max(abs(lam_r), problem.scale)]
        mask[near] = True
    return mask


def _gram(disc: Discrete, x: np.ndarray, y: np.ndarray) -> complex:
    return np.vdot(x, disc.G @ y)


def _normalize(problem: EigenProblem, disc: Discrete, X: np.ndarray) -> np.ndarray:
    """Scale columns to ``norm_weight * ||u||^2 = 1`` and fix the phase: the value (else the
    slope) at ``problem.phase_at`` real positive, or by default the end value of larger
    modulus (the left one unless it is below half the right one)."""
    X = np.array(X, dtype=complex)
    for j in range(X.shape[1]):
        X[:, j] /= math.sqrt(problem.norm_weight * abs(_gram(disc, X[:, j], X[:, j])))
    if problem.phase_at is None:
        ends = disc.evaluate(X, np.asarray(problem.interval, dtype=float), 0)
        pick = np.where(np.abs(ends[0]) >= 0.5 * np.abs(ends[1]), ends[0], ends[1])
    else:
        at = np.array([problem.phase_at])
        value, slope = disc.evaluate(X, at, 0)[0], disc.evaluate(X, at, 1)[0]
        pick = np.where(np.abs(value) > 1e-6 * np.abs(slope) * problem.length, value, slope)
    nonzero = np.abs(pick) > 0
    X[:, nonzero] *= np.abs(pick[nonzero]) / pick[nonzero]
    return X


def _condition(disc: Discrete, X: np.ndarray, Y: np.ndarray | None) -> np.ndarray:
    if Y is None:
        return np.full(X.shape[1], np.nan)
    B = disc.B
    out = np.empty(X.shape[1])
    for j in range(X.shape[1]):
        x, y = X[:, j], Y[:, j]
        w = spla.spsolve(sp.csc_matrix(disc.G), y) if disc.left_is_dual else y
        pair = abs(np.vdot(y, B @ x))
        norms = math.sqrt(abs(_gram(disc, w, w)) * abs(_gram(disc, x, x)))
        out[j] = norms / pair if pair > 0 else np.inf
    return out


def _analyse(problem: EigenProblem, coarse: RawSpectrum, fine: RawSpectrum, n_modes: int,
             rtol: float, drift_tol: float) -> _Analysis:
    """Drift test between two raw spectra."""
    lam_c, lam_f = coarse.eigenvalues, fine.eigenvalues
    rigid_c = rigid_mask(problem, coarse.discrete, lam_c, coarse.right)
    rigid_f = rigid_mask(problem, fine.discrete, lam_f, fine.right)
    bend_c = lam_c[~rigid_c]
    idx = np.flatnonzero(~rigid_f)
    if problem.accept is not None:
        idx = idx[np.asarray(problem.accept(lam_f[idx]), dtype=bool)]
    idx = idx[problem.rank(lam_f[idx])]
    lam = lam_f[idx]
    if bend_c.size:
        drift = np.min(np.abs(lam[:, None] - bend_c[None, :]), axis=1)
    else:
        drift = np.full(lam.shape, np.inf)
    drift = drift / np.maximum(np.abs(lam), problem.scale)
    keep = np.flatnonzero(drift <= drift_tol)[:n_modes]
    last = keep[-1] if keep.size == n_modes else lam.size - 1
    window = slice(0, last + 1)
    rejected = lam[window][drift[window] > drift_tol]
    converged = keep.size == n_modes and bool(np.all(drift[window] <= rtol))
    leading = drift[:n_modes]
    window_drift = float(np.max(leading)) if leading.size == n_modes else math.inf
    ridx = np.flatnonzero(rigid_f)
    ridx = ridx[np.argsort(np.abs(lam_f[ridx]))]
    return _Analysis(idx=idx[keep], drift=drift[keep], rejected=rejected,
                     converged=converged, rigid_idx=ridx, window_drift=window_drift)


def solve(problem: EigenProblem, n_modes: int, method: str = "galerkin", *,
          rtol: float = 1e-10, resolution: int | None = None, drift_tol: float | None = None,
          max_resolution: int | None = None, sparse: bool | None = None,
          dense_max: int = 400, warn: bool = True) -> EigenResult:
    """Solve ``problem`` for its ``n_modes`` leading bending eigenpairs (see module doc).

    Parameters
    ----------
    problem : EigenProblem
        The problem.
    n_modes : int
        Number of eigenpairs, in [1, 500].
    method : str
        A registered discretization: ``"galerkin"`` (default), ``"fem"`` or ``"fd"``.
    rtol : float
        Target relative drift, in [1e-16, 1).
    resolution : int, optional
        Fix :math:`N` (no refinement), in [4, the discretization's ``n_limit``]
        (galerkin 1600, fem 8192, fd 16384).
    drift_tol : float, optional
        Drift above which an eigenvalue is rejected as spurious (positive, finite;
        default ``max(1e-3, 10 rtol)``).
    max_resolution : int, optional
        Largest automatic resolution (default: the discretization's ``n_max``), in
        [4, ``n_limit``].
    sparse : bool, optional
        Force or forbid the shift-invert solver (see :func:`raw_spectrum`).
    dense_max : int
        Largest number of unknowns solved densely by default, in [1, 10^6].
    warn : bool
        Warn (``RuntimeWarning``) when the automatic refinement stops unconverged.

    Returns
    -------
    EigenResult
        Eigenvalues, modes, drift errors, condition numbers and the resolution used.
    """
    t0 = time.perf_counter()
    problem = require_problem(problem)
    disc = get_discretization(method)
    n_modes = require_integer("n_modes", n_modes, 1, 500)
    rtol = float(require_in_range("rtol", rtol, RTOL_MIN, 1.0, low_open=False,
                                  why="below 1e-16 the drift cannot fall (rounding)"))
    drift_tol = max(1e-3, 10 * rtol) if drift_tol is None else float(
        require_positive("drift_tol", drift_tol))
    n_max = disc.n_max if max_resolution is None else _resolution(
        "max_resolution", max_resolution, disc)
    n = disc.n_start if resolution is None else _resolution("resolution", resolution, disc)
    sparse = _optional_bool("sparse", sparse)
    dense_max = require_integer("dense_max", dense_max, 1, 10**6)
    if not isinstance(warn, (bool, np.bool_)):
        raise ParameterTypeError(f"warn = {warn!r} is not one of [False, True]")
    n = max(n, 4 if resolution is not None else 2 * n_modes + 8)
    k = 2 * n_modes + 10

    def spectrum(m: int, previous: RawSpectrum | None) -> RawSpectrum:
        shift = None
        if previous is not None and previous.eigenvalues.size:
            lam_prev = previous.eigenvalues[problem.rank(previous.eigenvalues)]
            if problem.accept is not None:
                lam_prev = lam_prev[np.asarray(problem.accept(lam_prev), dtype=bool)]
            target = lam_prev[:n_modes]
            if target.size:
                shift = complex(np.mean(target.real)) + 0.01 * problem.scale
        return raw_spectrum(problem, method, min(m, disc.n_limit), sparse=sparse,
                            shift=shift, k=k, dense_max=dense_max)

    coarse = spectrum(n, None)
    if sparse and coarse.discrete.sparse:  # a first dense estimate supplies the shift
        coarse = spectrum(n, raw_spectrum(problem, method, min(n, disc.n_start)))
    previous_drift = math.inf
    while True:
        n_fine = math.ceil(disc.grow * n)
        fine = spectrum(n_fine, coarse)
        info = _analyse(problem, coarse, fine, n_modes, rtol, drift_tol)
        if info.converged or resolution is not None:
            break
        drift = info.window_drift
        # round-off floor reached: refining cannot help
        stalled = math.isfinite(previous_drift) and drift >= previous_drift
        if stalled or math.ceil(disc.grow * n_fine) > n_max:
            if warn:
                why = "drift stopped decreasing" if stalled else f"max_resolution={n_max}"
                warnings.warn(f"{method}: {n_modes} modes not converged to rtol={rtol:g} "
                              f"at resolution {n_fine} ({why}; drift {drift:.2g})",
                              RuntimeWarning, stacklevel=2)
            break
        previous_drift = drift
        n, coarse = n_fine, fine
    disc_f = fine.discrete
    X = _normalize(problem, disc_f, fine.right[:, info.idx])
    cond = _condition(disc_f, fine.right[:, info.idx],
                      None if fine.left is None else fine.left[:, info.idx])
    lam = fine.eigenvalues[info.idx]
    real = np.all(np.abs(lam.imag) <= 1e-12 * np.maximum(np.abs(lam), problem.scale))
    if problem.hermitian or real:
        lam = lam.real
        X = X.real if np.all(np.abs(X.imag) <= 1e-12 * np.abs(X).max(initial=1.0)) else X
    rigid = fine.eigenvalues[info.rigid_idx]
    rigid_X = _normalize(problem, disc_f, fine.right[:, info.rigid_idx]).real
    return EigenResult(
        eigenvalues=lam, errors=info.drift, condition=cond,
        rigid_eigenvalues=rigid.real if np.all(np.abs(rigid.imag) < 1e-8) else rigid,
        rejected=info.rejected, method=method, resolution=disc_f.resolution,
        coarse_resolution=coarse.discrete.resolution, converged=info.converged,
        wall_time=time.perf_counter() - t0, rtol=rtol, interval=problem.interval,
        _vectors=X, _rigid_vectors=rigid_X, _evaluate=disc_f.evaluate)
