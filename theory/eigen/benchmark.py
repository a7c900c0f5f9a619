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

import numpy as np

from theory.eigen.buckling import buckling_problem, buckling_thresholds
from theory.eigen.solve import _rigid_mask, raw_spectrum, solve

__all__ = ["eigenvalues_at", "error_table", "compare_methods"]


def eigenvalues_at(problem, method: str, n: int, n_modes: int, shift=None) -> np.ndarray:
    """The ``n_modes`` leading bending eigenvalues at the single resolution ``n``."""
    sparse = method != "galerkin" and shift is not None
    lam, X, _, disc = raw_spectrum(problem, method, n, shift=shift, k=2 * n_modes + 10,
                                   sparse=sparse)
    lam, X = lam[~_rigid_mask(problem, disc, lam, X)], X
    if problem.accept is not None:
        lam = lam[problem.accept(lam)]
    return lam[problem.rank(lam)][:n_modes].real


def _best_time(fn, repeats: int) -> tuple[float, object]:
    best, out = math.inf, None
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out


def error_table(method: str, resolutions, epsilon: float = 0.01, n_modes: int = 3,
                reference=None, repeats: int = 1) -> list[dict]:
    """Rows ``{"n", "time", "error"}`` (max relative error of the first ``n_modes``)."""
    problem = buckling_problem(epsilon)
    ref = reference_thresholds(epsilon, n_modes) if reference is None else reference
    shift = float(np.mean(ref))
    rows = []
    for n in resolutions:
        t, lam = _best_time(lambda n=n: eigenvalues_at(problem, method, n, n_modes, shift),
                            repeats)
        rows.append({"n": int(n), "time": t, "error": float(np.max(np.abs(lam / ref - 1)))})
    return rows


def reference_thresholds(epsilon: float = 0.01, n_modes: int = 3,
                         resolution: int = 96) -> np.ndarray:
    """Galerkin thresholds at a fixed high resolution (the benchmark's reference)."""
    return solve(buckling_problem(epsilon), n_modes, "galerkin",
                 resolution=resolution).eigenvalues


def compare_methods(epsilon: float = 0.01, n_modes: int = 3, *, rtol: float = 1e-10,
                    fd_resolutions=(64, 128, 256, 512, 1024, 2048),
                    fem_resolutions=(8, 16, 32, 64, 128),
                    galerkin_resolutions=(12, 16, 20, 24, 32, 48, 100, 200),
                    fd_target: float = 1e-4, repeats: int = 5) -> dict:
    r"""Timings and relative errors of galerkin vs fd (raw and Richardson) vs fem.

    Returns a dict with the reference thresholds, the Galerkin time and error at ``rtol``
    (automatic resolution), the error tables of each method, the Richardson-extrapolated FD
    table, the FD resolution and time needed for ``fd_target`` (measured; plain FD stalls at
    a round-off floor of ~1e-5, :math:`\epsilon_{mach} \|A\| \sim h^{-4}`) and its cost
    extrapolated to ``rtol`` from the order-2 convergence and the O(N) banded cost, and the
    speed-ups.
    """
    ref = reference_thresholds(epsilon, n_modes)
    t_gal, lam = _best_time(lambda: buckling_thresholds(epsilon, n_modes, "galerkin", rtol),
                            repeats)
    gal_err = float(np.max(np.abs(lam / ref - 1)))
    fd = error_table("fd", fd_resolutions, epsilon, n_modes, ref, repeats=1)
    rich = []
    by_n = {row["n"]: row for row in fd}
    problem = buckling_problem(epsilon)
    shift = float(np.mean(ref))
    for n in fd_resolutions:
        if 2 * n in by_n:
            lam_n = eigenvalues_at(problem, "fd", n, n_modes, shift)
            lam_2n = eigenvalues_at(problem, "fd", 2 * n, n_modes, shift)
            lam_r = (4.0 * lam_2n - lam_n) / 3.0
            rich.append({"n": 2 * n, "time": by_n[n]["time"] + by_n[2 * n]["time"],
                         "error": float(np.max(np.abs(lam_r / ref - 1)))})
    fem = error_table("fem", fem_resolutions, epsilon, n_modes, ref, repeats=1)
    gal = error_table("galerkin", galerkin_resolutions, epsilon, n_modes, ref, repeats=3)
    hit = [row for row in fd if row["error"] <= fd_target]
    row6 = hit[0] if hit else fd[-1]
    factor = math.sqrt(row6["error"] / rtol)  # N ~ error^(-1/2) for order 2
    t_fd_rtol = row6["time"] * factor  # banded LU and Arnoldi: cost ~ N
    rich_hit = [row for row in rich if row["error"] <= rtol]
    return {
        "epsilon": epsilon, "reference": ref, "rtol": rtol,
        "galerkin": {"time": t_gal, "error": gal_err, "thresholds": lam},
        "galerkin_table": gal, "fem_table": fem, "fd_table": fd, "fd_richardson_table": rich,
        "fd_at_target": {"target": fd_target, "n": row6["n"], "time": row6["time"],
                         "error": row6["error"]},
        "fd_at_rtol_extrapolated": {"n": int(row6["n"] * factor), "time": t_fd_rtol},
        "fd_richardson_at_rtol": rich_hit[0] if rich_hit else None,
        "speedup_vs_fd_extrapolated": t_fd_rtol / t_gal,
        "speedup_vs_fd_at_target": row6["time"] / t_gal,
    }
