r"""Cost and accuracy of the three discretizations on the buckling thresholds [thesis eq. 2.46].

:func:`compare_methods` times :func:`~theory.eigen.buckling.buckling_thresholds` with the
Legendre–Galerkin method at ``rtol = 1e-10`` and compares it with the second-order finite
differences (raw, and Richardson-extrapolated from :math:`N` and :math:`2N`,
:math:`\lambda_R = (4\lambda_{2N} - \lambda_N)/3`) and the Hermite elements at fixed
resolutions. Errors are relative to a Galerkin reference at ``reference_resolution``
(spectrally converged: drift ~1e-15). :func:`error_table` gives error vs resolution.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any, NamedTuple, TypeVar

import numpy as np

from theory.eigen.buckling import buckling_modes, buckling_problem
from theory.eigen.problem import EigenProblem
from theory.eigen.solve import raw_spectrum, rigid_mask, solve
from theory.parameters import (
    require_in_range,
    require_integer,
    require_integers,
    require_positive,
)

__all__ = ["ErrorRow", "MethodComparison", "eigenvalues_at", "error_table",
           "reference_thresholds", "compare_methods"]

T = TypeVar("T")


class ErrorRow(NamedTuple):
    """One row of :func:`error_table`: resolution, best wall time (s), max relative error."""

    n: int
    time: float
    error: float


@dataclass(frozen=True)
class MethodComparison:
    """Result of :func:`compare_methods`.

    Attributes
    ----------
    epsilon, rtol : float
        The aspect ratio and the Galerkin target accuracy.
    reference : ndarray
        The reference thresholds (:func:`reference_thresholds`).
    galerkin : ErrorRow
        Galerkin at ``rtol`` with automatic resolution (``n`` = resolution used).
    galerkin_thresholds : ndarray
        Its thresholds.
    galerkin_table, fem_table, fd_table, fd_richardson_table : list of ErrorRow
        Error versus resolution; the Richardson rows combine :math:`N/2` and :math:`N`
        (``time`` is the sum of both solves).
    fd_target : float
        The FD accuracy target.
    fd_at_target : ErrorRow
        The first FD row meeting ``fd_target`` (the finest row if none does).
    fd_at_rtol_extrapolated : ErrorRow
        FD resolution and time extrapolated to ``rtol`` (order 2, cost O(N)); ``error``
        is ``rtol``.
    fd_richardson_at_rtol : ErrorRow or None
        The first Richardson row meeting ``rtol``.
    speedup_vs_fd_extrapolated, speedup_vs_fd_at_target : float
        FD time over Galerkin time.
    """

    epsilon: float
    rtol: float
    reference: np.ndarray
    galerkin: ErrorRow
    galerkin_thresholds: np.ndarray
    galerkin_table: list[ErrorRow]
    fem_table: list[ErrorRow]
    fd_table: list[ErrorRow]
    fd_richardson_table: list[ErrorRow]
    fd_target: float
    fd_at_target: ErrorRow
    fd_at_rtol_extrapolated: ErrorRow
    fd_richardson_at_rtol: ErrorRow | None
    speedup_vs_fd_extrapolated: float
    speedup_vs_fd_at_target: float


def eigenvalues_at(problem: EigenProblem, method: str, n: int, n_modes: int,
                   shift: float | None = None) -> np.ndarray:
    """The ``n_modes`` leading bending eigenvalues at the single resolution ``n``.

    Parameters
    ----------
    problem : EigenProblem
        The problem.
    method : str
        A registered discretization.
    n : int
        Resolution (see :func:`~theory.eigen.solve.raw_spectrum`).
    n_modes : int
        Number of eigenvalues, in [1, 500].
    shift : float, optional
        Shift of the sparse solver (sparse methods only; ``None``: dense).

    Returns
    -------
    ndarray
        The real parts of the leading bending eigenvalues (rigid modes removed, the
        problem's ``accept`` applied), ranked; fewer than ``n_modes`` if the
        discretization has fewer.
    """
    n_modes = require_integer("n_modes", n_modes, 1, 500)
    sparse = method != "galerkin" and shift is not None
    spec = raw_spectrum(problem, method, n, shift=shift, k=2 * n_modes + 10, sparse=sparse)
    lam = spec.eigenvalues[~rigid_mask(problem, spec.discrete, spec.eigenvalues, spec.right)]
    if problem.accept is not None:
        lam = lam[problem.accept(lam)]
    return lam[problem.rank(lam)][:n_modes].real


def _best_time(fn: Callable[[], T], repeats: int) -> tuple[float, T]:
    """Best wall time of ``repeats`` calls of ``fn`` and the last result."""
    t0 = time.perf_counter()
    out = fn()
    best = time.perf_counter() - t0
    for _ in range(repeats - 1):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out


def _resolutions(name: str, values: Any) -> list[int]:
    """A non-empty 1-d sequence of resolutions (integers in [4, 10^5])."""
    arr = require_integers(name, values, 4, 100_000)
    if arr.ndim != 1 or arr.size == 0:
        raise ValueError(f"{name} = {values!r} is outside the valid range: a non-empty "
                         "sequence of integer resolutions")
    return [int(n) for n in arr]


def _max_relative_error(lam: np.ndarray, ref: np.ndarray) -> float:
    if lam.shape != ref.shape:
        return math.inf
    return float(np.max(np.abs(lam / ref - 1)))


def error_table(method: str, resolutions: Sequence[int], epsilon: float = 0.01,
                n_modes: int = 3, reference: Any = None, repeats: int = 1) -> list[ErrorRow]:
    """Error of the buckling thresholds [thesis eq. 2.46] versus resolution.

    Parameters
    ----------
    method : str
        A registered discretization.
    resolutions : sequence of int
        Resolutions to tabulate.
    epsilon : float
        Aspect ratio, in (0, 0.5).
    n_modes : int
        Number of thresholds compared, in [1, 50].
    reference : array_like, optional
        Reference thresholds (default :func:`reference_thresholds`).
    repeats : int
        Timing repetitions (best of), in [1, 100].

    Returns
    -------
    list of ErrorRow
        ``(n, time, error)``, ``error`` the largest relative error of the first
        ``n_modes`` thresholds (``inf`` if fewer were found).
    """
    n_modes = require_integer("n_modes", n_modes, 1, 50)
    repeats = require_integer("repeats", repeats, 1, 100)
    resolutions = _resolutions("resolutions", resolutions)
    problem = buckling_problem(epsilon)
    ref = (reference_thresholds(epsilon, n_modes) if reference is None
           else require_positive("reference", reference))
    shift = float(np.mean(ref))
    rows = []
    for n in resolutions:
        def run(n: int = n) -> np.ndarray:
            return eigenvalues_at(problem, method, n, n_modes, shift)
        t, lam = _best_time(run, repeats)
        rows.append(ErrorRow(int(n), t, _max_relative_error(lam, ref)))
    return rows


def reference_thresholds(epsilon: float = 0.01, n_modes: int = 3,
                         resolution: int = 96) -> np.ndarray:
    r"""Galerkin thresholds at a fixed high resolution (the benchmark's reference).

    Parameters
    ----------
    epsilon : float
        Aspect ratio, in (0, 0.5).
    n_modes : int
        Number of thresholds, in [1, 50].
    resolution : int
        Galerkin resolution, in [4, 4096] (spectrally converged at 96: drift ~1e-15).

    Returns
    -------
    ndarray
        The ``n_modes`` lowest thresholds :math:`\bar\mu_{cr}^{(n)}`.
    """
    n_modes = require_integer("n_modes", n_modes, 1, 50)
    resolution = require_integer("resolution", resolution, 4, 4096)
    return solve(buckling_problem(epsilon), n_modes, "galerkin",
                 resolution=resolution).eigenvalues


def compare_methods(epsilon: float = 0.01, n_modes: int = 3, *, rtol: float = 1e-10,
                    fd_resolutions: Sequence[int] = (64, 128, 256, 512, 1024, 2048),
                    fem_resolutions: Sequence[int] = (8, 16, 32, 64, 128),
                    galerkin_resolutions: Sequence[int] = (12, 16, 20, 24, 32, 48, 100, 200),
                    fd_target: float = 1e-4, repeats: int = 5) -> MethodComparison:
    r"""Timings and relative errors of galerkin vs fd (raw and Richardson) vs fem.

    The FD resolution and time needed for ``fd_target`` are measured (plain FD stalls at
    a round-off floor of ~1e-5, :math:`\epsilon_{mach} \|A\| \sim h^{-4}`) and its cost is
    extrapolated to ``rtol`` from the order-2 convergence and the O(N) banded cost.

    Parameters
    ----------
    epsilon : float
        Aspect ratio, in (0, 0.5).
    n_modes : int
        Number of thresholds compared, in [1, 50].
    rtol : float
        Galerkin target accuracy, in [1e-15, 1).
    fd_resolutions, fem_resolutions, galerkin_resolutions : sequence of int
        Resolutions of the error tables.
    fd_target : float
        FD accuracy target, in [1e-15, 1).
    repeats : int
        Timing repetitions of the Galerkin solve (best of), in [1, 100].

    Returns
    -------
    MethodComparison
        Tables, timings and speed-ups.
    """
    rtol = float(require_in_range("rtol", rtol, 1e-15, 1.0, low_open=False))
    fd_target = float(require_in_range("fd_target", fd_target, 1e-15, 1.0, low_open=False))
    repeats = require_integer("repeats", repeats, 1, 100)
    fd_resolutions = _resolutions("fd_resolutions", fd_resolutions)
    fem_resolutions = _resolutions("fem_resolutions", fem_resolutions)
    galerkin_resolutions = _resolutions("galerkin_resolutions", galerkin_resolutions)
    ref = reference_thresholds(epsilon, n_modes)
    t_gal, modes = _best_time(lambda: buckling_modes(epsilon, n_modes, "galerkin", rtol),
                              repeats)
    lam = modes.eigenvalues
    gal_err = _max_relative_error(lam, ref)
    fd = error_table("fd", fd_resolutions, epsilon, n_modes, ref)
    rich = []
    by_n = {row.n: row for row in fd}
    problem = buckling_problem(epsilon)
    shift = float(np.mean(ref))
    for n in fd_resolutions:
        if 2 * n in by_n:
            lam_n = eigenvalues_at(problem, "fd", n, n_modes, shift)
            lam_2n = eigenvalues_at(problem, "fd", 2 * n, n_modes, shift)
            lam_r = (4.0 * lam_2n - lam_n) / 3.0
            rich.append(ErrorRow(2 * n, by_n[n].time + by_n[2 * n].time,
                                 _max_relative_error(lam_r, ref)))
    fem = error_table("fem", fem_resolutions, epsilon, n_modes, ref)
    gal = error_table("galerkin", galerkin_resolutions, epsilon, n_modes, ref, repeats=3)
    hit = [row for row in fd if row.error <= fd_target]
    row6 = hit[0] if hit else fd[-1]
    factor = math.sqrt(row6.error / rtol)  # N ~ error^(-1/2) for order 2
    t_fd_rtol = row6.time * factor  # banded LU and Arnoldi: cost ~ N
    rich_hit = [row for row in rich if row.error <= rtol]
    return MethodComparison(
        epsilon=epsilon, rtol=rtol, reference=ref,
        galerkin=ErrorRow(modes.resolution, t_gal, gal_err), galerkin_thresholds=lam,
        galerkin_table=gal, fem_table=fem, fd_table=fd, fd_richardson_table=rich,
        fd_target=fd_target, fd_at_target=row6,
        fd_at_rtol_extrapolated=ErrorRow(int(row6.n * factor), t_fd_rtol, rtol),
        fd_richardson_at_rtol=rich_hit[0] if rich_hit else None,
        speedup_vs_fd_extrapolated=t_fd_rtol / t_gal,
        speedup_vs_fd_at_target=row6.time / t_gal)
